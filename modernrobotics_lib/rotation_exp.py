"""Exponential coordinates of rotation: Rodrigues' formula and the matrix logarithm (section 1.7).

A rotation by theta about the unit axis omega_hat has exponential coordinates omega_hat * theta
(a 3-vector). The exponential maps them to R in SO(3); the logarithm maps R back, with theta in
[0, pi]. Both are vectorised over leading dimensions and accurate to a few units in the last
place at every angle, including theta -> 0 and theta = pi (where omega_hat and -omega_hat are
both valid logarithms).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._elementwise import (
    arctan2,
    assemble,
    blockwise,
    components,
    cos,
    dot,
    matrix_entries,
    safe_ratio,
    sinc,
    sqrt,
    stack,
    where,
)
from ._validation import TOLERANCE, as_angles, as_array, as_nonzero_vector, as_rotation, as_unit_vector
from .so3 import skew_part


def exp_so3(omega_theta: ArrayLike) -> np.ndarray:
    r"""The rotation matrix of exponential coordinates omega_hat * theta (Rodrigues' formula).

    .. math::
        e^{[\hat\omega]\theta} = I + \sin\theta\,[\hat\omega] + (1 - \cos\theta)[\hat\omega]^2

    computed as :math:`\cos\theta\,I + \frac{\sin\theta}{\theta}[w] +
    \frac{1-\cos\theta}{\theta^2} w w^T` for :math:`w = \hat\omega\theta`, with the ratios
    evaluated through :math:`\sin(\theta/2)` so that they stay exact as theta -> 0.

    Parameters
    ----------
    omega_theta : array_like, shape (..., 3)
        Exponential coordinates; the zero vector gives the identity.

    Returns
    -------
    ndarray, shape (..., 3, 3), in SO(3).

    Raises
    ------
    ValueError
        If ``omega_theta`` is not a finite (..., 3) array.

    See Also
    --------
    rodrigues : the same from a unit axis and an angle.
    log_so3 : the inverse.

    Examples
    --------
    >>> np.round(exp_so3([0, 0, np.pi / 2]), 12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _exp_so3(as_array(omega_theta, "omega_theta", (3,)))


def _exp_so3(w: np.ndarray) -> np.ndarray:
    return blockwise(_exp_so3_block, w, 1, (3, 3))


def _exp_so3_block(w: np.ndarray) -> np.ndarray:
    return assemble(rotation_entries(components(w)), w.shape[:-1], (3, 3))


def rotation_entries(w) -> list:
    """The row-major entries of e^{[w]} for exponential coordinates given as components."""
    x, y, z = w
    t2 = x * x + y * y + z * z
    half = 0.5 * sqrt(t2)
    sinc_half = sinc(half)               # sin(theta/2) / (theta/2)
    a = sinc_half * cos(half)            # sin(theta) / theta
    b = 0.5 * sinc_half * sinc_half      # (1 - cos(theta)) / theta^2, without cancellation
    c = 1.0 - b * t2                     # cos(theta)
    bx, by, bz = b * x, b * y, b * z
    bxy, bxz, byz = bx * y, bx * z, by * z
    ax, ay, az = a * x, a * y, a * z
    return [c + bx * x, bxy - az, bxz + ay,
            bxy + az, c + by * y, byz - ax,
            bxz - ay, byz + ax, c + bz * z]


def rodrigues(omega_hat: ArrayLike, theta: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""Rot(omega_hat, theta): the rotation by ``theta`` radians about the unit axis ``omega_hat``.

    .. math::
        \mathrm{Rot}(\hat\omega, \theta) = e^{[\hat\omega]\theta}
        = I + \sin\theta\,[\hat\omega] + (1 - \cos\theta)[\hat\omega]^2

    Parameters
    ----------
    omega_hat : array_like, shape (..., 3)
        Unit rotation axes (norm 1 within 1e-6).
    theta : float or array_like, shape (...)
        Angles in radians, broadcast against the axes.
    tol : float
        Largest accepted | ||omega_hat|| - 1 |. Loosen it for published, rounded axes.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``omega_hat`` is not a unit vector or ``theta`` is not finite.

    Examples
    --------
    Modern Robotics, Example 3.12: 30 degrees about (0, 0.866, 0.5) = (0, sqrt(3)/2, 1/2).

    >>> np.round(rodrigues([0, np.sqrt(3) / 2, 0.5], np.pi / 6), 3)
    array([[ 0.866, -0.25 ,  0.433],
           [ 0.25 ,  0.967,  0.058],
           [-0.433,  0.058,  0.9  ]])
    """
    w = as_unit_vector(omega_hat, "omega_hat", tol=tol)
    t = as_angles(theta, "theta")
    return _exp_so3(w * t[..., None])


def log_so3(R: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The exponential coordinates omega_hat * theta of a rotation, with theta in [0, pi].

    theta = atan2(||w||, (tr R - 1) / 2), where w = vee(R - R^T) / 2 = sin(theta) omega_hat.
    Where sin(theta) is small near theta = pi, the axis comes instead from the symmetric part,
    (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) omega_hat omega_hat^T, with the sign that
    agrees with w; at theta = pi exactly both signs are valid and one is returned.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (R^T R = I within ``tol``, det R = 1).
    tol : float

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``R`` is not a stack of rotation matrices.

    See Also
    --------
    exp_so3 : the inverse.
    axis_angle : split the result into omega_hat and theta.

    Examples
    --------
    >>> log_so3([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    array([1.20919958, 1.20919958, 1.20919958])
    """
    return _log_so3(as_rotation(R, "R", tol))


def _log_so3(R: np.ndarray) -> np.ndarray:
    return blockwise(_log_so3_block, R, 2, (3,))


def _log_so3_block(R: np.ndarray) -> np.ndarray:
    return stack([log_entries(matrix_entries(R))], R.shape[:-2])


def log_entries(r: list) -> tuple:
    """omega_hat * theta, as components, from the row-major entries r of rotation matrices."""
    sin_axis = skew_part(r)                                # sin(theta) * omega_hat
    s = sqrt(dot(sin_axis, sin_axis))
    c = 0.5 * (r[0] + r[4] + r[8] - 1.0)
    theta = arctan2(s, c)
    ratio = safe_ratio(theta, s, 1.0)                     # theta / sin(theta)
    near_pi = c < 0
    if not (near_pi if isinstance(near_pi, bool) else near_pi.any()):
        return tuple(ratio * k for k in sin_axis)
    axis = _axis_near_pi(r, sin_axis, c)
    return tuple(where(near_pi, theta * u, ratio * k) for u, k in zip(axis, sin_axis))


def _axis_near_pi(r: list, sin_axis: tuple, c) -> tuple:
    """The unit axis of rotations with theta > pi/2, from their symmetric part.

    (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) omega_hat omega_hat^T: its column with the
    largest diagonal entry is the best conditioned; the sign is that of sin(theta) omega_hat.
    """
    d0, d1, d2 = r[0] - c, r[4] - c, r[8] - c
    b01, b02, b12 = 0.5 * (r[1] + r[3]), 0.5 * (r[2] + r[6]), 0.5 * (r[5] + r[7])
    use0 = (d0 >= d1) & (d0 >= d2)
    use1 = (d1 > d0) & (d1 >= d2)
    col = tuple(where(use0, e0, where(use1, e1, e2))
                for e0, e1, e2 in ((d0, b01, b02), (b01, d1, b12), (b02, b12, d2)))
    norm = sqrt(dot(col, col))
    norm = where(norm > 0, norm, 1.0)                     # 0 only where the branch is unused
    sign = where(dot(col, sin_axis) < 0, -1.0, 1.0) / norm
    return tuple(sign * k for k in col)


def axis_angle(omega_theta: ArrayLike) -> tuple[np.ndarray, np.ndarray | float]:
    r"""Split exponential coordinates omega_hat * theta into the unit axis and the angle.

    theta = ||omega_theta|| and omega_hat = omega_theta / theta.

    Parameters
    ----------
    omega_theta : array_like, shape (..., 3)
        Nonzero exponential coordinates (the axis of the zero rotation is undefined).

    Returns
    -------
    omega_hat : ndarray, shape (..., 3)
    theta : float, or ndarray of shape (...) for a stack.

    Raises
    ------
    ValueError
        If ``omega_theta`` is not finite, of shape (..., 3), or is the zero vector.

    Examples
    --------
    >>> axis_angle([1, 2, 3])
    (array([0.26726124, 0.53452248, 0.80178373]), 3.7416573867739413)
    """
    w = as_nonzero_vector(omega_theta, "omega_theta")
    theta = np.linalg.norm(w, axis=-1)
    return w / theta[..., None], (float(theta) if theta.ndim == 0 else theta)


def exp_coords(omega_hat: ArrayLike, theta: ArrayLike) -> np.ndarray:
    r"""Exponential coordinates omega_hat * theta from a unit axis and an angle.

    Parameters
    ----------
    omega_hat : array_like, shape (..., 3)
        Unit axes.
    theta : float or array_like, shape (...)

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``omega_hat`` is not a unit vector or ``theta`` is not finite.

    Examples
    --------
    >>> exp_coords([0, 0, 1], np.pi)
    array([0.        , 0.        , 3.14159265])
    """
    w = as_unit_vector(omega_hat, "omega_hat")
    return w * as_angles(theta, "theta")[..., None]
