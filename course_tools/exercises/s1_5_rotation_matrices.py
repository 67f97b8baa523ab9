"""1.5 Rotation matrices: membership of SO(3), chaining frames, a vector in another frame, and
rotating a frame about a fixed or a body axis."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ..grading.cases import random_rotations, rotation, unit
from ..grading.model import BOOL, Case, Exercise, Mistake, array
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


def _skewed_columns(eps):
    """Unit columns, x and y at 90° - eps: det = cos eps, but R^T R has sin eps off-diagonal."""
    return np.array([[1.0, np.sin(eps), 0], [0, np.cos(eps), 0], [0, 0, 1]])


def _is_rotation_edge(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((np.round(R, 12),), "a rotation rounded to 12 decimals: within the tolerance"),
        Case((R + 1e-9,), "a rotation off by 1e-9: within the tolerance"),
        Case(
            ((1 + 4e-7) * R,),
            "R scaled by 1 + 4e-7: every diagonal entry of R^T R - I is 8e-7, within 1e-6",
        ),
        Case(((1 + 6e-7) * R,), "R scaled by 1 + 6e-7: R^T R - I reaches 1.2e-6, just outside"),
        Case(((1 + 5e-6) * R,), "R scaled by 1 + 5e-6: R^T R - I reaches 1e-5, outside"),
        Case((_skewed_columns(1e-3),), "unit columns 1e-3 short of orthogonal: det 1 - 5e-7"),
        Case((-np.eye(3),), "-I: det -1"),
        Case((np.zeros((3, 3)),), "the zero matrix"),
        Case((np.array([[1.0, 0, 0], [0, 0, 1], [0, 1, 0]]),), "a permutation with det -1"),
        Case((np.array([[0, 0, 1.0], [1, 0, 0], [0, 1, 0]]),), "a cyclic permutation: a rotation"),
    ]


def _gram_error(R) -> float:
    R = np.asarray(R, dtype=float)
    return float(np.abs(R.T @ R - np.eye(3)).max())


def _det(R) -> float:
    return float(np.linalg.det(np.asarray(R, dtype=float)))


IS_ROTATION = Exercise(
    solution=is_rotation,
    instructions=r"""
## Exercise: is a matrix a rotation?

$SO(3)$ is the set of real 3×3 matrices with

$$R^{\mathsf T} R = I \qquad\text{and}\qquad \det R = 1 .$$

Both conditions are needed: a reflection such as $\operatorname{diag}(1, 1, -1)$ is orthogonal
with $\det R = -1$, and a shear can have $\det R = 1$ without being orthogonal. Computed
rotations are rounded, so test $R^{\mathsf T}R = I$ with a tolerance: **every entry** of
$R^{\mathsf T}R - I$ at most {{tolerance}} in absolute value (the largest entry, not a norm of
the whole matrix, and not `np.allclose` with its default tolerances, which are relative and
looser). For a matrix that passes this test $\det R$ is within a few times {{tolerance}} of
$\pm 1$, so $\det R > 0$ decides the sign.

Write `is_rotation(R)`: `R` is a 3×3 numpy array of floats; return whether it is a rotation.

{{accepted}}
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
    edge_text="rounded and slightly scaled rotations just inside and just outside the "
    "tolerance, unit columns that are not orthogonal, -I, the zero matrix, permutations",
    tolerance=TOLERANCE,
    mistakes=[
        Mistake(
            "det R not checked: a reflection is orthogonal with det R = -1, not a rotation",
            lambda R: _gram_error(R) <= TOLERANCE,
        ),
        Mistake(
            "R^T R = I not checked: det R = 1 alone accepts shears and matrices whose unit "
            "columns are not orthogonal",
            lambda R: abs(_det(R) - 1) <= TOLERANCE,
        ),
        Mistake(
            "only the lengths of the columns and det R checked: unit columns need not be "
            "orthogonal; test every entry of R^T R - I",
            lambda R: bool(
                np.abs(np.linalg.norm(R, axis=0) - 1).max() <= TOLERANCE
                and abs(_det(R) - 1) <= TOLERANCE
            ),
        ),
        Mistake(
            "an exact comparison: rounding leaves errors of 1e-16 to 1e-9; compare with the "
            "tolerance 1e-6 (abs(R.T @ R - I).max() <= TOLERANCE)",
            lambda R: bool(np.array_equal(R.T @ R, np.eye(3)) and _det(R) > 0),
        ),
        Mistake(
            "a norm of the whole matrix R^T R - I compared with 1e-6: the tolerance applies to "
            "every entry, abs(R.T @ R - I).max() <= TOLERANCE",
            lambda R: bool(np.linalg.norm(R.T @ R - np.eye(3)) <= TOLERANCE and _det(R) > 0),
        ),
        Mistake(
            "a looser tolerance than 1e-6 (np.allclose's default rtol=1e-05 is one): every "
            "entry of R^T R - I must be at most TOLERANCE = 1e-6",
            lambda R: bool(np.allclose(R.T @ R, np.eye(3)) and _det(R) > 0),
        ),
        Mistake(
            "a stricter tolerance than 1e-6: every entry of R^T R - I up to TOLERANCE = 1e-6 "
            "is allowed",
            lambda R: bool(_gram_error(R) <= 1e-7 and _det(R) > 0),
        ),
    ],
)

# -- a chain of three frames --------------------------------------------------------------------


def chain_rotations(R_ab, R_bc):
    """The orientation R_ac of frame {c} in frame {a}: R_ab R_bc."""
    ### BEGIN SOLUTION
    return np.asarray(R_ab, dtype=float) @ np.asarray(R_bc, dtype=float)
    ### END SOLUTION


def _chain_random(rng):
    Rs = random_rotations(rng, 24)
    return [Case((Rs[i], Rs[i + 12]), "random orientations") for i in range(12)]


def _chain_edge(rng):
    R = random_rotations(rng, 1)[0]
    return [
        Case((np.eye(3), R), "R_ab = I: {a} and {b} coincide"),
        Case((R, np.eye(3)), "R_bc = I: {b} and {c} coincide"),
        Case((R, R.T), "R_bc = R_ab^T: {c} is {a} again"),
        Case((rotation([0, 0, 1.0], np.pi), rotation([1.0, 0, 0], np.pi / 2)), "a half turn"),
    ]


CHAIN_ROTATIONS = Exercise(
    solution=chain_rotations,
    instructions=r"""
## Exercise: a chain of three frames

$R_{ab}$ is the orientation of frame {b} in frame {a}: its columns are the axes of {b} written
in {a}. Subscripts cancel when the inner ones match, so the orientation of a third frame {c}
in {a}, knowing it in {b}, is

$$R_{ac} = R_{ab}\,R_{bc}.$$

Write `chain_rotations(R_ab, R_bc)`: both are 3×3 rotation matrices (numpy arrays); return
$R_{ac}$. Check your line by eye: the subscripts must cancel ($R_{ab}R_{bc}$, not
$R_{bc}R_{ab}$).

{{accepted}}
""",
    reference=lambda R_ab, R_bc: np.asarray(R_ab) @ np.asarray(R_bc),
    output=array(3, 3, group="SO3"),
    cases={
        "example": lambda rng: [
            Case(
                (rotation([0, 0, 1.0], np.pi / 2), rotation([1.0, 0, 0], np.pi / 2)),
                "{b} is {a} turned 90° about z, {c} is {b} turned 90° about x",
            )
        ],
        "basic": lambda rng: [
            Case((rotation([0, 0, 1.0], 0.3), rotation([0, 0, 1.0], 0.5)), "two turns about z"),
            Case((rotation([0, 1.0, 0], np.pi / 2), rotation([0, 0, 1.0], np.pi / 2)), "y then z"),
            Case((rotation(unit([1, 2, 2]), 1.0), rotation(unit([-1, 0, 1]), -2.0)), "general"),
        ],
        "random": _chain_random,
        "edge": _chain_edge,
    },
    edge_text="identities, a chain back to the first frame, half turns",
    mistakes=[
        Mistake(
            "the product in the wrong order, R_bc R_ab: the inner subscripts must cancel, "
            "R_ac = R_ab R_bc",
            lambda A, B: np.asarray(B) @ np.asarray(A),
        ),
        Mistake(
            "R_ab transposed: R_ab^T = R_ba, the orientation of {a} in {b}",
            lambda A, B: np.asarray(A).T @ np.asarray(B),
        ),
        Mistake(
            "R_bc transposed: R_bc^T = R_cb, the orientation of {b} in {c}",
            lambda A, B: np.asarray(A) @ np.asarray(B).T,
        ),
        Mistake(
            "an element-wise product (R_ab * R_bc): use the matrix product R_ab @ R_bc",
            lambda A, B: np.asarray(A) * np.asarray(B),
        ),
    ],
)

# -- a vector in the body frame -----------------------------------------------------------------


def vector_in_body_frame(R_sb, p_s):
    """The coordinates p_b = R_sb^T p_s in {b} of a vector given in {s}."""
    ### BEGIN SOLUTION
    return np.asarray(R_sb, dtype=float).T @ np.asarray(p_s, dtype=float)
    ### END SOLUTION


def _vector_random(rng):
    return [
        Case((R, rng.uniform(-3, 3, size=3)), "random orientation and vector")
        for R in random_rotations(rng, 12)
    ]


VECTOR_IN_BODY_FRAME = Exercise(
    solution=vector_in_body_frame,
    instructions=r"""
## Exercise: the same vector in another frame

A rotation matrix has two uses that look alike and must not be confused:

- **changing the frame** of a vector: $p_s = R_{sb}\,p_b$ gives, from the coordinates of a
  vector in {b}, the coordinates of **the same vector** in {s};
- **rotating** a vector: $p' = R\,p$ is a **different vector**, $p$ turned by $R$, both
  written in the same frame.

Write `vector_in_body_frame(R_sb, p_s)`: `R_sb` (a 3×3 rotation matrix) is the orientation of
{b} in {s}, `p_s` (shape (3,)) a vector written in {s}; return the same vector written in {b},
$p_b$. (Use the subscripts: which matrix has the subscripts $bs$, and how do you get it from
$R_{sb}$?)

{{accepted}}
""",
    reference=lambda R_sb, p_s: ml.rotation_inverse(R_sb) @ p_s,
    output=array(3),
    cases={
        "example": lambda rng: [
            Case(
                (rotation([0, 0, 1.0], np.pi / 2), np.array([1.0, 0, 0])),
                "{b} is {s} turned 90° about z; p is the x-axis of {s}",
            )
        ],
        "basic": lambda rng: [
            Case((np.eye(3), np.array([1.0, 2, 3])), "the frames coincide"),
            Case((rotation([1.0, 0, 0], np.pi / 2), np.array([0, 1.0, 0])), "90° about x"),
            Case((rotation(unit([1, 1, 1]), 2 * np.pi / 3), np.array([1.0, 2, 3])), "120°"),
        ],
        "random": _vector_random,
        "edge": lambda rng: [
            Case((random_rotations(rng, 1)[0], np.zeros(3)), "the zero vector"),
            Case((rotation(unit([1, -1, 0]), np.pi), np.array([1.0, 1, 0])), "a half turn"),
            Case(
                (rotation(unit([0, 1, 1]), 1.0), unit([0, 1, 1])),
                "a vector along the rotation axis: the same numbers in both frames",
            ),
        ],
    },
    edge_text="the zero vector, half turns, a vector along the rotation axis",
    mistakes=[
        Mistake(
            "R_sb p_s: that rotates the vector (or takes p_s for p_b); the same vector in "
            "{b} is p_b = R_bs p_s = R_sb^T p_s",
            lambda R, p: np.asarray(R) @ np.asarray(p),
        ),
    ],
)

# -- rotating a frame about a fixed or a body axis ----------------------------------------------


def rotate_frame(R_sb, R_rot, in_body_frame):
    """The new orientation of {b} after the rotation R_rot about an axis of {s} or of {b}."""
    ### BEGIN SOLUTION
    R_sb = np.asarray(R_sb, dtype=float)
    R_rot = np.asarray(R_rot, dtype=float)
    return R_sb @ R_rot if in_body_frame else R_rot @ R_sb
    ### END SOLUTION


def _rotate_frame_reference(R_sb, R_rot, in_body_frame):
    return R_sb @ R_rot if in_body_frame else R_rot @ R_sb


def _rotate_random(rng):
    Rs = random_rotations(rng, 24)
    return [
        Case((Rs[i], Rs[i + 12], bool(i % 2)), "random, " + ("body" if i % 2 else "fixed"))
        for i in range(12)
    ]


def _rotate_basic(rng):
    R_sb = rotation([0, 0, 1.0], np.pi / 2)
    Rx = rotation([1.0, 0, 0], np.pi / 2)
    return [
        Case((R_sb, Rx, False), "90° about the fixed x_s"),
        Case((R_sb, Rx, True), "90° about the body x_b"),
        Case((rotation(unit([1, 2, 2]), 1.0), rotation(unit([0, 1, -1]), 0.5), False), "fixed"),
        Case((rotation(unit([1, 2, 2]), 1.0), rotation(unit([0, 1, -1]), 0.5), True), "body"),
    ]


def _rotate_edge(rng):
    R = random_rotations(rng, 1)[0]
    Rz = rotation([0, 0, 1.0], 0.7)
    return [
        Case((np.eye(3), Rz, True), "R_sb = I: both readings agree"),
        Case((np.eye(3), Rz, False), "R_sb = I, fixed frame"),
        Case((R, np.eye(3), True), "no rotation"),
        Case((Rz, rotation([0, 0, 1.0], -1.2), False), "about the common z axis"),
        Case((R, rotation(unit([1, -1, 1]), np.pi), True), "a half turn about a body axis"),
        Case((R, rotation(unit([1, -1, 1]), np.pi), False), "a half turn about a fixed axis"),
    ]


ROTATE_FRAME = Exercise(
    solution=rotate_frame,
    instructions=r"""
## Exercise: rotating a frame about a fixed or a body axis

A frame {b} has the orientation $R_{sb}$ in the fixed frame {s}. It is rotated by
$R = \text{Rot}(\hat\omega, \theta)$. Where the product goes depends on the frame in which the
axis $\hat\omega$ is read:

- the axis is fixed, written in {s} ($\hat\omega_s = \hat\omega$): **pre-multiply**,
  $R_{sb'} = R\,R_{sb}$;
- the axis is one of the body, written in {b} ($\hat\omega_b = \hat\omega$):
  **post-multiply**, $R_{sb''} = R_{sb}\,R$.

Write `rotate_frame(R_sb, R_rot, in_body_frame)`: `R_sb` and `R_rot` are 3×3 rotation
matrices (numpy arrays); `in_body_frame` is `True` when the axis of `R_rot` is read in {b} and
`False` when it is read in {s}; return the new orientation of the frame in {s}.

{{accepted}}
""",
    reference=_rotate_frame_reference,
    output=array(3, 3, group="SO3"),
    cases={
        "example": lambda rng: [
            Case(
                (rotation([0, 0, 1.0], np.pi / 2), rotation([1.0, 0, 0], np.pi / 2), False),
                "R_sb = Rot(z, 90°), then 90° about the fixed x_s axis",
            )
        ],
        "basic": _rotate_basic,
        "random": _rotate_random,
        "edge": _rotate_edge,
    },
    edge_text="R_sb = I (both readings agree), no rotation, rotations about a common axis, "
    "half turns about fixed and body axes",
    mistakes=[
        Mistake(
            "pre- and post-multiplying swapped: an axis read in the fixed frame {s} "
            "pre-multiplies (R R_sb), an axis read in the body frame {b} post-multiplies "
            "(R_sb R)",
            lambda A, B, body: _rotate_frame_reference(A, B, not body),
        ),
        Mistake(
            "always pre-multiplied (R R_sb): that reads the axis in {s}; for a body-frame "
            "axis post-multiply, R_sb R",
            lambda A, B, body: np.asarray(B) @ np.asarray(A),
        ),
        Mistake(
            "always post-multiplied (R_sb R): that reads the axis in {b}; for a fixed-frame "
            "axis pre-multiply, R R_sb",
            lambda A, B, body: np.asarray(A) @ np.asarray(B),
        ),
        Mistake(
            "R_rot transposed (the rotation by -θ)",
            lambda A, B, body: _rotate_frame_reference(A, np.asarray(B).T, body),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.5-rotation-matrices",
    notebook="rotation_matrices",
    intro=r"""
# 1.5 Rotation matrices

A rotation matrix represents an orientation, changes the frame of a vector
($R_{ab}\,p_b = p_a$) and rotates vectors and frames. Its inverse is its transpose. The tasks
build on each other: you may call a function you wrote earlier in this notebook.
""",
    exercises=(IS_ROTATION, CHAIN_ROTATIONS, VECTOR_IN_BODY_FRAME, ROTATE_FRAME),
    setup=SETUP_WITH_TOLERANCE,
)
