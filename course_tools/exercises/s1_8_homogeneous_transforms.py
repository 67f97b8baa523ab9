"""1.8 Homogeneous transformation matrices: the inverse of a transform."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.cases import random_rotations, random_transforms, rotation, transform, unit
from ..grading.harness import Case, Exercise, Mistake, array
from . import Assignment

# -- the inverse of a transform -----------------------------------------------------------------


def transform_inverse(T):
    """The inverse [[R^T, -R^T p], [0, 1]] of the transform T = [[R, p], [0, 1]]."""
    ### BEGIN SOLUTION
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    T_inv = np.eye(4)
    T_inv[:3, :3] = R.T
    T_inv[:3, 3] = -R.T @ p
    return T_inv
    ### END SOLUTION


def _inverse_random(rng):
    return [Case((T,), "random transform") for T in random_transforms(rng, 12)]


def _inverse_edge(rng):
    return [
        Case((np.eye(4),), "the identity"),
        Case((transform(rotation(unit([0, 1, 1]), np.pi), [10.0, -20, 30]),), "a half turn"),
        Case((transform(random_rotations(rng, 1)[0], [1e3, -2e3, 5e2]),), "a far origin"),
    ]


TRANSFORM_INVERSE = Exercise(
    solution=transform_inverse,
    instructions=r"""
## Exercise: the inverse of a transform

A homogeneous transformation matrix $T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}$, with
$R \in SO(3)$ and $p \in \mathbb R^3$, has the inverse

$$T^{-1} = \begin{bmatrix} R^{\mathsf T} & -R^{\mathsf T}p \\ 0 & 1 \end{bmatrix} \in SE(3),$$

so $T_{ba} = T_{ab}^{-1}$. Compute it with this formula (no general matrix inversion needed).

Write `transform_inverse(T)`: `T` is a 4×4 numpy array in SE(3); return $T^{-1}$, shape (4, 4).
""",
    reference=ml.transform_inverse,
    output=array(4, 4, group="SE3"),
    cases={
        "example": lambda rng: [
            Case(
                (transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 2, 3]),),
                "90° about z, then p = (1, 2, 3)",
            )
        ],
        "basic": lambda rng: [
            Case((transform(np.eye(3), [4.0, -1, 0.5]),), "a pure translation"),
            Case((transform(rotation(unit([1, 1, 1]), 2.0), [0, 0, 0]),), "a pure rotation"),
            Case(
                (np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]]),),
                "the car's T_sb, book example",
            ),
        ],
        "random": _inverse_random,
        "edge": _inverse_edge,
    },
    edge_text="the identity, a half turn, a far origin",
    mistakes=[
        Mistake(
            "-R p instead of -R^T p: T^-1 = [[R^T, -R^T p], [0, 1]]",
            lambda T: transform(
                np.asarray(T)[:3, :3].T, -np.asarray(T)[:3, :3] @ np.asarray(T)[:3, 3]
            ),
        ),
        Mistake(
            "the minus sign of -R^T p forgotten",
            lambda T: transform(
                np.asarray(T)[:3, :3].T, np.asarray(T)[:3, :3].T @ np.asarray(T)[:3, 3]
            ),
        ),
        Mistake(
            "the translation only negated, -p: it must also be rotated, -R^T p",
            lambda T: transform(np.asarray(T)[:3, :3].T, -np.asarray(T)[:3, 3]),
        ),
        Mistake(
            "R not transposed: the rotation block of T^-1 is R^T",
            lambda T: transform(
                np.asarray(T)[:3, :3], -np.asarray(T)[:3, :3].T @ np.asarray(T)[:3, 3]
            ),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.8-homogeneous-transforms",
    notebook="homogeneous_transforms",
    intro=r"""
# 1.8 Homogeneous transformation matrices

A transform $T \in SE(3)$ holds an orientation and a position. Frames cancel like subscripts:
$T_{ab}T_{bc} = T_{ac}$ and $T_{ab}\,p_b = p_a$ (for $p_b$ written as $(p_b, 1)$).
""",
    exercises=(TRANSFORM_INVERSE,),
)
