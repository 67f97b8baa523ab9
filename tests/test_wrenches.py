"""Tests of modernrobotics_lib.wrenches: wrenches, their change of frame, and power (notes 1.9)."""

import numpy as np
import pytest
from hypothesis import given
from strategies import transforms, vectors3, vectors6

import modernrobotics_lib as ml

# The hand holding an apple, Modern Robotics Example 3.28 (the values printed there).
T_HF = np.array([[1.0, 0, 0, -0.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
T_AF = np.array([[1.0, 0, 0, -0.25], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])
F_H = np.array([0, 0, 0, 0, -5, 0.0])
F_A = np.array([0, 0, 0, 0, 0, 1.0])


def test_hand_holding_an_apple():
    F_f = ml.change_wrench_frame(T_HF, F_H) + ml.change_wrench_frame(T_AF, F_A)
    np.testing.assert_allclose(F_f, [0, 0, -0.75, 0, -6, 0], atol=1e-15)


def test_course_notes_version_of_the_apple():
    """F_a = (0, 0, 0, 0, -mg, 0), T_af translates by -L along x: F_f = (0, 0, -mgL, 0, -mg, 0)"""
    mg, L = 1.0, 0.25
    T_af = ml.rp_to_transform(np.eye(3), [-L, 0, 0])
    F_f = ml.change_wrench_frame(T_af, [0, 0, 0, 0, -mg, 0])
    np.testing.assert_allclose(F_f, [0, 0, -mg * L, 0, -mg, 0], atol=1e-15)


def test_matches_the_transposed_adjoint():
    rng = np.random.default_rng(0)
    T = ml.transform_from_exp_coords(rng.normal(size=6))
    F = rng.normal(size=6)
    np.testing.assert_allclose(ml.change_wrench_frame(T, F), ml.adjoint(T).T @ F, atol=1e-13)


@given(transforms, vectors6, vectors6)
def test_power_is_the_same_in_every_frame(T_ab, V_b, F_a):
    """V_a . F_a = V_b . F_b with V_a = [Ad_T_ab] V_b and F_b = [Ad_T_ab]^T F_a."""
    V_a = ml.change_twist_frame(T_ab, V_b)
    F_b = ml.change_wrench_frame(T_ab, F_a)
    scale = 1 + np.abs(V_a).max() * np.abs(F_a).max() + np.abs(V_b).max() * np.abs(F_b).max()
    assert ml.power(V_a, F_a) == pytest.approx(ml.power(V_b, F_b), abs=1e-12 * scale)


@given(vectors3, vectors3)
def test_wrench_from_force(f, r):
    F = ml.wrench_from_force(f, r)
    np.testing.assert_allclose(F[:3], np.cross(r, f), atol=1e-12)
    np.testing.assert_array_equal(F[3:], f)


def test_batches():
    T = ml.transform_from_exp_coords(np.random.default_rng(1).normal(size=(5, 6)))
    assert ml.change_wrench_frame(T, F_H).shape == (5, 6)
    assert ml.wrench_from_force(np.ones((5, 3)), [1, 0, 0]).shape == (5, 6)
    assert ml.power(np.ones((5, 6)), F_H).shape == (5,)
    assert isinstance(ml.power(F_A, F_A), float)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: ml.change_wrench_frame(np.eye(3), F_H), "T_ab must have shape"),
        (lambda: ml.change_wrench_frame(T_HF, [0, -5, 0]), r"F_a must have shape \(\.\.\., 6\)"),
        (lambda: ml.change_wrench_frame(T_HF * 2, F_H), "T_ab must be a transformation matrix"),
        (lambda: ml.wrench_from_force([0, 0, 1], [0, 0]), "r_a must have shape"),
        (lambda: ml.wrench_from_force([0, np.inf, 1], [0, 0, 0]), "f_a must be finite"),
        (lambda: ml.power([1, 2, 3], F_H), "V_a must have shape"),
        (lambda: ml.power(F_H, None), r"F_a must have shape \(\.\.\., 6\); got None"),
    ],
)
def test_bad_input_is_named_and_explained(call, match):
    with pytest.raises(ValueError, match=match):
        call()
