"""Wrenches: moments and forces as one 6-vector F = (m, f), and their change of frame (1.9).

A force f_a applied at the point r_a creates the moment m_a = r_a x f_a. Power is the same in
every frame: V_a^T F_a = V_b^T F_b, which gives F_b = [Ad_{T_ab}]^T F_a.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._kernels import cross3, matvec
from ._validation import TOLERANCE, as_array, as_transform


def wrench_from_force(f_a: ArrayLike, r_a: ArrayLike) -> np.ndarray:
    r"""The wrench F_a = (r_a x f_a, f_a) of a force f_a applied at the point r_a, both in {a}.

    Parameters
    ----------
    f_a : array_like, shape (..., 3)
        The force, in {a}.
    r_a : array_like, shape (..., 3)
        Where it acts, from the origin of {a}, in {a}.

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``f_a`` or ``r_a`` is not a finite 3-vector.

    Examples
    --------
    >>> wrench_from_force([0, 0, -10], [0.25, 0.5, 0])
    array([ -5. ,   2.5,   0. ,   0. ,   0. , -10. ])
    """
    f = as_array(f_a, "f_a", (3,))
    r = as_array(r_a, "r_a", (3,))
    m = cross3(r, f)
    return np.concatenate(np.broadcast_arrays(m, f), axis=-1)


def change_wrench_frame(T_ab: ArrayLike, F_a: ArrayLike, tol: float = TOLERANCE) -> np.ndarray:
    r"""A wrench in {b} from its form in {a}: F_b = [Ad_{T_ab}]^T F_a.

    .. math::
        [\mathrm{Ad}_{T_{ab}}]^T = \begin{bmatrix} R^T & -R^T [p] \\ 0 & R^T \end{bmatrix},
        \qquad m_b = R^T (m_a - p \times f_a), \quad f_b = R^T f_a

    Parameters
    ----------
    T_ab : array_like, shape (..., 4, 4)
        The configuration of {b} in {a}.
    F_a : array_like, shape (..., 6)
        (m_a, f_a).

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    ValueError
        If ``T_ab`` is not in SE(3) or ``F_a`` not a finite 6-vector.

    Examples
    --------
    Modern Robotics, Example 3.28: the hand's weight, moved to the force-torque sensor's frame.

    >>> T_hf = [[1, 0, 0, -0.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    >>> change_wrench_frame(T_hf, [0, 0, 0, 0, -5, 0])
    array([ 0. ,  0. , -0.5,  0. , -5. ,  0. ])
    """
    T = as_transform(T_ab, "T_ab", tol)
    F = as_array(F_a, "F_a", (6,))
    Rt, p = np.swapaxes(T[..., :3, :3], -1, -2), T[..., :3, 3]
    m, f = F[..., :3], F[..., 3:]
    m_b = matvec(Rt, m - cross3(p, f))
    f_b = matvec(Rt, f)
    return np.concatenate([m_b, f_b], axis=-1)


def power(V_a: ArrayLike, F_a: ArrayLike) -> float | np.ndarray:
    r"""The power V_a^T F_a of a twist and a wrench in the same frame {a} (the same in every frame).

    Parameters
    ----------
    V_a : array_like, shape (..., 6)
        Twist (omega_a, v_a).
    F_a : array_like, shape (..., 6)
        Wrench (m_a, f_a), in the same frame.

    Returns
    -------
    float, or ndarray of shape (...)

    Raises
    ------
    ValueError
        If ``V_a`` or ``F_a`` is not a finite 6-vector.

    Examples
    --------
    >>> power([0, 0, 1, 1, 0, 0], [0, 0, 2, 3, 0, 0])
    5.0
    """
    P = (as_array(V_a, "V_a", (6,)) * as_array(F_a, "F_a", (6,))).sum(axis=-1)
    return float(P) if P.ndim == 0 else P
