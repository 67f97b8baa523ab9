"""1.6 Angular velocity: skew-symmetric matrices and the angular velocity from R and its
derivative."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.cases import random_rotations, rotation, skew_matrix, unit, vee
from ..grading.harness import Case, Exercise, Mistake, array
from . import Assignment

# -- the skew-symmetric matrix of a vector ------------------------------------------------------


def skew(omega):
    """The skew-symmetric matrix [omega], with [omega] x = omega x x."""
    ### BEGIN SOLUTION
    w1, w2, w3 = omega
    return np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    ### END SOLUTION


def _skew_random(rng):
    return [Case((rng.uniform(-5, 5, size=3),), "random ω") for _ in range(10)]


SKEW = Exercise(
    solution=skew,
    instructions=r"""
## Exercise: the skew-symmetric matrix of a vector

For $\omega = (\omega_1, \omega_2, \omega_3)$ the matrix $[\omega]$ turns the cross product into
a matrix product, $[\omega]\,x = \omega \times x$:

$$[\omega] = \begin{bmatrix} 0 & -\omega_3 & \omega_2 \\ \omega_3 & 0 & -\omega_1 \\
-\omega_2 & \omega_1 & 0 \end{bmatrix}, \qquad [\omega]^{\mathsf T} = -[\omega] .$$

Write `skew(omega)`: `omega` is a numpy array of shape (3,); return $[\omega]$, shape (3, 3).
""",
    reference=ml.skew,
    output=array(3, 3),
    cases={
        "example": lambda rng: [Case((np.array([1.0, 2, 3]),), "ω = (1, 2, 3)")],
        "basic": lambda rng: [
            Case((np.array(w, dtype=float),), f"ω = {tuple(w)}")
            for w in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [-0.5, 4, 2.5])
        ],
        "random": _skew_random,
        "edge": lambda rng: [
            Case((np.zeros(3),), "ω = 0"),
            Case((np.array([1e-12, -1e12, 3.0]),), "tiny and huge entries"),
            Case((np.array([-1.0, -1, -1]),), "negative entries"),
        ],
    },
    edge_text="ω = 0, tiny and huge entries, negative entries",
    mistakes=[
        Mistake(
            "the signs are flipped (you returned [ω]^T = -[ω]): "
            "[ω] = [[0, -ω3, ω2], [ω3, 0, -ω1], [-ω2, ω1, 0]], so that [ω] x = ω × x",
            lambda w: -skew_matrix(w),
        ),
        Mistake(
            "ω1 and ω3 swapped: [ω] = [[0, -ω3, ω2], [ω3, 0, -ω1], [-ω2, ω1, 0]]",
            lambda w: skew_matrix(np.asarray(w)[::-1]),
        ),
    ],
)

# -- angular velocity from R and R_dot ----------------------------------------------------------


def spatial_angular_velocity(R, R_dot):
    """omega_s, from [omega_s] = R_dot R^T."""
    ### BEGIN SOLUTION
    W = np.asarray(R_dot) @ np.asarray(R).T
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
    ### END SOLUTION


def _omega_cases(rng, n, note):
    cases = []
    for R, w in zip(random_rotations(rng, n), rng.uniform(-3, 3, size=(n, 3))):
        cases.append(Case((R, skew_matrix(w) @ R), note))
    return cases


def _omega_basic(rng):
    Rz = rotation(np.array([0, 0, 1.0]), np.pi / 2)
    return [
        Case((Rz, skew_matrix([1.0, 0, 0]) @ Rz), "R = Rot(z, 90°), ω_s = (1, 0, 0)"),
        Case((Rz, skew_matrix([0, 0, 3.0]) @ Rz), "R = Rot(z, 90°), ω_s = (0, 0, 3)"),
        Case(
            (
                rotation(unit([1, 1, 0]), 1.0),
                skew_matrix([0.5, -1, 2]) @ rotation(unit([1, 1, 0]), 1.0),
            ),
            "a general orientation",
        ),
    ]


def _omega_edge(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((R, np.zeros((3, 3))), "at rest: Ṙ = 0"),
        Case((np.eye(3), skew_matrix([0.3, -0.2, 0.1])), "R = I: ω_s = ω_b"),
        Case((R, skew_matrix([100.0, -50, 20]) @ R), "fast spin"),
        Case(
            (-np.diag([1.0, -1, 1]) @ np.eye(3), skew_matrix([0, 1.0, 0]) @ -np.diag([1.0, -1, 1])),
            "a half turn about y",
        ),
    ]


SPATIAL_ANGULAR_VELOCITY = Exercise(
    solution=spatial_angular_velocity,
    instructions=r"""
## Exercise: angular velocity from $R$ and $\dot R$

A body frame {b} with orientation $R = R_{sb}$ turns with the angular velocity $\omega_s$,
expressed in the fixed frame {s}, when $\dot R = [\omega_s]R$; expressed in {b} it is
$\omega_b = R^{\mathsf T}\omega_s$. Since $R^{-1} = R^{\mathsf T}$:

$$[\omega_s] = \dot R R^{\mathsf T}, \qquad [\omega_b] = R^{\mathsf T}\dot R .$$

The vector is read from the skew-symmetric matrix $W = [\omega]$ as
$\omega = (W_{32}, W_{13}, W_{21})$, i.e. `(W[2, 1], W[0, 2], W[1, 0])`.

Write `spatial_angular_velocity(R, R_dot)`: `R` (a rotation) and `R_dot` are 3×3 numpy arrays;
return $\omega_s$, shape (3,).
""",
    reference=ml.spatial_angular_velocity,
    output=array(3),
    cases={
        "example": lambda rng: [
            Case(
                (np.eye(3), np.array([[0, -2.0, 0], [2, 0, 0], [0, 0, 0]])),
                "spinning at 2 rad/s about z, at R = I",
            )
        ],
        "basic": _omega_basic,
        "random": lambda rng: _omega_cases(rng, 10, "random R and ω_s"),
        "edge": _omega_edge,
    },
    edge_text="a frame at rest, R = I, fast spins, half turns",
    mistakes=[
        Mistake(
            "the body angular velocity ω_b (from R^T Ṙ) instead of ω_s (from Ṙ R^T)",
            lambda R, Rd: vee(np.asarray(R).T @ Rd),
        ),
        Mistake(
            "the sign of ω_s is flipped: R Ṙ^T = [ω_s]^T = -[ω_s] (the product in the "
            "wrong order), or the entries read with the wrong sign; with W = Ṙ R^T, "
            "ω_s = (W[2, 1], W[0, 2], W[1, 0])",
            lambda R, Rd: -vee(np.asarray(Rd) @ np.asarray(R).T),
        ),
        Mistake("Ṙ R instead of Ṙ R^T: R^-1 = R^T", lambda R, Rd: vee(np.asarray(Rd) @ R)),
    ],
)

ASSIGNMENT = Assignment(
    name="1.6-angular-velocity",
    notebook="angular_velocity",
    intro=r"""
# 1.6 Angular velocity

The angular velocity $\omega = \hat\omega\dot\theta$ of a rotating frame is a 3-vector: the axis
$\hat\omega$ times the rate of rotation. Skew-symmetric matrices connect it with the derivative
of the rotation matrix.
""",
    exercises=(SKEW, SPATIAL_ANGULAR_VELOCITY),
)
