"""Checks of sections 1.5-1.7: rotation matrices, angular velocity, exponential coordinates."""

from __future__ import annotations

import numpy as np

from ..rotation_exp import rodrigues as _rodrigues
from ._harness import Case, Exercise, Mistake, array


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
