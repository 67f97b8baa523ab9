"""Shared internals of the figures: colours, the PlotResult, matplotlib imported lazily."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._validation import as_transform

#: Colours of the x, y and z axes of a frame (colour-blind safe; labels carry the meaning too).
AXIS_COLORS = ("#FF6666", "#005533", "#1199EE")
AXIS_NAMES = ("x", "y", "z")
#: Colour and line style of a second, contrasting element (a path, a screw axis).
ACCENT = "#333333"
#: Colour of a path drawn on a grey surface (Okabe-Ito vermillion, colour-blind safe).
PATH_COLOR = "#D55E00"


@dataclass
class PlotResult:
    """A drawn figure together with its description in words.

    Attributes
    ----------
    figure : matplotlib.figure.Figure
    text : str
        The key content of the figure as text (its repr, so a notebook cell prints it).
    data : dict
        The numbers the figure was drawn from, for checks in a notebook or a test.
    widget : ipywidgets.Widget or None
        The sliders, when they were shown.
    """

    figure: Any
    text: str
    data: dict = field(default_factory=dict)
    widget: Any = None

    def __repr__(self) -> str:
        return self.text


# --------------------------------------------------------------------------------------------
# small internals


def pyplot():
    import matplotlib.pyplot as plt

    return plt


#: A frame turned by less than this (radians) is described as "no rotation": far above the ~1e-16
#: that rounding leaves in the log of an identity, far below the 0.05 deg the text can show.
NO_ROTATION_BELOW = 1e-9

#: A coin whose heading turns slower than this (rad/s) rolls on a straight line: the circle's
#: radius r theta_dot / phi_dot would be over 1e12 r, and its formula would lose every digit.
STRAIGHT_BELOW_HEADING_RATE = 1e-12


def fmt(x: Any, digits: int = 3) -> str:
    """Numbers as text, rounded to ``digits`` decimals, no trailing zeros: ``(0.866, -0.25, 0)``."""

    def one(value: float) -> str:
        text = f"{value:.{digits}f}".rstrip("0").rstrip(".") if digits else f"{value:.0f}"
        return "0" if text in ("-0", "") else text

    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return one(float(a))
    return "(" + ", ".join(one(float(v)) for v in a.ravel()) + ")"


def ipython():
    """The running IPython shell, or None outside IPython."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython ships with the course extra
        return None
    return get_ipython()


def in_kernel() -> bool:
    """True inside a Jupyter kernel (a frontend such as JupyterLab may be attached)."""
    shell = ipython()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


def widgets_available() -> bool:
    if not in_kernel():
        return False
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        return False
    return True


def show(fig) -> None:
    """Display ``fig`` now, in order, inside IPython (and close it so it is not shown twice)."""
    if ipython() is None:
        return
    from IPython.display import display

    display(fig)
    pyplot().close(fig)


def set_equal_3d(ax, points: np.ndarray, margin: float = 0.3) -> None:
    """Equal scale on the three axes of ``ax`` around ``points`` (n, 3)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    center = (lo + hi) / 2
    half = max(float((hi - lo).max()) / 2, 0.5) + margin
    ax.set_xlim(center[0] - half, center[0] + half)
    ax.set_ylim(center[1] - half, center[1] + half)
    ax.set_zlim(center[2] - half, center[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")


def as_frame(T: Any, name: str) -> np.ndarray:
    """A 4x4 transform from a 4x4 T or a 3x3 rotation (origin at 0)."""
    a = np.asarray(T, dtype=float)
    if a.shape == (3, 3):
        out = np.eye(4)
        out[:3, :3] = a
        a = out
    return as_transform(a, name)


# --------------------------------------------------------------------------------------------
# labels that do not overlap


def _labels(fig) -> tuple[list, list]:
    """The figure's labels that may move (the texts put on its axes) and those that stay (the
    titles, the axes' names, the figure's own texts)."""
    movable, fixed = [], [t for t in fig.texts if t.get_visible() and t.get_text().strip()]
    for ax in fig.axes:
        movable += [t for t in ax.texts if t.get_visible() and t.get_text().strip()]
        names = [ax.title, ax.xaxis.label, ax.yaxis.label]
        names += [ax.zaxis.label] if hasattr(ax, "zaxis") else []
        fixed += [t for t in names if t.get_visible() and t.get_text().strip()]
    return movable, fixed


def _projected(t) -> tuple[float, float] | None:
    """Where a label of a 3-D axes is drawn, in the axes' 2-D data coordinates (None: a 2-D
    label)."""
    if not hasattr(t, "get_position_3d"):
        return None
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*t.get_position_3d(), t.axes.get_proj())
    return float(x), float(y)


def label_box(t, renderer) -> np.ndarray:
    """The label ``t``'s box on the canvas, in pixels: (x0, y0, x1, y1) (a 3-D label where the
    projection puts it)."""
    flat = _projected(t)
    if flat is None:
        b = t.get_window_extent(renderer)
    else:
        xyz = t.get_position_3d()
        t.set_position(flat)
        b = t.get_window_extent(renderer)
        t.set_position_3d(xyz)
    return np.array([b.x0, b.y0, b.x1, b.y1])


def _pixel_of(ax, xyz: np.ndarray) -> np.ndarray:
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*xyz, ax.get_proj())
    return ax.transData.transform((float(x), float(y)))


def _move(t, shift: np.ndarray, dpi: float) -> None:
    """Move the label ``t`` by ``shift`` pixels on the canvas."""
    if hasattr(t, "get_position_3d"):  # the least 3-D step that moves its picture by shift
        xyz = np.asarray(t.get_position_3d(), dtype=float)
        ax, h = t.axes, 1e-3 * float(np.ptp(np.array(t.axes.get_w_lims())))
        base = _pixel_of(ax, xyz)
        J = np.column_stack([(_pixel_of(ax, xyz + h * e) - base) / h for e in np.eye(3)])
        t.set_position_3d(xyz + np.linalg.pinv(J) @ shift)
    elif getattr(t, "xyann", None) is not None and t.anncoords == "offset points":
        t.xyann = tuple(np.asarray(t.xyann, dtype=float) + shift * 72.0 / dpi)
    else:
        to = t.get_transform()
        t.set_position(to.inverted().transform(to.transform(t.get_position()) + shift))


def spread_labels(fig, pad: float = 3.0, rounds: int = 4) -> None:
    """Nudge the labels of ``fig`` apart until no two overlap (nor one a title): each
    overlapping pair is pushed apart, along its shorter overlap, by the least that frees it."""
    for _ in range(rounds):
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        movable, fixed = _labels(fig)
        boxes = np.array([label_box(t, renderer) for t in movable + fixed]).reshape(-1, 4)
        boxes[:, :2] -= pad / 2
        boxes[:, 2:] += pad / 2
        n, shift = len(movable), np.zeros((len(movable) + len(fixed), 2))
        clashed = False
        for _ in range(60):
            moved = False
            b = boxes + np.hstack([shift, shift])
            for i in range(n):
                for j in range(i + 1, len(b)):
                    over = np.minimum(b[i, 2:], b[j, 2:]) - np.maximum(b[i, :2], b[j, :2])
                    if (over <= 0).any():
                        continue
                    k = int(np.argmin(over))
                    side = 1.0 if (b[i, k] + b[i, k + 2]) >= (b[j, k] + b[j, k + 2]) else -1.0
                    step = np.zeros(2)
                    step[k] = side * (over[k] + 0.5)
                    if j < n:
                        shift[i] += step / 2
                        shift[j] -= step / 2
                    else:
                        shift[i] += step
                    b = boxes + np.hstack([shift, shift])
                    moved = clashed = True
            if not moved:
                break
        if not clashed:
            return
        for t, s in zip(movable, shift[:n]):
            if s.any():
                _move(t, s, fig.dpi)
