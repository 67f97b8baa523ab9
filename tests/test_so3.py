"""Tests of modernrobotics_lib.so3: SO(3) membership, inverse, projection, so(3) (1.5, 1.6)."""

import numpy as np
import pytest
from hypothesis import given
from strategies import rotations, vectors3

import modernrobotics_lib as ml

RZ90 = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])


def test_skew_layout_and_cross_product():
    np.testing.assert_array_equal(ml.skew([1, 2, 3]), [[0, -3, 2], [3, 0, -1], [-2, 1, 0]])
    x, y = np.array([0.3, -1.2, 2.0]), np.array([1.5, 0.2, -0.7])
    np.testing.assert_allclose(ml.skew(x) @ y, np.cross(x, y), atol=1e-15)


@given(vectors3)
def test_skew_is_skew_symmetric_and_unskew_inverts_it(w):
    S = ml.skew(w)
    np.testing.assert_array_equal(S, -S.T)
    np.testing.assert_array_equal(ml.unskew(S), w)


@given(rotations, vectors3)
def test_rotation_conjugates_skew(R, w):
    """[R w] = R [w] R^T."""
    np.testing.assert_allclose(ml.skew(R @ w), R @ ml.skew(w) @ R.T, atol=1e-13)


def test_skew_and_unskew_batch_shapes():
    w = np.arange(24.0).reshape(2, 4, 3)
    S = ml.skew(w)
    assert S.shape == (2, 4, 3, 3)
    np.testing.assert_array_equal(S[1, 2], ml.skew(w[1, 2]))
    np.testing.assert_array_equal(ml.unskew(S), w)


def test_is_rotation():
    assert ml.is_rotation(RZ90) is True
    assert ml.is_rotation(np.diag([1.0, 1, -1])) is False  # a reflection
    assert ml.is_rotation(2 * np.eye(3)) is False
    assert ml.is_rotation(RZ90 + 1e-9) is True  # within the tolerance
    assert ml.is_rotation(RZ90 + 1e-4, tol=1e-3) is True
    np.testing.assert_array_equal(ml.is_rotation(np.stack([RZ90, -RZ90])), [True, False])


@given(rotations)
def test_rotation_inverse_is_the_transpose(R):
    Rinv = ml.rotation_inverse(R)
    np.testing.assert_array_equal(Rinv, R.T)
    np.testing.assert_allclose(Rinv @ R, np.eye(3), atol=1e-14)


def test_project_to_so3_is_the_closest_rotation():
    rng = np.random.default_rng(0)
    R = ml.rotation_from_exp_coords(rng.normal(size=3))
    M = R + 1e-3 * rng.normal(size=(3, 3))
    P = ml.project_to_so3(M)
    assert ml.is_rotation(P, tol=1e-12)
    assert np.linalg.norm(P - M) <= np.linalg.norm(R - M)
    np.testing.assert_allclose(ml.project_to_so3(R), R, atol=1e-14)


def test_project_to_so3_never_returns_a_reflection():
    P = ml.project_to_so3(np.diag([1.0, 1.0, -1.0]))
    assert np.linalg.det(P) > 0 and ml.is_rotation(P)
    stack = ml.project_to_so3(np.stack([np.diag([1.0, 1.0, -1.0]), np.eye(3)]))
    assert (np.linalg.det(stack) > 0).all()


def test_distance_to_so3():
    assert ml.distance_to_so3(RZ90) == pytest.approx(0, abs=1e-15)
    assert ml.distance_to_so3(np.diag([1.0, 1, -1])) == np.inf
    M = np.diag([1.1, 1, 1])
    assert ml.distance_to_so3(M) == pytest.approx(0.21)  # ||M^T M - I||_F = 1.21 - 1
    np.testing.assert_allclose(ml.distance_to_so3(np.stack([RZ90, M])), [0, 0.21], atol=1e-15)


def test_normalize():
    np.testing.assert_allclose(ml.normalize([3, 0, 4]), [0.6, 0, 0.8])
    np.testing.assert_allclose(ml.normalize([0, 0, 0, 0, 0, 2]), [0, 0, 0, 0, 0, 1])


def test_inputs_are_not_modified():
    w = np.array([1.0, 2, 3])
    M = RZ90 + 0.01
    ml.skew(w), ml.project_to_so3(M), ml.rotation_inverse(RZ90)
    np.testing.assert_array_equal(w, [1, 2, 3])
    np.testing.assert_array_equal(M, RZ90 + 0.01)


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda: ml.skew([1, 2]),
            r"omega must have shape \(\.\.\., 3\); got a list of shape \(2,\)",
        ),
        (lambda: ml.skew([1, np.nan, 2]), "omega must be finite; got nan"),
        (lambda: ml.skew("abc"), "omega must be an array of real numbers"),
        (lambda: ml.unskew(np.ones((3, 3))), r"omega_mat must be skew-symmetric .* by 2\.0e\+00"),
        (lambda: ml.is_rotation(np.eye(4)), r"R must have shape \(\.\.\., 3, 3\)"),
        (
            lambda: ml.rotation_inverse(2 * np.eye(3)),
            r"R_ab must be a rotation matrix: R_ab\^T R_ab differs from I by 3\.0e\+00",
        ),
        (lambda: ml.rotation_inverse(np.diag([1.0, 1, -1])), "determinant -1.*a reflection"),
        (lambda: ml.rotation_inverse(np.stack([np.eye(3), 2 * np.eye(3)])), r"at index 1"),
        (lambda: ml.project_to_so3([[1, 2], [3, 4]]), r"M must have shape"),
        (lambda: ml.distance_to_so3(np.full((3, 3), np.inf)), "M must be finite"),
        (lambda: ml.normalize([0, 0, 0]), "v must be a nonzero vector; got the zero vector"),
        (lambda: ml.normalize(3.0), "v must have shape"),
    ],
)
def test_bad_input_is_named_and_explained(call, match):
    with pytest.raises(ValueError, match=match):
        call()
