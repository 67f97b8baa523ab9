"""Tests of modernrobotics_lib.angular_velocity: omega_s and omega_b from R and R_dot (1.6)."""

import numpy as np
import pytest
from hypothesis import given
from strategies import rotations, vectors3

import modernrobotics_lib as ml


@given(rotations, vectors3)
def test_spatial_and_body_angular_velocity(R, omega_s):
    R_dot = ml.skew(omega_s) @ R  # R_dot = [omega_s] R
    np.testing.assert_allclose(ml.spatial_angular_velocity(R, R_dot), omega_s, atol=1e-12)
    np.testing.assert_allclose(ml.body_angular_velocity(R, R_dot), R.T @ omega_s, atol=1e-12)


def test_numerical_derivative_of_a_rotation():
    """Spin about a fixed axis at 2 rad/s: a central difference of R(t) gives omega_s = 2 axis."""
    axis = np.array([1.0, 2, 2]) / 3
    R = lambda t: (
        ml.rotation_from_axis_angle(axis, 2 * t) @ ml.rotation_from_axis_angle([1, 0, 0], 0.3)
    )
    h = 1e-6
    R_dot = (R(0.5 + h) - R(0.5 - h)) / (2 * h)
    np.testing.assert_allclose(ml.spatial_angular_velocity(R(0.5), R_dot), 2 * axis, atol=1e-8)


def test_batches():
    R = ml.rotation_from_exp_coords(np.random.default_rng(0).normal(size=(4, 3)))
    R_dot = ml.skew([0, 0, 1]) @ R
    np.testing.assert_allclose(
        ml.spatial_angular_velocity(R, R_dot), np.tile([0, 0, 1.0], (4, 1)), atol=1e-14
    )


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda: ml.spatial_angular_velocity(2 * np.eye(3), np.zeros((3, 3))),
            "R_sb must be a rotation matrix",
        ),
        (
            lambda: ml.spatial_angular_velocity(np.eye(3), np.eye(3)),
            r"R_sb_dot R_sb\^T must be skew-symmetric",
        ),
        (
            lambda: ml.body_angular_velocity(np.eye(3), np.eye(3)),
            r"R_sb\^T R_sb_dot must be skew-symmetric",
        ),
        (lambda: ml.body_angular_velocity(np.eye(3), np.zeros(3)), r"R_sb_dot must have shape"),
    ],
)
def test_bad_input_is_named_and_explained(call, match):
    with pytest.raises(ValueError, match=match):
        call()
