"""1.7 Exponential coordinates of rotation: Rodrigues' formula and the matrix logarithm."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.cases import random_axes, rotation, skew_matrix, unit, vee
from ..grading.harness import ATOL, RTOL, Case, Exercise, Mistake, array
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
        Case((w, 1e-4), "small θ: no shortcut to I allowed"),
        Case((w, np.pi), "θ = π"),
        Case((w, -np.pi), "θ = -π"),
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

Write `rodrigues(omega_hat, theta)`: `omega_hat` is a numpy array of shape (3,) with norm 1,
`theta` a float in radians; return the 3×3 rotation matrix as a numpy array. The formula holds
for every θ, including 0 and π: no special case is needed.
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
    edge_text="θ = 0, tiny and small θ, θ = ±π, a full turn, large angles",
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
            lambda w, t: np.eye(3),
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
    if theta < 1e-12:
        return np.zeros(3)
    if np.pi - theta < 1e-6:
        # R + I = 2 w w^T: take its largest column
        B = (R + np.eye(3)) / 2
        k = int(np.argmax(np.diag(B)))
        w = B[:, k] / np.sqrt(B[k, k])
        return w * np.pi
    W = (R - R.T) / (2 * np.sin(theta))
    return np.array([W[2, 1], W[0, 2], W[1, 0]]) * theta
    ### END SOLUTION


def _log_random(rng):
    axes = random_axes(rng, 12)
    angles = rng.uniform(0.01, np.pi - 0.01, size=12)
    return [Case((rotation(w, float(t)),), "random rotation") for w, t in zip(axes, angles)]


def _log_edge(rng):
    return [
        Case((np.eye(3),), "the identity: θ = 0"),
        Case((rotation(unit([2, -1, 2]), 1e-7),), "tiny θ"),
        Case((np.diag([1.0, -1, -1]),), "θ = π about x (±ω̂ both right)"),
        Case((np.diag([-1.0, -1, 1]),), "θ = π about z (±ω̂ both right)"),
        Case((rotation(unit([1, 2, 3]), np.pi),), "θ = π about a general axis"),
        Case((rotation(unit([-2, 1, 1]), np.pi - 1e-3),), "θ close to π"),
        Case((rotation(unit([1, 0, 1]), 2 * np.pi + 0.5),), "a rotation by 2π + 0.5"),
    ]


def _log_accept(case, expected, value) -> bool:
    """ω̂θ with θ in [0, π], or at θ = π its mirror -ω̂θ: both are logarithms of the rotation."""
    if np.linalg.norm(value) > np.pi + ATOL:
        return False
    return bool(ml.exp_coords_close(value, expected, atol=ATOL, rtol=RTOL))


def _log_naive(R, sign=1.0, with_theta=True):
    R = np.asarray(R, dtype=float)
    theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    w = sign * vee(R - R.T) / (2 * np.sin(theta))
    return w * theta if with_theta else w


LOG_SO3 = Exercise(
    solution=log_so3,
    instructions=r"""
## Exercise: the logarithm of a rotation

The inverse of Rodrigues' formula returns the exponential coordinates $\hat\omega\theta$ of a
rotation $R$, with $\theta \in [0, \pi]$. Since $\operatorname{tr} R = 1 + 2\cos\theta$:

- if $R = I$: $\theta = 0$ and $\hat\omega\theta = 0$ (the axis is undefined);
- if $\operatorname{tr} R = -1$: $\theta = \pi$ and $R = 2\hat\omega\hat\omega^{\mathsf T} - I$,
  so every column $k$ of $(R + I)/2 = \hat\omega\hat\omega^{\mathsf T}$ is $\hat\omega_k\hat\omega$:
  normalise a column that is not zero (the one with the largest diagonal entry is the most
  accurate). Both $\hat\omega$ and $-\hat\omega$ are right;
- otherwise $\theta = \arccos\frac{\operatorname{tr} R - 1}{2}$ and
  $[\hat\omega] = \frac{1}{2\sin\theta}(R - R^{\mathsf T})$.

Write `log_so3(R)`: `R` is a 3×3 rotation matrix (a numpy array); return $\hat\omega\theta$ as
a numpy array of shape (3,). Rounding can push $(\operatorname{tr} R - 1)/2$ slightly outside
$[-1, 1]$ (clip it), and make "$R = I$" or "$\operatorname{tr} R = -1$" hold only up to about
1e-12: compare with a tolerance.
""",
    reference=ml.exp_coords_from_rotation,
    output=array(3),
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
    edge_text="the identity, tiny θ, θ = π about coordinate and general axes (either sign of "
    "ω̂ is right), θ close to π, rotations by more than 2π",
    accept=_log_accept,
    mistakes=[
        Mistake(
            "ω̂ returned without θ: the exponential coordinates are the product ω̂θ",
            lambda R: _log_naive(R, with_theta=False),
        ),
        Mistake(
            "the sign of ω̂ is flipped: [ω̂] = (R - R^T) / (2 sin θ), not (R^T - R) / ...",
            lambda R: _log_naive(R, sign=-1.0),
        ),
        Mistake("θ in degrees: return radians", lambda R: np.rad2deg(_log_naive(R))),
    ],
)

ASSIGNMENT = Assignment(
    name="1.7-exponential-coordinates",
    notebook="exponential_coordinates",
    intro=r"""
# 1.7 Exponential coordinates of rotation

Every orientation is reached from the identity by rotating about some unit axis $\hat\omega$ by
some angle $\theta$; the 3-vector $\hat\omega\theta$ holds the exponential coordinates of the
rotation. The matrix exponential turns them into a rotation matrix.
""",
    exercises=(RODRIGUES, LOG_SO3),
)
