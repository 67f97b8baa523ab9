"""1.8 Homogeneous transformation matrices: a transform from (R, p), its inverse, points and
free vectors in another frame, and a chain of frames (a camera, a robot and an object)."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.cases import (
    inverse_transform,
    random_rotations,
    random_transforms,
    rotation,
    transform,
    unit,
)
from ..grading.model import Case, Exercise, Mistake, array
from . import Assignment

# -- a transform from a rotation and a position -------------------------------------------------


def rp_to_transform(R, p):
    """The transform T = [[R, p], [0, 1]]."""
    ### BEGIN SOLUTION
    T = np.eye(4)
    T[:3, :3] = np.asarray(R, dtype=float)
    T[:3, 3] = np.asarray(p, dtype=float)
    return T
    ### END SOLUTION


def _rp_random(rng):
    return [
        Case((R, rng.uniform(-3, 3, size=3)), "random rotation and position")
        for R in random_rotations(rng, 10)
    ]


def _with_last_row(T, row) -> np.ndarray:
    T = np.array(T, dtype=float)
    T[3] = row
    return T


def _p_in_last_row(R, p) -> np.ndarray:
    T = transform(R, np.zeros(3))
    T[3, :3] = p
    return T


RP_TO_TRANSFORM = Exercise(
    solution=rp_to_transform,
    instructions=r"""
## Exercise: a transform from a rotation and a position

The configuration of a frame {b} in a frame {a} is the orientation $R = R_{ab}$ (the axes of
{b} written in {a}) together with the position $p = p_{ab}$ of the origin of {b} written in
{a}, packed into one 4×4 matrix:

$$T_{ab} = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}
= \begin{bmatrix} r_{11} & r_{12} & r_{13} & p_1 \\ r_{21} & r_{22} & r_{23} & p_2 \\
r_{31} & r_{32} & r_{33} & p_3 \\ 0 & 0 & 0 & 1 \end{bmatrix} \in SE(3).$$

Write `rp_to_transform(R, p)`: `R` is a 3×3 rotation matrix and `p` a vector of shape (3,)
(numpy arrays); return $T$. Its last row must be exactly $(0, 0, 0, 1)$ (to within $10^{-9}$).

{{accepted}}
""",
    reference=ml.rp_to_transform,
    output=array(4, 4, group="SE3"),
    cases={
        "example": lambda rng: [
            Case((rotation([0, 0, 1.0], np.pi / 2), np.array([1.0, 2, 3])), "90° about z, p")
        ],
        "basic": lambda rng: [
            Case((np.eye(3), np.array([4.0, -1, 0.5])), "a pure translation"),
            Case((rotation(unit([1, 1, 1]), 2.0), np.zeros(3)), "a pure rotation"),
            Case((np.diag([-1.0, 1, -1]), np.array([4.0, 0.4, 0])), "the car's T_sb"),
        ],
        "random": _rp_random,
        "edge": lambda rng: [
            Case((np.eye(3), np.zeros(3)), "the identity"),
            Case((rotation(unit([0, 1, 1]), np.pi), np.array([1e3, -2e3, 5e2])), "a far origin"),
        ],
    },
    edge_text="the identity, a half turn with a far origin",
    mistakes=[
        Mistake(
            "p put in the last row instead of the last column: T = [[R, p], [0, 1]], p is "
            "the column T[:3, 3]",
            _p_in_last_row,
        ),
        Mistake(
            "R transposed: the columns of R_ab are the axes of {b} written in {a}; put R as it is",
            lambda R, p: transform(np.asarray(R).T, p),
        ),
        Mistake(
            "p negated: T holds p_ab, the position of {b}'s origin in {a}, as it is",
            lambda R, p: transform(R, -np.asarray(p, dtype=float)),
        ),
        Mistake(
            "the last row left as zeros: it is (0, 0, 0, 1)",
            lambda R, p: _with_last_row(transform(R, p), [0, 0, 0, 0]),
        ),
    ],
)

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


def _rp(T):
    T = np.asarray(T, dtype=float)
    return T[:3, :3], T[:3, 3]


TRANSFORM_INVERSE = Exercise(
    solution=transform_inverse,
    instructions=r"""
## Exercise: the inverse of a transform

A homogeneous transformation matrix $T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}$, with
$R \in SO(3)$ and $p \in \mathbb R^3$, has the inverse

$$T^{-1} = \begin{bmatrix} R^{\mathsf T} & -R^{\mathsf T}p \\ 0 & 1 \end{bmatrix} \in SE(3),$$

so $T_{ba} = T_{ab}^{-1}$. Compute it with this formula (no general matrix inversion is
needed; `np.linalg.inv` is accepted too). The transpose of the whole 4×4 matrix is **not** its
inverse: only the rotation block inverts by transposing.

Write `transform_inverse(T)`: `T` is a 4×4 numpy array in SE(3); return $T^{-1}$. You may
call your `rp_to_transform`.

{{accepted}}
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
            lambda T: transform(_rp(T)[0].T, -_rp(T)[0] @ _rp(T)[1]),
        ),
        Mistake(
            "the minus sign of -R^T p forgotten",
            lambda T: transform(_rp(T)[0].T, _rp(T)[0].T @ _rp(T)[1]),
        ),
        Mistake(
            "the translation only negated, -p: it must also be rotated, -R^T p",
            lambda T: transform(_rp(T)[0].T, -_rp(T)[1]),
        ),
        Mistake(
            "R not transposed: the rotation block of T^-1 is R^T",
            lambda T: transform(_rp(T)[0], -_rp(T)[0].T @ _rp(T)[1]),
        ),
        Mistake(
            "the transpose of the whole 4×4 matrix (T.T): only the rotation block inverts by "
            "transposing; T^-1 = [[R^T, -R^T p], [0, 1]]",
            lambda T: np.asarray(T, dtype=float).T,
        ),
    ],
)

# -- points and free vectors in another frame ---------------------------------------------------


def change_frame(T_ab, x_b, is_point):
    """x written in {a}: T_ab (x_b, 1) for a point, R_ab x_b for a free vector."""
    ### BEGIN SOLUTION
    T_ab = np.asarray(T_ab, dtype=float)
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    x_a = R @ np.asarray(x_b, dtype=float)
    return x_a + p if is_point else x_a
    ### END SOLUTION


def _change_frame_reference(T_ab, x_b, is_point):
    return ml.transform_point(T_ab, x_b) if is_point else ml.transform_vector(T_ab, x_b)


def _change_random(rng):
    return [
        Case((T, rng.uniform(-3, 3, size=3), bool(i % 2)), "random, a " + _kind(i % 2))
        for i, T in enumerate(random_transforms(rng, 12))
    ]


def _kind(is_point) -> str:
    return "point" if is_point else "free vector"


def _change_basic(rng):
    T = transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 2, 0])
    return [
        Case((T, np.array([1.0, 0, 0]), True), "the point x_b = (1, 0, 0)"),
        Case((T, np.array([1.0, 0, 0]), False), "the velocity x_b = (1, 0, 0): a free vector"),
        Case((transform(np.eye(3), [0, 0, 5.0]), np.array([1.0, 2, 3]), False), "translation"),
        Case((transform(np.eye(3), [0, 0, 5.0]), np.array([1.0, 2, 3]), True), "translation"),
    ]


def _change_edge(rng):
    T = random_transforms(rng, 1)[0]
    return [
        Case((T, np.zeros(3), True), "the origin of {b}: p_ab"),
        Case((T, np.zeros(3), False), "the zero vector"),
        Case((np.eye(4), np.array([1.0, -2, 3]), True), "T = I"),
        Case(
            (transform(rotation(unit([1, -1, 0]), np.pi), [0, 0, 2.0]), unit([1, -1, 0]), False),
            "a vector along the axis of a half turn",
        ),
        Case(
            (transform(random_rotations(rng, 1)[0], [1e3, -2e3, 5e2]), np.ones(3), True),
            "a far origin",
        ),
    ]


CHANGE_FRAME = Exercise(
    solution=change_frame,
    instructions=r"""
## Exercise: a point and a free vector in another frame

$T_{ab} = \begin{bmatrix} R_{ab} & p_{ab} \\ 0 & 1 \end{bmatrix}$ changes the frame of
what is written in {b} into {a}, by $T_{ab}\,(x_b, 1) = (x_a, 1)$ with the homogeneous
coordinate 1. That is right for a **point** (a location: its coordinates depend on where the
origin is). A **free vector** (a velocity, a force, a direction, the difference of two points)
has no location: moving the origin does not change it, so it is written with the homogeneous
coordinate 0 and only rotated.

- point: $x_a = R_{ab}\,x_b + p_{ab}$;
- free vector: $x_a = R_{ab}\,x_b$.

Write `change_frame(T_ab, x_b, is_point)`: `T_ab` is a 4×4 transform, `x_b` a vector of shape
(3,) written in {b} (numpy arrays), and `is_point` is `True` for a point and `False` for a free
vector; return $x_a$, shape (3,).

{{accepted}}
""",
    reference=_change_frame_reference,
    output=array(3),
    cases={
        "example": lambda rng: [
            Case(
                (
                    transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 2, 0]),
                    np.array([0, 1.0, 0]),
                    True,
                ),
                "{b} turned 90° about z with its origin at (1, 2, 0); the point (0, 1, 0) of {b}",
            )
        ],
        "basic": _change_basic,
        "random": _change_random,
        "edge": _change_edge,
    },
    edge_text="the origin of {b} and the zero vector, T = I, a half turn, a far origin",
    mistakes=[
        Mistake(
            "a free vector translated as if it were a point: only points get + p_ab; a free "
            "vector is only rotated, x_a = R_ab x_b",
            lambda T, x, point: _rp(T)[0] @ x + _rp(T)[1],
        ),
        Mistake(
            "a point only rotated: a point also moves with the origin, x_a = R_ab x_b + p_ab",
            lambda T, x, point: _rp(T)[0] @ x,
        ),
        Mistake(
            "T_ba = T_ab^-1 used: that writes {a}'s coordinates in {b}; x_a = R_ab x_b (+ p_ab "
            "for a point)",
            lambda T, x, point: _change_frame_reference(inverse_transform(T), x, point),
        ),
        Mistake(
            "points and free vectors swapped: a point gets + p_ab (homogeneous coordinate 1), a "
            "free vector does not (coordinate 0)",
            lambda T, x, point: _change_frame_reference(T, x, not point),
        ),
        Mistake(
            "p_ab subtracted: x_a = R_ab x_b + p_ab",
            lambda T, x, point: _rp(T)[0] @ x - (_rp(T)[1] if point else 0),
        ),
    ],
)

# -- a chain of frames: camera, robot, object ---------------------------------------------------

_S = 1 / np.sqrt(2)
#: A scene like the book's Example 3.19 (Figure 3.18), lengths in millimetres.
T_DB = np.array([[0, 0, -1.0, 250], [0, -1, 0, -150], [-1, 0, 0, 200], [0, 0, 0, 1]])
T_DE = np.array([[0, 0, -1.0, 300], [0, -1, 0, 100], [-1, 0, 0, 120], [0, 0, 0, 1]])
T_BC = np.array([[0, -_S, -_S, 30], [0, _S, -_S, -40], [1, 0, 0, 25], [0, 0, 0, 1]])


def object_in_hand_frame(T_db, T_de, T_bc):
    """T_ce: the object {e} in the hand frame {c}, = (T_db T_bc)^-1 T_de."""

    ### BEGIN SOLUTION
    def inverse(T):
        R, p = T[:3, :3], T[:3, 3]
        T_inv = np.eye(4)
        T_inv[:3, :3] = R.T
        T_inv[:3, 3] = -R.T @ p
        return T_inv

    T_db, T_de, T_bc = (np.asarray(T, dtype=float) for T in (T_db, T_de, T_bc))
    T_dc = T_db @ T_bc
    return inverse(T_dc) @ T_de
    ### END SOLUTION


def _object_reference(T_db, T_de, T_bc):
    return ml.transform_inverse(np.asarray(T_db) @ T_bc) @ T_de


def _object_random(rng):
    Ts = random_transforms(rng, 36)
    return [Case((Ts[i], Ts[i + 12], Ts[i + 24]), "random scene") for i in range(12)]


def _object_edge(rng):
    T = random_transforms(rng, 1)[0]
    return [
        Case((np.eye(4), T, np.eye(4)), "camera, base and hand coincide: T_ce = T_de"),
        Case((T, T @ transform(np.eye(3), [0, 0, 0.1]), np.eye(4)), "the object 0.1 above"),
        Case((T, T, np.eye(4)), "the hand holds the object: T_ce = I"),
        Case((np.eye(4), np.eye(4), T), "only the arm moved"),
    ]


def _inv(T) -> np.ndarray:
    return inverse_transform(T)


OBJECT_IN_HAND_FRAME = Exercise(
    solution=object_in_hand_frame,
    instructions=r"""
## Exercise: where is the object, seen from the hand?

A scene like the book's Example 3.19: a mobile robot (base frame {b}) carries an arm whose
hand has the frame {c}; a camera (frame {d}) fixed to the ceiling sees both the robot's base
and an object {e}. The camera measures $T_{db}$ (the base in the camera's frame) and $T_{de}$
(the object in the camera's frame); the arm's joint angles give $T_{bc}$ (the hand in the
base's frame). To grasp the object, the robot needs $T_{ce}$: the object in the hand's frame.

Work it out with the subscript cancellation rule ($T_{xy}T_{yz} = T_{xz}$, $T_{yx} =
T_{xy}^{-1}$): write $T_{de}$ as a chain through {b} and {c}, then solve for $T_{ce}$. Check
every product by eye: neighbouring subscripts must match.

Write `object_in_hand_frame(T_db, T_de, T_bc)`: the three are 4×4 transforms (numpy arrays);
return $T_{ce}$. You may call your `transform_inverse`.

{{accepted}}
""",
    reference=_object_reference,
    output=array(4, 4, group="SE3"),
    cases={
        "example": lambda rng: [Case((T_DB, T_DE, T_BC), "the scene, lengths in millimetres")],
        "basic": lambda rng: [
            Case(
                (
                    transform(np.eye(3), [1.0, 0, 0]),
                    transform(np.eye(3), [3.0, 0, 0]),
                    transform(np.eye(3), [0, 1.0, 0]),
                ),
                "pure translations: T_ce is the translation (2, -1, 0)",
            ),
            Case(
                (
                    transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 0, 0]),
                    transform(np.eye(3), [2.0, 2, 0]),
                    transform(rotation([1.0, 0, 0], 0.5), [0, 0, 1.0]),
                ),
                "a turned base and a turned hand",
            ),
        ],
        "random": _object_random,
        "edge": _object_edge,
    },
    edge_text="frames that coincide, an object held in the hand, only the arm moving",
    mistakes=[
        Mistake(
            "the inverses in the wrong order: T_ce = T_cb T_bd T_de = T_bc^-1 T_db^-1 T_de, and "
            "(T_db T_bc)^-1 = T_bc^-1 T_db^-1, not T_db^-1 T_bc^-1",
            lambda A, B, C: _inv(A) @ _inv(C) @ B,
        ),
        Mistake(
            "T_db used where T_bd = T_db^-1 is needed: the chain from {c} to {e} runs "
            "T_cb T_bd T_de, and T_bd is the inverse of the camera's measurement T_db",
            lambda A, B, C: _inv(C) @ A @ B,
        ),
        Mistake(
            "T_bc used where T_cb = T_bc^-1 is needed: T_ce = T_cb T_bd T_de",
            lambda A, B, C: C @ _inv(A) @ B,
        ),
        Mistake(
            "T_ec, the hand in the object's frame, instead of T_ce: you returned the inverse "
            "of the answer",
            lambda A, B, C: _inv(_inv(A @ C) @ B),
        ),
        Mistake(
            "a 4×4 transpose used as an inverse: only the rotation block inverts by "
            "transposing; T^-1 = [[R^T, -R^T p], [0, 1]]",
            lambda A, B, C: np.asarray(C).T @ np.asarray(A).T @ B,
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.8-homogeneous-transforms",
    notebook="homogeneous_transforms",
    intro=r"""
# 1.8 Homogeneous transformation matrices

A transform $T \in SE(3)$ holds an orientation and a position. Frames cancel like subscripts:
$T_{ab}T_{bc} = T_{ac}$ and $T_{ab}\,p_b = p_a$ (for $p_b$ written as $(p_b, 1)$). The tasks
build on each other: you may call a function you wrote earlier in this notebook.
""",
    exercises=(RP_TO_TRANSFORM, TRANSFORM_INVERSE, CHANGE_FRAME, OBJECT_IN_HAND_FRAME),
)
