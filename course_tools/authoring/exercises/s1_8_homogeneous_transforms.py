"""1.8 Homogeneous transformation matrices: a transform from (R, p), its inverse, points and
free vectors in another frame, which kind of 4×4 matrix a matrix is, and a problem in three
parts on the camera scene of the book's Example 3.19 (Figure 3.18)."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib.plotting.scene_camera import plot_camera_scene

from ...checking.model import Case, Exercise, Mistake, array, choice
from ..cases import (
    general_poses,
    inverse_transform,
    one_of,
    random_rotations,
    random_transforms,
    rotation,
    skew_matrix,
    transform,
    unit,
)
from . import SETUP_WITH_TOLERANCE, TOLERANCE, Assignment

# -- a transform from a rotation and a position -------------------------------------------------


def rp_to_transform(R, p):
    """T (4x4), the transform of the rotation R (3x3) and the position p (3)."""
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
        "example": one_of(
            Case((rotation([0, 0, 1.0], np.pi / 2), np.array([1.0, 2, 3])), "90° about z, p"),
            *general_poses(lambda R, p: (R, p)),
        ),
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
    """The inverse (4x4) of the transform T (4x4)."""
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
    kind="derive",
    instructions=r"""
## Exercise: the inverse of a transform

$T_{ab} = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}$, with $R \in SO(3)$ and
$p \in \mathbb R^3$, writes a point given in {b} in the frame {a}: $x_a = R\,x_b + p$. Its
inverse $T_{ba} = T_{ab}^{-1}$ goes back, from $x_a$ to $x_b$. Solve $x_a = R\,x_b + p$ for
$x_b$ (what is the inverse of a rotation matrix?), and read off the rotation block and the
translation of $T^{-1}$; it is again a transform, with last row $(0, 0, 0, 1)$. No general
matrix inversion is needed (`np.linalg.inv` is accepted too). Beware: the transpose of the whole
4×4 matrix is not its inverse.

Write `transform_inverse(T)`: `T` is a 4×4 numpy array in SE(3); return $T^{-1}$. You may
call your `rp_to_transform`.

{{accepted}}
""",
    reference=ml.transform_inverse,
    output=array(4, 4, group="SE3"),
    cases={
        "example": one_of(
            Case(
                (transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 2, 3]),),
                "90° about z, then p = (1, 2, 3)",
            ),
            *general_poses(lambda R, p: (transform(R, p),), ", then p = "),
        ),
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
    """x_a (3), the vector x_b (3, written in {b}) written in {a}, a point if is_point, else a
    free vector; T_ab (4x4) is the configuration of {b} in {a}."""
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

# -- which kind of 4×4 matrix is it? ------------------------------------------------------------

_KINDS_4X4 = ("SE(3)", "se(3)", "mirror", "not orthogonal", "none")


def classify_4x4(M):
    """What the 4x4 matrix M is: "SE(3)", "se(3)", "mirror", "not orthogonal" or "none"."""
    ### BEGIN SOLUTION
    M = np.asarray(M, dtype=float)
    A, last = M[:3, :3], M[3]
    if np.all(np.abs(last - [0, 0, 0, 1]) <= TOLERANCE):
        if np.any(np.abs(A.T @ A - np.eye(3)) > TOLERANCE):
            return "not orthogonal"
        return "SE(3)" if np.linalg.det(A) > 0 else "mirror"
    if np.all(np.abs(last) <= TOLERANCE) and np.all(np.abs(A + A.T) <= TOLERANCE):
        return "se(3)"
    return "none"
    ### END SOLUTION


def _classified(M, last_row=True, orthogonal=True, det=True, skew=True, twist=True) -> str:
    """The answer, or a mistaken one with a check left out (each flag False drops one)."""
    M = np.asarray(M, dtype=float)
    A, last = M[:3, :3], M[3]
    if not last_row or np.allclose(last, [0, 0, 0, 1], rtol=0, atol=TOLERANCE):
        if orthogonal and not np.allclose(A.T @ A, np.eye(3), rtol=0, atol=TOLERANCE):
            return "not orthogonal"
        return "SE(3)" if not det or np.linalg.det(A) > 0 else "mirror"
    if (
        twist
        and np.allclose(last, 0, atol=TOLERANCE)
        and (not skew or np.allclose(A + A.T, 0, atol=TOLERANCE))
    ):
        return "se(3)"
    return "none"


def _twist_matrix(w, v) -> np.ndarray:
    M = np.zeros((4, 4))
    M[:3, :3] = skew_matrix(w)
    M[:3, 3] = v
    return M


def _mirror(R, p) -> np.ndarray:
    return transform(np.asarray(R) @ np.diag([1.0, 1, -1]), p)


def _shear(p) -> np.ndarray:
    return transform(np.array([[1.0, 0.5, 0], [0, 1, 0], [0, 0, 1]]), p)


def _classify_random(rng):
    cases = []
    for kind in rng.permutation(14) % 7:
        R, p = random_rotations(rng, 1)[0], rng.uniform(-3, 3, size=3)
        if kind == 0:
            cases.append(Case((transform(R, p),), "a random matrix"))
        elif kind == 1:
            cases.append(Case((_twist_matrix(rng.normal(size=3), p),), "a random matrix"))
        elif kind == 2:
            cases.append(Case((_mirror(R, p),), "a random matrix"))
        elif kind == 3:
            cases.append(Case((transform(rng.uniform(1.5, 3) * R, p),), "a random matrix"))
        elif kind == 4:
            cases.append(Case((transform(R, p).T,), "a random matrix"))
        elif kind == 5:
            cases.append(Case((transform(R, p) @ _shear(np.zeros(3)),), "a random matrix"))
        else:
            cases.append(Case((_with_last_row(transform(R, p), 0),), "a random matrix"))
    return cases


CLASSIFY_4X4 = Exercise(
    solution=classify_4x4,
    kind="choose",
    instructions=r"""
## Exercise: which kind of 4×4 matrix is it?

A 4×4 matrix that looks like $\begin{bmatrix} A & p \\ r & s \end{bmatrix}$ ($A$ its 3×3
block, $(r, s)$ its last row) is one of:

- `"SE(3)"`: a rigid transform, a configuration or a displacement;
- `"se(3)"`: the matrix $[\mathcal V]$ of a twist, as in the next section
  (an angular velocity and a linear one);
- `"mirror"`: its last row is that of a transform and $A$ has orthonormal columns, but it
  turns a right-handed frame into a left-handed one;
- `"not orthogonal"`: its last row is that of a transform, but $A$ stretches or shears;
- `"none"`: anything else.

Work out from the definitions of $SE(3)$, $SO(3)$ and $se(3)$ what each needs, then write
`classify_4x4(M)`: `M` is a 4×4 numpy array; return its kind. Compare entries with the
tolerance {{tolerance}}: every case is either exact or off by much more.

{{accepted}}
""",
    reference=lambda M: _classified(M),
    output=choice(*_KINDS_4X4),
    tolerance=TOLERANCE,
    cases={
        "example": lambda rng: [
            Case((transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 2, 3]),), "90° about z, p")
        ],
        "basic": lambda rng: [
            Case(
                (np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]]),),
                "the car example's first matrix",
            ),
            Case((_twist_matrix([0, 0, 2.0], [-2.0, -4, 0]),), "the car example's second matrix"),
            Case((transform(np.diag([1.0, 1, -1]), [1.0, 0, 0]),), "z flipped"),
            Case((transform(2 * rotation([1.0, 0, 0], 0.5), [0, 1.0, 0]),), "a rotation times 2"),
            Case(
                (transform(rotation([0, 1.0, 0], 1.0), [1.0, 2, 3]).T,), "a transform, transposed"
            ),
            Case(
                (_with_last_row(transform(rotation([0, 0, 1.0], 1.0), [1.0, 2, 0]), 0),),
                "a rotation and a position, last row zero",
            ),
        ],
        "random": _classify_random,
        "edge": lambda rng: [
            Case((np.eye(4),), "the identity"),
            Case((np.zeros((4, 4)),), "the zero matrix"),
            Case((transform(-np.eye(3), [0, 0, 1.0]),), "the block -I"),
            Case((transform(np.diag([-1.0, -1, 1]), [0, 0, 1.0]),), "a half turn about z"),
            Case((_shear([1.0, 0, 0]),), "a shear, det 1"),
            Case(
                (_twist_matrix([0, 0, 1.0], [1.0, 0, 0]) + np.diag([0, 0, 0, 1.0]),),
                "a skew block with the last row (0, 0, 0, 1)",
            ),
            Case((np.diag([1.0, 1, 1, 2]),), "last row (0, 0, 0, 2)"),
        ],
    },
    edge_text="the identity, the zero matrix, the blocks -I, a half turn, a shear and a skew one",
    compared="It is compared as a string: exactly one of the five above.",
    mistakes=[
        Mistake(
            "only the last row checked: (0, 0, 0, 1) is not enough, the block R must also be a "
            "rotation (R^T R = I and det R = +1)",
            lambda M: _classified(M, orthogonal=False, det=False),
        ),
        Mistake(
            "a reflection taken for a rotation: orthonormal columns with det R = -1 reflect (a "
            "left-handed frame); a rotation needs det R = +1",
            lambda M: _classified(M, det=False),
        ),
        Mistake(
            "det R = +1 taken as enough: a shear or a stretch can have it too; R^T R = I is "
            "needed as well",
            lambda M: (
                "SE(3)"
                if _classified(M) == "not orthogonal"
                and abs(np.linalg.det(np.asarray(M)[:3, :3]) - 1) <= TOLERANCE
                else _classified(M)
            ),
        ),
        Mistake(
            "the last row not checked: a transform's transpose has p in its last row and is no "
            "transform",
            lambda M: _classified(M, last_row=False),
        ),
        Mistake(
            "a twist's matrix [V] not recognised: its last row is (0, 0, 0, 0) and its 3×3 "
            "block [omega] is skew-symmetric",
            lambda M: _classified(M, twist=False),
        ),
        Mistake(
            "a zero last row taken as enough for se(3): the 3×3 block of [V] must also be "
            "skew-symmetric, [omega]^T = -[omega]",
            lambda M: _classified(M, skew=False),
        ),
    ],
)

# -- a multi-part problem: the camera scene of Example 3.19 (Figure 3.18) ------------------------

_S = 1 / np.sqrt(2)
#: The book's Example 3.19 (Figure 3.18), lengths in centimetres: the camera {d} in the room {a},
#: the platform {b} and the object {e} as the camera sees them, the gripper {c} on the platform.
T_AD = np.array([[0, 0, -1.0, 400], [0, -1, 0, 50], [-1, 0, 0, 300], [0, 0, 0, 1]])
T_DB = np.array([[0, 0, -1.0, 250], [0, -1, 0, -150], [-1, 0, 0, 200], [0, 0, 0, 1]])
T_DE = np.array([[0, 0, -1.0, 300], [0, -1, 0, 100], [-1, 0, 0, 120], [0, 0, 0, 1]])
T_BC = np.array([[0, -_S, -_S, 30], [0, _S, -_S, -40], [1, 0, 0, 25], [0, 0, 0, 1]])
T_AC = T_AD @ T_DB @ T_BC


def _scene(rng=None):
    return plot_camera_scene(T_AD, T_DB, T_BC, T_DE)


#: The caption, shared by the three parts.
_CAPTION = r"""
{{figure}}

*The scene of the book's Example 3.19 (Figure 3.18), lengths in centimetres.* A room has the
fixed frame {a}, $z_a$ pointing up. A camera, frame {d}, hangs from the ceiling with its origin
at $(400, 50, 300)$ in {a}; it looks straight down along its $x_d$-axis (which points along
$-z_a$), and its $y_d$-axis points along $-y_a$. A mobile platform {b} carries an arm whose
gripper has the frame {c}, and an object {e} waits to be picked up. The camera measures the
platform and the object in its own frame, $T_{db}$ and $T_{de}$; the arm's joint angles give
the gripper in the platform's frame, $T_{bc}$:

$$T_{db} = \begin{bmatrix} 0 & 0 & -1 & 250 \\ 0 & -1 & 0 & -150 \\ -1 & 0 & 0 & 200 \\
0 & 0 & 0 & 1 \end{bmatrix}, \quad
T_{de} = \begin{bmatrix} 0 & 0 & -1 & 300 \\ 0 & -1 & 0 & 100 \\ -1 & 0 & 0 & 120 \\
0 & 0 & 0 & 1 \end{bmatrix}, \quad
T_{bc} = \begin{bmatrix} 0 & -1/\sqrt2 & -1/\sqrt2 & 30 \\ 0 & 1/\sqrt2 & -1/\sqrt2 & -40 \\
1 & 0 & 0 & 25 \\ 0 & 0 & 0 & 1 \end{bmatrix}.$$

This problem has three parts, each graded on its own: (1) the camera's frame in the room,
(2) the gripper in the room, (3) the object seen from the gripper, which the robot needs to
grasp it. Each part takes what the parts before it compute as arguments: the checks give
it the right values, so a slip in one part costs that part only.
"""


def frame_from_axes(x_axis, y_axis, origin):
    """T (4x4), in {a}, of the frame whose x- and y-axes point along x_axis and y_axis (3, unit,
    perpendicular) and whose origin is origin (3), all written in {a}."""
    ### BEGIN SOLUTION
    x, y = np.asarray(x_axis, dtype=float), np.asarray(y_axis, dtype=float)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, y, np.cross(x, y)])
    T[:3, 3] = np.asarray(origin, dtype=float)
    return T
    ### END SOLUTION


def _frame_reference(x_axis, y_axis, origin):
    x, y = np.asarray(x_axis, dtype=float), np.asarray(y_axis, dtype=float)
    return ml.rp_to_transform(np.column_stack([x, y, np.cross(x, y)]), origin)


def _axes_of(T, note):
    T = np.asarray(T, dtype=float)
    return Case((T[:3, 0].copy(), T[:3, 1].copy(), T[:3, 3].copy()), note)


FRAME_FROM_AXES = Exercise(
    solution=frame_from_axes,
    kind="scene",
    instructions=r"""
## Exercise: the camera scene, part 1: a frame from where its axes point
"""
    + _CAPTION
    + r"""
A caption says where a frame's axes point and where its origin is; the transform follows. Build
the camera's $T_{ad}$ from the caption: which part of $T$ holds the directions of the axes, and
where does the third axis $z_d$ point (a frame is right-handed)?

Write `frame_from_axes(x_axis, y_axis, origin)`: `x_axis` and `y_axis` are perpendicular unit
vectors of shape (3,), the directions of a frame's $x$- and $y$-axes written in {a}, and
`origin` the position of its origin in {a}; return the frame's configuration $T$ in {a}, a
4×4 array. The example is the camera: `frame_from_axes((0, 0, -1), (0, -1, 0), (400, 50, 300))`
is $T_{ad}$. You may call your `rp_to_transform`.

{{accepted}}
""",
    reference=_frame_reference,
    output=array(4, 4, group="SE3"),
    figure=_scene,
    cases={
        "example": lambda rng: [_axes_of(T_AD, "the camera {d} in the room {a}")],
        "basic": lambda rng: [
            _axes_of(T_DB, "the platform {b} in the camera's frame {d}"),
            _axes_of(T_DE, "the object {e} in the camera's frame {d}"),
            _axes_of(T_BC, "the gripper {c} in the platform's frame {b}"),
        ],
        "random": lambda rng: [
            _axes_of(transform(R, rng.uniform(-300, 300, size=3)), "random axes and origin")
            for R in random_rotations(rng, 10)
        ],
        "edge": lambda rng: [
            Case((np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.zeros(3)), "the room's own"),
            Case(
                (np.array([0, 1.0, 0]), np.array([1.0, 0, 0]), np.array([0, 0, 250.0])),
                "x and y swapped: z points down",
            ),
            Case(
                (np.array([0, 0, 1.0]), np.array([1.0, 0, 0]), np.zeros(3)),
                "the axes cycled: z along y_a",
            ),
        ],
    },
    edge_text="the room's own axes, x and y swapped (z points down), the axes cycled",
    mistakes=[
        Mistake(
            "the axes put in the rows of R: the columns of R_ad are the axes x_d, y_d, z_d "
            "written in {a}",
            lambda x, y, o: transform(np.vstack([x, y, np.cross(x, y)]), o),
        ),
        Mistake(
            "z = y × x: a left-handed frame (det R = -1); a right-handed frame has z = x × y",
            lambda x, y, o: transform(np.column_stack([x, y, np.cross(y, x)]), o),
        ),
        Mistake(
            "z taken as (0, 0, 1), the room's z: the third axis is z = x × y",
            lambda x, y, o: transform(np.column_stack([x, y, [0, 0, 1.0]]), o),
        ),
        Mistake(
            "T_da instead of T_ad: you returned the inverse; T_ad holds the camera's axes and "
            "origin written in {a}",
            lambda x, y, o: inverse_transform(_frame_reference(x, y, o)),
        ),
    ],
)


def hand_in_room(T_ad, T_db, T_bc):
    """T_ac (4x4), the gripper {c} in the room {a}, from the scene's T_ad, T_db and T_bc (4x4
    each)."""
    ### BEGIN SOLUTION
    T_ad, T_db, T_bc = (np.asarray(T, dtype=float) for T in (T_ad, T_db, T_bc))
    T_ab = T_ad @ T_db
    return T_ab @ T_bc
    ### END SOLUTION


def _hand_random(rng):
    Ts = random_transforms(rng, 30)
    return [Case((Ts[i], Ts[i + 10], Ts[i + 20]), "a random scene") for i in range(10)]


HAND_IN_ROOM = Exercise(
    solution=hand_in_room,
    kind="scene",
    instructions=r"""
## Exercise: the camera scene, part 2: the gripper in the room
"""
    + _CAPTION.replace("{{figure}}", "*(The figure of the scene is above, with part 1.)*")
    + r"""
The robot's controller works in the room's frame. Where is the gripper in the room, $T_{ac}$?
Chain what is known (the camera in the room, what the camera measures, what the joints give)
so that neighbouring subscripts cancel, and check each product by eye.

Write `hand_in_room(T_ad, T_db, T_bc)`: the three are 4×4 transforms (numpy arrays; $T_{ad}$
is what part 1 gives); return $T_{ac}$.

{{accepted}}
""",
    reference=lambda T_ad, T_db, T_bc: np.asarray(T_ad) @ T_db @ T_bc,
    output=array(4, 4, group="SE3"),
    cases={
        "example": lambda rng: [Case((T_AD, T_DB, T_BC), "the scene, in centimetres")],
        "basic": lambda rng: [
            Case(
                (
                    transform(np.eye(3), [0, 0, 300.0]),
                    transform(np.eye(3), [100.0, 0, -250]),
                    transform(np.eye(3), [0, 20.0, 30]),
                ),
                "pure translations: T_ac is the translation (100, 20, 80)",
            ),
            Case(
                (
                    transform(rotation([1.0, 0, 0], np.pi), [0, 0, 300.0]),
                    transform(rotation([0, 0, 1.0], np.pi / 2), [50.0, 0, 250]),
                    transform(rotation([0, 1.0, 0], 0.5), [10.0, 0, 20]),
                ),
                "a camera looking down, a turned platform and gripper",
            ),
        ],
        "random": _hand_random,
        "edge": lambda rng: [
            Case((np.eye(4), T_DB, T_BC), "the camera at the room's origin, its axes the room's"),
            Case((T_AD, T_DB, np.eye(4)), "the gripper at the platform's frame"),
            Case((T_AD, inverse_transform(T_AD), T_BC), "the platform at the room's origin"),
        ],
    },
    edge_text="the camera at the room's frame, the gripper at the platform's, the platform at "
    "the room's",
    mistakes=[
        Mistake(
            "the chain in reverse, T_bc T_db T_ad: the subscripts must cancel, T_ad T_db T_bc",
            lambda A, B, C: np.asarray(C) @ B @ A,
        ),
        Mistake(
            "T_bd used where T_db is needed: the camera's measurement T_db already goes from "
            "{d} to {b}; T_ac = T_ad T_db T_bc",
            lambda A, B, C: np.asarray(A) @ inverse_transform(B) @ C,
        ),
        Mistake(
            "T_da used where T_ad is needed: the chain starts in the room, T_ad T_db T_bc",
            lambda A, B, C: inverse_transform(A) @ B @ C,
        ),
        Mistake(
            "T_ad left out: T_db T_bc is the gripper in the camera's frame, T_dc",
            lambda A, B, C: np.asarray(B) @ C,
        ),
    ],
)


def object_in_hand_frame(T_ac, T_ad, T_de):
    """T_ce (4x4), the object {e} in the gripper's frame {c}, from the scene's T_ac, T_ad and
    T_de (4x4 each)."""

    ### BEGIN SOLUTION
    def inverse(T):
        R, p = T[:3, :3], T[:3, 3]
        T_inv = np.eye(4)
        T_inv[:3, :3] = R.T
        T_inv[:3, 3] = -R.T @ p
        return T_inv

    T_ac, T_ad, T_de = (np.asarray(T, dtype=float) for T in (T_ac, T_ad, T_de))
    T_ae = T_ad @ T_de
    return inverse(T_ac) @ T_ae
    ### END SOLUTION


def _object_reference(T_ac, T_ad, T_de):
    return ml.transform_inverse(T_ac) @ T_ad @ T_de


def _object_random(rng):
    Ts = random_transforms(rng, 30)
    return [Case((Ts[i], Ts[i + 10], Ts[i + 20]), "a random scene") for i in range(10)]


def _object_edge(rng):
    T = random_transforms(rng, 1)[0]
    return [
        Case((T_AD @ T_DE, T_AD, T_DE), "the gripper on the object: T_ce = I"),
        Case((T_AD @ T_DE @ transform(np.eye(3), [0, 0, 10.0]), T_AD, T_DE), "10 cm above it"),
        Case((np.eye(4), np.eye(4), T), "gripper, room and camera frames coincide: T_ce = T_de"),
        Case((T, T, np.eye(4)), "the object at the camera's frame, the gripper there too"),
    ]


def _inv(T) -> np.ndarray:
    return inverse_transform(T)


OBJECT_IN_HAND_FRAME = Exercise(
    solution=object_in_hand_frame,
    kind="scene",
    instructions=r"""
## Exercise: the camera scene, part 3: the object seen from the gripper
"""
    + _CAPTION.replace("{{figure}}", "*(The figure of the scene is above, with part 1.)*")
    + r"""
To grasp the object, the robot needs it in the gripper's frame, $T_{ce}$. Part 2 gave the
gripper in the room, $T_{ac}$; the camera sees the object, $T_{de}$, and hangs at $T_{ad}$.
Write the object in the room two ways, through the gripper and through the camera, and solve
for $T_{ce}$. Check every product by eye: neighbouring subscripts must match.

Write `object_in_hand_frame(T_ac, T_ad, T_de)`: the three are 4×4 transforms (numpy arrays);
return $T_{ce}$. You may call your `transform_inverse`.

{{accepted}}
""",
    reference=_object_reference,
    output=array(4, 4, group="SE3"),
    cases={
        "example": lambda rng: [Case((T_AC, T_AD, T_DE), "the scene, in centimetres")],
        "basic": lambda rng: [
            Case(
                (
                    transform(np.eye(3), [1.0, 0, 0]),
                    transform(np.eye(3), [0, 1.0, 0]),
                    transform(np.eye(3), [3.0, 0, 0]),
                ),
                "pure translations: T_ce is the translation (2, 1, 0)",
            ),
            Case(
                (
                    transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 0, 0]),
                    transform(rotation([1.0, 0, 0], np.pi), [0, 0, 3.0]),
                    transform(np.eye(3), [2.0, 2, 0]),
                ),
                "a turned gripper, a camera looking down",
            ),
        ],
        "random": _object_random,
        "edge": _object_edge,
    },
    edge_text="the gripper on the object and above it, frames that coincide",
    mistakes=[
        Mistake(
            "T_ac^-1 on the wrong side: T_ce = T_ca T_ae = T_ac^-1 T_ad T_de, with T_ca first",
            lambda A, D, E: np.asarray(D) @ E @ _inv(A),
        ),
        Mistake(
            "T_ac used where T_ca = T_ac^-1 is needed: the chain from {c} to {e} starts with T_ca",
            lambda A, D, E: np.asarray(A) @ D @ E,
        ),
        Mistake(
            "T_ad left out: T_de is the object in the camera's frame, not in the room's; "
            "T_ae = T_ad T_de",
            lambda A, D, E: _inv(A) @ E,
        ),
        Mistake(
            "T_ec, the gripper in the object's frame, instead of T_ce: you returned the inverse "
            "of the answer",
            lambda A, D, E: _inv(_inv(A) @ D @ E),
        ),
        Mistake(
            "a 4×4 transpose used as an inverse: only the rotation block inverts by "
            "transposing; T^-1 = [[R^T, -R^T p], [0, 1]]",
            lambda A, D, E: np.asarray(A).T @ D @ E,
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
build on each other: you may call a function you wrote earlier in this notebook. The last three
are one problem on the camera scene of the book's Example 3.19 (Figure 3.18).
""",
    exercises=(
        RP_TO_TRANSFORM,
        TRANSFORM_INVERSE,
        CHANGE_FRAME,
        CLASSIFY_4X4,
        FRAME_FROM_AXES,
        HAND_IN_ROOM,
        OBJECT_IN_HAND_FRAME,
    ),
    setup=SETUP_WITH_TOLERANCE,
)
