"""1.2 Configuration space topology: the latitude-longitude chart of the sphere and its poles,
angles on the circle S^1, and the C-space of a serial chain as a product."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ...checking.model import NUMBER, POINTS_WITH_ROBUST, Case, Exercise, Mistake, array, choice
from ..cases import named_cases, random_axes, sphere_point, unit
from . import SETUP_WITH_TOLERANCE, Assignment

# -- the latitude-longitude chart of the sphere -------------------------------------------------


def sphere_chart(p):
    """(latitude, longitude), in radians, of the unit vector p (3), away from the poles."""
    ### BEGIN SOLUTION
    x, y, z = p
    return np.arctan2(z, np.hypot(x, y)), np.arctan2(y, x)
    ### END SOLUTION


def _chart_reference(p):
    lat, lon = ml.sphere_chart(p)
    return np.array([float(lat), float(lon)])


def _chart_random(rng):
    points = random_axes(rng, 12)
    return [Case((p,), "random point of the sphere") for p in points]


def _chart_edge(rng):
    return [
        Case((np.array([0, -1.0, 0]),), "x = 0: longitude -90°"),
        Case((np.array([-1.0, 0, 0]),), "longitude 180°"),
        Case((sphere_point(89.9, 10),), "close to the north pole"),
        Case((sphere_point(-89.9, -170),), "close to the south pole"),
        Case((unit([-3, -4, 0]),), "third quadrant on the equator"),
    ]


def _chart_atan(p):
    x, y, z = p
    return np.array([np.arctan(z / np.hypot(x, y)), np.arctan(y / x)])


SPHERE_CHART = Exercise(
    solution=sphere_chart,
    instructions=r"""
## Exercise: the latitude-longitude chart of the sphere

The configuration space of a spherical pendulum is the sphere $S^2$: two dimensions, but no
single pair of coordinates covers it without a singularity. The latitude-longitude chart of a
point $p = (x, y, z)$ with $\|p\| = 1$ is

$$\text{latitude} = \operatorname{atan2}\!\left(z, \sqrt{x^2 + y^2}\right) \in
[-\tfrac{\pi}{2}, \tfrac{\pi}{2}], \qquad
\text{longitude} = \operatorname{atan2}(y, x) \in (-\pi, \pi],$$

in radians. Use `np.arctan2(y, x)`, which keeps the quadrant, not `np.arctan(y / x)`.

Write `sphere_chart(p)`: `p` is a unit vector (a numpy array of shape (3,)) away from the poles:
its distance from the z-axis, $\sqrt{x^2 + y^2}$, is at least $10^{-3}$ (the cases come as close
as latitude ±89.9°, where it is 1.7e-3). Return `(latitude, longitude)`, in this order and in
radians.

{{accepted}}
""",
    reference=_chart_reference,
    output=array(2),
    cases={
        "example": lambda rng: [
            Case((np.array([0, 1.0, 0]),), "the point (0, 1, 0) on the equator")
        ],
        "basic": lambda rng: [
            Case((np.array([1.0, 0, 0]),), "latitude 0, longitude 0"),
            Case((unit([1, 1, np.sqrt(2)]),), "latitude 45°, longitude 45°"),
            Case((sphere_point(-30, 120),), "southern hemisphere, second quadrant"),
            Case((sphere_point(60, -100),), "third quadrant: atan2, not atan"),
        ],
        "random": _chart_random,
        "edge": _chart_edge,
    },
    edge_text="points with x = 0, longitude 180°, points close to the poles",
    mistakes=[
        Mistake(
            "arctan(y / x) for the longitude: it loses the quadrant (and divides by 0 at "
            "x = 0); use np.arctan2(y, x)",
            _chart_atan,
        ),
        Mistake(
            "the colatitude arccos(z) (the angle from the north pole) instead of the "
            "latitude (the angle from the equator)",
            lambda p: np.array([np.arccos(p[2]), np.arctan2(p[1], p[0])]),
        ),
        Mistake(
            "latitude and longitude swapped: return (latitude, longitude)",
            lambda p: _chart_reference(p)[::-1],
        ),
        Mistake(
            "np.arctan2(x, y): the arguments of arctan2 are (y, x)",
            lambda p: np.array([_chart_reference(p)[0], np.arctan2(p[0], p[1])]),
        ),
        Mistake("degrees: return radians", lambda p: np.rad2deg(_chart_reference(p))),
        Mistake(
            "the longitude in [0, 2π): the chart's longitude is in (-π, π], as np.arctan2(y, x) "
            "gives it",
            lambda p: np.array([_chart_reference(p)[0], np.mod(_chart_reference(p)[1], 2 * np.pi)]),
        ),
    ],
)

# -- which chart is regular? --------------------------------------------------------------------


def regular_charts(p):
    """Which charts of the atlas are regular at the unit vector p (3): "both", "A only" or
    "B only"."""
    ### BEGIN SOLUTION
    a_regular = np.hypot(p[0], p[1]) > TOLERANCE  # chart A's poles lie on the z-axis
    b_regular = np.hypot(p[1], p[2]) > TOLERANCE  # chart B's on the x-axis
    if a_regular and b_regular:
        return "both"
    return "A only" if a_regular else "B only"
    ### END SOLUTION


def _charts(p, singular_a, singular_b):
    """The answer of a test of each chart's singularity; where it finds both singular (which
    no point of the sphere is), "B only", as a student's last branch gives it."""
    a, b = not singular_a(p), not singular_b(p)
    return "both" if a and b else "A only" if a else "B only"


def _near_z(p):
    return bool(np.hypot(p[0], p[1]) <= TOLERANCE)


def _near_x(p):
    return bool(np.hypot(p[1], p[2]) <= TOLERANCE)


def _off_axis(rho, z_sign):
    """The unit vector at distance rho from the z-axis, in the hemisphere z_sign, at longitude
    45°, where neither x nor y is close to 0 (a test of |x| or |y| alone must not pass)."""
    return np.array([rho / np.sqrt(2), rho / np.sqrt(2), z_sign * np.sqrt(1 - rho**2)])


def _regular_random(rng):
    cases = [Case((p,), "random point of the sphere") for p in random_axes(rng, 6)]
    for sign in rng.choice([-1.0, 1.0], size=3):
        cases.append(Case((np.array([0, 0, sign]),), "a point of the z-axis"))
    for sign in rng.choice([-1.0, 1.0], size=3):
        cases.append(Case((np.array([sign, 0, 0]),), "a point of the x-axis"))
    return cases


REGULAR_CHARTS = Exercise(
    solution=regular_charts,
    kind="choose",
    instructions=r"""
## Exercise: which chart is regular here?

No single chart covers the sphere $S^2$ without a singularity, but two can: an **atlas**.
Chart A is the latitude-longitude chart of the task above, its poles on the z-axis. Chart B is
the same chart with the axes renamed, $(x, y, z) \to (y, z, x)$: its latitude is measured from
the yz-plane and its poles lie on the x-axis. A chart is singular where every value of one of
its coordinates names the same point. Computed points are rounded: count $p$ as singular for a
chart when its distance from that chart's polar axis is at most {{tolerance}}.

Write `regular_charts(p)`: `p` is a unit vector (a numpy array of shape (3,)); return which
charts are regular (usable) at $p$: `"both"`, `"A only"` or `"B only"`. For
example at the north pole $(0, 0, 1)$ only chart B can be used: `"B only"`.

{{accepted}}
""",
    reference=lambda p: _charts(p, _near_z, _near_x),
    output=choice("both", "A only", "B only"),
    cases={
        "example": lambda rng: [Case((np.array([0, 0, 1.0]),), "the north pole")],
        "basic": lambda rng: [
            Case((np.array([0, 0, -1.0]),), "the south pole"),
            Case((np.array([1.0, 0, 0]),), "the x-axis"),
            Case((np.array([-1.0, 0, 0]),), "the negative x-axis"),
            Case((sphere_point(45, 30),), "latitude 45°"),
            Case((np.array([0, 1.0, 0]),), "the y-axis"),
        ],
        "random": _regular_random,
        "edge": lambda rng: [
            Case((np.array([0, 0.6, 0.8]),), "x = 0, away from the poles"),
            Case((np.array([0.6, 0, -0.8]),), "y = 0, away from the poles"),
            Case((np.array([0.6, 0.8, 0]),), "z = 0, away from the poles"),
            Case((np.array([0, -1.0, 0]),), "the negative y-axis"),
            Case((sphere_point(89.9, 30),), "0.1° from the north pole"),
        ],
        "robust": lambda rng: [
            Case(
                (np.array([1e-9, -2e-9, 1.0]) / np.linalg.norm([1e-9, -2e-9, 1.0]),),
                "a rounded north pole, 2e-9 from the z-axis",
            ),
            Case(
                (np.array([-1.0, 3e-8, 0]) / np.hypot(3e-8, 1),),
                "a rounded point of the x-axis, 3e-8 off it",
            ),
            Case((_off_axis(5e-7, -1),), "5e-7 from the z-axis"),
            Case((_off_axis(2e-6, 1),), "2e-6 from the z-axis"),
            Case((_off_axis(8e-7, 1),), "8e-7 from the z-axis"),
        ],
    },
    points=POINTS_WITH_ROBUST,
    edge_text="points with x, y or z = 0 away from the poles, the y-axis, a point close to a pole",
    robust_text="rounded poles a few 1e-9 off the axis, and points within and just outside the "
    "tolerance of a pole",
    tolerance=TOLERANCE,
    compared="It is compared as a string: the spelling must be exactly one of those above.",
    mistakes=[
        Mistake(
            "the singular chart named instead of the regular one: the question asks which "
            "chart can be used at p",
            lambda p: _charts(p, lambda q: not _near_z(q), lambda q: not _near_x(q)),
        ),
        Mistake(
            "a zero coordinate taken as a pole (np.arctan2(y, x) at x = 0 is fine): a chart "
            "is singular only on its polar axis, where the other two coordinates vanish",
            lambda p: _charts(
                p,
                lambda q: abs(q[0]) <= TOLERANCE or abs(q[1]) <= TOLERANCE,
                lambda q: abs(q[1]) <= TOLERANCE or abs(q[2]) <= TOLERANCE,
            ),
        ),
        Mistake(
            "chart B's poles placed on the y-axis: renaming (x, y, z) to (y, z, x) puts B's "
            "polar axis, its 'z', on the x-axis",
            lambda p: _charts(p, _near_z, lambda q: bool(np.hypot(q[0], q[2]) <= TOLERANCE)),
        ),
        Mistake(
            "a pole taken as regular (np.arctan2(0, 0) returns a number, but every longitude "
            "names the pole): at a pole of a chart that chart is singular",
            lambda p: "both",
        ),
        Mistake(
            "an exact test (== 0): a rounded pole is a few 1e-9 off its axis; compare the "
            "distance from the axis with the tolerance 1e-6",
            lambda p: _charts(
                p, lambda q: q[0] == 0 and q[1] == 0, lambda q: q[1] == 0 and q[2] == 0
            ),
        ),
        Mistake(
            "a looser tolerance than stated: a point is singular only within 1e-6 (TOLERANCE) "
            "of a polar axis",
            lambda p: _charts(
                p,
                lambda q: np.hypot(q[0], q[1]) <= 1e-5,
                lambda q: np.hypot(q[1], q[2]) <= 1e-5,
            ),
        ),
    ],
)

# -- angles on the circle -----------------------------------------------------------------------


def wrap_angle(theta):
    """The angle in (-pi, pi] that differs from theta (radians, any float) by whole turns."""
    ### BEGIN SOLUTION
    return float(np.pi - np.mod(np.pi - theta, 2 * np.pi))
    ### END SOLUTION


def _wrap_random(rng):
    return [Case((float(t),), "random angle") for t in rng.uniform(-30, 30, size=12)]


def _one_turn(t):
    return t - 2 * np.pi if t > np.pi else (t + 2 * np.pi if t <= -np.pi else t)


WRAP_ANGLE = Exercise(
    solution=wrap_angle,
    instructions=r"""
## Exercise: one angle for each point of the circle

A revolute joint that turns freely has the circle $S^1$ as its C-space: the angles $\theta$ and
$\theta + 2\pi k$ (any whole $k$) are the same configuration. The C-space of a 2R arm is the
torus $T^2 = S^1 \times S^1$, and two pairs of joint angles are the same point of it when each
angle differs by a multiple of $2\pi$. To compare configurations, pick one representative of
each angle: the one in $(-\pi, \pi]$, so $-\pi$ itself is represented by $\pi$.

Write `wrap_angle(theta)`: `theta` is a float (radians, any size, positive or negative);
return the angle in $(-\pi, \pi]$ that differs from `theta` by a multiple of $2\pi$: e.g.
`wrap_angle(3 * np.pi / 2)` is $-\pi/2$, `wrap_angle(-np.pi)` is $\pi$ and `wrap_angle(np.pi)`
is $\pi$. (`np.mod(x, 2 * np.pi)` is in $[0, 2\pi)$ for any float `x`.)

{{accepted}}
""",
    reference=ml.wrap_angle,
    output=NUMBER,
    cases={
        "example": lambda rng: [Case((3 * np.pi / 2,), "three quarters of a turn")],
        "basic": lambda rng: [
            Case((0.0,), "zero"),
            Case((1.0,), "already in range"),
            Case((-2.0,), "a negative angle in range"),
            Case((2 * np.pi,), "a full turn"),
            Case((5 * np.pi / 2,), "a turn and a quarter"),
            Case((-3 * np.pi / 2,), "minus three quarters of a turn"),
        ],
        "random": _wrap_random,
        "edge": lambda rng: [
            Case((np.pi,), "θ = π stays π"),
            Case((-np.pi,), "θ = -π becomes π"),
            Case((np.pi + 1e-6,), "just beyond π: close to -π"),
            Case((-np.pi + 1e-6,), "just inside -π: stays"),
            Case((np.pi - 1e-6,), "just inside π: stays"),
            Case((-1e-12,), "a tiny negative angle stays"),
            Case((1000.0,), "many turns"),
            Case((-1000.0,), "many turns back"),
            Case((np.float64(7.0),), "a numpy float"),
        ],
    },
    edge_text="θ = ±π, angles just inside and beyond ±π, tiny negative angles, many turns",
    mistakes=[
        Mistake(
            "the range [-π, π) instead of (-π, π]: π must stay π, and -π becomes π",
            lambda t: (t + np.pi) % (2 * np.pi) - np.pi,
        ),
        Mistake(
            "-π left as -π (np.arctan2(np.sin θ, np.cos θ) and math.remainder give [-π, π]): "
            "the range is (-π, π], so -π becomes π",
            lambda t: float(np.arctan2(np.sin(t), np.cos(t))),
        ),
        Mistake(
            "the range [0, 2π) (np.mod(θ, 2π) alone): subtract 2π from the angles above π",
            lambda t: t % (2 * np.pi),
        ),
        Mistake(
            "only one turn added or removed: an angle can be many turns away, use np.mod or a loop",
            _one_turn,
        ),
        Mistake(
            "wrapped modulo π instead of 2π: θ and θ + π are different points of the circle",
            lambda t: np.pi / 2 - np.mod(np.pi / 2 - t, np.pi),
        ),
        Mistake(
            "no wrapping (or a period of 360, as if θ were in degrees): θ is in radians and "
            "the period is 2π",
            lambda t: 180.0 - np.mod(180.0 - t, 360.0),
        ),
    ],
)

# -- the C-space of a serial chain --------------------------------------------------------------

#: The answers the task accepts, as the instructions list them (a chain of one to three joints).
_TOPOLOGIES = (
    "R^1",
    "R^2",
    "R^3",
    "S^1",
    "T^2",
    "T^3",
    "R^1 x S^1",
    "R^2 x S^1",
    "R^1 x T^2",
)


def serial_chain_topology(joints):
    """The topology of the C-space of a serial chain, joints a string of "R" and "P" from base to
    tip, as a string written as in the instructions."""
    ### BEGIN SOLUTION
    p, r = joints.count("P"), joints.count("R")
    factors = []
    if p:
        factors.append(f"R^{p}")
    if r:
        factors.append("S^1" if r == 1 else f"T^{r}")
    return " x ".join(factors)
    ### END SOLUTION


def _topology(p, r, one="S^1"):
    factors = ([f"R^{p}"] if p else []) + ([one if r == 1 else f"T^{r}"] if r else [])
    return " x ".join(factors)


def _topology_random(rng):
    return [
        Case(("".join(rng.choice(["R", "P"], size=int(n))),), "a random chain")
        for n in rng.integers(1, 4, size=10)
    ]


SERIAL_CHAIN_TOPOLOGY = Exercise(
    solution=serial_chain_topology,
    instructions=r"""
## Exercise: the C-space of a serial chain

A C-space is often a product of simple pieces, one per joint: a revolute joint that turns
freely gives a circle $S^1$, a prismatic joint without limits a line $\mathbb{R}^1$. The order of
the factors does not change the topology, so collect them: $p$ prismatic joints give
$\mathbb{R}^p$ and $r$ revolute joints the torus $T^r = S^1 \times \dots \times S^1$. A PR arm has
$\mathbb{R}^1 \times S^1$, a 2R arm $T^2$ (a torus, not the sphere $S^2$: the sphere is not a product
of circles).

Write `serial_chain_topology(joints)`: `joints` is a string of one to three joints from base to
tip, each `"R"` (revolute) or `"P"` (prismatic), e.g. `"RR"`; return the topology as a string,
written `"R^p x T^r"`: the line factor first, a factor left out when its count is 0, and $T^1$
written `"S^1"`. The possible answers: `"R^1"`, `"R^2"`, `"R^3"`, `"S^1"`, `"T^2"`, `"T^3"`,
`"R^1 x S^1"`, `"R^2 x S^1"`, `"R^1 x T^2"`. For example `serial_chain_topology("RR")`
is `"T^2"` and `serial_chain_topology("RP")` is `"R^1 x S^1"`.

{{accepted}}
""",
    reference=lambda joints: _topology(joints.count("P"), joints.count("R")),
    output=choice(*_TOPOLOGIES),
    cases={
        "example": lambda rng: [Case(("RR",), "the 2R arm")],
        "basic": lambda rng: [
            Case(("R",), "one revolute joint"),
            Case(("P",), "one prismatic joint"),
            Case(("PR",), "a PR arm"),
            Case(("PP",), "a Cartesian xy stage"),
        ],
        "random": _topology_random,
        "edge": lambda rng: [
            Case(("RRR",), "a 3R arm"),
            Case(("PPP",), "a Cartesian gantry"),
            Case(("RPR",), "the prismatic joint between two revolute ones"),
            Case(("RRP",), "the prismatic joint last"),
            Case(("PPR",), "a planar rigid body, as a PPR chain"),
        ],
    },
    edge_text="three-joint chains in every order",
    compared="It is compared as a string: the spelling must be exactly one of those above.",
    mistakes=[
        Mistake(
            "revolute and prismatic swapped: a revolute joint that turns freely gives a "
            "circle, a prismatic one a line",
            lambda joints: _topology(joints.count("R"), joints.count("P")),
        ),
        Mistake(
            "the revolute joints counted as lines: a revolute joint that turns freely comes back "
            "to where it started, which a line never does",
            lambda joints: _topology(len(joints), 0),
        ),
    ],
)

# -- which C-space fits a robot? ----------------------------------------------------------------

#: The C-space of each robot the instructions describe.
_CSPACES = {
    "spherical pendulum": "S^2",
    "2R arm": "T^2",
    "planar rigid body": "R^2 x S^1",
    "rigid body in space": "R^3 x SO(3)",
    "mobile 2R": "R^2 x T^3",
    "U-joint pendulum": "T^2",
    "satellite": "SO(3)",
    "limited 2R arm": "[a, b] x [c, d]",
    "knob": "S^1",
    "track cart": "R^1",
    "xyz gantry": "R^3",
    "3R arm": "T^3",
    "2R on an xy table": "R^2 x T^2",
    "3R on a gantry": "R^3 x T^3",
}


def robot_cspace(robot):
    """The topology of the C-space of robot, one of the robots named in the instructions, as one
    of the strings they list."""
    ### BEGIN SOLUTION
    return {
        "spherical pendulum": "S^2",
        "2R arm": "T^2",
        "planar rigid body": "R^2 x S^1",
        "rigid body in space": "R^3 x SO(3)",
        "mobile 2R": "R^2 x T^3",
        "U-joint pendulum": "T^2",
        "satellite": "SO(3)",
        "limited 2R arm": "[a, b] x [c, d]",
        "knob": "S^1",
        "track cart": "R^1",
        "xyz gantry": "R^3",
        "3R arm": "T^3",
        "2R on an xy table": "R^2 x T^2",
        "3R on a gantry": "R^3 x T^3",
    }[robot]
    ### END SOLUTION


def _misread(**wrong):
    """A misconception: the wrong answer it gives for some robots, the right one elsewhere."""
    return lambda robot: wrong.get(robot.replace(" ", "_").replace("-", "_"), _CSPACES[robot])


ROBOT_CSPACE = Exercise(
    solution=robot_cspace,
    kind="choose",
    instructions=r"""
## Exercise: which C-space fits the robot?

For each robot below, decide the topology of its C-space. The options: $\mathbb{R}^k$ a space of
$k$ unbounded lengths; $S^1$ the circle (an angle that turns freely), $S^2$ the sphere (the
directions in space), $T^k = S^1 \times \dots \times S^1$ the $k$-torus, $SO(3)$ the
orientations of a body in space, `[a, b] x [c, d]` a closed rectangle (two bounded intervals),
and products of these, written with `" x "`.

- `"spherical pendulum"`: a rod on a ball joint at a fixed pivot, its tip free to point
  anywhere (the worked example: `"S^2"`);
- `"2R arm"`: a planar arm of two revolute joints that turn freely;
- `"planar rigid body"`: a block sliding and turning freely on a table;
- `"rigid body in space"`: a body free to move and turn in space;
- `"mobile 2R"`: a wheeled base that drives anywhere on a floor and turns freely, carrying a
  2R arm whose joints turn freely;
- `"U-joint pendulum"`: a rod hung from a universal joint, two revolute joints whose axes cross,
  each turning freely;
- `"satellite"`: the attitude (orientation only) of a satellite;
- `"limited 2R arm"`: a 2R arm whose joints stop at limits, $\theta_1 \in [a, b]$ and
  $\theta_2 \in [c, d]$, each less than a full turn;
- `"knob"`: a volume knob that turns freely, without stops;
- `"track cart"`: a cart on a straight track so long that its ends never matter;
- `"xyz gantry"`: a Cartesian gantry of three prismatic joints along x, y and z, their travels
  so long that their ends never matter;
- `"3R arm"`: an arm of three revolute joints that turn freely;
- `"2R on an xy table"`: a 2R arm whose joints turn freely, carried by an xy table (two
  prismatic joints, their ends never reached) that slides without turning;
- `"3R on a gantry"`: the 3R arm carried by the xyz gantry.

Write `robot_cspace(robot)`: `robot` is one of the names above; return one of `"R^1"`,
`"R^3"`, `"S^1"`, `"S^2"`, `"T^2"`, `"T^3"`, `"SO(3)"`, `"R^2 x S^1"`, `"R^2 x T^2"`,
`"R^2 x T^3"`, `"R^3 x T^3"`, `"R^3 x SO(3)"`, `"[a, b] x [c, d]"`.

{{accepted}}
""",
    reference=lambda robot: _CSPACES[robot],
    output=choice(
        "R^1",
        "R^3",
        "S^1",
        "S^2",
        "T^2",
        "T^3",
        "SO(3)",
        "R^2 x S^1",
        "R^2 x T^2",
        "R^2 x T^3",
        "R^3 x T^3",
        "R^3 x SO(3)",
        "[a, b] x [c, d]",
    ),
    cases={
        "example": named_cases("spherical pendulum"),
        "basic": named_cases(
            "2R arm",
            "planar rigid body",
            "rigid body in space",
            "mobile 2R",
            "track cart",
            "xyz gantry",
            "3R arm",
        ),
        "edge": named_cases(
            "U-joint pendulum",
            "satellite",
            "limited 2R arm",
            "knob",
            "2R on an xy table",
            "3R on a gantry",
        ),
    },
    points={"example": 1, "basic": 2, "edge": 3},
    edge_text="the universal-joint pendulum against the spherical one, orientation alone, joint "
    "limits, a single free angle, arms carried by sliding bases",
    compared="It is compared as a string: the spelling must be exactly one of those above.",
    mistakes=[
        Mistake(
            "two angles taken for the sphere S^2: two joint angles that each turn freely give "
            "a configuration for every pair of values, while the sphere's latitude and "
            "longitude fail at its poles",
            _misread(**{"2R_arm": "S^2", "U_joint_pendulum": "S^2"}),
        ),
        Mistake(
            "the sphere taken for a torus: latitude and longitude only chart the directions the "
            "tip can point in; they are not two free circles, for at a pole every longitude "
            "names the same direction",
            _misread(spherical_pendulum="T^2"),
        ),
        Mistake(
            "three angles taken for the torus: roll-pitch-yaw angles only chart the "
            "orientations of a body, with singularities; they are not three free circles",
            _misread(rigid_body_in_space="R^3 x T^3", satellite="T^3"),
        ),
        Mistake(
            "an orientation taken for a direction S^2: the turn about the pointing direction is a "
            "freedom too",
            _misread(satellite="S^2"),
        ),
        Mistake(
            "an angle taken as a line: a heading or a joint that turns freely comes back after "
            "a full turn, which a line never does",
            _misread(planar_rigid_body="R^3", knob="R^1"),
        ),
        Mistake(
            "the base's heading forgotten: a base that drives anywhere and turns freely has a "
            "heading besides its x and y",
            _misread(mobile_2R="R^2 x T^2"),
        ),
        Mistake(
            "the joint limits forgotten: a joint that stops before a full turn cannot come back "
            "round, so it gives no circle",
            _misread(limited_2R_arm="T^2"),
        ),
        Mistake(
            "three free joint angles taken for the orientations of a body: each joint of a 3R "
            "arm turns freely on its own, so every triple of angles is a configuration, a torus",
            _misread(**{"3R_arm": "SO(3)", "3R_on_a_gantry": "R^3 x SO(3)"}),
        ),
        Mistake(
            "a heading given to a base that only slides: an xy table moves along x and y "
            "without turning, so it adds two lines and no circle",
            _misread(**{"2R_on_an_xy_table": "R^2 x T^3"}),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.2-configuration-space",
    notebook="configuration_space",
    intro=r"""
# 1.2 Configuration space topology: charts, circles and products

An explicit representation uses as many coordinates as the space has dimensions, but on a
curved space such as the sphere $S^2$ it has singularities; several charts (an atlas), or an
implicit representation in a bigger space, avoid them. A joint that turns freely has the circle
$S^1$ as its C-space, and a chain of joints the product of its joints' spaces.
""",
    exercises=(
        SPHERE_CHART,
        REGULAR_CHARTS,
        WRAP_ANGLE,
        SERIAL_CHAIN_TOPOLOGY,
        ROBOT_CSPACE,
    ),
    setup=SETUP_WITH_TOLERANCE,
)
