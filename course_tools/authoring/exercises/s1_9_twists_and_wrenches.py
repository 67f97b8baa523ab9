"""1.9 Twists, screws and wrenches: the body twist from T and its derivative, the adjoint
derived from [V_a] = T[V_b]T^-1, a twist in another frame, the turning car (three parts, in
_s1_9_scenes), a wrench in another frame derived from the power, the hand and the apple (three
parts, in _s1_9_scenes), the screw axis of a geometry and of a twist, the exponential of a
screw (G(θ) derived from the series) and the logarithm of a transform."""

from __future__ import annotations

import numpy as np

import modernrobotics_lib as ml

from ...checking.comparators import log_accept
from ...checking.model import NUMBER, POINTS_WITH_ROBUST, Case, Exercise, Mistake, array
from ..cases import (
    adjoint_matrix,
    general_poses,
    inverse_transform,
    one_of,
    random_axes,
    random_transforms,
    rotation,
    skew_matrix,
    transform,
    unit,
    vee,
)
from . import Assignment
from ._s1_9_scenes import (
    CAR_BODY_TWIST,
    CAR_SPATIAL_TWIST,
    CAR_TRANSFORM,
    LINE_OF_FORCE,
    SENSOR_WRENCH,
    WEIGHT_WRENCH,
)


def _flip_p(T) -> np.ndarray:
    """T with its translation negated: builds the mistakes of a flipped [p]R block."""
    T = np.array(T, dtype=float)
    T[:3, 3] *= -1
    return T


def _swap_halves(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return np.concatenate([x[3:], x[:3]])


def _twist_matrix(V) -> np.ndarray:
    """[V] = [[[ω], v], [0, 0]] for V = (ω, v)."""
    V = np.asarray(V, dtype=float)
    M = np.zeros((4, 4))
    M[:3, :3] = skew_matrix(V[:3])
    M[:3, 3] = V[3:]
    return M


#: The car of the book's Example 3.23: its configuration and its spatial twist.
CAR_T_SB = np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]])
CAR_V_S = np.array([0, 0, 2.0, -2, -4, 0])

# -- the body twist from T and T_dot ------------------------------------------------------------


def body_twist(T_sb, T_sb_dot):
    """V_b (6), the body twist ordered (omega_b, v_b), of the configuration T_sb (4x4) moving at
    T_sb_dot (4x4, its time derivative)."""
    ### BEGIN SOLUTION
    T = np.asarray(T_sb, dtype=float)
    T_dot = np.asarray(T_sb_dot, dtype=float)
    R, R_dot, p_dot = T[:3, :3], T_dot[:3, :3], T_dot[:3, 3]
    W = R.T @ R_dot  # [omega_b]
    return np.concatenate([[W[2, 1], W[0, 2], W[1, 0]], R.T @ p_dot])
    ### END SOLUTION


def _twist_random(rng):
    cases = []
    for T in random_transforms(rng, 12):
        V_b = rng.uniform(-2, 2, size=6)
        cases.append(Case((T, T @ _twist_matrix(V_b)), "random configuration and twist"))
    return cases


def _twist_basic(rng):
    T = transform(rotation([0, 0, 1.0], np.pi / 2), [1.0, 2, 0])
    return [
        Case((CAR_T_SB, _twist_matrix(CAR_V_S) @ CAR_T_SB), "the car, book example 3.23"),
        Case((T, T @ _twist_matrix([0, 0, 1.0, 0, 0, 0])), "spinning about its own z axis"),
        Case((T, T @ _twist_matrix([0, 0, 0, 1.0, 0, 0])), "moving along its own x axis"),
    ]


def _twist_edge(rng):
    T = random_transforms(rng, 1)[0]
    half = transform(rotation(unit([1, -1, 0]), np.pi), [0, 3.0, -1])
    return [
        Case((T, np.zeros((4, 4))), "at rest: Ṫ = 0"),
        Case((np.eye(4), _twist_matrix([0.3, -0.2, 0.1, 1, 2, 3])), "T = I: V_b = V_s"),
        Case((half, half @ _twist_matrix([1.0, 0, 0.5, -1, 2, 0])), "a half turn"),
        Case((T, _twist_matrix([0, 0, 0, 1.0, -1, 2]) @ T), "a pure translation in {s}"),
    ]


def _twist_parts(T, T_dot):
    T, T_dot = np.asarray(T, dtype=float), np.asarray(T_dot, dtype=float)
    return T[:3, :3], T[:3, 3], T_dot[:3, :3], T_dot[:3, 3]


def _body_twist_written_out(T, T_dot) -> np.ndarray:
    R, p, R_dot, p_dot = _twist_parts(T, T_dot)
    return np.concatenate([vee(R.T @ R_dot), R.T @ p_dot])


def _spatial_twist_written_out(T, T_dot) -> np.ndarray:
    R, p, R_dot, p_dot = _twist_parts(T, T_dot)
    W = R_dot @ R.T
    return np.concatenate([vee(W), p_dot - W @ p])


BODY_TWIST = Exercise(
    solution=body_twist,
    instructions=r"""
## Exercise: the body twist from $T$ and $\dot T$

A body moves with the configuration $T_{sb}(t) = \begin{bmatrix} R & p \\ 0 & 1\end{bmatrix}$.
As $R^{-1}\dot R = [\omega_b]$ for rotations, for transforms

$$T_{sb}^{-1}\dot T_{sb} = [\mathcal V_b] = \begin{bmatrix} [\omega_b] & v_b \\ 0 & 0
\end{bmatrix}, \qquad \mathcal V_b = \begin{bmatrix} \omega_b \\ v_b \end{bmatrix}:$$

$\omega_b$ is the angular velocity written in {b}, $v_b$ the linear velocity of the origin of
{b} written in {b}. Work out the blocks of $T^{-1}\dot T$ (with
$T^{-1} = \begin{bmatrix} R^{\mathsf T} & -R^{\mathsf T}p \\ 0 & 1 \end{bmatrix}$ and
$\dot T = \begin{bmatrix} \dot R & \dot p \\ 0 & 0 \end{bmatrix}$) before you code them. (The
spatial twist $\mathcal V_s$, from $\dot T T^{-1}$, is another vector: it is not asked here.)

Write `body_twist(T_sb, T_sb_dot)`: `T_sb` is a 4×4 transform and `T_sb_dot` its time
derivative (a 4×4 numpy array whose last row is 0); return $\mathcal V_b$ ordered
$(\omega_b, v_b)$, shape (6,).

{{accepted}}
""",
    reference=ml.body_twist,
    output=array(6),
    cases={
        "example": lambda rng: [
            Case(
                (CAR_T_SB, _twist_matrix([0, 0, 2.0, -2, -4, 0]) @ CAR_T_SB),
                "the car of book example 3.23: V_s = (0, 0, 2, -2, -4, 0)",
            )
        ],
        "basic": _twist_basic,
        "random": _twist_random,
        "edge": _twist_edge,
    },
    edge_text="a body at rest, T = I, a half turn, a pure translation",
    mistakes=[
        Mistake(
            "the spatial twist V_s (from Ṫ T^-1) instead of the body twist V_b (from T^-1 Ṫ)",
            lambda T, Td: _spatial_twist_written_out(T, Td),
        ),
        Mistake(
            "(v, ω) order: a twist is V = (ω, v), angular part first",
            lambda T, Td: _swap_halves(_body_twist_written_out(T, Td)),
        ),
        Mistake(
            "v_b taken as ṗ: that is the velocity of {b}'s origin written in {s}; v_b = R^T ṗ",
            lambda T, Td: np.concatenate(
                [_body_twist_written_out(T, Td)[:3], _twist_parts(T, Td)[3]]
            ),
        ),
        Mistake(
            "the sign of ω_b is flipped (the entries of [ω_b] read with the wrong sign, or "
            "Ṙ^T R = -[ω_b])",
            lambda T, Td: _body_twist_written_out(T, Td) * np.array([-1.0, -1, -1, 1, 1, 1]),
        ),
        Mistake(
            "T Ṫ without the inverse: [V_b] = T^-1 Ṫ",
            lambda T, Td: np.concatenate(
                [
                    vee(_twist_parts(T, Td)[0] @ _twist_parts(T, Td)[2]),
                    _twist_parts(T, Td)[0] @ _twist_parts(T, Td)[3],
                ]
            ),
        ),
        Mistake(
            "v_b = R^T v_s: the spatial v_s is the velocity of the point of the body at the "
            "origin of {s}, not of {b}'s origin; v_b = R^T ṗ",
            lambda T, Td: np.concatenate(
                [
                    _body_twist_written_out(T, Td)[:3],
                    _twist_parts(T, Td)[0].T @ _spatial_twist_written_out(T, Td)[3:],
                ]
            ),
        ),
        Mistake(
            "ω_b with the spatial v_s: both halves come from the same matrix, T^-1 Ṫ",
            lambda T, Td: np.concatenate(
                [_body_twist_written_out(T, Td)[:3], _spatial_twist_written_out(T, Td)[3:]]
            ),
        ),
    ],
)

# -- the adjoint of a transform -----------------------------------------------------------------


def adjoint(T):
    """[Ad_T] (6x6), the adjoint representation of the transform T (4x4), for twists ordered
    (omega, v)."""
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


def _adjoint_rotation_transposed(T) -> np.ndarray:
    Ad = adjoint_matrix(T)
    R = np.asarray(T, dtype=float)[:3, :3]
    Ad[:3, :3] = Ad[3:, 3:] = R.T
    return Ad


def _adjoint_p_only(T) -> np.ndarray:
    Ad = adjoint_matrix(T)
    Ad[3:, :3] = skew_matrix(np.asarray(T, dtype=float)[:3, 3])
    return Ad


ADJOINT = Exercise(
    solution=adjoint,
    kind="derive",
    instructions=r"""
## Exercise: the adjoint of a transform

One motion of a body has a twist in every frame. Let $T = T_{ab} = \begin{bmatrix} R & p \\
0 & 1 \end{bmatrix}$ be the configuration of {b} in {a}, and $\mathcal V_b = (\omega_b, v_b)$ a
twist written in {b}, with its matrix $[\mathcal V_b] = \begin{bmatrix} [\omega_b] & v_b \\
0 & 0 \end{bmatrix}$. The same motion written in {a} is the twist whose matrix is

$$[\mathcal V_a] = T\,[\mathcal V_b]\,T^{-1}$$

(for a moving frame $T_{sb}$: $[\mathcal V_s] = \dot T T^{-1} = T (T^{-1}\dot T) T^{-1}$).
$\mathcal V_a$ depends linearly on $\mathcal V_b$: $\mathcal V_a = [\text{Ad}_T]\,\mathcal V_b$
for a 6×6 matrix $[\text{Ad}_T]$, the adjoint of $T$. Multiply out the three 4×4 matrices by
blocks, with $T^{-1} = \begin{bmatrix} R^{\mathsf T} & -R^{\mathsf T}p \\ 0 & 1
\end{bmatrix}$ and the identities $R[\omega]R^{\mathsf T} = [R\omega]$ and $[a]\,b = a \times b
= -[b]\,a$, and read off how $\omega_a$ and $v_a$ depend on $\omega_b$ and $v_b$.

Write `adjoint(T)`: `T` is a 4×4 numpy array in SE(3); return $[\text{Ad}_T]$, 6×6, for twists
ordered $(\omega, v)$. Check it: for a random $T$ and $\mathcal V$, the vector of
$T[\mathcal V]T^{-1}$ must be $[\text{Ad}_T]\mathcal V$.

{{accepted}}
""",
    reference=ml.adjoint,
    output=array(6, 6),
    cases={
        "example": one_of(
            Case(
                (np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]),),
                "90° about x, p = (0, 0, 3)",
            ),
            *general_poses(lambda R, p: (transform(R, p),)),
        ),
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
            Case((transform(np.eye(3), [0, 0, 1e3]),), "a far origin, no rotation"),
        ],
    },
    edge_text="the identity, a half turn, a far origin",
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
        Mistake(
            "[p] without R in the lower-left block: it is [p]R",
            lambda T: _adjoint_p_only(T),
        ),
        Mistake(
            "R^T in the diagonal blocks: [Ad_T] = [[R, 0], [[p]R, R]] with T's own R",
            lambda T: _adjoint_rotation_transposed(T),
        ),
        Mistake(
            "[Ad] of the inverse transform (R^T and -R^T p used): [Ad_T] is built from T's own "
            "R and p",
            lambda T: adjoint_matrix(inverse_transform(T)),
        ),
    ],
)

# -- a twist in another frame -------------------------------------------------------------------


def change_twist_frame(T_ab, V_b):
    """V_a (6), the twist V_b (6, written in {b}) written in {a}, twists ordered (omega, v); T_ab
    (4x4) is the configuration of {b} in {a}."""
    ### BEGIN SOLUTION
    T_ab = np.asarray(T_ab, dtype=float)
    V_b = np.asarray(V_b, dtype=float)
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    omega_a = R @ V_b[:3]
    v_a = np.cross(p, omega_a) + R @ V_b[3:]
    return np.concatenate([omega_a, v_a])
    ### END SOLUTION


def _twist_frame_random(rng):
    return [
        Case((T, rng.uniform(-3, 3, size=6)), "random transform and twist")
        for T in random_transforms(rng, 12)
    ]


def _twist_frame_edge(rng):
    T = random_transforms(rng, 1)[0]
    return [
        Case((np.eye(4), np.array([1.0, -2, 3, -4, 5, -6])), "T = I"),
        Case((T, np.zeros(6)), "a body at rest"),
        Case((T, np.array([0, 0, 0, 1.0, 2, -1])), "a pure translation: ω = 0"),
        Case((T, np.array([0.5, -1, 2, 0, 0, 0])), "a pure rotation about the origin of {b}"),
        Case(
            (
                transform(rotation(unit([1, 1, 0]), np.pi), [0, 0, 4.0]),
                np.array([0, 1.0, 0, 2, 0, 1]),
            ),
            "a half turn",
        ),
    ]


CHANGE_TWIST_FRAME = Exercise(
    solution=change_twist_frame,
    instructions=r"""
## Exercise: a twist in another frame

The same motion has a twist in every frame. Knowing it in {b} and the configuration $T_{ab}$ of
{b} in {a}, the subscripts cancel:

$$\mathcal V_a = [\text{Ad}_{T_{ab}}]\,\mathcal V_b, \qquad
\omega_a = R\,\omega_b, \quad v_a = [p]R\,\omega_b + R\,v_b = p \times \omega_a + R\,v_b .$$

(The book's car: $\mathcal V_s = [\text{Ad}_{T_{sb}}]\mathcal V_b$.)

Write `change_twist_frame(T_ab, V_b)`: `T_ab` is a 4×4 transform and `V_b` a twist in {b}
ordered $(\omega, v)$, shape (6,) (numpy arrays); return $\mathcal V_a$, shape (6,). You may
call your `adjoint`.

{{accepted}}
""",
    reference=ml.change_twist_frame,
    output=array(6),
    cases={
        "example": lambda rng: [
            Case(
                (CAR_T_SB, np.array([0, 0, -2.0, 2.8, 4, 0])),
                "the car: V_b to V_s, book example 3.23",
            )
        ],
        "basic": lambda rng: [
            Case(
                (transform(np.eye(3), [1.0, 0, 0]), np.array([0, 0, 1.0, 0, 0, 0])),
                "spinning about z at x = 1",
            ),
            Case(
                (
                    transform(rotation([0, 0, 1.0], np.pi / 2), [0, 0, 0]),
                    np.array([1.0, 0, 0, 0, 1, 0]),
                ),
                "a quarter turn, no translation",
            ),
            Case(
                (
                    transform(rotation(unit([1, 2, 2]), 1.0), [1.0, -1, 2]),
                    np.array([0.2, -0.1, 0.3, 1, 2, -3.0]),
                ),
                "general",
            ),
        ],
        "random": _twist_frame_random,
        "edge": _twist_frame_edge,
    },
    edge_text="T = I, a body at rest, pure translations and rotations, a half turn",
    mistakes=[
        Mistake(
            "[Ad_T_ab]^T instead of [Ad_T_ab]: twists change frame with [Ad], wrenches with "
            "its transpose",
            lambda T, V: adjoint_matrix(T).T @ np.asarray(V, dtype=float),
        ),
        Mistake(
            "[Ad] of the inverse transform T_ba: V_a = [Ad_T_ab] V_b (the subscripts cancel)",
            lambda T, V: adjoint_matrix(inverse_transform(T)) @ np.asarray(V, dtype=float),
        ),
        Mistake(
            "the twist read as (v, ω): a twist is ordered V = (ω, v), angular part first",
            lambda T, V: _swap_halves(adjoint_matrix(T) @ _swap_halves(V)),
        ),
        Mistake(
            "the p × ω_a term left out: v_a = p × ω_a + R v_b",
            lambda T, V: np.concatenate(
                [
                    np.asarray(T)[:3, :3] @ np.asarray(V)[:3],
                    np.asarray(T)[:3, :3] @ np.asarray(V)[3:],
                ]
            ),
        ),
        Mistake(
            "the sign of the [p]R block flipped (ω_a × p instead of p × ω_a)",
            lambda T, V: adjoint_matrix(_flip_p(T)) @ np.asarray(V, dtype=float),
        ),
        Mistake(
            "R[p] instead of [p]R in the lower-left block of [Ad_T_ab]",
            lambda T, V: _adjoint_variant(T, block="Rp") @ np.asarray(V, dtype=float),
        ),
    ],
)

# -- a wrench in another frame ------------------------------------------------------------------


def change_wrench_frame(T_ab, F_a):
    """F_b (6), the wrench F_a (6, written in {a}) written in {b}, wrenches ordered (m, f); T_ab
    (4x4) is the configuration of {b} in {a}."""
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


def _adjoint_wrong_block(T) -> np.ndarray:
    Ad = adjoint_matrix(T)
    T = np.asarray(T, dtype=float)
    Ad[3:, :3] = T[:3, :3] @ skew_matrix(T[:3, 3])
    return Ad


CHANGE_WRENCH_FRAME = Exercise(
    solution=change_wrench_frame,
    kind="derive",
    instructions=r"""
## Exercise: a wrench in another frame

A wrench is ordered $\mathcal F = (m, f)$: the moment first, the force second. When a body
moving with the twist $\mathcal V$ is loaded by the wrench $\mathcal F$, both written in the
same frame, the power delivered is $\mathcal V^{\mathsf T}\mathcal F = \omega \cdot m + v \cdot f$.
Power is a physical quantity: it is the same whichever frame both are written in,

$$\mathcal V_a^{\mathsf T}\mathcal F_a = \mathcal V_b^{\mathsf T}\mathcal F_b
\quad\text{for every motion } \mathcal V_b, \qquad
\text{where } \mathcal V_a = [\text{Ad}_{T_{ab}}]\,\mathcal V_b$$

(your `adjoint`). Work out from this how $\mathcal F_b$ follows from $\mathcal F_a$ (try each
basis twist $\mathcal V_b = e_k$ if you are unsure what "for every" buys you).

Write `change_wrench_frame(T_ab, F_a)`: `T_ab` (a 4×4 numpy array) is the configuration of
frame {b} in frame {a}, `F_a` (shape (6,)) a wrench in {a}; return $\mathcal F_b$, the same
wrench in {b}, shape (6,). You may call your `adjoint`.

{{accepted}}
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
        Mistake(
            "the moment of the force about the new origin left out: m_b = R^T (m_a - p × f_a), "
            "not R^T m_a",
            lambda T, F: np.concatenate(
                [
                    np.asarray(T)[:3, :3].T @ np.asarray(F)[:3],
                    np.asarray(T)[:3, :3].T @ np.asarray(F)[3:],
                ]
            ),
        ),
    ],
)

# -- a screw axis from its geometry -------------------------------------------------------------


def screw_axis(q, s_hat, h):
    """S (6), ordered (omega, v), of the screw axis through the point q (3) along the unit vector
    s_hat (3) with the pitch h (a float; inf for a pure translation)."""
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
        Case((np.array([1.0, -2, 0.5]), unit([-1, 2, 2]), 0.0), "pitch 0: a revolute joint"),
        Case((np.array([2.0, 0, 0]), np.array([0, 0, -1.0]), 1e3), "a very large finite pitch"),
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

Write `screw_axis(q, s_hat, h)`: `q` and `s_hat` are numpy arrays of shape (3,) (`s_hat` of
norm 1), `h` a float: any finite pitch (0 for a revolute joint, negative for a left-handed
screw), or `np.inf` for a pure translation, where `q` is ignored. The only infinite pitch the
checks pass is `np.inf` (+∞); −∞ is not a pitch of this course and is never passed (an infinite
pitch has no sign: a translation along $-\hat s$ has the direction $-\hat s$). Return
$\mathcal S$, shape (6,). (`np.cross(a, b)` is $a \times b$; `np.isinf(h)` or `h == np.inf`
tests for an infinite pitch.)

{{accepted}}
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
    edge_text="infinite pitch (pure translations), q on the axis, negative, zero and very "
    "large finite pitches",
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
        Mistake(
            "the pitch term subtracted: v = -ŝ × q + h ŝ",
            lambda q, s, h: _screw_variant(q, s, -h),
        ),
    ],
)

# -- the screw of a twist: its pitch and a point of its axis ------------------------------------


def screw_pitch(V):
    """The pitch h (a float) of the screw of the twist V (6), ordered (omega, v), with omega
    nonzero."""
    ### BEGIN SOLUTION
    V = np.asarray(V, dtype=float)
    w, v = V[:3], V[3:]
    return float(w @ v / (w @ w))
    ### END SOLUTION


def screw_point(V):
    """q (3), the point of the screw axis of the twist V (6, ordered (omega, v), omega nonzero)
    nearest the origin."""
    ### BEGIN SOLUTION
    V = np.asarray(V, dtype=float)
    w, v = V[:3], V[3:]
    return np.cross(w, v) / (w @ w)
    ### END SOLUTION


def _pitch_reference(V):
    w, v = np.asarray(V, dtype=float)[:3], np.asarray(V, dtype=float)[3:]
    return float(np.dot(w, v) / np.dot(w, w))


def _point_reference(V):
    w, v = np.asarray(V, dtype=float)[:3], np.asarray(V, dtype=float)[3:]
    return np.cross(w, v) / np.dot(w, w)


def _twist_of_screw(q, s_hat, h, rate) -> np.ndarray:
    """V = S θ̇ for the screw (q, ŝ, h) turning at θ̇ = rate (written out)."""
    s = unit(s_hat)
    return np.concatenate([s, -np.cross(s, q) + h * s]) * rate


def _screw_of_twist_random(rng):
    cases = []
    for s in random_axes(rng, 12):
        q = rng.uniform(-3, 3, size=3)
        h, rate = float(rng.uniform(-2, 2)), float(rng.uniform(0.2, 3))
        cases.append(Case((_twist_of_screw(q, s, h, rate),), "a random screw motion"))
    return cases


def _screw_of_twist_basic(rng):
    return [
        Case((CAR_V_S,), "the car's spatial twist, book example 3.23"),
        Case((np.array([0, 0, 1.0, 0, 0, 0]),), "a rotation about z through the origin"),
        Case(
            (_twist_of_screw([0, 2.0, 0], [1, 0, 0], 0.0, 1.5),), "a revolute joint off the origin"
        ),
        Case((_twist_of_screw([1.0, 1, 0], [0, 1, 1], 0.5, 2.0),), "a general screw"),
    ]


def _screw_of_twist_edge(rng):
    return [
        Case((_twist_of_screw([0, 0, 0.0], [1, -2, 2], 3.0, 1.0),), "the axis through the origin"),
        Case((_twist_of_screw([5.0, -5, 0], [0, 0, 1], -3.0, 1.0),), "a negative pitch"),
        Case((_twist_of_screw([1.0, 2, 3], [1, 1, 0], 0.7, 1e-3),), "a slow motion, ‖ω‖ = 1e-3"),
        Case((_twist_of_screw([-1.0, 0, 2], [0, -1, 1], 0.2, 50.0),), "a fast motion, ‖ω‖ = 50"),
        Case(
            (_twist_of_screw([2.0, 0, 0], [3, 0, 4], 1.0, 2.0),),
            "q given off the nearest point: the answer is the point of the axis nearest 0",
        ),
    ]


_SCREW_OF_TWIST = r"""
A twist $\mathcal V = (\omega, v)$ with $\omega \ne 0$ is a motion along a screw axis: a
rotation at the rate $\dot\theta = \|\omega\|$ about the axis through a point $q$ with the
direction $\hat s = \omega/\|\omega\|$, combined with a translation along it, $h\dot\theta$
per second (the pitch $h$). Work it out from
$\mathcal V = \mathcal S\dot\theta$ with $\mathcal S = (\hat s, -\hat s \times q + h\hat s)$:
dot $v$ with $\hat s$ for the pitch; cross $\hat s$ with $v$ for the point (choose $q$ on the
axis nearest the origin, so that $\hat s \cdot q = 0$).
"""

SCREW_PITCH = Exercise(
    solution=screw_pitch,
    instructions=r"""
## Exercise: the pitch of a twist's screw
"""
    + _SCREW_OF_TWIST
    + r"""
Write `screw_pitch(V)`: `V` is a twist ordered $(\omega, v)$, a numpy array of shape (6,) with
$\omega \ne 0$ (a pure translation, $\omega = 0$, has the pitch $h = \infty$; it is never
passed); return the pitch $h$ (linear over angular speed), a number.

{{accepted}}
""",
    reference=_pitch_reference,
    output=NUMBER,
    cases={
        "example": lambda rng: [
            Case((np.array([0, 0, 2.0, 0, -6, 4]),), "the screw through (3, 0, 0) along z, θ̇ = 2")
        ],
        "basic": _screw_of_twist_basic,
        "random": _screw_of_twist_random,
        "edge": _screw_of_twist_edge,
    },
    edge_text="an axis through the origin, a negative pitch, slow and fast motions",
    mistakes=[
        Mistake(
            "ω · v not divided by ‖ω‖^2: h = ω · v / ‖ω‖^2 (ŝ · v / θ̇ with θ̇ = ‖ω‖)",
            lambda V: float(np.dot(np.asarray(V)[:3], np.asarray(V)[3:])),
        ),
        Mistake(
            "ω · v divided by ‖ω‖ only: ŝ · v is h θ̇, so divide once more by θ̇ = ‖ω‖",
            lambda V: float(
                np.dot(np.asarray(V)[:3], np.asarray(V)[3:]) / np.linalg.norm(np.asarray(V)[:3])
            ),
        ),
        Mistake(
            "‖v‖ / ‖ω‖: v also holds the rotation's -ŝ × q θ̇; only its part along ŝ is the pitch",
            lambda V: float(np.linalg.norm(np.asarray(V)[3:]) / np.linalg.norm(np.asarray(V)[:3])),
        ),
        Mistake(
            "(v, ω) order: a twist is V = (ω, v), angular part first",
            lambda V: _pitch_reference(_swap_halves(V)),
        ),
    ],
)

SCREW_POINT = Exercise(
    solution=screw_point,
    instructions=r"""
## Exercise: a point on a twist's screw axis
"""
    + _SCREW_OF_TWIST
    + r"""
Write `screw_point(V)`: `V` is a twist ordered $(\omega, v)$, a numpy array of shape (6,) with
$\omega \ne 0$ (a pure translation has no axis point; it is never passed); return the point
$q$ of the screw axis nearest the origin, shape (3,). Check your answer: $\omega \cdot q = 0$,
and `screw_axis(q, ω/‖ω‖, h) * ‖ω‖` gives `V` back.

{{accepted}}
""",
    reference=_point_reference,
    output=array(3),
    cases={
        "example": lambda rng: [
            Case((np.array([0, 0, 2.0, 0, -6, 4]),), "the screw through (3, 0, 0) along z, θ̇ = 2")
        ],
        "basic": _screw_of_twist_basic,
        "random": _screw_of_twist_random,
        "edge": _screw_of_twist_edge,
    },
    edge_text="an axis through the origin, a negative pitch, slow and fast motions, a q given "
    "off the nearest point",
    mistakes=[
        Mistake(
            "v × ω instead of ω × v: the sign of the cross product (q = ω × v / ‖ω‖^2)",
            lambda V: -_point_reference(V),
        ),
        Mistake(
            "ω × v divided by ‖ω‖ only: ŝ × v = q θ̇, so divide once more by θ̇ = ‖ω‖",
            lambda V: _point_reference(V) * np.linalg.norm(np.asarray(V)[:3]),
        ),
        Mistake(
            "ω × v not divided by ‖ω‖^2",
            lambda V: _point_reference(V) * float(np.dot(np.asarray(V)[:3], np.asarray(V)[:3])),
        ),
        Mistake(
            "(v, ω) order: a twist is V = (ω, v), angular part first",
            lambda V: _point_reference(_swap_halves(V)),
        ),
    ],
)

# -- the exponential of a screw -----------------------------------------------------------------


def _screw(q, s_hat, h):
    """The screw axis (ω, v) through ``q`` along the unit ``s_hat`` with pitch ``h``."""
    s_hat = np.asarray(s_hat, dtype=float)
    return np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])


def se3_exp(S, theta):
    """The 4x4 transform of the motion along the unit screw axis S (6, ordered (omega, v)) by
    theta (any float)."""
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


def _se3_exp_terms(S, theta, *, swap=False, theta_in_G=True, c=1.0, G=True, d=1.0, k2=None):
    S = np.asarray(S, dtype=float)
    w, v = (S[3:], S[:3]) if swap else (S[:3], S[3:])
    K = skew_matrix(w)
    if G:
        Gm = (
            np.eye(3) * (theta if theta_in_G else 1.0)
            + c * (1 - np.cos(theta)) * K
            + (theta - np.sin(theta) if k2 is None else k2(theta)) * K @ K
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
        Case((np.concatenate([unit([1, -2, -3]), [0.5, 1, -2.0]]), np.pi), "θ = π, mixed signs"),
        Case((np.concatenate([unit([0, 1, -1]), [0, 0, 0]]), 12.0), "θ = 12, through the origin"),
    ]


def _se3_exp_robust(rng):
    S = np.concatenate([unit([1, -2, 2]), [1.0, 0.5, -1.5]])
    return [
        Case((S, 5e-7), "θ = 5e-7: below a shortcut threshold of 1e-6, yet R - I is about 5e-7"),
        Case((S, -8e-7), "θ = -8e-7"),
        Case((np.concatenate([unit([0, 3, 4]), [2.0, 0, 0]]), 3e-7), "θ = 3e-7"),
    ]


SE3_EXP = Exercise(
    solution=se3_exp,
    kind="derive",
    points=POINTS_WITH_ROBUST,
    robust_text="θ = 5e-7 and nearby, below the book's NearZero threshold of 1e-6 on ‖ωθ‖, "
    "where a shortcut R = I is wrong by θ, more than the comparison's tolerance",
    instructions=r"""
## Exercise: the exponential of a screw

A screw axis is ordered $\mathcal S = (\omega, v)$: angular part first (`S[:3]`), linear part
second (`S[3:]`). Either $\|\omega\| = 1$, or $\omega = 0$ and $\|v\| = 1$ (a pure translation).
Moving along it by $\theta$ (an angle in radians; a distance when $\omega = 0$) from the
identity gives the matrix exponential

$$e^{[\mathcal S]\theta} = \sum_{k=0}^{\infty} \frac{([\mathcal S]\theta)^k}{k!}, \qquad
[\mathcal S] = \begin{bmatrix} [\omega] & v \\ 0 & 0 \end{bmatrix}.$$

Work out the powers $[\mathcal S]^k$ by blocks: the upper-left block of the sum is the
rotation $e^{[\omega]\theta}$ (Rodrigues' formula of 1.7), the upper-right block is a 3×3 matrix
series $G(\theta)$ times $v$. Sum $G(\theta)$ in closed form as you did for Rodrigues' formula:
with $\|\omega\| = 1$, $[\omega]^3 = -[\omega]$, so every power reduces to $[\omega]$ or
$[\omega]^2$, and the coefficients are pieces of the series of $\sin\theta$ and $\cos\theta$.
Check your $G$ for $\omega = 0$: the motion is then a pure translation by $v\theta$.

Write `se3_exp(S, theta)`: `S` is a numpy array of shape (6,), `theta` a float of any sign and
size; return the 4×4 transformation matrix. Tell the two kinds of screw axis apart by
$\omega = 0$ exactly (`not S[:3].any()`); your closed form is exact for every θ, so no other
threshold is needed. Rodrigues' formula is the one of 1.7: copy your own code into this
notebook if you like.

{{accepted}}
""",
    reference=ml.transform_from_screw_axis,
    output=array(4, 4, group="SE3"),
    cases={
        "example": one_of(
            Case(
                (np.array([0, 0, 1.0, 0, -3, 2]), np.pi / 2),
                "screw through q = (3, 0, 0) along z, pitch 2, a quarter turn",
            ),
            Case(
                (_screw([1.0, 2, 0], [0, 0, 1.0], 0.5), 1.2),
                "screw through q = (1, 2, 0) along z, pitch 0.5, θ = 1.2",
            ),  # fmt: skip
            Case(
                (_screw([0.0, 1, 2], unit([1, 2, 2]), 1.5), 0.9),
                "screw through q = (0, 1, 2) along (1, 2, 2)/3, pitch 1.5, θ = 0.9",
            ),  # fmt: skip
            Case(
                (_screw([2.0, -1, 1], unit([2, -1, 2]), -0.8), 2.0),
                "screw through q = (2, -1, 1) along (2, -1, 2)/3, pitch -0.8, θ = 2",
            ),  # fmt: skip
        ),
        "basic": lambda rng: [
            Case((np.array([0, 0, 1.0, 0, 0, 0]), np.pi / 2), "pure rotation about z"),
            Case((np.array([0, 0, 0, 1.0, 0, 0]), 2.0), "pure translation along x"),
            Case((np.array([1.0, 0, 0, 0, 2, 0]), 1.0), "rotation about an axis off the origin"),
            Case((np.concatenate([unit([1, 1, 1]), [0.5, -1, 2]]), 0.7), "a general screw"),
        ],
        "random": _se3_exp_random,
        "edge": _se3_exp_edge,
        "robust": _se3_exp_robust,
    },
    edge_text="θ = 0, a tiny θ = 1e-9, θ = π and 2π, pure translations (ω = 0), negative and "
    "large θ",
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
        Mistake(
            "a shortcut T = I for small θ: the formulas are exact for every θ",
            lambda S, t: np.eye(4) if abs(t) < 1e-2 else _se3_exp_terms(S, t),
        ),
        Mistake(
            "(1 - sin θ) in place of (θ - sin θ) in front of [ω]^2 in G(θ): "
            "G(θ) = I θ + (1 - cos θ)[ω] + (θ - sin θ)[ω]^2",
            lambda S, t: _se3_exp_terms(S, t, k2=lambda t: 1 - np.sin(t)),
        ),
        Mistake(
            "(θ + sin θ) in place of (θ - sin θ) in front of [ω]^2 in G(θ)",
            lambda S, t: transform(
                rotation(np.asarray(S)[:3], t),
                (
                    np.eye(3) * t
                    + (1 - np.cos(t)) * skew_matrix(np.asarray(S)[:3])
                    + (t + np.sin(t))
                    * skew_matrix(np.asarray(S)[:3])
                    @ skew_matrix(np.asarray(S)[:3])
                )
                @ np.asarray(S, dtype=float)[3:],
            ),
        ),
    ],
)

# -- the logarithm of a transform ---------------------------------------------------------------


def log_se3(T):
    """The exponential coordinates (6), ordered (omega, v), of the transform T (4x4), with the
    angle in [0, pi]."""
    ### BEGIN SOLUTION
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    # the log of R, as in 1.7
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    theta = np.arccos(c)
    w_sin = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    if theta == 0:
        return np.concatenate([np.zeros(3), p])
    if c >= 0:
        w = w_sin / np.sin(theta)
    else:
        B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
        k = int(np.argmax(np.diag(B)))
        w = B[:, k] / np.sqrt(B[k, k])
        if w @ w_sin < 0:
            w = -w
    K = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    G_inv = np.eye(3) / theta - K / 2 + (1 / theta - 1 / (2 * np.tan(theta / 2))) * (K @ K)
    return np.concatenate([w * theta, G_inv @ p * theta])
    ### END SOLUTION


def _log6_random(rng):
    cases = []
    for w, t in zip(random_axes(rng, 12), rng.uniform(0.05, np.pi - 0.05, size=12)):
        cases.append(
            Case(
                (transform(rotation(w, float(t)), rng.uniform(-3, 3, size=3)),), "random transform"
            )
        )
    return cases


def _half_turn(w) -> np.ndarray:
    """The rotation by π about the unit axis w, 2 w w^T - I, built so that its trace is -1."""
    w = unit(w)
    return 2 * np.outer(w, w) - np.eye(3)


def _log6_edge(rng):
    mixed = unit([1, -2, 2])
    p = np.array([1.0, -0.5, 2])
    return [
        Case((np.eye(4),), "the identity"),
        Case((transform(np.eye(3), [3.0, -1, 2]),), "a pure translation: θ = 0, (0, p)"),
        Case((transform(rotation(mixed, 1e-7), p),), "tiny θ = 1e-7"),
        Case(
            (transform(rotation(mixed, 5e-7), p),), "θ = 5e-7: below a shortcut threshold of 1e-6"
        ),
        Case((transform(_half_turn([1, -2, 2]), p),), "θ = π about an axis whose signs mix (±)"),
        Case((transform(np.diag([-1.0, 1, -1]), p),), "θ = π about y (±)"),
        Case((transform(rotation(unit([-2, 1, 1]), np.pi - 1e-3), p),), "θ = π - 1e-3"),
        Case(
            (transform(rotation(unit([0, 0, 1.0]), 1.0), [2.0, 0, 0]),),
            "a rotation about a far axis",
        ),
    ]


def _log6_robust(rng):
    p = np.array([1.0, 2, 3])
    return [
        Case((transform(rotation(unit([1, -2, 2]), np.pi - 1e-7), p),), "θ = π - 1e-7"),
        Case((transform(rotation(unit([2, 3, -6]), np.pi - 1e-9), p),), "θ = π - 1e-9"),
        Case((transform(rotation(unit([-2, 1, 1]), np.pi - 1e-5), p),), "θ = π - 1e-5"),
        Case(
            (transform(rotation(unit([1, -2, 2]), np.pi), p),),
            "θ = π by Rodrigues' formula: tr R rounds just off -1 (±)",
        ),
    ]


def _log6_flipped_at_pi(T):
    x = _log6_written_out(T)
    if abs(np.linalg.norm(x[:3]) - np.pi) > 1e-9:
        return None
    x[:3] *= -1
    return x


def _log6_written_out(T, *, half=-0.5, theta_on_v=True, g_inv=True, small=0.0, cot=0.5):
    """The solution's formulas, written out again (the mistakes vary them)."""
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    theta = float(np.arccos(c))
    w_sin = vee(R - R.T) / 2
    if theta <= small:
        return np.concatenate([np.zeros(3), p])
    if c >= 0:
        w = w_sin / np.sin(theta)
    else:
        B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
        k = int(np.argmax(np.diag(B)))
        w = B[:, k] / np.sqrt(B[k, k])
        w = -w if w @ w_sin < 0 else w
    K = skew_matrix(w)
    G_inv = np.eye(3) / theta
    if g_inv:
        G_inv = G_inv + half * K + (1 / theta - cot / np.tan(theta / 2)) * K @ K
    v = G_inv @ p
    return np.concatenate([w * theta, v * theta if theta_on_v else v])


LOG_SE3 = Exercise(
    solution=log_se3,
    points=POINTS_WITH_ROBUST,
    robust_text="rotations close to a half turn about an axis off the coordinate axes "
    "(θ = π - 1e-5, π - 1e-7, π - 1e-9, and a half turn whose trace rounds just off -1), "
    "where the book's (R - R^T)/(2 sin θ) loses its digits and its tr R = -1 branch is not "
    "reached",
    instructions=r"""
## Exercise: the logarithm of a transform

The inverse of `se3_exp`: for $T = \begin{bmatrix} R & p \\ 0 & 1\end{bmatrix}$ find the
exponential coordinates $\mathcal S\theta = (\hat\omega\theta, v\theta)$, with
$\theta \in [0, \pi]$, such that $e^{[\mathcal S]\theta} = T$.

1. $\hat\omega\theta = \log R$, exactly as in 1.7 (copy your own `log_so3` into this
   notebook, with its steps: clip, `theta == 0`, the antisymmetric part for $c \ge 0$, the
   symmetric part and the sign for $c < 0$).
2. If $\theta = 0$ ($R = I$): a pure translation, $\mathcal S\theta = (0, p)$: $v\theta = p$.
3. Otherwise $p = G(\theta)\,v$ with the $G$ of `se3_exp`, so $v = G^{-1}(\theta)\,p$ with
   $$G^{-1}(\theta) = \frac1\theta I - \frac12[\hat\omega]
     + \Big(\frac1\theta - \frac12\cot\frac\theta2\Big)[\hat\omega]^2 ,$$
   and the result is $(\hat\omega\theta, v\theta)$: both halves multiplied by θ. (No
   other threshold: for every θ > 0 this is accurate, and a shortcut $(0, p)$ for small θ is
   wrong by about θ‖p‖.)

Write `log_se3(T)`: `T` is a 4×4 transform (a numpy array); return $\mathcal S\theta$, shape
(6,), ordered $(\omega, v)$.

{{accepted}}
""",
    reference=ml.exp_coords_from_transform,
    output=array(6),
    compared="At θ = π both logarithms are accepted (the axis -ω̂, with its own v); a rotation "
    "part longer than π is not.",
    cases={
        "example": lambda rng: [
            Case(
                (ml.transform_from_screw_axis([0, 0, 1.0, 0, -3, 2], np.pi / 2),),
                "a quarter turn along the screw through (3, 0, 0), along z, pitch 2",
            )
        ],
        "basic": lambda rng: [
            Case((transform(rotation([0, 0, 1.0], np.pi / 2), [0, 0, 0]),), "a pure rotation"),
            Case((transform(np.eye(3), [0, 2.0, 0]),), "a pure translation"),
            Case((CAR_T_SB,), "the car's T_sb: a half turn (±)"),
            Case(
                (transform(rotation(unit([1, 2, 2]), 1.0), [1.0, -1, 0.5]),), "a general transform"
            ),
        ],
        "random": _log6_random,
        "edge": _log6_edge,
        "robust": _log6_robust,
    },
    edge_text="the identity, pure translations, tiny θ (1e-7, 5e-7), θ = π about mixed and "
    "coordinate axes (either logarithm), θ = π - 1e-3, a rotation about a far axis",
    accept=log_accept,
    mistakes=[
        Mistake(
            "v returned without θ: the exponential coordinates are (ω̂θ, vθ)",
            lambda T: _log6_written_out(T, theta_on_v=False),
        ),
        Mistake(
            "the sign of the [ω̂]/2 term of G^-1(θ) is flipped: G^-1 = I/θ - [ω̂]/2 + ...",
            lambda T: _log6_written_out(T, half=0.5),
        ),
        Mistake(
            "v = p / θ: G^-1(θ) also has the terms -[ω̂]/2 + (1/θ - cot(θ/2)/2)[ω̂]^2",
            lambda T: _log6_written_out(T, g_inv=False),
        ),
        Mistake(
            "(v, ω) order: exponential coordinates are ordered (ω̂θ, vθ), angular part first",
            lambda T: _swap_halves(_log6_written_out(T)),
        ),
        Mistake(
            "cot(θ/2) not halved in G^-1(θ): the coefficient of [ω̂]^2 is 1/θ - cot(θ/2)/2",
            lambda T: _log6_written_out(T, cot=1.0),
        ),
        Mistake(
            "at θ = π the axis flipped without its own v: the other logarithm of a half turn "
            "is (-ω̂π, v') with v' = G^-1 p for the axis -ω̂; flip nothing, or recompute v",
            lambda T: _log6_flipped_at_pi(T),
        ),
        Mistake(
            "a shortcut (0, p) for small θ: only θ == 0 gives (0, p)",
            lambda T: _log6_written_out(T, small=1e-2),
        ),
        Mistake(
            "for a pure translation the unit screw axis (0, p/‖p‖) returned: the exponential "
            "coordinates are (0, p), the axis times the distance θ = ‖p‖",
            lambda T: (
                np.concatenate([np.zeros(3), _unit_or_zero(np.asarray(T, dtype=float)[:3, 3])])
                if np.allclose(np.asarray(T, dtype=float)[:3, :3], np.eye(3), atol=0)
                else None
            ),
        ),
    ],
)


def _unit_or_zero(p) -> np.ndarray:
    n = np.linalg.norm(p)
    return p / n if n > 0 else p


ASSIGNMENT = Assignment(
    name="1.9-twists-and-wrenches",
    notebook="twists_and_wrenches",
    intro=r"""
# 1.9 Twists, screws and wrenches

Every rigid-body displacement is a motion along a screw axis, and every rigid-body velocity
(a twist) is a velocity about one. Conventions of the course: a twist is ordered
$\mathcal V = (\omega, v)$, a screw axis $\mathcal S = (\omega, v)$, a wrench
$\mathcal F = (m, f)$; $T_{ab}$ is the configuration of frame {b} in frame {a}. The tasks
build on each other in the order below (the adjoint comes before the tasks that use it): you
may call a function you wrote earlier in this notebook. Two problems come in three parts on
one scene, the turning car and the hand holding an apple: each part takes the results of the
parts before it as inputs, so each part is graded on its own.
""",
    exercises=(
        BODY_TWIST,
        ADJOINT,
        CHANGE_TWIST_FRAME,
        CAR_TRANSFORM,
        CAR_SPATIAL_TWIST,
        CAR_BODY_TWIST,
        CHANGE_WRENCH_FRAME,
        WEIGHT_WRENCH,
        SENSOR_WRENCH,
        LINE_OF_FORCE,
        SCREW_AXIS,
        SCREW_PITCH,
        SCREW_POINT,
        SE3_EXP,
        LOG_SE3,
    ),
)
