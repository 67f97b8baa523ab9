"""1.1 Degrees of freedom: Grübler's formula."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.harness import COUNT, Case, Exercise, Mistake
from . import Assignment

# -- Grübler's formula --------------------------------------------------------------------------


def grubler(m, N, joint_freedoms):
    """Degrees of freedom of a mechanism by Grübler's formula."""
    ### BEGIN SOLUTION
    J = len(joint_freedoms)
    return m * (N - 1 - J) + sum(joint_freedoms)
    ### END SOLUTION


def _grubler_random(rng):
    cases = []
    for _ in range(12):
        m = int(rng.choice([3, 6]))
        N = int(rng.integers(2, 12))
        J = int(rng.integers(N - 1, 2 * N))  # from a serial chain to an overconstrained one
        freedoms = [int(f) for f in rng.integers(1, m, size=J)]
        cases.append(Case((m, N, freedoms), f"{'planar' if m == 3 else 'spatial'}, random"))
    return cases


def _grubler_edge(rng):
    return [
        Case((3, 3, [1, 1, 1]), "three links pinned in a triangle: a structure, dof 0"),
        Case((3, 5, [1] * 8), "overconstrained planar truss: a negative count"),
        Case((6, 4, [1, 1, 1, 1]), "a four-bar counted as spatial: a negative count"),
        Case((3, 2, []), "one free planar body, no joints"),
        Case((6, 2, []), "one free spatial body, no joints"),
        Case((3, 1, []), "the ground alone"),
        Case((6, 7, (1, 1, 1, 1, 1, 1)), "spatial 6R arm, freedoms as a tuple"),
        Case(
            (np.int64(3), np.int64(4), np.array([1, 1, 1, 2])),
            "numpy integers and a numpy array of freedoms",
        ),
    ]


def _m_swapped(m, N, f):
    other = 6 if m == 3 else 3
    return other * (N - 1 - len(f)) + sum(f)


GRUBLER = Exercise(
    solution=grubler,
    instructions=r"""
## Exercise: Grübler's formula

A mechanism has $N$ links **counting the ground** and $J$ joints, each joining exactly two
links. Joint $i$ allows $f_i$ freedoms, so it removes $c_i = m - f_i$ of the freedoms two
unconnected bodies would have, where $m = 3$ for a planar mechanism and $m = 6$ for a spatial
one. The $N - 1$ moving links have $m(N - 1)$ freedoms before the joints are added, so

$$\text{dof} = m(N - 1) - \sum_{i=1}^{J} (m - f_i) = m(N - 1 - J) + \sum_{i=1}^{J} f_i .$$

The formula assumes that the joint constraints are independent. A result of zero or less means a
structure; a negative count (an overconstrained structure) is returned as it is.

Write `grubler(m, N, joint_freedoms)`:

- `m` is 3 (planar) or 6 (spatial), `N` the number of links including the ground;
- `joint_freedoms` is a sequence (a list, a tuple or a numpy array) of the $f_i$; $J$ is its
  length and may be 0;
- return the dof as a number, e.g. `grubler(3, 4, [1, 1, 1, 1])` is 1 for a four-bar linkage.
""",
    reference=ml.grubler,
    output=COUNT,
    cases={
        "example": lambda rng: [Case((3, 4, [1, 1, 1, 1]), "four-bar linkage")],
        "basic": lambda rng: [
            Case((3, 4, [1, 1, 1]), "planar 3R serial arm"),
            Case((3, 5, [1, 1, 1, 1, 1]), "five-bar linkage"),
            Case((3, 6, [1] * 7), "Stephenson six-bar"),
            Case((6, 14, [2, 1, 3] * 6), "Stewart-Gough platform, 6 UPS legs"),
            Case((6, 14, [3, 1, 3] * 6), "Stewart-Gough platform, 6 SPS legs"),
            Case((6, 17, [1] * 9 + [3] * 12), "Delta robot"),
        ],
        "random": _grubler_random,
        "edge": _grubler_edge,
    },
    edge_text="structures, overconstrained mechanisms (negative counts), no joints, planar "
    "against spatial, numpy inputs",
    mistakes=[
        Mistake(
            "the ground link forgotten: you used m(N - J) + sum f_i; N already counts the "
            "ground, which cannot move, so the bodies contribute m(N - 1)",
            lambda m, N, f: m * (N - len(f)) + sum(f),
        ),
        Mistake(
            "m = 6 for a planar mechanism (or m = 3 for a spatial one): use the m you are "
            "given, 3 for planar and 6 for spatial",
            _m_swapped,
        ),
        Mistake(
            "the freedoms subtracted: the joints give sum f_i back, dof = m(N - 1 - J) + sum f_i",
            lambda m, N, f: m * (N - 1 - len(f)) - sum(f),
        ),
        Mistake(
            "the joint freedoms used as constraints: each joint removes c_i = m - f_i, not f_i",
            lambda m, N, f: m * (N - 1) - sum(f),
        ),
        Mistake(
            "sum f_i left out: dof = m(N - 1 - J) + sum f_i",
            lambda m, N, f: m * (N - 1 - len(f)),
        ),
        Mistake(
            "a negative count clipped to 0: Grübler's formula can be negative "
            "(an overconstrained structure); return it as it is",
            lambda m, N, f: max(0, m * (N - 1 - len(f)) + sum(f)),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.1-degrees-of-freedom",
    notebook="degrees_of_freedom",
    intro=r"""
# 1.1 Degrees of freedom: Grübler's formula

The degrees of freedom (dof) of a robot are the dimension of its configuration space: the
number of real numbers needed to specify where every one of its points is. For a mechanism of
rigid links joined by joints the count follows from Grübler's formula.
""",
    exercises=(GRUBLER,),
)
