"""1.5 Rotation matrices: membership of SO(3), chaining frames, a vector in another frame, and
rotating a frame about a fixed or a body axis."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE
from modernrobotics_lib.plotting.scene_orientation import plot_camera_scene

from ...checking.model import (
    BOOL,
    POINTS_WITH_ROBUST,
    Case,
    Exercise,
    Mistake,
    array,
    choice,
    pick,
)
from ..cases import random_rotations, rotation, table_cases, table_rows, unit
from . import SETUP_WITH_TOLERANCE, Assignment

# -- is a matrix a rotation? --------------------------------------------------------------------


def is_rotation(R):
    """Whether R (3x3) is a rotation matrix, to within TOLERANCE."""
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
    return [
        Case((_skewed_columns(1e-3),), "unit columns 1e-3 short of orthogonal: det 1 - 5e-7"),
        Case((-np.eye(3),), "-I: det -1"),
        Case((np.zeros((3, 3)),), "the zero matrix"),
        Case((np.array([[1.0, 0, 0], [0, 0, 1], [0, 1, 0]]),), "a permutation with det -1"),
        Case((np.array([[0, 0, 1.0], [1, 0, 0], [0, 1, 0]]),), "a cyclic permutation: a rotation"),
    ]


def _is_rotation_robust(rng):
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
        "robust": _is_rotation_robust,
    },
    edge_text="unit columns that are not orthogonal, -I, the zero matrix, permutations",
    points=POINTS_WITH_ROBUST,
    robust_text="rounded and slightly scaled rotations a few times 1e-7 inside and outside "
    "the tolerance (none on it), where only a test of every entry of R^T R - I against "
    "exactly 1e-6 decides right",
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
    """R_ac (3x3), the orientation of {c} in {a}, from R_ab ({b} in {a}) and R_bc ({c} in {b})."""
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
    """p_b (3), the vector p_s (3, written in {s}) written in {b}; R_sb (3x3) is the orientation
    of {b} in {s}."""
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
    """The new orientation (3x3) of {b} in {s} after the rotation R_rot (3x3) about an axis read
    in {b} (in_body_frame True) or in {s} (False); R_sb (3x3) is the one before."""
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

# -- pre- or post-multiplication, from a sentence -----------------------------------------------

#: Each sentence, and on which side its rotation R multiplies R_sb: "pre" (R R_sb, an axis of
#: the fixed frame) or "post" (R_sb R, an axis of the moving frame).
SENTENCES = {
    "a": ("The turntable under a part turns it by θ about the room's vertical axis z_s.", "pre"),
    "b": ("The wrist turns the gripper by θ about the gripper's own approach axis z_b.", "post"),
    "c": ("The frame is turned by θ about the axis (1, 0, 0) written in {s}.", "pre"),
    "d": ("The frame is turned by θ about the axis (1, 0, 0) written in {b}.", "post"),
    "e": ("A drone, tilted by the wind, yaws by θ about its own vertical axis z_b.", "post"),
    "f": (
        "A pan-tilt head, already tilted, pans the camera by θ about the room's vertical.",
        "pre",
    ),
    "g": ("A crane swings its hanging load by θ about its mast, fixed to the ground.", "pre"),
    "h": ("A satellite rolls by θ about its own long axis x_b.", "post"),
}
_TILTED = ("e", "f")


def multiplication_side(sentence):
    """On which side the rotation described by sentence (a letter of the instructions)
    multiplies R_sb: "pre" or "post"."""
    ### BEGIN SOLUTION
    answers = {"a": "pre", "b": "post", "c": "pre", "d": "post"}
    answers |= {"e": "post", "f": "pre", "g": "pre", "h": "post"}
    return answers[sentence]
    ### END SOLUTION


def _side(sentence: str) -> str:
    return SENTENCES[sentence][1]


def _other(side: str) -> str:
    return "post" if side == "pre" else "pre"


MULTIPLICATION_SIDE = Exercise(
    solution=multiplication_side,
    instructions=r"""
## Exercise: pre- or post-multiplication, from a sentence

A frame {b} has the orientation $R_{sb}$ in the fixed frame {s} and is turned by
$R = \text{Rot}(\hat\omega, \theta)$. The new orientation is either $R\,R_{sb}$
(**pre**-multiplication) or $R_{sb}\,R$ (**post**-multiplication). Which one a sentence means
is yours to decide: ask in which frame the axis $\hat\omega$ is read.

| sentence | situation |
|---|---|
"""
    + table_rows(SENTENCES)
    + r"""

Write `multiplication_side(sentence)`: `sentence` is one of the letters above; return `"pre"`
when the new orientation is $R\,R_{sb}$ and `"post"` when it is $R_{sb}\,R$.

{{accepted}}
""",
    reference=_side,
    output=choice("pre", "post"),
    cases={
        "example": lambda rng: table_cases(SENTENCES, "a"),
        "basic": lambda rng: table_cases(SENTENCES, "bcd"),
        "random": lambda rng: table_cases(SENTENCES, rng.choice(list(SENTENCES), size=10)),
        "edge": lambda rng: table_cases(SENTENCES, "efgh"),
    },
    edge_text="tilted bodies turning about a vertical (whose vertical?), a fixed mast, a body's "
    "own long axis",
    compared="It is compared as a string, exactly.",
    mistakes=[
        Mistake(
            "an axis of the moving body taken for a fixed one: an axis of {b} (its own z_b, or "
            "numbers written in {b}) turns with the body",
            lambda k: "pre",
        ),
        Mistake(
            "a fixed axis taken for one of the body: an axis of the room {s} stays put however "
            "the body is turned",
            lambda k: "post",
        ),
        Mistake(
            "the two sides swapped throughout: an axis read in {s} and an axis read in {b} "
            "multiply R_sb from opposite sides, each from the side you gave the other",
            lambda k: _other(_side(k)),
        ),
        Mistake(
            "the word 'vertical' read without asking whose: the room's vertical z_s is a fixed "
            "axis, a tilted body's own vertical z_b is not",
            lambda k: _other(_side(k)) if k in _TILTED else _side(k),
        ),
    ],
    kind="choose",
)

# -- a scene: a camera on a pan-tilt head looks at a gripper (four linked tasks) ------------------

#: The scenes of the figure and of the worked examples, in degrees: pan, tilt and the gripper's
#: yaw. The shared release shows the first; each student of a class gets one of them (all four
#: tasks the same one). Each is general: no angle a multiple of 45° but the book's first, so
#: that a transposed or swapped product shows on every one (tests/test_personal.py).
SCENES = (
    (60, 30, 45),
    (50, 20, 110),
    (-35, 40, 70),
    (120, 25, -40),
    (-70, 35, 150),
    (25, 50, -120),
    (140, 15, 30),
    (-110, 30, -60),
)


def _scene_case(rng, args_of, note: str = "") -> list[Case]:
    """The worked example of one task of the scene drawn by ``rng`` (None: the shared
    release's): ``args_of(pan, tilt, yaw)``, angles in radians, gives its inputs."""
    degrees = pick(rng, SCENES)
    pan, tilt, yaw = degrees
    text = f"the scene of the figure: pan {pan}°, tilt {tilt}°, the gripper's yaw {yaw}°"
    return [Case(args_of(*np.radians(degrees)), note + text)]


def _rz(a):
    return rotation([0, 0, 1.0], a)


def _rx(a):
    return rotation([1.0, 0, 0], a)


#: The camera at pan = tilt = 0, written out here (the plotting module draws its own copy).
_CAMERA_REST = np.array([[0.0, 0, 1], [-1, 0, 0], [0, -1, 0]])
_DOWN = np.diag([1.0, -1, -1])


def camera_orientation(pan, tilt):
    """R_sc (3x3), the orientation of the camera in the room, for the pan and tilt angles in
    radians."""

    ### BEGIN SOLUTION
    def rot_z(a):
        return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])

    def rot_x(a):
        return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])

    rest = np.array([[0.0, 0, 1], [-1, 0, 0], [0, -1, 0]])  # columns: x_c, y_c, z_c in {s}
    return rot_z(pan) @ rest @ rot_x(-tilt)
    ### END SOLUTION


def _camera(pan, tilt):
    return _rz(pan) @ _CAMERA_REST @ _rx(-tilt)


def _angles_cases(rng, n, low, high, note):
    return [
        Case((float(a), float(b)), note)
        for a, b in zip(rng.uniform(-np.pi, np.pi, n), rng.uniform(low, high, n))
    ]


CAMERA_ORIENTATION = Exercise(
    solution=camera_orientation,
    instructions=r"""
## Exercise: a camera on a pan-tilt head (the scene, part 1 of 4)

{{figure}}

*The scene.* The room's frame {s} has $z_s$ pointing up. A camera {c} sits on a pan-tilt head.
At pan = tilt = 0 its optical axis $z_c$ points along $x_s$, the $x_c$ axis of its image along
$-y_s$, and the $y_c$ axis of its image down. The head first turns the camera by the pan angle
about the room's vertical $z_s$ (counter-clockwise seen from above); then it tilts the camera
about the camera's own $x_c$ axis so that the optical axis dips by the tilt angle toward the
floor. A gripper {b} hangs above the table (parts 2 to 4). Your worked examples
(parts 1 to 4) are {{example}}.

Write `camera_orientation(pan, tilt)`: both angles in radians; return $R_{sc}$, the
orientation of the camera in the room. Work out the orientation at rest from the sentences
above (its columns), and for each of the two turns about which axis, in which frame, it is
made, and on which side it multiplies; check the sign of the tilt on the figure.

{{accepted}}
""",
    reference=_camera,
    output=array(3, 3, group="SO3"),
    cases={
        "example": lambda rng: _scene_case(rng, lambda pan, tilt, yaw: (pan, tilt)),
        "basic": lambda rng: [
            Case((0.0, 0.0), "at rest: looking along x_s"),
            Case((np.pi / 2, 0.0), "panned 90°: looking along y_s"),
            Case((0.0, np.pi / 4), "tilted 45° down, looking along x_s"),
        ],
        "random": lambda rng: _angles_cases(rng, 10, 0.0, np.pi / 2, "random pan and tilt"),
        "edge": lambda rng: [
            Case((0.0, np.pi / 2), "tilted 90°: looking straight down"),
            Case((np.pi / 3, np.pi / 2), "looking straight down, panned 60°"),
            Case((np.pi, 0.0), "panned 180°: looking along -x_s"),
            Case((-np.pi / 2, np.pi / 6), "a negative pan"),
        ],
    },
    edge_text="looking straight down (panned or not), a pan of 180°, a negative pan",
    mistakes=[
        Mistake(
            "the angles converted from degrees: pan and tilt are given in radians (the figure "
            "labels them in degrees for reading)",
            lambda pan, tilt: camera_orientation(np.radians(pan), np.radians(tilt)),
        ),
        Mistake(
            "the tilt's sign flipped: a turn by +tilt about x_c lifts the optical axis toward "
            "the ceiling (z_c toward -y_c, which points up); dipping it is Rot(x_c, -tilt)",
            lambda pan, tilt: _rz(pan) @ _CAMERA_REST @ _rx(tilt),
        ),
        Mistake(
            "the tilt made about the room's x_s (multiplied on the left): the head tilts about "
            "the camera's own x_c, an axis of {c}, so it multiplies on the right",
            lambda pan, tilt: _rx(-tilt) @ _rz(pan) @ _CAMERA_REST,
        ),
        Mistake(
            "the pan made about the camera's own z-axis (multiplied on the right): the pan "
            "turns about the room's vertical z_s, a fixed axis, so it multiplies on the left",
            lambda pan, tilt: _CAMERA_REST @ _rz(pan) @ _rx(-tilt),
        ),
        Mistake(
            "the camera's axes at rest written as rows: the columns of R_sc are x_c, y_c, z_c "
            "written in {s}",
            lambda pan, tilt: _rz(pan) @ _CAMERA_REST.T @ _rx(-tilt),
        ),
        Mistake(
            "the camera's orientation at rest left out: at pan = tilt = 0, R_sc is not I (z_c "
            "points along x_s)",
            lambda pan, tilt: _rz(pan) @ _rx(-tilt),
        ),
    ],
    kind="scene",
    figure=lambda rng: plot_camera_scene(*np.radians(pick(rng, SCENES))),
)


def gripper_orientation(yaw):
    """R_sb (3x3), the orientation of the gripper in the room, for the yaw in radians."""
    ### BEGIN SOLUTION
    x_b = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    z_b = np.array([0.0, 0.0, -1.0])
    y_b = np.cross(z_b, x_b)
    return np.column_stack([x_b, y_b, z_b])
    ### END SOLUTION


def _gripper(yaw):
    return _rz(yaw) @ _DOWN


GRIPPER_ORIENTATION = Exercise(
    solution=gripper_orientation,
    instructions=r"""
## Exercise: the gripper of the scene (part 2 of 4)

In the scene of part 1, the gripper {b} hangs above the table with its approach axis $z_b$
pointing straight down. Its $x_b$ axis is horizontal, turned by the yaw angle from $x_s$
(counter-clockwise seen from above), and {b} is a right-handed frame.

Write `gripper_orientation(yaw)`: `yaw` in radians; return $R_{sb}$. (Its columns are the axes
of {b} written in {s}: two are given, the third follows from right-handedness.)

{{accepted}}
""",
    reference=_gripper,
    output=array(3, 3, group="SO3"),
    cases={
        "example": lambda rng: _scene_case(rng, lambda pan, tilt, yaw: (yaw,)),
        "basic": lambda rng: [
            Case((0.0,), "yaw 0: x_b along x_s"),
            Case((np.pi / 2,), "yaw 90°: x_b along y_s"),
            Case((-np.pi / 6,), "yaw -30°"),
        ],
        "random": lambda rng: [Case((float(a),), "random yaw") for a in rng.uniform(-3, 3, 10)],
        "edge": lambda rng: [
            Case((np.pi,), "yaw 180°: x_b along -x_s"),
            Case((-np.pi / 2,), "yaw -90°"),
            Case((2 * np.pi,), "a full turn: the same as yaw 0"),
        ],
    },
    edge_text="a yaw of 180°, -90° and a full turn",
    mistakes=[
        Mistake(
            "y_b = x_b × z_b: that frame is left-handed (det -1); a right-handed frame has "
            "z_b = x_b × y_b, so y_b = z_b × x_b",
            lambda yaw: _rz(yaw) @ np.diag([1.0, 1, -1]),
        ),
        Mistake(
            "the approach axis z_b taken to point up: it points straight down, z_b = -z_s",
            lambda yaw: _rz(yaw),
        ),
        Mistake(
            "the yaw turned clockwise: counter-clockwise seen from above is a positive turn "
            "about z_s",
            lambda yaw: _rz(-yaw) @ _DOWN,
        ),
    ],
    kind="scene",
)


def gripper_in_camera(R_sc, R_sb):
    """R_cb (3x3), the gripper's orientation in the camera's frame, from R_sc (the camera in the
    room) and R_sb (the gripper in the room), both 3x3."""
    ### BEGIN SOLUTION
    return np.asarray(R_sc, dtype=float).T @ np.asarray(R_sb, dtype=float)
    ### END SOLUTION


def _pairs(rng, n):
    Rs = random_rotations(rng, 2 * n)
    return [Case((Rs[i], Rs[n + i]), "random orientations") for i in range(n)]


GRIPPER_IN_CAMERA = Exercise(
    solution=gripper_in_camera,
    instructions=r"""
## Exercise: what the camera sees (part 3 of 4)

A pose estimator running on the camera's images reports the gripper's orientation in the
camera's own frame. Before trusting it, you want to know what it should report.

Write `gripper_in_camera(R_sc, R_sb)`: `R_sc` (the camera in the room, part 1) and `R_sb` (the
gripper in the room, part 2) are 3×3 rotation matrices; return the gripper's orientation in
the camera's frame. (Name it by its subscripts and let them cancel. You may test it on
`camera_orientation(...)` and `gripper_orientation(...)` of the scene.)

{{accepted}}
""",
    reference=lambda R_sc, R_sb: np.asarray(R_sc).T @ np.asarray(R_sb),
    output=array(3, 3, group="SO3"),
    cases={
        "example": lambda rng: _scene_case(
            rng, lambda pan, tilt, yaw: (_camera(pan, tilt), _gripper(yaw))
        ),
        "basic": lambda rng: [
            Case((_camera(0.0, 0.0), _gripper(0.0)), "camera at rest, yaw 0"),
            Case((_camera(np.pi / 2, np.pi / 4), _gripper(np.pi / 3)), "another scene"),
        ],
        "random": lambda rng: _pairs(rng, 10),
        "edge": lambda rng: [
            Case((_gripper(0.5), _gripper(0.5)), "the camera aligned with the gripper"),
            Case((np.eye(3), _gripper(0.5)), "R_sc = I: {c} aligned with the room"),
            Case((_camera(0.3, 0.2), np.eye(3)), "R_sb = I: the gripper aligned with the room"),
        ],
    },
    edge_text="the camera aligned with the gripper, either frame aligned with the room",
    mistakes=[
        Mistake(
            "R_bc, the transpose of what is asked: the camera in the gripper's frame; the "
            "gripper in the camera's frame is R_cb = R_cs R_sb = R_sc^T R_sb",
            lambda A, B: np.asarray(B).T @ np.asarray(A),
        ),
        Mistake(
            "R_sc R_sb: the subscripts do not cancel (s c s b); R_cs = R_sc^T comes first",
            lambda A, B: np.asarray(A) @ np.asarray(B),
        ),
        Mistake(
            "R_sb R_sc^T: the product in the wrong order; R_cb = R_cs R_sb",
            lambda A, B: np.asarray(B) @ np.asarray(A).T,
        ),
    ],
    kind="scene",
)


def direction_in_camera(R_cb, d_b):
    """The direction d_b (3), fixed to the gripper and written in {b}, written in the camera's
    frame {c}; R_cb (3x3) is the gripper's orientation in {c}."""
    ### BEGIN SOLUTION
    return np.asarray(R_cb, dtype=float) @ np.asarray(d_b, dtype=float)
    ### END SOLUTION


DIRECTION_IN_CAMERA = Exercise(
    solution=direction_in_camera,
    instructions=r"""
## Exercise: the gripper's approach, as the camera sees it (part 4 of 4)

To check the pose estimator, draw the gripper's approach direction into the image: you need it
in the camera's coordinates.

Write `direction_in_camera(R_cb, d_b)`: `R_cb` (part 3) is a 3×3 rotation matrix and `d_b`
(shape (3,)) a direction fixed to the gripper, written in {b} (its approach axis is
$(0, 0, 1)$); return the same direction written in {c}.

{{accepted}}
""",
    reference=lambda R_cb, d_b: np.asarray(R_cb) @ np.asarray(d_b),
    output=array(3),
    cases={
        "example": lambda rng: _scene_case(
            rng,
            lambda pan, tilt, yaw: (_camera(pan, tilt).T @ _gripper(yaw), np.array([0, 0, 1.0])),
            "the approach axis; ",
        ),
        "basic": lambda rng: [
            Case((_camera(0.0, 0.0).T @ _gripper(0.0), np.array([1.0, 0, 0])), "x_b, at rest"),
            Case((rotation(unit([1, 2, 2]), 1.0), np.array([0.0, 1, 0])), "y_b, general"),
        ],
        "random": lambda rng: [
            Case((R, rng.uniform(-1, 1, 3)), "random orientation and direction")
            for R in random_rotations(rng, 10)
        ],
        "edge": lambda rng: [
            Case((np.eye(3), np.array([0, 0, 1.0])), "R_cb = I"),
            Case((rotation(unit([1, -1, 0]), np.pi), np.array([0, 0, 1.0])), "a half turn"),
            Case((rotation(unit([0, 1, 1]), 1.0), unit([0, 1, 1])), "along the rotation axis"),
        ],
    },
    edge_text="R_cb = I, a half turn, a direction along the rotation axis",
    mistakes=[
        Mistake(
            "R_cb^T d_b = R_bc d_b: the subscripts do not cancel; the same direction in {c} "
            "is d_c = R_cb d_b",
            lambda R, d: np.asarray(R).T @ np.asarray(d),
        ),
        Mistake(
            "d_b returned unchanged: a direction fixed to the gripper has other coordinates in "
            "the camera's frame, d_c = R_cb d_b",
            lambda R, d: np.asarray(d, dtype=float),
        ),
    ],
    kind="scene",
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
    exercises=(
        IS_ROTATION,
        CHAIN_ROTATIONS,
        VECTOR_IN_BODY_FRAME,
        ROTATE_FRAME,
        MULTIPLICATION_SIDE,
        CAMERA_ORIENTATION,
        GRIPPER_ORIENTATION,
        GRIPPER_IN_CAMERA,
        DIRECTION_IN_CAMERA,
    ),
    setup=SETUP_WITH_TOLERANCE,
)
