"""Checks of sections 1.8-1.9: homogeneous transforms, twists, screws and wrenches."""

from __future__ import annotations

import numpy as np

from modernrobotics_lib.twists import adjoint as _adjoint_ref
from modernrobotics_lib.twists import screw_axis as _screw_axis_ref
from modernrobotics_lib.twists import screw_exp as _screw_exp
from modernrobotics_lib.wrenches import change_wrench_frame as _change_wrench_frame
from ._harness import Case, Exercise, Mistake, array
from .rotations import _K, random_axes, random_rotations, unit


def transform(R, p) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def random_transforms(rng: np.random.Generator, n: int) -> list[np.ndarray]:
    return [transform(R, rng.uniform(-3, 3, size=3)) for R in random_rotations(rng, n)]


def _rot(w, t) -> np.ndarray:
    K = _K(w)
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


# -- 1.9 the exponential of a screw -------------------------------------------------------------


def _se3_exp_terms(S, theta, *, swap=False, theta_in_G=True, c=1.0, G=True, d=1.0):
    S = np.asarray(S, dtype=float)
    w, v = (S[3:], S[:3]) if swap else (S[:3], S[3:])
    K = _K(w)
    if G:
        Gm = (np.eye(3) * (theta if theta_in_G else 1.0) + c * (1 - np.cos(theta)) * K
              + (theta - np.sin(theta)) * K @ K)
    else:
        Gm = np.eye(3) * theta
    return transform(_rot(w, d * theta), Gm @ v)


def _se3_exp_example():
    return [Case((np.array([0, 0, 1.0, 0, -3, 2]), np.pi / 2),
                 "screw through q = (3, 0, 0) along z, pitch 2, a quarter turn")]


def _se3_exp_basic():
    return [
        Case((np.array([0, 0, 1.0, 0, 0, 0]), np.pi / 2), "pure rotation about z"),
        Case((np.array([0, 0, 0, 1.0, 0, 0]), 2.0), "pure translation along x"),
        Case((np.array([1.0, 0, 0, 0, 2, 0]), 1.0), "rotation about an axis off the origin"),
        Case((np.concatenate([unit([1, 1, 1]), [0.5, -1, 2]]), 0.7), "a general screw"),
    ]


def _se3_exp_random():
    rng = np.random.default_rng(23)
    cases = []
    for w, t in zip(random_axes(rng, 9), rng.uniform(-2 * np.pi, 2 * np.pi, size=9)):
        cases.append(Case((np.concatenate([w, rng.uniform(-2, 2, size=3)]), float(t)),
                          "random screw"))
    for v, t in zip(random_axes(rng, 3), rng.uniform(-3, 3, size=3)):
        cases.append(Case((np.concatenate([np.zeros(3), v]), float(t)),
                          "random pure translation"))
    return cases


def _se3_exp_edge():
    S = np.concatenate([unit([1, -2, 2]), [1.0, 0.5, -1.5]])
    return [
        Case((S, 0.0), "θ = 0: the identity"),
        Case((S, 1e-9), "tiny θ"),
        Case((S, np.pi), "θ = π"),
        Case((S, 2 * np.pi), "θ = 2π: a full turn leaves the pitch's translation"),
        Case((np.concatenate([np.zeros(3), unit([2, 3, 6])]), -1.5),
             "pure translation (ω = 0) backwards"),
        Case((np.concatenate([np.zeros(3), unit([0, 1, 0])]), 0.0), "pure translation, θ = 0"),
        Case((np.array([0, 0, 1.0, 2, 0, 0]), -np.pi / 3), "rotation, negative θ"),
    ]


SE3_EXP = Exercise(
    name="se3_exp",
    params=("S", "theta"),
    reference=lambda S, theta: _screw_exp(S, theta),
    output=array(4, 4, group="SE3"),
    parts={"example": _se3_exp_example, "basic": _se3_exp_basic,
           "random": _se3_exp_random, "edge": _se3_exp_edge},
    mistakes=[
        Mistake("the translation taken as v, without θ (for ω = 0 it is v θ)",
                lambda S, t: transform(_rot(np.asarray(S)[:3], t), np.asarray(S)[3:])),
        Mistake("the θ missing from the G(θ) term: G(θ) = I θ + (1 - cos θ)[ω] "
                "+ (θ - sin θ)[ω]^2, not I + ...", lambda S, t: _se3_exp_terms(S, t,
                                                                                theta_in_G=False)),
        Mistake("(v, ω) swapped: a screw axis is ordered S = (ω, v), ω = S[:3], v = S[3:]",
                lambda S, t: _se3_exp_terms(S, t, swap=True)),
        Mistake("the sign of the (1 - cos θ)[ω] term of G(θ) is flipped",
                lambda S, t: _se3_exp_terms(S, t, c=-1.0)),
        Mistake("the translation taken as v θ: it is G(θ) v, with "
                "G(θ) = I θ + (1 - cos θ)[ω] + (θ - sin θ)[ω]^2",
                lambda S, t: _se3_exp_terms(S, t, G=False)),
        Mistake("the sign of sin θ in the rotation e^{[ω]θ} is flipped",
                lambda S, t: transform(_rot(np.asarray(S)[:3], -t),
                                       _se3_exp_terms(S, t)[:3, 3])),
        Mistake("θ converted from degrees: θ is already in radians",
                lambda S, t: _se3_exp_terms(S, np.deg2rad(t))),
    ],
)


# -- 1.9 changing the frame of a wrench ---------------------------------------------------------


def _adjoint(T) -> np.ndarray:
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, 3:] = R
    Ad[3:, :3] = _K(p) @ R
    return Ad


def _inverse(T) -> np.ndarray:
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    return transform(R.T, -R.T @ p)


def _wrench_example():
    T_hf = transform(np.eye(3), [-0.1, 0, 0])
    return [Case((T_hf, np.array([0, 0, 0, 0, -5.0, 0])),
                 "the hand's weight moved to the sensor frame, book example")]


def _wrench_basic():
    T_af = transform(np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]), [-0.25, 0, 0])
    Rz = _rot([0, 0, 1.0], np.pi / 2)
    return [
        Case((T_af, np.array([0, 0, 0, 0, 0, 1.0])), "the apple's weight, book example"),
        Case((transform(Rz, [0, 0, 0]), np.array([1.0, 2, 3, 4, 5, 6])), "pure rotation"),
        Case((transform(np.eye(3), [1.0, 2, 0]), np.array([0, 0, 0, 0, 0, -10.0])),
             "pure translation, a force only"),
        Case((transform(Rz, [0.5, -1, 2]), np.array([0.2, -0.1, 0.3, 1, 2, -3.0])),
             "rotation and translation"),
    ]


def _wrench_random():
    rng = np.random.default_rng(29)
    return [Case((T, rng.uniform(-5, 5, size=6)), "random transform and wrench")
            for T in random_transforms(rng, 12)]


def _wrench_edge():
    rng = np.random.default_rng(31)
    T = random_transforms(rng, 1)[0]
    return [
        Case((np.eye(4), np.array([1.0, -2, 3, -4, 5, -6])), "identity transform"),
        Case((T, np.zeros(6)), "zero wrench"),
        Case((T, np.array([1.0, 2, 3, 0, 0, 0])), "a pure moment"),
        Case((T, np.array([0, 0, 0, 1.0, 2, 3])), "a pure force"),
        Case((transform(_rot(unit([1, 1, 0]), np.pi), [0, 0, 4.0]),
              np.array([0, 1.0, 0, 2, 0, 1])), "a half turn"),
    ]


def _swap_halves(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return np.concatenate([x[3:], x[:3]])


CHANGE_WRENCH_FRAME = Exercise(
    name="change_wrench_frame",
    params=("T_ab", "F_a"),
    reference=lambda T_ab, F_a: _change_wrench_frame(T_ab, F_a),
    output=array(6),
    parts={"example": _wrench_example, "basic": _wrench_basic,
           "random": _wrench_random, "edge": _wrench_edge},
    mistakes=[
        Mistake("[Ad_T_ab] instead of its transpose: twists change frame with [Ad], "
                "wrenches with [Ad]^T, F_b = [Ad_T_ab]^T F_a",
                lambda T, F: _adjoint(T) @ np.asarray(F, dtype=float)),
        Mistake("[Ad] of the inverse transform T_ba: F_b = [Ad_T_ab]^T F_a (T_ab, not T_ba)",
                lambda T, F: _adjoint(_inverse(T)).T @ np.asarray(F, dtype=float)),
        Mistake("the wrench read as (f, m), or [Ad_T_ba] = [Ad_T_ab]^-1 used instead of "
                "[Ad_T_ab]^T (the two give the same numbers): a wrench is ordered F = (m, f), "
                "moment first, and F_b = [Ad_T_ab]^T F_a",
                lambda T, F: _swap_halves(_adjoint(T).T @ _swap_halves(F))),
        Mistake("the lower-left block of [Ad_T] is [p]R, not R[p]",
                lambda T, F: _adjoint_wrong_block(T).T @ np.asarray(F, dtype=float)),
        Mistake("the sign of the [p]R block of [Ad_T] is flipped",
                lambda T, F: _adjoint(_flip_p(T)).T @ np.asarray(F, dtype=float)),
    ],
)


def _adjoint_wrong_block(T) -> np.ndarray:
    Ad = _adjoint(T)
    T = np.asarray(T, dtype=float)
    Ad[3:, :3] = T[:3, :3] @ _K(T[:3, 3])
    return Ad


def _flip_p(T) -> np.ndarray:
    T = np.array(T, dtype=float)
    T[:3, 3] *= -1
    return T


# -- 1.8 the inverse of a transform -------------------------------------------------------------


def _inverse_example():
    return [Case((transform(_rot([0, 0, 1.0], np.pi / 2), [1.0, 2, 3]),),
                 "90° about z, then p = (1, 2, 3)")]


def _inverse_basic():
    return [
        Case((transform(np.eye(3), [4.0, -1, 0.5]),), "a pure translation"),
        Case((transform(_rot(unit([1, 1, 1]), 2.0), [0, 0, 0]),), "a pure rotation"),
        Case((np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]]),),
             "the car's T_sb, book example"),
    ]


def _inverse_random():
    return [Case((T,), "random transform") for T in random_transforms(np.random.default_rng(79),
                                                                        12)]


def _inverse_edge():
    rng = np.random.default_rng(83)
    return [
        Case((np.eye(4),), "the identity"),
        Case((transform(_rot(unit([0, 1, 1]), np.pi), [10.0, -20, 30]),), "a half turn"),
        Case((transform(random_rotations(rng, 1)[0], [1e3, -2e3, 5e2]),), "a far origin"),
    ]


TRANSFORM_INVERSE = Exercise(
    name="transform_inverse",
    params=("T",),
    reference=lambda T: _inverse(T),
    output=array(4, 4, group="SE3"),
    parts={"example": _inverse_example, "basic": _inverse_basic,
           "random": _inverse_random, "edge": _inverse_edge},
    mistakes=[
        Mistake("-R p instead of -R^T p: T^-1 = [[R^T, -R^T p], [0, 1]]",
                lambda T: transform(np.asarray(T)[:3, :3].T,
                                    -np.asarray(T)[:3, :3] @ np.asarray(T)[:3, 3])),
        Mistake("the minus sign of -R^T p forgotten",
                lambda T: transform(np.asarray(T)[:3, :3].T,
                                    np.asarray(T)[:3, :3].T @ np.asarray(T)[:3, 3])),
        Mistake("the translation only negated, -p: it must also be rotated, -R^T p",
                lambda T: transform(np.asarray(T)[:3, :3].T, -np.asarray(T)[:3, 3])),
        Mistake("R not transposed: the rotation block of T^-1 is R^T",
                lambda T: transform(np.asarray(T)[:3, :3],
                                    -np.asarray(T)[:3, :3].T @ np.asarray(T)[:3, 3])),
    ],
)


# -- 1.9 the adjoint and the screw axis ---------------------------------------------------------


def _adjoint_example():
    return [Case((np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]),),
                 "90° about x, p = (0, 0, 3)")]


def _adjoint_basic():
    return [
        Case((np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]]),),
             "the car's T_sb, book example"),
        Case((transform(np.eye(3), [1.0, 2, 3]),), "a pure translation"),
        Case((transform(_rot([0, 0, 1.0], 0.7), [0, 0, 0]),), "a pure rotation"),
    ]


def _adjoint_random():
    return [Case((T,), "random transform") for T in random_transforms(np.random.default_rng(89),
                                                                        10)]


def _adjoint_edge():
    return [Case((np.eye(4),), "the identity"),
            Case((transform(_rot(unit([1, -1, 0]), np.pi), [0, -2.0, 5]),), "a half turn")]


def _adjoint_variant(T, block="pR", where="lower"):
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, 3:] = R
    B = _K(p) @ R if block == "pR" else R @ _K(p)
    if where == "lower":
        Ad[3:, :3] = B
    else:
        Ad[:3, 3:] = B
    return Ad


ADJOINT = Exercise(
    name="adjoint",
    params=("T",),
    reference=lambda T: _adjoint_ref(T),
    output=array(6, 6),
    parts={"example": _adjoint_example, "basic": _adjoint_basic,
           "random": _adjoint_random, "edge": _adjoint_edge},
    mistakes=[
        Mistake("R[p] instead of [p]R in the lower-left block",
                lambda T: _adjoint_variant(T, block="Rp")),
        Mistake("[p]R in the upper-right block: [Ad_T] = [[R, 0], [[p]R, R]] for twists "
                "ordered (ω, v)", lambda T: _adjoint_variant(T, where="upper")),
        Mistake("the sign of the [p]R block is flipped (check the signs of [p])",
                lambda T: _adjoint(_flip_p(T))),
    ],
)


def _screw_example():
    return [Case((np.array([3.0, 0, 0]), np.array([0, 0, 1.0]), 2.0),
                 "q = (3, 0, 0), ŝ = z, h = 2, book example")]


def _screw_basic():
    return [
        Case((np.array([0, 0, 0.0]), np.array([0, 0, 1.0]), 0.0), "a revolute joint at the origin"),
        Case((np.array([0, 2.0, 0]), np.array([1.0, 0, 0]), 0.0), "a revolute axis off the origin"),
        Case((np.array([1.0, 1, 0]), unit([0, 1, 1]), 0.5), "a general screw"),
    ]


def _screw_random():
    rng = np.random.default_rng(97)
    return [Case((rng.uniform(-3, 3, size=3), s, float(rng.uniform(-2, 2))), "random screw")
            for s in random_axes(rng, 10)]


def _screw_edge():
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
    name="screw_axis",
    params=("q", "s_hat", "h"),
    reference=lambda q, s_hat, h: _screw_axis_ref(q, s_hat, h),
    output=array(6),
    parts={"example": _screw_example, "basic": _screw_basic, "random": _screw_random,
           "edge": _screw_edge},
    mistakes=[
        Mistake("the sign of ŝ × q: v = -ŝ × q + h ŝ (= q × ŝ + h ŝ)",
                lambda q, s, h: _screw_variant(q, s, h, sign=1.0)),
        Mistake("the pitch term h ŝ left out of v", lambda q, s, h: _screw_variant(q, s, h,
                                                                                pitch=False)),
        Mistake("(v, ω) order: a screw axis is S = (ω, v), angular part first",
                lambda q, s, h: _screw_variant(q, s, h, swap=True)),
    ],
)
