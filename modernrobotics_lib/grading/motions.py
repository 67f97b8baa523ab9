"""Checks of sections 1.8-1.9: homogeneous transforms, twists, screws and wrenches."""

from __future__ import annotations

import numpy as np

from ..twists import screw_exp as _screw_exp
from ..wrenches import change_wrench_frame as _change_wrench_frame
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
