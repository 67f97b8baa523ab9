"""1.5 Rotation matrices: membership of SO(3)."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ..grading.cases import random_rotations, rotation, unit
from ..grading.harness import BOOL, Case, Exercise, Mistake
from . import SETUP_WITH_TOLERANCE, Assignment

# -- is a matrix a rotation? --------------------------------------------------------------------


def is_rotation(R):
    """Whether R is in SO(3), within TOLERANCE per entry of R^T R - I."""
    ### BEGIN SOLUTION
    R = np.asarray(R, dtype=float)
    orthogonal = np.abs(R.T @ R - np.eye(3)).max() <= TOLERANCE
    return bool(orthogonal and np.linalg.det(R) > 0)
    ### END SOLUTION


def _is_rotation_random(rng):
    cases = [Case((R,), "random rotation") for R in random_rotations(rng, 6)]
    for R in random_rotations(rng, 3):
        cases.append(Case((R @ np.diag([1.0, -1, 1]),), "random reflection"))
    for R in random_rotations(rng, 3):
        cases.append(Case((R + rng.normal(scale=0.05, size=(3, 3)),), "a perturbed rotation"))
    return cases


def _is_rotation_edge(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((np.round(R, 12),), "a rotation rounded to 12 decimals: within the tolerance"),
        Case((R + 1e-9,), "a rotation off by 1e-9: within the tolerance"),
        Case((-np.eye(3),), "-I: det -1"),
        Case((np.zeros((3, 3)),), "the zero matrix"),
        Case((np.array([[1.0, 0, 0], [0, 0, 1], [0, 1, 0]]),), "a permutation with det -1"),
        Case((np.array([[0, 0, 1.0], [1, 0, 0], [0, 1, 0]]),), "a cyclic permutation: a rotation"),
    ]


def _is_orthogonal(R, tol=TOLERANCE) -> bool:
    return bool(np.abs(R.T @ R - np.eye(3)).max() <= tol)


IS_ROTATION = Exercise(
    solution=is_rotation,
    instructions=r"""
## Exercise: is a matrix a rotation?

$SO(3)$ is the set of real 3×3 matrices with

$$R^{\mathsf T} R = I \qquad\text{and}\qquad \det R = 1 .$$

Both conditions are needed: a reflection such as $\operatorname{diag}(1, 1, -1)$ is orthogonal
with $\det R = -1$, and a shear can have $\det R = 1$ without being orthogonal. Computed
rotations are rounded, so test $R^{\mathsf T}R = I$ with a tolerance: every entry of
$R^{\mathsf T}R - I$ at most {{tolerance}} in absolute value. For an orthogonal matrix
$\det R = \pm 1$, so $\det R > 0$ decides the sign.

Write `is_rotation(R)`: `R` is a 3×3 numpy array; return `True` or `False`.
""",
    reference=lambda R: ml.is_rotation(R, TOLERANCE),
    output=BOOL,
    cases={
        "example": lambda rng: [
            Case((np.array([[0, -1.0, 0], [1, 0, 0], [0, 0, 1]]),), "90° about z")
        ],
        "basic": lambda rng: [
            Case((np.eye(3),), "the identity"),
            Case((np.diag([1.0, 1, -1]),), "a reflection: orthogonal but det R = -1"),
            Case(
                (np.array([[1.0, 0.5, 0], [0, 1, 0], [0, 0, 1]]),),
                "a shear: det R = 1, not orthogonal",
            ),
            Case((2 * rotation(unit([1, 2, 3]), 0.4),), "a scaled rotation"),
            Case((rotation(unit([1, -1, 2]), 2.0),), "a rotation about (1, -1, 2)"),
        ],
        "random": _is_rotation_random,
        "edge": _is_rotation_edge,
    },
    edge_text="rounded rotations, -I, the zero matrix, permutations",
    tolerance=TOLERANCE,
    mistakes=[
        Mistake(
            "det R not checked: a reflection is orthogonal with det R = -1, not a rotation",
            lambda R: _is_orthogonal(R),
        ),
        Mistake(
            "R^T R = I not checked: det R = 1 alone accepts shears",
            lambda R: bool(abs(np.linalg.det(R) - 1) <= TOLERANCE),
        ),
        Mistake(
            "an exact comparison: rounding leaves errors of 1e-16 to 1e-9; compare with the "
            "tolerance 1e-6 (np.allclose or abs(...).max() <= 1e-6)",
            lambda R: bool(np.array_equal(R.T @ R, np.eye(3)) and np.linalg.det(R) > 0),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.5-rotation-matrices",
    notebook="rotation_matrices",
    intro=r"""
# 1.5 Rotation matrices

A rotation matrix represents an orientation, changes the frame of a vector
($R_{ab}\,p_b = p_a$) and rotates vectors and frames. Its inverse is its transpose.
""",
    exercises=(IS_ROTATION,),
    setup=SETUP_WITH_TOLERANCE,
)
