"""The scene of a body turned about a drawn axis: the problems of section 1.7.

The axis through the origin is drawn by its azimuth (in the x_s-y_s plane, from x_s towards
y_s) and its elevation (from that plane towards z_s); the body's frame {b} is drawn before the
turn (dashed) and after it (solid). Everything a student reads off the figure is also in its
text, in words and numbers.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validation import as_scalar
from ._base import (
    ACCENT,
    PATH_COLOR,
    PlotResult,
    as_frame,
    fmt,
    pyplot,
    set_equal_3d,
    show,
    spread_labels,
)
from .frames import draw_frame


def axis_from_angles(azimuth_deg: float, elevation_deg: float) -> np.ndarray:
    """The unit axis of azimuth and elevation in degrees, as the scene draws it.

    Examples
    --------
    >>> print(fmt(axis_from_angles(90, 0)))
    (0, 1, 0)
    """
    a, e = (
        np.radians(as_scalar(azimuth_deg, "azimuth_deg")),
        np.radians(as_scalar(elevation_deg, "elevation_deg")),
    )
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def _arc(ax, center, e1, e2, radius, angle, **style) -> np.ndarray:
    """An arc from e1 towards e2 (orthonormal) through ``angle`` radians; its end point."""
    t = np.linspace(0.0, angle, 50)[:, None]
    points = center + radius * (np.cos(t) * e1 + np.sin(t) * e2)
    ax.plot(*points.T, **style)
    return points[-1]


def plot_turn_scene(
    azimuth_deg: float, elevation_deg: float, turn_deg: float, R_start: Any
) -> PlotResult:
    """A body frame {b} turned about a drawn axis through the origin of {s}.

    Parameters
    ----------
    azimuth_deg, elevation_deg : float
        The axis's direction: its azimuth in the x_s-y_s plane from x_s towards y_s, and its
        elevation from that plane towards z_s, in degrees.
    turn_deg : float
        The turn about the axis, in degrees, positive by the right-hand rule about the drawn
        direction.
    R_start : array_like, shape (3, 3)
        The orientation R_sb of {b} before the turn.

    Returns
    -------
    PlotResult
        ``data``: ``axis`` (3,) the unit axis, ``turn`` the angle in radians, ``R_start`` and
        ``R_end`` the orientations of {b} before and after (R_end = Rot(axis, turn) R_start).
    """
    from ..rotation_exp import rotation_from_axis_angle

    plt = pyplot()
    u = axis_from_angles(azimuth_deg, elevation_deg)
    turn = np.radians(as_scalar(turn_deg, "turn_deg"))
    R0 = as_frame(R_start, "R_start")[:3, :3]
    R1 = rotation_from_axis_angle(u, turn) @ R0

    fig = plt.figure(figsize=(10, 5))
    left = fig.add_subplot(1, 2, 1, projection="3d")
    right = fig.add_subplot(1, 2, 2, projection="3d")
    for ax in (left, right):
        ax.plot(*np.array([-0.3 * u, 1.6 * u]).T, color=ACCENT, linestyle="--", linewidth=2)
        ax.text(*(1.75 * u), r"$\hat\omega$", fontsize=14, ha="center")
    draw_frame(left, np.eye(3), "s", length=1.0)
    flat = np.array([u[0], u[1], 0.0])
    if np.linalg.norm(flat) > 1e-9:
        flat /= np.linalg.norm(flat)
        left.plot(*np.array([np.zeros(3), 1.2 * flat]).T, color=ACCENT, linestyle=":")
        a = np.radians(azimuth_deg)
        _arc(left, 0, np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), 0.5, a, color=ACCENT)
        half = axis_from_angles(azimuth_deg / 2, 0)
        left.text(*(0.6 * half + [0, 0, -0.2]), f"azimuth {azimuth_deg:g}°", fontsize=11)
        _arc(left, 0, flat, np.array([0, 0, 1.0]), 0.8, np.radians(elevation_deg), color=ACCENT)
        middle = axis_from_angles(azimuth_deg, elevation_deg / 2)
        left.text(*(0.95 * middle + [0, 0, 0.12]), f"elevation {elevation_deg:g}°", fontsize=11)
    else:
        left.text(*(1.2 * u), f"elevation {elevation_deg:g}°", fontsize=11, color=PATH_COLOR)
    # the turn: an arc about the axis, its arrow head at the end
    e1 = np.cross(u, [0.0, 0.0, 1.0]) if abs(u[2]) < 0.9 else np.cross(u, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(u, e1)
    end = _arc(left, 1.2 * u, e1, e2, 0.35, turn, color=PATH_COLOR, linewidth=2)
    tangent = np.sign(turn) * (-np.sin(turn) * e1 + np.cos(turn) * e2)
    left.quiver(*end, *(0.12 * tangent), color=PATH_COLOR, arrow_length_ratio=1.0)
    left.text(*(1.2 * u - 0.5 * e2), f"turn {turn_deg:g}°", fontsize=11, color=PATH_COLOR)
    set_equal_3d(left, np.vstack([np.eye(3), -np.eye(3) * 0.2, 1.7 * u]), margin=0.2)
    left.set_title("{s}, the axis and the turn")

    draw_frame(right, R0, "b", length=0.9, style="--")
    draw_frame(right, R1, "b'", length=0.9, style="-")
    set_equal_3d(right, np.vstack([0.9 * R0.T, 0.9 * R1.T, 1.7 * u]), margin=0.2)
    right.set_title("{b} before (dashed) and after (solid)")
    for ax in (left, right):  # a scene, not a chart: the frames and the angles carry the numbers
        ax.set_xticklabels([])
        ax.set_yticklabels([])
        ax.set_zticklabels([])

    text = (
        f"A body frame {{b}} turned about an axis through the origin of {{s}}. The axis has "
        f"azimuth {azimuth_deg:g} deg (in the x_s-y_s plane, from x_s towards y_s) and "
        f"elevation {elevation_deg:g} deg (from that plane towards z_s), unit direction "
        f"{fmt(u)}. The turn is {turn_deg:g} deg, right-handed about that direction. "
        f"Before the turn {{b}} has x_b = {fmt(R0[:, 0])}, y_b = {fmt(R0[:, 1])}, "
        f"z_b = {fmt(R0[:, 2])} in {{s}} (dashed); after it x_b' = {fmt(R1[:, 0])}, "
        f"y_b' = {fmt(R1[:, 1])}, z_b' = {fmt(R1[:, 2])} (solid)."
    )
    spread_labels(fig)
    show(fig)
    return PlotResult(fig, text, {"axis": u, "turn": turn, "R_start": R0, "R_end": R1})
