"""Building blocks of the exercises' cases and known mistakes: axes, rotations, transforms.

Written out with numpy, independently of the library where a mistake is built from them (a
wrong formula must not depend on the code it is compared with).
"""

from __future__ import annotations

import numpy as np

from modernrobotics_lib import rotation_from_axis_angle

from ..checking.model import Case, pick


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def skew_matrix(w) -> np.ndarray:
    """[w], with [w] x = w × x."""
    w = np.asarray(w, dtype=float)
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def vee(M) -> np.ndarray:
    """The vector w of a skew-symmetric matrix [w]."""
    M = np.asarray(M, dtype=float)
    return np.array([M[2, 1], M[0, 2], M[1, 0]])


def rotation(w, theta) -> np.ndarray:
    """Rodrigues' formula, written out."""
    K = skew_matrix(w)
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K


def transform(R, p) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def inverse_transform(T) -> np.ndarray:
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    return transform(R.T, -R.T @ p)


def adjoint_matrix(T) -> np.ndarray:
    """[Ad_T] = [[R, 0], [[p]R, R]], written out."""
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, 3:] = R
    Ad[3:, :3] = skew_matrix(p) @ R
    return Ad


def random_axes(rng: np.random.Generator, n: int) -> np.ndarray:
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def random_rotations(rng: np.random.Generator, n: int) -> np.ndarray:
    return rotation_from_axis_angle(random_axes(rng, n), rng.uniform(-np.pi, np.pi, size=n))


def random_transforms(rng: np.random.Generator, n: int) -> list[np.ndarray]:
    return [transform(R, rng.uniform(-3, 3, size=3)) for R in random_rotations(rng, n)]


def sphere_point(lat_deg, lon_deg) -> np.ndarray:
    lat, lon = np.deg2rad(lat_deg), np.deg2rad(lon_deg)
    return np.array([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)])


# -- the cases of a choice task -----------------------------------------------------------------


#: Rigid motions with a general axis, angle and position, for worked examples in which a
#: transposed rotation or a product in the wrong order shows: (axis, angle, position, and how a
#: note names the rotation and the position).
GENERAL_POSES = (
    ((1, 2, 2), 0.8, (0.5, -1, 2), "0.8 rad about (1, 2, 2)/3", "(0.5, -1, 2)"),
    ((2, -1, 2), 1.7, (-2, 1, 0.5), "1.7 rad about (2, -1, 2)/3", "(-2, 1, 0.5)"),
    ((-3, 2, 6), 2.4, (1, 3, -1), "2.4 rad about (-3, 2, 6)/7", "(1, 3, -1)"),
)


def general_poses(args_of, joined: str = ", p = ") -> tuple[Case, ...]:
    """A case per pose of :data:`GENERAL_POSES`: ``args_of(R, p)`` gives its inputs, its note
    names the rotation, then ``joined``, then the position."""
    return tuple(
        Case(args_of(rotation(unit(w), t), np.array(p, dtype=float)), f"{turn}{joined}{at}")
        for w, t, p, turn, at in GENERAL_POSES
    )


def one_of(*pool: Case):
    """A worked example drawn from equivalent cases: the shared release shows the first, each
    student of a class one of them (:func:`~course_tools.checking.model.pick`). Each must show
    every declared mistake the first shows (tests/test_personal.py)."""
    return lambda rng: [pick(rng, pool)]


def one_of_each(*slots: tuple[Case, ...]):
    """Textbook cases drawn from slots of equivalent ones: one case of each slot, the first in
    the shared release (tests/test_personal.py: a student's draw catches every declared mistake
    the shared one catches)."""
    return lambda rng: [pick(rng, slot) for slot in slots]


def named_cases(*names: str):
    """A fixed part of a choice task: one case per named situation ("the parallelogram")."""
    return lambda rng: [Case((name,), f"the {name}") for name in names]


def table_cases(table: dict, keys) -> list[Case]:
    """Cases of a choice task whose situations are a table ``{key: (text, answer)}``: one per
    key, noted by its text."""
    return [Case((k,), table[k][0]) for k in keys]


def table_rows(table: dict) -> str:
    """The rows of that table in the task's text: the key to return, then the situation."""
    return "\n".join(f'| `"{k}"` | {text} |' for k, (text, _) in table.items())
