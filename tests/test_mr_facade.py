"""The facade `modernrobotics_lib.mr`: the book's names, agreeing with modern_robotics 1.1.1 where
that library is accurate (differential test on random inputs away from its failure bands), and
right where it is not."""

import warnings

import modern_robotics as book
import numpy as np
import pytest

import modernrobotics_lib as ml
from modernrobotics_lib import mr

NAMES = [
    "NearZero",
    "Normalize",
    "RotInv",
    "VecToso3",
    "so3ToVec",
    "AxisAng3",
    "MatrixExp3",
    "MatrixLog3",
    "RpToTrans",
    "TransToRp",
    "TransInv",
    "VecTose3",
    "se3ToVec",
    "Adjoint",
    "ScrewToAxis",
    "AxisAng6",
    "MatrixExp6",
    "MatrixLog6",
    "ProjectToSO3",
    "ProjectToSE3",
    "DistanceToSO3",
    "DistanceToSE3",
    "TestIfSO3",
    "TestIfSE3",
]

rng = np.random.default_rng(11)
# Away from the book's failure bands: angles in [0.01, pi - 0.01].
axes = rng.normal(size=(50, 3))
axes /= np.linalg.norm(axes, axis=1, keepdims=True)
thetas = rng.uniform(0.01, np.pi - 0.01, 50)
W = axes * thetas[:, None]
X = np.concatenate([W, rng.normal(size=(50, 3))], axis=1)
RS = ml.rotation_from_exp_coords(W)
TS = ml.transform_from_exp_coords(X)
NOISY = RS + 1e-2 * rng.normal(size=RS.shape)
NOISY4 = np.concatenate(
    [np.concatenate([NOISY, X[:, 3:, None]], 2), np.tile([[[0, 0, 0, 1.0]]], (50, 1, 1))], 1
)


def same(a, b, atol=1e-9):
    if isinstance(a, tuple):
        assert isinstance(b, tuple) and len(a) == len(b)
        for x, y in zip(a, b):
            same(x, y, atol)
    else:
        np.testing.assert_allclose(np.asarray(a, float), np.asarray(b, float), atol=atol, rtol=0)


def test_every_name_is_there():
    missing = [n for n in NAMES if not callable(getattr(mr, n, None))]
    assert not missing


CASES = [
    ("NearZero", lambda i: (1e-7 * (i % 3 - 1) + (i % 2) * 1e-3,)),
    ("Normalize", lambda i: (X[i],)),
    ("RotInv", lambda i: (RS[i],)),
    ("VecToso3", lambda i: (W[i],)),
    ("so3ToVec", lambda i: (book.VecToso3(W[i]),)),
    ("AxisAng3", lambda i: (W[i],)),
    ("MatrixExp3", lambda i: (book.VecToso3(W[i]),)),
    ("MatrixLog3", lambda i: (RS[i],)),
    ("RpToTrans", lambda i: (RS[i], X[i, 3:])),
    ("TransToRp", lambda i: (TS[i],)),
    ("TransInv", lambda i: (TS[i],)),
    ("VecTose3", lambda i: (X[i],)),
    ("se3ToVec", lambda i: (book.VecTose3(X[i]),)),
    ("Adjoint", lambda i: (TS[i],)),
    ("ScrewToAxis", lambda i: (X[i, 3:], axes[i], thetas[i] - 1)),
    ("AxisAng6", lambda i: (X[i],)),
    ("MatrixExp6", lambda i: (book.VecTose3(X[i]),)),
    ("MatrixLog6", lambda i: (TS[i],)),
    ("ProjectToSO3", lambda i: (NOISY[i],)),
    ("ProjectToSE3", lambda i: (NOISY4[i],)),
    ("DistanceToSO3", lambda i: (NOISY[i],)),
    ("DistanceToSE3", lambda i: (NOISY4[i],)),
    ("TestIfSO3", lambda i: (RS[i] + 1e-4 * (i % 2),)),
    ("TestIfSE3", lambda i: (TS[i],)),
]


@pytest.mark.parametrize("name, args", CASES, ids=[c[0] for c in CASES])
def test_agrees_with_modern_robotics(name, args):
    for i in range(50):
        same(getattr(mr, name)(*args(i)), getattr(book, name)(*args(i)))


def test_names_covered_by_the_differential_test():
    assert sorted(c[0] for c in CASES) == sorted(NAMES)


@pytest.mark.parametrize("axis", [[1, 2, 2], [0.6, 0.8, 0], [0.36, 0.48, 0.8]])
def test_right_where_the_book_is_wrong_near_pi(axis):
    axis = np.array(axis, float) / np.linalg.norm(axis)
    for theta in (np.pi - 1e-7, np.pi - 1e-6):
        R = ml.rotation_from_axis_angle(axis, theta)
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            book_error = np.abs(book.MatrixExp3(book.MatrixLog3(R)) - R).max()
        assert not book_error < 1e-4  # the book's library fails (or is NaN) here
        assert np.abs(mr.MatrixExp3(mr.MatrixLog3(R)) - R).max() < 1e-14
        T = ml.rp_to_transform(R, [1, 2, 3])
        assert np.abs(mr.MatrixExp6(mr.MatrixLog6(T)) - T).max() < 1e-14


def test_tiny_angles_are_kept():
    so3mat = mr.VecToso3([1e-8, 0, 0])
    assert mr.MatrixExp3(so3mat)[2, 1] == pytest.approx(1e-8)
    assert book.MatrixExp3(so3mat)[2, 1] == 0.0  # the book rounds to the identity


def test_the_facade_takes_stacks():
    assert mr.MatrixExp3(ml.skew(W)).shape == (50, 3, 3)
    np.testing.assert_allclose(mr.MatrixExp3(ml.skew(W)), RS, atol=1e-15)
    assert mr.MatrixLog6(TS).shape == (50, 4, 4)
    assert mr.Adjoint(TS).shape == (50, 6, 6)
    assert mr.TestIfSO3(RS).all()


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: mr.Normalize([0, 0, 0]), "nonzero vector"),
        (lambda: mr.AxisAng3([0, 0, 0]), "nonzero vector"),
        (lambda: mr.AxisAng6(np.zeros(6)), "nonzero vector"),
        (lambda: mr.MatrixExp3(np.ones((3, 3))), "skew-symmetric"),
        (lambda: mr.MatrixLog3(np.ones((3, 3))), "rotation matrix"),
        (lambda: mr.TransInv(np.ones((4, 4))), "transformation matrix"),
        (lambda: mr.MatrixExp6(np.eye(4)), r"se\(3\)"),
        (lambda: mr.RpToTrans(np.eye(3), [1, 2]), "p_ab must have shape"),
        (lambda: mr.NearZero("x"), "z must be a real number"),
    ],
)
def test_the_facade_validates(call, match):
    with pytest.raises(ValueError, match=match):
        call()
