"""1.3 Configuration and velocity constraints: the four-bar's loop closure and its Pfaffian
constraint, testing a velocity against a Pfaffian constraint, the rolling coin, and the dimension
a set of constraints leaves."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml
from modernrobotics_lib import TOLERANCE

from ...checking.model import (
    BOOL,
    COUNT,
    POINTS_WITH_ROBUST,
    Case,
    Exercise,
    Mistake,
    array,
    choice,
)
from ..cases import named_cases
from . import SETUP_WITH_TOLERANCE, Assignment

# -- the four-bar's loop closure ----------------------------------------------------------------


def four_bar_loop(theta, lengths):
    """g(theta), shape (3,), the loop-closure constraints of the four-bar at the joint angles
    theta (4, radians) with the link lengths `lengths` (4); zero when the loop closes."""
    ### BEGIN SOLUTION
    phi = np.cumsum(theta)
    L = np.asarray(lengths, dtype=float)
    return np.array([L @ np.cos(phi), L @ np.sin(phi), phi[3] - 2 * np.pi])
    ### END SOLUTION


def _loop_variant(theta, lengths, *, cumulative=True, swap=False, turn=2 * np.pi):
    theta, L = np.asarray(theta, dtype=float), np.asarray(lengths, dtype=float)
    phi = np.cumsum(theta) if cumulative else theta
    c, sn = (np.sin(phi), np.cos(phi)) if swap else (np.cos(phi), np.sin(phi))
    return np.array([L @ c, L @ sn, phi[3] - turn])


def _loop_random(rng):
    return [
        Case(
            (rng.uniform(-np.pi, np.pi, size=4), rng.uniform(0.2, 3, size=4)),
            "random angles and lengths",
        )
        for _ in range(10)
    ]


FOUR_BAR_LOOP = Exercise(
    solution=four_bar_loop,
    instructions=r"""
## Exercise: the four-bar's loop closure

Place joint 1 of a planar four-bar linkage at the origin, with the ground link (link 4) along
the x-axis. Link $i$ has length $L_i$ and $\theta_i$ is the angle of joint $i$, link $i$
relative to link $i - 1$ (link 0 is link 4), so link $i$ points at the absolute angle
$\phi_i = \theta_1 + \dots + \theta_i$. Going once around the loop brings you back to joint 1,
pointing the way you started:

$$g(\theta) = \begin{bmatrix} \sum_{i=1}^{4} L_i\cos\phi_i \\ \sum_{i=1}^{4} L_i\sin\phi_i \\
\phi_4 - 2\pi \end{bmatrix} = 0 .$$

Three holonomic constraints on four angles leave a one-dimensional C-space.

Write `four_bar_loop(theta, lengths)`: `theta` $= (\theta_1, \dots, \theta_4)$ in radians and
`lengths` $= (L_1, \dots, L_4)$ are numpy arrays of shape (4,); return $g(\theta)$, shape (3,),
for any $\theta$, closed or not (`np.cumsum` gives the $\phi_i$). A unit square with every
joint at $\pi/2$ closes: $g = 0$.

{{accepted}}
""",
    reference=ml.four_bar_loop,
    output=array(3),
    cases={
        "example": lambda rng: [
            Case((np.full(4, np.pi / 2), np.ones(4)), "a unit square, every joint at π/2")
        ],
        "basic": lambda rng: [
            Case(
                (np.array([np.pi / 3, 2 * np.pi / 3, np.pi / 3, 2 * np.pi / 3]), np.ones(4)),
                "a rhombus: closed",
            ),
            Case(
                (np.array([1.2, 0.9, 2.0, 0.4]), np.array([0.5, 1, 1, 1.2])),
                "an open chain: g is not 0",
            ),
            Case((np.array([0.5, 1.0, 1.5, 2.0]), np.array([1.0, 2, 1.5, 2.5])), "unequal links"),
        ],
        "random": _loop_random,
        "edge": lambda rng: [
            Case((np.zeros(4), np.ones(4)), "θ = 0: the links stretched along x"),
            Case((np.array([7.0, -8.0, 13.0, 0.1]), np.ones(4)), "angles beyond 2π"),
            Case((np.array([np.pi, 0, np.pi, 0]), np.array([2.0, 1, 2, 1])), "folded flat"),
        ],
    },
    edge_text="θ = 0, angles beyond 2π, a linkage folded flat",
    mistakes=[
        Mistake(
            "θ_i used as the absolute angle of link i: link i points at φ_i = θ_1 + ... + θ_i "
            "(np.cumsum(theta))",
            lambda t, L: _loop_variant(t, L, cumulative=False),
        ),
        Mistake(
            "cos and sin swapped: the x row sums L_i cos φ_i, the y row L_i sin φ_i",
            lambda t, L: _loop_variant(t, L, swap=True),
        ),
        Mistake(
            "the third row without the full turn: it is φ_4 - 2π",
            lambda t, L: _loop_variant(t, L, turn=0.0),
        ),
        Mistake(
            "the third row as φ_4 - π: going around the loop once turns by 2π",
            lambda t, L: _loop_variant(t, L, turn=np.pi),
        ),
    ],
)

# -- the four-bar's Pfaffian constraint ---------------------------------------------------------


def four_bar_pfaffian(theta, lengths):
    """A(theta), shape (3, 4), the Pfaffian matrix of the four-bar's loop closure at the joint
    angles theta (4, radians) with the link lengths `lengths` (4)."""
    ### BEGIN SOLUTION
    phi = np.cumsum(theta)
    L = np.asarray(lengths, dtype=float)
    A = np.ones((3, 4))
    for j in range(4):
        A[0, j] = -np.sum(L[j:] * np.sin(phi[j:]))
        A[1, j] = np.sum(L[j:] * np.cos(phi[j:]))
    return A
    ### END SOLUTION


def _four_bar_random(rng):
    return [
        Case(
            (rng.uniform(-np.pi, np.pi, size=4), rng.uniform(0.2, 3, size=4)),
            "random angles and lengths",
        )
        for _ in range(10)
    ]


def _four_bar_edge(rng):
    return [
        Case((np.zeros(4), np.ones(4)), "θ = 0: every link stretched out along +x"),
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


def _pfaffian_no_cumsum(theta, lengths):
    theta, L = np.asarray(theta, dtype=float), np.asarray(lengths, dtype=float)
    A = np.ones((3, 4))
    for j in range(4):
        A[0, j] = -np.sum(L[j:] * np.sin(theta[j:]))
        A[1, j] = np.sum(L[j:] * np.cos(theta[j:]))
    return A


FOUR_BAR_PFAFFIAN = Exercise(
    solution=four_bar_pfaffian,
    kind="derive",
    instructions=r"""
## Exercise: the four-bar's Pfaffian constraint

The four-bar of the task above closes when $g(\theta) = 0$ (your `four_bar_loop`: the links,
each at its absolute angle $\phi_i = \theta_1 + \dots + \theta_i$, come back to joint 1
pointing the way they started). While the linkage moves, $g(\theta(t))$ stays 0, so its time
derivative is 0 too; by the chain rule that is a Pfaffian constraint $A(\theta)\dot\theta = 0$
with $A = \partial g / \partial \theta$, one row per equation of $g$ and one column per joint.

Derive $A$: work out which links a change of $\theta_j$ turns, what that does to each
$\phi_i$, and differentiate each row of $g$.

Write `four_bar_pfaffian(theta, lengths)`: `theta` $= (\theta_1, \dots, \theta_4)$ and
`lengths` $= (L_1, \dots, L_4)$ are numpy arrays of shape (4,); return $A(\theta)$, shape
(3, 4), rows in the order of $g$. ($A$ is defined for every $\theta$, closed or not.)

{{accepted}}
""",
    reference=ml.four_bar_pfaffian,
    output=array(3, 4),
    cases={
        "example": lambda rng: [
            Case((np.full(4, np.pi / 2), np.ones(4)), "a unit square, every joint at π/2")
        ],
        "basic": lambda rng: [
            Case(
                (np.array([np.pi / 3, 2 * np.pi / 3, np.pi / 3, 2 * np.pi / 3]), np.ones(4)),
                "a rhombus",
            ),
            Case(
                (np.array([0.5, 1.0, 1.5, 2 * np.pi - 3.0]), np.array([1.0, 2, 1.5, 2.5])),
                "unequal links",
            ),
            Case(
                (np.array([1.2, 0.9, 2.0, 0.4]), np.array([0.5, 1, 1, 1.2])),
                "an open chain (A is defined for any θ)",
            ),
        ],
        "random": _four_bar_random,
        "edge": _four_bar_edge,
    },
    edge_text="θ = 0, a linkage folded flat, angles beyond 2π, very unequal links",
    mistakes=[
        Mistake(
            "the sums run over i <= j: θ_j turns link j and every link after it, so "
            "A_1j = -Σ_{i >= j} L_i sin φ_i",
            lambda t, L: _four_bar_variant(t, L, tail=False),
        ),
        Mistake(
            "only link j's own term: θ_j moves links j, j + 1, ..., 4, so sum over i >= j",
            lambda t, L: _four_bar_variant(t, L, only_own=True),
        ),
        Mistake(
            "the sign of the first row: ∂(L cos φ)/∂θ = -L sin φ",
            lambda t, L: _four_bar_variant(t, L, sign=1.0),
        ),
        Mistake(
            "θ_i used as the absolute angle of link i: the sines and cosines are of "
            "φ_i = θ_1 + ... + θ_i (np.cumsum(theta))",
            _pfaffian_no_cumsum,
        ),
        Mistake(
            "the third row as zeros: ∂(φ_4 - 2π)/∂θ_j = 1 for every j",
            lambda t, L: np.vstack([_four_bar_variant(t, L)[:2], np.zeros(4)]),
        ),
    ],
)

# -- does a velocity satisfy a Pfaffian constraint? ---------------------------------------------


def satisfies_pfaffian(A, theta_dot):
    """Whether the velocity theta_dot, shape (n,), satisfies the Pfaffian constraint of A, shape
    (k, n), to within TOLERANCE."""
    ### BEGIN SOLUTION
    residual = np.asarray(A, dtype=float) @ np.asarray(theta_dot, dtype=float)
    return bool(np.max(np.abs(residual), initial=0.0) <= TOLERANCE)
    ### END SOLUTION


def _null_velocity(A, rng):
    """A velocity in the null space of A (A θ̇ = 0 up to rounding), of size about 1."""
    _, _, vt = np.linalg.svd(A)
    basis = vt[np.linalg.matrix_rank(A) :]
    return rng.normal(size=len(basis)) @ basis


def _pfaffian_random(rng):
    cases = []
    for i in range(12):
        k = int(rng.integers(1, 4))
        n = int(rng.integers(k + 1, 6))
        A = rng.uniform(-2, 2, size=(k, n))
        v = _null_velocity(A, rng) if i % 2 == 0 else rng.uniform(-1, 1, size=n)
        cases.append(
            Case(
                (A, v),
                "random A, " + ("a velocity it allows" if i % 2 == 0 else "a random velocity"),
            )
        )
    return cases


def _pfaffian_basic(rng):
    A_coin = ml.rolling_coin_pfaffian([0.0, 0.0, 0.0, 0.0], 0.5)
    theta = ml.four_bar_configuration(1.0, [1.0, 3.0, 2.0, 3.0])
    A_bar = ml.four_bar_pfaffian(theta, [1.0, 3.0, 2.0, 3.0])
    v_bar = _null_velocity(A_bar, np.random.default_rng(13))
    return [
        Case((A_coin, np.array([0, 0.5, 0, 1.0])), "the coin slides sideways: not allowed"),
        Case((A_coin, np.array([0, 0, 2.0, 0])), "the coin turns on the spot: allowed"),
        Case((A_bar, v_bar), "a closed four-bar moving along its C-space"),
        Case((A_bar, v_bar + np.array([0, 0, 0, 1e-3])), "the same, one joint off by 1e-3"),
    ]


def _pfaffian_edge(rng):
    A_coin = ml.rolling_coin_pfaffian([0.0, 0.0, np.pi / 3, 0.0], 0.5)
    forward = np.array([0.25 * np.cos(np.pi / 3), 0.25 * np.sin(np.pi / 3), 0.0, 1.0])
    return [
        Case((np.array([[2.0, -1.0, 3.0]]), np.zeros(3)), "θ̇ = 0 always satisfies it"),
        Case((A_coin, -forward), "the coin rolling backwards: allowed"),
        Case((A_coin, forward + np.array([0, 0, 3.0, 0])), "rolling and turning: allowed"),
        Case(
            (A_coin, np.array([0.25 * np.cos(np.pi / 3), 0.0, 0.0, 1.0])),
            "the first row satisfied, the second not (-0.22): every row must hold",
        ),
        Case((np.array([[1.0, 0.0]]), np.array([-0.5, 5.0])), "a negative residual -0.5"),
        Case(
            (np.array([[0.0, 0.0, 0.0]]), np.array([4.0, -2.0, 1.0])), "a zero row: no constraint"
        ),
        Case((np.array([[1e3, 2e3]]), np.array([2.0, -1.0])), "large entries, residual exactly 0"),
        Case((np.array([[1e-3, 0.0]]), np.array([0.5, 0.0])), "small entries, residual 5e-4"),
    ]


def _pfaffian_robust(rng):
    row = np.array([[1.0, 0.0]])
    return [
        Case((row, np.array([9e-7, 5.0])), "the residual 9e-7: inside the tolerance"),
        Case((row, np.array([1.1e-6, 5.0])), "the residual 1.1e-6: outside the tolerance"),
        Case((row, np.array([-2e-6, 5.0])), "a negative residual -2e-6: not satisfied"),
        Case((row, np.array([-5e-7, 5.0])), "a negative residual -5e-7: satisfied"),
        Case(
            (np.array([[1.0, 0, 0], [0, 1.0, 0]]), np.array([8e-7, -8e-7, 3.0])),
            "two residuals of 8e-7: each inside the tolerance (their norm is not)",
        ),
        Case(
            (np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]), np.array([6e-7, 6e-7, 6e-7])),
            "three residuals of 6e-7: each inside",
        ),
        Case((np.array([[2.0, 0.0]]), np.array([2.5e-6, 0.0])), "the residual 5e-6: outside"),
    ]


SATISFIES_PFAFFIAN = Exercise(
    solution=satisfies_pfaffian,
    instructions=r"""
## Exercise: does a velocity satisfy a Pfaffian constraint?

A Pfaffian constraint $A(\theta)\dot\theta = 0$ says which velocities are allowed at a
configuration: $A$ has one row per constraint ($k$ rows) and one column per coordinate ($n$
columns). Computed numbers are rounded, so test the residual $A\dot\theta$ with a tolerance:
the velocity is allowed when **every entry** of the residual is at most {{tolerance}} in
absolute value,

$$\max_i \left|(A\dot\theta)_i\right| \le \varepsilon, \qquad \varepsilon = \text{TOLERANCE}$$

(compare the largest entry, not the norm of the residual; no case lies on the boundary).

Write `satisfies_pfaffian(A, theta_dot)`: `A` is a numpy array of shape (k, n), `theta_dot` one
of shape (n,); return whether $\dot\theta$ satisfies the constraint.

{{accepted}}
""",
    reference=lambda A, theta_dot: ml.satisfies_pfaffian(A, theta_dot, TOLERANCE),
    output=BOOL,
    cases={
        "example": lambda rng: [
            Case(
                (ml.rolling_coin_pfaffian([0.0, 0.0, 0.0, 0.0], 0.5), np.array([0.5, 0, 0, 1.0])),
                "a coin of radius 0.5 rolling forward at heading 0",
            )
        ],
        "basic": _pfaffian_basic,
        "random": _pfaffian_random,
        "edge": _pfaffian_edge,
        "robust": _pfaffian_robust,
    },
    points=POINTS_WITH_ROBUST,
    edge_text="θ̇ = 0, the coin rolling backwards or turning as it rolls, one row satisfied and "
    "another not, a negative residual, a zero row, large and small entries",
    robust_text="residuals just inside and just outside the tolerance, of either sign, and "
    "several residuals each inside it whose norm is not",
    tolerance=TOLERANCE,
    mistakes=[
        Mistake(
            "the norm of the residual compared: the test is on its largest entry, "
            "max_i |(A θ̇)_i| <= TOLERANCE",
            lambda A, v: bool(np.linalg.norm(A @ v) <= TOLERANCE),
        ),
        Mistake(
            "the sum of the |residual| entries compared: the test is on the largest entry",
            lambda A, v: bool(np.abs(A @ v).sum() <= TOLERANCE),
        ),
        Mistake(
            "no absolute value: a negative residual is as wrong as a positive one, "
            "compare |(A θ̇)_i|",
            lambda A, v: bool((A @ v).max() <= TOLERANCE),
        ),
        Mistake(
            "an exact test A θ̇ == 0: rounded residuals are never exactly 0, use the tolerance",
            lambda A, v: bool(np.all(A @ v == 0)),
        ),
        Mistake(
            "a stricter tolerance than stated (np.allclose's default atol is 1e-8): use "
            "TOLERANCE = 1e-6",
            lambda A, v: bool(np.abs(A @ v).max() <= 1e-8),
        ),
        Mistake(
            "a looser tolerance than stated (np.isclose's rtol is 1e-5): use TOLERANCE = 1e-6",
            lambda A, v: bool(np.abs(A @ v).max() <= 1e-5),
        ),
    ],
)

# -- the rolling coin's Pfaffian constraint -----------------------------------------------------


# fmt: off
def rolling_coin_pfaffian(q, r):
    """A(q), shape (2, 4), the Pfaffian constraint matrix of the rolling coin of radius r at its
    configuration q = (x, y, phi, theta)."""
    ### BEGIN SOLUTION
    phi = q[2]
    return np.array([[1.0, 0.0, 0.0, -r * np.cos(phi)],
                     [0.0, 1.0, 0.0, -r * np.sin(phi)]])
    ### END SOLUTION
# fmt: on


def _coin_random(rng):
    return [
        Case((rng.uniform(-5, 5, size=4), float(rng.uniform(0.1, 3))), "random q and r")
        for _ in range(10)
    ]


def _coin_edge(rng):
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
    solution=rolling_coin_pfaffian,
    kind="derive",
    instructions=r"""
## Exercise: the rolling coin's Pfaffian constraint

A coin of radius $r$ rolls upright on a plane without slipping, and may turn about the
vertical as it rolls. Its configuration is $q = (x, y, \phi, \theta)$: the contact point
$(x, y)$ on the plane, the heading $\phi$ (the direction in which the coin rolls forward,
measured from the x-axis) and the rolling angle $\theta$ (how far the coin has turned about
its own axle; $\dot\theta > 0$ rolls it forward). *Without slipping* means that the coin's
point in contact with the plane is at rest: the contact point then moves only as the rolling
carries it.

Derive the velocity of $(x, y)$ that rolling allows, and write it as two Pfaffian constraints
$A(q)\,\dot q = 0$: the first row the condition on $\dot x$ (with coefficient 1 on $\dot x$
and 0 on $\dot y$), the second the condition on $\dot y$ (coefficient 1 on $\dot y$, 0 on
$\dot x$). (These two cannot be integrated into conditions on $q$: they are nonholonomic, and
the coin can reach every configuration.)

Write `rolling_coin_pfaffian(q, r)`: `q` is a numpy array of shape (4,), `r > 0` a float; return
$A(q)$, shape (2, 4).

{{accepted}}
""",
    reference=ml.rolling_coin_pfaffian,
    output=array(2, 4),
    cases={
        "example": lambda rng: [
            Case((np.array([0, 0, np.pi / 2, 0]), 2.0), "heading along y, r = 2")
        ],
        "basic": lambda rng: [
            Case((np.array([0, 0, 0.0, 0]), 1.0), "heading along x"),
            Case((np.array([1.0, -2, np.pi / 3, 5]), 0.5), "heading 60°"),
            Case((np.array([3.0, 4, -2.5, -1]), 1.5), "a negative heading"),
        ],
        "random": _coin_random,
        "edge": _coin_edge,
    },
    edge_text="heading π, large rolling angles, tiny and big coins",
    mistakes=[
        Mistake(
            "the sign of the r cos φ and r sin φ entries: ẋ - r cos φ θ̇ = 0 gives -r cos φ in A",
            lambda q, r: _coin(q, r, s=1.0),
        ),
        Mistake(
            "cos φ and sin φ swapped: the contact point moves along (cos φ, sin φ)",
            lambda q, r: _coin(q, r, swap=True),
        ),
        Mistake(
            "the rolling angle θ = q[3] used instead of the heading φ = q[2]",
            lambda q, r: _coin(q, r, phi_index=3),
        ),
        Mistake("the radius r left out", lambda q, r: _coin(q, 1.0)),
        Mistake(
            "the contact point moved across the heading, along (-sin φ, cos φ): rolling "
            "carries it forward, along the heading (cos φ, sin φ), at speed r θ̇",
            lambda q, r: np.array([[1.0, 0, 0, r * np.sin(q[2])], [0, 1.0, 0, -r * np.cos(q[2])]]),
        ),
        Mistake(
            "φ converted from degrees: the heading is in radians",
            lambda q, r: _coin(np.array([q[0], q[1], np.deg2rad(q[2]), q[3]]), r),
        ),
        Mistake(
            "the r terms in the φ column: they multiply the rolling rate θ̇, the fourth "
            "coordinate, so they belong in the last column",
            lambda q, r: _coin(q, r)[:, [0, 1, 3, 2]],
        ),
    ],
)

# -- holonomic or not? --------------------------------------------------------------------------

#: The kind of each constraint the instructions describe.
_KINDS = {
    "four-bar loop": "holonomic",
    "rolling coin": "nonholonomic",
    "wheel on a rail": "holonomic",
    "skate": "nonholonomic",
    "gear pair": "holonomic",
    "joint limit": "inequality",
    "pendulum rod": "holonomic",
    "product rule": "holonomic",
    "floor": "inequality",
    "car": "nonholonomic",
    "two-variable Pfaffian": "holonomic",
    "three-variable Pfaffian": "nonholonomic",
}


def constraint_kind(constraint):
    """The kind of constraint, one of the constraints named in the instructions: "holonomic",
    "nonholonomic" or "inequality"."""
    ### BEGIN SOLUTION
    if constraint in ("joint limit", "floor"):
        return "inequality"
    if constraint in ("rolling coin", "skate", "car", "three-variable Pfaffian"):
        return "nonholonomic"
    return "holonomic"
    ### END SOLUTION


def _misjudged(wrong, *constraints):
    """A misconception: ``wrong`` for the given constraints, the right kind elsewhere."""
    return lambda c: wrong if c in constraints else _KINDS[c]


CONSTRAINT_KIND = Exercise(
    solution=constraint_kind,
    kind="choose",
    instructions=r"""
## Exercise: holonomic, nonholonomic, or an inequality?

A **holonomic** constraint is an equation on the configuration, $g(q) = 0$ (or a velocity
constraint that integrates to one): it lowers the dimension of the C-space. A
**nonholonomic** constraint restricts the velocities, $A(q)\dot q = 0$, and cannot be
integrated into any $g(q) = 0$: it leaves the dimension as it is. An **inequality**, such as
$g(q) \le 0$, bounds the C-space without lowering its dimension. Decide for each:

- `"four-bar loop"`: the loop-closure equations of a four-bar (the worked example:
  `"holonomic"`);
- `"rolling coin"`: a coin rolls upright without slipping on a plane and turns freely about the
  vertical;
- `"wheel on a rail"`: a wheel of radius $r$ rolls without slipping along a straight rail,
  $\dot x = r\dot\theta$;
- `"skate"`: a skate blade on ice slides freely along its blade and turns, but never sideways,
  $\dot x\sin\phi - \dot y\cos\phi = 0$;
- `"gear pair"`: two meshing gears of radii $r_1$, $r_2$ on fixed axles,
  $r_1\dot\theta_1 + r_2\dot\theta_2 = 0$;
- `"joint limit"`: a revolute joint that stops at $\pm 150°$;
- `"pendulum rod"`: a point mass on a rigid rod of length $L$ from a fixed pivot,
  $x^2 + y^2 + z^2 = L^2$;
- `"product rule"`: the velocity constraint $\theta_2\dot\theta_1 + \theta_1\dot\theta_2 = 0$;
- `"floor"`: the foot of a walking robot may not go below the floor, $z \ge 0$;
- `"car"`: a car whose rear wheels roll without slipping sideways, on a plane;
- `"two-variable Pfaffian"`: the velocity constraint $q_2\dot q_1 - q_1\dot q_2 = 0$ on the
  coordinates $(q_1, q_2)$, in the half-plane $q_2 > 0$;
- `"three-variable Pfaffian"`: the velocity constraint $\dot z - y\dot x = 0$ on the
  coordinates $(x, y, z)$ of $\mathbb{R}^3$.

Write `constraint_kind(constraint)`: `constraint` is one of the names above; return
`"holonomic"`, `"nonholonomic"` or `"inequality"`.

{{accepted}}
""",
    reference=lambda constraint: _KINDS[constraint],
    output=choice("holonomic", "nonholonomic", "inequality"),
    cases={
        "example": named_cases("four-bar loop"),
        "basic": named_cases("rolling coin", "pendulum rod", "joint limit", "skate", "car"),
        "edge": named_cases(
            "wheel on a rail",
            "gear pair",
            "product rule",
            "floor",
            "two-variable Pfaffian",
            "three-variable Pfaffian",
        ),
    },
    points={"example": 1, "basic": 2, "edge": 3},
    edge_text="velocity constraints that integrate (a wheel on a rail, a gear pair, the product "
    "rule, one that needs an integrating factor), one that does not, an inequality on the "
    "configuration",
    compared="It is compared as a string: the spelling must be exactly one of those above.",
    mistakes=[
        Mistake(
            "rolling without slipping taken as nonholonomic by itself: a wheel on a rail or a "
            "pair of gears integrates (x - r θ = constant)",
            _misjudged("nonholonomic", "wheel on a rail", "gear pair"),
        ),
        Mistake(
            "a constraint written on velocities taken as nonholonomic: θ2 θ̇1 + θ1 θ̇2 = 0 is "
            "the time derivative of θ1 θ2 = constant",
            _misjudged("nonholonomic", "product rule"),
        ),
        Mistake(
            "a velocity constraint that is no time derivative as it is written taken as "
            "nonholonomic: it may become one once multiplied by a function of q, an integrating "
            "factor (q2 q̇1 - q1 q̇2 = 0 divided by q2² is the time derivative of q1 / q2)",
            _misjudged("nonholonomic", "two-variable Pfaffian"),
        ),
        Mistake(
            "a velocity constraint that cannot be integrated taken as holonomic: it limits the "
            "directions of motion, not where the robot can get (a car can still park anywhere)",
            _misjudged("holonomic", "rolling coin", "skate", "car", "three-variable Pfaffian"),
        ),
        Mistake(
            "a bound taken as holonomic: a joint limit or a floor bounds the C-space but does "
            "not lower its dimension",
            _misjudged("holonomic", "joint limit", "floor"),
        ),
        Mistake(
            "a bound on the configuration taken as a velocity constraint: a joint limit or a "
            "floor says where the robot may be, not how it may move",
            _misjudged("nonholonomic", "joint limit", "floor"),
        ),
        Mistake(
            # One text for every equation: which one the feedback named would tell an
            # integrable constraint from one that is not.
            "an equation taken as an inequality: it holds with '=' (on the configuration or on "
            "the velocities), where an inequality such as z ≥ 0 only bounds",
            _misjudged(
                "inequality",
                "four-bar loop",
                "pendulum rod",
                "wheel on a rail",
                "gear pair",
                "product rule",
                "rolling coin",
                "skate",
                "car",
                "two-variable Pfaffian",
                "three-variable Pfaffian",
            ),
        ),
    ],
)

# -- the dimension a set of constraints leaves ------------------------------------------------


def cspace_dimension(n, constraints):
    """The dimension of the C-space of n coordinates under constraints, a list of "holonomic" and
    "nonholonomic"."""
    ### BEGIN SOLUTION
    return n - sum(1 for c in constraints if c == "holonomic")
    ### END SOLUTION


def _dimension_random(rng):
    cases = []
    for _ in range(10):
        n = int(rng.integers(1, 13))
        k = int(rng.integers(0, n + 1))
        kinds = list(rng.choice(["holonomic", "nonholonomic"], size=k))
        cases.append(Case((n, [str(c) for c in kinds]), "random constraints"))
    return cases


CSPACE_DIMENSION = Exercise(
    solution=cspace_dimension,
    instructions=r"""
## Exercise: the dimension of a constrained C-space

$k$ independent **holonomic** constraints $g(\theta) = 0$ on $n$ coordinates leave a C-space of
dimension $n - k$: a surface in $\mathbb{R}^n$ (the four-bar: $n = 4$, $k = 3$, a curve). A
**nonholonomic** constraint restricts only the velocities (a Pfaffian constraint that is not
the derivative of any $g$): it does not reduce the dimension. The rolling coin has two of them
and reaches every configuration of its 4-dimensional C-space.

Write `cspace_dimension(n, constraints)`: `n` is the number of coordinates (a whole number
$\ge 1$); `constraints` is a list (or tuple) of strings, each `"holonomic"` or
`"nonholonomic"`, the constraints independent and at most $n$ of them holonomic; return the
dimension of the C-space, e.g. `cspace_dimension(4, ["holonomic"] * 3)` is 1. (Mind that the
string `"holonomic"` is part of `"nonholonomic"`.)

{{accepted}}
""",
    reference=lambda n, constraints: n - list(constraints).count("holonomic"),
    output=COUNT,
    cases={
        "example": lambda rng: [Case((4, ["holonomic"] * 3), "the four-bar linkage")],
        "basic": lambda rng: [
            Case((4, ["nonholonomic"] * 2), "the rolling coin"),
            Case((3, ["holonomic"]), "a point on a sphere in space"),
            Case((6, []), "a 6R arm with no constraint"),
            Case((5, ["holonomic", "nonholonomic"]), "one of each"),
        ],
        "random": _dimension_random,
        "edge": lambda rng: [
            Case((3, ["holonomic"] * 3), "as many holonomic constraints as coordinates: 0"),
            Case((2, ("nonholonomic", "holonomic")), "the constraints as a tuple"),
            Case((1, []), "one coordinate, no constraint"),
            Case((7, ["nonholonomic"] * 5), "only nonholonomic constraints"),
            Case((2, ["nonholonomic"] * 3), "more constraints than coordinates, none holonomic"),
        ],
    },
    edge_text="dimension 0, a tuple of constraints, no constraints, only nonholonomic ones",
    mistakes=[
        Mistake(
            "the nonholonomic constraints subtracted too (a substring test such as "
            "'holonomic' in c also matches 'nonholonomic'): only holonomic constraints reduce "
            "the dimension",
            lambda n, c: n - len(c),
        ),
        Mistake(
            "the nonholonomic constraints subtracted instead of the holonomic ones",
            lambda n, c: n - list(c).count("nonholonomic"),
        ),
        Mistake(
            "the number of constraints returned: the dimension is n minus the holonomic ones",
            lambda n, c: list(c).count("holonomic"),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.3-constraints",
    notebook="constraints",
    intro=r"""
# 1.3 Configuration and velocity constraints

Holonomic constraints $g(\theta) = 0$ restrict the configuration and reduce the dimension of the
C-space; differentiating them gives velocity constraints $A(\theta)\dot\theta = 0$ in Pfaffian
form. Some Pfaffian constraints are not the derivative of any $g$: they are nonholonomic.
""",
    exercises=(
        FOUR_BAR_LOOP,
        FOUR_BAR_PFAFFIAN,
        SATISFIES_PFAFFIAN,
        ROLLING_COIN_PFAFFIAN,
        CONSTRAINT_KIND,
        CSPACE_DIMENSION,
    ),
    setup=SETUP_WITH_TOLERANCE,
)
