"""The book's names: a facade with the functions of Modern Robotics' Python library.

Code written for ``modern_robotics`` 1.1.1 runs unchanged with
``from modernrobotics_lib import mr``: same names, signatures and return conventions, on top of
this library's primary API. Each function only delegates. Differences from the original, all
on purpose: inputs are validated (a clear ``ValueError`` instead of NaN or a silently wrong
result), the logarithms are right near theta = pi, small angles are not rounded to zero by an
absolute 1e-6 test, the matrix functions accept stacks (..., 3, 3) / (..., 4, 4) / (..., 6),
and DistanceToSO3/DistanceToSE3 return inf (not 1e9) for a matrix with det <= 0.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import rotation_exp, se3, so3, twists
from ._validation import TOLERANCE, as_scalar

# The book's library judges membership on the Frobenius distance, with this threshold.
_MEMBERSHIP_THRESHOLD = 1e-3


def NearZero(z: float) -> bool:
    """Whether |z| is below the book's "near zero", 1e-6 (the library's TOLERANCE)."""
    return abs(as_scalar(z, "z")) < TOLERANCE


def Normalize(V: ArrayLike) -> np.ndarray:
    """V / ||V||."""
    return so3.normalize(V)


def RotInv(R: ArrayLike) -> np.ndarray:
    """The inverse R^T of a rotation matrix."""
    return so3.rotation_inverse(R)


def VecToso3(omg: ArrayLike) -> np.ndarray:
    """The 3x3 skew-symmetric matrix [omg]."""
    return so3.skew(omg)


def so3ToVec(so3mat: ArrayLike) -> np.ndarray:
    """The 3-vector of a skew-symmetric matrix."""
    return so3.unskew(so3mat)


def AxisAng3(expc3: ArrayLike) -> tuple[np.ndarray, float]:
    """(omghat, theta) of exponential coordinates omghat * theta."""
    return rotation_exp.axis_angle_from_exp_coords(expc3)


def MatrixExp3(so3mat: ArrayLike) -> np.ndarray:
    """The rotation matrix e^{[omghat] theta} of an so(3) matrix [omghat] theta."""
    return rotation_exp.rotation_from_exp_coords(so3.unskew(so3mat))


def MatrixLog3(R: ArrayLike) -> np.ndarray:
    """The so(3) matrix [omghat] theta (not [omghat]) of a rotation matrix, theta in [0, pi]."""
    return so3.skew(rotation_exp.exp_coords_from_rotation(R))


def RpToTrans(R: ArrayLike, p: ArrayLike) -> np.ndarray:
    """The transform [[R, p], [0, 1]]."""
    return se3.rp_to_transform(R, p)


def TransToRp(T: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """(R, p) of a transform."""
    return se3.transform_to_rp(T)


def TransInv(T: ArrayLike) -> np.ndarray:
    """The inverse [[R^T, -R^T p], [0, 1]] of a transform."""
    return se3.transform_inverse(T)


def VecTose3(V: ArrayLike) -> np.ndarray:
    """The 4x4 se(3) matrix of a 6-vector twist (omega, v)."""
    return twists.twist_to_se3(V)


def se3ToVec(se3mat: ArrayLike) -> np.ndarray:
    """The 6-vector (omega, v) of an se(3) matrix."""
    return twists.se3_to_twist(se3mat)


def Adjoint(T: ArrayLike) -> np.ndarray:
    """The 6x6 adjoint representation [Ad_T] of a transform."""
    return twists.adjoint(T)


def ScrewToAxis(q: ArrayLike, s: ArrayLike, h: ArrayLike) -> np.ndarray:
    """The screw axis (s, -s x q + h s) through q along the unit s with pitch h."""
    return twists.screw_axis(q, s, h)


def AxisAng6(expc6: ArrayLike) -> tuple[np.ndarray, float]:
    """(S, theta) of exponential coordinates S theta."""
    return twists.screw_axis_angle_from_exp_coords(expc6)


def MatrixExp6(se3mat: ArrayLike) -> np.ndarray:
    """The transform e^{[S] theta} of an se(3) matrix [S] theta."""
    return twists.transform_from_exp_coords(twists.se3_to_twist(se3mat))


def MatrixLog6(T: ArrayLike) -> np.ndarray:
    """The se(3) matrix [S] theta of a transform, theta in [0, pi]."""
    return twists.twist_to_se3(twists.exp_coords_from_transform(T))


def ProjectToSO3(mat: ArrayLike) -> np.ndarray:
    """The rotation matrix closest to mat."""
    return so3.project_to_so3(mat)


def ProjectToSE3(mat: ArrayLike) -> np.ndarray:
    """The transform closest to mat."""
    return se3.project_to_se3(mat)


def DistanceToSO3(mat: ArrayLike) -> float | np.ndarray:
    """||mat^T mat - I||_F, or inf when det(mat) <= 0."""
    return so3.distance_to_so3(mat)


def DistanceToSE3(mat: ArrayLike) -> float | np.ndarray:
    """The book's distance of a 4x4 matrix from SE(3), or inf when det(R) <= 0."""
    return se3.distance_to_se3(mat)


def TestIfSO3(mat: ArrayLike) -> bool | np.ndarray:
    """Whether DistanceToSO3(mat) < 1e-3."""
    return _below_threshold(so3.distance_to_so3(mat))


def TestIfSE3(mat: ArrayLike) -> bool | np.ndarray:
    """Whether DistanceToSE3(mat) < 1e-3."""
    return _below_threshold(se3.distance_to_se3(mat))


def _below_threshold(d: float | np.ndarray) -> bool | np.ndarray:
    ok = np.asarray(d) < _MEMBERSHIP_THRESHOLD
    return bool(ok) if ok.ndim == 0 else ok
