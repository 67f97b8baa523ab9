"""1.6 Angular velocity: skew-symmetric matrices and back, and the spatial and body angular
velocities from R and its derivative."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib.plotting.scene_orientation import plot_wheel_scene

from ...checking.model import Case, Exercise, Mistake, array, choice, pick
from ..cases import (
    one_of,
    one_of_each,
    random_rotations,
    rotation,
    skew_matrix,
    table_cases,
    table_rows,
    unit,
    vee,
)
from . import Assignment

# -- the skew-symmetric matrix of a vector ------------------------------------------------------


def skew(omega):
    """[omega] (3x3), the skew-symmetric matrix of the vector omega (3)."""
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
        "example": one_of(
            Case((np.array([1.0, 2, 3]),), "ω = (1, 2, 3)"),
            Case((np.array([-2.0, 0.5, 4]),), "ω = (-2, 0.5, 4)"),
            Case((np.array([3.0, -1, 2]),), "ω = (3, -1, 2)"),
            Case((np.array([0.5, 4, -3]),), "ω = (0.5, 4, -3)"),
            Case((np.array([-1.0, -2, 5]),), "ω = (-1, -2, 5)"),
        ),
        "basic": one_of_each(
            *(
                tuple(Case((np.array(w, dtype=float),), f"ω = {tuple(w)}") for w in slot)
                for slot in (
                    ([1, 0, 0], [-2, 0, 0]),
                    ([0, 1, 0], [0, 3, 0]),
                    ([0, 0, 1], [0, 0, -1.5]),
                    ([-0.5, 4, 2.5], [2.5, -3, 0.5]),
                )
            )
        ),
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
    """omega (3), the vector of the 3x3 skew-symmetric matrix omega_mat."""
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
        "example": one_of(
            Case((skew_matrix([1.0, 2, 3]),), "[ω] for ω = (1, 2, 3)"),
            Case((skew_matrix([-2.0, 0.5, 4]),), "[ω] for ω = (-2, 0.5, 4)"),
            Case((skew_matrix([3.0, -1, 2]),), "[ω] for ω = (3, -1, 2)"),
            Case((skew_matrix([0.5, 4, -3]),), "[ω] for ω = (0.5, 4, -3)"),
            Case((skew_matrix([-1.0, -2, 5]),), "[ω] for ω = (-1, -2, 5)"),
        ),
        "basic": one_of_each(
            *(
                tuple(Case((skew_matrix(w),), f"[ω] for ω = {tuple(w)}") for w in slot)
                for slot in (
                    ([1.0, 0, 0], [-2.0, 0, 0]),
                    ([0, 1.0, 0], [0, 3.0, 0]),
                    ([0, 0, 1.0], [0, 0, -1.5]),
                    ([-0.5, 4, 2.5], [2.5, -3, 0.5]),
                )
            )
        ),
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
    """omega_s (3), the angular velocity in {s} of the rotation R (3x3) whose time derivative is
    R_dot (3x3)."""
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
## Exercise: the spatial angular velocity, derived (the wheel, part 3 of 4)

A body frame {b} turns: its orientation $R(t) = R_{sb}(t) = [\,r_1\ r_2\ r_3\,]$ is a rotation
at every instant, its columns the body's unit axes written in {s}. Its angular velocity
$\omega_s$, written in {s}, is defined by how those axes move: the tip of each one has the
velocity $\dot r_i = \omega_s \times r_i$.

Derive a formula for $\omega_s$ from $R$ and $\dot R$ alone:

1. differentiate $R R^{\mathsf T} = I$ and show that $W = \dot R R^{\mathsf T}$ is
   skew-symmetric, $W^{\mathsf T} = -W$;
2. use the definition to say which vector $W$ is the matrix of (`skew` and `unskew` above
   turn a vector into its matrix and back).

Write `spatial_angular_velocity(R, R_dot)`: `R` (a rotation) and `R_dot` (its time
derivative) are 3×3 numpy arrays; return $\omega_s$. For the wheel, `R` comes from part 1 and
`R_dot` from part 2.

{{accepted}}
""",
    reference=ml.spatial_angular_velocity,
    output=array(3),
    cases={
        "example": lambda rng: _wheel_case(
            rng, lambda psi, phi, a, b: (_wheel(psi, phi), _wheel_rate(_wheel(psi, phi), a, b))
        ),
        "basic": _omega_basic,
        "random": _omega_random,
        "edge": _omega_edge,
    },
    edge_text="a frame at rest, R = I, fast spins, half turns",
    kind="derive",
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

# -- the wheel of the scene, and its body angular velocity --------------------------------------

#: The wheels of the figure and of the worked examples: heading and roll in degrees, their rates
#: in rad/s. The shared release shows the first; each student of a class gets one of them (all
#: four tasks the same one). No angle is a multiple of 90°, so that the order of the product,
#: the axis and the signs show on every one (tests/test_personal.py).
WHEELS = (
    (30, 60, 0.5, 4.0),
    (45, 120, 0.8, -3.0),
    (-60, 35, -0.6, 5.0),
    (150, -50, 1.2, 2.5),
    (-120, 75, 0.4, -6.0),
    (20, -130, -1.0, 3.5),
)


def _wheel_case(rng, args_of) -> list[Case]:
    """The worked example of one task of the wheel drawn by ``rng`` (None: the shared
    release's): ``args_of(psi, phi, psi_dot, phi_dot)``, angles in radians, gives its inputs."""
    psi, phi, psi_dot, phi_dot = pick(rng, WHEELS)
    note = (
        f"the wheel of the figure: ψ = {psi}°, φ = {phi}°, ψ̇ = {psi_dot:g}, φ̇ = {phi_dot:g} rad/s"
    )
    return [Case(args_of(np.radians(psi), np.radians(phi), psi_dot, phi_dot), note)]


def _wheel_figure(rng):
    psi, phi, psi_dot, phi_dot = pick(rng, WHEELS)
    return plot_wheel_scene(np.radians(psi), np.radians(phi), psi_dot, phi_dot)


_Z, _Y = np.array([0, 0, 1.0]), np.array([0, 1.0, 0])


def _wheel(psi, phi):
    return rotation(_Z, psi) @ rotation(_Y, phi)


def _wheel_rate(R, psi_dot, phi_dot):
    R = np.asarray(R, dtype=float)
    return psi_dot * skew_matrix(_Z) @ R + phi_dot * R @ skew_matrix(_Y)


def wheel_orientation(psi, phi):
    """R_sb (3x3), the orientation of the wheel for the heading psi and the rolling angle phi, in
    radians."""
    ### BEGIN SOLUTION
    c, s = np.cos(psi), np.sin(psi)
    heading = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    c, s = np.cos(phi), np.sin(phi)
    roll = np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])
    return heading @ roll
    ### END SOLUTION


def _angles(rng, n):
    return [
        Case((float(a), float(b)), "random heading and roll")
        for a, b in zip(rng.uniform(-np.pi, np.pi, n), rng.uniform(-np.pi, np.pi, n))
    ]


WHEEL_ORIENTATION = Exercise(
    solution=wheel_orientation,
    instructions=r"""
## Exercise: a wheel that rolls and turns (the scene, part 1 of 4)

{{figure}}

*The scene.* The room's frame {s} has $z_s$ up. A wheel's frame {b} sits at its centre with
$y_b$ along the axle; at $\psi = \phi = 0$ it is aligned with {s}. The heading $\psi$ turns the
axle about the room's vertical $z_s$ (counter-clockwise seen from above), and the wheel rolls
by $\phi$ about its own axle $y_b$; in parts 2 to 4 the angles change at the rates
$\dot\psi$ and $\dot\phi$. Your worked examples (parts 1 to 4) are {{example}}.

Write `wheel_orientation(psi, phi)`: both angles in radians; return $R_{sb}$. (Which of the
two turns is about a fixed axis, which about an axis of the wheel, and what does that say about
the order of the product?)

{{accepted}}
""",
    reference=_wheel,
    output=array(3, 3, group="SO3"),
    cases={
        "example": lambda rng: _wheel_case(rng, lambda psi, phi, a, b: (psi, phi)),
        "basic": lambda rng: [
            Case((0.0, 0.0), "at rest: aligned with {s}"),
            Case((np.pi / 2, 0.0), "heading 90°: the axle along -x_s"),
            Case((0.0, np.pi / 2), "rolled 90°"),
        ],
        "random": lambda rng: _angles(rng, 10),
        "edge": lambda rng: [
            Case((np.pi / 2, np.pi / 2), "heading 90° and rolled 90°"),
            Case((np.pi, np.pi), "heading 180°, rolled half a turn"),
            Case((-np.pi / 3, 2 * np.pi), "a full roll: only the heading is left"),
        ],
    },
    edge_text="quarter and half turns of both angles, a full roll",
    mistakes=[
        Mistake(
            "the angles converted from degrees: ψ and φ are given in radians (the figure labels "
            "them in degrees for reading)",
            lambda psi, phi: wheel_orientation(np.radians(psi), np.radians(phi)),
        ),
        Mistake(
            "the product in the wrong order, Rot(y, φ) Rot(z, ψ): the heading turns about the "
            "room's fixed z_s (on the left), the roll about the wheel's own axle y_b (on the "
            "right)",
            lambda psi, phi: rotation(_Y, phi) @ rotation(_Z, psi),
        ),
        Mistake(
            "the roll about x instead of the axle y_b: the wheel rolls about its axle",
            lambda psi, phi: rotation(_Z, psi) @ rotation([1.0, 0, 0], phi),
        ),
        Mistake(
            "a sign slip in Rot(y, φ): its first row is (cos φ, 0, sin φ), its last "
            "(-sin φ, 0, cos φ)",
            lambda psi, phi: rotation(_Z, psi) @ rotation(_Y, -phi),
        ),
    ],
    kind="scene",
    figure=_wheel_figure,
)


def wheel_rotation_rate(R, psi_dot, phi_dot):
    """R_dot (3x3), the time derivative of the wheel's orientation R (its R_sb, 3x3) when the
    angles change at the rates psi_dot and phi_dot, in rad/s."""
    ### BEGIN SOLUTION
    z_hat = np.array([[0, -1.0, 0], [1.0, 0, 0], [0, 0, 0]])  # [z], the heading's axis
    y_hat = np.array([[0, 0, 1.0], [0, 0, 0], [-1.0, 0, 0]])  # [y], the axle
    R = np.asarray(R, dtype=float)
    return psi_dot * z_hat @ R + phi_dot * R @ y_hat
    ### END SOLUTION


def _rate_cases(rng, n):
    cases = []
    for (psi, phi), (a, b) in zip(rng.uniform(-3, 3, (n, 2)), rng.uniform(-5, 5, (n, 2))):
        cases.append(Case((_wheel(psi, phi), float(a), float(b)), "random wheel and rates"))
    return cases


WHEEL_ROTATION_RATE = Exercise(
    solution=wheel_rotation_rate,
    instructions=r"""
## Exercise: how fast the wheel's orientation changes (part 2 of 4)

The wheel of part 1 moves: its heading $\psi(t)$ grows at $\dot\psi$ and its roll $\phi(t)$ at
$\dot\phi$, so its orientation $R(t) = R_{sb}(\psi(t), \phi(t))$ changes with time.

What you may start from: for a unit axis $\hat u$, the derivative of
$\text{Rot}(\hat u, \theta)$ with respect to $\theta$ is
$[\hat u]\,\text{Rot}(\hat u, \theta) = \text{Rot}(\hat u, \theta)\,[\hat u]$ (check it on
$\text{Rot}(\hat z, \theta)$, entry by entry), and the product rule. Derive $\dot R$ and write
it with the current orientation $R$ itself.

Write `wheel_rotation_rate(R, psi_dot, phi_dot)`: `R` is the wheel's current $R_{sb}$ (from
part 1; a 3×3 numpy array), `psi_dot` and `phi_dot` the rates in rad/s; return $\dot R$.

{{accepted}}
""",
    reference=_wheel_rate,
    output=array(3, 3),
    cases={
        "example": lambda rng: _wheel_case(rng, lambda psi, phi, a, b: (_wheel(psi, phi), a, b)),
        "basic": lambda rng: [
            Case((np.eye(3), 1.0, 0.0), "at rest orientation, only the heading turns"),
            Case((np.eye(3), 0.0, 2.0), "at rest orientation, only the roll"),
            Case((_wheel(0.4, 1.0), 0.5, -3.0), "both rates"),
        ],
        "random": lambda rng: _rate_cases(rng, 10),
        "edge": lambda rng: [
            Case((_wheel(1.0, 0.5), 0.0, 0.0), "at rest: Ṙ = 0"),
            Case((_wheel(np.pi / 2, np.pi / 2), 2.0, 0.0), "only the heading turns"),
            Case((_wheel(-0.7, np.pi), 0.0, -4.0), "only the roll, rolled half a turn"),
        ],
    },
    edge_text="a wheel at rest, only one of the two rates",
    mistakes=[
        Mistake(
            "the roll's term written [y] R φ̇: the roll turns about the wheel's own axle, so "
            "its [y] stands on the right, R [y] φ̇",
            lambda R, a, b: a * skew_matrix(_Z) @ R + b * skew_matrix(_Y) @ R,
        ),
        Mistake(
            "the heading's term written R [z] ψ̇: the heading turns about the room's fixed "
            "z_s, so its [z] stands on the left, [z] R ψ̇",
            lambda R, a, b: (
                a * np.asarray(R) @ skew_matrix(_Z) + b * np.asarray(R) @ skew_matrix(_Y)
            ),
        ),
        Mistake(
            "the roll's term left out: by the product rule both angles' rates contribute",
            lambda R, a, b: a * skew_matrix(_Z) @ R,
        ),
        Mistake(
            "the heading's term left out: by the product rule both angles' rates contribute",
            lambda R, a, b: b * np.asarray(R) @ skew_matrix(_Y),
        ),
    ],
    kind="derive",
)


def body_angular_velocity(R, omega_s):
    """omega_b (3), the angular velocity omega_s (3, written in {s}) written in {b}; R (3x3) is
    the wheel's R_sb."""
    ### BEGIN SOLUTION
    return np.asarray(R, dtype=float).T @ np.asarray(omega_s, dtype=float)
    ### END SOLUTION


def _body_random(rng):
    return [
        Case((R, rng.uniform(-3, 3, 3)), "random orientation and ω_s")
        for R in random_rotations(rng, 10)
    ]


BODY_ANGULAR_VELOCITY = Exercise(
    solution=body_angular_velocity,
    instructions=r"""
## Exercise: what a gyroscope on the wheel reads (part 4 of 4)

A rate gyroscope bolted to the wheel of part 1 measures the wheel's angular velocity along its
own axes $x_b, y_b, z_b$: the angular velocity written in {b}, $\omega_b$. Before you trust it,
predict its reading from $\omega_s$ (part 3).

Write `body_angular_velocity(R, omega_s)`: `R` is the wheel's $R_{sb}$ (a 3×3 rotation
matrix), `omega_s` (shape (3,)) its angular velocity written in {s}; return $\omega_b$.
(Which matrix has the subscripts that cancel?)

{{accepted}}
""",
    reference=lambda R, omega_s: np.asarray(R).T @ np.asarray(omega_s),
    output=array(3),
    cases={
        "example": lambda rng: _wheel_case(
            rng,
            lambda psi, phi, a, b: (
                _wheel(psi, phi),
                _vee_of(_wheel_rate(_wheel(psi, phi), a, b) @ _wheel(psi, phi).T),
            ),
        ),
        "basic": lambda rng: [
            Case((rotation(_Z, np.pi / 2), np.array([1.0, 0, 0])), "R = Rot(z, 90°), ω_s = x_s"),
            Case((rotation(unit([1, 1, 0]), 1.0), np.array([0.5, -1, 2])), "general"),
        ],
        "random": _body_random,
        "edge": lambda rng: [
            Case((np.eye(3), np.array([0.3, -0.2, 0.1])), "R = I: ω_b = ω_s"),
            Case((random_rotations(rng, 1)[0], np.zeros(3)), "at rest"),
            Case((rotation(unit([0, 1, 1]), 1.0), 2 * unit([0, 1, 1])), "spinning about R's axis"),
            Case((np.diag([-1.0, 1, -1]), np.array([1.0, 0, 0.5])), "a half turn about y"),
        ],
    },
    edge_text="R = I (ω_b = ω_s), at rest, a spin about R's own axis, a half turn",
    mistakes=[
        Mistake(
            "R ω_s instead of R^T ω_s: ω_b = R_bs ω_s = R_sb^T ω_s (the subscripts cancel)",
            lambda R, w: np.asarray(R) @ np.asarray(w),
        ),
        Mistake(
            "ω_s returned unchanged: the same angular velocity has other coordinates in the "
            "wheel's turned frame",
            lambda R, w: np.asarray(w, dtype=float),
        ),
    ],
    kind="scene",
)

# -- which angular velocity is it? --------------------------------------------------------------

#: Each statement, and what it gives: "omega_s", "omega_b" or "neither".
STATEMENTS = {
    "a": ("the vector whose matrix is Ṙ R^T", "omega_s"),
    "b": ("the vector whose matrix is R^T Ṙ", "omega_b"),
    "c": ("what a rate gyroscope bolted to the body reads", "omega_b"),
    "d": ("R times what that gyroscope reads", "omega_s"),
    "e": ("R^T times the vector whose matrix is Ṙ R^T", "omega_b"),
    "f": ("the vector read from the entries of Ṙ itself, at an orientation R ≠ I", "neither"),
    "g": (
        "for the wheel, at a heading ψ and a roll φ that are no multiples of 2π and both rates "
        "ψ̇, φ̇ nonzero: φ̇ times its axle (0, 1, 0) written in {b}, plus ψ̇ times (0, 0, 1) "
        "written in {s}, added as they are",
        "neither",
    ),
    "h": ("for the wheel: ψ̇ (0, 0, 1) + φ̇ R (0, 1, 0)", "omega_s"),
    "i": ("the vector whose matrix is R Ṙ^T", "neither"),
}
_SWAP = {"omega_s": "omega_b", "omega_b": "omega_s", "neither": "neither"}
_CHANGED_FRAME = ("d", "e", "h")


def angular_velocity_reading(statement):
    """What statement (a letter of the instructions) gives: "omega_s", "omega_b" or "neither"."""
    ### BEGIN SOLUTION
    answers = {"a": "omega_s", "b": "omega_b", "c": "omega_b", "d": "omega_s", "e": "omega_b"}
    answers |= {"f": "neither", "g": "neither", "h": "omega_s", "i": "neither"}
    return answers[statement]
    ### END SOLUTION


def _reading(k: str) -> str:
    return STATEMENTS[k][1]


ANGULAR_VELOCITY_READING = Exercise(
    solution=angular_velocity_reading,
    instructions=r"""
## Exercise: which angular velocity is it?

A body turns with the orientation $R = R_{sb}$ and the rate of change $\dot R$. Each statement
below describes a vector. Decide whether it is the body's angular velocity written in the
fixed frame, $\omega_s$, the same angular velocity written in the body frame, $\omega_b$, or
neither of the two. "The wheel" is the wheel of parts 1 to 4.

| statement | the vector |
|---|---|
"""
    + table_rows(STATEMENTS)
    + r"""

Write `angular_velocity_reading(statement)`: `statement` is one of the letters above; return
`"omega_s"`, `"omega_b"` or `"neither"`.

{{accepted}}
""",
    reference=_reading,
    output=choice("omega_s", "omega_b", "neither"),
    cases={
        "example": lambda rng: table_cases(STATEMENTS, "a"),
        "basic": lambda rng: table_cases(STATEMENTS, "bcd"),
        "random": lambda rng: table_cases(STATEMENTS, rng.choice(list(STATEMENTS), size=10)),
        "edge": lambda rng: table_cases(STATEMENTS, "efghi"),
    },
    edge_text="a vector changed to the other frame, the entries of Ṙ, a sum of vectors written "
    "in two frames, R Ṙ^T",
    compared="It is compared as a string, exactly.",
    mistakes=[
        Mistake(
            "the space and body frames swapped: the two angular velocities differ by the side "
            "Ṙ stands on (Ṙ R^T or R^T Ṙ) and by the frame a vector is written in (a gyroscope "
            "on the body measures along the body's axes; R takes a vector written in {b} to {s})",
            lambda k: _SWAP[_reading(k)],
        ),
        Mistake(
            "something that is not an angular velocity taken for ω_s: Ṙ is skew-symmetric "
            "only at R = I, R Ṙ^T = -[ω_s], and vectors written in different frames do not add",
            lambda k: "omega_s" if _reading(k) == "neither" else _reading(k),
        ),
        Mistake(
            "a vector changed to the other frame taken for neither: R and R^T take an angular "
            "velocity from one frame to the other, and it stays an angular velocity",
            lambda k: "neither" if k in _CHANGED_FRAME else _reading(k),
        ),
    ],
    kind="choose",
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
    exercises=(
        SKEW,
        UNSKEW,
        WHEEL_ORIENTATION,
        WHEEL_ROTATION_RATE,
        SPATIAL_ANGULAR_VELOCITY,
        BODY_ANGULAR_VELOCITY,
        ANGULAR_VELOCITY_READING,
    ),
)
