"""Angular velocity of a rotating frame from R(t) and its derivative (section 1.6).

For a frame {b} with orientation R = R_sb(t), the derivative satisfies
R_dot = [omega_s] R = R [omega_b]: the angular velocity omega_s is expressed in the fixed frame
{s}, omega_b = R^T omega_s in the body frame {b}.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._kernels import unskew3
from ._validation import TOLERANCE, as_array, as_rotation, as_so3_matrix


def spatial_angular_velocity(R: ArrayLike, R_dot: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""omega_s, the angular velocity in the fixed frame: [omega_s] = R_dot R^{-1} = R_dot R^T.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        The orientation R_sb.
    R_dot : array_like, shape (..., 3, 3)
        Its time derivative.
    tol : float
        Tolerance of the rotation check and of the skew-symmetry of R_dot R^T.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``R`` is not a rotation, or ``R_dot R^T`` is not skew-symmetric (then ``R_dot`` is
        not the derivative of a rotation through ``R``).

    Examples
    --------
    A frame spinning at 2 rad/s about z, at the instant R = I:

    >>> spatial_angular_velocity(np.eye(3), [[0, -2, 0], [2, 0, 0], [0, 0, 0]])
    array([0., 0., 2.])
    """
    Rm = as_rotation(R, "R", tol)
    dR = as_array(R_dot, "R_dot", (3, 3))
    return unskew3(as_so3_matrix(dR @ np.swapaxes(Rm, -1, -2), "R_dot R^T", tol))


def body_angular_velocity(R: ArrayLike, R_dot: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""omega_b, the angular velocity in the body frame: [omega_b] = R^{-1} R_dot = R^T R_dot.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    R_dot : array_like, shape (..., 3, 3)
    tol : float

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``R`` is not a rotation, or ``R^T R_dot`` is not skew-symmetric.

    Examples
    --------
    The same motion seen from a body frame turned by 90 degrees about x (omega_b = R^T omega_s):

    >>> R = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
    >>> R_dot = np.array([[0, -2, 0], [2, 0, 0], [0, 0, 0]]) @ R
    >>> body_angular_velocity(R, R_dot)
    array([0., 2., 0.])
    """
    Rm = as_rotation(R, "R", tol)
    dR = as_array(R_dot, "R_dot", (3, 3))
    return unskew3(as_so3_matrix(np.swapaxes(Rm, -1, -2) @ dR, "R^T R_dot", tol))
