"""Holonomic and Pfaffian constraints (course notes 1.3; Modern Robotics 2.4).

k holonomic constraints g(θ) = 0 on n coordinates leave an (n - k)-dimensional C-space; at the
velocity level they read A(θ) θ̇ = 0 with A = ∂g/∂θ, a Pfaffian constraint. The planar four-bar
linkage has n = 4 joint angles and k = 3 loop-closure equations: a one-dimensional C-space. A
rolling coin has a Pfaffian constraint that is not the derivative of any g (nonholonomic): its
C-space stays four-dimensional.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _deprecations
from ._validation import (
    as_angles,
    as_array,
    as_nonnegative,
    as_positive,
    at_index,
    received,
)
from .topology import wrap_angle

#: Relative step of the central differences: the cube root of the machine epsilon balances the
#: truncation error O(h²) against the rounding error O(eps / h).
_RELATIVE_STEP = float(np.finfo(np.float64).eps) ** (1 / 3)


def _as_lengths(lengths: ArrayLike) -> np.ndarray:
    """The four link lengths (L1, L2, L3, L4) of a four-bar, all positive."""
    L = as_array(lengths, "lengths", (4,), batch=False)
    if (L <= 0).any():
        i = int(np.argmax(L <= 0))
        raise ValueError(f"lengths must all be positive; got {L[i]} at index {i}")
    return L


def numerical_jacobian(
    g: Callable[[np.ndarray], ArrayLike], theta: ArrayLike, step: float | None = None
) -> NDArray[np.float64]:
    r"""The Jacobian A(θ) = ∂g/∂θ of any smooth function g, by central differences.

    For holonomic constraints g(θ) = 0 it is their Pfaffian matrix A(θ): the velocities that
    keep the constraints satisfied are those with A(θ) θ̇ = 0.

    .. math::

        A_{ij}(\theta) = \frac{\partial g_i}{\partial \theta_j}(\theta) \approx
        \frac{g_i(\theta + h_j e_j) - g_i(\theta - h_j e_j)}{2 h_j}

    With the default step, h_j = ε^{1/3} max(1, |θ_j|) ≈ 6e-6 max(1, |θ_j|), the error is about
    1e-10 for smooth g of moderate size.

    Parameters
    ----------
    g : callable
        The function, e.g. the constraints: ``g(theta)`` takes an (n,) array and returns k
        finite numbers (a scalar for k = 1). It is given copies, so it cannot change ``theta``.
    theta : array_like, shape (n,)
        The configuration where A is evaluated; n >= 1.
    step : float, optional
        The absolute difference step h for every coordinate, positive; default as above.

    Returns
    -------
    ndarray, shape (k, n)
        The Jacobian; for constraints g(θ) = 0 the Pfaffian matrix: A(θ) θ̇ = 0 for every
        velocity θ̇ that keeps g(θ) = 0.

    Raises
    ------
    ValueError
        If ``g`` is not callable or does not return k finite real numbers, ``theta`` is not a
        non-empty one-dimensional array of finite numbers, or ``step`` is not positive.

    See Also
    --------
    four_bar_pfaffian : the closed form for the four-bar's loop-closure equations.

    Examples
    --------
    A point on the unit circle, g(θ) = x² + y² - 1:

    >>> A = numerical_jacobian(lambda q: q @ q - 1, [0.6, 0.8])
    >>> A.round(8).tolist()
    [[1.2, 1.6]]
    """
    if not callable(g):
        raise ValueError(
            f"g must be a callable g(theta) returning the constraint values; got {received(g)}"
        )
    theta = as_angles(theta, "theta")
    if theta.ndim != 1 or theta.size == 0:
        raise ValueError(
            f"theta must be a non-empty one-dimensional array (n,); got {received(theta)}"
        )
    if step is None:
        h = _RELATIVE_STEP * np.maximum(1.0, np.abs(theta))
    else:
        h = np.full(theta.shape, as_positive(step, "step"))

    def evaluate(q: np.ndarray) -> np.ndarray:
        try:
            value = np.asarray(g(q.copy()), dtype=np.float64)
        except (TypeError, ValueError) as err:
            raise ValueError(f"g must return real numbers; g({q.tolist()}) failed: {err}") from err
        if value.ndim > 1 or not np.isfinite(value).all():
            raise ValueError(
                f"g must return a finite scalar or one-dimensional array; "
                f"g({q.tolist()}) gave {value.tolist()}"
            )
        return value.reshape(-1)

    columns = []
    for j in range(theta.size):
        q_plus, q_minus = theta.copy(), theta.copy()
        q_plus[j] += h[j]
        q_minus[j] -= h[j]
        g_plus, g_minus = evaluate(q_plus), evaluate(q_minus)
        if g_plus.shape != g_minus.shape:
            raise ValueError(
                f"g must return the same number of values at every theta; got "
                f"{g_plus.size} and {g_minus.size}"
            )
        columns.append((g_plus - g_minus) / (2 * h[j]))
    return np.stack(columns, axis=-1)


def four_bar_loop(theta: ArrayLike, lengths: ArrayLike) -> NDArray[np.float64]:
    r"""Loop-closure constraints g(θ) of the planar four-bar linkage; g(θ) = 0 when it closes.

    Joint 1 is at the origin, link i has length L_i, θ_i is the angle of joint i (link i
    relative to link i - 1, link 0 being link 4, the ground along the x-axis). With
    φ_i = θ_1 + ... + θ_i:

    .. math::

        g(\theta) = \begin{bmatrix}
        \sum_{i=1}^{4} L_i \cos\phi_i \\ \sum_{i=1}^{4} L_i \sin\phi_i \\
        \phi_4 - 2\pi \end{bmatrix} = 0

    Parameters
    ----------
    theta : array_like, shape (..., 4)
        Joint angles (θ1, θ2, θ3, θ4), in radians.
    lengths : array_like, shape (4,)
        Link lengths (L1, L2, L3, L4), positive.

    Returns
    -------
    ndarray, shape (..., 3)
        The constraint values.

    Raises
    ------
    ValueError
        If ``theta`` is not a (..., 4) array of finite numbers or ``lengths`` is not four
        positive numbers.

    Examples
    --------
    A unit square, every joint turning by π/2:

    >>> np.abs(four_bar_loop([np.pi / 2] * 4, [1, 1, 1, 1])).round(12).tolist()
    [0.0, 0.0, 0.0]
    """
    theta = as_array(theta, "theta", (4,))
    L = _as_lengths(lengths)
    phi = np.cumsum(theta, axis=-1)
    return np.stack([np.cos(phi) @ L, np.sin(phi) @ L, phi[..., 3] - 2 * np.pi], axis=-1)


def four_bar_pfaffian(theta: ArrayLike, lengths: ArrayLike) -> NDArray[np.float64]:
    r"""Pfaffian matrix A(θ) = ∂g/∂θ of the four-bar's loop closure `four_bar_loop`, closed form.

    With φ_i = θ_1 + ... + θ_i, θ_j moves every link i >= j:

    .. math::

        A_{1j} = -\sum_{i=j}^{4} L_i \sin\phi_i, \qquad
        A_{2j} = \sum_{i=j}^{4} L_i \cos\phi_i, \qquad A_{3j} = 1

    Parameters
    ----------
    theta : array_like, shape (..., 4)
        Joint angles, in radians.
    lengths : array_like, shape (4,)
        Link lengths (L1, L2, L3, L4), positive.

    Returns
    -------
    ndarray, shape (..., 3, 4)
        A(θ); the joint velocities of the closed linkage satisfy A(θ) θ̇ = 0.

    Raises
    ------
    ValueError
        If ``theta`` is not a (..., 4) array of finite numbers or ``lengths`` is not four
        positive numbers.

    Examples
    --------
    >>> four_bar_pfaffian([np.pi / 2] * 4, [1, 1, 1, 1]).round(12).tolist()[0]
    [-0.0, 1.0, 1.0, 0.0]
    """
    theta = as_array(theta, "theta", (4,))
    L = _as_lengths(lengths)
    phi = np.cumsum(theta, axis=-1)
    # Sums over i >= j: reversed cumulative sums of L_i sin(phi_i) and L_i cos(phi_i).
    tail_sin = np.flip(np.cumsum(np.flip(L * np.sin(phi), -1), axis=-1), -1)
    tail_cos = np.flip(np.cumsum(np.flip(L * np.cos(phi), -1), axis=-1), -1)
    return np.stack([-tail_sin, tail_cos, np.ones_like(phi)], axis=-2)


def _four_bar_diagonal(
    theta1: np.ndarray, L1: float, L4: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint 2, the vector from joint 2 to joint 4 at (-L4, 0), and its length d."""
    p2 = np.stack([L1 * np.cos(theta1), L1 * np.sin(theta1)], axis=-1)
    diagonal = np.array([-L4, 0.0]) - p2
    return p2, diagonal, np.hypot(diagonal[..., 0], diagonal[..., 1])


#: Relative slack of the assembly test: rounding must not refuse a linkage at its limit angle.
_ROUNDING = 1e-12


def _closes(d: np.ndarray, L2: float, L3: float) -> np.ndarray:
    slack = _ROUNDING * (L2 + L3)
    return (d <= L2 + L3 + slack) & (d >= abs(L2 - L3) - slack)


def four_bar_can_close(theta1: ArrayLike, lengths: ArrayLike) -> bool | NDArray[np.bool_]:
    r"""Whether the four-bar can be assembled with crank angle θ1 (see `four_bar_configuration`).

    Joint 3 must be at distance L2 from joint 2 and L3 from joint 4, so their distance d must
    satisfy the triangle inequalities (up to a rounding slack of 1e-12 (L2 + L3), so that the
    limit angles of a crank that cannot turn fully are accepted):

    .. math:: |L_2 - L_3| \le d = \sqrt{L_1^2 + L_4^2 + 2 L_1 L_4 \cos\theta_1} \le L_2 + L_3

    Parameters
    ----------
    theta1 : array_like
        Angles of joint 1, in radians, any shape.
    lengths : array_like, shape (4,)
        Link lengths (L1, L2, L3, L4), positive.

    Returns
    -------
    bool or ndarray of bool
        True where `four_bar_configuration` finds closed configurations, same shape as
        ``theta1``.

    Raises
    ------
    ValueError
        If ``theta1`` is not finite or ``lengths`` is not four positive numbers.

    Examples
    --------
    With L1 = L4 = 2 and L2 = L3 = 1 the crank only swings in [2π/3, 4π/3]:

    >>> four_bar_can_close([0.0, np.pi / 2, 3.0], [2, 1, 1, 2]).tolist()
    [False, False, True]
    """
    theta1 = as_angles(theta1, "theta1")
    L1, L2, L3, L4 = _as_lengths(lengths)
    ok = _closes(_four_bar_diagonal(theta1, L1, L4)[2], L2, L3)
    return bool(ok) if ok.ndim == 0 else ok


def four_bar_configuration(
    theta1: ArrayLike, lengths: ArrayLike, branch: int = 1
) -> NDArray[np.float64]:
    r"""Close the four-bar: the joint angles (θ1, θ2, θ3, θ4) that solve g(θ) = 0 for given θ1.

    Joint 2 is at p2 = L1 (cos θ1, sin θ1) and joint 4 at p4 = (-L4, 0); joint 3 is where the
    circles of radius L2 about p2 and L3 about p4 meet, at distance d = |p4 - p2|. That needs

    .. math:: |L_2 - L_3| \le d = \sqrt{L_1^2 + L_4^2 + 2 L_1 L_4 \cos\theta_1} \le L_2 + L_3

    and gives two assemblies, one on each side of the line from p2 to p4. Then θ2 and θ3 are the
    turns at joints 2 and 3, wrapped into (-π, π], and θ4 = 2π - θ1 - θ2 - θ3, so that the third
    loop equation holds exactly.

    Parameters
    ----------
    theta1 : array_like
        Angles of joint 1 (the crank against the ground link), in radians, any shape.
    lengths : array_like, shape (4,)
        Link lengths (L1, L2, L3, L4), positive.
    branch : {1, -1}, optional
        Which assembly: the sign of sin θ3 (1: joint 3 turns counterclockwise, the convex
        assembly of a counterclockwise loop; -1: joint 3 mirrored across the line p2 p4).

    Returns
    -------
    ndarray, shape (..., 4)
        Closed configurations (θ1, θ2, θ3, θ4) with θ1 as given.

    Raises
    ------
    ValueError
        If ``theta1`` is not finite or the linkage cannot close there (d out of range, see
        `four_bar_can_close`), ``lengths`` is not four positive numbers, or ``branch`` is not
        1 or -1.

    Examples
    --------
    The unit square, and its C-space curve sampled over a full turn of a Grashof crank:

    >>> (four_bar_configuration(np.pi / 2, [1, 1, 1, 1]) / np.pi).round(12).tolist()
    [0.5, 0.5, 0.5, 0.5]
    >>> four_bar_configuration(np.linspace(0, 2 * np.pi, 50), [1, 3, 2, 3]).shape
    (50, 4)
    """
    theta1 = as_angles(theta1, "theta1")
    L1, L2, L3, L4 = _as_lengths(lengths)
    if isinstance(branch, (bool, np.bool_)) or branch not in (1, -1):
        raise ValueError(f"branch must be 1 or -1 (the sign of sin theta3); got {branch!r}")
    p2, diagonal, d = _four_bar_diagonal(theta1, L1, L4)
    bad = ~_closes(d, L2, L3)
    if bad.any():
        index = tuple(int(i) for i in np.argwhere(bad)[0]) if bad.ndim else ()
        raise ValueError(
            f"theta1 must let the linkage close: the distance d from joint 2 to joint 4 must be "
            f"in [|L2 - L3|, L2 + L3] = [{abs(L2 - L3):.6g}, {L2 + L3:.6g}]; got "
            f"theta1 = {theta1[index]:.6g}{at_index(index)}, d = {d[index]:.6g} "
            "(mask such angles with four_bar_can_close)"
        )
    u = diagonal / d[..., None]
    along = (L2**2 - L3**2 + d**2) / (2 * d)
    across = np.sqrt(np.maximum(L2**2 - along**2, 0.0))
    # Joint 3 on the right of the line p2 -> p4 makes the loop turn left there (sin theta3 > 0).
    right = np.stack([u[..., 1], -u[..., 0]], axis=-1)
    p3 = p2 + along[..., None] * u + branch * across[..., None] * right
    phi2 = np.arctan2(p3[..., 1] - p2[..., 1], p3[..., 0] - p2[..., 0])
    phi3 = np.arctan2(-p3[..., 1], -L4 - p3[..., 0])
    theta2 = wrap_angle(phi2 - theta1)
    theta3 = wrap_angle(phi3 - phi2)
    theta4 = 2 * np.pi - theta1 - theta2 - theta3
    return np.stack([theta1, theta2, theta3, theta4], axis=-1)


#: Default residual tolerance of `satisfies_pfaffian`: A and theta_dot of order 1 computed in
#: floating point leave residuals ~1e-15; 1e-9 also accepts numerical Jacobians (error ~1e-10).
PFAFFIAN_TOLERANCE = 1e-9


def satisfies_pfaffian(
    A: ArrayLike, theta_dot: ArrayLike, tol: float = PFAFFIAN_TOLERANCE
) -> bool | NDArray[np.bool_]:
    r"""Whether velocities satisfy a Pfaffian constraint A(θ) θ̇ = 0, within ``tol``.

    .. math:: \max_i \left| \left(A \dot\theta\right)_i \right| \le \text{tol}

    Parameters
    ----------
    A : array_like, shape (..., k, n)
        Pfaffian matrices.
    theta_dot : array_like, shape (..., n)
        Velocities; leading dimensions broadcast against those of ``A``.
    tol : float, optional
        Largest accepted absolute residual, non-negative.

    Returns
    -------
    bool or ndarray of bool, shape (...)
        True where the constraint holds.

    Raises
    ------
    ValueError
        If ``A`` is not an array of matrices, ``theta_dot`` does not have n entries in its last
        dimension, the batch dimensions do not broadcast, or ``tol`` is negative.

    Examples
    --------
    A rolling coin at φ = 0 may roll forward, not slide sideways:

    >>> A = rolling_coin_pfaffian([0, 0, 0, 0], r=0.5)
    >>> satisfies_pfaffian(A, [0.5, 0, 0, 1]), satisfies_pfaffian(A, [0, 0.5, 0, 1])
    (True, False)
    """
    A = as_angles(A, "A")
    if A.ndim < 2:
        raise ValueError(
            f"A must be a matrix (k, n) or an array of them (..., k, n); got {received(A)}"
        )
    theta_dot = as_array(theta_dot, "theta_dot", (A.shape[-1],))
    tol = as_nonnegative(tol, "tol")
    try:
        residual = np.einsum("...ij,...j->...i", A, theta_dot)
    except ValueError:
        raise ValueError(
            f"theta_dot of shape {theta_dot.shape} must broadcast against A of shape {A.shape}"
        ) from None
    ok = np.abs(residual).max(axis=-1, initial=0.0) <= tol
    return bool(ok) if ok.ndim == 0 else ok


def rolling_coin_pfaffian(q: ArrayLike, r: float) -> NDArray[np.float64]:
    r"""Pfaffian matrix A(q) of a coin of radius r rolling upright without slipping.

    q = (x, y, φ, θ): contact point, heading and rolling angle. Rolling means
    (ẋ, ẏ) = r θ̇ (cos φ, sin φ), that is A(q) q̇ = 0 with

    .. math::

        A(q) = \begin{bmatrix} 1 & 0 & 0 & -r\cos\phi \\ 0 & 1 & 0 & -r\sin\phi
        \end{bmatrix}

    These constraints are not integrable (nonholonomic): the coin reaches every q, so its C-space
    stays four-dimensional.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Configurations (x, y, φ, θ).
    r : float
        Radius of the coin, positive.

    Returns
    -------
    ndarray, shape (..., 2, 4)
        A(q).

    Raises
    ------
    ValueError
        If ``q`` is not a (..., 4) array of finite numbers or ``r`` is not positive.

    Examples
    --------
    >>> rolling_coin_pfaffian([0, 0, np.pi / 2, 0], r=2).round(12).tolist()
    [[1.0, 0.0, 0.0, -0.0], [0.0, 1.0, 0.0, -2.0]]
    """
    q = as_array(q, "q", (4,))
    r = as_positive(r, "r")
    phi = q[..., 2]
    A = np.zeros(q.shape[:-1] + (2, 4))
    A[..., 0, 0] = A[..., 1, 1] = 1.0
    A[..., 0, 3] = -r * np.cos(phi)
    A[..., 1, 3] = -r * np.sin(phi)
    return A


#: The old names of this module's functions (see _deprecations).
__getattr__ = _deprecations.deprecated_names(__name__, globals())
