"""The camera scene of the book's Example 3.19 (Figure 3.18): a room {a}, a camera {d} on its
ceiling, a mobile platform {b} carrying an arm with the gripper {c}, and an object {e}."""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validation import as_positive
from ._base import (
    ACCENT,
    AXIS_COLORS,
    AXIS_NAMES,
    PlotResult,
    as_frame,
    fmt,
    pyplot,
    set_equal_3d,
    show,
    spread_labels,
)
from .frames import frame_text

#: What each frame of the scene is, in the words of the caption.
ROLES = {
    "a": "the room (fixed)",
    "d": "the camera on the ceiling",
    "b": "the mobile platform",
    "c": "the gripper",
    "e": "the object",
}


def camera_scene_frames(T_ad: Any, T_db: Any, T_bc: Any, T_de: Any) -> dict[str, np.ndarray]:
    """The five frames of the scene written in the room's frame {a}.

    .. math:: T_{ab} = T_{ad}T_{db}, \\quad T_{ac} = T_{ab}T_{bc}, \\quad T_{ae} = T_{ad}T_{de}

    Parameters
    ----------
    T_ad, T_db, T_bc, T_de : array_like, shape (4, 4)
        The camera in the room, the platform and the object seen by the camera, the gripper in
        the platform's frame.

    Returns
    -------
    dict of str -> ndarray, shape (4, 4)
        ``{"a": I, "d": T_ad, "b": T_ab, "c": T_ac, "e": T_ae}``.

    Examples
    --------
    >>> I = np.eye(4)
    >>> sorted(camera_scene_frames(I, I, I, I))
    ['a', 'b', 'c', 'd', 'e']
    """
    T_ad, T_db, T_bc, T_de = (
        as_frame(T, name)
        for T, name in ((T_ad, "T_ad"), (T_db, "T_db"), (T_bc, "T_bc"), (T_de, "T_de"))
    )
    T_ab = T_ad @ T_db
    return {"a": np.eye(4), "d": T_ad, "b": T_ab, "c": T_ab @ T_bc, "e": T_ad @ T_de}


def _draw_triad(ax, T: np.ndarray, label: str, length: float, away: np.ndarray) -> None:
    """Three arrows with short tip labels and the frame's name beside its origin, on the side
    away from the nearest other origin ``away`` (so that close frames keep their names apart)."""
    R, p = T[:3, :3], T[:3, 3]
    side = p - away
    side = side / np.linalg.norm(side) if np.linalg.norm(side) > 0 else -R.sum(axis=1) / 3
    for i, name in enumerate(AXIS_NAMES):
        d = R[:, i] * length
        ax.quiver(*p, *d, color=AXIS_COLORS[i], linewidth=2, arrow_length_ratio=0.2)
        ax.text(*(p + 1.25 * d), name, color="black", fontsize=9, ha="center", va="center")
    ax.text(
        *(p + 0.6 * length * side),
        f"$\\{{{label}\\}}$",
        fontsize=13,
        ha="center",
        va="center",
        bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1},
    )


def plot_camera_scene(
    T_ad: Any,
    T_db: Any,
    T_bc: Any,
    T_de: Any,
    unit: str = "cm",
    length: float = 40.0,
) -> PlotResult:
    """The scene of Example 3.19 (Figure 3.18) in the room's frame {a}, with equal axes.

    Each frame is a triad (x, y, z in :data:`AXIS_COLORS`, each tip lettered) named beside its
    origin; dotted lines are the camera's lines of sight to the platform and the object, a solid
    line the arm from the platform to the gripper.

    Parameters
    ----------
    T_ad, T_db, T_bc, T_de : array_like, shape (4, 4)
        As in :func:`camera_scene_frames`.
    unit : str
        The unit of length, for the text.
    length : float
        The drawn length of each frame's axes, in that unit.

    Returns
    -------
    PlotResult
        ``text`` says what each frame is and gives its origin and axes in {a}; ``data`` holds
        ``frames`` (:func:`camera_scene_frames`).
    """
    length = as_positive(length, "length")
    frames = camera_scene_frames(T_ad, T_db, T_bc, T_de)
    plt = pyplot()
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="3d")
    origin = {k: T[:3, 3] for k, T in frames.items()}
    for seen in ("b", "e"):
        ax.plot(*np.transpose([origin["d"], origin[seen]]), ":", color=ACCENT, linewidth=1)
    ax.plot(*np.transpose([origin["b"], origin["c"]]), "-", color=ACCENT, linewidth=3, alpha=0.6)
    for label, T in frames.items():
        others = [q for k, q in origin.items() if k != label]
        nearest = min(others, key=lambda q: float(np.linalg.norm(q - origin[label])))
        _draw_triad(ax, T, label, length, nearest)
    points = [
        T[:3, 3] + s * length * T[:3, i]
        for T in frames.values()
        for i in range(3)
        for s in (0, 1.3)
    ]
    set_equal_3d(ax, np.array(points), margin=0.1 * length)
    ax.set_xlabel(f"x_a ({unit})")
    ax.set_ylabel(f"y_a ({unit})")
    ax.set_zlabel(f"z_a ({unit})")
    ax.view_init(elev=20, azim=150)
    title = "Example 3.19 (Figure 3.18): the camera scene"
    ax.set_title(title)
    lines = [title + f", in the room's frame {{a}}, lengths in {unit}"]
    lines += [f"{ROLES[k]}: " + frame_text(T, k) for k, T in frames.items()]
    lines.append(
        "dotted: the camera's lines of sight to {b} and {e}; solid: the arm from {b} to {c}; "
        f"the camera sees {{b}} {fmt(np.linalg.norm(origin['b'] - origin['d']), 0)} {unit} "
        f"and {{e}} {fmt(np.linalg.norm(origin['e'] - origin['d']), 0)} {unit} away"
    )
    spread_labels(fig)
    show(fig)
    return PlotResult(fig, "\n".join(lines), {"frames": frames})
