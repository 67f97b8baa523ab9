"""1.4 Task space and workspace: the planar 2R arm's workspace."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ..grading.harness import BOOL, Case, Exercise, Mistake
from . import SETUP_WITH_TOLERANCE, Assignment

# -- is a point in the 2R arm's workspace? ------------------------------------------------------


def planar_2r_reachable(p, L1, L2):
    """Whether the planar 2R arm with links L1, L2 reaches the point p."""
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
    ]


def _reach(p, lo, hi, strict=False):
    r = float(np.hypot(p[0], p[1]))
    return bool(lo < r < hi) if strict else bool(lo - TOLERANCE <= r <= hi + TOLERANCE)


PLANAR_2R_REACHABLE = Exercise(
    solution=planar_2r_reachable,
    instructions=r"""
## Exercise: is a point in the 2R arm's workspace?

A planar 2R arm with link lengths $L_1$ and $L_2$, its base at the origin, reaches exactly the
points whose distance from the base lies between the arm folded and the arm stretched out:

$$|L_1 - L_2| \le \|p\| \le L_1 + L_2 .$$

The boundary circles are reachable. Allow a slack $\varepsilon$ of {{tolerance}} on both, for
rounding: $|L_1 - L_2| - \varepsilon \le \|p\| \le L_1 + L_2 + \varepsilon$.

Write `planar_2r_reachable(p, L1, L2)`: `p` is a point (a numpy array of shape (2,)), `L1` and
`L2` positive floats; return `True` or `False`.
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
    },
    edge_text="L1 < L2, the base, points on the boundary circles",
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
            "the squared distance compared with the radii: compare sqrt(x^2 + y^2), or "
            "x^2 + y^2 with the squared radii",
            lambda p, L1, L2: _reach(np.array([p[0] ** 2 + p[1] ** 2, 0.0]), abs(L1 - L2), L1 + L2),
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
annulus.
""",
    exercises=(PLANAR_2R_REACHABLE,),
    setup=SETUP_WITH_TOLERANCE,
)
