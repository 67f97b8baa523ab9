"""Tests of modernrobotics_lib.workspace: the planar 2R arm's workspace (notes 1.4)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from modernrobotics_lib.workspace import (
    planar_2r_fk,
    planar_2r_ik,
    planar_2r_reachable,
    planar_2r_workspace,
)

L1, L2 = 2.0, 1.0


@pytest.mark.parametrize(
    "theta, p",
    [
        ([0, 0], [3, 0]),
        ([np.pi / 2, 0], [0, 3]),
        ([0, np.pi], [1, 0]),
        ([np.pi / 2, -np.pi / 2], [1, 2]),
        ([np.pi, np.pi / 2], [-2, -1]),
    ],
)
def test_planar_2r_fk_known_points(theta, p):
    np.testing.assert_allclose(planar_2r_fk(theta, L1, L2), p, atol=1e-15)


def test_planar_2r_fk_is_batched_and_periodic():
    rng = np.random.default_rng(11)
    theta = rng.uniform(-np.pi, np.pi, size=(4, 5, 2))
    p = planar_2r_fk(theta, L1, L2)
    assert p.shape == (4, 5, 2)
    np.testing.assert_array_equal(p[1, 2], planar_2r_fk(theta[1, 2], L1, L2))
    np.testing.assert_allclose(planar_2r_fk(theta + [2 * np.pi, -2 * np.pi], L1, L2), p, atol=1e-14)


@pytest.mark.parametrize(
    "lengths, radii",
    [((2, 1), (1, 3)), ((1, 2), (1, 3)), ((1.5, 1.5), (0, 3)), ((0.3, 0.2), (0.1, 0.5))],
)
def test_planar_2r_workspace(lengths, radii):
    r_min, r_max = planar_2r_workspace(*lengths)
    assert (r_min, r_max) == pytest.approx(radii)
    assert isinstance(r_min, float) and isinstance(r_max, float)


def test_every_configuration_reaches_the_annulus():
    rng = np.random.default_rng(12)
    theta = rng.uniform(-np.pi, np.pi, size=(1000, 2))
    radius = np.linalg.norm(planar_2r_fk(theta, L1, L2), axis=-1)
    assert (radius >= 1 - 1e-12).all() and (radius <= 3 + 1e-12).all()
    assert planar_2r_reachable(planar_2r_fk(theta, L1, L2), L1, L2).all()


def test_reachable_at_and_beyond_the_boundary_radii():
    angles = np.linspace(-np.pi, np.pi, 13)
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    r_min, r_max = planar_2r_workspace(L1, L2)
    # Exactly on both boundary circles: stretched (theta2 = 0) and folded (theta2 = pi) arm.
    assert planar_2r_reachable(r_max * directions, L1, L2).all()
    assert planar_2r_reachable(r_min * directions, L1, L2).all()
    assert planar_2r_reachable(
        planar_2r_fk(np.stack([angles, 0 * angles], -1), L1, L2), L1, L2
    ).all()
    assert planar_2r_reachable(
        planar_2r_fk(np.stack([angles, np.pi + 0 * angles], -1), L1, L2), L1, L2
    ).all()
    # Just outside: out of reach beyond the tolerance, reachable within it.
    assert not planar_2r_reachable((r_max + 1e-3) * directions, L1, L2).any()
    assert not planar_2r_reachable((r_min - 1e-3) * directions, L1, L2).any()
    assert planar_2r_reachable((r_max + 1e-3) * directions, L1, L2, tol=1e-2).all()
    assert not planar_2r_reachable((r_max + 1e-9) * directions, L1, L2, tol=0).any()
    assert planar_2r_reachable([0.0, 0.0], L1, L2) is False
    assert planar_2r_reachable([0.0, 0.0], 1.0, 1.0) is True
    assert planar_2r_reachable([0.0, 2.0], L1, L2) is True


def test_ik_inverts_fk_with_both_elbows():
    rng = np.random.default_rng(13)
    theta = rng.uniform(-np.pi, np.pi, size=(500, 2))
    p = planar_2r_fk(theta, L1, L2)
    theta_pos, theta_neg = planar_2r_ik(p, L1, L2)
    assert theta_pos.shape == theta_neg.shape == (500, 2)
    np.testing.assert_allclose(planar_2r_fk(theta_pos, L1, L2), p, atol=1e-12)
    np.testing.assert_allclose(planar_2r_fk(theta_neg, L1, L2), p, atol=1e-12)
    assert (theta_pos[:, 1] >= 0).all() and (theta_neg[:, 1] <= 0).all()
    for t in (theta_pos, theta_neg):
        assert (t > -np.pi).all() and (t <= np.pi).all()
    # The original configuration is one of the two.
    original = np.where((theta[:, 1] >= 0)[:, None], theta_pos, theta_neg)
    np.testing.assert_allclose(np.cos(original - theta), 1.0, atol=1e-9)


def test_ik_solutions_coincide_on_the_boundary():
    for p in ([3.0, 0.0], [0.0, -1.0], planar_2r_fk([0.4, np.pi], L1, L2)):
        theta_pos, theta_neg = planar_2r_ik(p, L1, L2)
        np.testing.assert_allclose(np.cos(theta_pos - theta_neg), 1.0, atol=1e-12)
        np.testing.assert_allclose(planar_2r_fk(theta_pos, L1, L2), p, atol=1e-12)
    # Slightly outside but within tol: treated as on the boundary.
    theta_pos, _ = planar_2r_ik([3.0 + 1e-9, 0.0], L1, L2)
    np.testing.assert_allclose(theta_pos, [0.0, 0.0], atol=1e-12)


def test_ik_at_the_centre_of_an_equal_link_arm():
    theta_pos, theta_neg = planar_2r_ik([0.0, 0.0], 1.0, 1.0)
    np.testing.assert_allclose(planar_2r_fk(theta_pos, 1.0, 1.0), [0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(planar_2r_fk(theta_neg, 1.0, 1.0), [0.0, 0.0], atol=1e-12)


@given(r=st.floats(1.0, 3.0), angle=st.floats(-np.pi, np.pi))
def test_ik_reaches_every_point_of_the_workspace(r, angle):
    p = [r * np.cos(angle), r * np.sin(angle)]
    for theta in planar_2r_ik(p, L1, L2):
        np.testing.assert_allclose(planar_2r_fk(theta, L1, L2), p, atol=1e-7)


def test_functions_do_not_modify_their_input():
    theta = np.array([[0.1, 0.2], [0.3, 0.4]])
    p = np.array([[2.0, 1.0], [0.0, 1.5]])
    copies = theta.copy(), p.copy()
    planar_2r_fk(theta, L1, L2)
    planar_2r_reachable(p, L1, L2)
    planar_2r_ik(p, L1, L2)
    np.testing.assert_array_equal(theta, copies[0])
    np.testing.assert_array_equal(p, copies[1])


@pytest.mark.parametrize(
    "name, lengths",
    [("L1", (0.0, 1.0)), ("L2", (1.0, -1.0)), ("L1", ("two", 1.0)), ("L2", (1.0, np.inf))],
)
def test_bad_link_lengths(name, lengths):
    for call in (
        lambda: planar_2r_fk([0, 0], *lengths),
        lambda: planar_2r_workspace(*lengths),
        lambda: planar_2r_reachable([1, 0], *lengths),
        lambda: planar_2r_ik([1, 0], *lengths),
    ):
        with pytest.raises(ValueError, match=rf"^{name} must be"):
            call()


def test_planar_2r_fk_bad_theta():
    with pytest.raises(ValueError, match=r"^theta must have shape \(\.\.\., 2\)"):
        planar_2r_fk([0.0, 0.0, 0.0], L1, L2)
    with pytest.raises(ValueError, match=r"^theta must be finite"):
        planar_2r_fk([0.0, np.nan], L1, L2)


@pytest.mark.parametrize("func", [planar_2r_reachable, planar_2r_ik])
def test_bad_p_and_tol(func):
    with pytest.raises(ValueError, match=r"^p must have shape \(\.\.\., 2\)"):
        func([1.0], L1, L2)
    with pytest.raises(ValueError, match=r"^p must be finite"):
        func([np.inf, 0.0], L1, L2)
    with pytest.raises(ValueError, match=r"^tol must be non-negative"):
        func([2.0, 0.0], L1, L2, tol=-1e-6)


def test_ik_refuses_unreachable_points():
    with pytest.raises(
        ValueError,
        match=r"^p must be in the workspace 1 <= \|p\| <= 3; "
        r"got \[0.5, 0.0\] \(at index 1\), \|p\| = 0.5",
    ):
        planar_2r_ik([[2.0, 0.0], [0.5, 0.0]], L1, L2)
    with pytest.raises(ValueError, match=r"^p must be in the workspace"):
        planar_2r_ik([0.0, 3.01], L1, L2)
