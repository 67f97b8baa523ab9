"""Twists, screw axes, the adjoint and exponential coordinates of rigid-body motion (section 1.9).

A twist V = (omega, v) stacks an angular velocity and the linear velocity of the frame's origin.
A unit screw axis S = (omega, v) has ||omega|| = 1, or omega = 0 and ||v|| = 1 (pitch h = inf);
a motion along it by theta is e^{[S] theta}, and S theta are the exponential coordinates of
the resulting transform. Twists change frame with the adjoint: V_a = [Ad_{T_ab}] V_b.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _deprecations
from ._kernels import (
    assemble,
    blockwise,
    components,
    cos,
    cross,
    cross3,
    dot,
    invert_transform,
    log_entries,
    matrix_entries,
    matvec,
    rotation_entries,
    sin,
    sinc,
    skew3,
    sqrt,
    stack,
    unskew3,
    where,
)
from ._validation import (
    TOLERANCE,
    as_angles,
    as_array,
    as_nonzero_vector,
    as_pitch,
    as_screw_axis,
    as_se3_matrix,
    as_transform,
    as_unit_vector,
    rotation_block,
)

#: Below this theta, (theta - sin theta) / theta^3 is summed as 1/6 - theta^2/120 + theta^4/5040:
#: the first omitted term, theta^6/362880, is then < 3e-18, under one ulp of 1/6; above it the
#: direct formula's cancellation costs at most ~6 eps / theta^2 ~ 1e-11 of a term ~ theta^2 |v|.
EXP_SERIES_BELOW_THETA = 1e-2

#: Below this theta/2, (1 - (theta/2) cot(theta/2)) / theta^2 is summed as 1/12 + theta^2/720 +
#: theta^4/30240: the first omitted term, theta^6/1209600, is then < 1e-18, under one ulp of 1/12.
LOG_SERIES_BELOW_HALF_THETA = 5e-3


def twist_to_se3(V: ArrayLike) -> np.ndarray:
    r"""The 4x4 se(3) matrix of a twist or screw axis.

    .. math::
        [\mathcal V] = \begin{bmatrix} [\omega] & v \\ 0 & 0 \end{bmatrix} \in se(3)

    Parameters
    ----------
    V : array_like, shape (..., 6)
        (omega, v).

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Raises
    ------
    ValueError
        If ``V`` is not a finite (..., 6) array.

    Examples
    --------
    >>> twist_to_se3([1, 2, 3, 4, 5, 6])
    array([[ 0., -3.,  2.,  4.],
           [ 3.,  0., -1.,  5.],
           [-2.,  1.,  0.,  6.],
           [ 0.,  0.,  0.,  0.]])
    """
    a = as_array(V, "V", (6,))
    out = np.zeros(a.shape[:-1] + (4, 4))
    out[..., :3, :3] = skew3(a[..., :3])
    out[..., :3, 3] = a[..., 3:]
    return out


def se3_to_twist(V_mat: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The 6-vector (omega, v) of an se(3) matrix [[ [omega], v ], [0, 0]].

    Parameters
    ----------
    V_mat : array_like, shape (..., 4, 4)
        In se(3) within ``tol``: skew-symmetric 3x3 block, zero last row.

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``V_mat`` is not in se(3).

    Examples
    --------
    >>> se3_to_twist([[0, -3, 2, 4], [3, 0, -1, 5], [-2, 1, 0, 6], [0, 0, 0, 0]])
    array([1., 2., 3., 4., 5., 6.])
    """
    return _se3_to_twist(as_se3_matrix(V_mat, "V_mat", tol))


def _se3_to_twist(m: np.ndarray) -> np.ndarray:
    return np.concatenate([unskew3(m[..., :3, :3]), m[..., :3, 3]], axis=-1)


def adjoint(T_ab: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The 6x6 adjoint representation of a transform.

    .. math::
        [\mathrm{Ad}_{T_{ab}}] = \begin{bmatrix} R_{ab} & 0 \\ [p_{ab}]R_{ab} & R_{ab}
        \end{bmatrix}, \qquad \mathcal V_a = [\mathrm{Ad}_{T_{ab}}] \mathcal V_b

    Parameters
    ----------
    T_ab : array_like, shape (..., 4, 4)
        The configuration of {b} in {a}.
    tol : float
        Tolerance of the SE(3) check.

    Returns
    -------
    ndarray, shape (..., 6, 6)
        [Ad_{T_ab}], which takes twists in {b} to twists in {a}.

    Raises
    ------
    ValueError
        If ``T_ab`` is not in SE(3) within ``tol``.

    Examples
    --------
    >>> adjoint([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]])[3:, :3]
    array([[0., 0., 3.],
           [3., 0., 0.],
           [0., 0., 0.]])
    """
    a = as_transform(T_ab, "T_ab", tol)
    R, p = a[..., :3, :3], a[..., :3, 3]
    out = np.zeros(a.shape[:-2] + (6, 6))
    out[..., :3, :3] = R
    out[..., 3:, 3:] = R
    out[..., 3:, :3] = skew3(p) @ R
    return out


def screw_axis(q: ArrayLike, s_hat: ArrayLike, h: ArrayLike) -> np.ndarray:
    r"""The unit screw axis S of a screw through ``q`` along ``s_hat`` with pitch ``h``.

    .. math::
        \mathcal S = \begin{bmatrix} \hat s \\ -\hat s \times q + h \hat s \end{bmatrix}
        \quad (h \text{ finite}), \qquad
        \mathcal S = \begin{bmatrix} 0 \\ \hat s \end{bmatrix} \quad (h = \infty)

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Any point on the axis (ignored for h = inf).
    s_hat : array_like, shape (..., 3)
        Unit direction of the axis.
    h : float or array_like, shape (...)
        Pitch, linear over angular speed; ``np.inf`` for a pure translation along ``s_hat``.

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``s_hat`` is not a unit vector, ``q`` not a finite 3-vector or ``h`` is NaN.

    Examples
    --------
    >>> screw_axis([3, 0, 0], [0, 0, 1], 2)
    array([ 0.,  0.,  1.,  0., -3.,  2.])
    >>> screw_axis([0, 0, 0], [1, 0, 0], np.inf)
    array([0., 0., 0., 1., 0., 0.])
    """
    q = as_array(q, "q", (3,))
    s = as_unit_vector(s_hat, "s_hat")
    pitch = as_pitch(h, "h")
    infinite = np.isinf(pitch)[..., None]
    finite_h = np.where(infinite[..., 0], 0.0, pitch)[..., None]
    v = cross3(q, s) + finite_h * s
    w, v = np.broadcast_arrays(s, v)
    return np.concatenate([np.where(infinite, 0.0, w), np.where(infinite, s, v)], axis=-1)


def transform_from_exp_coords(S_theta: ArrayLike) -> np.ndarray:
    r"""The transform of exponential coordinates S theta = (omega theta, v theta).

    .. math::
        e^{[\mathcal S]\theta} = \begin{bmatrix} e^{[\omega]\theta} & G(\theta) v \\
        0 & 1 \end{bmatrix}, \quad
        G(\theta) = I\theta + (1 - \cos\theta)[\omega] + (\theta - \sin\theta)[\omega]^2

    for ||omega|| = 1, and [[I, v theta], [0, 1]] for omega = 0. Computed without
    normalising, from w = omega theta and u = v theta, as
    G(theta) v = u + (1 - cos(theta))/theta^2 (w x u) + (theta - sin(theta))/theta^3 w x (w x u),
    with series where theta is small.

    Parameters
    ----------
    S_theta : array_like, shape (..., 6)

    Returns
    -------
    ndarray, shape (..., 4, 4), in SE(3).

    Raises
    ------
    ValueError
        If ``S_theta`` is not a finite (..., 6) array.

    See Also
    --------
    transform_from_screw_axis : the same from a unit screw axis and theta.
    exp_coords_from_transform : the inverse.

    Examples
    --------
    A quarter turn about the z-parallel axis through (1, 0, 0) takes the origin to (1, -1, 0):

    >>> np.round(transform_from_exp_coords(np.array([0, 0, 1, 0, -1, 0]) * np.pi / 2), 12) + 0.0
    array([[ 0., -1.,  0.,  1.],
           [ 1.,  0.,  0., -1.],
           [ 0.,  0.,  1.,  0.],
           [ 0.,  0.,  0.,  1.]])
    """
    return _transform_from_exp_coords(as_array(S_theta, "S_theta", (6,)))


def _transform_from_exp_coords(x: np.ndarray) -> np.ndarray:
    return blockwise(_transform_block_from_exp_coords, x, 1, (4, 4))


def _transform_block_from_exp_coords(x: np.ndarray) -> np.ndarray:
    c = components(x)
    w, u = c[0:3], c[3:6]
    t2 = dot(w, w)
    theta = sqrt(t2)
    b = 0.5 * sinc(0.5 * theta) ** 2  # (1 - cos(theta)) / theta^2
    small = theta < EXP_SERIES_BELOW_THETA
    t = where(small, 1.0, theta)
    # (theta - sin(theta)) / theta^3, by its series where the difference would cancel.
    g = where(small, 1 / 6 - t2 / 120 + t2 * t2 / 5040, (t - sin(t)) / (t * t * t))
    wu = cross(w, u)
    wwu = cross(w, wu)
    p = [ui + b * k + g * m for ui, k, m in zip(u, wu, wwu)]
    r = rotation_entries(w)
    return assemble(
        r[0:3] + [p[0]] + r[3:6] + [p[1]] + r[6:9] + [p[2], 0.0, 0.0, 0.0, 1.0],
        x.shape[:-1],
        (4, 4),
    )


def transform_from_screw_axis(S: ArrayLike, theta: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""e^{[S] theta}: the displacement by ``theta`` along the unit screw axis ``S``.

    Parameters
    ----------
    S : array_like, shape (..., 6)
        Unit screw axes: ||omega|| = 1, or omega = 0 and ||v|| = 1.
    theta : float or array_like, shape (...)
        Angle in radians (or distance, for a pure translation).
    tol : float

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Raises
    ------
    ValueError
        If ``S`` is not a unit screw axis or ``theta`` not finite.

    Examples
    --------
    >>> transform_from_screw_axis([0, 0, 0, 0, 0, 1], 2.5)[:3, 3]
    array([0. , 0. , 2.5])
    """
    s = as_screw_axis(S, "S", tol)
    return _transform_from_exp_coords(s * as_angles(theta, "theta")[..., None])


def exp_coords_from_transform(T: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The exponential coordinates S theta of a transform, with theta in [0, pi].

    omega theta = log(R), and v theta = G^{-1}(theta) p theta, with
    G^{-1}(theta) theta = I - [w]/2 + (1 - (theta/2) cot(theta/2)) / theta^2 [w]^2 for
    w = omega theta. For R = I the result is (0, p): a pure translation.

    Parameters
    ----------
    T : array_like, shape (..., 4, 4)

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``T`` is not in SE(3) within ``tol``.

    See Also
    --------
    transform_from_exp_coords : the inverse.
    screw_axis_angle_from_exp_coords : split the result into S and theta.

    Examples
    --------
    >>> T = [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]
    >>> np.round(exp_coords_from_transform(T), 6)
    array([1.570796, 0.      , 0.      , 0.      , 2.356194, 2.356194])
    """
    return blockwise(_exp_coords_block_from_transform, as_transform(T, "T", tol), 2, (6,))


def _exp_coords_block_from_transform(a: np.ndarray) -> np.ndarray:
    r = matrix_entries(a)
    w = log_entries(rotation_block(r))
    p = (r[3], r[7], r[11])
    t2 = dot(w, w)
    half = 0.5 * sqrt(t2)
    small = half < LOG_SERIES_BELOW_HALF_THETA
    h = where(small, 1.0, half)
    k = h * cos(h) / sin(h)  # (theta/2) cot(theta/2)
    # (1 - (theta/2) cot(theta/2)) / theta^2, by its series where the difference would cancel.
    d = where(small, 1 / 12 + t2 / 720 + t2 * t2 / 30240, (1 - k) / (4 * h * h))
    k = where(small, 1 - d * t2, k)
    # w x (w x p) = (w . p) w - theta^2 p, regrouped so that no two terms of size |p| cancel.
    wp = cross(w, p)
    dwp = d * dot(w, p)
    u = [k * pi + dwp * wi - 0.5 * c for pi, wi, c in zip(p, w, wp)]
    return stack([w, u], a.shape[:-2])


def screw_axis_angle_from_exp_coords(S_theta: ArrayLike) -> tuple[np.ndarray, np.ndarray | float]:
    r"""Split exponential coordinates S theta into the unit screw axis S and theta.

    theta = ||omega theta|| when that is nonzero, else ||v theta|| (a pure translation).

    Parameters
    ----------
    S_theta : array_like, shape (..., 6)
        Nonzero exponential coordinates.

    Returns
    -------
    S : ndarray, shape (..., 6)
    theta : float, or ndarray of shape (...)

    Raises
    ------
    ValueError
        If ``S_theta`` is not finite, of shape (..., 6), or is zero.

    Examples
    --------
    >>> screw_axis_angle_from_exp_coords([1, 0, 0, 1, 2, 3])
    (array([1., 0., 0., 1., 2., 3.]), 1.0)
    """
    x = as_nonzero_vector(S_theta, "S_theta", size=6)
    w_norm = np.linalg.norm(x[..., :3], axis=-1)
    theta = np.where(w_norm > 0, w_norm, np.linalg.norm(x[..., 3:], axis=-1))
    return x / theta[..., None], (float(theta) if theta.ndim == 0 else theta)


def spatial_twist(T_sb: ArrayLike, T_sb_dot: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The spatial twist V_s of a moving frame {b}: [V_s] = T_sb_dot T_sb^{-1}.

    Parameters
    ----------
    T_sb : array_like, shape (..., 4, 4)
        The configuration of {b} in the fixed frame {s}.
    T_sb_dot : array_like, shape (..., 4, 4)
        Its time derivative.
    tol : float
        Tolerance of the SE(3) check and of the se(3) check of the product.

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``T_sb`` is not in SE(3), or ``T_sb_dot T_sb^{-1}`` is not in se(3) (``T_sb_dot`` is
        then not the derivative of a motion through ``T_sb``).

    Examples
    --------
    >>> spatial_twist(np.eye(4), twist_to_se3([0, 0, 2, 1, 0, 0]))
    array([0., 0., 2., 1., 0., 0.])
    """
    Tm = as_transform(T_sb, "T_sb", tol)
    dT = as_array(T_sb_dot, "T_sb_dot", (4, 4))
    return _se3_to_twist(as_se3_matrix(dT @ invert_transform(Tm), "T_sb_dot T_sb^-1", tol))


def body_twist(T_sb: ArrayLike, T_sb_dot: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""The body twist V_b of a moving frame {b}: [V_b] = T_sb^{-1} T_sb_dot.

    Parameters
    ----------
    T_sb : array_like, shape (..., 4, 4)
        The configuration of {b} in the fixed frame {s}.
    T_sb_dot : array_like, shape (..., 4, 4)
        Its time derivative.
    tol : float

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``T_sb`` is not in SE(3), or ``T_sb^{-1} T_sb_dot`` is not in se(3).

    Examples
    --------
    >>> body_twist(np.eye(4), twist_to_se3([0, 0, 2, 1, 0, 0]))
    array([0., 0., 2., 1., 0., 0.])
    """
    Tm = as_transform(T_sb, "T_sb", tol)
    dT = as_array(T_sb_dot, "T_sb_dot", (4, 4))
    return _se3_to_twist(as_se3_matrix(invert_transform(Tm) @ dT, "T_sb^-1 T_sb_dot", tol))


def change_twist_frame(T_ab: ArrayLike, V_b: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""A twist (or screw axis) in {a} from its form in {b}: V_a = [Ad_{T_ab}] V_b.

    Computed without forming the 6x6 matrix: omega_a = R omega_b, v_a = p x omega_a + R v_b.

    Parameters
    ----------
    T_ab : array_like, shape (..., 4, 4)
    V_b : array_like, shape (..., 6)

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``T_ab`` is not in SE(3) or ``V_b`` not a finite 6-vector.

    Examples
    --------
    The car of Modern Robotics, Example 3.23: V_s = [Ad_{T_sb}] V_b.

    >>> T_sb = [[-1, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]]
    >>> np.round(change_twist_frame(T_sb, [0, 0, -2, 2.8, 4, 0]), 12) + 0.0
    array([ 0.,  0.,  2., -2., -4.,  0.])
    """
    T = as_transform(T_ab, "T_ab", tol)
    V = as_array(V_b, "V_b", (6,))
    R, p = T[..., :3, :3], T[..., :3, 3]
    w_a = matvec(R, V[..., :3])
    v_a = cross3(p, w_a) + matvec(R, V[..., 3:])
    return np.concatenate([w_a, v_a], axis=-1)


#: The old names of this module's functions (see _deprecations).
__getattr__ = _deprecations.deprecated_names(__name__, globals())
