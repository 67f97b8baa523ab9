"""Checks of section 1.1: Grübler's formula."""

from __future__ import annotations

import numpy as np

from modernrobotics_lib.dof import grubler as _grubler
from ._harness import COUNT, Case, Exercise, Mistake


def _reference(m, N, joint_freedoms):
    return _grubler(m, N, list(joint_freedoms))


def _example():
    return [Case((3, 4, [1, 1, 1, 1]), "four-bar linkage")]


def _basic():
    return [
        Case((3, 4, [1, 1, 1]), "planar 3R serial arm"),
        Case((3, 5, [1, 1, 1, 1, 1]), "five-bar linkage"),
        Case((3, 6, [1] * 7), "Stephenson six-bar"),
        Case((6, 14, [2, 1, 3] * 6), "Stewart-Gough platform, 6 UPS legs"),
        Case((6, 14, [3, 1, 3] * 6), "Stewart-Gough platform, 6 SPS legs"),
        Case((6, 17, [1] * 9 + [3] * 12), "Delta robot"),
    ]


def _random():
    rng = np.random.default_rng(11)
    cases = []
    for _ in range(12):
        m = int(rng.choice([3, 6]))
        N = int(rng.integers(2, 12))
        J = int(rng.integers(N - 1, 2 * N))  # from a serial chain to an overconstrained one
        freedoms = [int(f) for f in rng.integers(1, m, size=J)]
        cases.append(Case((m, N, freedoms), f"{'planar' if m == 3 else 'spatial'}, random"))
    return cases


def _edge():
    return [
        Case((3, 3, [1, 1, 1]), "three links pinned in a triangle: a structure, dof 0"),
        Case((3, 5, [1] * 8), "overconstrained planar truss: a negative count"),
        Case((6, 4, [1, 1, 1, 1]), "a four-bar counted as spatial: a negative count"),
        Case((3, 2, []), "one free planar body, no joints"),
        Case((6, 2, []), "one free spatial body, no joints"),
        Case((3, 1, []), "the ground alone"),
        Case((6, 7, (1, 1, 1, 1, 1, 1)), "spatial 6R arm, freedoms as a tuple"),
        Case((np.int64(3), np.int64(4), np.array([1, 1, 1, 2])),
             "numpy integers and a numpy array of freedoms"),
    ]


def _m_swapped(m, N, f):
    other = 6 if m == 3 else 3
    return other * (N - 1 - len(f)) + sum(f)


GRUBLER = Exercise(
    name="grubler",
    params=("m", "N", "joint_freedoms"),
    reference=_reference,
    output=COUNT,
    parts={"example": _example, "basic": _basic, "random": _random, "edge": _edge},
    mistakes=[
        Mistake("the ground link forgotten: you used m(N - J) + sum f_i; N already counts the "
                "ground, which cannot move, so the bodies contribute m(N - 1)",
                lambda m, N, f: m * (N - len(f)) + sum(f)),
        Mistake("m = 6 for a planar mechanism (or m = 3 for a spatial one): use the m you are "
                "given, 3 for planar and 6 for spatial", _m_swapped),
        Mistake("the freedoms subtracted: the joints give sum f_i back, "
                "dof = m(N - 1 - J) + sum f_i", lambda m, N, f: m * (N - 1 - len(f)) - sum(f)),
        Mistake("the joint freedoms used as constraints: each joint removes c_i = m - f_i, "
                "not f_i", lambda m, N, f: m * (N - 1) - sum(f)),
        Mistake("sum f_i left out: dof = m(N - 1 - J) + sum f_i",
                lambda m, N, f: m * (N - 1 - len(f))),
        Mistake("a negative count clipped to 0: Grübler's formula can be negative "
                "(an overconstrained structure); return it as it is",
                lambda m, N, f: max(0, m * (N - 1 - len(f)) + sum(f))),
    ],
)
