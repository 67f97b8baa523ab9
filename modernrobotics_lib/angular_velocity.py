"""Angular velocity of a rotating frame from R(t) and its derivative (section 1.6).

For a frame {b} with orientation R_sb(t), the derivative satisfies
R_sb_dot = [omega_s] R_sb = R_sb [omega_b]: the angular velocity omega_s is expressed in the
fixed frame {s}, omega_b = R^T omega_s in the body frame {b}.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._kernels import unskew3
from ._validation import TOLERANCE, as_array, as_rotation, as_so3_matrix


def spatial_angular_velocity(
    R_sb: ArrayLike, R_sb_dot: ArrayLike, tol: float = TOLERANCE
) -> np.ndarray:
    r"""omega_s, the angular velocity in the fixed frame: [omega_s] = R_sb_dot R_sb^T.

    Parameters
    ----------
    R_sb : array_like, shape (..., 3, 3)
        The orientation of {b} in the fixed frame {s}.
    R_sb_dot : array_like, shape (..., 3, 3)
        Its time derivative.
    tol : float
        Tolerance of the rotation check and of the skew-symmetry of R_sb_dot R_sb^T.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``R_sb`` is not a rotation, or ``R_sb_dot R_sb^T`` is not skew-symmetric (then
        ``R_sb_dot`` is not the derivative of a rotation through ``R_sb``).

    Examples
    --------
    A frame spinning at 2 rad/s about z, at the instant R_sb = I:

    >>> spatial_angular_velocity(np.eye(3), [[0, -2, 0], [2, 0, 0], [0, 0, 0]])
    array([0., 0., 2.])
    """
    Rm = as_rotation(R_sb, "R_sb", tol)
    dR = as_array(R_sb_dot, "R_sb_dot", (3, 3))
    return unskew3(as_so3_matrix(dR @ np.swapaxes(Rm, -1, -2), "R_sb_dot R_sb^T", tol))


def body_angular_velocity(
    R_sb: ArrayLike, R_sb_dot: ArrayLike, tol: float = TOLERANCE
) -> np.ndarray:
    r"""omega_b, the angular velocity in the body frame: [omega_b] = R_sb^T R_sb_dot.

    Parameters
    ----------
    R_sb : array_like, shape (..., 3, 3)
        The orientation of {b} in the fixed frame {s}.
    R_sb_dot : array_like, shape (..., 3, 3)
        Its time derivative.
    tol : float

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``R_sb`` is not a rotation, or ``R_sb^T R_sb_dot`` is not skew-symmetric.

    Examples
    --------
    The same motion seen from a body frame turned by 90 degrees about x
    (omega_b = R_sb^T omega_s):

    >>> R_sb = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
    >>> R_sb_dot = np.array([[0, -2, 0], [2, 0, 0], [0, 0, 0]]) @ R_sb
    >>> body_angular_velocity(R_sb, R_sb_dot)
    array([0., 2., 0.])
    """
    Rm = as_rotation(R_sb, "R_sb", tol)
    dR = as_array(R_sb_dot, "R_sb_dot", (3, 3))
    return unskew3(as_so3_matrix(np.swapaxes(Rm, -1, -2) @ dR, "R_sb^T R_sb_dot", tol))
