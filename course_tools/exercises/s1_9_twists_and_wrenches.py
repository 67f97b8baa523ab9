"""1.9 Twists, screws and wrenches: the exponential of a screw, a wrench in another frame, the
adjoint and the screw axis of a geometry."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ..grading.cases import (
    adjoint_matrix,
    inverse_transform,
    random_axes,
    random_transforms,
    rotation,
    skew_matrix,
    transform,
    unit,
)
from ..grading.harness import Case, Exercise, Mistake, array
from . import Assignment


def _flip_p(T) -> np.ndarray:
    """T with its translation negated: builds the mistakes of a flipped [p]R block."""
    T = np.array(T, dtype=float)
    T[:3, 3] *= -1
    return T


# -- the exponential of a screw -----------------------------------------------------------------


def se3_exp(S, theta):
    """The transformation matrix e^{[S] theta} of a unit screw axis S = (omega, v)."""
    ### BEGIN SOLUTION
    S = np.asarray(S, dtype=float)
    w, v = S[:3], S[3:]
    K = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    R = np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
    G = np.eye(3) * theta + (1 - np.cos(theta)) * K + (theta - np.sin(theta)) * (K @ K)
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = G @ v
    return T
    ### END SOLUTION


def _se3_exp_terms(S, theta, *, swap=False, theta_in_G=True, c=1.0, G=True, d=1.0):
    S = np.asarray(S, dtype=float)
    w, v = (S[3:], S[:3]) if swap else (S[:3], S[3:])
    K = skew_matrix(w)
    if G:
        Gm = (
            np.eye(3) * (theta if theta_in_G else 1.0)
            + c * (1 - np.cos(theta)) * K
            + (theta - np.sin(theta)) * K @ K
        )
    else:
        Gm = np.eye(3) * theta
    return transform(rotation(w, d * theta), Gm @ v)


def _se3_exp_random(rng):
    cases = []
    for w, t in zip(random_axes(rng, 9), rng.uniform(-2 * np.pi, 2 * np.pi, size=9)):
        cases.append(
            Case((np.concatenate([w, rng.uniform(-2, 2, size=3)]), float(t)), "random screw")
        )
    for v, t in zip(random_axes(rng, 3), rng.uniform(-3, 3, size=3)):
        cases.append(Case((np.concatenate([np.zeros(3), v]), float(t)), "random pure translation"))
    return cases


def _se3_exp_edge(rng):
    S = np.concatenate([unit([1, -2, 2]), [1.0, 0.5, -1.5]])
    return [
        Case((S, 0.0), "θ = 0: the identity"),
        Case((S, 1e-9), "tiny θ"),
        Case((S, np.pi), "θ = π"),
        Case((S, 2 * np.pi), "θ = 2π: a full turn leaves the pitch's translation"),
        Case(
            (np.concatenate([np.zeros(3), unit([2, 3, 6])]), -1.5),
            "pure translation (ω = 0) backwards",
        ),
        Case((np.concatenate([np.zeros(3), unit([0, 1, 0])]), 0.0), "pure translation, θ = 0"),
        Case((np.array([0, 0, 1.0, 2, 0, 0]), -np.pi / 3), "rotation, negative θ"),
    ]


SE3_EXP = Exercise(
    solution=se3_exp,
    instructions=r"""
## Exercise: the exponential of a screw

A screw axis is ordered $\mathcal S = (\omega, v)$: angular part first (`S[:3]`), linear part
second (`S[3:]`). Either $\|\omega\| = 1$, or $\omega = 0$ and $\|v\| = 1$ (a pure translation).
Moving along it by $\theta$ (an angle in radians; a distance when $\omega = 0$) gives

$$e^{[\mathcal S]\theta} = \begin{bmatrix} e^{[\omega]\theta} & G(\theta)\,v \\ 0 & 1
\end{bmatrix}, \qquad
G(\theta) = I\theta + (1 - \cos\theta)[\omega] + (\theta - \sin\theta)[\omega]^2,$$

with $e^{[\omega]\theta}$ from Rodrigues' formula. For $\omega = 0$ this reduces to
$\begin{bmatrix} I & v\theta \\ 0 & 1 \end{bmatrix}$.

Write `se3_exp(S, theta)`: `S` is a numpy array of shape (6,), `theta` a float; return the 4×4
transformation matrix as a numpy array.
""",
    reference=ml.transform_from_screw_axis,
    output=array(4, 4, group="SE3"),
    cases={
        "example": lambda rng: [
            Case(
                (np.array([0, 0, 1.0, 0, -3, 2]), np.pi / 2),
                "screw through q = (3, 0, 0) along z, pitch 2, a quarter turn",
            )
        ],
        "basic": lambda rng: [
            Case((np.array([0, 0, 1.0, 0, 0, 0]), np.pi / 2), "pure rotation about z"),
            Case((np.array([0, 0, 0, 1.0, 0, 0]), 2.0), "pure translation along x"),
            Case((np.array([1.0, 0, 0, 0, 2, 0]), 1.0), "rotation about an axis off the origin"),
            Case((np.concatenate([unit([1, 1, 1]), [0.5, -1, 2]]), 0.7), "a general screw"),
        ],
        "random": _se3_exp_random,
        "edge": _se3_exp_edge,
    },
    edge_text="θ = 0, tiny θ, θ = π and 2π, pure translations (ω = 0), negative θ",
    mistakes=[
        Mistake(
            "the translation taken as v, without θ (for ω = 0 it is v θ)",
            lambda S, t: transform(rotation(np.asarray(S)[:3], t), np.asarray(S)[3:]),
        ),
        Mistake(
            "the θ missing from the G(θ) term: G(θ) = I θ + (1 - cos θ)[ω] "
            "+ (θ - sin θ)[ω]^2, not I + ...",
            lambda S, t: _se3_exp_terms(S, t, theta_in_G=False),
        ),
        Mistake(
            "(v, ω) swapped: a screw axis is ordered S = (ω, v), ω = S[:3], v = S[3:]",
            lambda S, t: _se3_exp_terms(S, t, swap=True),
        ),
        Mistake(
            "the sign of the (1 - cos θ)[ω] term of G(θ) is flipped",
            lambda S, t: _se3_exp_terms(S, t, c=-1.0),
        ),
        Mistake(
            "the translation taken as v θ: it is G(θ) v, with "
            "G(θ) = I θ + (1 - cos θ)[ω] + (θ - sin θ)[ω]^2",
            lambda S, t: _se3_exp_terms(S, t, G=False),
        ),
        Mistake(
            "the sign of sin θ in the rotation e^{[ω]θ} is flipped",
            lambda S, t: transform(rotation(np.asarray(S)[:3], -t), _se3_exp_terms(S, t)[:3, 3]),
        ),
        Mistake(
            "θ converted from degrees: θ is already in radians",
            lambda S, t: _se3_exp_terms(S, np.deg2rad(t)),
        ),
    ],
)

# -- a wrench in another frame ------------------------------------------------------------------


def change_wrench_frame(T_ab, F_a):
    """The wrench F_b = [Ad_T_ab]^T F_a, wrenches ordered (m, f)."""
    ### BEGIN SOLUTION
    T_ab = np.asarray(T_ab, dtype=float)
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    p_skew = np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, :3] = p_skew @ R
    Ad[3:, 3:] = R
    return Ad.T @ np.asarray(F_a, dtype=float)
    ### END SOLUTION


def _wrench_example(rng):
    T_hf = transform(np.eye(3), [-0.1, 0, 0])
    return [
        Case(
            (T_hf, np.array([0, 0, 0, 0, -5.0, 0])),
            "the hand's weight moved to the sensor frame, book example",
        )
    ]


def _wrench_basic(rng):
    T_af = transform(np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]), [-0.25, 0, 0])
    Rz = rotation([0, 0, 1.0], np.pi / 2)
    return [
        Case((T_af, np.array([0, 0, 0, 0, 0, 1.0])), "the apple's weight, book example"),
        Case((transform(Rz, [0, 0, 0]), np.array([1.0, 2, 3, 4, 5, 6])), "pure rotation"),
        Case(
            (transform(np.eye(3), [1.0, 2, 0]), np.array([0, 0, 0, 0, 0, -10.0])),
            "pure translation, a force only",
        ),
        Case(
            (transform(Rz, [0.5, -1, 2]), np.array([0.2, -0.1, 0.3, 1, 2, -3.0])),
            "rotation and translation",
        ),
    ]


def _wrench_random(rng):
    return [
        Case((T, rng.uniform(-5, 5, size=6)), "random transform and wrench")
        for T in random_transforms(rng, 12)
    ]


def _wrench_edge(rng):
    T = random_transforms(rng, 1)[0]
    return [
        Case((np.eye(4), np.array([1.0, -2, 3, -4, 5, -6])), "identity transform"),
        Case((T, np.zeros(6)), "zero wrench"),
        Case((T, np.array([1.0, 2, 3, 0, 0, 0])), "a pure moment"),
        Case((T, np.array([0, 0, 0, 1.0, 2, 3])), "a pure force"),
        Case(
            (
                transform(rotation(unit([1, 1, 0]), np.pi), [0, 0, 4.0]),
                np.array([0, 1.0, 0, 2, 0, 1]),
            ),
            "a half turn",
        ),
    ]


def _swap_halves(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return np.concatenate([x[3:], x[:3]])


def _adjoint_wrong_block(T) -> np.ndarray:
    Ad = adjoint_matrix(T)
    T = np.asarray(T, dtype=float)
    Ad[3:, :3] = T[:3, :3] @ skew_matrix(T[:3, 3])
    return Ad


CHANGE_WRENCH_FRAME = Exercise(
    solution=change_wrench_frame,
    instructions=r"""
## Exercise: a wrench in another frame

A wrench is ordered $\mathcal F = (m, f)$: moment first, force second. Twists change frame with
the adjoint, $\mathcal V_a = [\text{Ad}_{T_{ab}}]\mathcal V_b$; since the power
$\mathcal V^{\mathsf T}\mathcal F$ is the same in every frame, wrenches change frame with its
transpose:

$$\mathcal F_b = [\text{Ad}_{T_{ab}}]^{\mathsf T}\,\mathcal F_a, \qquad
[\text{Ad}_T] = \begin{bmatrix} R & 0 \\ [p]R & R \end{bmatrix}
\quad\text{for}\quad T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}.$$

Write `change_wrench_frame(T_ab, F_a)`: `T_ab` (a 4×4 numpy array) is the configuration of
frame {b} in frame {a}, `F_a` (shape (6,)) a wrench in {a}; return $\mathcal F_b$, shape (6,).
""",
    reference=ml.change_wrench_frame,
    output=array(6),
    cases={
        "example": _wrench_example,
        "basic": _wrench_basic,
        "random": _wrench_random,
        "edge": _wrench_edge,
    },
    edge_text="the identity, zero wrenches, pure moments and pure forces, half turns",
    mistakes=[
        Mistake(
            "[Ad_T_ab] instead of its transpose: twists change frame with [Ad], "
            "wrenches with [Ad]^T, F_b = [Ad_T_ab]^T F_a",
            lambda T, F: adjoint_matrix(T) @ np.asarray(F, dtype=float),
        ),
        Mistake(
            "[Ad] of the inverse transform T_ba: F_b = [Ad_T_ab]^T F_a (T_ab, not T_ba)",
            lambda T, F: adjoint_matrix(inverse_transform(T)).T @ np.asarray(F, dtype=float),
        ),
        Mistake(
            "the wrench read as (f, m), or [Ad_T_ba] = [Ad_T_ab]^-1 used instead of "
            "[Ad_T_ab]^T (the two give the same numbers): a wrench is ordered F = (m, f), "
            "moment first, and F_b = [Ad_T_ab]^T F_a",
            lambda T, F: _swap_halves(adjoint_matrix(T).T @ _swap_halves(F)),
        ),
        Mistake(
            "the lower-left block of [Ad_T] is [p]R, not R[p]",
            lambda T, F: _adjoint_wrong_block(T).T @ np.asarray(F, dtype=float),
        ),
        Mistake(
            "the sign of the [p]R block of [Ad_T] is flipped",
            lambda T, F: adjoint_matrix(_flip_p(T)).T @ np.asarray(F, dtype=float),
        ),
    ],
)

# -- the adjoint of a transform -----------------------------------------------------------------


def adjoint(T):
    """The 6x6 adjoint [Ad_T] = [[R, 0], [[p] R, R]]."""
    ### BEGIN SOLUTION
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    p_skew = np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, :3] = p_skew @ R
    Ad[3:, 3:] = R
    return Ad
    ### END SOLUTION


def _adjoint_random(rng):
    return [Case((T,), "random transform") for T in random_transforms(rng, 10)]


def _adjoint_variant(T, block="pR", where="lower"):
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, 3:] = R
    B = skew_matrix(p) @ R if block == "pR" else R @ skew_matrix(p)
    if where == "lower":
        Ad[3:, :3] = B
    else:
        Ad[:3, 3:] = B
    return Ad


ADJOINT = Exercise(
    solution=adjoint,
    instructions=r"""
## Exercise: the adjoint of a transform

For $T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}$ the 6×6 adjoint changes the frame of a
twist ordered $(\omega, v)$:

$$[\text{Ad}_T] = \begin{bmatrix} R & 0 \\ [p]R & R \end{bmatrix}, \qquad
\mathcal V_a = [\text{Ad}_{T_{ab}}]\,\mathcal V_b .$$

Write `adjoint(T)`: `T` is a 4×4 numpy array in SE(3); return $[\text{Ad}_T]$, shape (6, 6).
""",
    reference=ml.adjoint,
    output=array(6, 6),
    cases={
        "example": lambda rng: [
            Case(
                (np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]),),
                "90° about x, p = (0, 0, 3)",
            )
        ],
        "basic": lambda rng: [
            Case(
                (np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]]),),
                "the car's T_sb, book example",
            ),
            Case((transform(np.eye(3), [1.0, 2, 3]),), "a pure translation"),
            Case((transform(rotation([0, 0, 1.0], 0.7), [0, 0, 0]),), "a pure rotation"),
        ],
        "random": _adjoint_random,
        "edge": lambda rng: [
            Case((np.eye(4),), "the identity"),
            Case((transform(rotation(unit([1, -1, 0]), np.pi), [0, -2.0, 5]),), "a half turn"),
        ],
    },
    edge_text="the identity and a half turn",
    mistakes=[
        Mistake(
            "R[p] instead of [p]R in the lower-left block",
            lambda T: _adjoint_variant(T, block="Rp"),
        ),
        Mistake(
            "[p]R in the upper-right block: [Ad_T] = [[R, 0], [[p]R, R]] for twists ordered (ω, v)",
            lambda T: _adjoint_variant(T, where="upper"),
        ),
        Mistake(
            "the sign of the [p]R block is flipped (check the signs of [p])",
            lambda T: adjoint_matrix(_flip_p(T)),
        ),
    ],
)

# -- a screw axis from its geometry -------------------------------------------------------------


def screw_axis(q, s_hat, h):
    """The screw axis S = (s_hat, -s_hat x q + h s_hat), or (0, s_hat) for h = inf."""
    ### BEGIN SOLUTION
    q = np.asarray(q, dtype=float)
    s_hat = np.asarray(s_hat, dtype=float)
    if np.isinf(h):
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])
    ### END SOLUTION


def _screw_random(rng):
    return [
        Case((rng.uniform(-3, 3, size=3), s, float(rng.uniform(-2, 2))), "random screw")
        for s in random_axes(rng, 10)
    ]


def _screw_edge(rng):
    return [
        Case((np.array([1.0, 2, 3]), unit([1, 0, 1]), np.inf), "h = inf: a pure translation"),
        Case((np.array([0, 0, 0.0]), np.array([0, -1.0, 0]), np.inf), "h = inf at the origin"),
        Case((unit([1, 1, 1]) * 4, unit([1, 1, 1]), 1.0), "q on the axis through the origin"),
        Case((np.array([5.0, -5, 0]), np.array([0, 0, 1.0]), -3.0), "a negative pitch"),
    ]


def _screw_variant(q, s, h, sign=-1.0, pitch=True, swap=False):
    q, s = np.asarray(q, dtype=float), np.asarray(s, dtype=float)
    if np.isinf(h):
        w, v = np.zeros(3), s
    else:
        w, v = s, sign * np.cross(s, q) + (h * s if pitch else 0.0)
    return np.concatenate([v, w] if swap else [w, v])


SCREW_AXIS = Exercise(
    solution=screw_axis,
    instructions=r"""
## Exercise: a screw axis from its geometry

A screw axis through the point $q$ with unit direction $\hat s$ and pitch $h$ (linear over
angular speed) is

$$\mathcal S = \begin{bmatrix} \omega \\ v \end{bmatrix}
= \begin{bmatrix} \hat s \\ -\hat s \times q + h\hat s \end{bmatrix}
\quad (h \text{ finite}), \qquad
\mathcal S = \begin{bmatrix} 0 \\ \hat s \end{bmatrix} \quad (h = \infty:
\text{a pure translation along } \hat s).$$

Write `screw_axis(q, s_hat, h)`: `q` and `s_hat` are numpy arrays of shape (3,), `h` a float,
possibly `np.inf`; return $\mathcal S$, shape (6,). (`np.cross(a, b)` is $a \times b$;
`np.isinf(h)` tests for an infinite pitch.)
""",
    reference=ml.screw_axis,
    output=array(6),
    cases={
        "example": lambda rng: [
            Case(
                (np.array([3.0, 0, 0]), np.array([0, 0, 1.0]), 2.0),
                "q = (3, 0, 0), ŝ = z, h = 2, book example",
            )
        ],
        "basic": lambda rng: [
            Case(
                (np.array([0, 0, 0.0]), np.array([0, 0, 1.0]), 0.0),
                "a revolute joint at the origin",
            ),
            Case(
                (np.array([0, 2.0, 0]), np.array([1.0, 0, 0]), 0.0),
                "a revolute axis off the origin",
            ),
            Case((np.array([1.0, 1, 0]), unit([0, 1, 1]), 0.5), "a general screw"),
        ],
        "random": _screw_random,
        "edge": _screw_edge,
    },
    edge_text="infinite pitch (pure translations), q on the axis, negative pitch",
    mistakes=[
        Mistake(
            "the sign of ŝ × q: v = -ŝ × q + h ŝ (= q × ŝ + h ŝ)",
            lambda q, s, h: _screw_variant(q, s, h, sign=1.0),
        ),
        Mistake(
            "the pitch term h ŝ left out of v",
            lambda q, s, h: _screw_variant(q, s, h, pitch=False),
        ),
        Mistake(
            "(v, ω) order: a screw axis is S = (ω, v), angular part first",
            lambda q, s, h: _screw_variant(q, s, h, swap=True),
        ),
    ],
)

ASSIGNMENT = Assignment(
    name="1.9-twists-and-wrenches",
    notebook="twists_and_wrenches",
    intro=r"""
# 1.9 Twists, screws and wrenches

Every rigid-body displacement is a motion along a screw axis, and every rigid-body velocity
(a twist) is a velocity about one. Conventions of the course: a twist is ordered
$\mathcal V = (\omega, v)$, a screw axis $\mathcal S = (\omega, v)$, a wrench
$\mathcal F = (m, f)$; $T_{ab}$ is the configuration of frame {b} in frame {a}.
""",
    exercises=(SE3_EXP, CHANGE_WRENCH_FRAME, ADJOINT, SCREW_AXIS),
)
