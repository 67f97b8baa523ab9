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

from . import _deprecations
from ._kernels import (
    assemble,
    blockwise,
    components,
    log_entries,
    matrix_entries,
    rotation_entries,
    stack,
)
from ._validation import (
    TOLERANCE,
    as_angles,
    as_array,
    as_nonzero_vector,
    as_rotation,
    as_unit_vector,
)


def rotation_from_exp_coords(omega_theta: ArrayLike) -> np.ndarray:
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
    rotation_from_axis_angle : the same from a unit axis and an angle.
    exp_coords_from_rotation : the inverse.

    Examples
    --------
    >>> np.round(rotation_from_exp_coords([0, 0, np.pi / 2]), 12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _rotation_from_exp_coords(as_array(omega_theta, "omega_theta", (3,)))


def _rotation_from_exp_coords(w: np.ndarray) -> np.ndarray:
    return blockwise(_rotation_block_from_exp_coords, w, 1, (3, 3))


def _rotation_block_from_exp_coords(w: np.ndarray) -> np.ndarray:
    return assemble(rotation_entries(components(w)), w.shape[:-1], (3, 3))


def rotation_from_axis_angle(
    omega_hat: ArrayLike, theta: ArrayLike, tol: float = TOLERANCE
) -> np.ndarray:
    r"""Rot(omega_hat, theta): the rotation by ``theta`` radians about the unit axis ``omega_hat``.

    .. math::
        \mathrm{Rot}(\hat\omega, \theta) = e^{[\hat\omega]\theta}
        = I + \sin\theta\,[\hat\omega] + (1 - \cos\theta)[\hat\omega]^2

    Parameters
    ----------
    omega_hat : array_like, shape (..., 3)
        Unit rotation axes (norm 1 within ``tol``).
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

    >>> np.round(rotation_from_axis_angle([0, np.sqrt(3) / 2, 0.5], np.pi / 6), 3)
    array([[ 0.866, -0.25 ,  0.433],
           [ 0.25 ,  0.967,  0.058],
           [-0.433,  0.058,  0.9  ]])
    """
    w = as_unit_vector(omega_hat, "omega_hat", tol=tol)
    t = as_angles(theta, "theta")
    return _rotation_from_exp_coords(w * t[..., None])


def exp_coords_from_rotation(R: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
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
    rotation_from_exp_coords : the inverse.
    axis_angle_from_exp_coords : split the result into omega_hat and theta.

    Examples
    --------
    >>> exp_coords_from_rotation([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    array([1.20919958, 1.20919958, 1.20919958])
    """
    return _exp_coords_from_rotation(as_rotation(R, "R", tol))


def _exp_coords_from_rotation(R: np.ndarray) -> np.ndarray:
    return blockwise(_exp_coords_block_from_rotation, R, 2, (3,))


def _exp_coords_block_from_rotation(R: np.ndarray) -> np.ndarray:
    return stack([log_entries(matrix_entries(R))], R.shape[:-2])


def axis_angle_from_exp_coords(omega_theta: ArrayLike) -> tuple[np.ndarray, np.ndarray | float]:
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
    >>> axis_angle_from_exp_coords([1, 2, 3])
    (array([0.26726124, 0.53452248, 0.80178373]), 3.7416573867739413)
    """
    w = as_nonzero_vector(omega_theta, "omega_theta")
    theta = np.linalg.norm(w, axis=-1)
    return w / theta[..., None], (float(theta) if theta.ndim == 0 else theta)


def exp_coords_from_axis_angle(omega_hat: ArrayLike, theta: ArrayLike) -> np.ndarray:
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
    >>> exp_coords_from_axis_angle([0, 0, 1], np.pi)
    array([0.        , 0.        , 3.14159265])
    """
    w = as_unit_vector(omega_hat, "omega_hat")
    return w * as_angles(theta, "theta")[..., None]


#: The old names of this module's functions (see _deprecations).
__getattr__ = _deprecations.deprecated_names(__name__, globals())
