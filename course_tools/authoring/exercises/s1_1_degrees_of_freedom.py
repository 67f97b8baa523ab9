"""1.1 Degrees of freedom: a rigid body's dof, Grübler's formula from freedoms and from joint
letters, and counting the links and joints of described mechanisms."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib.plotting.mechanisms import plot_linkage

from ...checking.model import COUNT, Case, Exercise, Mistake, array, choice
from ..cases import named_cases
from . import Assignment

# -- the dof of a rigid body --------------------------------------------------------------------


def rigid_body_dof(n):
    """The dof of a rigid body in n-dimensional space (n, a whole number >= 1), a whole number."""
    ### BEGIN SOLUTION
    return n + n * (n - 1) // 2
    ### END SOLUTION


RIGID_BODY_DOF = Exercise(
    solution=rigid_body_dof,
    instructions=r"""
## Exercise: the dof of a rigid body in $n$ dimensions

A rigid body in the plane has 3 dof ($x$, $y$ and one angle), in space 6 (three linear, three
angular: roll, pitch and yaw). In $n$-dimensional space the position of one of its points
takes $n$ numbers, and its orientation one angle per *pair* of coordinate axes (a rotation
turns one axis towards another): $n(n - 1)/2$ of them.

Write `rigid_body_dof(n)`: `n` is a whole number, $n \ge 1$; return the dof of a rigid body in
$n$-dimensional space, e.g. `rigid_body_dof(3)` is 6.

{{accepted}}
""",
    reference=ml.rigid_body_dof,
    output=COUNT,
    cases={
        "example": lambda rng: [Case((3,), "a rigid body in space")],
        "basic": lambda rng: [
            Case((2,), "a rigid body in the plane"),
            Case((1,), "a body on a line: it can only slide"),
        ],
        "random": lambda rng: [
            Case((int(n),), "random dimension") for n in rng.integers(4, 40, size=10)
        ],
        "edge": lambda rng: [
            Case((4,), "four dimensions: 6 planes of rotation"),
            Case((100,), "a large dimension"),
            Case((np.int64(5),), "n as a numpy integer"),
        ],
    },
    edge_text="n = 4, a large n, n as a numpy integer",
    mistakes=[
        Mistake(
            "the pairs of axes counted twice: there are n(n - 1)/2 planes of rotation, "
            "not n(n - 1)",
            lambda n: n + n * (n - 1),
        ),
        Mistake(
            "as many angles as axes (3 + 3 holds only for n = 3): the angles are one per pair "
            "of axes, n(n - 1)/2",
            lambda n: 2 * n,
        ),
        Mistake(
            "only the angular freedoms: add the n linear ones, dof = n + n(n - 1)/2",
            lambda n: n * (n - 1) // 2,
        ),
        Mistake(
            "only the linear freedoms: add the n(n - 1)/2 angular ones",
            lambda n: n,
        ),
        Mistake(
            "n^2 freedoms (the entries of an n×n rotation matrix are not independent): "
            "dof = n + n(n - 1)/2",
            lambda n: n * n,
        ),
    ],
)

# -- Grübler's formula --------------------------------------------------------------------------


def grubler(m, N, joint_freedoms):
    """The dof by Grübler's formula, a whole number, of a mechanism: m, 3 (planar) or 6
    (spatial); N, its number of links, the ground included; joint_freedoms, the f_i of its joints
    (a sequence, maybe empty)."""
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
        Case((3, 5, [1] * 6), "the parallelogram linkage: Grübler gives 0 (it moves: dependent)"),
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

The formula assumes that the joint constraints are **independent**. When they are, a result of
0 means a structure that cannot move, and a negative result an overconstrained structure. When
some constraints repeat others, the count is only a lower bound: the course's parallelogram
linkage (ground, coupler and three equal parallel cranks, $N = 5$, $J = 6$) counts 0, yet it
moves with 1 dof. Either way, return the formula's value as it is, negative or not.

Write `grubler(m, N, joint_freedoms)`:

- `m` is 3 (planar) or 6 (spatial), `N` the number of links including the ground;
- `joint_freedoms` is a sequence (a list, a tuple or a numpy array) of the $f_i$; $J$ is its
  length and may be 0;
- return the dof, e.g. `grubler(3, 4, [1, 1, 1, 1])` is 1 for a four-bar linkage.

{{accepted}}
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
    edge_text="structures, overconstrained mechanisms (negative counts), the parallelogram, no "
    "joints, planar against spatial, numpy inputs",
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
        Mistake(
            "the absolute value of a negative count: a negative count says the mechanism is "
            "overconstrained; return it as it is",
            lambda m, N, f: abs(m * (N - 1 - len(f)) + sum(f)),
        ),
    ],
)

# -- Grübler's formula from joint letters -------------------------------------------------------

#: The freedoms f of the joints of the course's table (the mistakes change entries of it).
_F = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}


def grubler_from_joints(m, N, joints):
    """The dof by Grübler's formula, a whole number: m and N as in grubler; joints, one
    upper-case letter per joint (a string such as "RRRP", or a list)."""
    ### BEGIN SOLUTION
    freedoms = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    f = [freedoms[j] for j in joints]
    return m * (N - 1 - len(f)) + sum(f)
    ### END SOLUTION


def _with(m, N, joints, **table):
    f = {**_F, **table}
    return m * (N - 1 - len(joints)) + sum(f[j] for j in joints)


def _joints_random(rng):
    cases = []
    for _ in range(12):
        m = int(rng.choice([3, 6]))
        letters = "RP" if m == 3 else "RPHCUS"
        N = int(rng.integers(2, 10))
        J = int(rng.integers(N - 1, 2 * N))
        joints = "".join(rng.choice(list(letters), size=J))
        cases.append(Case((m, N, joints), f"{'planar' if m == 3 else 'spatial'}, random"))
    return cases


GRUBLER_FROM_JOINTS = Exercise(
    solution=grubler_from_joints,
    instructions=r"""
## Exercise: Grübler's formula from the joint types

Mechanisms are usually described by their joints, one letter each. The freedoms $f$ of the
common joints (and the constraints $c = m - f$ each one places between two bodies):

| joint | letter | $f$ | $c$, planar ($m = 3$) | $c$, spatial ($m = 6$) |
|---|---|---|---|---|
| revolute | R | 1 | 2 | 5 |
| prismatic | P | 1 | 2 | 5 |
| helical | H | 1 | – | 5 |
| cylindrical | C | 2 | – | 4 |
| universal | U | 2 | – | 4 |
| spherical | S | 3 | – | 3 |

Write `grubler_from_joints(m, N, joints)`: `m` and `N` as in `grubler`; `joints` is a string of
the joints' upper-case letters, one per joint (e.g. `"RRRP"` for a slider-crank, `""` for no
joint), or a list of such letters (`["U", "P", "S"]`); a planar mechanism ($m = 3$) has only R
and P joints. Return the dof by Grübler's formula, e.g. `grubler_from_joints(3, 4, "RRRP")` is
1. You may call your `grubler` from the task above.

{{accepted}}
""",
    reference=ml.grubler_from_joints,
    output=COUNT,
    cases={
        "example": lambda rng: [Case((3, 4, "RRRP"), "slider-crank")],
        "basic": lambda rng: [
            Case((3, 4, "RRRR"), "four-bar linkage"),
            Case((6, 17, "R" * 9 + "S" * 12), "Delta robot"),
            Case((6, 14, "UPS" * 6), "Stewart-Gough platform, 6 UPS legs"),
            Case((6, 14, "SPS" * 6), "Stewart-Gough platform, 6 SPS legs"),
            Case((3, 5, "RRPRR"), "a five-bar with one prismatic joint"),
        ],
        "random": _joints_random,
        "edge": lambda rng: [
            Case((3, 2, ""), "no joints: one free planar body"),
            Case((6, 3, ["U", "P"]), "joints as a list"),
            Case((6, 2, "H"), "a helical joint (a screw): f = 1"),
            Case((6, 2, "C"), "a cylindrical joint: f = 2"),
            Case((6, 2, "U"), "a universal joint: f = 2"),
            Case((6, 2, "S"), "a spherical joint: f = 3"),
            Case((6, 4, "RCCS"), "a spatial loop of R, C, C and S"),
            Case((3, 4, "PPP"), "three prismatic joints, planar"),
        ],
    },
    edge_text="no joints, joints as a list, each of H, C, U and S alone, spatial loops, "
    "prismatic-only chains",
    mistakes=[
        Mistake(
            "the constraints c used instead of the freedoms f (5 for R, P, H; 4 for C, U; 3 "
            "for S in space, 2 for R, P in the plane): dof = m(N - 1 - J) + sum f_i",
            lambda m, N, j: _with(
                m,
                N,
                j,
                **(
                    {"R": 2, "P": 2} if m == 3 else {"R": 5, "P": 5, "H": 5, "C": 4, "U": 4, "S": 3}
                ),
            ),
        ),
        Mistake(
            "a spherical joint S counted with f = 2: it turns about three axes, f = 3",
            lambda m, N, j: _with(m, N, j, S=2),
        ),
        Mistake(
            "a universal joint U counted with f = 1: it turns about two axes, f = 2",
            lambda m, N, j: _with(m, N, j, U=1),
        ),
        Mistake(
            "a cylindrical joint C counted with f = 1: it turns and slides, f = 2",
            lambda m, N, j: _with(m, N, j, C=1),
        ),
        Mistake(
            "a helical joint H counted with f = 2: its turning and sliding are coupled (a "
            "screw), f = 1",
            lambda m, N, j: _with(m, N, j, H=2),
        ),
        Mistake(
            "a prismatic joint P counted with f = 0: it slides along one axis, f = 1",
            lambda m, N, j: _with(m, N, j, P=0),
        ),
        Mistake(
            "the ground link forgotten: N already counts the ground, use m(N - 1 - J)",
            lambda m, N, j: _with(m, N + 1, j),
        ),
    ],
)

# -- counting a described mechanism -------------------------------------------------------------

#: (N with the ground, J, sum of the f_i) of the mechanisms the instructions describe.
_MECHANISMS = {
    "four-bar": (4, 4, 4),
    "slider-crank": (4, 4, 4),
    "five-bar": (5, 5, 5),
    "Stephenson six-bar": (6, 7, 7),
    "parallelogram": (5, 6, 6),
    "Delta": (17, 21, 45),
    "Stewart-Gough UPS": (14, 18, 36),
    "Stewart-Gough SPS": (14, 18, 42),
}


def mechanism_counts(mechanism):
    """(N, J, sum of f_i), three whole numbers, of mechanism, one of the mechanisms named in the
    instructions."""
    ### BEGIN SOLUTION
    counts = {
        "four-bar": (4, 4, 4),
        "slider-crank": (4, 4, 4),
        "five-bar": (5, 5, 5),
        "Stephenson six-bar": (6, 7, 7),
        "parallelogram": (5, 6, 6),
        "Delta": (2 + 3 * 5, 3 * 7, 3 * (3 * 1 + 4 * 3)),
        "Stewart-Gough UPS": (2 + 6 * 2, 6 * 3, 6 * (2 + 1 + 3)),
        "Stewart-Gough SPS": (2 + 6 * 2, 6 * 3, 6 * (3 + 1 + 3)),
    }
    return counts[mechanism]
    ### END SOLUTION


def _counts_of_expected(change):
    return lambda expected: np.asarray(expected, dtype=float) + np.asarray(change, dtype=float)


MECHANISM_COUNTS = Exercise(
    solution=mechanism_counts,
    instructions=r"""
## Exercise: count the links and joints of a mechanism

Before Grübler's formula comes the counting. For each mechanism below find $N$ (the links,
**the ground included**), $J$ (the joints, each joining exactly two links) and
$\sum_i f_i$ (the freedoms of all the joints together):

- `"four-bar"`: the worked example, three moving links and the ground in a loop of four
  revolute joints: $(N, J, \sum f_i) = (4, 4, 4)$;
- `"slider-crank"`: a crank, a connecting rod and a slider on the ground; three revolute joints
  and one prismatic joint (the slider on the ground);
- `"five-bar"`: four moving links and the ground in one loop of revolute joints;
- `"Stephenson six-bar"`: two ternary links (each with three joints) and four binary links (each
  with two joints), one of the six links being the ground; all joints revolute;
- `"parallelogram"`: the ground and a coupler joined by three equal, parallel cranks, each crank
  with a revolute joint at both ends;
- `"Delta"`: a fixed base and a moving platform joined by three legs; each leg has 5 links (a
  crank and the four links of a parallelogram of rods), 3 revolute and 4 spherical joints;
- `"Stewart-Gough UPS"`: a fixed base and a moving platform joined by six legs; each leg has two
  links (a cylinder and a piston) and, from base to platform, a universal, a prismatic and a
  spherical joint;
- `"Stewart-Gough SPS"`: the same with a spherical joint at the base of each leg.

Write `mechanism_counts(mechanism)`: `mechanism` is one of the names above (a string, spelled
as there); return $(N, J, \sum_i f_i)$ as a tuple, a list or an array of three whole numbers.
(Then `grubler(m, N, ...)` gives each one's dof: 1, 1, 2, 1, 0 for the planar ones; 15, 6, 12
for the spatial ones, the Delta's and the SPS platform's including legs that spin about their
own axes.)

{{accepted}}
""",
    reference=lambda mechanism: _MECHANISMS[mechanism],
    output=array(3),
    cases={
        "example": lambda rng: [Case(("four-bar",), "the worked example")],
        "basic": lambda rng: [
            Case(("slider-crank",), "the slider-crank"),
            Case(("five-bar",), "the five-bar"),
            Case(("Stephenson six-bar",), "the Stephenson six-bar"),
            Case(("parallelogram",), "the parallelogram linkage"),
        ],
        "edge": lambda rng: [
            Case(("Delta",), "the Delta robot"),
            Case(("Stewart-Gough UPS",), "the Stewart-Gough platform, UPS legs"),
            Case(("Stewart-Gough SPS",), "the Stewart-Gough platform, SPS legs"),
        ],
    },
    points={"example": 1, "basic": 2, "edge": 2},
    edge_text="the spatial mechanisms: the Delta robot and both Stewart-Gough platforms",
    compared="A count is right when it is the whole number expected (a float such as 4.0 is "
    "accepted).",
    mistakes=[
        Mistake(
            "one link too few (the ground or a platform not counted): N counts every link, the "
            "ground included",
            _counts_of_expected((-1, 0, 0)),
            True,
        ),
        Mistake(
            "sum f_i counted as J (every joint taken as f = 1): a universal joint has f = 2, "
            "a spherical one f = 3",
            lambda expected: np.array([expected[0], expected[1], expected[1]], dtype=float),
            True,
        ),
        Mistake(
            "the SPS legs' base joints counted as universal joints: a spherical joint has "
            "f = 3, so each SPS leg has 3 + 1 + 3 = 7 freedoms",
            lambda mechanism: (14, 18, 36) if mechanism == "Stewart-Gough SPS" else None,
        ),
        Mistake(
            "J and sum f_i swapped: return (N, J, sum f_i) in this order",
            lambda expected: np.array([expected[0], expected[2], expected[1]], dtype=float),
            True,
        ),
    ],
)

# -- is Grübler's count exact? ------------------------------------------------------------------

#: The verdict on Grübler's count of each mechanism the instructions describe.
_VERDICTS = {
    "four-bar": "exact",
    "parallelogram": "lower bound",
    "triangle": "exact",
    "five-bar": "exact",
    "slider-crank": "exact",
    "3R arm": "exact",
    "door": "lower bound",
    "four-bar in space": "lower bound",
    "Bennett": "lower bound",
    "parallel cranks": "exact",
    "Stewart-Gough UPS": "exact",
}


def grubler_verdict(mechanism):
    """What Grübler's count is of the dof of mechanism, one of the mechanisms named in the
    instructions: "exact" or "lower bound"."""
    ### BEGIN SOLUTION
    dependent = {"parallelogram", "door", "four-bar in space", "Bennett"}
    return "lower bound" if mechanism in dependent else "exact"
    ### END SOLUTION


GRUBLER_VERDICT = Exercise(
    solution=grubler_verdict,
    kind="choose",
    instructions=r"""
## Exercise: is Grübler's count exact, or a lower bound?

Grübler's formula subtracts every joint's constraints as if each removed freedoms of its own.
Count each mechanism below, compare with how it moves, and decide: is the count its dof
(`"exact"`), or only a lower bound on it (`"lower bound"`: the true dof is larger)? The
mechanisms:

- `"four-bar"`: a planar four-bar of unequal links (the worked example: the count is 1 and it
  moves with 1 dof, `"exact"`);
- `"parallelogram"`: the ground and a coupler joined by three equal, parallel cranks, a
  revolute joint at each end of each crank; it moves with 1 dof;
- `"triangle"`: three links pinned together in a triangle, one of them the ground;
- `"five-bar"`: a planar loop of five links (the ground among them) and five revolute joints;
- `"slider-crank"`: a crank, a connecting rod and a slider on the ground (3 R, 1 P);
- `"3R arm"`: a planar open chain of three links and three revolute joints from the ground;
- `"door"`: a door hung on its frame by two hinges on one line, counted in space ($m = 6$);
- `"four-bar in space"`: a four-bar whose four revolute axes are parallel, counted in space
  ($m = 6$);
- `"Bennett"`: a spatial loop of four links and four revolute joints, of the special lengths and
  axis twists found by Bennett; it moves with 1 dof;
- `"parallel cranks"`: a planar four-bar whose two cranks are equal and parallel (a
  parallelogram of four links, two of them the cranks);
- `"Stewart-Gough UPS"`: a base and a platform joined by six UPS legs; the platform moves
  with 6 dof.

Write `grubler_verdict(mechanism)`: `mechanism` is one of the names above; return
`"exact"` or `"lower bound"`.

{{accepted}}
""",
    reference=lambda mechanism: _VERDICTS[mechanism],
    output=choice("exact", "lower bound"),
    cases={
        "example": named_cases("four-bar"),
        "basic": named_cases("parallelogram", "triangle", "five-bar", "slider-crank", "3R arm"),
        "edge": named_cases(
            "door", "four-bar in space", "Bennett", "parallel cranks", "Stewart-Gough UPS"
        ),
    },
    points={"example": 1, "basic": 2, "edge": 3},
    edge_text="spatial counts of mechanisms with repeated constraints (two coaxial hinges, "
    "parallel axes, Bennett's loop), a four-bar with parallel cranks, the Stewart-Gough platform",
    compared="It is compared as a string: the spelling must be exactly one of those above.",
    mistakes=[
        Mistake(
            "the count taken as exact where constraints repeat one another (a third parallel "
            "crank, a second hinge on the same line, parallel axes counted in space): "
            "Grübler's formula assumes independent constraints, and these are not",
            lambda mechanism: "exact",
        ),
        Mistake(
            "a lower bound where every constraint removes a freedom of its own: a loop, or "
            "two parallel cranks, does not by itself repeat a constraint",
            lambda mechanism: "lower bound",
        ),
    ],
)

# -- a drawn linkage, counted -------------------------------------------------------------------

#: The scene: the pins' positions and the links (each the pins it carries, the ground first).
_SCENE_PINS = {
    "A": (0.0, 0.0),
    "B": (4.0, 0.0),
    "F": (6.5, 0.0),
    "C": (0.8, 2.0),
    "D": (3.0, 2.2),
    "E": (4.6, 4.0),
}
_SCENE_LINKS = (("A", "B", "F"), ("A", "C"), ("C", "D"), ("B", "D"), ("C", "E"), ("E", "F"))


def linkage_dof(links):
    """The dof by Grübler's formula, a whole number, of a planar linkage of pins: links, one
    tuple of pin names per link, the ground first."""
    ### BEGIN SOLUTION
    pins = {pin for link in links for pin in link}
    J = sum(sum(pin in link for link in links) - 1 for pin in pins)
    return 3 * (len(links) - 1 - J) + J
    ### END SOLUTION


def _linkage(links, joints_of):
    J = sum(joints_of(sum(p in link for link in links)) for p in {p for ln in links for p in ln})
    return 3 * (len(links) - 1 - J) + J


def _linkage_random(rng):
    cases = []
    for _ in range(12):
        n_links = int(rng.integers(3, 9))
        pool = [chr(ord("A") + i) for i in range(int(rng.integers(3, 11)))]
        links = tuple(
            tuple(str(p) for p in rng.choice(pool, size=int(rng.integers(2, 4)), replace=False))
            for _ in range(n_links)
        )
        cases.append(Case((links,), "a random linkage"))
    return cases


def _scene_figure(rng=None):
    return plot_linkage(_SCENE_PINS, list(_SCENE_LINKS), "the linkage of the worked example")


LINKAGE_DOF = Exercise(
    solution=linkage_dof,
    kind="scene",
    instructions=r"""
## Exercise: count a drawn linkage

{{figure}}

The figure shows a planar linkage: rigid links joined by pins, each pin a revolute joint; the
ground is hatched, the moving links are numbered. A link is described by the pins it carries,
so the figure's linkage is

`links = (("A", "B", "F"), ("A", "C"), ("C", "D"), ("B", "D"), ("C", "E"), ("E", "F"))`,

the ground first. Grübler's formula counts joints that each join **exactly two** links. Work
out from the figure how many such joints a pin stands for when more than two links meet at it
(look at $C$), and count $N$ and $J$ from `links`.

Write `linkage_dof(links)`: `links` is a tuple (or list) of tuples of pin names, one per link,
the ground first; a pin carried by a single link joins nothing. Return the linkage's dof by
Grübler's formula ($m = 3$). You may call your `grubler` from above.

{{accepted}}
""",
    reference=lambda links: _linkage(links, lambda k: k - 1),
    output=COUNT,
    figure=_scene_figure,
    cases={
        "example": lambda rng: [Case((_SCENE_LINKS,), "the linkage of the figure")],
        "basic": lambda rng: [
            Case(((("A", "B"), ("A", "C"), ("C", "D"), ("D", "B")),), "a four-bar"),
            Case(((("A", "B"), ("A", "C"), ("B", "C")),), "a triangle: a structure"),
            Case(
                (
                    (
                        ("A", "B", "C"),
                        ("A", "P"),
                        ("B", "Q"),
                        ("Q", "R"),
                        ("C", "S"),
                        ("P", "R", "S"),
                    ),
                ),
                "a Stephenson six-bar (two ternary links)",
            ),
            Case(((("A",), ("A", "B"), ("B", "C"), ("C", "D")),), "a 3R open chain"),
        ],
        "random": _linkage_random,
        "edge": lambda rng: [
            Case(
                ((("A", "B"), ("A", "C"), ("B", "C"), ("C", "D"), ("C", "E"), ("D", "E")),),
                "four links meet at C: three joints",
            ),
            Case(((("A",), ("A", "B"), ("A", "C")),), "two cranks on one ground pin"),
            Case(((("A", "T"), ("A", "B"), ("B", "C")),), "a pin T on the ground only"),
            Case(((("A",),),), "the ground alone"),
            Case(([("A", "B"), ("A", "C"), ("C", "D"), ("D", "B")],), "links as a list"),
        ],
    },
    edge_text="pins where three or four links meet, a pin on one link only, the ground alone, "
    "links as a list",
    mistakes=[
        Mistake(
            "a pin where k links meet counted as one joint: it joins them pairwise, k - 1 "
            "joints each joining exactly two links",
            lambda links: _linkage(links, lambda k: min(k - 1, 1)),
        ),
        Mistake(
            "every pin counted once per link it carries (the link ends counted): a pin that k "
            "links share joins them with k - 1 joints",
            lambda links: _linkage(links, lambda k: k if k > 1 else 0),
        ),
        Mistake(
            "the ground forgotten: N counts every link, the ground included, and the moving "
            "links are N - 1",
            lambda links: _linkage(links, lambda k: k - 1) - 3,
        ),
        Mistake(
            "the ground counted as a moving link: m(N - J) + sum f_i; N already counts the "
            "ground, which cannot move, so the bodies contribute m(N - 1)",
            lambda links: _linkage(links, lambda k: k - 1) + 3,
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.1-degrees-of-freedom",
    notebook="degrees_of_freedom",
    intro=r"""
# 1.1 Degrees of freedom: Grübler's formula

The degrees of freedom (dof) of a robot are the dimension of its configuration space: the
number of real numbers needed to specify where every one of its points is. A rigid body has a
fixed number of them; for a mechanism of rigid links joined by joints the count follows from
Grübler's formula. The tasks build on one another: a later one may call your function from an
earlier one.
""",
    exercises=(
        RIGID_BODY_DOF,
        GRUBLER,
        GRUBLER_FROM_JOINTS,
        MECHANISM_COUNTS,
        GRUBLER_VERDICT,
        LINKAGE_DOF,
    ),
)
