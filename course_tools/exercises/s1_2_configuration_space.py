"""1.2 Configuration space topology: the latitude-longitude chart of the sphere and its poles,
angles on the circle S^1, and the C-space of a serial chain as a product."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ..grading.cases import random_axes, sphere_point, unit
from ..grading.model import BOOL, NUMBER, Case, Exercise, Mistake, array, choice
from . import SETUP_WITH_TOLERANCE, Assignment

# -- the latitude-longitude chart of the sphere -------------------------------------------------


def sphere_chart(p):
    """(latitude, longitude) of the unit vector p, in radians."""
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

# -- where the chart fails ----------------------------------------------------------------------


def chart_is_singular(p):
    """Whether the latitude-longitude chart is singular at the unit vector p."""
    ### BEGIN SOLUTION
    return bool(np.hypot(p[0], p[1]) <= TOLERANCE)
    ### END SOLUTION


def _singular_random(rng):
    return [Case((p,), "random point of the sphere") for p in random_axes(rng, 10)]


def _off_axis(rho, z_sign):
    """The unit vector at distance rho from the z-axis, in the hemisphere z_sign, at longitude
    45°, where neither x nor y is close to 0 (a test of |x| or |y| alone must not pass)."""
    return np.array([rho / np.sqrt(2), rho / np.sqrt(2), z_sign * np.sqrt(1 - rho**2)])


def _singular_edge(rng):
    near = np.array([1e-9, -2e-9, 1.0])
    far = sphere_point(89.9, 30)
    return [
        Case((_off_axis(0.9e-6, 1),), "0.9e-6 from the z-axis: inside the tolerance, a pole"),
        Case((_off_axis(1.1e-6, -1),), "1.1e-6 from the z-axis: outside the tolerance"),
        Case((_off_axis(5e-7, -1),), "5e-7 from the z-axis, near the south pole"),
        Case((_off_axis(2e-6, 1),), "2e-6 from the z-axis: not a pole"),
        Case((_off_axis(1e-5, 1),), "1e-5 from the z-axis: not a pole"),
        Case((_off_axis(1e-6, 1),), "exactly 1e-6 from the z-axis: the boundary is a pole"),
        Case((near / np.linalg.norm(near),), "a rounded north pole: 2e-9 from the z-axis"),
        Case((np.array([3e-8, 0, -1.0]) / np.hypot(3e-8, 1),), "a rounded south pole"),
        Case((far,), "0.1° from the pole: not singular"),
        Case((np.array([0, 0.6, 0.8]),), "x = 0 is not a pole"),
        Case((np.array([0.6, 0, -0.8]),), "y = 0 is not a pole"),
    ]


CHART_IS_SINGULAR = Exercise(
    solution=chart_is_singular,
    instructions=r"""
## Exercise: where the chart fails

At the poles $(0, 0, \pm 1)$ every longitude gives the same point: the longitude is undefined
and the chart is singular. Computed points are rounded, so a pole is rarely exactly
$(0, 0, \pm 1)$: count a point as a pole when its distance from the z-axis,
$\sqrt{x^2 + y^2}$, is at most {{tolerance}}.

Write `chart_is_singular(p)`: `p` is a unit vector (a numpy array of shape (3,)); return `True`
at the poles (within the tolerance, the boundary $\sqrt{x^2 + y^2} =$ {{tolerance}} included),
`False` elsewhere.

{{accepted}}
""",
    reference=lambda p: ml.chart_is_singular(p, TOLERANCE),
    output=BOOL,
    cases={
        "example": lambda rng: [Case((np.array([0, 0, 1.0]),), "the north pole")],
        "basic": lambda rng: [
            Case((np.array([0, 0, -1.0]),), "the south pole"),
            Case((np.array([1.0, 0, 0]),), "a point of the equator"),
            Case((sphere_point(45, 30),), "latitude 45°"),
            Case((sphere_point(-60, 200),), "latitude -60°"),
        ],
        "random": _singular_random,
        "edge": _singular_edge,
    },
    edge_text="rounded poles, points near the poles, points with x = 0 or y = 0",
    tolerance=TOLERANCE,
    mistakes=[
        Mistake(
            "only the north pole: the chart is singular at both poles, z = 1 and z = -1",
            lambda p: bool(np.hypot(p[0], p[1]) <= TOLERANCE and p[2] > 0),
        ),
        Mistake(
            "an exact test (== 0 or == 1): a rounded pole is a few 1e-9 off; compare "
            "sqrt(x^2 + y^2) with the tolerance 1e-6",
            lambda p: bool(p[0] == 0 and p[1] == 0),
        ),
        Mistake(
            "x = 0 or y = 0 taken as singular: only the poles, where x = y = 0, are",
            lambda p: bool(abs(p[0]) <= TOLERANCE or abs(p[1]) <= TOLERANCE),
        ),
        Mistake(
            "a strict inequality: a point exactly at the tolerance counts as a pole (<=)",
            lambda p: bool(np.hypot(p[0], p[1]) < TOLERANCE),
        ),
        Mistake(
            "a looser tolerance than stated (np.isclose's default rtol is 1e-5): a point counts "
            "as a pole only up to sqrt(x^2 + y^2) <= 1e-6 (TOLERANCE)",
            lambda p: bool(np.hypot(p[0], p[1]) <= 1e-5),
        ),
        Mistake(
            "a stricter tolerance than stated: compare sqrt(x^2 + y^2) with 1e-6 "
            "(TOLERANCE), not a smaller number",
            lambda p: bool(np.hypot(p[0], p[1]) <= 1e-7),
        ),
        Mistake(
            "|z| compared with 1 - tolerance: near a pole |z| = sqrt(1 - rho^2) differs from 1 "
            "by about rho^2 / 2, so this counts points up to ~1.4e-3 from the axis as poles; "
            "compare sqrt(x^2 + y^2) with the tolerance",
            lambda p: bool(abs(p[2]) >= 1 - TOLERANCE),
        ),
    ],
)

# -- angles on the circle -----------------------------------------------------------------------


def wrap_angle(theta):
    """The representative of the angle theta in (-pi, pi]."""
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

#: The answers the task accepts, as the instructions list them (a chain of one to three joints),
#: and a wrong one students give for the 2R arm.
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
    "S^2",
)


def serial_chain_topology(joints):
    """The topology of the C-space of a serial chain of R and P joints, as a string."""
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
`"R^1 x S^1"`, `"R^2 x S^1"`, `"R^1 x T^2"`, `"S^2"`. For example `serial_chain_topology("RR")`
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
            "the 2R arm's C-space taken for the sphere S^2: two circles make the torus T^2 = "
            "S^1 x S^1",
            lambda joints: (
                "S^2"
                if sorted(joints) == ["R", "R"]
                else _topology(joints.count("P"), joints.count("R"))
            ),
        ),
        Mistake(
            "revolute and prismatic swapped: a revolute joint gives a circle S^1, a prismatic "
            "one a line R^1",
            lambda joints: _topology(joints.count("R"), joints.count("P")),
        ),
        Mistake(
            "the revolute joints counted as lines: a revolute joint that turns freely comes back "
            "to where it started, a circle S^1",
            lambda joints: _topology(len(joints), 0),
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
    exercises=(SPHERE_CHART, CHART_IS_SINGULAR, WRAP_ANGLE, SERIAL_CHAIN_TOPOLOGY),
    setup=SETUP_WITH_TOLERANCE,
)
