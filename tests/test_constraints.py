"""Tests of modernrobotics_lib.constraints: holonomic and Pfaffian constraints (notes 1.3)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from modernrobotics_lib.constraints import (
    four_bar_can_close,
    four_bar_configuration,
    four_bar_loop,
    four_bar_pfaffian,
    numerical_jacobian,
    rolling_coin_pfaffian,
    satisfies_pfaffian,
)

SQUARE = [1.0, 1.0, 1.0, 1.0]
CRANK_ROCKER = [1.0, 3.0, 2.0, 3.0]  # Grashof, shortest link the crank: theta1 turns fully


def test_four_bar_loop_closes_for_the_unit_square():
    np.testing.assert_allclose(four_bar_loop([np.pi / 2] * 4, SQUARE), 0.0, atol=1e-15)
    assert four_bar_loop([0.0, 0.0, 0.0, 0.0], SQUARE).tolist() == [4.0, 0.0, -2 * np.pi]


def test_four_bar_loop_and_pfaffian_are_batched():
    theta = np.random.default_rng(0).uniform(-np.pi, np.pi, size=(5, 6, 4))
    assert four_bar_loop(theta, CRANK_ROCKER).shape == (5, 6, 3)
    A = four_bar_pfaffian(theta, CRANK_ROCKER)
    assert A.shape == (5, 6, 3, 4)
    np.testing.assert_array_equal(A[2, 3], four_bar_pfaffian(theta[2, 3], CRANK_ROCKER))


def test_numeric_and_closed_form_pfaffians_agree_on_random_configurations():
    rng = np.random.default_rng(2024)
    for _ in range(50):
        theta = rng.uniform(-2 * np.pi, 2 * np.pi, size=4)
        lengths = rng.uniform(0.2, 3.0, size=4)
        A_numeric = numerical_jacobian(lambda q: four_bar_loop(q, lengths), theta)
        np.testing.assert_allclose(A_numeric, four_bar_pfaffian(theta, lengths), atol=1e-8)


@given(step=st.floats(1e-6, 1e-3))
@settings(max_examples=25)
def test_numeric_pfaffian_with_an_explicit_step(step):
    theta = np.array([0.3, 1.1, -0.4, 2.0])
    A_numeric = numerical_jacobian(lambda q: four_bar_loop(q, CRANK_ROCKER), theta, step)
    # Central differences: error about step^2 |g'''| / 6, plus rounding eps / step.
    np.testing.assert_allclose(
        A_numeric, four_bar_pfaffian(theta, CRANK_ROCKER), atol=2 * step**2 + 1e-9
    )


def test_pfaffian_of_a_scalar_constraint_and_of_a_linear_one():
    A = numerical_jacobian(lambda q: q @ q - 1, (0.6, 0.8))
    np.testing.assert_allclose(A, [[1.2, 1.6]], atol=1e-9)
    M = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    # Exact but for rounding: eps |g| / h, with |g| about 6e3 here.
    np.testing.assert_allclose(numerical_jacobian(lambda q: M @ q, [1e3, -2.0, 0.5]), M, atol=1e-6)


def test_pfaffian_from_constraints_gives_g_copies():
    theta = np.array([0.1, 0.2])

    def g(q):
        q += 100.0  # a careless g that changes its argument
        return np.sin(q)

    A = numerical_jacobian(g, theta)
    assert theta.tolist() == [0.1, 0.2]
    np.testing.assert_allclose(A, np.diag(np.cos(theta + 100.0)), atol=1e-9)


@pytest.mark.parametrize("branch", [1, -1])
def test_four_bar_configuration_closes_the_loop(branch):
    theta1 = np.linspace(-np.pi, np.pi, 73)
    theta = four_bar_configuration(theta1, CRANK_ROCKER, branch=branch)
    assert theta.shape == (73, 4)
    np.testing.assert_array_equal(theta[:, 0], theta1)
    np.testing.assert_allclose(four_bar_loop(theta, CRANK_ROCKER), 0.0, atol=1e-12)
    assert (np.sign(np.sin(theta[:, 2])) == branch).all()


def test_four_bar_configuration_of_the_square():
    np.testing.assert_allclose(
        four_bar_configuration(np.pi / 2, SQUARE), [np.pi / 2] * 4, atol=1e-12
    )
    # The other branch folds joint 3 back onto joint 1: the square with a crossed assembly.
    theta = four_bar_configuration(np.pi / 2, SQUARE, branch=-1)
    np.testing.assert_allclose(four_bar_loop(theta, SQUARE), 0.0, atol=1e-12)
    assert np.sin(theta[2]) < 0


def test_four_bar_can_close_matches_four_bar_configuration():
    lengths = [2.0, 1.0, 1.0, 2.0]  # the crank swings in [2 pi / 3, 4 pi / 3] only
    theta1 = np.linspace(0, 2 * np.pi, 361)
    ok = four_bar_can_close(theta1, lengths)
    assert ok.shape == (361,)
    np.testing.assert_array_equal(ok, np.abs(theta1 - np.pi) <= np.pi / 3 + 1e-12)
    for t, closes in zip(theta1[::10], ok[::10]):
        if closes:
            theta = four_bar_configuration(t, lengths)
            np.testing.assert_allclose(four_bar_loop(theta, lengths), 0.0, atol=1e-12)
        else:
            with pytest.raises(ValueError, match=r"^theta1 must let the linkage close"):
                four_bar_configuration(t, lengths)
    assert four_bar_can_close(1.0, CRANK_ROCKER) is True
    assert four_bar_can_close(0.0, lengths) is False
    # A Grashof crank turns fully; masking is how a figure samples a non-Grashof one.
    assert four_bar_can_close(theta1, CRANK_ROCKER).all()
    assert four_bar_configuration(theta1[ok], lengths).shape == (int(ok.sum()), 4)


def test_the_four_bar_c_space_is_one_dimensional():
    # At a closed configuration away from singularities A has rank 3: one free velocity.
    theta = four_bar_configuration(np.linspace(0, 2 * np.pi, 20), CRANK_ROCKER)
    A = four_bar_pfaffian(theta, CRANK_ROCKER)
    assert (np.linalg.matrix_rank(A) == 3).all()


@pytest.mark.parametrize("branch", [1, -1])
def test_velocities_along_the_four_bar_motion_satisfy_the_pfaffian(branch):
    h = 1e-5
    theta1 = np.linspace(-3.0, 3.0, 31)
    theta = four_bar_configuration(theta1, CRANK_ROCKER, branch)
    theta_dot = (
        four_bar_configuration(theta1 + h, CRANK_ROCKER, branch)
        - four_bar_configuration(theta1 - h, CRANK_ROCKER, branch)
    ) / (2 * h)
    A = four_bar_pfaffian(theta, CRANK_ROCKER)
    assert satisfies_pfaffian(A, theta_dot, tol=1e-8).all()
    # A velocity that moves only joint 1 breaks the loop.
    assert not satisfies_pfaffian(A, [1.0, 0.0, 0.0, 0.0]).any()


def test_satisfies_pfaffian_tolerance_and_broadcasting():
    A = np.array([[1.0, 1.0]])
    assert satisfies_pfaffian(A, [1.0, -1.0], tol=0) is True
    assert satisfies_pfaffian(A, [1.0, -1.0 + 1e-6]) is False
    assert satisfies_pfaffian(A, [1.0, -1.0 + 1e-6], tol=1e-5) is True
    result = satisfies_pfaffian(A, [[1.0, -1.0], [1.0, 1.0], [2.0, -2.0]])
    assert result.tolist() == [True, False, True]
    stacked = np.stack([A, 2 * A])
    assert satisfies_pfaffian(stacked, [[1, -1], [1, 0]]).tolist() == [True, False]


@pytest.mark.parametrize("r", [0.5, 2.0])
def test_rolling_coin(r):
    rng = np.random.default_rng(5)
    q = rng.uniform(-5, 5, size=(100, 4))
    A = rolling_coin_pfaffian(q, r)
    assert A.shape == (100, 2, 4)
    phi = q[:, 2]
    theta_dot, phi_dot = rng.normal(size=(2, 100))
    rolling = np.stack(
        [r * np.cos(phi) * theta_dot, r * np.sin(phi) * theta_dot, phi_dot, theta_dot], axis=-1
    )
    assert satisfies_pfaffian(A, rolling).all()
    sideways = np.stack([-np.sin(phi), np.cos(phi), 0 * phi, 0 * phi], axis=-1)
    assert not satisfies_pfaffian(A, sideways).any()


def test_rolling_coin_matches_the_published_matrix():
    A = rolling_coin_pfaffian([1.0, 2.0, np.pi / 3, 0.7], r=0.4)
    expected = [[1, 0, 0, -0.4 * np.cos(np.pi / 3)], [0, 1, 0, -0.4 * np.sin(np.pi / 3)]]
    np.testing.assert_allclose(A, expected, atol=1e-15)


def test_rolling_coin_is_nonholonomic():
    # The allowed velocities are spanned by rolling g1 and turning g2; their Lie brackets reach
    # the missing directions, so the constraint is not integrable and the C-space stays 4-D.
    r = 0.5

    def roll(q):
        return np.array([r * np.cos(q[2]), r * np.sin(q[2]), 0.0, 1.0])

    def turn(q):
        return np.array([0.0, 0.0, 1.0, 0.0])

    def bracket(f, g):
        return lambda q: numerical_jacobian(g, q) @ f(q) - numerical_jacobian(f, q) @ g(q)

    q = np.array([0.3, -0.2, 0.9, 1.4])
    A = rolling_coin_pfaffian(q, r)
    assert satisfies_pfaffian(A, roll(q)) and satisfies_pfaffian(A, turn(q))
    slide = bracket(roll, turn)
    assert not satisfies_pfaffian(A, slide(q), tol=1e-3)
    fields = np.stack([roll(q), turn(q), slide(q), bracket(turn, slide)(q)])
    assert np.linalg.matrix_rank(fields, tol=1e-6) == 4


def test_functions_do_not_modify_their_input():
    theta = np.array([0.3, 1.1, -0.4, 2.0])
    lengths = np.array(CRANK_ROCKER)
    q = np.array([0.0, 1.0, 2.0, 3.0])
    theta1 = np.array([0.1, 0.2])
    copies = [a.copy() for a in (theta, lengths, q, theta1)]
    four_bar_loop(theta, lengths)
    A = four_bar_pfaffian(theta, lengths)
    A_copy = A.copy()
    satisfies_pfaffian(A, theta)
    four_bar_configuration(theta1, lengths)
    four_bar_can_close(theta1, lengths)
    rolling_coin_pfaffian(q, 1.0)
    numerical_jacobian(lambda x: four_bar_loop(x, lengths), theta)
    for a, b in zip((theta, lengths, q, theta1, A), copies + [A_copy]):
        np.testing.assert_array_equal(a, b)


def test_pfaffian_from_constraints_bad_input():
    with pytest.raises(ValueError, match=r"^g must be a callable"):
        numerical_jacobian([1, 2], [0.0, 0.0])
    with pytest.raises(ValueError, match=r"^theta must be a non-empty one-dimensional array"):
        numerical_jacobian(np.sin, [[0.0, 0.0]])
    with pytest.raises(ValueError, match=r"^theta must be a non-empty one-dimensional array"):
        numerical_jacobian(np.sin, [])
    with pytest.raises(ValueError, match=r"^theta must be finite"):
        numerical_jacobian(np.sin, [0.0, np.nan])
    with pytest.raises(ValueError, match=r"^step must be positive; got 0"):
        numerical_jacobian(np.sin, [0.0], step=0)
    with pytest.raises(ValueError, match=r"^g must return a finite scalar or one-dimensional"):
        numerical_jacobian(lambda q: np.outer(q, q), [0.0, 1.0])
    with pytest.raises(ValueError, match=r"^g must return a finite"):
        numerical_jacobian(lambda q: q + np.inf, [0.0])
    with pytest.raises(ValueError, match=r"^g must return real numbers"):
        numerical_jacobian(lambda q: "zero", [0.0])
    with pytest.raises(ValueError, match=r"^g must return the same number of values"):
        numerical_jacobian(lambda q: np.zeros(1 + int(q[0] > 0)), [0.0])


@pytest.mark.parametrize("func", [four_bar_loop, four_bar_pfaffian])
def test_four_bar_bad_input(func):
    with pytest.raises(ValueError, match=r"^theta must have shape \(\.\.\., 4\)"):
        func([0.0, 0.0, 0.0], SQUARE)
    with pytest.raises(ValueError, match=r"^lengths must all be positive; got -1.0 at index 2"):
        func([0.0] * 4, [1, 1, -1, 1])
    with pytest.raises(ValueError, match=r"^lengths must have shape \(4,\)"):
        func([0.0] * 4, [[1, 1, 1, 1]])


def test_four_bar_configuration_bad_input():
    # L1 = L4 = 2, L2 = L3 = 1: at theta1 = 0 joints 2 and 4 are 4 apart, beyond L2 + L3 = 2.
    with pytest.raises(
        ValueError,
        match=r"^theta1 must let the linkage close: .* "
        r"\[0, 2\]; got theta1 = 0 \(at index 1\), d = 4",
    ):
        four_bar_configuration([np.pi, 0.0], [2, 1, 1, 2])
    with pytest.raises(ValueError, match=r"^theta1 must let the linkage close"):
        four_bar_configuration(0.0, [2, 1, 1, 2])
    with pytest.raises(ValueError, match=r"^branch must be 1 or -1"):
        four_bar_configuration(0.0, SQUARE, branch=0)
    with pytest.raises(ValueError, match=r"^branch must be 1 or -1"):
        four_bar_configuration(0.0, SQUARE, branch=True)
    with pytest.raises(ValueError, match=r"^theta1 must be finite"):
        four_bar_configuration(np.inf, SQUARE)
    with pytest.raises(ValueError, match=r"^lengths must all be positive"):
        four_bar_configuration(0.0, [0, 1, 1, 1])


def test_four_bar_can_close_bad_input():
    with pytest.raises(ValueError, match=r"^theta1 must be finite"):
        four_bar_can_close([0.0, np.nan], SQUARE)
    with pytest.raises(ValueError, match=r"^lengths must all be positive"):
        four_bar_can_close(0.0, [1, 1, 0, 1])


def test_satisfies_pfaffian_bad_input():
    with pytest.raises(ValueError, match=r"^A must be a matrix"):
        satisfies_pfaffian([1.0, 1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match=r"^theta_dot must have shape \(\.\.\., 2\)"):
        satisfies_pfaffian([[1.0, 1.0]], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"^theta_dot of shape \(3, 2\) must broadcast"):
        satisfies_pfaffian(np.ones((2, 1, 2)), np.ones((3, 2)))
    with pytest.raises(ValueError, match=r"^tol must be non-negative"):
        satisfies_pfaffian([[1.0, 1.0]], [1.0, -1.0], tol=-1)
    with pytest.raises(ValueError, match=r"^A must be finite"):
        satisfies_pfaffian([[np.nan, 1.0]], [1.0, -1.0])


def test_rolling_coin_bad_input():
    with pytest.raises(ValueError, match=r"^q must have shape \(\.\.\., 4\)"):
        rolling_coin_pfaffian([0.0, 0.0, 0.0], 1.0)
    with pytest.raises(ValueError, match=r"^r must be positive"):
        rolling_coin_pfaffian([0.0] * 4, -1.0)
