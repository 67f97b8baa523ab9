"""1.4 Task space and workspace: the planar 2R arm's forward kinematics, its workspace annulus,
whether it reaches a point, and both inverse-kinematics solutions."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ...checking.comparators import angles_equal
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
from ..cases import one_of, one_of_each
from . import SETUP_WITH_TOLERANCE, Assignment

# -- forward kinematics -------------------------------------------------------------------------


def planar_2r_fk(theta, L1, L2):
    """The tip p = (x, y) of the planar 2R arm with the links L1, L2 at the joint angles theta
    (2, radians)."""
    ### BEGIN SOLUTION
    t1, t2 = theta
    return np.array(
        [L1 * np.cos(t1) + L2 * np.cos(t1 + t2), L1 * np.sin(t1) + L2 * np.sin(t1 + t2)]
    )
    ### END SOLUTION


def _fk(theta, L1, L2, *, absolute=False, swap=False, lengths_swapped=False):
    t1, t2 = (float(t) for t in theta)
    t12 = t2 if absolute else t1 + t2
    if lengths_swapped:
        L1, L2 = L2, L1
    c, s = (np.sin, np.cos) if swap else (np.cos, np.sin)
    return np.array([L1 * c(t1) + L2 * c(t12), L1 * s(t1) + L2 * s(t12)])


def _fk_random(rng):
    return [
        Case(
            (rng.uniform(-np.pi, np.pi, size=2), *(float(x) for x in rng.uniform(0.3, 2, 2))),
            "random angles and links",
        )
        for _ in range(10)
    ]


PLANAR_2R_FK = Exercise(
    solution=planar_2r_fk,
    instructions=r"""
## Exercise: where is the tip of a 2R arm?

A planar 2R arm has its base (joint 1) at the origin, link 1 of length $L_1$ at the angle
$\theta_1$ from the x-axis, and link 2 of length $L_2$ at the angle $\theta_2$ **relative to
link 1** (so at $\theta_1 + \theta_2$ from the x-axis; counterclockwise is positive). Its tip is

$$p = \begin{bmatrix} L_1\cos\theta_1 + L_2\cos(\theta_1 + \theta_2) \\
L_1\sin\theta_1 + L_2\sin(\theta_1 + \theta_2) \end{bmatrix}.$$

Its C-space is the torus $T^2$ of $(\theta_1, \theta_2)$; its task space is the plane of $p$.

Write `planar_2r_fk(theta, L1, L2)`: `theta` $= (\theta_1, \theta_2)$ in radians (a numpy array
of shape (2,)), `L1` and `L2` positive floats; return $p = (x, y)$.

{{accepted}}
""",
    reference=ml.planar_2r_fk,
    output=array(2),
    cases={
        "example": one_of(
            Case((np.array([0.0, np.pi / 2]), 2.0, 1.0), "θ = (0, π/2), L1 = 2, L2 = 1"),
            Case((np.array([np.pi / 6, np.pi / 3]), 2.0, 1.0), "θ = (π/6, π/3), L1 = 2, L2 = 1"),
            Case(
                (np.array([np.pi / 4, -np.pi / 3]), 1.5, 1.0), "θ = (π/4, -π/3), L1 = 1.5, L2 = 1"
            ),
            Case(
                (np.array([-np.pi / 6, 2 * np.pi / 3]), 2.0, 0.5),
                "θ = (-π/6, 2π/3), L1 = 2, L2 = 0.5",
            ),  # fmt: skip
            Case(
                (np.array([2 * np.pi / 3, np.pi / 4]), 1.0, 1.5),
                "θ = (2π/3, π/4), L1 = 1, L2 = 1.5",
            ),  # fmt: skip
        ),
        "basic": one_of_each(
            (
                Case((np.array([0.0, 0.0]), 2.0, 1.0), "stretched along x"),
                Case((np.array([np.pi / 2, 0.0]), 1.5, 1.0), "stretched along y"),
            ),
            (
                Case((np.array([np.pi / 2, -np.pi / 2]), 2.0, 1.0), "up, then back parallel to x"),
                Case((np.array([0.0, np.pi / 2]), 1.0, 2.0), "along x, then up"),
            ),
            (
                Case((np.array([np.pi / 4, np.pi / 3]), 1.0, 1.5), "L1 < L2"),
                Case((np.array([-np.pi / 6, np.pi / 4]), 0.5, 1.2), "L1 < L2"),
            ),
            (
                Case((np.array([2.5, -1.0]), 1.2, 0.8), "second quadrant"),
                Case((np.array([-2.2, 0.7]), 1.1, 0.9), "third quadrant"),
            ),
        ),
        "random": _fk_random,
        "edge": lambda rng: [
            Case((np.array([0.3, np.pi]), 2.0, 1.0), "folded: θ2 = π"),
            Case((np.array([-7.0, 13.0]), 1.0, 2.0), "angles beyond 2π"),
            Case((np.array([1.0, 0.0]), 1e-3, 1e3), "very unequal links"),
            Case(((0.5, -0.25), 1.0, 1.0), "θ as a tuple"),
        ],
    },
    edge_text="a folded arm, angles beyond 2π, very unequal links, θ as a tuple",
    mistakes=[
        Mistake(
            "θ2 used as the absolute angle of link 2: it is relative to link 1, so link 2 points "
            "at θ1 + θ2",
            lambda t, L1, L2: _fk(t, L1, L2, absolute=True),
        ),
        Mistake(
            "θ1 - θ2 for the angle of link 2: θ2 turns counterclockwise from link 1, so link 2 "
            "points at θ1 + θ2",
            lambda t, L1, L2: _fk((t[0], -t[1]), L1, L2),
        ),
        Mistake(
            "cos and sin swapped: x uses the cosines, y the sines",
            lambda t, L1, L2: _fk(t, L1, L2, swap=True),
        ),
        Mistake(
            "L1 and L2 swapped: L1 is the link at the base",
            lambda t, L1, L2: _fk(t, L1, L2, lengths_swapped=True),
        ),
        Mistake(
            "θ converted from degrees: θ is already in radians",
            lambda t, L1, L2: _fk(np.deg2rad(t), L1, L2),
        ),
    ],
)

# -- the workspace ------------------------------------------------------------------------------


def planar_2r_workspace(L1, L2):
    """(r_min, r_max), the inner and outer radii of the workspace of the planar 2R arm with the
    links L1, L2."""
    ### BEGIN SOLUTION
    return abs(L1 - L2), L1 + L2
    ### END SOLUTION


PLANAR_2R_WORKSPACE = Exercise(
    solution=planar_2r_workspace,
    kind="derive",
    instructions=r"""
## Exercise: the workspace of a 2R arm

The workspace is the set of points the tip can reach. Without joint limits, $\theta_1$ only
turns the arm about its base, and the tip's distance from the base depends on $\theta_2$
alone, by the law of cosines: $\|p\|^2 = L_1^2 + L_2^2 + 2L_1L_2\cos\theta_2$. So the tip
reaches an annulus $r_{\min} \le \|p\| \le r_{\max}$. Derive the two radii: the smallest and
the largest distance over all $\theta_2$, for links of either order of size.

Write `planar_2r_workspace(L1, L2)`: `L1` and `L2` are positive floats, in either order of
size; return $(r_{\min}, r_{\max})$, in this order.

{{accepted}}
""",
    reference=lambda L1, L2: np.array(ml.planar_2r_workspace(L1, L2)),
    output=array(2),
    cases={
        "example": lambda rng: [Case((2.0, 1.0), "L1 = 2, L2 = 1")],
        "basic": lambda rng: [
            Case((1.5, 0.5), "L1 = 1.5, L2 = 0.5"),
            Case((0.4, 0.9), "L1 < L2"),
            Case((3.0, 2.5), "long links"),
        ],
        "random": lambda rng: [
            Case(tuple(float(x) for x in rng.uniform(0.1, 3, 2)), "random links") for _ in range(10)
        ],
        "edge": lambda rng: [
            Case((1.0, 1.0), "equal links: a disc, r_min = 0"),
            Case((0.5, 2.0), "L2 four times L1"),
            Case((1e-3, 1.0), "a tiny first link"),
            Case((2, 3), "whole-number lengths"),
        ],
    },
    edge_text="equal links (a disc), L1 < L2, a tiny link, whole-number lengths",
    mistakes=[
        Mistake(
            "the abs forgotten: r_min = |L1 - L2|, which is not L1 - L2 when L1 < L2",
            lambda L1, L2: np.array([L1 - L2, L1 + L2]),
        ),
        Mistake(
            "no hole: r_min = |L1 - L2| (the arm folded back), not 0",
            lambda L1, L2: np.array([0.0, L1 + L2]),
        ),
        Mistake(
            "the radii in the wrong order: return (r_min, r_max)",
            lambda L1, L2: np.array([L1 + L2, abs(L1 - L2)]),
        ),
        Mistake(
            "r_min = min(L1, L2): the arm folded back reaches |L1 - L2|",
            lambda L1, L2: np.array([min(L1, L2), L1 + L2]),
        ),
        Mistake(
            "squared radii: the law of cosines gives ||p||^2, take the square root",
            lambda L1, L2: np.array([(L1 - L2) ** 2, (L1 + L2) ** 2]),
        ),
    ],
)

# -- is a point in the 2R arm's workspace? ------------------------------------------------------


def planar_2r_reachable(p, L1, L2):
    """Whether the planar 2R arm with the links L1, L2 reaches the point p (2)."""
    ### BEGIN SOLUTION
    r = np.hypot(p[0], p[1])
    return bool(abs(L1 - L2) - TOLERANCE <= r <= L1 + L2 + TOLERANCE)
    ### END SOLUTION


def _reach_random(rng):
    cases = []
    for _ in range(12):
        L1, L2 = (float(x) for x in rng.uniform(0.5, 2.0, size=2))
        cases.append(Case((rng.uniform(-4, 4, size=2), L1, L2), "random point and links"))
    return cases


def _reach_edge(rng):
    return [
        Case((np.array([0.5, 0.0]), 1.0, 2.0), "L1 < L2: the hole has radius |L1 - L2|"),
        Case((np.array([0.0, 0.0]), 1.0, 1.0), "the base, equal links"),
        Case((np.array([3.0, 0.0]), 2.0, 1.0), "on the outer circle"),
        Case((np.array([0.0, -1.0]), 2.0, 1.0), "on the inner circle"),
        Case((np.array([0.0, 0.0]), 1.0, 2.0), "the base, unequal links"),
        Case((np.array([1.6, 1.2]), 1.5, 0.5), "on the outer circle, off the axes"),
        Case((np.array([1e-7, 0.0]), 0.5, 0.5), "equal links, next to the base"),
    ]


def _reach_robust(rng):
    # Between half the tolerance and the tolerance, and between it and twice it: a slack off by
    # a factor of two either way fails one of them; none lies on a multiple of the tolerance.
    return [
        Case((np.array([3.0 + 7e-7, 0.0]), 2.0, 1.0), "7e-7 beyond the outer circle: reached"),
        Case((np.array([3.0 + 1.5e-6, 0.0]), 2.0, 1.0), "1.5e-6 beyond the outer circle: not"),
        Case((np.array([0.0, 1.0 - 7e-7]), 2.0, 1.0), "7e-7 inside the inner circle: reached"),
        Case((np.array([-(1.0 - 1.5e-6), 0.0]), 1.0, 2.0), "1.5e-6 inside the inner circle: not"),
        Case((np.array([0.0, 3.0 + 5e-6]), 2.0, 1.0), "5e-6 beyond the outer circle: not"),
    ]


def _reach(p, lo, hi, strict=False, slack=TOLERANCE):
    r = float(np.hypot(p[0], p[1]))
    return bool(lo < r < hi) if strict else bool(lo - slack <= r <= hi + slack)


PLANAR_2R_REACHABLE = Exercise(
    solution=planar_2r_reachable,
    instructions=r"""
## Exercise: is a point in the 2R arm's workspace?

A planar 2R arm with link lengths $L_1$ and $L_2$, its base at the origin, reaches exactly the
points whose distance from the base lies between the arm folded and the arm stretched out:

$$|L_1 - L_2| \le \|p\| \le L_1 + L_2 .$$

The boundary circles are reachable. Allow a slack $\varepsilon$ of {{tolerance}} on both, for
rounding: $|L_1 - L_2| - \varepsilon \le \|p\| \le L_1 + L_2 + \varepsilon$ (no case lies on
the edge of the slack itself). You may call your `planar_2r_workspace`.

Write `planar_2r_reachable(p, L1, L2)`: `p` is a point (a numpy array of shape (2,)), `L1` and
`L2` positive floats; return whether the arm reaches `p`.

{{accepted}}
""",
    reference=lambda p, L1, L2: ml.planar_2r_reachable(p, L1, L2, TOLERANCE),
    output=BOOL,
    cases={
        "example": lambda rng: [
            Case((np.array([2.5, 0.0]), 2.0, 1.0), "L1 = 2, L2 = 1: inside the annulus")
        ],
        "basic": lambda rng: [
            Case((np.array([0.5, 0.0]), 2.0, 1.0), "in the hole r < |L1 - L2|"),
            Case((np.array([0, 3.1]), 2.0, 1.0), "beyond L1 + L2"),
            Case((np.array([-1.2, -1.5]), 1.5, 1.0), "inside, third quadrant"),
            Case((np.array([0.2, 0.1]), 1.0, 1.0), "equal links reach near the base"),
        ],
        "random": _reach_random,
        "edge": _reach_edge,
        "robust": _reach_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="L1 < L2, the base, points on the boundary circles",
    robust_text="points a few 1e-7 inside the slack beyond a boundary circle, and a few 1e-6 "
    "outside it",
    tolerance=TOLERANCE,
    mistakes=[
        Mistake(
            "the abs forgotten: the inner radius is |L1 - L2|, also when L1 < L2",
            lambda p, L1, L2: _reach(p, L1 - L2, L1 + L2),
        ),
        Mistake(
            "the hole forgotten: points closer than |L1 - L2| to the base are out of reach",
            lambda p, L1, L2: _reach(p, 0.0, L1 + L2),
        ),
        Mistake(
            "strict inequalities: the boundary circles are reachable (arm stretched out or "
            "folded), use <=",
            lambda p, L1, L2: _reach(p, abs(L1 - L2), L1 + L2, True),
        ),
        Mistake(
            "no slack: allow TOLERANCE = 1e-6 beyond both circles for rounding",
            lambda p, L1, L2: _reach(p, abs(L1 - L2), L1 + L2, slack=0.0),
        ),
        Mistake(
            "a looser slack than stated: allow exactly TOLERANCE = 1e-6 beyond the circles",
            lambda p, L1, L2: _reach(p, abs(L1 - L2), L1 + L2, slack=1e-5),
        ),
        Mistake(
            "the slack only on the outer circle: allow it on the inner circle too",
            lambda p, L1, L2: bool(abs(L1 - L2) <= np.hypot(p[0], p[1]) <= L1 + L2 + TOLERANCE),
        ),
        Mistake(
            "the squared distance compared with the radii: compare sqrt(x^2 + y^2), or "
            "x^2 + y^2 with the squared radii",
            lambda p, L1, L2: _reach(np.array([p[0] ** 2 + p[1] ** 2, 0.0]), abs(L1 - L2), L1 + L2),
        ),
    ],
)

# -- inverse kinematics: both elbows ------------------------------------------------------------


def planar_2r_ik(p, L1, L2):
    """Both joint-angle solutions (theta1, theta2), radians, of the planar 2R arm with the links
    L1, L2 reaching p (2), as the rows of a 2x2 array: theta2 >= 0 first, theta2 <= 0 second."""
    ### BEGIN SOLUTION
    x, y = p
    c2 = np.clip((x * x + y * y - L1**2 - L2**2) / (2 * L1 * L2), -1.0, 1.0)
    rows = []
    for t2 in (np.arccos(c2), -np.arccos(c2)):
        t1 = np.arctan2(y, x) - np.arctan2(L2 * np.sin(t2), L1 + L2 * np.cos(t2))
        rows.append([t1, t2])
    return np.array(rows)
    ### END SOLUTION


def _ik_reference(p, L1, L2):
    theta_pos, theta_neg = ml.planar_2r_ik(p, L1, L2, TOLERANCE)
    return np.array([theta_pos, theta_neg])


def _ik(p, L1, L2, *, order=1, sign=-1.0, atan=False, law=False):
    x, y = (float(c) for c in p)
    num = (x * x + y * y - L1**2 - L2**2) if not law else (x * x + y * y + L1**2 - L2**2)
    c2 = np.clip(num / (2 * L1 * L2), -1.0, 1.0)
    rows = []
    for t2 in (np.arccos(c2), -np.arccos(c2))[::order]:
        to_p = np.arctan(y / x) if atan else np.arctan2(y, x)
        rows.append([to_p + sign * np.arctan2(L2 * np.sin(t2), L1 + L2 * np.cos(t2)), t2])
    return np.array(rows)


def _ik_random(rng):
    cases = []
    for _ in range(10):
        L1, L2 = (float(x) for x in rng.uniform(0.5, 2.0, size=2))
        r = rng.uniform(abs(L1 - L2) + 0.05, L1 + L2 - 0.05)
        a = rng.uniform(-np.pi, np.pi)
        cases.append(Case((r * np.array([np.cos(a), np.sin(a)]), L1, L2), "random reachable"))
    return cases


def _ik_robust(rng):
    a = 2.2
    return [
        Case(
            ((3.0 + 5e-7) * np.array([np.cos(a), np.sin(a)]), 2.0, 1.0),
            "5e-7 beyond the outer circle (within the tolerance): clip cos θ2 to 1",
        ),
        Case(
            (ml.planar_2r_fk([-3.0, 0.0], 0.7, 0.3), 0.7, 0.3),
            "stretched out: rounding puts cos θ2 just above 1",
        ),
        Case(
            (np.array([0.0, -1.0 + 5e-7]), 2.0, 1.0),
            "5e-7 inside the inner circle: clip cos θ2 to -1",
        ),
    ]


def _ik_edge(rng):
    return [
        Case((np.array([3.0, 0.0]), 2.0, 1.0), "on the outer circle: the two solutions coincide"),
        Case((np.array([-1.5, 0.0]), 1.0, 1.0), "on the negative x-axis"),
        Case((np.array([-0.5, -1.2]), 0.6, 1.4), "third quadrant, L1 < L2"),
        Case((np.array([1e-3, 1.5]), 1.0, 1.0), "x close to 0"),
    ]


PLANAR_2R_IK = Exercise(
    solution=planar_2r_ik,
    instructions=r"""
## Exercise: both inverse-kinematics solutions of a 2R arm

Inside its workspace the 2R arm reaches each point $p = (x, y)$ with two configurations, one
with the elbow bent each way; on the boundary circles the two coincide. From the law of
cosines, and then the angle of $p$ minus the angle at which $p$ is seen from link 1:

$$\cos\theta_2 = \frac{x^2 + y^2 - L_1^2 - L_2^2}{2L_1L_2}, \qquad
\theta_2 = \pm\arccos(\cos\theta_2), \qquad
\theta_1 = \operatorname{atan2}(y, x) - \operatorname{atan2}(L_2\sin\theta_2,\ L_1 + L_2\cos\theta_2).$$

`p` comes within {{tolerance}} of the workspace (it may lie up to that far outside a boundary
circle, or have $\cos\theta_2$ a rounding beyond $\pm 1$): clip $\cos\theta_2$ into $[-1, 1]$
before `np.arccos`. $p \ne 0$.

Write `planar_2r_ik(p, L1, L2)`: `p` is a numpy array of shape (2,), `L1` and `L2` positive
floats; return the two solutions as the rows of a 2×2 array: first $(\theta_1, \theta_2)$ with
$\theta_2 \ge 0$, then the one with $\theta_2 \le 0$. You may check each row with your
`planar_2r_fk`.

{{accepted}}
""",
    reference=_ik_reference,
    output=array(2, 2),
    equivalent=angles_equal,
    compared="Angles that differ by whole turns ($2\\pi k$) are the same configuration: the "
    "difference is taken up to whole turns before it is compared.",
    cases={
        "example": one_of(
            Case((np.array([2.0, 1.0]), 2.0, 1.0), "p = (2, 1), L1 = 2, L2 = 1"),
            Case((np.array([1.5, 1.2]), 2.0, 1.0), "p = (1.5, 1.2), L1 = 2, L2 = 1"),
            Case((np.array([-1.0, 2.0]), 2.0, 1.5), "p = (-1, 2), L1 = 2, L2 = 1.5"),
            Case((np.array([0.5, -1.8]), 1.5, 1.0), "p = (0.5, -1.8), L1 = 1.5, L2 = 1"),
            Case((np.array([-1.2, -0.9]), 1.0, 1.0), "p = (-1.2, -0.9), L1 = 1, L2 = 1"),
        ),
        "basic": lambda rng: [
            Case((np.array([1.0, 1.0]), 1.0, 1.0), "p = (1, 1), equal links"),
            Case((np.array([-0.5, 1.5]), 1.2, 0.9), "second quadrant"),
            Case((np.array([0.3, -1.1]), 0.8, 0.7), "below the x-axis"),
        ],
        "random": _ik_random,
        "edge": _ik_edge,
        "robust": _ik_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="a point on the outer circle, the negative x-axis, the third quadrant with "
    "L1 < L2, x close to 0",
    robust_text="points within the tolerance outside a boundary circle, and a stretched-out arm "
    "whose rounded cos θ2 lies just beyond 1: clip before np.arccos",
    tolerance=TOLERANCE,
    mistakes=[
        Mistake(
            "the rows in the wrong order: first the solution with θ2 >= 0, then θ2 <= 0",
            lambda p, L1, L2: _ik(p, L1, L2, order=-1),
        ),
        Mistake(
            "the sign in θ1: θ1 = atan2(y, x) - atan2(L2 sin θ2, L1 + L2 cos θ2), minus",
            lambda p, L1, L2: _ik(p, L1, L2, sign=1.0),
        ),
        Mistake(
            "np.arctan(y / x) for the angle of p: it loses the quadrant, use np.arctan2(y, x)",
            lambda p, L1, L2: _ik(p, L1, L2, atan=True),
        ),
        Mistake(
            "the law of cosines with a wrong sign: cos θ2 = (x^2 + y^2 - L1^2 - L2^2) / (2 L1 L2)",
            lambda p, L1, L2: _ik(p, L1, L2, law=True),
        ),
        Mistake(
            "each row as (θ2, θ1): a row is (θ1, θ2)",
            lambda p, L1, L2: _ik(p, L1, L2)[:, ::-1],
        ),
        Mistake(
            "the same θ1 for both solutions: each elbow has its own θ1",
            lambda p, L1, L2: (lambda a: np.array([a[0], [a[0][0], a[1][1]]]))(_ik(p, L1, L2)),
        ),
    ],
)

# -- which task space fits a task? --------------------------------------------------------------

#: The task space of each task the instructions describe.
#: Each task the instructions may list: its text and its task space. A student of a class gets
#: one task of each slot below (the shared release the first of each), so that two students'
#: lists differ while testing the same ideas.
_TASKS = {
    "whiteboard": ("writing a word on a whiteboard with a round-tipped marker", "R^2"),
    "plotter": ("a pen plotter drawing a map on a flat sheet with a round-tipped pen", "R^2"),
    "peg in hole": (
        "inserting a square peg into a tight square hole of a block fixed somewhere in the cell",
        "R^3 x SO(3)",
    ),
    "key in lock": (
        "inserting a flat key into the keyway of a lock fixed somewhere in the cell",
        "R^3 x SO(3)",
    ),
    "laser": (
        "aiming a laser pointer on a mount fixed in place so that its round beam hits a star",
        "S^2",
    ),
    "searchlight": (
        "turning a searchlight on top of a fixed tower so that its round beam lights a boat",
        "S^2",
    ),
    "tabletop part": (
        "pushing a flat, irregular part across a table until it covers its outline drawn there",
        "R^2 x S^1",
    ),
    "parking robot": (
        "parking a wheeled robot in a marked box on a flat floor, its front toward the wall",
        "R^2 x S^1",
    ),
    "spot welding": (
        "a spot weld at a given point of a car body (the gun's tip makes the same round weld "
        "whatever the gun's angle)",
        "R^3",
    ),
    "glue dot": (
        "a glue gun placing a dot at a given point of a box (the dot comes out the same "
        "whatever the gun's angle)",
        "R^3",
    ),
    "spray nozzle": (
        "painting a stripe from a nozzle held at a given point, its round spray cone along a "
        "given line",
        "R^3 x S^2",
    ),
    "drill": ("drilling a hole into a plate at a given point, along a given line", "R^3 x S^2"),
    "camera": (
        "a camera on a gimbal at a fixed point, framing a tower upright in its rectangular image",
        "SO(3)",
    ),
    "sky camera": (
        "a camera on a telescope's mount at a fixed point, framing a galaxy along the long side "
        "of its rectangular image",
        "SO(3)",
    ),
    "2R pen": ("a planar 2R arm drawing with a round-tipped pen on a sheet under it", "R^2"),
    "2R suction cup": (
        "a planar 2R arm moving parallel to a tray, bringing a round suction cup over coins on it",
        "R^2",
    ),
    "screwdriver": (
        "driving a screw into a threaded hole with a screwdriver, until it is a given number "
        "of turns deep",
        "R^3 x SO(3)",
    ),
    "socket wrench": (
        "tightening a nut with a socket wrench, turning it to a given angle past snug",
        "R^3 x SO(3)",
    ),
    "stove knobs": (
        "setting the two knobs of a stove, each to a given mark (they turn freely all the way "
        "round, without stops)",
        "T^2",
    ),
    "radio dials": (
        "setting the two dials of a radio, each to a given mark (they turn freely all the way "
        "round, without stops)",
        "T^2",
    ),
}
_TASK_SPACES = {task: space for task, (_, space) in _TASKS.items()}
#: The slots of each part: a student gets one task of each.
_SLOTS = {
    "example": (("whiteboard", "plotter"),),
    "basic": (
        ("peg in hole", "key in lock"),
        ("laser", "searchlight"),
        ("tabletop part", "parking robot"),
        ("spot welding", "glue dot"),
    ),
    "edge": (
        ("spray nozzle", "drill"),
        ("camera", "sky camera"),
        ("2R pen", "2R suction cup"),
        ("screwdriver", "socket wrench"),
        ("stove knobs", "radio dials"),
    ),
}


def task_space(task):
    """The task space of task, one of the tasks named in the instructions, as one of the strings
    they list."""
    ### BEGIN SOLUTION
    return {
        "whiteboard": "R^2",
        "plotter": "R^2",
        "peg in hole": "R^3 x SO(3)",
        "key in lock": "R^3 x SO(3)",
        "laser": "S^2",
        "searchlight": "S^2",
        "tabletop part": "R^2 x S^1",
        "parking robot": "R^2 x S^1",
        "spot welding": "R^3",
        "glue dot": "R^3",
        "spray nozzle": "R^3 x S^2",
        "drill": "R^3 x S^2",
        "camera": "SO(3)",
        "sky camera": "SO(3)",
        "2R pen": "R^2",
        "2R suction cup": "R^2",
        "screwdriver": "R^3 x SO(3)",
        "socket wrench": "R^3 x SO(3)",
        "stove knobs": "T^2",
        "radio dials": "T^2",
    }[task]
    ### END SOLUTION


def _slotted(part: str):
    """The cases of ``part``: one task of each of its slots (the first in the shared release)."""
    return lambda rng: [Case((t,), f"the {t}") for t in (pick(rng, s) for s in _SLOTS[part])]


def _task_list(drawn) -> str:
    """The tasks a student's text lists: theirs, in the order of the parts."""
    lines = []
    for part in ("example", "basic", "edge"):
        for case in drawn[part]:
            (task,) = case.args
            shown = f' (the worked example: `"{_TASK_SPACES[task]}"`)' if part == "example" else ""
            lines.append(f'- `"{task}"`: {_TASKS[task][0]}{shown};')
    return "\n".join(lines)[:-1] + "."


def _misfit(**wrong):
    """A misconception: the wrong answer it gives for some tasks, the right one elsewhere."""
    return lambda task: wrong.get(task.replace(" ", "_"), _TASK_SPACES[task])


TASK_SPACE = Exercise(
    solution=task_space,
    kind="choose",
    instructions=r"""
## Exercise: which task space fits the task?

The task space is the space in which a task is naturally described: only what the task
needs, whatever robot does it (its C-space is another matter). The options: $\mathbb{R}^2$ a
point of a plane, $\mathbb{R}^3$ a point in space, $S^1$ an angle, $S^2$ a direction in space,
$SO(3)$ an orientation, $T^2$ two angles, and products of these written with `" x "`.

{{items}}

Write `task_space(task)`: `task` is one of the names above (in a class, another student's list
may hold other tasks: answer those of your own notebook); return one of `"R^2"`, `"R^3"`,
`"S^2"`, `"SO(3)"`, `"T^2"`, `"R^2 x S^1"`, `"R^3 x S^2"`, `"R^3 x SO(3)"`.

{{accepted}}
""",
    reference=lambda task: _TASK_SPACES[task],
    output=choice("R^2", "R^3", "S^2", "SO(3)", "T^2", "R^2 x S^1", "R^3 x S^2", "R^3 x SO(3)"),
    cases={part: _slotted(part) for part in _SLOTS},
    drawn=tuple(_SLOTS),
    listed=_task_list,
    points={"example": 1, "basic": 2, "edge": 3},
    edge_text="a direction without the turn about it, an orientation without a position, a task "
    "done by a 2R arm, a turn that is the task itself, two angles",
    compared="It is compared as a string: the spelling must be exactly one of those above.",
    mistakes=[
        Mistake(
            "the robot's C-space given instead of the task's: the task space describes what "
            "the task needs of the tool (where the pen's tip is), not the arm's joints",
            _misfit(**{"2R_pen": "T^2", "2R_suction_cup": "T^2"}),
        ),
        Mistake(
            "an orientation the task does not need: the task space holds only what the task "
            "asks for (a tip on a board, a point in space, a direction)",
            _misfit(
                whiteboard="R^2 x S^1",
                plotter="R^2 x S^1",
                spot_welding="R^3 x SO(3)",
                glue_dot="R^3 x SO(3)",
                laser="SO(3)",
                searchlight="SO(3)",
                spray_nozzle="R^3 x SO(3)",
                drill="R^3 x SO(3)",
            ),
        ),
        Mistake(
            "a position the task does not need: the mount (or the gimbal) stays where it is, "
            "so only the direction (or the orientation) is the task",
            _misfit(
                laser="R^3 x S^2",
                searchlight="R^3 x S^2",
                camera="R^3 x SO(3)",
                sky_camera="R^3 x SO(3)",
            ),
        ),
        Mistake(
            "the turn about an axis forgotten: where that turn matters (the image's roll, the "
            "screw driven, the peg's square) the task needs the whole orientation, not only "
            "a direction",
            _misfit(
                camera="S^2",
                sky_camera="S^2",
                screwdriver="R^3 x S^2",
                socket_wrench="R^3 x S^2",
                peg_in_hole="R^3 x S^2",
                key_in_lock="R^3 x S^2",
            ),
        ),
        Mistake(
            "the orientation forgotten: the task gives an angle or an orientation as well as "
            "the position",
            _misfit(
                peg_in_hole="R^3",
                key_in_lock="R^3",
                tabletop_part="R^2",
                parking_robot="R^2",
                screwdriver="R^3",
                socket_wrench="R^3",
                spray_nozzle="R^3",
                drill="R^3",
            ),
        ),
        Mistake(
            "two angles taken for a point of a plane: a knob that turns freely comes back to "
            "its mark after a full turn, which a point moving along a line never does",
            _misfit(stove_knobs="R^2", radio_dials="R^2"),
        ),
        Mistake(
            "two angles taken for a direction in space: two knobs that each turn freely give "
            "a setting for every pair of angles, a torus, not the sphere S^2",
            _misfit(stove_knobs="S^2", radio_dials="S^2"),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.4-workspace",
    notebook="workspace",
    intro=r"""
# 1.4 Task space and workspace

The workspace is the set of configurations the end-effector can reach; it is distinct from the
C-space (two joint angles for a 2R arm) and from the task space. For a planar 2R arm it is an
annulus. The tasks build on one another: a later one may call your functions from earlier ones.
""",
    exercises=(
        PLANAR_2R_FK,
        PLANAR_2R_WORKSPACE,
        PLANAR_2R_REACHABLE,
        PLANAR_2R_IK,
        TASK_SPACE,
    ),
    setup=SETUP_WITH_TOLERANCE,
)
