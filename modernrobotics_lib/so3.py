"""Rotation matrices, SO(3), and skew-symmetric matrices, so(3) (sections 1.5 and 1.6).

SO(3) is the group of real 3x3 matrices with R^T R = I and det R = 1. Frames follow the
subscript-cancellation rule: R_ab R_bc = R_ac and R_ab p_b = p_a.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._kernels import skew3, unskew3
from ._validation import (
    TOLERANCE,
    as_array,
    as_nonzero_vector,
    as_rotation,
    as_so3_matrix,
    determinant3,
    in_so3,
)


def normalize(v: ArrayLike) -> np.ndarray:
    r"""The unit vector v / ||v|| of a nonzero vector of any length.

    Parameters
    ----------
    v : array_like, shape (..., n)

    Returns
    -------
    ndarray, shape (..., n)

    Raises
    ------
    ValueError
        If ``v`` is not finite or is the zero vector.

    Examples
    --------
    >>> normalize([3, 0, 4])
    array([0.6, 0. , 0.8])
    """
    try:
        size = np.shape(v)[-1]
    except (ValueError, IndexError):
        size = 3  # not a vector: let the check below say what was received
    a = as_nonzero_vector(v, "v", size=size)
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def skew(omega: ArrayLike) -> np.ndarray:
    r"""The skew-symmetric matrix [omega] of a 3-vector, so that [omega] x = omega x x.

    .. math::
        [\omega] = \begin{bmatrix} 0 & -\omega_3 & \omega_2 \\ \omega_3 & 0 & -\omega_1 \\
        -\omega_2 & \omega_1 & 0 \end{bmatrix} \in so(3)

    Parameters
    ----------
    omega : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``omega`` is not a finite (..., 3) array.

    Examples
    --------
    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    w = as_array(omega, "omega", (3,))
    return skew3(w)


def unskew(omega_mat: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The 3-vector omega of a skew-symmetric matrix [omega] (the inverse of :func:`skew`).

    Parameters
    ----------
    omega_mat : array_like, shape (..., 3, 3)
        Skew-symmetric within ``tol``.
    tol : float
        Largest accepted element of ``omega_mat + omega_mat^T``.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``omega_mat`` is not a finite (..., 3, 3) skew-symmetric array.

    Examples
    --------
    >>> unskew([[0, -3, 2], [3, 0, -1], [-2, 1, 0]])
    array([1., 2., 3.])
    """
    m = as_so3_matrix(omega_mat, "omega_mat", tol)
    return unskew3(m)


def is_rotation(R: ArrayLike, tol: float = TOLERANCE) -> bool | np.ndarray:
    r"""Whether ``R`` is in SO(3): R^T R = I within ``tol`` (largest element) and det R > 0.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    tol : float

    Returns
    -------
    bool, or bool ndarray of shape (...) for a stack.

    Raises
    ------
    ValueError
        If ``R`` is not a finite (..., 3, 3) array.

    Examples
    --------
    >>> is_rotation([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    True
    >>> is_rotation(-np.eye(3))
    False
    """
    ok = in_so3(as_array(R, "R", (3, 3)), tol)
    return bool(ok) if ok.ndim == 0 else ok


def rotation_inverse(R_ab: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The inverse of a rotation matrix, its transpose: R_ab^{-1} = R_ab^T = R_ba.

    Parameters
    ----------
    R_ab : array_like, shape (..., 3, 3)
        Rotation matrices (the orientation of {b} in {a}), within ``tol``.
    tol : float
        Tolerance of the rotation check.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``R_ab`` is not a stack of rotation matrices.

    Examples
    --------
    >>> rotation_inverse([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    array([[ 0.,  1.,  0.],
           [-1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return np.swapaxes(as_rotation(R_ab, "R_ab", tol), -1, -2).copy()


def project_to_so3(M: ArrayLike) -> np.ndarray:
    r"""The rotation matrix closest to ``M`` in the Frobenius norm.

    With the SVD M = U S V^T, the projection is U V^T, with the sign of the last column of U
    flipped when det(U V^T) = -1 so that the result is a rotation, not a reflection.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 3, 3), in SO(3).

    Raises
    ------
    ValueError
        If ``M`` is not a finite (..., 3, 3) array.

    Examples
    --------
    >>> R = project_to_so3([[0.675, 0.150, 0.720], [0.370, 0.771, -0.511],
    ...                     [-0.630, 0.619, 0.472]])
    >>> bool(is_rotation(R))
    True
    """
    a = as_array(M, "M", (3, 3))
    U, _, Vt = np.linalg.svd(a)
    flip = np.linalg.det(U @ Vt) < 0
    U[flip, :, 2] *= -1
    return U @ Vt


def distance_to_so3(M: ArrayLike) -> float | np.ndarray:
    r"""A measure of how far ``M`` is from SO(3): ||M^T M - I||_F, or +inf when det M <= 0.

    This is the measure of the book's library (DistanceToSO3), for which a rotation gives 0.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)

    Returns
    -------
    float, or ndarray of shape (...) for a stack.

    Raises
    ------
    ValueError
        If ``M`` is not a finite (..., 3, 3) array.

    Examples
    --------
    >>> distance_to_so3(np.eye(3))
    0.0
    """
    a = as_array(M, "M", (3, 3))
    gram = np.swapaxes(a, -1, -2) @ a - np.eye(3)
    d = np.where(determinant3(a) > 0, np.linalg.norm(gram, axis=(-2, -1)), np.inf)
    return float(d) if d.ndim == 0 else d
