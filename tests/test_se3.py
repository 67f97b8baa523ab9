"""Tests of modernrobotics_lib.se3: homogeneous transformation matrices (notes 1.8)."""

import numpy as np
import pytest
from hypothesis import given
from strategies import rotations, transforms, vectors3

import modernrobotics_lib as ml

T_EX = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]])


@given(rotations, vectors3)
def test_build_and_split(R, p):
    T = ml.rp_to_transform(R, p)
    np.testing.assert_array_equal(T[:3, :3], R)
    np.testing.assert_array_equal(T[:3, 3], p)
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
    R2, p2 = ml.transform_to_rp(T)
    np.testing.assert_array_equal(R2, R)
    np.testing.assert_array_equal(p2, p)


@given(transforms)
def test_inverse(T):
    Tinv = ml.transform_inverse(T)
    np.testing.assert_allclose(Tinv @ T, np.eye(4), atol=1e-13)
    np.testing.assert_allclose(Tinv, np.linalg.inv(T), atol=1e-12)


def test_subscript_cancellation_for_points_and_vectors():
    T_ab = T_EX
    T_bc = ml.rp_to_transform(ml.rotation_from_axis_angle([0, 0, 1], 0.4), [1, -2, 0.5])
    p_c = np.array([0.2, 0.3, -0.1])
    p_b = ml.transform_point(T_bc, p_c)
    np.testing.assert_allclose(ml.transform_point(T_ab @ T_bc, p_c), ml.transform_point(T_ab, p_b))
    np.testing.assert_allclose(ml.transform_point(T_EX, [1, 2, 0]), [1, 0, 5])
    # a free vector is not translated
    np.testing.assert_allclose(ml.transform_vector(T_EX, [1, 2, 0]), [1, 0, 2])
    np.testing.assert_allclose(ml.transform_point(ml.transform_inverse(T_EX), [1, 0, 5]), [1, 2, 0])


def test_membership_projection_distance():
    assert ml.is_transform(T_EX) is True
    bad_row = T_EX.copy()
    bad_row[3, 0] = 0.5
    assert ml.is_transform(bad_row) is False
    assert ml.is_transform(np.diag([1.0, 1, -1, 1])) is False
    assert ml.distance_to_se3(T_EX) == pytest.approx(0, abs=1e-15)
    assert ml.distance_to_se3(np.diag([1.0, 1, -1, 1])) == np.inf
    M = T_EX + 1e-3 * np.random.default_rng(0).normal(size=(4, 4))
    P = ml.project_to_se3(M)
    assert ml.is_transform(P, tol=1e-12)
    np.testing.assert_array_equal(P[:3, 3], M[:3, 3])
    assert ml.distance_to_se3(M) > 0


def test_batches():
    rng = np.random.default_rng(1)
    R = ml.rotation_from_exp_coords(rng.normal(size=(6, 3)))
    p = rng.normal(size=(6, 3))
    T = ml.rp_to_transform(R, p)
    assert T.shape == (6, 4, 4)
    np.testing.assert_array_equal(ml.transform_inverse(T)[4], ml.transform_inverse(T[4]))
    assert ml.rp_to_transform(R, [0, 0, 1]).shape == (6, 4, 4)  # p broadcasts
    assert ml.is_transform(T).shape == (6,)
    assert ml.transform_point(T, p).shape == (6, 3)


def test_inputs_are_not_modified():
    T = T_EX.copy()
    R, p = ml.transform_to_rp(T)
    R[0, 0] = 5.0
    p[0] = 7.0
    ml.transform_inverse(T), ml.project_to_se3(T)
    np.testing.assert_array_equal(T, T_EX)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: ml.rp_to_transform(2 * np.eye(3), [0, 0, 0]), "R_ab must be a rotation matrix"),
        (lambda: ml.rp_to_transform(np.eye(3), [0, 0]), r"p_ab must have shape \(\.\.\., 3\)"),
        (
            lambda: ml.rp_to_transform(np.stack([np.eye(3)] * 2), np.zeros((3, 3))),
            "matching batch shapes",
        ),
        (lambda: ml.transform_to_rp(np.eye(3)), r"T_ab must have shape \(\.\.\., 4, 4\)"),
        (
            lambda: ml.transform_inverse(np.diag([1.0, 1, 1, 2])),
            r"last row must be \[0, 0, 0, 1\]; got \[0.0, 0.0, 0.0, 2.0\]",
        ),
        (
            lambda: ml.transform_inverse(np.diag([1.0, 2, 1, 1])),
            "the rotation part of T_ab must be a rotation matrix",
        ),
        (lambda: ml.is_transform([[np.nan] * 4] * 4), "T must be finite"),
        (lambda: ml.project_to_se3(np.eye(3)), "M must have shape"),
        (lambda: ml.distance_to_se3("T"), "M must be an array of real numbers"),
        (lambda: ml.transform_point(T_EX, [1, 2]), "p_b must have shape"),
        (lambda: ml.transform_vector(2 * T_EX, [1, 2, 3]), "T_ab must be a transformation matrix"),
    ],
)
def test_bad_input_is_named_and_explained(call, match):
    with pytest.raises(ValueError, match=match):
        call()
