"""The two scenes of 1.9, each a problem in three linked parts: the turning car (its frame, its
spatial twist, its body twist) and the hand holding an apple (a weight as a wrench, the sensor's
reading, the line of force). Each part takes the earlier parts' results as inputs, so that it is
graded on its own; the figures are drawn from the numbers of the worked example."""

from __future__ import annotations

import numpy as np

from modernrobotics_lib.plotting.scene_car import plot_car_scene
from modernrobotics_lib.plotting.scene_wrench import plot_wrench_scene

from ...checking.model import Case, Exercise, Mistake, array, pick
from ..cases import (
    adjoint_matrix,
    inverse_transform,
    random_axes,
    random_transforms,
    rotation,
    transform,
    unit,
)


def _swap_halves(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return np.concatenate([x[3:], x[:3]])


# -- the turning car ----------------------------------------------------------------------------

#: The scenes of the car's parts: the centre of the turn (x, y), the radius in metres, the car's
#: angle on the circle in degrees and its yaw rate in rad/s. The shared release shows the first
#: (the book's Example 3.23 turns about the same point at the same rate); each student of a class
#: gets one of them (all three parts the same one), each at a general angle.
CARS = (
    ((2, -1), 2, 90, 2),
    ((1, 2), 1.5, 30, 1.5),
    ((-2, 1), 2.5, 135, -1),
    ((0.5, -1.5), 1, -60, 2.5),
    ((-1, -2), 3, 210, 0.8),
    ((3, 0.5), 2.2, 20, -2),
)
#: The book's own car (Example 3.23): its T_sb, the centre of its turn and its twists.
BOOK_CAR_T_SB = np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]])
BOOK_CAR_V_S = np.array([0, 0, 2.0, -2, -4, 0])


def _car(rng) -> tuple[np.ndarray, float, float, float, str]:
    """(c, rho, phi in radians, omega) of the car drawn by ``rng`` (None: the shared
    release's), and its note."""
    (x, y), rho, phi, omega = pick(rng, CARS)
    note = f"the car of the figure: c = ({x:g}, {y:g}, 0), ρ = {rho:g} m, φ = {phi}°, ω = {omega:g} rad/s"
    return np.array([x, y, 0.0]), float(rho), float(np.radians(phi)), float(omega), note


def car_figure(rng=None):
    return plot_car_scene(*_car(rng)[:4])


def _car_case(rng, args_of) -> list[Case]:
    """The worked example of one part of the car drawn by ``rng``: ``args_of(c, rho, phi,
    omega)`` gives its inputs."""
    *scene, note = _car(rng)
    return [Case(args_of(*scene), note)]


CAR_SCENE = r"""
{{figure}}

*The turning car, seen from above.* The ground frame {s} has $z_s$ up. The car drives on a
circle of radius $\rho$ about the point $c$ of the ground; the radius from $c$ to the car makes
the angle $\phi$ with the direction of $x_s$ (counterclockwise positive). The car's frame {b}
has its origin at the car, $x_b$ along the car's nose, which points along the circle in the
counterclockwise sense, $y_b$ to the car's left and $z_b$ up. The car turns about the vertical
line through $c$ at the yaw rate $\omega$ (rad/s, counterclockwise positive; a negative rate
means the car backs up). Your worked examples (parts 1 to 3) are {{example}}.
"""


def _car_frame(c, rho, phi) -> np.ndarray:
    """T_sb of the scene, written out (the mistakes vary it)."""
    c = np.asarray(c, dtype=float)
    return transform(
        rotation([0, 0, 1.0], phi + np.pi / 2), c + rho * np.array([np.cos(phi), np.sin(phi), 0])
    )


def car_transform(c, rho, phi):
    """T_sb (4x4) of the car on the circle of radius rho about c (3), at the angle phi (radians)."""
    ### BEGIN SOLUTION
    c = np.asarray(c, dtype=float)
    heading = phi + np.pi / 2  # the nose points along the circle, counterclockwise
    T = np.eye(4)
    T[:2, :2] = [[np.cos(heading), -np.sin(heading)], [np.sin(heading), np.cos(heading)]]
    T[:3, 3] = c + rho * np.array([np.cos(phi), np.sin(phi), 0.0])
    return T
    ### END SOLUTION


def _random_car(rng) -> tuple[np.ndarray, float, float, float]:
    c = np.array([*rng.uniform(-4, 4, size=2), 0.0])
    return (
        c,
        float(rng.uniform(0.5, 5)),
        float(rng.uniform(-np.pi, np.pi)),
        float(rng.uniform(0.3, 3) * rng.choice([-1, 1])),
    )


def _car_transform_random(rng):
    return [Case(_random_car(rng)[:3], "a random circle and angle") for _ in range(10)]


def _car_transform_edge(rng):
    return [
        Case((np.zeros(3), 1.0, 0.0), "the circle about the origin, φ = 0"),
        Case((np.array([1.0, 2, 0]), 3.0, -np.pi / 2), "a negative angle: below the centre"),
        Case((np.array([-1.0, 0, 0]), 0.5, 2 * np.pi + 0.3), "φ beyond a full turn"),
        Case((np.array([0, 0, 0.0]), 50.0, np.pi), "a wide circle, φ = π"),
    ]


CAR_TRANSFORM = Exercise(
    solution=car_transform,
    kind="scene",
    figure=car_figure,
    instructions=r"""
## Exercise: the car, part 1: its frame $T_{sb}$
"""
    + CAR_SCENE
    + r"""
Write `car_transform(c, rho, phi)`: `c` is the centre of the circle, a numpy array of shape
(3,) whose $z$ is 0, `rho` the radius (positive) and `phi` the angle in radians (any value);
return the configuration $T_{sb}$ of the car's frame {b} in {s}, 4×4. Read from the figure
where the car is and which way each axis of {b} points before you write it.

{{accepted}}
""",
    reference=_car_frame,
    output=array(4, 4, group="SE3"),
    cases={
        "example": lambda rng: _car_case(rng, lambda c, rho, phi, omega: (c, rho, phi)),
        "basic": lambda rng: [
            Case((np.zeros(3), 1.0, 0.0), "the unit circle about the origin, φ = 0"),
            Case((np.array([0, 0, 0.0]), 2.0, np.pi / 2), "at the top of a circle about 0"),
            Case((np.array([1.0, 1, 0]), 1.5, np.pi / 4), "a circle off the origin, 45°"),
        ],
        "random": _car_transform_random,
        "edge": _car_transform_edge,
    },
    edge_text="φ = 0, a negative φ, φ beyond 2π, a wide circle",
    mistakes=[
        Mistake(
            "φ converted from degrees: it is given in radians",
            lambda c, rho, phi: car_transform(c, rho, np.radians(phi)),
        ),
        Mistake(
            "x_b along the radius (heading φ): the nose points along the circle, at φ + π/2",
            lambda c, r, f: transform(rotation([0, 0, 1.0], f), _car_frame(c, r, f)[:3, 3]),
        ),
        Mistake(
            "the nose pointing clockwise (heading φ - π/2): the car drives counterclockwise",
            lambda c, r, f: transform(
                rotation([0, 0, 1.0], f - np.pi / 2), _car_frame(c, r, f)[:3, 3]
            ),
        ),
        Mistake(
            "the position without the centre: p = c + ρ(cos φ, sin φ, 0)",
            lambda c, r, f: transform(
                rotation([0, 0, 1.0], f + np.pi / 2), r * np.array([np.cos(f), np.sin(f), 0])
            ),
        ),
        Mistake(
            "R_sb transposed: its columns are x_b, y_b, z_b written in {s}",
            lambda c, r, f: transform(
                rotation([0, 0, 1.0], f + np.pi / 2).T, _car_frame(c, r, f)[:3, 3]
            ),
        ),
        Mistake(
            "the sine and cosine of φ swapped in the position",
            lambda c, r, f: transform(
                rotation([0, 0, 1.0], f + np.pi / 2),
                np.asarray(c, dtype=float) + r * np.array([np.sin(f), np.cos(f), 0]),
            ),
        ),
    ],
)


def car_spatial_twist(T_sb, c, omega):
    """V_s (6), ordered (omega, v), of the car at T_sb (4x4) turning at the yaw rate omega
    (rad/s) about the vertical line through c (3)."""
    ### BEGIN SOLUTION
    c = np.asarray(c, dtype=float)
    omega_s = np.array([0.0, 0.0, omega])
    # v_s: the velocity of the body point now at the origin of {s}, at -c from the centre
    return np.concatenate([omega_s, np.cross(omega_s, -c)])
    ### END SOLUTION


def _car_twist_reference(T_sb, c, omega) -> np.ndarray:
    w = np.array([0.0, 0.0, omega])
    return np.concatenate([w, -np.cross(w, np.asarray(c, dtype=float))])


def _car_point_velocity(T_sb, c, omega) -> np.ndarray:
    """The velocity ṗ of the car's origin, in {s}."""
    p = np.asarray(T_sb, dtype=float)[:3, 3]
    return np.cross([0.0, 0.0, omega], p - np.asarray(c, dtype=float))


def _car_scene_case(rng) -> tuple[np.ndarray, np.ndarray, float]:
    c, rho, phi, omega = _random_car(rng)
    return _car_frame(c, rho, phi), c, omega


def _car_twist_random(rng):
    return [Case(_car_scene_case(rng), "a random car on a random circle") for _ in range(10)]


def _car_twist_edge(rng):
    T, c, _ = _car_scene_case(rng)
    return [
        Case((_car_frame(np.zeros(3), 2.0, 0.3), np.zeros(3), 1.5), "a turn about the origin"),
        Case((T, c, 0.0), "a car at rest: ω = 0"),
        Case((T, c, -1.2), "a negative rate: the car backs up"),
        Case(
            (_car_frame([3.0, 0, 0], 3.0, np.pi), np.array([3.0, 0, 0]), 1.0),
            "the car passing through the origin of {s}",
        ),
    ]


CAR_SPATIAL_TWIST = Exercise(
    solution=car_spatial_twist,
    kind="scene",
    instructions=r"""
## Exercise: the car, part 2: its spatial twist $\mathcal V_s$
"""
    + CAR_SCENE.replace("{{figure}}", "*(The figure of the scene is above, with part 1.)*")
    + r"""
The spatial twist $\mathcal V_s = (\omega_s, v_s)$ is the car's motion written in {s}:
$\omega_s$ its angular velocity and $v_s$ the velocity of the point of the car (imagined
extended as far as needed, moving rigidly with it) that is passing through the origin of {s}
at this instant, both written in {s}.

Write `car_spatial_twist(T_sb, c, omega)`: `T_sb` is the car's configuration (what part 1
returns; use it only if you need it), `c` the centre of the turn, shape (3,), and `omega` the
yaw rate; return $\mathcal V_s$, shape (6,), ordered $(\omega, v)$.

{{accepted}}
""",
    reference=_car_twist_reference,
    output=array(6),
    cases={
        "example": lambda rng: _car_case(
            rng, lambda c, rho, phi, omega: (_car_frame(c, rho, phi), c, omega)
        ),
        "basic": lambda rng: [
            Case((BOOK_CAR_T_SB, np.array([2.0, -1, 0]), 2.0), "the book's car, Example 3.23"),
            Case((_car_frame([0, 1.0, 0], 1.0, 0.0), np.array([0, 1.0, 0]), 1.0), "c on y_s"),
            Case((_car_frame([-2.0, 0, 0], 1.0, 1.0), np.array([-2.0, 0, 0]), -0.5), "backing up"),
        ],
        "random": _car_twist_random,
        "edge": _car_twist_edge,
    },
    edge_text="a turn about the origin of {s}, a car at rest, a negative rate, the car passing "
    "through the origin",
    mistakes=[
        Mistake(
            "v_s taken as the velocity ṗ of the car's own origin: v_s is the velocity of the "
            "body point now at the origin of {s}",
            lambda T, c, w: np.concatenate([[0, 0, w], _car_point_velocity(T, c, w)]),
        ),
        Mistake(
            "the sign of v_s: the body point at the origin of {s} is at -c from the centre, "
            "v_s = ω_s × (0 - c)",
            lambda T, c, w: np.concatenate(
                [[0, 0, w], np.cross([0.0, 0.0, w], np.asarray(c, dtype=float))]
            ),
        ),
        Mistake(
            "v_s = 0: only a turn about the origin of {s} has v_s = 0",
            lambda T, c, w: np.array([0, 0, w, 0, 0, 0.0]),
        ),
        Mistake(
            "the body twist V_b (written in {b}) instead of the spatial twist V_s",
            lambda T, c, w: np.concatenate(
                [
                    np.asarray(T, dtype=float)[:3, :3].T @ [0, 0, w],
                    np.asarray(T, dtype=float)[:3, :3].T @ _car_point_velocity(T, c, w),
                ]
            ),
        ),
        Mistake(
            "(v, ω) order: a twist is V = (ω, v), angular part first",
            lambda T, c, w: np.concatenate(
                [_car_twist_reference(T, c, w)[3:], _car_twist_reference(T, c, w)[:3]]
            ),
        ),
    ],
)


def car_body_twist(T_sb, V_s):
    """V_b (6), ordered (omega, v), of the car at T_sb (4x4) whose spatial twist is V_s (6)."""
    ### BEGIN SOLUTION
    T_sb = np.asarray(T_sb, dtype=float)
    V_s = np.asarray(V_s, dtype=float)
    R, p = T_sb[:3, :3], T_sb[:3, 3]
    # V_b = [Ad_T_bs] V_s with T_bs = T_sb^-1 = (R^T, -R^T p)
    omega_b = R.T @ V_s[:3]
    v_b = R.T @ (V_s[3:] - np.cross(p, V_s[:3]))
    return np.concatenate([omega_b, v_b])
    ### END SOLUTION


def _body_from_spatial(T, V) -> np.ndarray:
    return adjoint_matrix(inverse_transform(T)) @ np.asarray(V, dtype=float)


def _car_body_random(rng):
    cases = []
    for _ in range(6):
        T, c, w = _car_scene_case(rng)
        cases.append(Case((T, _car_twist_reference(T, c, w)), "a random car on a random circle"))
    for T in random_transforms(rng, 6):
        cases.append(Case((T, rng.uniform(-3, 3, size=6)), "a random transform and twist"))
    return cases


def _car_body_edge(rng):
    T, c, w = _car_scene_case(rng)
    return [
        Case((np.eye(4), np.array([0, 0, 1.0, 2, -1, 0])), "T_sb = I: V_b = V_s"),
        Case((T, np.zeros(6)), "a car at rest"),
        Case((T, _car_twist_reference(T, T[:3, 3], w)), "a car spinning about its own origin"),
        Case(
            (
                transform(rotation(unit([1, 1, 0]), np.pi), [1.0, 0, 0]),
                np.array([0, 0, 1.0, 0, 1, 0]),
            ),
            "{b} turned upside down",
        ),
    ]


CAR_BODY_TWIST = Exercise(
    solution=car_body_twist,
    kind="scene",
    instructions=r"""
## Exercise: the car, part 3: its body twist $\mathcal V_b$
"""
    + CAR_SCENE.replace("{{figure}}", "*(The figure of the scene is above, with part 1.)*")
    + r"""
The body twist $\mathcal V_b = (\omega_b, v_b)$ is the same motion written in the car's frame
{b}: $\omega_b$ is its angular velocity and $v_b$ the velocity of the origin of {b}, both
written in {b}. (For the car of the figure you can check your answer by eye: how fast does the
car move, and in which direction of {b}?)

Write `car_body_twist(T_sb, V_s)`: `T_sb` is the car's configuration (part 1) and `V_s` its
spatial twist (part 2), numpy arrays of shapes (4, 4) and (6,); return $\mathcal V_b$, shape
(6,), ordered $(\omega, v)$. You may call your earlier functions.

{{accepted}}
""",
    reference=_body_from_spatial,
    output=array(6),
    cases={
        "example": lambda rng: _car_case(
            rng,
            lambda c, rho, phi, omega: (
                _car_frame(c, rho, phi),
                _car_twist_reference(None, c, omega),
            ),
        ),
        "basic": lambda rng: [
            Case((BOOK_CAR_T_SB, BOOK_CAR_V_S), "the book's car, Example 3.23"),
            Case((_car_frame(np.zeros(3), 1.0, 0.0), np.array([0, 0, 1.0, 0, 0, 0])), "about 0"),
            Case((transform(np.eye(3), [1.0, 2, 0]), np.array([0, 0, 0, 1.0, 0, 0])), "sliding"),
        ],
        "random": _car_body_random,
        "edge": _car_body_edge,
    },
    edge_text="T_sb = I, a car at rest, a car spinning about its own origin, {b} upside down",
    mistakes=[
        Mistake(
            "[Ad_T_sb] V_s: that takes a twist from {b} to {s}; from {s} to {b} it is "
            "[Ad_T_bs] with T_bs = T_sb^-1",
            lambda T, V: adjoint_matrix(T) @ np.asarray(V, dtype=float),
        ),
        Mistake(
            "V_s returned unchanged: V_b is the same motion written in {b}",
            lambda T, V: np.asarray(V, dtype=float),
        ),
        Mistake(
            "only the rotation applied, v_b = R^T v_s: v_s is the velocity of the body point at "
            "the origin of {s}, not of {b}'s origin; v_b = R^T (v_s - p × ω_s)",
            lambda T, V: np.concatenate(
                [
                    np.asarray(T)[:3, :3].T @ np.asarray(V)[:3],
                    np.asarray(T)[:3, :3].T @ np.asarray(V)[3:],
                ]
            ),
        ),
        Mistake(
            "[Ad_T_sb]^T V_s: the transpose changes the frame of a wrench, not of a twist",
            lambda T, V: adjoint_matrix(T).T @ np.asarray(V, dtype=float),
        ),
        Mistake(
            "the sign of the p × ω_s term: v_b = R^T (v_s - p × ω_s)",
            lambda T, V: np.concatenate(
                [
                    np.asarray(T)[:3, :3].T @ np.asarray(V)[:3],
                    np.asarray(T)[:3, :3].T
                    @ (np.asarray(V)[3:] + np.cross(np.asarray(T)[:3, 3], np.asarray(V)[:3])),
                ]
            ),
        ),
    ],
)

# -- the hand, the apple and the wrist sensor ---------------------------------------------------

#: The scene of the wrench parts, the book's Example 3.28: the sensor frame {f} in the hand's
#: frame {h} and in the apple's {a}, the masses, gravity.
T_HF = transform(np.eye(3), [-0.1, 0, 0])
T_AF = transform(np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]), [-0.25, 0, 0])
M_H, M_A, G = 0.5, 0.1, 10.0


def wrench_figure(rng=None):
    return plot_wrench_scene(T_HF, T_AF, M_H, M_A, G)


WRENCH_SCENE = r"""
{{figure}}

*A robot hand holds an apple (the book's Example 3.28), seen from the side.* A six-axis
force-torque sensor at the wrist has the frame {f}, with $y_f$ up, against gravity
($g = 10$ m/s²). The hand (0.5 kg) has its centre of mass at the origin of {h}, 0.1 m along
$x_f$ from the sensor, with its axes along {f}'s; the apple (0.1 kg) has its centre of mass at
the origin of {a}, 0.25 m along $x_f$, and its frame is turned: $z_a$ points down and $y_a$ out
of the page. The inputs give each frame by the configuration of {f} in it, $T_{hf}$ and
$T_{af}$ (the inverses of where the figure draws {h} and {a} in {f}). Wrenches are ordered
$\mathcal F = (m, f)$, moment first.
"""


def _weight(T_xf, mass) -> np.ndarray:
    return np.concatenate([np.zeros(3), np.asarray(T_xf, dtype=float)[:3, :3] @ [0, -G * mass, 0]])


def weight_wrench(T_xf, mass):
    """F_x (6), ordered (m, f), the weight of a body of `mass` kg at the origin of {x}, written
    in {x}; T_xf (4x4) is the configuration of the sensor frame {f} in {x}."""
    ### BEGIN SOLUTION
    R_xf = np.asarray(T_xf, dtype=float)[:3, :3]
    f_f = np.array([0.0, -10.0 * mass, 0.0])  # the weight, down along -y_f, g = 10
    # it acts at the origin of {x}: no moment about that point
    return np.concatenate([np.zeros(3), R_xf @ f_f])
    ### END SOLUTION


def _weight_random(rng):
    return [
        Case((T, float(rng.uniform(0.05, 5))), "a random frame and mass")
        for T in random_transforms(rng, 10)
    ]


def _weight_edge(rng):
    return [
        Case((transform(rotation([1.0, 0, 0], np.pi), [0, 0, 0]), 1.0), "{x} upside down"),
        Case((transform(rotation([0, 0, 1.0], -np.pi / 2), [0, 0, 0]), 2.0), "x_x pointing up"),
        Case((transform(np.eye(3), [3.0, -2, 1]), 0.5), "a far centre of mass, no rotation"),
        Case((transform(rotation(unit([1, 1, 1]), 2.0), [0, 1.0, 0]), 0.2), "a tilted frame"),
    ]


WEIGHT_WRENCH = Exercise(
    solution=weight_wrench,
    kind="scene",
    figure=wrench_figure,
    instructions=r"""
## Exercise: the hand and the apple, part 1: a weight as a wrench
"""
    + WRENCH_SCENE
    + r"""
A body's weight is a force of $m g$ straight down, acting at its centre of mass. Written in a
frame {x} at the centre of mass, it is the wrench $\mathcal F_x = (m_x, f_x)$: the moment about
the origin of {x} and the force, both in {x}'s coordinates.

Write `weight_wrench(T_xf, mass)`: `T_xf` is the configuration of the sensor frame {f} in a
frame {x} whose origin is the body's centre of mass (4×4; the scene's $T_{hf}$ or $T_{af}$,
or any other frame), `mass` the mass in kg; return $\mathcal F_x$, shape (6,). With
$g = 10$ m/s², as the scene says.

{{accepted}}
""",
    reference=_weight,
    output=array(6),
    cases={
        "example": lambda rng: [Case((T_AF, M_A), "the apple of the figure")],
        "basic": lambda rng: [
            Case((T_HF, M_H), "the hand of the figure"),
            Case((np.eye(4), 1.0), "{x} = {f}, 1 kg"),
            Case((transform(rotation([0, 0, 1.0], np.pi / 2), [0, 0, 0]), 1.0), "turned 90°"),
        ],
        "random": _weight_random,
        "edge": _weight_edge,
    },
    edge_text="a frame upside down, a frame whose x axis points up, a far centre of mass, a "
    "tilted frame",
    mistakes=[
        Mistake(
            "g = 9.81 m/s² used: the scene states g = 10 m/s²",
            lambda T_xf, mass: weight_wrench(T_xf, mass * 9.81 / 10),
        ),
        Mistake(
            "the force turned the wrong way (R_xf^T): R_xf, the rotation of T_xf, takes "
            "coordinates in {f} to coordinates in {x}",
            lambda T, m: np.concatenate(
                [np.zeros(3), np.asarray(T, dtype=float)[:3, :3].T @ [0, -G * m, 0]]
            ),
        ),
        Mistake(
            "a moment of the weight about {f}'s origin: F_x is taken about the origin of {x}, "
            "where the weight acts, so m_x = 0",
            lambda T, m: np.concatenate(
                [
                    np.cross(np.asarray(T, dtype=float)[:3, 3], _weight(T, m)[3:]),
                    _weight(T, m)[3:],
                ]
            ),
        ),
        Mistake(
            "the wrench ordered (f, m): a wrench is F = (m, f), moment first",
            lambda T, m: np.concatenate([_weight(T, m)[3:], np.zeros(3)]),
        ),
        Mistake(
            "the weight pointing up: gravity pulls along -y_f",
            lambda T, m: -_weight(T, m),
        ),
        Mistake(
            "the force is the mass, not the weight m g (g = 10)",
            lambda T, m: _weight(T, m) / G,
        ),
        Mistake(
            "down taken as -z_f: in this scene y_f points up",
            lambda T, m: np.concatenate(
                [np.zeros(3), np.asarray(T, dtype=float)[:3, :3] @ [0, 0, -G * m]]
            ),
        ),
    ],
)


def sensor_wrench(T_hf, F_h, T_af, F_a):
    """F_f (6), the wrench the sensor {f} measures, from the wrenches F_h in {h} and F_a in {a}
    (6 each, ordered (m, f)) and the configurations T_hf and T_af of {f} in {h} and in {a} (4x4)."""

    ### BEGIN SOLUTION
    def to_f(T, F):
        T, F = np.asarray(T, dtype=float), np.asarray(F, dtype=float)
        R, p = T[:3, :3], T[:3, 3]
        m, f = F[:3], F[3:]
        # [Ad_T]^T F = (R^T (m - p x f), R^T f)
        return np.concatenate([R.T @ (m - np.cross(p, f)), R.T @ f])

    return to_f(T_hf, F_h) + to_f(T_af, F_a)
    ### END SOLUTION


def _sensor_reference(T_hf, F_h, T_af, F_a):
    return adjoint_matrix(T_hf).T @ np.asarray(F_h, dtype=float) + adjoint_matrix(
        T_af
    ).T @ np.asarray(F_a, dtype=float)


def _sensor_random(rng):
    Ts = random_transforms(rng, 24)
    return [
        Case(
            (Ts[i], rng.uniform(-5, 5, size=6), Ts[i + 12], rng.uniform(-5, 5, size=6)),
            "random frames and wrenches",
        )
        for i in range(12)
    ]


def _sensor_edge(rng):
    T = random_transforms(rng, 1)[0]
    F = np.array([0.5, -1, 0, 0, 0, -3.0])
    return [
        Case((np.eye(4), F, np.eye(4), -F), "equal and opposite wrenches at the sensor: zero"),
        Case((T, np.zeros(6), T, F), "no weight of the hand"),
        Case((T, F, inverse_transform(T), F), "two frames mirrored about the sensor"),
        Case((T_HF, np.zeros(6), T_AF, np.array([0, 0, 0, 0, 0, 1.0])), "the apple alone"),
    ]


SENSOR_WRENCH = Exercise(
    solution=sensor_wrench,
    kind="scene",
    instructions=r"""
## Exercise: the hand and the apple, part 2: the sensor's reading
"""
    + WRENCH_SCENE.replace("{{figure}}", "*(The figure of the scene is above, with part 1.)*")
    + r"""
The sensor measures the wrench $\mathcal F_f$ that the hand and the apple together exert on
it, written in {f}. Each weight is known as a wrench in its own frame, $\mathcal F_h$ in {h}
and $\mathcal F_a$ in {a} (part 1). Two wrenches can be added only when both are written in the
same frame, so that their moments are taken about the same point.

Write `sensor_wrench(T_hf, F_h, T_af, F_a)`: `T_hf` and `T_af` are the configurations of the
sensor frame {f} in {h} and in {a} (4×4), `F_h` and `F_a` the wrenches in {h} and {a}, ordered
$(m, f)$, shape (6,) (numpy arrays); return $\mathcal F_f$, shape (6,). You may call your
`change_wrench_frame` and `weight_wrench`. (For the scene, check the moment by eye: which way
do the two weights twist the sensor, about which axis of {f}, and by how many N m?)

{{accepted}}
""",
    reference=_sensor_reference,
    output=array(6),
    cases={
        "example": lambda rng: [
            Case(
                (T_HF, np.array([0, 0, 0, 0, -5.0, 0]), T_AF, np.array([0, 0, 0, 0, 0, 1.0])),
                "the hand and the apple of the figure, the book's Example 3.28",
            )
        ],
        "basic": lambda rng: [
            Case((T_HF, np.array([0, 0, 0, 0, -5.0, 0]), np.eye(4), np.zeros(6)), "the hand alone"),
            Case(
                (
                    transform(np.eye(3), [-0.2, 0, 0]),
                    np.array([0, 0, 0, 0, 0, -2.0]),
                    transform(np.eye(3), [0, -0.3, 0]),
                    np.array([0, 0, 0, 0, 0, -1.0]),
                ),
                "two weights along -z",
            ),
            Case(
                (
                    transform(rotation([0, 0, 1.0], np.pi / 2), [0.1, 0, 0]),
                    np.array([0.1, 0, 0, 0, 1.0, 0]),
                    transform(rotation([1.0, 0, 0], np.pi / 2), [0, 0, 0.2]),
                    np.array([0, 0, 0.2, 1.0, 0, 0]),
                ),
                "turned frames, moments and forces",
            ),
        ],
        "random": _sensor_random,
        "edge": _sensor_edge,
    },
    edge_text="wrenches that cancel, a zero wrench, mirrored frames, the apple alone",
    mistakes=[
        Mistake(
            "[Ad] instead of its transpose: wrenches change frame with [Ad_T]^T",
            lambda A, F, B, G: (
                adjoint_matrix(A) @ np.asarray(F, dtype=float)
                + adjoint_matrix(B) @ np.asarray(G, dtype=float)
            ),
        ),
        Mistake(
            "the inverse transforms T_fh, T_fa used: F_f = [Ad_T_hf]^T F_h + [Ad_T_af]^T F_a",
            lambda A, F, B, G: (
                adjoint_matrix(inverse_transform(A)).T @ np.asarray(F, dtype=float)
                + adjoint_matrix(inverse_transform(B)).T @ np.asarray(G, dtype=float)
            ),
        ),
        Mistake(
            "the wrenches added as they are: F_h and F_a are written in different frames; "
            "move each to {f} before adding",
            lambda A, F, B, G: np.asarray(F, dtype=float) + np.asarray(G, dtype=float),
        ),
        Mistake(
            "only the apple's wrench: the sensor also carries the hand's weight",
            lambda A, F, B, G: adjoint_matrix(B).T @ np.asarray(G, dtype=float),
        ),
        Mistake(
            "only the hand's wrench: the sensor also carries the apple's weight",
            lambda A, F, B, G: adjoint_matrix(A).T @ np.asarray(F, dtype=float),
        ),
        Mistake(
            "a wrench read as (f, m): wrenches are ordered F = (m, f), moment first",
            lambda A, F, B, G: _swap_halves(
                adjoint_matrix(A).T @ _swap_halves(F) + adjoint_matrix(B).T @ _swap_halves(G)
            ),
        ),
    ],
)


def line_of_force(F):
    """r (3), the point nearest the origin of the line of force of the wrench F = (m, f) (6), in
    the wrench's frame."""
    ### BEGIN SOLUTION
    F = np.asarray(F, dtype=float)
    m, f = F[:3], F[3:]
    # m = r x f + h f with r . f = 0; cross f with it: f x m = |f|^2 r
    return np.cross(f, m) / (f @ f)
    ### END SOLUTION


def _line_reference(F) -> np.ndarray:
    m, f = np.asarray(F, dtype=float)[:3], np.asarray(F, dtype=float)[3:]
    return np.cross(f, m) / np.dot(f, f)


def _wrench_of_line(r, f, h=0.0) -> np.ndarray:
    """The wrench of the force f along the line through r, with the moment h f along it."""
    r, f = np.asarray(r, dtype=float), np.asarray(f, dtype=float)
    return np.concatenate([np.cross(r, f) + h * f, f])


def _line_random(rng):
    cases = []
    for d in random_axes(rng, 10):
        r = rng.uniform(-2, 2, size=3)
        f = d * rng.uniform(0.5, 20)
        cases.append(Case((_wrench_of_line(r, f, float(rng.uniform(-1, 1))),), "a random wrench"))
    return cases


def _line_edge(rng):
    return [
        Case((_wrench_of_line([0, 0, 0.0], [0, -3.0, 0]),), "a force through the origin"),
        Case((_wrench_of_line([1.0, 0, 0], [0, 0, 2.0], 0.5),), "a moment along the force too"),
        Case((_wrench_of_line([0, 2.0, 0], [1e-3, 0, 0]),), "a small force, ‖f‖ = 1e-3"),
        Case(
            (_wrench_of_line([1.0, 1, 1], [1.0, 0, 0]),),
            "r given off the nearest point: the answer is the point nearest the origin",
        ),
    ]


LINE_OF_FORCE = Exercise(
    solution=line_of_force,
    kind="scene",
    instructions=r"""
## Exercise: the hand and the apple, part 3: the line of force
"""
    + WRENCH_SCENE.replace("{{figure}}", "*(The figure of the scene is above, with part 1.)*")
    + r"""
The sensor reads one wrench $\mathcal F = (m, f)$, written in {f}. Every wrench with $f \ne 0$
is a single force $f$ acting along some line, plus possibly a moment $h f$ along that same line
(a pitch $h$): $m = r \times f + h f$ for every point $r$ of the line. Which line is it? Find
its point $r$ nearest the origin of the wrench's frame ($r \cdot f = 0$). For the scene's
reading, ask yourself where a single force would have to act to load the sensor as the hand
and the apple together do.

Write `line_of_force(F)`: `F` is a wrench ordered $(m, f)$ with $f \ne 0$, a numpy array of
shape (6,) (the sensor's reading of part 2, or any other); return $r$, shape (3,), in the
wrench's frame.

{{accepted}}
""",
    reference=_line_reference,
    output=array(3),
    cases={
        "example": lambda rng: [
            Case((np.array([0, 0, -0.75, 0, -6.0, 0]),), "the sensor's reading in the figure")
        ],
        "basic": lambda rng: [
            Case((_wrench_of_line([0.1, 0, 0], [0, -5.0, 0]),), "the hand alone"),
            Case((_wrench_of_line([0, 1.0, 0], [1.0, 0, 0]),), "a force along x through y = 1"),
            Case((_wrench_of_line([1.0, -1, 0], [0, 0, 4.0]),), "a vertical force"),
        ],
        "random": _line_random,
        "edge": _line_edge,
    },
    edge_text="a force through the origin, a moment along the force, a small force, a point "
    "given off the nearest one",
    mistakes=[
        Mistake(
            "m × f instead of f × m: the sign of the cross product (r = f × m / ‖f‖^2)",
            lambda F: -_line_reference(F),
        ),
        Mistake(
            "f × m divided by ‖f‖ only: f × m = ‖f‖^2 r",
            lambda F: _line_reference(F) * np.linalg.norm(np.asarray(F, dtype=float)[3:]),
        ),
        Mistake(
            "f × m not divided by ‖f‖^2",
            lambda F: _line_reference(F) * float(np.dot(np.asarray(F)[3:], np.asarray(F)[3:])),
        ),
        Mistake(
            "the wrench read as (f, m): a wrench is F = (m, f), moment first",
            lambda F: _line_reference(np.concatenate([np.asarray(F)[3:], np.asarray(F)[:3]])),
        ),
    ],
)
