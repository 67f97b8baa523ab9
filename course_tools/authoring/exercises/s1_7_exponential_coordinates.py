"""1.7 Exponential coordinates of rotation: Rodrigues' formula, the exponential of exponential
coordinates, the matrix logarithm, and the rotation from one frame to another."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE
from modernrobotics_lib.plotting.scene_exp_coords import plot_turn_scene

from ...checking.comparators import log_accept
from ...checking.model import POINTS_WITH_ROBUST, Case, Exercise, Mistake, array, choice, pick
from ..cases import (
    one_of,
    one_of_each,
    random_axes,
    random_rotations,
    rotation,
    skew_matrix,
    unit,
    vee,
)
from . import SETUP_WITH_TOLERANCE, Assignment

# -- Rodrigues' formula -------------------------------------------------------------------------


def rodrigues(omega_hat, theta):
    """The 3x3 rotation matrix of the turn by theta (radians) about the unit axis omega_hat (3)."""
    ### BEGIN SOLUTION
    w1, w2, w3 = omega_hat
    K = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
    ### END SOLUTION


def _rodrigues_terms(w, theta, s=1.0, c=1.0, square=True, elementwise=False):
    K = skew_matrix(w)
    K2 = K * K if elementwise else (K @ K if square else K)
    return np.eye(3) + s * np.sin(theta) * K + c * (1 - np.cos(theta)) * K2


def _rodrigues_random(rng):
    axes = random_axes(rng, 12)
    angles = rng.uniform(-2 * np.pi, 2 * np.pi, size=12)
    return [Case((w, float(t)), "random axis and angle") for w, t in zip(axes, angles)]


def _rodrigues_edge(rng):
    w = unit([2, -1, 2])
    return [
        Case((w, 0.0), "θ = 0: the identity"),
        Case((w, 5e-6), "θ = 5e-6"),
        Case((w, 1e-4), "small θ: no shortcut to I allowed"),
        Case((w, 0.05), "θ = 0.05: a first-order formula is off by θ²/2"),
        Case((w, np.pi), "θ = π"),
        Case((unit([1, -2, -3]), -np.pi), "θ = -π about an axis whose signs mix"),
        Case((w, 2 * np.pi), "θ = 2π: a full turn"),
        Case((unit([0, 3, 4]), 10 * np.pi + 0.3), "a large angle"),
    ]


def _rodrigues_robust(rng):
    w = unit([2, -1, 2])
    return [
        Case((w, 8e-7), "θ = 8e-7: under the book's 1e-6 shortcut to I"),
        Case((unit([1, 3, -2]), -9e-7), "θ = -9e-7, under the book's shortcut"),
        Case((w, 1e-9), "tiny θ = 1e-9"),
    ]


RODRIGUES = Exercise(
    solution=rodrigues,
    instructions=r"""
## Exercise: Rodrigues' formula

The rotation by the angle $\theta$ (radians, right-hand rule) about the unit axis
$\hat\omega = (\hat\omega_1, \hat\omega_2, \hat\omega_3)$ is the matrix exponential

$$\text{Rot}(\hat\omega, \theta) = e^{[\hat\omega]\theta}
  = I + \sin\theta\,[\hat\omega] + (1 - \cos\theta)\,[\hat\omega]^2,
\qquad
[\hat\omega] = \begin{bmatrix} 0 & -\hat\omega_3 & \hat\omega_2 \\
                              \hat\omega_3 & 0 & -\hat\omega_1 \\
                              -\hat\omega_2 & \hat\omega_1 & 0 \end{bmatrix},$$

where $[\hat\omega]^2 = [\hat\omega][\hat\omega]$ is a matrix product (`K @ K` in numpy, not
`K * K` or `K**2`, which work element by element).

Write `rodrigues(omega_hat, theta)`: `omega_hat` is a numpy array of shape (3,) with norm 1
(you need not normalise it), `theta` a float in radians, of any sign and size; return the 3×3
rotation matrix. The formula holds for every θ, including 0, tiny angles and π: no special case
is needed, and none is allowed (a shortcut $R = I$ for small θ is wrong by about θ).

{{accepted}}
""",
    reference=ml.rotation_from_axis_angle,
    output=array(3, 3, group="SO3"),
    cases={
        "example": one_of(
            Case((np.array([0, np.sqrt(3) / 2, 0.5]), np.pi / 6), "30 degrees, book example"),
            Case((unit([1, 2, 2]), 0.7), "0.7 rad about (1, 2, 2)/3"),
            Case((unit([-2, 1, 2]), 1.2), "1.2 rad about (-2, 1, 2)/3"),
            Case((unit([1, -1, 1]), -0.9), "-0.9 rad about (1, -1, 1)/√3"),
            Case((unit([2, 3, 6]), 2.1), "2.1 rad about (2, 3, 6)/7"),
            Case((unit([6, -2, 3]), 0.4), "0.4 rad about (6, -2, 3)/7"),
        ),
        "basic": one_of_each(
            (
                Case((np.array([1.0, 0, 0]), np.pi / 2), "90 degrees about x"),
                Case((np.array([1.0, 0, 0]), -np.pi / 3), "-60 degrees about x"),
            ),
            (
                Case((np.array([0, 1.0, 0]), np.pi / 2), "90 degrees about y"),
                Case((np.array([0, 1.0, 0]), 2 * np.pi / 3), "120 degrees about y"),
            ),
            (
                Case((np.array([0, 0, 1.0]), np.pi / 2), "90 degrees about z"),
                Case((np.array([0, 0, 1.0]), np.pi / 4), "45 degrees about z"),
            ),
            (
                Case((unit([1, 2, 2]), 1.0), "1 rad about (1, 2, 2)/3"),
                Case((unit([2, -1, 2]), 1.3), "1.3 rad about (2, -1, 2)/3"),
            ),
            (
                Case((unit([-1, 1, 3]), -2.0), "a negative angle"),
                Case((unit([3, 1, -1]), -1.5), "a negative angle"),
            ),
        ),
        "random": _rodrigues_random,
        "edge": _rodrigues_edge,
        "robust": _rodrigues_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="θ = 0, small θ (5e-6, 1e-4, 0.05), θ = ±π, a full turn, large angles",
    robust_text="angles under the book's 1e-6 shortcut to I (θ = 8e-7, -9e-7, 1e-9), where "
    "R - I is still larger than the tolerance",
    mistakes=[
        Mistake(
            "the sign of the sin θ term is flipped (or [ω̂] is transposed): you returned "
            "R^T, the rotation by -θ; R = I + sin θ [ω̂] + (1 - cos θ) [ω̂]^2 with "
            "[ω̂] = [[0, -ω3, ω2], [ω3, 0, -ω1], [-ω2, ω1, 0]]",
            lambda w, t: _rodrigues_terms(w, t, s=-1.0),
        ),
        Mistake(
            "the sign of the (1 - cos θ) term is flipped: R = I + sin θ [ω̂] + (1 - cos θ) [ω̂]^2",
            lambda w, t: _rodrigues_terms(w, t, c=-1.0),
        ),
        Mistake(
            "[ω̂]^2 computed element-wise (K * K or K**2): square the matrix, K @ K",
            lambda w, t: _rodrigues_terms(w, t, elementwise=True),
        ),
        Mistake(
            "[ω̂] instead of [ω̂]^2 in the (1 - cos θ) term",
            lambda w, t: _rodrigues_terms(w, t, square=False),
        ),
        Mistake(
            "cos θ instead of (1 - cos θ) in front of [ω̂]^2",
            lambda w, t: (
                np.eye(3) + np.sin(t) * skew_matrix(w) + np.cos(t) * skew_matrix(w) @ skew_matrix(w)
            ),
        ),
        Mistake(
            "θ converted from degrees: θ is already in radians",
            lambda w, t: _rodrigues_terms(w, np.deg2rad(t)),
        ),
        Mistake(
            "θ converted to degrees: numpy's sin and cos take radians",
            lambda w, t: _rodrigues_terms(w, np.rad2deg(t)),
        ),
        Mistake(
            "the identity I left out: R = I + sin θ [ω̂] + (1 - cos θ) [ω̂]^2",
            lambda w, t: _rodrigues_terms(w, t) - np.eye(3),
        ),
        Mistake(
            "a shortcut R = I for small θ: the formula is exact for every θ, no special case "
            "is needed",
            lambda w, t: np.eye(3) if abs(t) < 1e-2 else _rodrigues_terms(w, t),
        ),
        Mistake(
            "the first-order formula I + θ[ω̂] (a small-angle approximation): use sin θ and "
            "(1 - cos θ) [ω̂]^2, exact for every θ",
            lambda w, t: np.eye(3) + t * skew_matrix(w),
        ),
    ],
)

# -- the exponential of exponential coordinates -------------------------------------------------


def exp_so3(omega_theta):
    """The 3x3 rotation matrix of the exponential coordinates omega_theta (3)."""
    ### BEGIN SOLUTION
    w = np.asarray(omega_theta, dtype=float)
    theta = np.linalg.norm(w)
    if theta == 0:
        return np.eye(3)
    w1, w2, w3 = w / theta
    K = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
    ### END SOLUTION


def _exp_random(rng):
    axes = random_axes(rng, 12)
    angles = rng.uniform(0.01, 2 * np.pi, size=12)
    return [Case((w * t,), "random exponential coordinates") for w, t in zip(axes, angles)]


def _exp_edge(rng):
    w = unit([2, -1, 2])
    return [
        Case((np.zeros(3),), "ω̂θ = 0: the identity (the axis is undefined)"),
        Case((w * 5e-6,), "θ = 5e-6"),
        Case((unit([1, 2, -2]) * 1e-4,), "θ = 1e-4: no shortcut to I allowed"),
        Case((w * 5e-3,), "θ = 5e-3"),
        Case((unit([1, -2, -3]) * np.pi,), "θ = π about an axis whose signs mix"),
        Case((w * 2 * np.pi,), "θ = 2π: a full turn"),
        Case((unit([0, -3, 4]) * 10,), "θ = 10 rad"),
        Case((np.array([0, 0, -2.0]),), "a negative entry: θ = 2 about -z"),
    ]


def _exp_robust(rng):
    w = unit([2, -1, 2])
    return [
        Case((w * 8e-7,), "θ = 8e-7: under the book's 1e-6 shortcut to I"),
        Case((np.array([4.8e-7, -6.4e-7, 0.0]),), "θ = 8e-7 about (0.6, -0.8, 0)"),
        Case((w * 1e-9,), "tiny θ = 1e-9"),
    ]


def _exp_terms(w, theta, axis=None):
    """Rodrigues' formula on the axis ``axis`` (default w / theta)."""
    axis = np.asarray(w, dtype=float) / theta if axis is None else axis
    return _rodrigues_terms(axis, theta)


def _norm(w) -> float:
    return float(np.linalg.norm(np.asarray(w, dtype=float)))


EXP_SO3 = Exercise(
    solution=exp_so3,
    instructions=r"""
## Exercise: from exponential coordinates to a rotation

The three exponential coordinates $\hat\omega\theta \in \mathbb R^3$ of a rotation hold its
axis and its angle in one vector: $\theta = \|\hat\omega\theta\|$ and
$\hat\omega = \hat\omega\theta / \theta$ (an angle θ ≥ 0; a vector pointing the other way is a
rotation about the opposite axis). Split them into axis and angle, then use Rodrigues' formula,
$e^{[\hat\omega]\theta} = I + \sin\theta\,[\hat\omega] + (1 - \cos\theta)\,[\hat\omega]^2$.

Only $\hat\omega\theta = 0$ needs its own line: θ = 0, the axis is undefined, and the rotation
is $I$. Use exactly that test, `theta == 0`: for every θ > 0, however small, the division by θ
and the formula are exact (a shortcut $R = I$ for θ below some threshold is wrong by about θ).

Write `exp_so3(omega_theta)`: `omega_theta` is a numpy array of shape (3,); return the 3×3
rotation matrix. You may call your `rodrigues`.

{{accepted}}
""",
    reference=ml.rotation_from_exp_coords,
    output=array(3, 3, group="SO3"),
    cases={
        "example": one_of(
            Case((np.array([0, 0, np.pi / 2]),), "a quarter turn about z: ω̂θ = (0, 0, π/2)"),
            Case((unit([1, 2, 2]) * 1.2,), "1.2 rad about (1, 2, 2)/3"),
            Case((unit([-2, 1, 2]) * 0.8,), "0.8 rad about (-2, 1, 2)/3"),
            Case((unit([2, -3, 6]) * 2.0,), "2 rad about (2, -3, 6)/7"),
            Case((unit([1, 1, -1]) * 1.5,), "1.5 rad about (1, 1, -1)/√3"),
        ),
        "basic": one_of_each(
            (
                Case(
                    (np.array([0, np.sqrt(3) / 2, 0.5]) * np.pi / 6,), "30° about (0, 0.866, 0.5)"
                ),
                Case((np.array([0.6, 0, 0.8]) * np.pi / 4,), "45° about (0.6, 0, 0.8)"),
            ),
            (
                Case((np.array([1.0, 0, 0]),), "1 rad about x"),
                Case((np.array([0, -1.5, 0]),), "1.5 rad about -y"),
            ),
            (
                Case((np.array([1.0, 2, 2]),), "θ = 3 about (1, 2, 2)/3"),
                Case((np.array([-2.0, 1, 2]),), "θ = 3 about (-2, 1, 2)/3"),
            ),
            (
                Case((np.array([-0.2, 0.1, 0.3]),), "a small general rotation"),
                Case((np.array([0.25, -0.3, 0.1]),), "a small general rotation"),
            ),
        ),
        "random": _exp_random,
        "edge": _exp_edge,
        "robust": _exp_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="ω̂θ = 0, small θ (5e-6, 1e-4, 5e-3), θ = π, 2π and 10, negative entries",
    robust_text="angles under the book's 1e-6 shortcut to I (θ = 8e-7, 1e-9), where R - I is "
    "still larger than the tolerance",
    mistakes=[
        Mistake(
            "ω̂θ used as the axis without dividing by θ = ‖ω̂θ‖: the axis in Rodrigues' "
            "formula must be the unit vector ω̂ = ω̂θ / θ",
            lambda w: _exp_terms(w, _norm(w), axis=np.asarray(w, dtype=float)),
        ),
        Mistake(
            "θ taken as 1 (or the vector used as axis and angle at once): θ = ‖ω̂θ‖ and ω̂ = ω̂θ / θ",
            lambda w: _rodrigues_terms(np.asarray(w, dtype=float), 1.0),
        ),
        Mistake(
            "θ taken as the squared norm (w @ w): θ = ‖ω̂θ‖ = sqrt(w @ w)",
            lambda w: _exp_terms(w, _norm(w) ** 2, axis=np.asarray(w) / _norm(w)),
        ),
        Mistake(
            "a shortcut R = I for small θ: only ω̂θ = 0 gives I; test theta == 0",
            lambda w: np.eye(3) if _norm(w) < 1e-2 else _exp_terms(w, _norm(w)),
        ),
        Mistake(
            "the first-order formula I + [ω̂θ] (a small-angle approximation): split into ω̂ "
            "and θ and use Rodrigues' formula",
            lambda w: np.eye(3) + skew_matrix(w),
        ),
        Mistake(
            "the sign of the sin θ term is flipped: you returned R^T, the rotation by -θ",
            lambda w: _exp_terms(w, -_norm(w), axis=np.asarray(w) / _norm(w)),
        ),
    ],
)

# -- the logarithm of a rotation ----------------------------------------------------------------


def log_so3(R):
    """The exponential coordinates (3) of the rotation R (3x3), with the angle in [0, pi]."""
    ### BEGIN SOLUTION
    R = np.asarray(R, dtype=float)
    c = (np.trace(R) - 1) / 2  # cos(theta)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2  # sin(theta) w
    s = np.linalg.norm(w)  # sin(theta)
    theta = np.arctan2(s, c)
    if theta == 0:
        return np.zeros(3)
    if c >= 0:
        # theta <= pi/2: the antisymmetric part, (R - R^T)/2 = sin(theta) [w]
        return w * (theta / s)
    # theta > pi/2: the symmetric part, (R + R^T)/2 = cos(theta) I + (1 - cos(theta)) w w^T
    B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    k = int(np.argmax(np.diag(B)))
    u = B[:, k] / np.sqrt(B[k, k])
    if u @ w < 0:
        u = -u
    return u * theta
    ### END SOLUTION


def _log_random(rng):
    axes = random_axes(rng, 12)
    angles = rng.uniform(0.01, np.pi - 0.01, size=12)
    return [Case((rotation(w, float(t)),), "random rotation") for w, t in zip(axes, angles)]


def _log_edge(rng):
    return [
        Case((np.eye(3),), "the identity: θ = 0"),
        Case((rotation(unit([2, -1, 2]), 1e-9),), "tiny θ = 1e-9"),
        Case((rotation(unit([-1, 3, 2]), 5e-6),), "θ = 5e-6: no shortcut to 0 allowed"),
        Case((np.diag([1.0, -1, -1]),), "θ = π about x (±ω̂ both right)"),
        Case((np.diag([-1.0, -1, 1]),), "θ = π about z (±ω̂ both right)"),
        Case(
            (rotation(unit([1, 1, -1]), np.pi),),
            "θ = π about an axis whose signs mix; rounding puts (tr R - 1)/2 below -1",
        ),
        Case((rotation(unit([1, -2, 2]), np.pi - 2e-3),), "θ = π - 2e-3: tr R + 1 = 4e-6"),
        Case((rotation(unit([-2, 1, 1]), np.pi - 0.02),), "θ = π - 0.02"),
        Case((rotation(unit([-1, -2, 2]), np.pi / 2 + 0.1),), "θ just above π/2, mixed signs"),
        Case(
            (rotation(unit([0, -3, 1]), 2.5),),
            "θ = 2.5 about an axis with ω̂1 = 0 and its largest entry negative",
        ),
        Case((rotation(unit([1, 0, 1]), 2 * np.pi + 0.5),), "a rotation by 2π + 0.5"),
        Case((rotation(unit([2, 1, -2]), -(np.pi - 0.2)),), "a rotation by -(π - 0.2)"),
    ]


def _log_robust(rng):
    mixed = unit([1, -2, 2])
    return [
        Case((rotation(unit([2, -1, 2]), 8e-7),), "θ = 8e-7: under the book's 1e-6 shortcut to 0"),
        Case((rotation(unit([1, 2, 3]), np.pi),), "θ = π about a general axis: tr R is not -1"),
        Case((rotation(mixed, np.pi),), "θ = π about an axis whose signs mix, tr R + 1 = 2e-16"),
        Case((rotation(unit([3, -4, 12]), np.pi - 1e-5),), "θ = π - 1e-5"),
        Case((rotation(mixed, np.pi - 3e-7),), "θ = π - 3e-7"),
        Case((rotation(unit([-2, 1, 1]), np.pi - 5e-4),), "θ = π - 5e-4: tr R + 1 = 2.5e-7"),
    ]


def _angle(R) -> float:
    return float(np.arccos(np.clip((np.trace(np.asarray(R, dtype=float)) - 1) / 2, -1, 1)))


def _log_general(R, sign=1.0, with_theta=True):
    """The antisymmetric-part formula (R - R^T) / (2 sin θ), used for every θ."""
    R = np.asarray(R, dtype=float)
    theta = _angle(R)
    w = sign * vee(R - R.T) / (2 * np.sin(theta))
    return w * theta if with_theta else w


def _log_pi_branch(R, column=None):
    """ω̂π from (R + I)/2 = ω̂ω̂^T, right at θ = π only."""
    B = (np.asarray(R, dtype=float) + np.eye(3)) / 2
    k = int(np.argmax(np.diag(B))) if column is None else column
    return B[:, k] / np.sqrt(B[k, k]) * np.pi


def _log_two_branches(R, near_pi):
    """The general formula, and the θ = π formula where ``near_pi(R)`` says so."""
    R = np.asarray(R, dtype=float)
    if _angle(R) == 0:
        return np.zeros(3)
    return _log_pi_branch(R) if near_pi(R) else _log_general(R)


def _log_written_out(R, sign_fix=True, small=0.0):
    """The solution's formulas, written out again (the mistakes vary them)."""
    R = np.asarray(R, dtype=float)
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    theta = float(np.arccos(c))
    w_sin = vee(R - R.T) / 2
    if theta <= small:
        return np.zeros(3)
    if c >= 0:
        return w_sin * (theta / np.sin(theta))
    B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    k = int(np.argmax(np.diag(B)))
    w = B[:, k] / np.sqrt(B[k, k])
    if sign_fix and w @ w_sin < 0:
        w = -w
    return w * theta


def _log_arcsin(R):
    R = np.asarray(R, dtype=float)
    w_sin = vee(R - R.T) / 2
    s = np.linalg.norm(w_sin)
    return np.zeros(3) if s == 0 else w_sin / s * np.arcsin(min(s, 1.0))


LOG_SO3 = Exercise(
    solution=log_so3,
    instructions=r"""
## Exercise: the logarithm of a rotation

Return the exponential coordinates $\hat\omega\theta$ of a rotation $R$, with
$\theta \in [0, \pi]$, by the accurate logarithm of the reading. It rests on three identities
of Rodrigues' formula:

$$\operatorname{tr} R = 1 + 2\cos\theta, \qquad
\tfrac12(R - R^{\mathsf T}) = \sin\theta\,[\hat\omega], \qquad
\tfrac12(R + R^{\mathsf T}) = \cos\theta\, I + (1 - \cos\theta)\,\hat\omega\hat\omega^{\mathsf T}.$$

1. $c = \frac12(\operatorname{tr} R - 1)$ is $\cos\theta$, and the vector $w$ of
   $[w] = \frac12(R - R^{\mathsf T})$ is $\sin\theta\,\hat\omega$, so $\|w\| = \sin\theta$ and
   $\theta = \operatorname{atan2}(\|w\|, c)$, accurate for every θ. (With `np.arccos(c)`
   instead, clip first, `np.clip(c, -1, 1)`: rounding can put $c$ a hair outside $[-1, 1]$.)
2. If `theta == 0` (exactly: $R = I$ up to rounding), return $0$: the axis is undefined.
3. If $c \ge 0$ ($\theta \le \pi/2$): $\hat\omega\theta = \frac{\theta}{\|w\|}\,w$, exact
   for every small θ > 0 (a shortcut "return 0 when θ is small" is wrong by about θ).
4. If $c < 0$ ($\theta > \pi/2$): $\hat\omega\hat\omega^{\mathsf T} =
   \big(\frac12(R + R^{\mathsf T}) - cI\big)/(1 - c)$. Its column $k$ is
   $\hat\omega_k\hat\omega$: take the column with the largest diagonal entry and divide it by
   the square root of that entry. That is $\pm\hat\omega$; keep the sign with
   $\hat\omega \cdot w \ge 0$ (at θ = π, where $w = 0$, both signs are right).

Why not the book's $[\hat\omega] = (R - R^{\mathsf T})/(2\sin\theta)$ all the way to π?
Near π both $R - R^{\mathsf T}$ and $\sin\theta$ are tiny, and $\sin\theta$ taken from the
rounded $c$ keeps a relative accuracy of only about $10^{-16}/(\pi - \theta)^2$. A test
"$\operatorname{tr} R = -1$" does not rescue it: with `==` it misses the half turns whose rounded
trace is $-1$ + a few $10^{-16}$, and `np.isclose` (default tolerance about $10^{-5}$ on the
trace) sends every rotation within about $3\times10^{-3}$ rad of π to the θ = π formula,
which is wrong there. The switch of step 4 sits at $c = 0$, far from both ends.

Write `log_so3(R)`: `R` is a 3×3 rotation matrix (a numpy array); return $\hat\omega\theta$,
shape (3,).

{{accepted}}
""",
    reference=ml.exp_coords_from_rotation,
    output=array(3),
    compared="At θ = π both ω̂π and -ω̂π are accepted; a result longer than π (θ outside "
    "[0, π]) is not.",
    cases={
        "example": one_of(
            Case(
                (rotation(np.array([0, np.sqrt(3) / 2, 0.5]), np.pi / 6),),
                "30 degrees about (0, 0.866, 0.5)",
            ),
            Case((rotation(unit([1, 2, 2]), 0.8),), "0.8 rad about (1, 2, 2)/3"),
            Case((rotation(unit([2, -1, 2]), 1.9),), "1.9 rad about (2, -1, 2)/3"),
            Case((rotation(unit([-3, 2, 6]), 2.5),), "2.5 rad about (-3, 2, 6)/7"),
            Case((rotation(unit([1, -1, -1]), 1.2),), "1.2 rad about (1, -1, -1)/√3"),
        ),
        "basic": lambda rng: [
            Case((rotation(np.array([0, 0, 1.0]), np.pi / 2),), "90° about z"),
            Case((rotation(unit([1, 2, 2]), 1.0),), "1 rad about (1, 2, 2)/3"),
            Case((rotation(unit([-1, 1, 3]), 2.5),), "2.5 rad"),
            Case((rotation(unit([1, 1, 0]), -1.0),), "a negative angle: θ comes back positive"),
        ],
        "random": _log_random,
        "edge": _log_edge,
        "robust": _log_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="the identity, small θ (1e-9, 5e-6), θ = π about coordinate axes and about an "
    "axis whose signs mix (either sign of ω̂ is right), θ = π - 2e-3 and π - 0.02, θ just above "
    "π/2, rotations by more than 2π and by negative angles",
    robust_text="half turns about general axes, whose rounded trace is not -1, and rotations "
    "within 5e-4 to 3e-7 of a half turn, where (R - R^T)/(2 sin θ) loses its digits; and "
    "θ = 8e-7, under the book's 1e-6 shortcut to 0",
    accept=log_accept,
    mistakes=[
        Mistake(
            "ω̂ returned without θ: the exponential coordinates are the product ω̂θ",
            lambda R: _log_general(R, with_theta=False),
        ),
        Mistake(
            "the sign of ω̂ is flipped: [ω̂] sin θ = (R - R^T) / 2, not (R^T - R) / 2",
            lambda R: _log_general(R, sign=-1.0),
        ),
        Mistake("θ in degrees: return radians", lambda R: np.rad2deg(_log_general(R))),
        Mistake(
            "the θ = π formula (R + I)/2 = ω̂ω̂^T used for a rotation that is only close to π: "
            "np.isclose(np.trace(R), -1) with its default tolerance (about 1e-5 on the trace) "
            "takes every θ within about 3e-3 of π. (R + I)/2 is ω̂ω̂^T only at θ = π exactly; "
            "follow step 4, with the actual θ, for every θ > π/2",
            lambda R: _log_two_branches(R, lambda M: np.isclose(np.trace(M), -1)),
        ),
        Mistake(
            "the formula (R - R^T) / (2 sin θ) used too close to π, even at θ = π: an exact "
            "test tr R == -1 (or θ == π) misses the half turns whose rounded trace is -1 + a "
            "few 1e-16, and (R - R^T) / (2 sin θ) then divides rounding noise by "
            "sin θ ≈ 1e-8. Follow step 4 for every θ > π/2",
            lambda R: _log_two_branches(R, lambda M: np.trace(M) == -1),
        ),
        Mistake(
            "the formula (R - R^T) / (2 sin θ) used too close to π: there sin θ, computed from "
            "(tr R - 1)/2, loses its accuracy (a relative error of about 1e-16 / (π - θ)^2: "
            "1e-6 at π - 1e-5, everything at the π - 1e-8 that rounding makes of an exact half "
            "turn); an exact test tr R == -1, or a small threshold on π - θ, leaves that band "
            "to it. Follow step 4 for every θ > π/2",
            lambda R: _log_two_branches(R, lambda M: np.pi - _angle(M) < 1e-6),
        ),
        Mistake(
            "the sign of ω̂ near π not chosen: the column of ω̂ω̂^T gives ±ω̂; for θ < π "
            "only the sign with ω̂ · w >= 0, w = vee(R - R^T)/2, is right",
            lambda R: _log_written_out(R, sign_fix=False),
        ),
        Mistake(
            "a shortcut ω̂θ = 0 for small θ: only θ == 0 gives 0; for every θ > 0 the formula "
            "of step 3 is exact",
            lambda R: np.zeros(3) if _angle(R) < 1e-2 else _log_written_out(R),
        ),
        Mistake(
            "θ from arcsin ‖w‖: arcsin gives θ ≤ π/2 only; θ = atan2(‖w‖, (tr R - 1)/2)",
            _log_arcsin,
        ),
    ],
)

# -- the rotation from one frame to another -----------------------------------------------------


def rotation_between(R_sa, R_sb):
    """The exponential coordinates (3), axis in {a}, angle in [0, pi], of the rotation carrying
    {a} onto {b}; R_sa and R_sb (3x3) are their orientations in {s}."""
    ### BEGIN SOLUTION
    # R_sb = R_sa Rot(w_a, theta): a turn about an axis fixed in {a} post-multiplies, so the
    # turn is R_ab = R_sa^T R_sb; its logarithm as in log_so3 (or call your log_so3)
    R = np.asarray(R_sa, dtype=float).T @ np.asarray(R_sb, dtype=float)
    c = (np.trace(R) - 1) / 2
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    theta = np.arctan2(np.linalg.norm(w), c)
    if theta == 0:
        return np.zeros(3)
    if c >= 0:
        return w * (theta / np.linalg.norm(w))
    B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    k = int(np.argmax(np.diag(B)))
    u = B[:, k] / np.sqrt(B[k, k])
    return (u if u @ w >= 0 else -u) * theta
    ### END SOLUTION


def _between_random(rng):
    Rs = random_rotations(rng, 24)
    return [Case((Rs[i], Rs[i + 12]), "random orientations") for i in range(12)]


def _between_edge(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((R, R), "the same orientation: 0"),
        Case((np.eye(3), rotation(unit([1, -2, 2]), 1.0)), "R_sa = I: the log of R_sb"),
        Case((rotation(unit([1, -2, 2]), 1.0), np.eye(3)), "R_sb = I"),
        Case((np.eye(3), np.diag([-1.0, -1, 1])), "a half turn about z_a between them (±)"),
        Case((np.diag([1.0, -1, -1]), np.eye(3)), "a half turn about x_a between them (±)"),
        Case((R, R @ rotation(unit([2, 1, -1]), np.pi - 2e-3)), "nearly a half turn"),
        Case((R, R @ rotation(unit([-1, 3, 1]), 5e-6)), "almost the same orientation"),
    ]


def _between_robust(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((R, R @ rotation(unit([2, 1, -1]), np.pi)), "a half turn about a general axis"),
        Case((R, R @ rotation(unit([1, -2, 2]), np.pi - 3e-7)), "θ = π - 3e-7"),
        Case((R, R @ rotation(unit([-1, 3, 1]), 8e-7)), "θ = 8e-7, under the book's shortcut"),
    ]


ROTATION_BETWEEN = Exercise(
    solution=rotation_between,
    instructions=r"""
## Exercise: the rotation from one frame to another

Two frames {a} and {b} share their origin and have the orientations $R_{sa}$ and $R_{sb}$ in
the fixed frame {s}. Turning {a} about one axis, by one angle, brings it onto {b}. Find that
turn, with its axis written in **{a}** (the coordinates a sensor fixed to {a} would report):
start from what a turn about an axis fixed in the moving frame does to its orientation
(section 1.5), then solve for the turn.

Exponential coordinates do **not** subtract: $\log R_{sb} - \log R_{sa}$ is not the turn
(except for rotations about one common axis).

Write `rotation_between(R_sa, R_sb)`: both are 3×3 rotation matrices (numpy arrays); return
the exponential coordinates $\hat\omega\theta$ of the turn, axis in {a}, with
$\theta \in [0, \pi]$, as in `log_so3` (you may call your `log_so3`).

{{accepted}}
""",
    reference=lambda R_sa, R_sb: ml.exp_coords_from_rotation(np.asarray(R_sa).T @ R_sb),
    output=array(3),
    compared="When the two frames are a half turn apart (θ = π) both ω̂π and -ω̂π are "
    "accepted; a result longer than π is not.",
    cases={
        "example": lambda rng: [
            Case(
                (rotation([0, 0, 1.0], np.pi / 2), np.array([[0, 0, 1.0], [1, 0, 0], [0, 1, 0]])),
                "{a} is {s} turned 90° about z; {b} a cyclic permutation of the axes",
            )
        ],
        "basic": lambda rng: [
            Case((rotation([0, 0, 1.0], 0.3), rotation([0, 0, 1.0], 1.0)), "about one axis"),
            Case((rotation([1.0, 0, 0], np.pi / 2), rotation([0, 1.0, 0], np.pi / 2)), "x, y"),
            Case((rotation(unit([1, 2, 2]), 1.0), rotation(unit([-1, 0, 1]), 2.0)), "general"),
        ],
        "random": _between_random,
        "edge": _between_edge,
        "robust": _between_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="equal orientations, one of them the identity, frames a half turn apart about a "
    "coordinate axis (either sign) and nearly so (π - 2e-3), nearly equal orientations (5e-6)",
    robust_text="frames a half turn apart about a general axis, or within 3e-7 of it, and "
    "θ = 8e-7, where the book's logarithm loses its digits or returns 0",
    accept=log_accept,
    kind="derive",
    mistakes=[
        Mistake(
            "the axis written in {s}: log(R_sb R_sa^T) is the same turn read in the fixed "
            "frame (it pre-multiplies R_sa); the axis in {a} is that of R_ab = R_sa^T R_sb",
            lambda A, B: _log_written_out(np.asarray(B) @ np.asarray(A).T),
        ),
        Mistake(
            "the rotation from {b} to {a} (the opposite sign): R_ab = R_sa^T R_sb, not "
            "R_sb^T R_sa = R_ba",
            lambda A, B: _log_written_out(np.asarray(B).T @ np.asarray(A)),
        ),
        Mistake(
            "R_sa R_sb^T = R_sa R_bs: the subscripts do not cancel; R_ab = R_as R_sb = R_sa^T R_sb",
            lambda A, B: _log_written_out(np.asarray(A) @ np.asarray(B).T),
        ),
        Mistake(
            "exponential coordinates subtracted (log R_sb - log R_sa): that holds only for "
            "rotations about one common axis; take the log of R_ab = R_sa^T R_sb",
            lambda A, B: _log_written_out(B) - _log_written_out(A),
        ),
    ],
)

# -- a scene: a body turned about a drawn axis (three linked parts) -----------------------------

#: The scenes: the axis's azimuth and elevation and the turn, in degrees, as drawn. The shared
#: release shows the first; each student of a class gets one of them (all three parts the same
#: one), each with a general axis and a turn short of a half turn.
SCENES = (
    (60.0, 30.0, 120.0),
    (50.0, 20.0, 100.0),
    (-30.0, 40.0, 150.0),
    (120.0, -25.0, 80.0),
    (200.0, 35.0, 135.0),
    (-100.0, 15.0, 110.0),
)
#: The orientation of {b} before the turn ({s} turned 90° about z_s).
SCENE_R_START = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])


def _scene_figure(rng=None):
    return plot_turn_scene(*pick(rng, SCENES), SCENE_R_START)


def _scene_case(rng, args_of) -> list[Case]:
    """The worked example of one part of the scene drawn by ``rng`` (None: the shared
    release's): ``args_of(azimuth, elevation, turn)`` gives its inputs."""
    azimuth, elevation, turn = pick(rng, SCENES)
    note = f"the drawn scene: azimuth {azimuth:g}°, elevation {elevation:g}°, turn {turn:g}°"
    return [Case(args_of(azimuth, elevation, turn), note)]


SCENE_CAPTION = r"""
{{figure}}

*The scene.* The axis passes through the origin of {s}. Its **azimuth** is the angle, in the
$x_s$–$y_s$ plane, from $x_s$ towards $y_s$ to the axis's shadow in that plane; its
**elevation** is the angle from that plane up towards $z_s$ (both in degrees; the drawn
direction $\hat\omega$ points away from the origin). The body's frame {b} is turned about
that axis, which stays fixed in {s}, by the **turn** (degrees, right-handed about
$\hat\omega$: thumb along $\hat\omega$, fingers curl the positive way). Your worked examples
(parts 1 to 3) are {{example}}; before the turn {b} is {s} turned 90° about $z_s$
($x_b = y_s$, $y_b = -x_s$, $z_b = z_s$).
"""


def _scene_axis(azimuth, elevation, polar=False, swapped=False):
    a, e = np.radians(azimuth), np.radians(elevation)
    if polar:
        return np.array([np.sin(e) * np.cos(a), np.sin(e) * np.sin(a), np.cos(e)])
    if swapped:
        return np.array([np.cos(e) * np.sin(a), np.cos(e) * np.cos(a), np.sin(e)])
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def _wrapped(turn_deg):
    """The turn in radians, in [-π, π): the same rotation."""
    return (np.radians(turn_deg) + np.pi) % (2 * np.pi) - np.pi


def scene_exp_coords(azimuth, elevation, turn):
    """The exponential coordinates (3), angle in [0, pi], of the scene's turn, from its azimuth,
    elevation and turn in degrees."""
    ### BEGIN SOLUTION
    a, e, t = np.radians([azimuth, elevation, turn])
    w = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    t = (t + np.pi) % (2 * np.pi) - np.pi  # the same turn, in [-pi, pi)
    return w * t  # a negative t is the turn |t| about -w
    ### END SOLUTION


def _scene_exp_reference(azimuth, elevation, turn):
    R = ml.rotation_from_axis_angle(_scene_axis(azimuth, elevation), np.radians(turn))
    return ml.exp_coords_from_rotation(R)


def _scene_exp_random(rng):
    out = []
    for _ in range(12):
        a, e, t = rng.uniform(-180, 180), rng.uniform(-85, 85), rng.uniform(-350, 350)
        out.append(Case((float(a), float(e), float(t)), "random axis and turn"))
    return out


SCENE_EXP_COORDS = Exercise(
    solution=scene_exp_coords,
    instructions=r"""
## Exercise: a body turned about a drawn axis (1 of 3): the exponential coordinates

This problem has three parts on one scene; each part's function takes what the earlier parts
found as its inputs, so each is graded on its own.
"""
    + SCENE_CAPTION
    + r"""
Write `scene_exp_coords(azimuth, elevation, turn)`: the three angles of the scene, in degrees
(floats of any sign; a turn may exceed a full turn); return the exponential coordinates
$\hat\omega\theta$ of the turn, shape (3,), as the logarithm gives them: $\theta \in [0, \pi]$.
Work out the unit axis from the two drawn angles, and which $\hat\omega\theta$ in the ball
$\|\hat\omega\theta\| \le \pi$ is the same rotation as the drawn turn.

{{accepted}}
""",
    reference=_scene_exp_reference,
    output=array(3),
    compared="For a half turn both ω̂π and -ω̂π are accepted; a result longer than π is not.",
    cases={
        "example": lambda rng: _scene_case(rng, lambda *angles: angles),
        "basic": lambda rng: [
            Case((0.0, 0.0, 90.0), "a quarter turn about x_s"),
            Case((90.0, 0.0, 45.0), "45° about y_s"),
            Case((0.0, 90.0, 30.0), "30° about z_s"),
            Case((135.0, -45.0, 100.0), "an axis below the x_s-y_s plane"),
        ],
        "random": _scene_exp_random,
        "edge": lambda rng: [
            Case((30.0, 20.0, 0.0), "no turn: 0"),
            Case((30.0, 20.0, 180.0), "a half turn (either sign)"),
            Case((-70.0, 10.0, -180.0), "a half turn the other way (either sign)"),
            Case((30.0, 20.0, 270.0), "270°: a quarter turn about -ω̂"),
            Case((200.0, -30.0, -90.0), "a negative turn: θ ≥ 0 about -ω̂"),
            Case((30.0, 20.0, 360.0), "a full turn: the identity, 0"),
            Case((45.0, 60.0, 540.0), "540°: a half turn (either sign)"),
            Case((123.0, 90.0, 50.0), "elevation 90°: the axis is z_s, whatever the azimuth"),
            Case((10.0, -90.0, 50.0), "elevation -90°: the axis is -z_s"),
        ],
    },
    edge_text="no turn, half turns (either sign), turns beyond a half turn, negative and full "
    "turns, a vertical axis",
    accept=log_accept,
    kind="scene",
    figure=_scene_figure,
    mistakes=[
        Mistake(
            "the angles left in degrees: numpy's sin and cos, and θ, are in radians",
            lambda a, e, t: _scene_axis(np.degrees(a), np.degrees(e)) * ((t + 180) % 360 - 180),
        ),
        Mistake(
            "the elevation read from z_s (as a polar angle): it is measured from the "
            "x_s-y_s plane up, so z = sin(elevation) and the plane's part is cos(elevation)",
            lambda a, e, t: _scene_axis(a, e, polar=True) * _wrapped(t),
        ),
        Mistake(
            "sin and cos of the azimuth swapped: the azimuth runs from x_s towards y_s, so "
            "x = cos(azimuth) cos(elevation) and y = sin(azimuth) cos(elevation)",
            lambda a, e, t: _scene_axis(a, e, swapped=True) * _wrapped(t),
        ),
        Mistake(
            "the turn not brought into [-180°, 180°): a turn by more than a half turn is the "
            "turn by 360° less (θ ≤ π, in the ball)",
            lambda a, e, t: _scene_axis(a, e) * np.radians(t),
        ),
        Mistake(
            "the turn's sign dropped: a turn by -α (or by 360° - α) about ω̂ is the turn by α "
            "about -ω̂, so its exponential coordinates point along -ω̂",
            lambda a, e, t: _scene_axis(a, e) * abs(_wrapped(t)),
        ),
    ],
)


def scene_turned_frame(omega_theta, R_sb):
    """R_sb' (3x3), the orientation of {b} after the turn of exponential coordinates omega_theta
    (3, axis in {s}); R_sb (3x3) is its orientation before."""
    ### BEGIN SOLUTION
    # an axis fixed in {s} (read in the fixed frame): the turn pre-multiplies; e^[w theta]
    # as in exp_so3 (or call your exp_so3)
    w = np.asarray(omega_theta, dtype=float)
    theta = np.linalg.norm(w)
    E = np.eye(3)
    if theta > 0:
        w1, w2, w3 = w / theta
        K = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
        E = E + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
    return E @ np.asarray(R_sb, dtype=float)
    ### END SOLUTION


def _exp(w):
    return ml.rotation_from_exp_coords(np.asarray(w, dtype=float))


def _turned_random(rng):
    axes, Rs = random_axes(rng, 12), random_rotations(rng, 12)
    angles = rng.uniform(0.1, np.pi, size=12)
    return [Case((w * t, R), "random turn and start") for w, t, R in zip(axes, angles, Rs)]


def _turned_edge(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((np.zeros(3), SCENE_R_START), "no turn: the start orientation"),
        Case((np.array([0.3, -1.2, 0.4]), np.eye(3)), "{b} starts at {s}"),
        Case((unit([1, 2, -2]) * np.pi, R), "a half turn"),
        Case((R[:, 2] * 0.8, R), "about the body's own z_b, as {s} sees it"),
        Case((np.array([0, 0, -np.pi / 2]), SCENE_R_START), "back to {s}: the identity"),
    ]


SCENE_TURNED_FRAME = Exercise(
    solution=scene_turned_frame,
    instructions=r"""
## Exercise: a body turned about a drawn axis (2 of 3): the orientation after the turn

The scene of part 1: {b}, with the orientation $R_{sb}$ in {s}, is turned about the drawn
axis, which stays **fixed in {s}**, by the turn whose exponential coordinates
$\hat\omega\theta$ (in {s}) part 1 found (the figure of part 1: the solid frame {b'}).

Write `scene_turned_frame(omega_theta, R_sb)`: `omega_theta` the turn's exponential
coordinates in {s}, shape (3,); `R_sb` the 3×3 orientation of {b} before the turn; return the
orientation $R_{sb'}$ of the turned frame {b'}. Work out on which side the turn's rotation
multiplies $R_{sb}$ when its axis is read in {s} (section 1.5); you may call your `exp_so3`.

{{accepted}}
""",
    reference=lambda w, R: _exp(w) @ np.asarray(R, dtype=float),
    output=array(3, 3, group="SO3"),
    cases={
        "example": lambda rng: _scene_case(
            rng, lambda *angles: (_scene_exp_reference(*angles), SCENE_R_START)
        ),
        "basic": lambda rng: [
            Case((np.array([0, 0, np.pi / 2]), rotation([1.0, 0, 0], np.pi / 2)), "about z_s"),
            Case((np.array([np.pi / 2, 0, 0]), SCENE_R_START), "a quarter turn about x_s"),
            Case((unit([1, 2, 2]) * 1.0, rotation(unit([-1, 0, 1]), 2.0)), "general"),
        ],
        "random": _turned_random,
        "edge": _turned_edge,
    },
    edge_text="no turn, a start at {s} (either side gives the same), a half turn, a turn about "
    "the body's own axis, a turn back to {s}",
    kind="scene",
    mistakes=[
        Mistake(
            "the turn post-multiplied (R_sb e^[ω̂θ]): that turns {b} about the axis with "
            "these coordinates in {b}; an axis fixed in {s} pre-multiplies, e^[ω̂θ] R_sb",
            lambda w, R: np.asarray(R, dtype=float) @ _exp(w),
        ),
        Mistake(
            "turned the wrong way (e^[ω̂θ]^T R_sb, the turn by -θ): R_sb' = e^[ω̂θ] R_sb",
            lambda w, R: _exp(w).T @ np.asarray(R, dtype=float),
        ),
        Mistake(
            "the start orientation left out: e^[ω̂θ] alone is {b'} only if {b} starts at {s}",
            lambda w, R: _exp(w),
        ),
    ],
)


def scene_turn_back(R_sb, R_sb_turned):
    """The exponential coordinates (3), axis in {s}, angle in [0, pi], of the turn from R_sb to
    R_sb_turned (both 3x3)."""
    ### BEGIN SOLUTION
    # R_sb_turned = e^[w theta] R_sb with the axis in {s}: the turn is R_sb_turned R_sb^T;
    # its logarithm as in log_so3 (or call your log_so3)
    R = np.asarray(R_sb_turned, dtype=float) @ np.asarray(R_sb, dtype=float).T
    c = (np.trace(R) - 1) / 2
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    theta = np.arctan2(np.linalg.norm(w), c)
    if theta == 0:
        return np.zeros(3)
    if c >= 0:
        return w * (theta / np.linalg.norm(w))
    B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    k = int(np.argmax(np.diag(B)))
    u = B[:, k] / np.sqrt(B[k, k])
    return (u if u @ w >= 0 else -u) * theta
    ### END SOLUTION


def _back_reference(R1, R2):
    return ml.exp_coords_from_rotation(np.asarray(R2, dtype=float) @ np.asarray(R1).T)


def _scene_end(*angles):
    return _exp(_scene_exp_reference(*angles)) @ SCENE_R_START


def _back_random(rng):
    Rs = random_rotations(rng, 24)
    return [Case((Rs[i], Rs[i + 12]), "random orientations before and after") for i in range(12)]


def _back_edge(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((R, R), "no turn: 0"),
        Case((np.eye(3), rotation(unit([1, -2, 2]), 1.0)), "{b} starts at {s}"),
        Case((SCENE_R_START, np.diag([-1.0, 1, -1]) @ SCENE_R_START), "a half turn about y_s"),
        Case((R, rotation(unit([2, 1, -1]), np.pi - 2e-3) @ R), "nearly a half turn"),
        Case((R, rotation(unit([-1, 3, 1]), 5e-6) @ R), "nearly no turn (5e-6)"),
    ]


def _back_robust(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((R, rotation(unit([2, 1, -1]), np.pi) @ R), "a half turn about a general axis"),
        Case((R, rotation(unit([1, -2, 2]), np.pi - 3e-7) @ R), "θ = π - 3e-7"),
        Case((R, rotation(unit([-1, 3, 1]), 8e-7) @ R), "θ = 8e-7, under the book's shortcut"),
    ]


SCENE_TURN_BACK = Exercise(
    solution=scene_turn_back,
    instructions=r"""
## Exercise: a body turned about a drawn axis (3 of 3): the turn read back

The scene of parts 1 and 2, read backwards: the figure of part 1 shows {b} before the turn
(dashed) and after it (solid). Recover the turn from the two orientations alone: its axis,
written in **{s}** (the axis is fixed there), and its angle.

Write `scene_turn_back(R_sb, R_sb_turned)`: the 3×3 orientations of {b} before and after the
turn; return the turn's exponential coordinates $\hat\omega\theta$ in {s}, shape (3,), with
$\theta \in [0, \pi]$. Part 2 tells you how the two orientations are related; solve that for
the turn (you may call your `log_so3`). On the drawn scene you get part 1's answer back. (Not
`rotation_between`: that one reads the axis in the moving frame.)

{{accepted}}
""",
    reference=_back_reference,
    output=array(3),
    compared="For a half turn both ω̂π and -ω̂π are accepted; a result longer than π is not.",
    cases={
        "example": lambda rng: _scene_case(
            rng, lambda *angles: (SCENE_R_START, _scene_end(*angles))
        ),
        "basic": lambda rng: [
            Case((np.eye(3), rotation([0, 0, 1.0], 0.7)), "from {s}, about z_s"),
            Case((SCENE_R_START, rotation([1.0, 0, 0], np.pi / 2) @ SCENE_R_START), "about x_s"),
            Case((rotation(unit([1, 2, 2]), 1.0), rotation(unit([-1, 0, 1]), 2.0)), "general"),
        ],
        "random": _back_random,
        "edge": _back_edge,
        "robust": _back_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="no turn, a start at {s}, a half turn about a coordinate axis (either sign), "
    "nearly a half turn (π - 2e-3) and nearly no turn (5e-6)",
    robust_text="a half turn about a general axis, a turn within 3e-7 of a half turn, and "
    "θ = 8e-7, where the book's logarithm loses its digits or returns 0",
    accept=log_accept,
    kind="scene",
    mistakes=[
        Mistake(
            "the axis read in {b}: log(R_sb^T R_sb') is the turn about an axis fixed in the "
            "body; the axis fixed in {s} is that of R_sb' R_sb^T",
            lambda A, B: _log_written_out(np.asarray(A).T @ np.asarray(B)),
        ),
        Mistake(
            "the turn from after to before (R_sb R_sb'^T, the opposite sign): "
            "R_sb' = e^[ω̂θ] R_sb gives e^[ω̂θ] = R_sb' R_sb^T",
            lambda A, B: _log_written_out(np.asarray(A) @ np.asarray(B).T),
        ),
        Mistake(
            "exponential coordinates subtracted (log R_sb' - log R_sb): that holds only for "
            "turns about one common axis; take the log of R_sb' R_sb^T",
            lambda A, B: _log_written_out(B) - _log_written_out(A),
        ),
    ],
)

# -- choose: how many logarithms ----------------------------------------------------------------

LOG_COUNTS = ("one", "two")


def count_logs(omega_theta):
    """How many exponential coordinates in the ball of radius pi give the rotation of omega_theta
    (3): "one" or "two"."""
    ### BEGIN SOLUTION
    theta = float(np.linalg.norm(omega_theta))
    k = round(theta / np.pi)  # the nearest multiple of pi
    if k % 2 == 1 and abs(theta - k * np.pi) < TOLERANCE:
        return "two"  # a half turn: w pi and -w pi
    return "one"  # inside the ball each rotation appears once; the identity's log is 0
    ### END SOLUTION


def _near_multiple(w, odd=None):
    """Whether ‖w‖ is within 1e-6 of a multiple of π (of an odd or even one, if asked)."""
    theta = _norm(w)
    k = round(theta / np.pi)
    if abs(theta - k * np.pi) >= 1e-6:
        return False
    return odd is None or (k % 2 == 1) == odd


def _count_reference(w):
    return "two" if _near_multiple(w, odd=True) else "one"


def _count_random(rng):
    out = []
    for axis, k in zip(random_axes(rng, 4), rng.integers(1, 4, size=4)):
        out.append(Case((axis * k * np.pi,), f"{k}π about a random axis"))
    while len(out) < 12:
        theta = rng.uniform(0.05, 9.0)
        if abs(theta - round(theta / np.pi) * np.pi) > 0.01:
            out.append(Case((random_axes(rng, 1)[0] * theta,), "a random turn"))
    return out


COUNT_LOGS = Exercise(
    solution=count_logs,
    instructions=r"""
## Exercise: how many logarithms?

A rotation $R = e^{[v]}$ is given by any exponential coordinates $v = \hat\omega\theta$ (of
any length). Its logarithms are the vectors $u$ in the ball $\|u\| \le \pi$ with
$e^{[u]} = R$. Every rotation has at least one, and never more than two: is it exactly one
vector $u$ (`"one"`), or exactly two (`"two"`)?

Write `count_logs(omega_theta)`: `omega_theta` is $v$, a numpy array of shape (3,); return the
option that is right for the rotation $e^{[v]}$. Take $\|v\|$ to be a multiple of π when it is
within {{tolerance}} of one (the inputs are either that close or at least 0.01 away).

{{accepted}}
""",
    reference=_count_reference,
    output=choice(*LOG_COUNTS),
    tolerance=TOLERANCE,
    cases={
        "example": lambda rng: [Case((np.array([0, np.pi / 2, 0]),), "a quarter turn about y")],
        "basic": lambda rng: [
            Case((np.array([np.pi, 0, 0]),), "a half turn about x"),
            Case((np.zeros(3),), "v = 0: the identity"),
            Case((np.array([1.0, 2, 2]),), "θ = 3"),
            Case((unit([1, -1, 2]) * 4.0,), "θ = 4, beyond a half turn"),
        ],
        "random": _count_random,
        "edge": lambda rng: [
            Case((unit([1, -2, 2]) * np.pi,), "a half turn about an axis whose signs mix"),
            Case((unit([0, 3, 4]) * 2 * np.pi,), "θ = 2π: a full turn"),
            Case((unit([2, 1, -2]) * 3 * np.pi,), "θ = 3π"),
            Case((np.array([0, 0, 4 * np.pi]),), "θ = 4π"),
            Case((unit([1, 1, 1]) * 5 * np.pi,), "θ = 5π"),
            Case((unit([1, 2, 3]) * (np.pi - 0.01),), "θ = π - 0.01"),
            Case((unit([3, -1, 1]) * (np.pi + 0.01),), "θ = π + 0.01"),
            Case((unit([1, 2, 3]) * (2 * np.pi + 0.01),), "θ = 2π + 0.01"),
        ],
    },
    edge_text="half turns, full turns, θ = 3π, 4π and 5π, and turns 0.01 away from π and 2π",
    kind="choose",
    mistakes=[
        Mistake(
            '"two" for every turn: -ω̂θ is the inverse rotation, the turn by -θ, and the same '
            "rotation only when θ = π (a half turn either way ends at the same place)",
            lambda w: "one" if _near_multiple(w, odd=False) else "two",
        ),
        Mistake(
            '"two" for a full turn (θ = 2π, 4π): a full turn is no half turn but the identity; '
            "only the odd multiples of π are half turns",
            lambda w: "two" if _near_multiple(w) and _norm(w) > 1 else "one",
        ),
        Mistake(
            '"one" for a half turn: a half turn about ω̂ and a half turn about -ω̂ are the same '
            "rotation",
            lambda w: "one",
        ),
        Mistake(
            "θ compared with a multiple of π by ==: rounding leaves ‖v‖ a few ulps away from "
            "kπ; compare within TOLERANCE",
            lambda w: "two" if _norm(w) % (2 * np.pi) == np.pi else "one",
        ),
        Mistake(
            "θ not reduced modulo 2π: a turn by 3π (or 5π) ends where a half turn does",
            lambda w: "two" if abs(_norm(w) - np.pi) < 1e-6 else "one",
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.7-exponential-coordinates",
    notebook="exponential_coordinates",
    intro=r"""
# 1.7 Exponential coordinates of rotation

Every orientation is reached from the identity by rotating about some unit axis $\hat\omega$ by
some angle $\theta$; the 3-vector $\hat\omega\theta$ holds the exponential coordinates of the
rotation. The matrix exponential turns them into a rotation matrix, the logarithm turns a
rotation matrix back into them. The tasks build on each other: you may call a function you
wrote earlier in this notebook. After the warm-ups come problems: a derivation, a drawn scene
in three parts, and a choice.
""",
    setup=SETUP_WITH_TOLERANCE,
    exercises=(
        RODRIGUES,
        EXP_SO3,
        LOG_SO3,
        ROTATION_BETWEEN,
        SCENE_EXP_COORDS,
        SCENE_TURNED_FRAME,
        SCENE_TURN_BACK,
        COUNT_LOGS,
    ),
)
