"""The sign ambiguity of the logarithms: two exponential coordinates for one motion (1.7, 1.9).

A rotation by theta about omega_hat is also the rotation by 2 pi - theta about -omega_hat. The
logarithms return theta in [0, pi], so at theta = pi both omega_hat pi and -omega_hat pi are
right, and just below pi a rounding error in R can tip the answer to the other one. Tests and
graders compare exponential coordinates with :func:`exp_coords_close`, which accepts both.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._kernels import cross3
from ._validation import as_array, as_nonnegative, received
from .twists import transform_from_exp_coords

#: Default tolerances of :func:`exp_coords_close`: thousands of ulps of coordinates of size pi,
#: loose enough for a few exp/log round trips, far tighter than any wrong formula's error.
CLOSE_ATOL = 1e-12
CLOSE_RTOL = 1e-9


def mirrored_exp_coords(x: ArrayLike) -> np.ndarray:
    r"""The other exponential coordinates of the same rotation or transform, the other way round.

    For rotation coordinates w = omega_hat theta, shape (..., 3):

    .. math:: w' = -\hat\omega\,(2\pi - \theta), \qquad e^{[w']} = e^{[w]}

    For transform coordinates S theta = (omega_hat theta, v theta), shape (..., 6): the rotation
    part as above, and v' theta' the solution of p = G(theta') v' for the same translation
    p = G(theta) v of e^{[S] theta} (Modern Robotics, Proposition 3.25), with
    omega_hat' = -omega_hat and theta' = 2 pi - theta:

    .. math::
        v'\theta' = p - \tfrac12 [w'] p + \frac{1 - \frac{\theta'}{2}\cot\frac{\theta'}{2}}
        {\theta'^2} [w']^2 p, \qquad w' = \hat\omega'\theta'

    At theta = pi the mirror is -omega_hat pi (and (-omega_hat pi, v' pi) for a transform):
    the case where both signs are valid logarithms. Near pi it is within about 2 (pi - theta)
    of -omega_hat theta; elsewhere its norm is far above pi, so no logarithm returns it. Zero
    rotations (theta = 0), and pure translations (omega = 0) for a transform, have no other
    way round: they are returned unchanged.

    Parameters
    ----------
    x : array_like, shape (..., 3) or (..., 6)
        Exponential coordinates omega_hat theta, or S theta = (omega_hat theta, v theta), with
        theta = ||omega_hat theta|| in [0, 2 pi).

    Returns
    -------
    ndarray, same shape as ``x``

    Raises
    ------
    ValueError
        If ``x`` is not a finite array whose last dimension is 3 or 6, or its rotation angle
        is 2 pi or more (the mirror is defined for theta in [0, 2 pi)).

    See Also
    --------
    exp_coords_close : compare exponential coordinates up to this ambiguity.

    Examples
    --------
    The half turn about z, from the other side:

    >>> mirrored_exp_coords([0, 0, np.pi]) / np.pi
    array([ 0.,  0., -1.])
    >>> np.round(mirrored_exp_coords([0, 0, np.pi / 2]) / np.pi, 12)
    array([ 0.  ,  0.  , -1.5])
    """
    a = _as_exp_coords(x, "x")
    return _mirrored(a)


def _as_exp_coords(x: ArrayLike, name: str) -> np.ndarray:
    try:
        size = np.shape(x)[-1] if np.ndim(x) else 0
    except ValueError:  # a ragged sequence
        size = 0
    if size not in (3, 6):
        raise ValueError(
            f"{name} must be exponential coordinates of shape (..., 3) or (..., 6); "
            f"got {received(x)}"
        )
    a = as_array(x, name, (size,))
    theta = np.linalg.norm(a[..., :3], axis=-1)
    if (theta >= 2 * np.pi).any():
        worst = float(theta.max())
        raise ValueError(
            f"{name} must have a rotation angle theta = ||omega_hat theta|| below 2 pi; "
            f"got theta = {worst:.6g}"
        )
    return a


def _mirrored(a: np.ndarray) -> np.ndarray:
    w = a[..., :3]
    theta = np.linalg.norm(w, axis=-1, keepdims=True)
    turning = theta > 0
    safe = np.where(turning, theta, 1.0)
    theta_m = 2 * np.pi - theta
    w_m = np.where(turning, w * (-theta_m / safe), w) + 0.0  # + 0.0: no -0 where w_i = 0
    if a.shape[-1] == 3:
        return w_m
    p = transform_from_exp_coords(a)[..., :3, 3]  # the translation of e^{[S] theta}
    # For theta in (0, pi], theta'/2 is in [pi/2, pi): cot is finite and 1 - (theta'/2) cot
    # does not cancel. (As theta -> 2 pi, theta' -> 0 and the ratio loses digits: logs never
    # return such theta.)
    half = 0.5 * np.where(turning, theta_m, np.pi)
    d = (1 - half * np.cos(half) / np.sin(half)) / (4 * half * half)
    wp = cross3(w_m, p)
    v_m = p - 0.5 * wp + d * cross3(w_m, wp)
    return np.concatenate([w_m, np.where(turning, v_m, a[..., 3:])], axis=-1)


def exp_coords_close(
    a: ArrayLike, b: ArrayLike, atol: float = CLOSE_ATOL, rtol: float = CLOSE_RTOL
) -> bool | np.ndarray:
    r"""Whether exponential coordinates agree up to the other way round: a = b or a = b'.

    b' is :func:`mirrored_exp_coords` of b, and each comparison is element-wise as in
    ``np.isclose``, :math:`|a - b| \le \text{atol} + \text{rtol}\,|b|`, true for all entries of
    an item. At theta = pi this accepts either sign of the axis; away from pi it is plain
    closeness, since the mirror is then far from every logarithm.

    Parameters
    ----------
    a, b : array_like, shape (..., 3) or (..., 6)
        Exponential coordinates of rotations or transforms (both the same size), leading
        dimensions broadcast together; theta below 2 pi in ``b``.
    atol, rtol : float, optional
        Absolute and relative tolerances, non-negative.

    Returns
    -------
    bool, or bool ndarray of the broadcast leading shape.

    Raises
    ------
    ValueError
        If ``a`` or ``b`` is not exponential coordinates, their sizes differ, their leading
        dimensions do not broadcast, or a tolerance is negative.

    Examples
    --------
    >>> exp_coords_close([0, 0, -np.pi], [0, 0, np.pi])
    True
    >>> exp_coords_close([0, 0, -3.0], [0, 0, 3.0])
    False
    """
    a = _as_exp_coords(a, "a")
    b = _as_exp_coords(b, "b")
    atol = as_nonnegative(atol, "atol")
    rtol = as_nonnegative(rtol, "rtol")
    if a.shape[-1] != b.shape[-1]:
        raise ValueError(
            f"a and b must both be rotation (3) or transform (6) coordinates; got sizes "
            f"{a.shape[-1]} and {b.shape[-1]}"
        )
    try:
        direct = np.isclose(a, b, atol=atol, rtol=rtol).all(axis=-1)
    except ValueError:
        raise ValueError(
            f"a and b must have batch shapes that broadcast; got shapes {a.shape} and {b.shape}"
        ) from None
    close = direct | np.isclose(a, _mirrored(b), atol=atol, rtol=rtol).all(axis=-1)
    return bool(close) if close.ndim == 0 else close
