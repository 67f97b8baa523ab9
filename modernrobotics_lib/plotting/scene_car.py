"""The turning car of section 1.9 (after the book's Example 3.23), seen from above: the ground
frame {s}, the circle the car drives on, the car and its body frame {b}."""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validation import as_array, as_positive, as_scalar
from ._base import ACCENT, AXIS_COLORS, PATH_COLOR, PlotResult, fmt, pyplot, show, spread_labels


def car_scene(c: Any, rho: float, phi: float, omega: float) -> dict[str, np.ndarray]:
    """The car's frame and twists: it drives on the circle of radius ``rho`` about the point
    ``c`` of the ground, seen at the angle ``phi`` (measured at ``c`` from the direction of
    x_s), its nose pointing counterclockwise along the circle, and it turns at the yaw rate
    ``omega`` (rad/s, counterclockwise positive: backwards when negative).

    {b} has its origin at the car, x_b along its nose, y_b to its left and z_b = z_s up:

    .. math:: p = c + \\rho(\\cos\\phi, \\sin\\phi, 0), \\quad
        R_{sb} = \\mathrm{Rot}(\\hat z, \\phi + \\pi/2), \\quad
        \\mathcal V_s = (0, 0, \\omega, c \\times (0, 0, \\omega)), \\quad
        \\mathcal V_b = [\\mathrm{Ad}_{T_{sb}^{-1}}]\\mathcal V_s

    Parameters
    ----------
    c : array_like, shape (3,)
        The centre of the turn, on the ground (its z is 0).
    rho : float
        The radius of the circle (positive).
    phi, omega : float
        The car's angle on the circle (radians) and its yaw rate (rad/s).

    Returns
    -------
    dict of str -> ndarray
        ``p`` (3,), ``T_sb`` (4, 4), ``V_s`` (6,), ``V_b`` (6,).

    Examples
    --------
    >>> scene = car_scene([2, -1, 0], 2, np.pi / 2, 2)
    >>> print(np.round(scene["V_s"], 12), np.round(scene["V_b"], 12))
    [ 0.  0.  2. -2. -4.  0.] [0. 0. 2. 4. 0. 0.]
    """
    c = as_array(c, "c", (3,), batch=False)
    rho = as_positive(rho, "rho")
    phi, omega = as_scalar(phi, "phi"), as_scalar(omega, "omega")
    heading = phi + np.pi / 2
    ch, sh = np.cos(heading), np.sin(heading)
    R = np.array([[ch, -sh, 0.0], [sh, ch, 0.0], [0.0, 0.0, 1.0]])
    p = c + rho * np.array([np.cos(phi), np.sin(phi), 0.0])
    T_sb = np.eye(4)
    T_sb[:3, :3], T_sb[:3, 3] = R, p
    w = np.array([0.0, 0.0, omega])
    V_s = np.concatenate([w, np.cross(c, w)])  # the body point at the origin of {s}
    V_b = np.concatenate([R.T @ w, R.T @ np.cross(w, p - c)])  # the car's own velocity
    return {"p": p, "T_sb": T_sb, "V_s": V_s, "V_b": V_b}


def _arrow(ax, start, d, color, label, style="-"):
    ax.annotate(
        "",
        xy=(start[0] + d[0], start[1] + d[1]),
        xytext=(start[0], start[1]),
        arrowprops={"arrowstyle": "-|>", "color": color, "linewidth": 2, "linestyle": style},
    )
    ax.text(start[0] + 1.2 * d[0], start[1] + 1.2 * d[1], label, ha="center", va="center")


def plot_car_scene(c: Any, rho: float, phi: float, omega: float) -> PlotResult:
    """The car of :func:`car_scene` seen from above, with equal axes in metres.

    The ground frame {s} at the origin (x_s, y_s drawn, z_s out of the page), the circle
    (dashed) about its centre c, the radius to the car with the angle phi at c, the car as a
    box with its frame {b} (x_b, y_b drawn, z_b out of the page) and an arrow for the sense of
    the turn.

    Parameters
    ----------
    c, rho, phi, omega
        As in :func:`car_scene`.

    Returns
    -------
    PlotResult
        ``text`` gives the scene in words and numbers (the circle, the car's angle, the axes of
        {b} in words, the yaw rate), not the answers; ``data`` is :func:`car_scene`.
    """
    scene = car_scene(c, rho, phi, omega)
    c, p, R = np.asarray(c, dtype=float), scene["p"], scene["T_sb"][:3, :3]
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(c[0] + rho * np.cos(t), c[1] + rho * np.sin(t), "--", color=ACCENT, linewidth=1)
    ax.plot(*np.transpose([c[:2], p[:2]]), ":", color=ACCENT, linewidth=1.2)
    ax.plot(*c[:2], "o", color="black")
    ax.text(c[0], c[1] - 0.12 * rho, "c", ha="center", va="top")
    ax.text(*((c[:2] + p[:2]) / 2 - 0.12 * rho * R[:2, 0]), f"ρ = {fmt(rho)} m", ha="center")
    arc = np.linspace(0, phi, 40)
    ax.plot(c[0] + 0.3 * rho * np.cos(arc), c[1] + 0.3 * rho * np.sin(arc), color=ACCENT)
    mid = phi / 2
    ax.text(c[0] + 0.42 * rho * np.cos(mid), c[1] + 0.42 * rho * np.sin(mid), "φ", ha="center")
    ax.plot([c[0], c[0] + 0.45 * rho], [c[1], c[1]], ":", color=ACCENT, linewidth=0.8)
    size = 0.15 * rho
    box = np.array([[-1, -0.5], [1, -0.5], [1, 0.5], [-1, 0.5], [-1, -0.5]]) * size
    corners = box @ R[:2, :2].T + p[:2]
    ax.fill(*corners.T, facecolor="#DDDDDD", edgecolor="black", zorder=0)
    for i, name in enumerate(("x_s", "y_s")):
        _arrow(ax, (0, 0), 0.4 * rho * np.eye(2)[i], AXIS_COLORS[i], f"${name}$")
    ax.text(0.02 * rho, -0.08 * rho, "{s}, $z_s$ out of the page", ha="left", va="top")
    for i, name in enumerate(("x_b", "y_b")):
        _arrow(ax, p[:2], 0.45 * rho * R[:2, i], AXIS_COLORS[i], f"${name}$")
    ax.text(*(p[:2] - 0.2 * rho * (R[:2, 0] + R[:2, 1])), "{b}", ha="center", va="center")
    sense = np.sign(omega) if omega else 1.0
    turn = phi + np.linspace(0.25, 0.6, 20) * sense
    ax.plot(
        *(c[:2] + 1.15 * rho * np.column_stack([np.cos(turn), np.sin(turn)])).T, color=PATH_COLOR
    )
    arc_pts = c[:2] + 1.15 * rho * np.column_stack([np.cos(turn), np.sin(turn)])
    ax.annotate(
        "",
        xy=arc_pts[-1],
        xytext=arc_pts[-2],
        arrowprops={"arrowstyle": "-|>", "color": PATH_COLOR},
    )
    ax.text(*(c[:2] + 1.12 * (arc_pts[-1] - c[:2])), f"ω = {fmt(omega)} rad/s", ha="center")
    ax.set_aspect("equal")
    ax.set_xlabel("$x_s$ (m)")
    ax.set_ylabel("$y_s$ (m)")
    ax.grid(True, linewidth=0.3)
    # {s}'s arrows and their labels inside the axes too
    span = np.vstack(
        [[-0.1 * rho, -0.2 * rho], [0.6 * rho] * 2, c[:2] + 1.35 * rho, c[:2] - 1.35 * rho]
    )
    ax.set_xlim(span[:, 0].min() - 0.3, span[:, 0].max() + 0.3)
    ax.set_ylim(span[:, 1].min() - 0.3, span[:, 1].max() + 0.3)
    ax.set_title("The turning car, seen from above")
    direction = "counterclockwise" if omega >= 0 else "clockwise (the car backs up)"
    text = (
        "The turning car seen from above, lengths in metres. {s}: the ground frame, z_s up "
        "(out of the page). The car drives on the circle (dashed) of radius "
        f"rho = {fmt(rho)} about the centre c = {fmt(c)}; it is at the angle "
        f"phi = {fmt(phi)} rad ({np.degrees(phi):.1f} deg) measured at c from the direction "
        "of x_s. Its frame {b}: origin at the car, x_b along its nose (pointing "
        "counterclockwise along the circle), y_b to its left, z_b up. It turns about the "
        f"vertical line through c at the yaw rate omega = {fmt(omega)} rad/s, {direction}."
    )
    spread_labels(fig)
    show(fig)
    return PlotResult(fig, text, scene)
