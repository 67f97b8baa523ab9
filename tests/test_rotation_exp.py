"""Tests of modernrobotics_lib.rotation_exp: Rodrigues' formula and the rotation log (notes 1.7)."""

import numpy as np
import pytest
from hypothesis import given
from scipy.spatial.transform import Rotation
from strategies import edge_angles, rotations, unit_axes

import modernrobotics_lib as ml

# Published: Modern Robotics Example 3.12, to the three decimals printed in the book.
AXIS_312 = [0, np.sqrt(3) / 2, 0.5]
R_312 = [[0.866, -0.250, 0.433], [0.250, 0.967, 0.058], [-0.433, 0.058, 0.899]]


def test_published_rodrigues_example():
    np.testing.assert_allclose(
        ml.rotation_from_axis_angle(AXIS_312, np.radians(30)), R_312, atol=1e-3
    )
    # The published, rounded axis is accepted with a looser tolerance only.
    with pytest.raises(ValueError, match="omega_hat must be a unit vector"):
        ml.rotation_from_axis_angle([0, 0.866, 0.5], np.radians(30))
    np.testing.assert_allclose(
        ml.rotation_from_axis_angle([0, 0.866, 0.5], np.radians(30), tol=1e-4), R_312, atol=1e-3
    )


@given(unit_axes, edge_angles)
def test_exp_matches_the_closed_form_and_scipy(axis, theta):
    K = ml.skew(axis)
    closed = np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
    R = ml.rotation_from_axis_angle(axis, theta)
    np.testing.assert_allclose(R, closed, atol=1e-15 * 8)
    np.testing.assert_allclose(R, Rotation.from_rotvec(axis * theta).as_matrix(), atol=1e-15 * 4)
    assert ml.is_rotation(R, tol=1e-15 * 4)
    assert np.trace(R) == pytest.approx(1 + 2 * np.cos(theta), abs=1e-14)


@given(unit_axes, edge_angles)
def test_log_inverts_exp(axis, theta):
    w = ml.exp_coords_from_rotation(ml.rotation_from_axis_angle(axis, theta))
    # at theta = pi omega_hat and -omega_hat are both right; elsewhere only omega_hat theta is
    assert ml.exp_coords_close(w, axis * theta, atol=4e-15, rtol=0), (w, axis * theta)


@given(rotations)
def test_exp_inverts_log(R):
    np.testing.assert_allclose(
        ml.rotation_from_exp_coords(ml.exp_coords_from_rotation(R)), R, rtol=0, atol=4e-15
    )


def test_identity_and_zero():
    np.testing.assert_array_equal(ml.rotation_from_exp_coords([0, 0, 0]), np.eye(3))
    np.testing.assert_array_equal(ml.exp_coords_from_rotation(np.eye(3)), [0, 0, 0])


def test_tiny_angles_are_not_rounded_to_zero():
    """modern_robotics returns exactly I below 1e-6; the exponential coordinates must survive."""
    w = np.array([3e-9, -4e-9, 0.0])
    R = ml.rotation_from_exp_coords(w)
    assert R[1, 0] == pytest.approx(0.0) and R[0, 1] != 0
    np.testing.assert_allclose(ml.exp_coords_from_rotation(R), w, rtol=1e-12)


@pytest.mark.parametrize(
    "axis", [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, 2, 2], [-1, 2, -3]]
)
def test_log_at_pi_about_any_axis(axis):
    """theta = pi: the book's library is wrong here for non-coordinate axes."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    R = ml.rotation_from_axis_angle(axis, np.pi)
    w = ml.exp_coords_from_rotation(R)
    assert np.linalg.norm(w) == pytest.approx(np.pi, abs=1e-15)
    assert ml.exp_coords_close(w, axis * np.pi, atol=1e-14, rtol=0)
    np.testing.assert_allclose(ml.rotation_from_exp_coords(w), R, atol=1e-15 * 4)


def test_log_just_below_pi_keeps_the_sign_of_the_axis():
    axis = np.array([1.0, 2, 2]) / 3
    for delta in (1e-12, 1e-9, 1e-6, 1e-3):
        w = ml.exp_coords_from_rotation(ml.rotation_from_axis_angle(axis, np.pi - delta))
        np.testing.assert_allclose(w, axis * (np.pi - delta), atol=4e-15)


def test_batches_have_no_python_loop_semantics_and_match_single_calls():
    rng = np.random.default_rng(3)
    w = rng.normal(size=(4, 5, 3))
    R = ml.rotation_from_exp_coords(w)
    assert R.shape == (4, 5, 3, 3)
    np.testing.assert_array_equal(R[2, 3], ml.rotation_from_exp_coords(w[2, 3]))
    # a batch mixing the branches: identity, generic, near pi
    mixed = np.stack([np.eye(3), R[0, 0], ml.rotation_from_axis_angle([0, 0.6, 0.8], np.pi - 1e-9)])
    logs = ml.exp_coords_from_rotation(mixed)
    for M, w_i in zip(mixed, logs):
        np.testing.assert_array_equal(w_i, ml.exp_coords_from_rotation(M))
    assert ml.rotation_from_axis_angle([[1, 0, 0], [0, 1, 0]], [0.5, 0.25]).shape == (2, 3, 3)


def test_axis_angle_and_exp_coords():
    omega_hat, theta = ml.axis_angle_from_exp_coords([1, 2, 3])
    assert theta == pytest.approx(np.sqrt(14))
    np.testing.assert_allclose(omega_hat, np.array([1, 2, 3]) / np.sqrt(14))
    np.testing.assert_allclose(ml.exp_coords_from_axis_angle(omega_hat, theta), [1, 2, 3])
    hats, thetas = ml.axis_angle_from_exp_coords([[0, 0, 2], [3, 0, 0]])
    np.testing.assert_array_equal(thetas, [2, 3])
    np.testing.assert_array_equal(hats, [[0, 0, 1], [1, 0, 0]])


def test_inputs_are_not_modified():
    w, R = np.array([0.1, 0.2, 0.3]), ml.rotation_from_exp_coords([0.1, 0.2, 0.3])
    R0 = R.copy()
    ml.rotation_from_exp_coords(w), ml.exp_coords_from_rotation(R), ml.axis_angle_from_exp_coords(w)
    np.testing.assert_array_equal(w, [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(R, R0)


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda: ml.rotation_from_axis_angle([1, 1, 0], 0.3),
            r"omega_hat must be a unit vector \(norm 1\); got norm 1\.41421",
        ),
        (
            lambda: ml.rotation_from_axis_angle([0, 0, 0], 0.3),
            "omega_hat must be a unit vector.*got the zero vector",
        ),
        (lambda: ml.rotation_from_axis_angle([0, 0, 1], np.nan), "theta must be finite"),
        (
            lambda: ml.rotation_from_axis_angle([0, 0, 1], "30 degrees"),
            "theta must be a real number",
        ),
        (
            lambda: ml.rotation_from_exp_coords([[1, 2]]),
            r"omega_theta must have shape \(\.\.\., 3\)",
        ),
        (
            lambda: ml.exp_coords_from_rotation(np.eye(3) * 1.01),
            r"R must be a rotation matrix: R\^T R differs from I by 2\.0e-02",
        ),
        (lambda: ml.exp_coords_from_rotation(np.diag([-1.0, 1, 1])), "reflection"),
        (lambda: ml.axis_angle_from_exp_coords([0, 0, 0]), "omega_theta must be a nonzero vector"),
        (lambda: ml.exp_coords_from_axis_angle([0, 0, 2], 1.0), "omega_hat must be a unit vector"),
    ],
)
def test_bad_input_is_named_and_explained(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_batches_larger_than_a_block_match_single_calls():
    from modernrobotics_lib._kernels import BLOCK

    rng = np.random.default_rng(8)
    w = rng.normal(size=(BLOCK * 2 + 5, 3))
    w[::7] *= np.pi / np.linalg.norm(w[::7], axis=1, keepdims=True)  # some at theta = pi exactly
    R = ml.rotation_from_exp_coords(w)
    logs = ml.exp_coords_from_rotation(R)
    for i in (0, 7, BLOCK - 1, BLOCK, BLOCK * 2 + 4):
        np.testing.assert_array_equal(R[i], ml.rotation_from_exp_coords(w[i]))
        np.testing.assert_array_equal(logs[i], ml.exp_coords_from_rotation(R[i]))
