"""1.6 Angular velocity: skew-symmetric matrices and back, and the spatial and body angular
velocities from R and its derivative."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.cases import random_rotations, rotation, skew_matrix, unit, vee
from ..grading.model import Case, Exercise, Mistake, array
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


def _skew_with(w, **entries) -> np.ndarray:
    """[w] with some entries replaced, e.g. _skew_with(w, e20=w[1]) (a sign slip)."""
    M = skew_matrix(w)
    for key, value in entries.items():
        M[int(key[1]), int(key[2])] = value
    return M


SKEW = Exercise(
    solution=skew,
    instructions=r"""
## Exercise: the skew-symmetric matrix of a vector

For $\omega = (\omega_1, \omega_2, \omega_3)$ the matrix $[\omega]$ turns the cross product into
a matrix product, $[\omega]\,x = \omega \times x$:

$$[\omega] = \begin{bmatrix} 0 & -\omega_3 & \omega_2 \\ \omega_3 & 0 & -\omega_1 \\
-\omega_2 & \omega_1 & 0 \end{bmatrix}, \qquad [\omega]^{\mathsf T} = -[\omega] .$$

Write `skew(omega)`: `omega` is a numpy array of shape (3,) (entries of any size); return
$[\omega]$. Check it: `skew(w) @ x` must equal `np.cross(w, x)`.

{{accepted}}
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
        Mistake(
            "a sign slip in the last row: it is [-ω2, ω1, 0]",
            lambda w: _skew_with(w, e20=w[1], e21=-w[0]),
        ),
        Mistake(
            "a sign slip in one entry: [ω] = [[0, -ω3, ω2], [ω3, 0, -ω1], [-ω2, ω1, 0]] is "
            "skew-symmetric, each entry below the diagonal the negative of its mirror",
            lambda w: _skew_with(w, e02=-w[1]),
        ),
        Mistake(
            "ω put on the diagonal: the diagonal of [ω] is zero",
            lambda w: skew_matrix(w) + np.diag(np.asarray(w, dtype=float)),
        ),
    ],
)

# -- the vector of a skew-symmetric matrix ------------------------------------------------------


def unskew(omega_mat):
    """The vector omega of the skew-symmetric matrix [omega] (the inverse of skew)."""
    ### BEGIN SOLUTION
    W = np.asarray(omega_mat, dtype=float)
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
    ### END SOLUTION


def _unskew_random(rng):
    return [Case((skew_matrix(rng.uniform(-5, 5, size=3)),), "random [ω]") for _ in range(10)]


UNSKEW = Exercise(
    solution=unskew,
    instructions=r"""
## Exercise: the vector of a skew-symmetric matrix

The inverse of `skew`: from a skew-symmetric matrix
$W = [\omega] = \begin{bmatrix} 0 & -\omega_3 & \omega_2 \\ \omega_3 & 0 & -\omega_1 \\
-\omega_2 & \omega_1 & 0 \end{bmatrix}$ read back $\omega = (W_{32}, W_{13}, W_{21})$ (rows and
columns counted from 1 as in the book; numpy counts from 0: `W[2, 1]`, `W[0, 2]`, `W[1, 0]`).
This is sometimes written $\omega = W^\vee$ ("vee").

Write `unskew(omega_mat)`: `omega_mat` is a 3×3 skew-symmetric numpy array; return $\omega$.
`unskew(skew(w))` must give `w` back.

{{accepted}}
""",
    reference=ml.unskew,
    output=array(3),
    cases={
        "example": lambda rng: [Case((skew_matrix([1.0, 2, 3]),), "[ω] for ω = (1, 2, 3)")],
        "basic": lambda rng: [
            Case((skew_matrix(w),), f"[ω] for ω = {tuple(w)}")
            for w in ([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [-0.5, 4, 2.5])
        ],
        "random": _unskew_random,
        "edge": lambda rng: [
            Case((np.zeros((3, 3)),), "the zero matrix"),
            Case((skew_matrix([1e-12, -1e12, 3.0]),), "tiny and huge entries"),
            Case((skew_matrix([-1.0, -2, -3]),), "negative entries"),
        ],
    },
    edge_text="the zero matrix, tiny and huge entries, negative entries",
    mistakes=[
        Mistake(
            "the entries above the diagonal read without their minus sign: ω = (W[2, 1], "
            "W[0, 2], W[1, 0]), or equally (-W[1, 2], -W[2, 0], -W[0, 1])",
            lambda W: -vee(W),
        ),
        Mistake(
            "the entries in the wrong order: ω1 is W[2, 1], ω2 is W[0, 2], ω3 is W[1, 0]",
            lambda W: vee(W)[::-1],
        ),
        Mistake(
            "ω2 read from W[2, 0] = -ω2: ω = (W[2, 1], W[0, 2], W[1, 0])",
            lambda W: vee(W) * np.array([1.0, -1, 1]),
        ),
    ],
)

# -- angular velocity from R and R_dot ----------------------------------------------------------


def spatial_angular_velocity(R, R_dot):
    """omega_s, from [omega_s] = R_dot R^T."""
    ### BEGIN SOLUTION
    W = np.asarray(R_dot, dtype=float) @ np.asarray(R, dtype=float).T
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
    ### END SOLUTION


def _omega_random(rng, n=10):
    cases = []
    for R, w in zip(random_rotations(rng, n), rng.uniform(-3, 3, size=(n, 3))):
        cases.append(Case((R, skew_matrix(w) @ R), "random R and ω_s"))
    return cases


def _omega_basic(rng):
    Rz = rotation(np.array([0, 0, 1.0]), np.pi / 2)
    R = rotation(unit([1, 1, 0]), 1.0)
    return [
        Case((Rz, skew_matrix([1.0, 0, 0]) @ Rz), "R = Rot(z, 90°), ω_s = (1, 0, 0)"),
        Case((Rz, skew_matrix([0, 0, 3.0]) @ Rz), "R = Rot(z, 90°), ω_s = (0, 0, 3)"),
        Case((R, skew_matrix([0.5, -1, 2]) @ R), "a general orientation"),
    ]


def _omega_edge(rng):
    R = random_rotations(rng, 1)[0]
    half = np.diag([-1.0, 1, -1])
    return [
        Case((R, np.zeros((3, 3))), "at rest: Ṙ = 0"),
        Case((np.eye(3), skew_matrix([0.3, -0.2, 0.1])), "R = I: ω_s = ω_b"),
        Case((R, skew_matrix([100.0, -50, 20]) @ R), "fast spin"),
        Case((half, skew_matrix([0, 1.0, 0]) @ half), "a half turn about y, spinning about y"),
        Case((half, skew_matrix([1.0, 0, 0.5]) @ half), "a half turn about y, spinning about x, z"),
    ]


def _vee_of(M) -> np.ndarray:
    return vee(np.asarray(M, dtype=float))


SPATIAL_ANGULAR_VELOCITY = Exercise(
    solution=spatial_angular_velocity,
    instructions=r"""
## Exercise: the spatial angular velocity from $R$ and $\dot R$

A body frame {b} with orientation $R = R_{sb}$ turns with the angular velocity $\omega_s$,
expressed in the fixed frame {s}, when $\dot R = [\omega_s]R$. Since $R^{-1} = R^{\mathsf T}$:

$$[\omega_s] = \dot R R^{\mathsf T} .$$

Read the vector from the skew-symmetric matrix $W = \dot R R^{\mathsf T}$ as in `unskew`:
$\omega_s = (W_{32}, W_{13}, W_{21})$, i.e. `(W[2, 1], W[0, 2], W[1, 0])` (you may call your
`unskew`).

Write `spatial_angular_velocity(R, R_dot)`: `R` (a rotation) and `R_dot` (its time derivative,
$[\omega_s]R$ for some $\omega_s$) are 3×3 numpy arrays; return $\omega_s$.

{{accepted}}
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
        "random": _omega_random,
        "edge": _omega_edge,
    },
    edge_text="a frame at rest, R = I, fast spins, half turns",
    mistakes=[
        Mistake(
            "the body angular velocity ω_b (from R^T Ṙ) instead of ω_s (from Ṙ R^T)",
            lambda R, Rd: _vee_of(np.asarray(R).T @ Rd),
        ),
        Mistake(
            "the sign of ω_s is flipped: R Ṙ^T = [ω_s]^T = -[ω_s] (the product in the "
            "wrong order), or the entries read with the wrong sign; with W = Ṙ R^T, "
            "ω_s = (W[2, 1], W[0, 2], W[1, 0])",
            lambda R, Rd: -_vee_of(np.asarray(Rd) @ np.asarray(R).T),
        ),
        Mistake(
            "Ṙ^T R = -[ω_b]: the negative of the body angular velocity; [ω_s] = Ṙ R^T",
            lambda R, Rd: -_vee_of(np.asarray(R).T @ Rd),
        ),
        Mistake("Ṙ R instead of Ṙ R^T: R^-1 = R^T", lambda R, Rd: _vee_of(np.asarray(Rd) @ R)),
        Mistake(
            "ω read from Ṙ itself: Ṙ = [ω_s] R is skew-symmetric only at R = I; [ω_s] = Ṙ R^T",
            lambda R, Rd: _vee_of(Rd),
        ),
    ],
)

# -- the body angular velocity ------------------------------------------------------------------


def body_angular_velocity(R, R_dot):
    """omega_b, from [omega_b] = R^T R_dot."""
    ### BEGIN SOLUTION
    W = np.asarray(R, dtype=float).T @ np.asarray(R_dot, dtype=float)
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
    ### END SOLUTION


BODY_ANGULAR_VELOCITY = Exercise(
    solution=body_angular_velocity,
    instructions=r"""
## Exercise: the body angular velocity

The same angular velocity written in the body frame {b} is $\omega_b = R^{\mathsf T}\omega_s$
($R = R_{sb}$, so $R^{\mathsf T} = R_{bs}$ and the subscripts cancel). Work out the matrix
$[\omega_b]$ from $\dot R$: with $R[\omega]R^{\mathsf T} = [R\omega]$,

$$[\omega_b] = [R^{\mathsf T}\omega_s] = R^{\mathsf T}[\omega_s]R = R^{\mathsf T}\dot R .$$

Write `body_angular_velocity(R, R_dot)`: `R` (a rotation) and `R_dot` (its time derivative)
are 3×3 numpy arrays; return $\omega_b$. (You may call your `unskew` or
`spatial_angular_velocity`.)

{{accepted}}
""",
    reference=ml.body_angular_velocity,
    output=array(3),
    cases={
        "example": lambda rng: [
            Case(
                (
                    rotation([0, 0, 1.0], np.pi / 2),
                    skew_matrix([1.0, 0, 0]) @ rotation([0, 0, 1.0], np.pi / 2),
                ),
                "R = Rot(z, 90°), spinning about the fixed x_s at 1 rad/s",
            )
        ],
        "basic": _omega_basic,
        "random": _omega_random,
        "edge": _omega_edge,
    },
    edge_text="a frame at rest, R = I (ω_b = ω_s), fast spins, half turns",
    mistakes=[
        Mistake(
            "the spatial angular velocity ω_s (from Ṙ R^T) instead of ω_b (from R^T Ṙ)",
            lambda R, Rd: _vee_of(np.asarray(Rd) @ np.asarray(R).T),
        ),
        Mistake(
            "the sign of ω_b is flipped: Ṙ^T R = [ω_b]^T = -[ω_b] (the product in the wrong "
            "order), or the entries read with the wrong sign",
            lambda R, Rd: -_vee_of(np.asarray(R).T @ Rd),
        ),
        Mistake(
            "R ω_s instead of R^T ω_s: ω_b = R_bs ω_s = R^T ω_s",
            lambda R, Rd: np.asarray(R) @ _vee_of(np.asarray(Rd) @ np.asarray(R).T),
        ),
        Mistake("R Ṙ instead of R^T Ṙ: R^-1 = R^T", lambda R, Rd: _vee_of(np.asarray(R) @ Rd)),
        Mistake(
            "ω read from Ṙ itself: Ṙ = R [ω_b] is skew-symmetric only at R = I; [ω_b] = R^T Ṙ",
            lambda R, Rd: _vee_of(Rd),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.6-angular-velocity",
    notebook="angular_velocity",
    intro=r"""
# 1.6 Angular velocity

The angular velocity $\omega = \hat\omega\dot\theta$ of a rotating frame is a 3-vector: the axis
$\hat\omega$ times the rate of rotation. Skew-symmetric matrices connect it with the derivative
of the rotation matrix. The tasks build on each other: you may call a function you wrote
earlier in this notebook.
""",
    exercises=(SKEW, UNSKEW, SPATIAL_ANGULAR_VELOCITY, BODY_ANGULAR_VELOCITY),
)
