"""1.2 Configuration space topology: the latitude-longitude chart of the sphere and its poles."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ..grading.cases import random_axes, sphere_point, unit
from ..grading.harness import BOOL, Case, Exercise, Mistake, array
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

Write `sphere_chart(p)`: `p` is a unit vector (a numpy array of shape (3,)) away from the poles;
return `(latitude, longitude)` (a tuple or an array of two numbers).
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


def _singular_edge(rng):
    near = np.array([1e-9, -2e-9, 1.0])
    far = sphere_point(89.9, 0)
    return [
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

Write `chart_is_singular(p)`: `p` is a unit vector (shape (3,)); return `True` at the poles,
`False` elsewhere.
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
    ],
)

ASSIGNMENT = Assignment(
    name="1.2-configuration-space",
    notebook="configuration_space",
    intro=r"""
# 1.2 Configuration space topology: a chart of the sphere

An explicit representation uses as many coordinates as the space has dimensions, but on a
curved space such as the sphere $S^2$ it has singularities; several charts (an atlas), or an
implicit representation in a bigger space, avoid them.
""",
    exercises=(SPHERE_CHART, CHART_IS_SINGULAR),
    setup=SETUP_WITH_TOLERANCE,
)
