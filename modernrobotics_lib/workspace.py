"""Task space and workspace of the planar 2R arm (course notes 1.4; Modern Robotics 2.6).

The arm's C-space is the torus T² of its joint angles θ = (θ1, θ2); its task space is the plane
of the end-effector point p; its workspace, the points p it can reach, is the annulus
|L1 - L2| <= |p| <= L1 + L2. Every interior point of the annulus is reached by two
configurations (the two elbows), every boundary point by one.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validation import TOLERANCE, as_array, as_nonnegative, as_positive, at_index
from .topology import wrap_angle


def planar_2r_fk(theta: ArrayLike, L1: float, L2: float) -> NDArray[np.float64]:
    r"""End-effector point of the planar 2R arm (forward kinematics).

    Joint 1 at the origin, θ1 measured from the x-axis, θ2 of link 2 relative to link 1:

    .. math::

        p = \begin{bmatrix} L_1\cos\theta_1 + L_2\cos(\theta_1 + \theta_2) \\
        L_1\sin\theta_1 + L_2\sin(\theta_1 + \theta_2) \end{bmatrix}

    Parameters
    ----------
    theta : array_like, shape (..., 2)
        Joint angles (θ1, θ2), in radians.
    L1, L2 : float
        Link lengths, positive.

    Returns
    -------
    ndarray, shape (..., 2)
        End-effector points p = (x, y).

    Raises
    ------
    ValueError
        If ``theta`` is not a (..., 2) array of finite numbers, or ``L1`` or ``L2`` is not
        positive.

    See Also
    --------
    planar_2r_ik : the inverse, both elbow solutions.

    Examples
    --------
    >>> planar_2r_fk([[0, 0], [np.pi / 2, -np.pi / 2]], 2, 1).round(12).tolist()
    [[3.0, 0.0], [1.0, 2.0]]
    """
    theta = as_array(theta, "theta", (2,))
    L1 = as_positive(L1, "L1")
    L2 = as_positive(L2, "L2")
    theta1, theta12 = theta[..., 0], theta[..., 0] + theta[..., 1]
    return np.stack(
        [L1 * np.cos(theta1) + L2 * np.cos(theta12), L1 * np.sin(theta1) + L2 * np.sin(theta12)],
        axis=-1,
    )


def planar_2r_workspace(L1: float, L2: float) -> tuple[float, float]:
    r"""Inner and outer radii of the planar 2R arm's workspace, an annulus (a disc if L1 = L2).

    .. math:: r_{\min} = |L_1 - L_2|, \qquad r_{\max} = L_1 + L_2

    Parameters
    ----------
    L1, L2 : float
        Link lengths, positive.

    Returns
    -------
    r_min, r_max : float
        The workspace is r_min <= |p| <= r_max: folded (θ2 = π) and stretched (θ2 = 0) arm.

    Raises
    ------
    ValueError
        If ``L1`` or ``L2`` is not positive.

    Examples
    --------
    >>> planar_2r_workspace(2, 1)
    (1.0, 3.0)
    """
    L1 = as_positive(L1, "L1")
    L2 = as_positive(L2, "L2")
    return abs(L1 - L2), L1 + L2


def planar_2r_reachable(
    p: ArrayLike, L1: float, L2: float, tol: float = TOLERANCE
) -> bool | NDArray[np.bool_]:
    r"""Whether the planar 2R arm reaches points p, within ``tol`` of its workspace.

    .. math:: |L_1 - L_2| - \text{tol} \le \|p\| \le L_1 + L_2 + \text{tol}

    Parameters
    ----------
    p : array_like, shape (..., 2)
        Points of the plane.
    L1, L2 : float
        Link lengths, positive.
    tol : float, optional
        Slack on both boundary circles, non-negative.

    Returns
    -------
    bool or ndarray of bool, shape (...)
        True for the points in the workspace, its boundary included.

    Raises
    ------
    ValueError
        If ``p`` is not a (..., 2) array of finite numbers, ``L1`` or ``L2`` is not positive, or
        ``tol`` is negative.

    Examples
    --------
    >>> planar_2r_reachable([[3, 0], [0.5, 0], [0, 3.1]], 2, 1).tolist()
    [True, False, False]
    """
    p = as_array(p, "p", (2,))
    r_min, r_max = planar_2r_workspace(L1, L2)
    tol = as_nonnegative(tol, "tol")
    radius = np.hypot(p[..., 0], p[..., 1])
    ok = (radius >= r_min - tol) & (radius <= r_max + tol)
    return bool(ok) if ok.ndim == 0 else ok


def planar_2r_ik(
    p: ArrayLike, L1: float, L2: float, tol: float = TOLERANCE
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Both joint-angle solutions of the planar 2R arm reaching points p (inverse kinematics).

    By the law of cosines, then the angle of p minus the angle of p seen from link 1:

    .. math::

        \cos\theta_2 = \frac{\|p\|^2 - L_1^2 - L_2^2}{2 L_1 L_2}, \qquad
        \theta_1 = \operatorname{atan2}(p_y, p_x)
        - \operatorname{atan2}(L_2\sin\theta_2,\ L_1 + L_2\cos\theta_2)

    with θ2 = +arccos(...) for one elbow and -arccos(...) for the other. On the workspace
    boundary the two coincide; at p = 0 (only when L1 = L2) every θ1 works and one is returned.

    Parameters
    ----------
    p : array_like, shape (..., 2)
        Points in the workspace (see `planar_2r_reachable`).
    L1, L2 : float
        Link lengths, positive.
    tol : float, optional
        Points up to ``tol`` outside the workspace are accepted and treated as on its boundary.

    Returns
    -------
    theta_pos, theta_neg : ndarray, shape (..., 2)
        Joint angles (θ1, θ2) in (-π, π], with θ2 in [0, π] and in [-π, 0] respectively.

    Raises
    ------
    ValueError
        If a point of ``p`` is out of reach, ``p`` is not a (..., 2) array of finite numbers,
        ``L1`` or ``L2`` is not positive, or ``tol`` is negative.

    Examples
    --------
    >>> theta_pos, theta_neg = planar_2r_ik([2.0, 1.0], 2, 1)
    >>> (theta_pos / np.pi).round(12).tolist(), (theta_neg / np.pi).round(12).tolist()
    ([0.0, 0.5], [0.295167235301, -0.5])
    """
    p = as_array(p, "p", (2,))
    L1 = as_positive(L1, "L1")
    L2 = as_positive(L2, "L2")
    tol = as_nonnegative(tol, "tol")
    reachable = planar_2r_reachable(p, L1, L2, tol)
    if not np.all(reachable):
        index = tuple(int(i) for i in np.argwhere(~np.asarray(reachable))[0])
        r_min, r_max = abs(L1 - L2), L1 + L2
        raise ValueError(
            f"p must be in the workspace {r_min:.6g} <= |p| <= {r_max:.6g}; got "
            f"{p[index].tolist()}{at_index(index)}, |p| = {np.hypot(*p[index]):.6g}"
        )
    cos_theta2 = (np.einsum("...i,...i->...", p, p) - L1**2 - L2**2) / (2 * L1 * L2)
    theta2 = np.arccos(np.clip(cos_theta2, -1.0, 1.0))
    to_p = np.arctan2(p[..., 1], p[..., 0])
    solutions = []
    for t2 in (theta2, -theta2):
        t1 = wrap_angle(to_p - np.arctan2(L2 * np.sin(t2), L1 + L2 * np.cos(t2)))
        solutions.append(np.stack([t1, t2], axis=-1))
    return solutions[0], solutions[1]
