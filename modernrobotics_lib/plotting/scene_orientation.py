"""Scenes of orientations: a pan-tilt camera looking at a gripper in a room (section 1.5), and a
wheel that spins about its axle while the axle turns about the vertical (section 1.6).

Each scene is drawn from the numbers a task's cases use, with the frames as labelled triads
(:func:`~modernrobotics_lib.plotting.frames.frames_figure`), and its text says in words what
the picture shows: the frames, their positions and how each one is turned, in words, not the
matrices (those are what the tasks ask for).
"""

from __future__ import annotations

import numpy as np

from .._validation import as_scalar
from ._base import ACCENT, AXIS_COLORS, PATH_COLOR, PlotResult, fmt, show, spread_labels
from .frames import frames_figure

#: The camera's orientation at pan = tilt = 0: optical axis z_c along x_s, image x_c along
#: -y_s, image y_c down (-z_s): a camera's usual x right, y down, z forward.
CAMERA_AT_REST = np.array([[0.0, 0, 1], [-1, 0, 0], [0, -1, 0]])
#: Where the scene puts the camera, the gripper and the wheel (metres, in {s}); only the
#: orientations matter to the tasks.
CAMERA_AT = np.array([-1.5, -1.0, 2.0])
GRIPPER_AT = np.array([1.5, 1.5, 1.0])
WHEEL_AT = np.array([1.5, 1.5, 1.0])


def _rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def _frame(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def camera_orientation(pan: float, tilt: float) -> np.ndarray:
    """R_sc of the pan-tilt camera: Rot(z_s, pan) CAMERA_AT_REST Rot(x_c, -tilt).

    The pan turns the head about the room's vertical (a fixed axis: on the left); the tilt then
    dips the optical axis by ``tilt`` toward the floor, about the camera's own x_c (on the right).

    Examples
    --------
    >>> camera_orientation(0.0, 0.0)
    array([[ 0.,  0.,  1.],
           [-1.,  0.,  0.],
           [ 0., -1.,  0.]])
    >>> camera_orientation(0.0, np.pi / 2)[:, 2].round(12) + 0.0
    array([ 0.,  0., -1.])
    """
    return _rot_z(pan) @ CAMERA_AT_REST @ _rot_x(-tilt)


def gripper_orientation(yaw: float) -> np.ndarray:
    """R_sb of the gripper: approach axis z_b straight down, x_b horizontal at ``yaw`` from x_s
    (counter-clockwise seen from above), y_b = z_b x x_b.

    Examples
    --------
    >>> gripper_orientation(0.0) + 0.0
    array([[ 1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0., -1.]])
    """
    return _rot_z(yaw) @ np.diag([1.0, -1.0, -1.0])


def wheel_orientation(psi: float, phi: float) -> np.ndarray:
    """R_sb of the wheel: Rot(z_s, psi) Rot(y_b, phi), the heading psi about the room's
    vertical and the roll phi about the wheel's own axle y_b ({b} = {s} at psi = phi = 0).

    Examples
    --------
    >>> wheel_orientation(np.pi / 2, 0.0)[:, 1].round(12) + 0.0
    array([-1.,  0.,  0.])
    """
    return _rot_z(psi) @ _rot_y(phi)


def _screen(elev: float, azim: float) -> np.ndarray:
    """The rows of the picture's right and up directions for a view of 3-D axes (degrees)."""
    e, a = np.radians(elev), np.radians(azim)
    return np.array(
        [[-np.sin(a), np.cos(a), 0.0], [-np.sin(e) * np.cos(a), -np.sin(e) * np.sin(a), np.cos(e)]]
    )


def _clear_view(frames, default=(20.0, -60.0)) -> tuple[float, float]:
    """The view (elevation, azimuth) nearest ``default`` in which no two axes of one frame of
    ``frames`` (R, origin) are drawn on top of each other (at least 25 degrees apart on the
    picture) nor one end-on (at least 0.35 of its length seen), and no two origins are drawn
    closer than 1.2 m apart; else the view that comes nearest."""

    def score(view):
        S = _screen(*view)
        worst = []
        for R, _ in frames:
            d = S @ R  # the picture's right and up of the three axes, as columns
            lengths = np.linalg.norm(d, axis=0)
            angles = [
                np.degrees(
                    abs(np.arctan2(d[0, i] * d[1, j] - d[1, i] * d[0, j], d[:, i] @ d[:, j]))
                )
                for i, j in ((0, 1), (0, 2), (1, 2))
            ]
            worst.append(min(min(min(a, 180 - a) for a in angles) / 25, lengths.min() / 0.35))
        apart = min(
            float(np.linalg.norm(S @ (p - q)))
            for k, (_, p) in enumerate(frames)
            for _, q in frames[k + 1 :]
        )
        return min(*worst, apart / 1.2)

    views = [(e, default[1] + s * d) for d in range(0, 91, 10) for s in (1, -1) for e in (20, 30)]
    for view in views:
        if score(view) >= 1:
            return float(view[0]), float(view[1])
    best = max(views, key=score)
    return float(best[0]), float(best[1])


def _camera_side_view(ax, R_sc: np.ndarray, ahead: np.ndarray, tilt: float) -> None:
    """The camera seen from the side, x_c out of the page: across, the optical axis at rest
    (panned, not tilted); up, z_s; the tilted z_c and y_c, and the tilt's arc and arrow."""
    S = np.array([ahead, [0.0, 0.0, 1.0]])  # the picture's right and up, in {s}
    ax.plot([0, 1.4], [0, 0], color=ACCENT, linestyle=":")
    ax.text(1.42, 0.04, "optical axis at rest\n(pan only)", fontsize=9, va="bottom", ha="right")
    for i, name in ((1, "y"), (2, "z")):
        d = S @ R_sc[:, i]
        ax.annotate(
            "",
            xy=tuple(d),
            xytext=(0, 0),
            arrowprops={"arrowstyle": "-|>", "color": AXIS_COLORS[i], "linewidth": 2},
        )
        ax.text(*(1.15 * d), f"${name}_c$", fontsize=13, ha="center", va="center")
    ax.annotate(
        "", xy=(0, 0.9), xytext=(0, 0), arrowprops={"arrowstyle": "-|>", "color": AXIS_COLORS[2]}
    )
    ax.text(0, 1.0, "$z_s$ (up)", fontsize=11, ha="center", va="bottom")
    ax.plot(0, 0, marker="o", markersize=12, markerfacecolor="white", markeredgecolor="black")
    ax.plot(0, 0, marker=".", markersize=5, color="black")
    # x_c up and to the left of the head, where no axis is drawn (y_c points down for any tilt)
    ax.text(-0.1, 0.06, "$x_c$ (out of\nthe page)", fontsize=11, ha="right", va="bottom")
    t = np.linspace(0, -tilt, 40)  # the tilt turns the optical axis down by tilt
    arc = 0.75 * np.column_stack([np.cos(t), np.sin(t)])
    ax.plot(*arc.T, color=PATH_COLOR, linewidth=2)
    ax.annotate(
        "",
        xy=tuple(arc[-1]),
        xytext=tuple(arc[-4]),
        arrowprops={"arrowstyle": "-|>", "color": PATH_COLOR},
    )
    middle = 0.95 * np.array([np.cos(-tilt / 2), np.sin(-tilt / 2)])
    ax.text(*middle, f"tilt {np.degrees(tilt):.0f}°", color=PATH_COLOR, fontsize=12, va="center")
    ax.set_xlim(-1.3, 1.6)
    ax.set_ylim(-1.2, 1.3)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title("the camera from the side, $x_c$ out of the page", fontsize=11)


def plot_camera_scene(pan: float, tilt: float, yaw: float) -> PlotResult:
    """The room {s}, the pan-tilt camera {c} and the gripper {b} of section 1.5's scene.

    Parameters
    ----------
    pan, tilt : float
        The camera head's angles in radians (see :func:`camera_orientation`).
    yaw : float
        The gripper's angle in radians (see :func:`gripper_orientation`).

    Returns
    -------
    PlotResult
        ``data``: ``R_sc``, ``R_sb`` and the positions ``p_c``, ``p_b``.
    """
    pan, tilt, yaw = (as_scalar(v, n) for v, n in ((pan, "pan"), (tilt, "tilt"), (yaw, "yaw")))
    R_sc, R_sb = camera_orientation(pan, tilt), gripper_orientation(yaw)
    title = (
        f"camera {{c}}: pan {np.degrees(pan):.0f} deg, tilt {np.degrees(tilt):.0f} deg; "
        f"gripper {{b}}: yaw {np.degrees(yaw):.0f} deg"
    )
    frames = {"s": np.eye(4), "c": _frame(R_sc, CAMERA_AT), "b": _frame(R_sb, GRIPPER_AT)}
    # The camera's line of sight, its line of sight at rest (panned, not tilted), the
    # gripper's fingers and a table under it.
    sight = np.array([CAMERA_AT, CAMERA_AT + 2.5 * R_sc[:, 2]])
    ahead = _rot_z(pan) @ np.array([1.0, 0, 0])  # the optical axis at tilt = 0
    fig, ax, _ = frames_figure(frames, title, 0.8, {"s": ":", "c": "-", "b": "--"}, sight)
    ax.plot(*sight.T, color=ACCENT, linestyle="-.", linewidth=1)
    ax.plot(*np.array([CAMERA_AT, CAMERA_AT + 1.6 * ahead]).T, color=ACCENT, linestyle=":")
    # the tilt's arc: the optical axis turned from at rest (tilt 0) to the camera's tilt
    arc = [CAMERA_AT + 1.3 * camera_orientation(pan, t)[:, 2] for t in np.linspace(0, tilt)]
    ax.plot(*np.array(arc).T, color=PATH_COLOR, linewidth=2)
    for side in (-1, 1):
        finger = GRIPPER_AT + side * 0.25 * R_sb[:, 1]
        ax.plot(*np.array([finger, finger + 0.4 * R_sb[:, 2]]).T, color=PATH_COLOR, linewidth=3)
    corners = np.array([[0.5, 0.5, 0], [2.5, 0.5, 0], [2.5, 2.5, 0], [0.5, 2.5, 0], [0.5, 0.5, 0]])
    ax.plot(*corners.T, color=ACCENT, linewidth=1)
    view = _clear_view([(R_sc, CAMERA_AT), (R_sb, GRIPPER_AT), (np.eye(3), np.zeros(3))])
    ax.view_init(elev=view[0], azim=view[1])
    fig.set_size_inches(12.5, 7.0)
    ax.set_position([0.0, 0.02, 0.6, 0.9])
    _camera_side_view(fig.add_axes([0.63, 0.2, 0.35, 0.6]), R_sc, ahead, tilt)
    text = "\n".join(
        [
            title,
            "The room {s} has z_s up. The camera {c} sits on a pan-tilt head at "
            f"{fmt(CAMERA_AT)}: at pan = tilt = 0 its optical axis z_c points along x_s, its "
            "image's x_c along -y_s and its image's y_c down. The pan turns the head about the "
            "room's vertical z_s, counter-clockwise seen from above; the tilt then dips the "
            "optical axis toward the floor, about the camera's own x_c. The gripper {b} hangs "
            f"above the table at {fmt(GRIPPER_AT)}: its approach axis z_b points straight "
            "down, its x_b is horizontal, turned by the yaw from x_s (counter-clockwise seen "
            "from above), and y_b = z_b x x_b (between the fingers). The panel on the right "
            "shows the camera from the side, x_c out of the page: the optical axis at rest "
            "(pan only, dotted), the tilted z_c and y_c, and the tilt's arc from the one to the "
            "other.",
        ]
    )
    spread_labels(fig)
    show(fig)
    return PlotResult(
        fig,
        text,
        {
            "R_sc": R_sc,
            "R_sb": R_sb,
            "p_c": CAMERA_AT.copy(),
            "p_b": GRIPPER_AT.copy(),
            "view": view,
        },
    )


def plot_wheel_scene(psi: float, phi: float, psi_dot: float, phi_dot: float) -> PlotResult:
    """The wheel of section 1.6: {b} at its centre, the axle y_b turned by the heading psi about
    z_s, the wheel rolled by phi about its axle, with the two rates drawn as arrows.

    Parameters
    ----------
    psi, phi : float
        The heading and the roll angle in radians (see :func:`wheel_orientation`).
    psi_dot, phi_dot : float
        Their rates in rad/s.

    Returns
    -------
    PlotResult
        ``data``: ``R_sb`` and the rates.
    """
    psi, phi = as_scalar(psi, "psi"), as_scalar(phi, "phi")
    psi_dot, phi_dot = as_scalar(psi_dot, "psi_dot"), as_scalar(phi_dot, "phi_dot")
    R_sb = wheel_orientation(psi, phi)
    title = (
        f"wheel {{b}}: heading psi = {np.degrees(psi):.0f} deg (rate {psi_dot:g} rad/s), "
        f"roll phi = {np.degrees(phi):.0f} deg (rate {phi_dot:g} rad/s)"
    )
    frames = {"s": np.eye(4), "b": _frame(R_sb, WHEEL_AT)}
    # The wheel's rim in its x_b z_b plane, a spoke along x_b, and the axle.
    a = np.linspace(0, 2 * np.pi, 80)
    rim = WHEEL_AT + np.outer(np.cos(a), R_sb[:, 0]) + np.outer(np.sin(a), R_sb[:, 2])
    fig, ax, _ = frames_figure(
        frames, title, 0.8, {"s": ":", "b": "-"}, np.vstack([rim, WHEEL_AT + [0, 0, 1.3]])
    )
    ax.plot(*rim.T, color=ACCENT, linewidth=2)
    ax.plot(*np.array([WHEEL_AT, WHEEL_AT + R_sb[:, 0]]).T, color=ACCENT, linewidth=1)
    axle = np.array([WHEEL_AT - 0.6 * R_sb[:, 1], WHEEL_AT + 0.6 * R_sb[:, 1]])
    ax.plot(*axle.T, color=PATH_COLOR, linewidth=3)
    ax.quiver(*WHEEL_AT, 0, 0, 1.1, color=ACCENT, linestyle="--", arrow_length_ratio=0.1)
    ax.text(*(WHEEL_AT + [0, 0, 1.25]), r"$\dot\psi$ about $z_s$", fontsize=11, ha="center")
    tip = WHEEL_AT + 1.3 * R_sb[:, 1]
    ax.text(*tip, r"$\dot\phi$ about $y_b$", fontsize=11, ha="center")
    ax.view_init(elev=25, azim=-50)
    text = "\n".join(
        [
            title,
            "The room {s} has z_s up. The wheel's frame {b} sits at its centre "
            f"{fmt(WHEEL_AT)} with y_b along the axle; at psi = phi = 0 it is aligned with {{s}}. "
            "The heading psi turns the axle about the room's vertical z_s (counter-clockwise "
            "seen from above), and the wheel rolls by phi about its own axle y_b; psi grows at "
            "psi_dot and phi at phi_dot.",
        ]
    )
    spread_labels(fig)
    show(fig)
    return PlotResult(fig, text, {"R_sb": R_sb, "psi_dot": psi_dot, "phi_dot": phi_dot})


__all__ = [
    "CAMERA_AT_REST",
    "camera_orientation",
    "gripper_orientation",
    "plot_camera_scene",
    "plot_wheel_scene",
    "wheel_orientation",
]
