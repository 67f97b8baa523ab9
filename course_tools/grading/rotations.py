"""Checks of sections 1.5-1.7: rotation matrices, angular velocity, exponential coordinates."""

from __future__ import annotations

import numpy as np

from modernrobotics_lib.angular_velocity import spatial_angular_velocity as _spatial_ref
from modernrobotics_lib.rotation_exp import log_so3 as _log_ref
from modernrobotics_lib.rotation_exp import rodrigues as _rodrigues
from modernrobotics_lib.so3 import is_rotation as _is_rotation_ref
from modernrobotics_lib.so3 import skew as _skew_ref
from ._harness import BOOL, Case, Exercise, Mistake, array


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def random_axes(rng: np.random.Generator, n: int) -> np.ndarray:
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    return _rodrigues(random_axes(rng, n), rng.uniform(-np.pi, np.pi, size=n))


def _K(w) -> np.ndarray:
    w = np.asarray(w, dtype=float)
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


# -- 1.7 Rodrigues' formula ---------------------------------------------------------------------


def _rodrigues_example():
    return [Case((np.array([0, np.sqrt(3) / 2, 0.5]), np.pi / 6), "30 degrees, book example")]


def _rodrigues_basic():
    return [
        Case((np.array([1.0, 0, 0]), np.pi / 2), "90 degrees about x"),
        Case((np.array([0, 1.0, 0]), np.pi / 2), "90 degrees about y"),
        Case((np.array([0, 0, 1.0]), np.pi / 2), "90 degrees about z"),
        Case((unit([1, 2, 2]), 1.0), "1 rad about (1, 2, 2)/3"),
        Case((unit([-1, 1, 3]), -2.0), "a negative angle"),
    ]


def _rodrigues_random():
    rng = np.random.default_rng(17)
    axes = random_axes(rng, 12)
    angles = rng.uniform(-2 * np.pi, 2 * np.pi, size=12)
    return [Case((w, float(t)), "random axis and angle") for w, t in zip(axes, angles)]


def _rodrigues_edge():
    w = unit([2, -1, 2])
    return [
        Case((w, 0.0), "θ = 0: the identity"),
        Case((w, 1e-9), "tiny θ"),
        Case((w, 1e-4), "small θ: no shortcut to I allowed"),
        Case((w, np.pi), "θ = π"),
        Case((w, -np.pi), "θ = -π"),
        Case((w, 2 * np.pi), "θ = 2π: a full turn"),
        Case((unit([0, 3, 4]), 10 * np.pi + 0.3), "a large angle"),
    ]


def _rodrigues_terms(w, theta, s=1.0, c=1.0, square=True, elementwise=False):
    K = _K(w)
    K2 = K * K if elementwise else (K @ K if square else K)
    return np.eye(3) + s * np.sin(theta) * K + c * (1 - np.cos(theta)) * K2


def _rodrigues_reference(omega_hat, theta):
    return _rodrigues(omega_hat, theta)


RODRIGUES = Exercise(
    name="rodrigues",
    params=("omega_hat", "theta"),
    reference=_rodrigues_reference,
    output=array(3, 3, group="SO3"),
    parts={"example": _rodrigues_example, "basic": _rodrigues_basic,
           "random": _rodrigues_random, "edge": _rodrigues_edge},
    mistakes=[
        Mistake("the sign of the sin θ term is flipped (or [ω̂] is transposed): you returned "
                "R^T, the rotation by -θ; R = I + sin θ [ω̂] + (1 - cos θ) [ω̂]^2 with "
                "[ω̂] = [[0, -ω3, ω2], [ω3, 0, -ω1], [-ω2, ω1, 0]]",
                lambda w, t: _rodrigues_terms(w, t, s=-1.0)),
        Mistake("the sign of the (1 - cos θ) term is flipped: R = I + sin θ [ω̂] "
                "+ (1 - cos θ) [ω̂]^2", lambda w, t: _rodrigues_terms(w, t, c=-1.0)),
        Mistake("[ω̂]^2 computed element-wise (K * K or K**2): square the matrix, K @ K",
                lambda w, t: _rodrigues_terms(w, t, elementwise=True)),
        Mistake("[ω̂] instead of [ω̂]^2 in the (1 - cos θ) term",
                lambda w, t: _rodrigues_terms(w, t, square=False)),
        Mistake("cos θ instead of (1 - cos θ) in front of [ω̂]^2",
                lambda w, t: np.eye(3) + np.sin(t) * _K(w) + np.cos(t) * _K(w) @ _K(w)),
        Mistake("θ converted from degrees: θ is already in radians",
                lambda w, t: _rodrigues_terms(w, np.deg2rad(t))),
        Mistake("θ converted to degrees: numpy's sin and cos take radians",
                lambda w, t: _rodrigues_terms(w, np.rad2deg(t))),
        Mistake("the identity I left out: R = I + sin θ [ω̂] + (1 - cos θ) [ω̂]^2",
                lambda w, t: _rodrigues_terms(w, t) - np.eye(3)),
        Mistake("a shortcut R = I for small θ: the formula is exact for every θ, no special case "
                "is needed", lambda w, t: np.eye(3)),
    ],
)


# -- 1.5 membership of SO(3) --------------------------------------------------------------------

#: Largest |entry| of R^T R - I accepted by is_rotation (as in the library).
SO3_TOL = 1e-6


def _is_rotation_example():
    return [Case((np.array([[0, -1.0, 0], [1, 0, 0], [0, 0, 1]]),), "90° about z")]


def _is_rotation_basic():
    return [
        Case((np.eye(3),), "the identity"),
        Case((np.diag([1.0, 1, -1]),), "a reflection: orthogonal but det R = -1"),
        Case((np.array([[1.0, 0.5, 0], [0, 1, 0], [0, 0, 1]]),), "a shear: det R = 1, not "
                                                                   "orthogonal"),
        Case((2 * _rodrigues(unit([1, 2, 3]), 0.4),), "a scaled rotation"),
        Case((_rodrigues(unit([1, -1, 2]), 2.0),), "a rotation about (1, -1, 2)"),
    ]


def _is_rotation_random():
    rng = np.random.default_rng(53)
    cases = [Case((R,), "random rotation") for R in random_rotations(rng, 6)]
    for R in random_rotations(rng, 3):
        cases.append(Case((R @ np.diag([1.0, -1, 1]),), "random reflection"))
    for R in random_rotations(rng, 3):
        cases.append(Case((R + rng.normal(scale=0.05, size=(3, 3)),), "a perturbed rotation"))
    return cases


def _is_rotation_edge():
    rng = np.random.default_rng(59)
    R = random_rotations(rng, 1)[0]
    return [
        Case((np.round(R, 12),), "a rotation rounded to 12 decimals: within the tolerance"),
        Case((R + 1e-9,), "a rotation off by 1e-9: within the tolerance"),
        Case((-np.eye(3),), "-I: det -1"),
        Case((np.zeros((3, 3)),), "the zero matrix"),
        Case((np.array([[1.0, 0, 0], [0, 0, 1], [0, 1, 0]]),), "a permutation with det -1"),
        Case((np.array([[0, 0, 1.0], [1, 0, 0], [0, 1, 0]]),), "a cyclic permutation: a rotation"),
    ]


def _is_orthogonal(R, tol=SO3_TOL) -> bool:
    return bool(np.abs(R.T @ R - np.eye(3)).max() <= tol)


IS_ROTATION = Exercise(
    name="is_rotation",
    params=("R",),
    reference=lambda R: _is_rotation_ref(R, tol=SO3_TOL),
    output=BOOL,
    parts={"example": _is_rotation_example, "basic": _is_rotation_basic,
           "random": _is_rotation_random, "edge": _is_rotation_edge},
    mistakes=[
        Mistake("det R not checked: a reflection is orthogonal with det R = -1, not a rotation",
                lambda R: _is_orthogonal(R)),
        Mistake("R^T R = I not checked: det R = 1 alone accepts shears",
                lambda R: bool(abs(np.linalg.det(R) - 1) <= SO3_TOL)),
        Mistake("an exact comparison: rounding leaves errors of 1e-16 to 1e-9; compare with the "
                "tolerance 1e-6 (np.allclose or abs(...).max() <= 1e-6)",
                lambda R: bool(np.array_equal(R.T @ R, np.eye(3)) and np.linalg.det(R) > 0)),
    ],
)


# -- 1.6 skew-symmetric matrices and angular velocity -------------------------------------------


def _skew_example():
    return [Case((np.array([1.0, 2, 3]),), "ω = (1, 2, 3)")]


def _skew_basic():
    return [Case((np.array(w, dtype=float),), f"ω = {tuple(w)}")
            for w in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [-0.5, 4, 2.5])]


def _skew_random():
    rng = np.random.default_rng(61)
    return [Case((rng.uniform(-5, 5, size=3),), "random ω") for _ in range(10)]


def _skew_edge():
    return [Case((np.zeros(3),), "ω = 0"),
            Case((np.array([1e-12, -1e12, 3.0]),), "tiny and huge entries"),
            Case((np.array([-1.0, -1, -1]),), "negative entries")]


SKEW = Exercise(
    name="skew",
    params=("omega",),
    reference=lambda omega: _skew_ref(omega),
    output=array(3, 3),
    parts={"example": _skew_example, "basic": _skew_basic, "random": _skew_random,
           "edge": _skew_edge},
    mistakes=[
        Mistake("the signs are flipped (you returned [ω]^T = -[ω]): "
                "[ω] = [[0, -ω3, ω2], [ω3, 0, -ω1], [-ω2, ω1, 0]], so that [ω] x = ω × x",
                lambda w: -_K(w)),
        Mistake("ω1 and ω3 swapped: [ω] = [[0, -ω3, ω2], [ω3, 0, -ω1], [-ω2, ω1, 0]]",
                lambda w: _K(np.asarray(w)[::-1])),
    ],
)


def _omega_cases(rng, n, note):
    cases = []
    for R, w in zip(random_rotations(rng, n), rng.uniform(-3, 3, size=(n, 3))):
        cases.append(Case((R, _K(w) @ R), note))
    return cases


def _omega_example():
    return [Case((np.eye(3), np.array([[0, -2.0, 0], [2, 0, 0], [0, 0, 0]])),
                 "spinning at 2 rad/s about z, at R = I")]


def _omega_basic():
    Rz = _rodrigues(np.array([0, 0, 1.0]), np.pi / 2)
    return [
        Case((Rz, _K([1.0, 0, 0]) @ Rz), "R = Rot(z, 90°), ω_s = (1, 0, 0)"),
        Case((Rz, _K([0, 0, 3.0]) @ Rz), "R = Rot(z, 90°), ω_s = (0, 0, 3)"),
        Case((_rodrigues(unit([1, 1, 0]), 1.0), _K([0.5, -1, 2]) @ _rodrigues(unit([1, 1, 0]),
                                                                             1.0)),
             "a general orientation"),
    ]


def _omega_random():
    return _omega_cases(np.random.default_rng(67), 10, "random R and ω_s")


def _omega_edge():
    rng = np.random.default_rng(71)
    R = random_rotations(rng, 1)[0]
    return [
        Case((R, np.zeros((3, 3))), "at rest: Ṙ = 0"),
        Case((np.eye(3), _K([0.3, -0.2, 0.1])), "R = I: ω_s = ω_b"),
        Case((R, _K([100.0, -50, 20]) @ R), "fast spin"),
        Case((-np.diag([1.0, -1, 1]) @ np.eye(3), _K([0, 1.0, 0]) @ -np.diag([1.0, -1, 1])),
             "a half turn about y"),
    ]


def _vee(M) -> np.ndarray:
    M = np.asarray(M, dtype=float)
    return np.array([M[2, 1], M[0, 2], M[1, 0]])


SPATIAL_ANGULAR_VELOCITY = Exercise(
    name="spatial_angular_velocity",
    params=("R", "R_dot"),
    reference=lambda R, R_dot: _spatial_ref(R, R_dot),
    output=array(3),
    parts={"example": _omega_example, "basic": _omega_basic, "random": _omega_random,
           "edge": _omega_edge},
    mistakes=[
        Mistake("the body angular velocity ω_b (from R^T Ṙ) instead of ω_s (from Ṙ R^T)",
                lambda R, Rd: _vee(np.asarray(R).T @ Rd)),
        Mistake("the sign of ω_s is flipped: R Ṙ^T = [ω_s]^T = -[ω_s] (the product in the "
                "wrong order), or the entries read with the wrong sign; with W = Ṙ R^T, "
                "ω_s = (W[2, 1], W[0, 2], W[1, 0])",
                lambda R, Rd: -_vee(np.asarray(Rd) @ np.asarray(R).T)),
        Mistake("Ṙ R instead of Ṙ R^T: R^-1 = R^T", lambda R, Rd: _vee(np.asarray(Rd) @ R)),
    ],
)


# -- 1.7 the logarithm of a rotation ------------------------------------------------------------


def _log_example():
    return [Case((_rodrigues(np.array([0, np.sqrt(3) / 2, 0.5]), np.pi / 6),),
                 "30 degrees about (0, 0.866, 0.5)")]


def _log_basic():
    return [
        Case((_rodrigues(np.array([0, 0, 1.0]), np.pi / 2),), "90° about z"),
        Case((_rodrigues(unit([1, 2, 2]), 1.0),), "1 rad about (1, 2, 2)/3"),
        Case((_rodrigues(unit([-1, 1, 3]), 2.5),), "2.5 rad"),
        Case((_rodrigues(unit([1, 1, 0]), -1.0),), "a negative angle: θ comes back positive"),
    ]


def _log_random():
    rng = np.random.default_rng(73)
    axes = random_axes(rng, 12)
    angles = rng.uniform(0.01, np.pi - 0.01, size=12)
    return [Case((_rodrigues(w, float(t)),), "random rotation") for w, t in zip(axes, angles)]


def _log_edge():
    return [
        Case((np.eye(3),), "the identity: θ = 0"),
        Case((_rodrigues(unit([2, -1, 2]), 1e-7),), "tiny θ"),
        Case((np.diag([1.0, -1, -1]),), "θ = π about x (±ω̂ both right)"),
        Case((np.diag([-1.0, -1, 1]),), "θ = π about z (±ω̂ both right)"),
        Case((_rodrigues(unit([1, 2, 3]), np.pi),), "θ = π about a general axis"),
        Case((_rodrigues(unit([-2, 1, 1]), np.pi - 1e-3),), "θ close to π"),
        Case((_rodrigues(unit([1, 0, 1]), 2 * np.pi + 0.5),), "a rotation by 2π + 0.5"),
    ]


def _log_accept(case, expected, value) -> bool:
    """Any ω̂θ with θ in [0, π] whose exponential is the given rotation."""
    theta = float(np.linalg.norm(value))
    if theta > np.pi + 1e-9:
        return False
    return bool(np.allclose(_exp(value), case.args[0], atol=1e-7, rtol=1e-7))


def _exp(w) -> np.ndarray:
    theta = float(np.linalg.norm(w))
    if theta == 0:
        return np.eye(3)
    return _rodrigues(np.asarray(w) / theta, theta)


def _log_naive(R, sign=1.0, with_theta=True):
    R = np.asarray(R, dtype=float)
    theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    w = sign * _vee(R - R.T) / (2 * np.sin(theta))
    return w * theta if with_theta else w


LOG_SO3 = Exercise(
    name="log_so3",
    params=("R",),
    reference=lambda R: _log_ref(R),
    output=array(3),
    parts={"example": _log_example, "basic": _log_basic, "random": _log_random,
           "edge": _log_edge},
    accept=_log_accept,
    mistakes=[
        Mistake("ω̂ returned without θ: the exponential coordinates are the product ω̂θ",
                lambda R: _log_naive(R, with_theta=False)),
        Mistake("the sign of ω̂ is flipped: [ω̂] = (R - R^T) / (2 sin θ), not (R^T - R) / ...",
                lambda R: _log_naive(R, sign=-1.0)),
        Mistake("θ in degrees: return radians", lambda R: np.rad2deg(_log_naive(R))),
    ],
)
