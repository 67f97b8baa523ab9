"""Homogeneous transformation matrices, SE(3) (section 1.8).

T = [[R, p], [0, 1]] with R in SO(3) and p in R^3. Frames follow the subscript-cancellation
rule: T_ab T_bc = T_ac, and T_ab applied to a point p_b gives p_a.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._kernels import invert_transform, matvec
from ._validation import (
    TOLERANCE,
    as_array,
    as_rotation,
    as_transform,
    determinant3,
    in_se3,
)
from .so3 import project_to_so3


def rp_to_transform(R_ab: ArrayLike, p_ab: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The transform T_ab = [[R_ab, p_ab], [0, 1]] from a rotation and a position.

    Parameters
    ----------
    R_ab : array_like, shape (..., 3, 3)
        Rotation matrices: the orientation of {b} in {a}.
    p_ab : array_like, shape (..., 3)
        Positions of the origin of {b} in {a}, broadcast against ``R_ab``.
    tol : float
        Tolerance of the rotation check.

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Raises
    ------
    ValueError
        If ``R_ab`` is not a rotation or ``p_ab`` not a finite 3-vector, or their batches
        disagree.

    Examples
    --------
    >>> rp_to_transform(np.eye(3), [1, 2, 3])
    array([[1., 0., 0., 1.],
           [0., 1., 0., 2.],
           [0., 0., 1., 3.],
           [0., 0., 0., 1.]])
    """
    R = as_rotation(R_ab, "R_ab", tol)
    p = as_array(p_ab, "p_ab", (3,))
    try:
        batch = np.broadcast_shapes(R.shape[:-2], p.shape[:-1])
    except ValueError:
        raise ValueError(
            f"R_ab and p_ab must have matching batch shapes; got R_ab of shape {R.shape} "
            f"and p_ab of shape {p.shape}"
        ) from None
    return _rp_to_transform(R, p, batch)


def _rp_to_transform(R: np.ndarray, p: np.ndarray, batch: tuple[int, ...]) -> np.ndarray:
    T = np.zeros(batch + (4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = p
    T[..., 3, 3] = 1.0
    return T


def transform_to_rp(T_ab: ArrayLike, tol: float = TOLERANCE) -> tuple[np.ndarray, np.ndarray]:
    r"""Split a transform T_ab = [[R_ab, p_ab], [0, 1]] into R_ab and p_ab.

    Parameters
    ----------
    T_ab : array_like, shape (..., 4, 4)
        The configuration of {b} in {a}.
    tol : float
        Tolerance of the SE(3) check.

    Returns
    -------
    R_ab : ndarray, shape (..., 3, 3)
    p_ab : ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``T_ab`` is not in SE(3) within ``tol``.

    Examples
    --------
    >>> R, p = transform_to_rp([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]])
    >>> p
    array([0., 0., 3.])
    """
    T = as_transform(T_ab, "T_ab", tol)
    return T[..., :3, :3].copy(), T[..., :3, 3].copy()


def transform_inverse(T_ab: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The inverse of a transform, without a general matrix inverse.

    .. math::
        T_{ab}^{-1} = \begin{bmatrix} R_{ab}^T & -R_{ab}^T p_{ab} \\ 0 & 1 \end{bmatrix}
        = T_{ba}

    Parameters
    ----------
    T_ab : array_like, shape (..., 4, 4)
        The configuration of {b} in {a}.
    tol : float
        Tolerance of the SE(3) check.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        T_ba.

    Raises
    ------
    ValueError
        If ``T_ab`` is not in SE(3) within ``tol``.

    Examples
    --------
    >>> T_ab = np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]])
    >>> T_ba = transform_inverse(T_ab)
    >>> T_ba[:3, 3] + 0.0
    array([ 0., -3.,  0.])
    >>> np.allclose(T_ba @ T_ab, np.eye(4))
    True
    """
    return invert_transform(as_transform(T_ab, "T_ab", tol))


def is_transform(T: ArrayLike, tol: float = TOLERANCE) -> bool | np.ndarray:
    r"""Whether ``T`` is in SE(3): last row (0, 0, 0, 1) and rotation part in SO(3), within ``tol``.

    Parameters
    ----------
    T : array_like, shape (..., 4, 4)
    tol : float

    Returns
    -------
    bool, or bool ndarray of shape (...) for a stack.

    Raises
    ------
    ValueError
        If ``T`` is not a finite (..., 4, 4) array.

    Examples
    --------
    >>> is_transform(np.eye(4))
    True
    """
    ok = in_se3(as_array(T, "T", (4, 4)), tol)
    return bool(ok) if ok.ndim == 0 else ok


def project_to_se3(M: ArrayLike) -> np.ndarray:
    r"""The transform closest to ``M``: its 3x3 block projected onto SO(3), its p kept.

    Parameters
    ----------
    M : array_like, shape (..., 4, 4)

    Returns
    -------
    ndarray, shape (..., 4, 4), in SE(3).

    Raises
    ------
    ValueError
        If ``M`` is not a finite (..., 4, 4) array.

    Examples
    --------
    >>> bool(is_transform(project_to_se3(np.diag([1.01, 0.98, 1.0, 1.0]))))
    True
    """
    a = as_array(M, "M", (4, 4))
    return _rp_to_transform(project_to_so3(a[..., :3, :3]), a[..., :3, 3], a.shape[:-2])


def distance_to_se3(M: ArrayLike) -> float | np.ndarray:
    r"""How far ``M`` is from SE(3), the measure of the book's library (DistanceToSE3).

    The Frobenius norm of [[R^T R, 0], [m_4]] - I, with R the 3x3 block and m_4 the last row
    of ``M``; +inf when det R <= 0.

    Parameters
    ----------
    M : array_like, shape (..., 4, 4)

    Returns
    -------
    float, or ndarray of shape (...) for a stack.

    Raises
    ------
    ValueError
        If ``M`` is not a finite (..., 4, 4) array.

    Examples
    --------
    >>> distance_to_se3(np.eye(4))
    0.0
    """
    a = as_array(M, "M", (4, 4))
    R = a[..., :3, :3]
    diff = np.zeros(a.shape)
    diff[..., :3, :3] = np.swapaxes(R, -1, -2) @ R
    diff[..., 3, :] = a[..., 3, :]
    diff -= np.eye(4)
    d = np.where(determinant3(R) > 0, np.linalg.norm(diff, axis=(-2, -1)), np.inf)
    return float(d) if d.ndim == 0 else d


def transform_point(T_ab: ArrayLike, p_b: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""A point's coordinates in {a} from its coordinates in {b}: p_a = R_ab p_b + p_ab.

    Parameters
    ----------
    T_ab : array_like, shape (..., 4, 4)
        The configuration of {b} in {a}.
    p_b : array_like, shape (..., 3)
        Points in {b}, broadcast against ``T_ab``.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``T_ab`` is not in SE(3) or ``p_b`` not a finite 3-vector.

    Examples
    --------
    >>> transform_point([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]], [1, 2, 0])
    array([1., 0., 5.])
    """
    T = as_transform(T_ab, "T_ab", tol)
    p = as_array(p_b, "p_b", (3,))
    return matvec(T[..., :3, :3], p) + T[..., :3, 3]


def transform_vector(T_ab: ArrayLike, v_b: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""A free vector (a direction, a velocity) in {a} from {b}: v_a = R_ab v_b, no translation.

    In homogeneous coordinates a free vector has a last coordinate of 0, so p_ab drops out.

    Parameters
    ----------
    T_ab : array_like, shape (..., 4, 4)
    v_b : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``T_ab`` is not in SE(3) or ``v_b`` not a finite 3-vector.

    Examples
    --------
    >>> transform_vector([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]], [1, 2, 0])
    array([1., 0., 2.])
    """
    T = as_transform(T_ab, "T_ab", tol)
    v = as_array(v_b, "v_b", (3,))
    return matvec(T[..., :3, :3], v)
