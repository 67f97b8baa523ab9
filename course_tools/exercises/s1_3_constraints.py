"""1.3 Configuration and velocity constraints: the four-bar's and the rolling coin's Pfaffian
constraints."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.harness import Case, Exercise, Mistake, array
from . import Assignment

# -- the four-bar's Pfaffian constraint ---------------------------------------------------------


def four_bar_pfaffian(theta, lengths):
    """The Pfaffian matrix A(theta) = dg/dtheta of the four-bar's loop closure."""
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
    solution=four_bar_pfaffian,
    instructions=r"""
## Exercise: the four-bar's Pfaffian constraint

Place joint 1 of a planar four-bar linkage at the origin, with the ground link (link 4) along
the x-axis. Link $i$ has length $L_i$ and $\theta_i$ is the angle of joint $i$, link $i$
relative to link $i - 1$ (link 0 is link 4), so link $i$ points at the absolute angle
$\phi_i = \theta_1 + \dots + \theta_i$. The loop closes when

$$g(\theta) = \begin{bmatrix} \sum_{i=1}^{4} L_i\cos\phi_i \\ \sum_{i=1}^{4} L_i\sin\phi_i \\
\phi_4 - 2\pi \end{bmatrix} = 0 ,$$

three holonomic constraints on four angles: a one-dimensional C-space. Differentiating,
$A(\theta)\dot\theta = 0$ with $A = \partial g / \partial\theta$. Since $\theta_j$ turns link
$j$ and every link after it ($\partial\phi_i/\partial\theta_j = 1$ for $i \ge j$):

$$A_{1j} = -\sum_{i=j}^{4} L_i\sin\phi_i, \qquad A_{2j} = \sum_{i=j}^{4} L_i\cos\phi_i,
\qquad A_{3j} = 1 .$$

Write `four_bar_pfaffian(theta, lengths)`: `theta` $= (\theta_1, \dots, \theta_4)$ and
`lengths` $= (L_1, \dots, L_4)$ are numpy arrays of shape (4,); return $A(\theta)$, shape
(3, 4). ($A$ is defined for every $\theta$, closed or not; `np.cumsum` gives the $\phi_i$.)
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
    ],
)

# -- the rolling coin's Pfaffian constraint -----------------------------------------------------


# fmt: off
def rolling_coin_pfaffian(q, r):
    """The Pfaffian constraint matrix A(q) of the rolling coin, q = (x, y, phi, theta)."""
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
    instructions=r"""
## Exercise: the rolling coin's Pfaffian constraint

A coin of radius $r$ rolls upright on a plane without slipping. Its configuration is
$q = (x, y, \phi, \theta)$: the contact point $(x, y)$, the heading $\phi$ and the rolling
angle $\theta$. Rolling means the contact point moves along the heading at speed $r\dot\theta$:
$\dot x = r\dot\theta\cos\phi$ and $\dot y = r\dot\theta\sin\phi$. Written as
$A(q)\,\dot q = 0$:

$$A(q) = \begin{bmatrix} 1 & 0 & 0 & -r\cos\phi \\ 0 & 1 & 0 & -r\sin\phi \end{bmatrix}.$$

These velocity constraints cannot be integrated into constraints on $q$ (they are
nonholonomic): the coin can reach every configuration.

Write `rolling_coin_pfaffian(q, r)`: `q` is a numpy array of shape (4,), `r > 0` a float; return
$A(q)$, shape (2, 4).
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
    exercises=(FOUR_BAR_PFAFFIAN, ROLLING_COIN_PFAFFIAN),
)
