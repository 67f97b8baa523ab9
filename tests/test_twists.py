"""Tests of modernrobotics_lib.twists: twists, screws, the adjoint, exp, log on SE(3) (1.9)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.linalg import expm
from strategies import edge_angles, transforms, unit_axes, vectors3, vectors6

import modernrobotics_lib as ml

# The car, Modern Robotics Example 3.23 (the values printed there).
T_SB = np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]])
V_S = np.array([0, 0, 2, -2, -4, 0.0])
V_B = np.array([0, 0, -2, 2.8, 4, 0.0])


def test_car_twist():
    np.testing.assert_allclose(ml.change_twist_frame(T_SB, V_B), V_S, atol=1e-15)
    np.testing.assert_allclose(ml.adjoint(T_SB) @ V_B, V_S, atol=1e-15)
    np.testing.assert_allclose(
        ml.change_twist_frame(ml.transform_inverse(T_SB), V_S), V_B, atol=1e-15
    )
    # and from the rotation centre: omega_s = (0, 0, 2) about r_s = (2, -1, 0)
    np.testing.assert_allclose(V_S[3:], np.cross(-V_S[:3], [2, -1, 0]))


def test_twist_from_a_moving_frame():
    """[V_s] = T_sb_dot T_sb^-1 and [V_b] = T_sb^-1 T_sb_dot, for T_sb(t) through T_SB with V_b."""
    T_sb_dot = T_SB @ ml.twist_to_se3(V_B)
    np.testing.assert_allclose(ml.spatial_twist(T_SB, T_sb_dot), V_S, atol=1e-15)
    np.testing.assert_allclose(ml.body_twist(T_SB, T_sb_dot), V_B, atol=1e-15)
    with pytest.raises(ValueError, match=r"T_sb_dot T_sb\^-1 must be in se\(3\)"):
        ml.spatial_twist(T_SB, np.ones((4, 4)))


def test_published_screw_axis_and_pure_translation():
    np.testing.assert_array_equal(ml.screw_axis([3, 0, 0], [0, 0, 1], 2), [0, 0, 1, 0, -3, 2])
    np.testing.assert_array_equal(ml.screw_axis([5, 5, 5], [0, 1, 0], np.inf), [0, 0, 0, 0, 1, 0])
    batch = ml.screw_axis([[3, 0, 0], [0, 0, 0]], [[0, 0, 1], [1, 0, 0]], [2, np.inf])
    np.testing.assert_array_equal(batch, [[0, 0, 1, 0, -3, 2], [0, 0, 0, 1, 0, 0]])


@given(vectors3, unit_axes, st.floats(-5, 5))
def test_screw_axis_velocity_of_the_origin(q, s, h):
    """v = -s x q + h s: the velocity of the point at the origin for theta_dot = 1."""
    S = ml.screw_axis(q, s, h)
    np.testing.assert_allclose(S[3:], np.cross(-s, q) + h * s, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(S[:3]), 1)


@given(transforms, transforms)
def test_adjoint_is_a_homomorphism(T1, T2):
    np.testing.assert_allclose(ml.adjoint(T1 @ T2), ml.adjoint(T1) @ ml.adjoint(T2), atol=1e-10)
    np.testing.assert_allclose(
        np.linalg.inv(ml.adjoint(T1)), ml.adjoint(ml.transform_inverse(T1)), atol=1e-9
    )


@given(vectors6)
def test_se3_matrix_round_trip(V):
    M = ml.twist_to_se3(V)
    np.testing.assert_array_equal(M[3], 0)
    np.testing.assert_array_equal(ml.se3_to_twist(M), V)


@given(unit_axes, vectors3, edge_angles)
def test_exp_matches_the_matrix_exponential(axis, v, theta):
    S = np.concatenate([axis, v])
    T = ml.transform_from_screw_axis(S, theta)
    np.testing.assert_allclose(T, expm(ml.twist_to_se3(S) * theta), atol=1e-12)
    np.testing.assert_array_equal(T, ml.transform_from_exp_coords(S * theta))
    assert ml.is_transform(T, tol=1e-14)


def test_pure_translation_exp_and_log():
    S = [0, 0, 0, 0.6, 0, 0.8]
    T = ml.transform_from_screw_axis(S, 2.5)
    np.testing.assert_array_equal(T[:3, :3], np.eye(3))
    np.testing.assert_allclose(T[:3, 3], [1.5, 0, 2.0])
    np.testing.assert_allclose(ml.exp_coords_from_transform(T), [0, 0, 0, 1.5, 0, 2.0])
    S2, theta = ml.screw_axis_angle_from_exp_coords(ml.exp_coords_from_transform(T))
    np.testing.assert_allclose(S2, S)
    assert theta == pytest.approx(2.5)


@given(unit_axes, vectors3, edge_angles)
def test_log_inverts_exp(axis, v, theta):
    x = np.concatenate([axis, v]) * theta
    got = ml.exp_coords_from_transform(ml.transform_from_exp_coords(x))
    atol = 1e-14 * max(1, np.abs(x).max())  # a few ulps of the largest entry
    # at theta = pi x and its mirror are both right; elsewhere only x is
    assert ml.exp_coords_close(got, x, atol=atol, rtol=0), (got, x)


@given(transforms)
def test_exp_inverts_log(T):
    np.testing.assert_allclose(
        ml.transform_from_exp_coords(ml.exp_coords_from_transform(T)),
        T,
        rtol=0,
        atol=1e-14 * max(1, np.abs(T).max()),
    )


def test_screw_motion_moves_along_the_axis():
    """A screw through q = (3, 0, 0) along z with pitch 2: a half turn raises z by 2 pi."""
    S = ml.screw_axis([3, 0, 0], [0, 0, 1], 2)
    T = ml.transform_from_screw_axis(S, np.pi)
    np.testing.assert_allclose(ml.transform_point(T, [3, 0, 0]), [3, 0, 2 * np.pi], atol=1e-14)
    np.testing.assert_allclose(ml.transform_point(T, [4, 0, 0]), [2, 0, 2 * np.pi], atol=1e-14)


def test_batches_match_single_calls():
    rng = np.random.default_rng(5)
    x = rng.normal(size=(3, 4, 6))
    T = ml.transform_from_exp_coords(x)
    assert T.shape == (3, 4, 4, 4)
    np.testing.assert_array_equal(T[1, 2], ml.transform_from_exp_coords(x[1, 2]))
    np.testing.assert_allclose(
        ml.exp_coords_from_transform(T)[1, 2], ml.exp_coords_from_transform(T[1, 2]), atol=0
    )
    assert ml.adjoint(T).shape == (3, 4, 6, 6)
    assert ml.change_twist_frame(T, x).shape == (3, 4, 6)
    assert ml.transform_from_screw_axis(np.array([0, 0, 1, 0, 0, 0.0]), [0.1, 0.2]).shape == (
        2,
        4,
        4,
    )


def test_inputs_are_not_modified():
    x = np.array([0.1, 0.2, 0.3, 1, 2, 3])
    T = T_SB.copy()
    (
        ml.transform_from_exp_coords(x),
        ml.exp_coords_from_transform(T),
        ml.adjoint(T),
        ml.change_twist_frame(T, x),
    )
    np.testing.assert_array_equal(x, [0.1, 0.2, 0.3, 1, 2, 3])
    np.testing.assert_array_equal(T, T_SB)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: ml.twist_to_se3([1, 2, 3]), r"V must have shape \(\.\.\., 6\)"),
        (
            lambda: ml.se3_to_twist(np.ones((4, 4))),
            r"V_mat must be in se\(3\): its last row must be \[0, 0, 0, 0\]",
        ),
        (
            lambda: ml.se3_to_twist(np.eye(4) - np.diag([0, 0, 0, 1])),
            "the rotation part of V_mat must be skew-symmetric",
        ),
        (lambda: ml.adjoint(np.eye(3)), "T_ab must have shape"),
        (lambda: ml.screw_axis([0, 0, 0], [0, 0, 2], 1), "s_hat must be a unit vector"),
        (lambda: ml.screw_axis([0, 0, np.nan], [0, 0, 1], 1), "q must be finite"),
        (lambda: ml.screw_axis([0, 0, 0], [0, 0, 1], np.nan), "h must be a real number"),
        (lambda: ml.screw_axis([0, 0, 0], [0, 0, 1], "big"), "h must be a real number"),
        (
            lambda: ml.transform_from_screw_axis([0, 0, 2, 0, 0, 0], 1.0),
            r"S must be a screw axis with \|\|omega\|\| = 1, or omega = 0 and \|\|v\|\| = 1; "
            r"got \|\|omega\|\| = 2",
        ),
        (
            lambda: ml.transform_from_screw_axis([0, 0, 0, 0, 0, 3], 1.0),
            r"got \|\|omega\|\| = 0, \|\|v\|\| = 3",
        ),
        (lambda: ml.transform_from_screw_axis([0, 0, 1, 0, 0, 0], np.inf), "theta must be finite"),
        (lambda: ml.transform_from_exp_coords(np.zeros(5)), "S_theta must have shape"),
        (
            lambda: ml.exp_coords_from_transform(np.diag([1.0, 1, 1, 0])),
            "T must be a transformation matrix",
        ),
        (
            lambda: ml.screw_axis_angle_from_exp_coords(np.zeros(6)),
            "S_theta must be a nonzero vector",
        ),
        (
            lambda: ml.body_twist(2 * np.eye(4), np.zeros((4, 4))),
            "T_sb must be a transformation matrix",
        ),
        (
            lambda: ml.body_twist(np.eye(4), np.ones((4, 4))),
            r"T_sb\^-1 T_sb_dot must be in se\(3\)",
        ),
        (lambda: ml.change_twist_frame(T_SB, [1, 2, 3]), "V_b must have shape"),
    ],
)
def test_bad_input_is_named_and_explained(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_batches_larger_than_a_block_match_single_calls():
    from modernrobotics_lib._kernels import BLOCK

    x = np.random.default_rng(9).normal(size=(3, BLOCK // 2 + 1, 6))
    T = ml.transform_from_exp_coords(x)
    logs = ml.exp_coords_from_transform(T)
    assert T.shape == (3, BLOCK // 2 + 1, 4, 4) and logs.shape == x.shape
    for i, j in ((0, 0), (1, BLOCK // 2), (2, 17)):
        np.testing.assert_array_equal(T[i, j], ml.transform_from_exp_coords(x[i, j]))
        np.testing.assert_array_equal(logs[i, j], ml.exp_coords_from_transform(T[i, j]))
