"""1.7 Exponential coordinates of rotation: Rodrigues' formula, the exponential of exponential
coordinates, the matrix logarithm, and the rotation from one frame to another."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.cases import (
    log_accept,
    random_axes,
    random_rotations,
    rotation,
    skew_matrix,
    unit,
    vee,
)
from ..grading.model import Case, Exercise, Mistake, array
from . import Assignment

# -- Rodrigues' formula -------------------------------------------------------------------------


def rodrigues(omega_hat, theta):
    """The rotation matrix e^{[omega_hat] theta}."""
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
        Case((w, 1e-9), "tiny θ"),
        Case((w, 5e-7), "θ = 5e-7: below a shortcut threshold of 1e-6, yet R - I is 5e-7"),
        Case((w, 5e-6), "θ = 5e-6"),
        Case((w, 1e-4), "small θ: no shortcut to I allowed"),
        Case((w, 0.05), "θ = 0.05: a first-order formula is off by θ²/2"),
        Case((w, np.pi), "θ = π"),
        Case((unit([1, -2, -3]), -np.pi), "θ = -π about an axis whose signs mix"),
        Case((w, 2 * np.pi), "θ = 2π: a full turn"),
        Case((unit([0, 3, 4]), 10 * np.pi + 0.3), "a large angle"),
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
        "example": lambda rng: [
            Case((np.array([0, np.sqrt(3) / 2, 0.5]), np.pi / 6), "30 degrees, book example")
        ],
        "basic": lambda rng: [
            Case((np.array([1.0, 0, 0]), np.pi / 2), "90 degrees about x"),
            Case((np.array([0, 1.0, 0]), np.pi / 2), "90 degrees about y"),
            Case((np.array([0, 0, 1.0]), np.pi / 2), "90 degrees about z"),
            Case((unit([1, 2, 2]), 1.0), "1 rad about (1, 2, 2)/3"),
            Case((unit([-1, 1, 3]), -2.0), "a negative angle"),
        ],
        "random": _rodrigues_random,
        "edge": _rodrigues_edge,
    },
    edge_text="θ = 0, tiny and small θ (5e-7, 5e-6, 1e-4), θ = ±π, a full turn, large angles",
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
    """The rotation e^{[omega_hat] theta} of the exponential coordinates omega_hat * theta."""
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
        Case((w * 1e-9,), "tiny θ = 1e-9"),
        Case((w * 5e-7,), "θ = 5e-7: below a shortcut threshold of 1e-6, yet R - I is 5e-7"),
        Case((w * 5e-6,), "θ = 5e-6"),
        Case((unit([1, -2, -3]) * np.pi,), "θ = π about an axis whose signs mix"),
        Case((w * 2 * np.pi,), "θ = 2π: a full turn"),
        Case((unit([0, -3, 4]) * 10,), "θ = 10 rad"),
        Case((np.array([0, 0, -2.0]),), "a negative entry: θ = 2 about -z"),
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
        "example": lambda rng: [
            Case((np.array([0, 0, np.pi / 2]),), "a quarter turn about z: ω̂θ = (0, 0, π/2)")
        ],
        "basic": lambda rng: [
            Case((np.array([0, np.sqrt(3) / 2, 0.5]) * np.pi / 6,), "30° about (0, 0.866, 0.5)"),
            Case((np.array([1.0, 0, 0]),), "1 rad about x"),
            Case((np.array([1.0, 2, 2]),), "θ = 3 about (1, 2, 2)/3"),
            Case((np.array([-0.2, 0.1, 0.3]),), "a small general rotation"),
        ],
        "random": _exp_random,
        "edge": _exp_edge,
    },
    edge_text="ω̂θ = 0, tiny and small θ (1e-9, 5e-7, 5e-6), θ = π, 2π and 10, negative entries",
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
    """The exponential coordinates omega_hat * theta of the rotation R, theta in [0, pi]."""
    ### BEGIN SOLUTION
    R = np.asarray(R, dtype=float)
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    theta = np.arccos(c)
    w_sin = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    if theta == 0:
        return np.zeros(3)
    if c >= 0:
        # theta <= pi/2: the antisymmetric part, (R - R^T)/2 = sin(theta) [w]
        return w_sin * (theta / np.sin(theta))
    # theta > pi/2: the symmetric part, (R + R^T)/2 = cos(theta) I + (1 - cos(theta)) w w^T
    B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    k = int(np.argmax(np.diag(B)))
    w = B[:, k] / np.sqrt(B[k, k])
    if w @ w_sin < 0:
        w = -w
    return w * theta
    ### END SOLUTION


def _log_random(rng):
    axes = random_axes(rng, 12)
    angles = rng.uniform(0.01, np.pi - 0.01, size=12)
    return [Case((rotation(w, float(t)),), "random rotation") for w, t in zip(axes, angles)]


def _log_edge(rng):
    mixed = unit([1, -2, 2])
    return [
        Case((np.eye(3),), "the identity: θ = 0"),
        Case((rotation(unit([2, -1, 2]), 1e-7),), "tiny θ = 1e-7"),
        Case((rotation(unit([2, -1, 2]), 5e-7),), "θ = 5e-7: below a shortcut threshold of 1e-6"),
        Case((rotation(unit([-1, 3, 2]), 5e-6),), "θ = 5e-6"),
        Case((np.diag([1.0, -1, -1]),), "θ = π about x (±ω̂ both right)"),
        Case((np.diag([-1.0, -1, 1]),), "θ = π about z (±ω̂ both right)"),
        Case((rotation(unit([1, 2, 3]), np.pi),), "θ = π about a general axis"),
        Case((rotation(mixed, np.pi),), "θ = π about an axis whose signs mix, tr R + 1 = 2e-16"),
        Case(
            (rotation(unit([1, 1, -1]), np.pi),),
            "θ = π, rounding puts (tr R - 1)/2 below -1 (clip it)",
        ),
        Case((rotation(unit([-2, 1, 1]), np.pi - 1e-3),), "θ = π - 1e-3: tr R + 1 = 1e-6"),
        Case((rotation(mixed, np.pi - 2e-3),), "θ = π - 2e-3: tr R + 1 = 4e-6"),
        Case((rotation(unit([3, -4, 12]), np.pi - 1e-5),), "θ = π - 1e-5"),
        Case((rotation(unit([-1, -2, 2]), np.pi / 2 + 0.1),), "θ just above π/2, mixed signs"),
        Case(
            (rotation(unit([0, -3, 1]), 2.5),),
            "θ = 2.5 about an axis with ω̂1 = 0 and its largest entry negative",
        ),
        Case((rotation(unit([1, 0, 1]), 2 * np.pi + 0.5),), "a rotation by 2π + 0.5"),
        Case((rotation(unit([2, 1, -2]), -(np.pi - 0.2)),), "a rotation by -(π - 0.2)"),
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

The inverse of the exponential returns the exponential coordinates $\hat\omega\theta$ of a
rotation $R$, with $\theta \in [0, \pi]$. Two identities of Rodrigues' formula give θ and
$\hat\omega$:

$$\operatorname{tr} R = 1 + 2\cos\theta, \qquad
\tfrac12(R - R^{\mathsf T}) = \sin\theta\,[\hat\omega], \qquad
\tfrac12(R + R^{\mathsf T}) = \cos\theta\, I + (1 - \cos\theta)\,\hat\omega\hat\omega^{\mathsf T}.$$

1. $c = \frac{\operatorname{tr} R - 1}{2}$ and $\theta = \arccos c$. Rounding can put $c$ a
   few times $10^{-16}$ outside $[-1, 1]$, where `np.arccos` gives NaN: clip it,
   `np.clip(c, -1, 1)`.
2. If $\theta = 0$ (test `theta == 0` exactly: it happens for $R = I$ up to rounding), return
   $0$; the axis is undefined.
3. If $c \ge 0$ ($\theta \le \pi/2$): $\hat\omega\theta = \frac{\theta}{\sin\theta}\,w$ with
   $[w] = \frac12(R - R^{\mathsf T})$, i.e. $w = \frac12(R_{32} - R_{23}, R_{13} - R_{31},
   R_{21} - R_{12})$. This is exact for every small θ > 0; a shortcut "return 0 when θ is
   small" is wrong by about θ.
4. If $c < 0$ ($\theta > \pi/2$): $\sin\theta$ goes to 0 at π and the formula of step 3 loses
   its accuracy (at $\theta = \pi - 10^{-5}$ it is already off by about $10^{-5}$: $\sin\theta$
   comes from a $c$ rounded near $-1$), so use the symmetric part:
   $\hat\omega\hat\omega^{\mathsf T} = \frac{\frac12(R + R^{\mathsf T}) - cI}{1 - c}$. Its column
   $k$ is $\hat\omega_k\hat\omega$: take the column with the largest diagonal entry
   $\hat\omega_k^2$ and divide it by $\sqrt{\hat\omega_k^2}$. That gives $\pm\hat\omega$: pick
   the sign for which $\hat\omega \cdot w \ge 0$ (with $w$ of step 3). At θ = π exactly both
   signs are right.

The threshold between steps 3 and 4 is $c = 0$, nowhere near the ends: do **not** test
$\operatorname{tr} R = -1$ with `np.isclose` (its default tolerance, about $10^{-5}$ on the
trace, takes every rotation within about $3\times10^{-3}$ rad of a half turn), or with
`==` (rounding leaves $\operatorname{tr} R + 1$ of a few $10^{-16}$ at θ = π).

Write `log_so3(R)`: `R` is a 3×3 rotation matrix (a numpy array); return $\hat\omega\theta$,
shape (3,).

{{accepted}}
""",
    reference=ml.exp_coords_from_rotation,
    output=array(3),
    compared="At θ = π both ω̂π and -ω̂π are accepted; a result longer than π (θ outside "
    "[0, π]) is not.",
    cases={
        "example": lambda rng: [
            Case(
                (rotation(np.array([0, np.sqrt(3) / 2, 0.5]), np.pi / 6),),
                "30 degrees about (0, 0.866, 0.5)",
            )
        ],
        "basic": lambda rng: [
            Case((rotation(np.array([0, 0, 1.0]), np.pi / 2),), "90° about z"),
            Case((rotation(unit([1, 2, 2]), 1.0),), "1 rad about (1, 2, 2)/3"),
            Case((rotation(unit([-1, 1, 3]), 2.5),), "2.5 rad"),
            Case((rotation(unit([1, 1, 0]), -1.0),), "a negative angle: θ comes back positive"),
        ],
        "random": _log_random,
        "edge": _log_edge,
    },
    edge_text="the identity, tiny and small θ (1e-7, 5e-7, 5e-6), θ = π about coordinate "
    "axes and axes whose signs mix (either sign of ω̂ is right), θ within 1e-5 to 2e-3 of π, "
    "θ just above π/2, rotations by more than 2π and by negative angles",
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
            "θ from arcsin ‖w‖: arcsin gives θ ≤ π/2 only; θ = arccos((tr R - 1)/2)",
            _log_arcsin,
        ),
    ],
)

# -- the rotation from one frame to another -----------------------------------------------------


def rotation_between(R_sa, R_sb):
    """The exponential coordinates, in {a}, of the rotation carrying {a} onto {b}."""
    ### BEGIN SOLUTION
    R = np.asarray(R_sa, dtype=float).T @ np.asarray(R_sb, dtype=float)  # R_ab
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    theta = np.arccos(c)
    w_sin = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    if theta == 0:
        return np.zeros(3)
    if c >= 0:
        return w_sin * (theta / np.sin(theta))
    B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    k = int(np.argmax(np.diag(B)))
    w = B[:, k] / np.sqrt(B[k, k])
    if w @ w_sin < 0:
        w = -w
    return w * theta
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
        Case((R, R @ rotation(unit([2, 1, -1]), np.pi)), "a half turn between them (±)"),
        Case((R, R @ rotation(unit([2, 1, -1]), np.pi - 1e-3)), "nearly a half turn"),
        Case((R, R @ rotation(unit([-1, 3, 1]), 5e-7)), "almost the same orientation"),
    ]


ROTATION_BETWEEN = Exercise(
    solution=rotation_between,
    instructions=r"""
## Exercise: the rotation from one frame to another

Two frames {a} and {b} have the orientations $R_{sa}$ and $R_{sb}$ in the fixed frame {s}.
Which rotation, about which axis and by which angle, turns {a} into {b}? Work it out:

- the orientation of {b} relative to {a} is $R_{ab}$; get it from $R_{sa}$ and $R_{sb}$ with
  the subscript cancellation rule ($R_{as} = R_{sa}^{\mathsf T}$);
- rotating {a} by $R_{ab}$ about an axis read in {a} (post-multiplying) gives
  $R_{sa}R_{ab} = R_{sb}$: so the axis and the angle are those of $R_{ab}$, and the axis is
  written in {a}.

Exponential coordinates do **not** subtract: $\log R_{sb} - \log R_{sa}$ is not the answer (it
is only for rotations about one common axis).

Write `rotation_between(R_sa, R_sb)`: both are 3×3 rotation matrices (numpy arrays); return
the exponential coordinates $\hat\omega\theta$ of that rotation, written in {a}, with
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
    },
    edge_text="equal orientations, one of them the identity, frames a half turn apart (either "
    "sign) and nearly so, nearly equal orientations",
    accept=log_accept,
    mistakes=[
        Mistake(
            "the axis written in {s}: log(R_sb R_sa^T) is the same rotation read in the fixed "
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

ASSIGNMENT = Assignment(
    name="1.7-exponential-coordinates",
    notebook="exponential_coordinates",
    intro=r"""
# 1.7 Exponential coordinates of rotation

Every orientation is reached from the identity by rotating about some unit axis $\hat\omega$ by
some angle $\theta$; the 3-vector $\hat\omega\theta$ holds the exponential coordinates of the
rotation. The matrix exponential turns them into a rotation matrix, the logarithm turns a
rotation matrix back into them. The tasks build on each other: you may call a function you
wrote earlier in this notebook.
""",
    exercises=(RODRIGUES, EXP_SO3, LOG_SO3, ROTATION_BETWEEN),
)
