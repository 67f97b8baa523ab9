"""Checks of sections 1.2-1.4: a chart of the sphere, the four-bar's and the rolling coin's
Pfaffian constraints, the planar 2R arm's workspace."""

from __future__ import annotations

import numpy as np

from modernrobotics_lib.constraints import four_bar_pfaffian as _four_bar_pfaffian
from modernrobotics_lib.constraints import rolling_coin_pfaffian as _rolling_coin_pfaffian
from modernrobotics_lib.topology import chart_is_singular as _chart_is_singular
from modernrobotics_lib.topology import sphere_chart as _sphere_chart
from modernrobotics_lib.workspace import planar_2r_reachable as _planar_2r_reachable
from ._harness import BOOL, Case, Exercise, Mistake, array
from .rotations import random_axes, unit

# -- 1.2 the latitude-longitude chart of the sphere ---------------------------------------------

#: Distance from the z-axis at or below which a point counts as a pole (as in the library).
POLE_TOL = 1e-6


def _sphere_point(lat_deg, lon_deg) -> np.ndarray:
    lat, lon = np.deg2rad(lat_deg), np.deg2rad(lon_deg)
    return np.array([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)])


def _chart_reference(p):
    lat, lon = _sphere_chart(p)
    return np.array([float(lat), float(lon)])


def _chart_example():
    return [Case((np.array([0, 1.0, 0]),), "the point (0, 1, 0) on the equator")]


def _chart_basic():
    return [
        Case((np.array([1.0, 0, 0]),), "latitude 0, longitude 0"),
        Case((unit([1, 1, np.sqrt(2)]),), "latitude 45°, longitude 45°"),
        Case((_sphere_point(-30, 120),), "southern hemisphere, second quadrant"),
        Case((_sphere_point(60, -100),), "third quadrant: atan2, not atan"),
    ]


def _chart_random():
    rng = np.random.default_rng(37)
    points = random_axes(rng, 12)
    return [Case((p,), "random point of the sphere") for p in points]


def _chart_edge():
    return [
        Case((np.array([0, -1.0, 0]),), "x = 0: longitude -90°"),
        Case((np.array([-1.0, 0, 0]),), "longitude 180°"),
        Case((_sphere_point(89.9, 10),), "close to the north pole"),
        Case((_sphere_point(-89.9, -170),), "close to the south pole"),
        Case((unit([-3, -4, 0]),), "third quadrant on the equator"),
    ]


def _chart_atan(p):
    x, y, z = p
    return np.array([np.arctan(z / np.hypot(x, y)), np.arctan(y / x)])


SPHERE_CHART = Exercise(
    name="sphere_chart",
    params=("p",),
    reference=_chart_reference,
    output=array(2),
    parts={"example": _chart_example, "basic": _chart_basic, "random": _chart_random,
           "edge": _chart_edge},
    mistakes=[
        Mistake("arctan(y / x) for the longitude: it loses the quadrant (and divides by 0 at "
                "x = 0); use np.arctan2(y, x)", _chart_atan),
        Mistake("the colatitude arccos(z) (the angle from the north pole) instead of the "
                "latitude (the angle from the equator)",
                lambda p: np.array([np.arccos(p[2]), np.arctan2(p[1], p[0])])),
        Mistake("latitude and longitude swapped: return (latitude, longitude)",
                lambda p: _chart_reference(p)[::-1]),
        Mistake("np.arctan2(x, y): the arguments of arctan2 are (y, x)",
                lambda p: np.array([_chart_reference(p)[0], np.arctan2(p[0], p[1])])),
        Mistake("degrees: return radians", lambda p: np.rad2deg(_chart_reference(p))),
    ],
)


def _singular_example():
    return [Case((np.array([0, 0, 1.0]),), "the north pole")]


def _singular_basic():
    return [
        Case((np.array([0, 0, -1.0]),), "the south pole"),
        Case((np.array([1.0, 0, 0]),), "a point of the equator"),
        Case((_sphere_point(45, 30),), "latitude 45°"),
        Case((_sphere_point(-60, 200),), "latitude -60°"),
    ]


def _singular_random():
    rng = np.random.default_rng(41)
    return [Case((p,), "random point of the sphere") for p in random_axes(rng, 10)]


def _singular_edge():
    near = np.array([1e-9, -2e-9, 1.0])
    far = _sphere_point(89.9, 0)
    return [
        Case((near / np.linalg.norm(near),), "a rounded north pole: 2e-9 from the z-axis"),
        Case((np.array([3e-8, 0, -1.0]) / np.hypot(3e-8, 1),), "a rounded south pole"),
        Case((far,), "0.1° from the pole: not singular"),
        Case((np.array([0, 0.6, 0.8]),), "x = 0 is not a pole"),
        Case((np.array([0.6, 0, -0.8]),), "y = 0 is not a pole"),
    ]


CHART_IS_SINGULAR = Exercise(
    name="chart_is_singular",
    params=("p",),
    reference=lambda p: _chart_is_singular(p, tol=POLE_TOL),
    output=BOOL,
    parts={"example": _singular_example, "basic": _singular_basic,
           "random": _singular_random, "edge": _singular_edge},
    mistakes=[
        Mistake("only the north pole: the chart is singular at both poles, z = 1 and z = -1",
                lambda p: bool(np.hypot(p[0], p[1]) <= POLE_TOL and p[2] > 0)),
        Mistake("an exact test (== 0 or == 1): a rounded pole is a few 1e-9 off; compare "
                "sqrt(x^2 + y^2) with the tolerance 1e-6",
                lambda p: bool(p[0] == 0 and p[1] == 0)),
        Mistake("x = 0 or y = 0 taken as singular: only the poles, where x = y = 0, are",
                lambda p: bool(abs(p[0]) <= POLE_TOL or abs(p[1]) <= POLE_TOL)),
    ],
)


# -- 1.3 the rolling coin's Pfaffian constraint -------------------------------------------------


def _coin_example():
    return [Case((np.array([0, 0, np.pi / 2, 0]), 2.0), "heading along y, r = 2")]


def _coin_basic():
    return [
        Case((np.array([0, 0, 0.0, 0]), 1.0), "heading along x"),
        Case((np.array([1.0, -2, np.pi / 3, 5]), 0.5), "heading 60°"),
        Case((np.array([3.0, 4, -2.5, -1]), 1.5), "a negative heading"),
    ]


def _coin_random():
    rng = np.random.default_rng(43)
    return [Case((rng.uniform(-5, 5, size=4), float(rng.uniform(0.1, 3))), "random q and r")
            for _ in range(10)]


def _coin_edge():
    return [
        Case((np.array([0, 0, np.pi, 0]), 1.0), "heading π"),
        Case((np.array([2.0, 1, 0.3, 100.0]), 1.0), "a large rolling angle θ (A ignores it)"),
        Case((np.array([0, 0, 7 * np.pi / 4, 0]), 1e-3), "a tiny coin"),
        Case((np.array([-1.0, 2, 0.8, 0]), 25.0), "a big coin"),
    ]


def _coin(q, r, phi_index=2, s=-1.0, swap=False):
    phi = q[phi_index]
    c, sn = (np.sin(phi), np.cos(phi)) if swap else (np.cos(phi), np.sin(phi))
    return np.array([[1.0, 0, 0, s * r * c], [0, 1.0, 0, s * r * sn]])


ROLLING_COIN_PFAFFIAN = Exercise(
    name="rolling_coin_pfaffian",
    params=("q", "r"),
    reference=lambda q, r: _rolling_coin_pfaffian(q, r),
    output=array(2, 4),
    parts={"example": _coin_example, "basic": _coin_basic, "random": _coin_random,
           "edge": _coin_edge},
    mistakes=[
        Mistake("the sign of the r cos φ and r sin φ entries: ẋ - r cos φ θ̇ = 0 gives "
                "-r cos φ in A", lambda q, r: _coin(q, r, s=1.0)),
        Mistake("cos φ and sin φ swapped: the contact point moves along (cos φ, sin φ)",
                lambda q, r: _coin(q, r, swap=True)),
        Mistake("the rolling angle θ = q[3] used instead of the heading φ = q[2]",
                lambda q, r: _coin(q, r, phi_index=3)),
        Mistake("the radius r left out", lambda q, r: _coin(q, 1.0)),
    ],
)


# -- 1.4 the workspace of the planar 2R arm -----------------------------------------------------


def _reach_example():
    return [Case((np.array([2.5, 0.0]), 2.0, 1.0), "L1 = 2, L2 = 1: inside the annulus")]


def _reach_basic():
    return [
        Case((np.array([0.5, 0.0]), 2.0, 1.0), "in the hole r < |L1 - L2|"),
        Case((np.array([0, 3.1]), 2.0, 1.0), "beyond L1 + L2"),
        Case((np.array([-1.2, -1.5]), 1.5, 1.0), "inside, third quadrant"),
        Case((np.array([0.2, 0.1]), 1.0, 1.0), "equal links reach near the base"),
    ]


def _reach_random():
    rng = np.random.default_rng(47)
    cases = []
    for _ in range(12):
        L1, L2 = (float(x) for x in rng.uniform(0.5, 2.0, size=2))
        cases.append(Case((rng.uniform(-4, 4, size=2), L1, L2), "random point and links"))
    return cases


def _reach_edge():
    return [
        Case((np.array([0.5, 0.0]), 1.0, 2.0), "L1 < L2: the hole has radius |L1 - L2|"),
        Case((np.array([0.0, 0.0]), 1.0, 1.0), "the base, equal links"),
        Case((np.array([3.0, 0.0]), 2.0, 1.0), "on the outer circle"),
        Case((np.array([0.0, -1.0]), 2.0, 1.0), "on the inner circle"),
        Case((np.array([0.0, 0.0]), 1.0, 2.0), "the base, unequal links"),
        Case((np.array([1.6, 1.2]), 1.5, 0.5), "on the outer circle, off the axes"),
    ]


def _reach(p, lo, hi, strict=False):
    r = float(np.hypot(p[0], p[1]))
    return bool(lo < r < hi) if strict else bool(lo - 1e-6 <= r <= hi + 1e-6)


PLANAR_2R_REACHABLE = Exercise(
    name="planar_2r_reachable",
    params=("p", "L1", "L2"),
    reference=lambda p, L1, L2: _planar_2r_reachable(p, L1, L2),
    output=BOOL,
    parts={"example": _reach_example, "basic": _reach_basic, "random": _reach_random,
           "edge": _reach_edge},
    mistakes=[
        Mistake("the abs forgotten: the inner radius is |L1 - L2|, also when L1 < L2",
                lambda p, L1, L2: _reach(p, L1 - L2, L1 + L2)),
        Mistake("the hole forgotten: points closer than |L1 - L2| to the base are out of reach",
                lambda p, L1, L2: _reach(p, 0.0, L1 + L2)),
        Mistake("strict inequalities: the boundary circles are reachable (arm stretched out or "
                "folded), use <=", lambda p, L1, L2: _reach(p, abs(L1 - L2), L1 + L2, True)),
        Mistake("the squared distance compared with the radii: compare sqrt(x^2 + y^2), or "
                "x^2 + y^2 with the squared radii",
                lambda p, L1, L2: _reach(np.array([p[0] ** 2 + p[1] ** 2, 0.0]),
                                         abs(L1 - L2), L1 + L2)),
    ],
)


# -- 1.3 the four-bar's Pfaffian constraint -----------------------------------------------------


def _four_bar_example():
    return [Case((np.full(4, np.pi / 2), np.ones(4)), "a unit square, every joint at π/2")]


def _four_bar_basic():
    return [
        Case((np.array([np.pi / 3, 2 * np.pi / 3, np.pi / 3, 2 * np.pi / 3]), np.ones(4)),
             "a rhombus"),
        Case((np.array([0.5, 1.0, 1.5, 2 * np.pi - 3.0]), np.array([1.0, 2, 1.5, 2.5])),
             "unequal links"),
        Case((np.array([1.2, 0.9, 2.0, 0.4]), np.array([0.5, 1, 1, 1.2])), "an open chain "
                                                                            "(A is defined for "
                                                                            "any θ)"),
    ]


def _four_bar_random():
    rng = np.random.default_rng(101)
    return [Case((rng.uniform(-np.pi, np.pi, size=4), rng.uniform(0.2, 3, size=4)),
                 "random angles and lengths") for _ in range(10)]


def _four_bar_edge():
    return [
        Case((np.zeros(4), np.ones(4)), "θ = 0: the links folded along x"),
        Case((np.array([np.pi, 0, np.pi, 0]), np.array([2.0, 1, 2, 1])), "folded flat"),
        Case((np.array([7.0, -8.0, 13.0, 0.1]), np.array([1.0, 1, 1, 1])), "angles beyond 2π"),
        Case((np.full(4, np.pi / 2), np.array([1e-3, 1e3, 1.0, 2.0])), "very unequal links"),
    ]


def _four_bar_variant(theta, lengths, *, tail=True, sign=-1.0, only_own=False):
    theta, L = np.asarray(theta, dtype=float), np.asarray(lengths, dtype=float)
    phi = np.cumsum(theta)
    A = np.ones((3, 4))
    for j in range(4):
        links = [j] if only_own else (range(j, 4) if tail else range(j + 1))
        A[0, j] = sign * sum(L[i] * np.sin(phi[i]) for i in links)
        A[1, j] = sum(L[i] * np.cos(phi[i]) for i in links)
    return A


FOUR_BAR_PFAFFIAN = Exercise(
    name="four_bar_pfaffian",
    params=("theta", "lengths"),
    reference=lambda theta, lengths: _four_bar_pfaffian(theta, lengths),
    output=array(3, 4),
    parts={"example": _four_bar_example, "basic": _four_bar_basic,
           "random": _four_bar_random, "edge": _four_bar_edge},
    mistakes=[
        Mistake("the sums run over i <= j: θ_j turns link j and every link after it, so "
                "A_1j = -Σ_{i >= j} L_i sin φ_i",
                lambda t, L: _four_bar_variant(t, L, tail=False)),
        Mistake("only link j's own term: θ_j moves links j, j + 1, ..., 4, so sum over i >= j",
                lambda t, L: _four_bar_variant(t, L, only_own=True)),
        Mistake("the sign of the first row: ∂(L cos φ)/∂θ = -L sin φ",
                lambda t, L: _four_bar_variant(t, L, sign=1.0)),
    ],
)
