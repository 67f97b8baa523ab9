"""The hand, the apple and the wrist sensor of section 1.9 (after the book's Example 3.28), seen
from the side: the sensor frame {f}, the hand's frame {h} and the apple's frame {a} at their
centres of mass, and the two weights."""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validation import as_positive, as_transform
from ._base import AXIS_COLORS, AXIS_NAMES, PATH_COLOR, PlotResult, fmt, pyplot, show, spread_labels


def _inverse(T: np.ndarray) -> np.ndarray:
    R, p = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = R.T, -R.T @ p
    return out


def _to_frame(T_xf: np.ndarray, F_x: np.ndarray) -> np.ndarray:
    """[Ad_T_xf]^T F_x: a wrench written in {x} moved to {f}."""
    R, p = T_xf[:3, :3], T_xf[:3, 3]
    m, f = F_x[:3], F_x[3:]
    return np.concatenate([R.T @ (m - np.cross(p, f)), R.T @ f])


def weight_wrench(T_xf: Any, mass: float, g: float = 10.0) -> np.ndarray:
    """The weight of a body of ``mass`` acting at the origin of {x} (its centre of mass),
    written in {x}: no moment about that point, the force ``mass * g`` along -y_f.

    .. math:: \\mathcal F_x = (0, R_{xf}\\,(0, -mg, 0))

    Parameters
    ----------
    T_xf : array_like, shape (4, 4)
        The configuration of the sensor frame {f} (whose y_f points up) in {x}.
    mass, g : float
        The mass (kg) and gravity (m/s^2), both positive.

    Returns
    -------
    ndarray, shape (6,)
        The wrench ordered (m, f).

    Examples
    --------
    >>> T_af = [[1, 0, 0, -0.25], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]
    >>> print(weight_wrench(T_af, 0.1) + 0.0)
    [0. 0. 0. 0. 0. 1.]
    """
    T_xf = as_transform(T_xf, "T_xf")
    weight = as_positive(mass, "mass") * as_positive(g, "g")
    return np.concatenate([np.zeros(3), T_xf[:3, :3] @ np.array([0.0, -weight, 0.0])])


def wrench_scene(
    T_hf: Any, T_af: Any, m_h: float, m_a: float, g: float = 10.0
) -> dict[str, np.ndarray]:
    """The wrenches of the scene: the hand's and the apple's weights in their own frames, the
    sensor's reading and the point of its line of force nearest the sensor.

    .. math:: \\mathcal F_f = [\\mathrm{Ad}_{T_{hf}}]^{\\mathsf T}\\mathcal F_h
        + [\\mathrm{Ad}_{T_{af}}]^{\\mathsf T}\\mathcal F_a, \\qquad
        r = \\frac{f_f \\times m_f}{\\|f_f\\|^2}

    Parameters
    ----------
    T_hf, T_af : array_like, shape (4, 4)
        The sensor frame {f} in the hand's frame {h} and in the apple's frame {a}.
    m_h, m_a, g : float
        The masses (kg) and gravity (m/s^2).

    Returns
    -------
    dict of str -> ndarray
        ``F_h``, ``F_a``, ``F_f`` (6,) and ``r`` (3,).

    Examples
    --------
    >>> T_hf = [[1, 0, 0, -0.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    >>> T_af = [[1, 0, 0, -0.25], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]
    >>> scene = wrench_scene(T_hf, T_af, 0.5, 0.1)
    >>> print(scene["F_f"] + 0.0, scene["r"] + 0.0)
    [ 0.    0.   -0.75  0.   -6.    0.  ] [0.125 0.    0.   ]
    """
    T_hf, T_af = as_transform(T_hf, "T_hf"), as_transform(T_af, "T_af")
    F_h, F_a = weight_wrench(T_hf, m_h, g), weight_wrench(T_af, m_a, g)
    F_f = _to_frame(T_hf, F_h) + _to_frame(T_af, F_a)
    m, f = F_f[:3], F_f[3:]
    return {"F_h": F_h, "F_a": F_a, "F_f": F_f, "r": np.cross(f, m) / (f @ f)}


def _draw_frame_side(ax, T: np.ndarray, label: str, length: float) -> list[str]:
    """A frame's axes projected on the x_f-y_f plane; an axis across the page is named."""
    p = T[:3, 3]
    across = []
    for i, name in enumerate(AXIS_NAMES):
        d = T[:3, i] * length
        if np.hypot(d[0], d[1]) < 0.2 * length:
            across.append(f"${name}_{label}$ {'out of' if d[2] > 0 else 'into'} page")
            continue
        ax.annotate(
            "",
            xy=(p[0] + d[0], p[1] + d[1]),
            xytext=(p[0], p[1]),
            arrowprops={"arrowstyle": "-|>", "color": AXIS_COLORS[i], "linewidth": 2},
        )
        ax.text(p[0] + 1.25 * d[0], p[1] + 1.25 * d[1], f"${name}_{label}$", ha="center")
    ax.text(
        p[0] + 0.1 * length,
        p[1] - 0.2 * length,
        f"{{{label}}}" + ("\n" + "\n".join(across) if across else ""),
        ha="left",
        va="top",
        fontsize=8,
    )
    return across


def plot_wrench_scene(T_hf: Any, T_af: Any, m_h: float, m_a: float, g: float = 10.0) -> PlotResult:
    """The scene of :func:`wrench_scene` seen from the side, in the sensor frame's x_f-y_f
    plane (y_f up), with equal axes in metres.

    The gripper is a grey bar from the sensor to the apple; each frame's axes in the page are
    arrows (x, y, z in :data:`AXIS_COLORS`, each lettered), an axis across the page is named in
    words; each weight is a downward arrow at its centre of mass, lettered with its size.

    Parameters
    ----------
    T_hf, T_af, m_h, m_a, g
        As in :func:`wrench_scene`.

    Returns
    -------
    PlotResult
        ``text`` gives the frames' origins and axes in {f} and the masses in words, not the
        wrenches; ``data`` is :func:`wrench_scene`.
    """
    scene = wrench_scene(T_hf, T_af, m_h, m_a, g)
    frames = {
        "f": np.eye(4),
        "h": _inverse(as_transform(T_hf, "T_hf")),
        "a": _inverse(as_transform(T_af, "T_af")),
    }
    origins = np.array([T[:3, 3] for T in frames.values()])
    reach = max(float(np.abs(origins[:, :2]).max()), 0.05)
    length = 0.2 * reach
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8.5, 4.5))
    far = frames["a"][:3, 3]
    ax.plot(
        [0, far[0]], [0, far[1]], color="#BBBBBB", linewidth=10, solid_capstyle="round", zorder=0
    )
    lines = []
    for label, T in frames.items():
        across = _draw_frame_side(ax, T, label, length)
        axes = ", ".join(f"{n}_{label} = {fmt(T[:3, i])}" for i, n in enumerate(AXIS_NAMES))
        lines.append(
            f"{{{label}}}: origin {fmt(T[:3, 3])} in {{f}}; {axes}"
            + (f" ({'; '.join(a.replace('$', '') for a in across)})" if across else "")
        )
    for label, mass in (("h", m_h), ("a", m_a)):
        p = frames[label][:3, 3]
        ax.annotate(
            "",
            xy=(p[0], p[1] - 1.6 * length),
            xytext=(p[0], p[1]),
            arrowprops={
                "arrowstyle": "-|>",
                "color": PATH_COLOR,
                "linewidth": 2,
                "linestyle": "--",
            },
        )
        ax.text(
            p[0] - 0.08 * length,
            p[1] - 1.5 * length,
            f"{fmt(mass * g)} N",
            color=PATH_COLOR,
            ha="right",
        )
    ax.set_aspect("equal")
    ax.set_xlim(-0.6 * reach, 1.5 * reach)
    ax.set_ylim(-0.9 * reach, 0.6 * reach)
    ax.set_xlabel("$x_f$ (m)")
    ax.set_ylabel("$y_f$ (m), up")
    ax.grid(True, linewidth=0.3)
    ax.set_title("The hand, the apple and the wrist sensor, seen from the side")
    text = (
        "The hand holding an apple, seen from the side, lengths in metres, in the sensor's "
        f"frame {{f}} (y_f up, z_f out of the page); gravity g = {fmt(g)} m/s^2 points along "
        f"-y_f. The sensor {{f}} is at the wrist; the hand, {fmt(m_h)} kg, has its centre of "
        f"mass at the origin of {{h}}; the apple, {fmt(m_a)} kg, at the origin of {{a}}.\n"
        + "\n".join(lines)
    )
    spread_labels(fig)
    show(fig)
    return PlotResult(fig, text, scene)
