"""Figures and sliders for the course notebooks.

Every helper draws with matplotlib and returns a :class:`PlotResult` whose text describes the
figure's key content in words and numbers (a frame's origin and axis-angle, a workspace's radii),
so that nothing is shown by colour or by picture alone. In a notebook the text is what the cell
prints; ``result.figure`` is the figure, ``result.data`` the numbers it was drawn from.

Conventions kept in every figure:

* frame axes use the colour-blind-safe colours ``#FF6666``, ``#005533``, ``#1199EE`` for
  x, y, z, and every axis also carries a text label (``x_b``, ``y_b``, ``z_b``);
* where two curves must be told apart they differ in line style as well as colour.

matplotlib and ipywidgets are imported inside the functions, never at module import, so
``import modernrobotics_lib`` stays fast and never loads them; the core never imports this module.

The ``interactive_*`` helpers always draw a static figure first (so a notebook run by nbval, or
read in a plain viewer, shows the picture) and, when a live Jupyter kernel with ipywidgets is
available, add sliders below it that redraw the figure.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._validation import as_array, as_positive, as_scalar, as_transform, as_unit_vector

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


def _pyplot():
    import matplotlib.pyplot as plt

    return plt


#: A frame turned by less than this (radians) is described as "no rotation": far above the ~1e-16
#: that rounding leaves in the log of an identity, far below the 0.05 deg the text can show.
_NO_ROTATION_BELOW = 1e-9

#: A coin whose heading turns slower than this (rad/s) rolls on a straight line: the circle's
#: radius r theta_dot / phi_dot would be over 1e12 r, and its formula would lose every digit.
_STRAIGHT_BELOW_HEADING_RATE = 1e-12


def _fmt(x: Any, digits: int = 3) -> str:
    """Numbers as text, rounded to ``digits`` decimals, no trailing zeros: ``(0.866, -0.25, 0)``."""

    def one(value: float) -> str:
        text = f"{value:.{digits}f}".rstrip("0").rstrip(".") if digits else f"{value:.0f}"
        return "0" if text in ("-0", "") else text

    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return one(float(a))
    return "(" + ", ".join(one(float(v)) for v in a.ravel()) + ")"


def _ipython():
    """The running IPython shell, or None outside IPython."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython ships with the course extra
        return None
    return get_ipython()


def _in_kernel() -> bool:
    """True inside a Jupyter kernel (a frontend such as JupyterLab may be attached)."""
    shell = _ipython()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


def _widgets_available() -> bool:
    if not _in_kernel():
        return False
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        return False
    return True


def _show(fig) -> None:
    """Display ``fig`` now, in order, inside IPython (and close it so it is not shown twice)."""
    if _ipython() is None:
        return
    from IPython.display import display

    display(fig)
    _pyplot().close(fig)


def _set_equal_3d(ax, points: np.ndarray, margin: float = 0.3) -> None:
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


def _as_frame(T: Any, name: str) -> np.ndarray:
    """A 4x4 transform from a 4x4 T or a 3x3 rotation (origin at 0)."""
    a = np.asarray(T, dtype=float)
    if a.shape == (3, 3):
        out = np.eye(4)
        out[:3, :3] = a
        a = out
    return as_transform(a, name)


# --------------------------------------------------------------------------------------------
# frames


def frame_text(T: Any, label: str) -> str:
    """The key content of a frame as text: its origin, its axes and its axis-angle.

    Parameters
    ----------
    T : array_like, shape (4, 4) or (3, 3)
        The frame's configuration T_s{label} (a rotation matrix puts the origin at 0).
    label : str
        The frame's name, e.g. ``"b"``.

    Returns
    -------
    str

    Examples
    --------
    >>> print(frame_text(np.eye(4), "s"))
    {s}: origin (0, 0, 0); x_s = (1, 0, 0), y_s = (0, 1, 0), z_s = (0, 0, 1); no rotation
    """
    from .rotation_exp import axis_angle_from_exp_coords, exp_coords_from_rotation

    T = _as_frame(T, "T")
    R, p = T[:3, :3], T[:3, 3]
    axes = ", ".join(f"{n}_{label} = {_fmt(R[:, i])}" for i, n in enumerate(AXIS_NAMES))
    w = exp_coords_from_rotation(R)
    if np.linalg.norm(w) < _NO_ROTATION_BELOW:
        turn = "no rotation"
    else:
        omega_hat, theta = axis_angle_from_exp_coords(w)
        turn = f"rotated about {_fmt(omega_hat)} by {np.degrees(theta):.1f} deg"
    return f"{{{label}}}: origin {_fmt(p)}; {axes}; {turn}"


def draw_frame(ax, T: Any, label: str, length: float = 1.0, style: str = "-") -> str:
    """Draw a frame's three axes as labelled arrows on a 3-D axes ``ax``.

    The x, y, z axes are drawn in :data:`AXIS_COLORS` and each tip is labelled ``x_label``,
    ``y_label``, ``z_label``; the origin is labelled ``{label}``.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
    T : array_like, shape (4, 4) or (3, 3)
        The frame's configuration in the figure's (space) frame.
    label : str
    length : float
        Length of the drawn axes.
    style : str
        Line style of the arrows (``"-"``, ``"--"``, ...), to tell frames apart without colour.

    Returns
    -------
    str
        :func:`frame_text` of the frame.
    """
    T = _as_frame(T, "T")
    length = as_positive(length, "length")
    R, p = T[:3, :3], T[:3, 3]
    for i, name in enumerate(AXIS_NAMES):
        d = R[:, i] * length
        ax.quiver(
            *p, *d, color=AXIS_COLORS[i], linestyle=style, linewidth=2, arrow_length_ratio=0.15
        )
        tip = p + 1.2 * d
        ax.text(*tip, f"${name}_{{{label}}}$", color="black", fontsize=13, ha="center", va="center")
    ax.text(
        *(p - 0.15 * length * R.sum(axis=1)),
        f"$\\{{{label}\\}}$",
        fontsize=13,
        ha="center",
        va="center",
        bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.7, "pad": 1},
    )
    return frame_text(T, label)


def plot_frames(
    frames: Mapping[str, Any],
    title: str | None = None,
    length: float = 1.0,
    styles: Mapping[str, str] | None = None,
    extra_points: Any = None,
    view: tuple[float, float] | None = None,
) -> PlotResult:
    """One 3-D figure with the given frames, each a labelled triad.

    Parameters
    ----------
    frames : mapping of label -> T (4x4) or R (3x3)
        E.g. ``{"s": np.eye(4), "b": T_sb}``; each T is expressed in the figure's frame.
    title : str, optional
    length : float
        Length of the drawn axes.
    styles : mapping of label -> line style, optional
    extra_points : array_like, shape (n, 3), optional
        Points that must also fit in the view.
    view : (elevation, azimuth) in degrees, optional
        The camera, chosen so that frames apart in space are apart in the picture too.

    Returns
    -------
    PlotResult
        ``text`` lists every frame's origin, axes and axis-angle.
    """
    fig, ax, lines = _frames_figure(frames, title, length, styles, extra_points)
    if view is not None:
        ax.view_init(elev=view[0], azim=view[1])
    text = "\n".join(([title] if title else []) + lines)
    _show(fig)
    return PlotResult(fig, text, {"frames": {k: _as_frame(v, k) for k, v in frames.items()}})


def plot_planar_body(x_A: float = 1.0, y_A: float = 0.5, phi: float = 0.5) -> PlotResult:
    """A rigid body in the plane placed by three numbers: its points A, B, C counted one by one.

    A is free (2 numbers: x_A, y_A), B lies on the circle of radius |AB| about A (1 number: the
    angle phi of AB), C is fixed by its distances to A and B (0 numbers): 3 dof. No rotation
    matrix or transform is used: the points are placed with cos and sin of phi.

    Parameters
    ----------
    x_A, y_A : float
        Position of the point A.
    phi : float
        Direction of AB in radians, from the x-axis.

    Returns
    -------
    PlotResult
        ``data["points"]`` (3, 2): A, B, C; ``data["q"]``: (x_A, y_A, phi).
    """
    plt = _pyplot()
    x_A, y_A, phi = (as_scalar(v, n) for v, n in ((x_A, "x_A"), (y_A, "y_A"), (phi, "phi")))
    AB, AC, angle_C = 2.0, 1.6, np.radians(50)  # the body's own shape: |AB|, |AC|, angle BAC
    A = np.array([x_A, y_A])
    B = A + AB * np.array([np.cos(phi), np.sin(phi)])
    C = A + AC * np.array([np.cos(phi + angle_C), np.sin(phi + angle_C)])
    fig, ax = plt.subplots(figsize=(6.5, 5))
    ax.fill(*np.array([A, B, C]).T, color="#DDDDDD", zorder=0)
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(A[0] + AB * np.cos(t), A[1] + AB * np.sin(t), ":", color=ACCENT, linewidth=1)
    ax.plot(A[0] + AC * np.cos(t), A[1] + AC * np.sin(t), "--", color="#1199EE", linewidth=1)
    BC = np.linalg.norm(C - B)
    ax.plot(B[0] + BC * np.cos(t), B[1] + BC * np.sin(t), "--", color="#1199EE", linewidth=1)
    ax.plot([A[0], A[0] + 0.8], [A[1], A[1]], color=ACCENT, linewidth=1)
    arc = np.linspace(0, phi, 30)
    ax.plot(A[0] + 0.6 * np.cos(arc), A[1] + 0.6 * np.sin(arc), color=ACCENT, linewidth=1)
    ax.text(*(A + 0.75 * np.array([np.cos(phi / 2), np.sin(phi / 2)])), r"$\phi$", fontsize=12)
    for P, name, note in (
        (A, "A", "anywhere: 2 numbers $(x_A, y_A)$"),
        (B, "B", "on the dotted circle about $A$: 1 number, $\\phi$"),
        (C, "C", "where the dashed circles meet: 0 numbers"),
    ):
        ax.plot(*P, "o", color="black")
        ax.annotate(
            f"${name}$: {note}",
            P,
            xytext=(8, -14 if name == "A" else 8),
            textcoords="offset points",
            fontsize=10,
            bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.85},
        )
    ax.set_aspect("equal")
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_title(r"a planar rigid body: $2 + 1 + 0 = 3$ dof")
    ax.margins(0.1)
    text = (
        f"planar rigid body: A = {_fmt(A)} (2 numbers), B = {_fmt(B)} at angle "
        f"phi = {_fmt(phi)} rad from A (1 number), C = {_fmt(C)} fixed by |AC| and |BC| "
        "(0 numbers): 3 dof, q = (x_A, y_A, phi)"
    )
    _show(fig)
    return PlotResult(fig, text, {"points": np.array([A, B, C]), "q": (x_A, y_A, phi)})


#: Schematics of the classic mechanisms of section 1.1: joints (name -> (x, y)), links (joint
#: names; the first link is the ground), joint types (name -> R, P, U or S), and the counts.
_MECHANISMS = {
    "four-bar linkage": {
        "m": 3,
        "joints": {"A": (0, 0), "B": (3, 0), "C": (0.6, 1.6), "D": (2.8, 2.0)},
        "links": [("A", "B"), ("A", "C"), ("C", "D"), ("D", "B")],
        "types": "RRRR",
    },
    "slider-crank": {
        "m": 3,
        "joints": {"A": (0, 0), "C": (0.9, 1.0), "P": (3.2, 0)},
        "links": [("A", "P"), ("A", "C"), ("C", "P"), ("P",)],
        "types": {"A": "R", "C": "R", "P": "R", "slide": "P"},
        "slider": "P",
    },
    "Stephenson six-bar": {
        "m": 3,
        "joints": {
            "A": (0, 0),
            "B": (2, 0),
            "C": (4, 0),
            "P": (0.4, 2.4),
            "Q": (2.4, 1.4),
            "R": (2.0, 3.4),
            "S": (3.6, 2.4),
        },
        "links": [("A", "B", "C"), ("A", "P"), ("B", "Q"), ("Q", "R"), ("C", "S"), ("P", "R", "S")],
        "types": "RRRRRRR",
    },
    "Watt six-bar": {
        "m": 3,
        "joints": {
            "A": (0, 0),
            "C": (2, 0),
            "B": (4, 0),
            "D": (1.3, 2.0),
            "E": (2.7, 2.0),
            "F": (-0.1, 2.6),
            "G": (4.1, 2.6),
        },
        "links": [("A", "C", "B"), ("C", "D", "E"), ("A", "F"), ("F", "D"), ("B", "G"), ("G", "E")],
        "types": "RRRRRRR",
    },
}

_JOINT_MARKERS = {
    "R": ("o", "white"),
    "P": ("s", "#CCCCCC"),
    "U": ("D", "white"),
    "S": ("o", "black"),
}


def _draw_planar_mechanism(ax, spec):
    """One planar schematic: the ground hatched, ternary links shaded, joints as markers."""
    pts = {k: np.array(v, dtype=float) for k, v in spec["joints"].items()}
    for i, link in enumerate(spec["links"]):
        xy = np.array([pts[j] for j in link])
        if i == 0:  # the ground: a hatched bar under its joints
            lo, hi = xy[:, 0].min() - 0.4, xy[:, 0].max() + 0.4
            ax.fill(
                [lo, hi, hi, lo],
                [-0.35, -0.35, -0.1, -0.1],
                facecolor="white",
                edgecolor=ACCENT,
                hatch="///",
                linewidth=1,
            )
            for x, y in xy:
                ax.plot([x, x], [y, -0.1], color=ACCENT, linewidth=2)
        elif len(link) == 3:
            ax.fill(*xy.T, facecolor="#BBDDF5", edgecolor="black", linewidth=2)
        elif len(link) == 2:
            ax.plot(*xy.T, color="black", linewidth=3)
    if "slider" in spec:
        x, y = pts[spec["slider"]]
        ax.add_patch(
            _pyplot().Rectangle(
                (x - 0.35, y - 0.22),
                0.7,
                0.44,
                facecolor="#CCCCCC",
                edgecolor="black",
                linewidth=2,
                zorder=3,
            )
        )
        ax.text(x, y - 0.55, "P", ha="center", fontsize=9)
    for x, y in pts.values():
        ax.plot(
            x,
            y,
            marker="o",
            markersize=8,
            markerfacecolor="white",
            markeredgecolor="black",
            markeredgewidth=1.5,
            zorder=4,
        )


def _draw_delta(ax):
    """Front view of a Delta robot: 3 legs, each an arm and a 4-link parallelogram."""
    ax.fill(
        [-3.2, 3.2, 3.2, -3.2],
        [4.0, 4.0, 4.3, 4.3],
        facecolor="white",
        edgecolor=ACCENT,
        hatch="///",
    )
    ax.plot([-0.9, 0.9], [0, 0], color="black", linewidth=5)
    ax.text(0, -0.45, "end-effector platform", ha="center", fontsize=8)
    for top_x, bottom_x in ((-2.4, -0.7), (0.0, 0.0), (2.4, 0.7)):
        elbow = np.array([top_x * 1.25, 2.9])
        ax.plot([top_x, elbow[0]], [4.0, elbow[1]], color="black", linewidth=3)  # upper arm
        ax.plot(
            top_x, 4.0, marker="s", markersize=8, markerfacecolor="white", markeredgecolor="black"
        )  # R at the base
        bar = [elbow + [-0.25, 0], elbow + [0.25, 0]]  # the elbow bar (R to the arm)
        low = [np.array([bottom_x - 0.25, 0.25]), np.array([bottom_x + 0.25, 0.25])]
        ax.plot(*np.array(bar).T, color="#1199EE", linewidth=3)
        ax.plot(*np.array(low).T, color="#1199EE", linewidth=3)
        for a, b in zip(bar, low):  # the two parallel rods, S at both ends
            ax.plot(*np.array([a, b]).T, color="#1199EE", linewidth=2)
            for q in (a, b):
                ax.plot(*q, marker="o", markersize=5, color="black")
        ax.plot([bottom_x, bottom_x], [0.25, 0], color="black", linewidth=1.5)
    ax.text(0, 4.45, "base: 3 actuated R joints", ha="center", fontsize=8)
    ax.text(
        3.2, 3.3, "each leg: an arm\nand a 4-link\nparallelogram\n(blue)", fontsize=8, ha="left"
    )


def _draw_stewart(ax):
    """Front view of a Stewart-Gough platform: 6 UPS legs between base and platform."""
    ax.fill(
        [-3.2, 3.2, 3.2, -3.2], [-0.3, -0.3, 0, 0], facecolor="white", edgecolor=ACCENT, hatch="///"
    )
    ax.plot([-1.6, 1.6], [3.2, 3.2], color="black", linewidth=6)
    ax.text(1.8, 3.2, "moving\nplatform", va="center", fontsize=8)
    base = [-2.8, -2.2, -0.3, 0.3, 2.2, 2.8]
    top = [-1.5, 0.6, -0.9, 0.9, -0.6, 1.5]
    for b, t in zip(base, top):
        a, c = np.array([b, 0.0]), np.array([t, 3.2])
        mid = a + 0.55 * (c - a)
        ax.plot(*np.array([a, mid]).T, color="black", linewidth=4)  # cylinder
        ax.plot(*np.array([a + 0.35 * (c - a), c]).T, color="#1199EE", linewidth=2)  # piston: P
        ax.plot(*a, marker="D", markersize=6, markerfacecolor="white", markeredgecolor="black")
        ax.plot(*c, marker="o", markersize=6, color="black")
    ax.text(0, -0.75, "U at the base, P along each leg, S at the platform", ha="center", fontsize=8)


def plot_mechanisms() -> PlotResult:
    """Schematics of the mechanisms counted in section 1.1, each with its Grübler count.

    Four-bar, slider-crank, Stephenson and Watt six-bars (planar, m = 3; ground hatched,
    ternary links shaded), the Delta robot and the Stewart-Gough platform with 6 UPS legs
    (spatial, m = 6, drawn from the front). Joints: R open circles, P grey blocks, U diamonds,
    S black dots.

    Returns
    -------
    PlotResult
        ``data["counts"]``: name -> (m, N, joint letters, dof by Grübler's formula);
        ``data["schematics"]``: the planar drawings' joints and links.
    """
    from .dof import grubler_from_joints

    plt = _pyplot()
    counts = {
        "four-bar linkage": (3, 4, "RRRR"),
        "slider-crank": (3, 4, "RRRP"),
        "Stephenson six-bar": (3, 6, "R" * 7),
        "Watt six-bar": (3, 6, "R" * 7),
        "Delta robot": (6, 17, "R" * 9 + "S" * 12),
        "Stewart-Gough platform (UPS legs)": (6, 14, "UPS" * 6),
    }
    fig, axes = plt.subplots(2, 3, figsize=(13, 8.5))
    lines = []
    for ax, (name, (m, N, joints)) in zip(axes.ravel(), counts.items()):
        if name in _MECHANISMS:
            _draw_planar_mechanism(ax, _MECHANISMS[name])
        elif name.startswith("Delta"):
            _draw_delta(ax)
        else:
            _draw_stewart(ax)
        n_dof = grubler_from_joints(m, N, joints)
        kinds = " + ".join(f"{joints.count(k)}{k}" for k in "RPUS" if k in joints)
        sum_f = sum({"R": 1, "P": 1, "U": 2, "S": 3}[k] for k in joints)
        ax.set_title(
            f"{name}\n$N = {N}$ links, $J = {len(joints)}$ ({kinds}): "
            f"${m}({N} - 1 - {len(joints)}) + {sum_f} = {n_dof}$ dof",
            fontsize=10,
        )
        ax.set_aspect("equal")
        ax.axis("off")
        ax.margins(0.12)
        lines.append(f"{name}: m = {m}, N = {N}, J = {len(joints)} ({kinds}), dof = {n_dof}")
    fig.text(
        0.5,
        0.01,
        "joints: R open circle, P grey block, U diamond, S black dot; "
        "ground hatched; ternary links (three joints) shaded",
        ha="center",
        fontsize=10,
    )
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    text = "Grübler's count of each drawn mechanism (N links with the ground, J joints):\n"
    text += "\n".join(lines)
    _show(fig)
    data = {
        "counts": {k: (*v, grubler_from_joints(*v)) for k, v in counts.items()},
        "schematics": _MECHANISMS,
    }
    return PlotResult(fig, text, data)


def _frames_figure(frames, title=None, length=1.0, styles=None, extra_points=None):
    """A new 3-D figure with labelled triads, not shown yet: (figure, axes, frame texts)."""
    plt = _pyplot()
    if not frames:
        raise ValueError("frames must name at least one frame; got an empty mapping")
    styles = dict(styles or {})
    fig = plt.figure(figsize=(7.5, 7.5))
    ax = fig.add_subplot(projection="3d")
    lines, points = [], []
    for label, T in frames.items():
        Tf = _as_frame(T, f"frames[{label!r}]")
        lines.append(draw_frame(ax, Tf, label, length, styles.get(label, "-")))
        points.extend([Tf[:3, 3] + length * Tf[:3, i] for i in range(3)] + [Tf[:3, 3]])
    if extra_points is not None:
        points.extend(as_array(extra_points, "extra_points", (3,)).reshape(-1, 3))
    _set_equal_3d(ax, np.array(points))
    if title:
        ax.set_title(title)
    return fig, ax, lines


def plot_displacements(
    T_sb: Any,
    omega_hat: Any,
    theta: float,
    p: Any,
    length: float = 0.8,
    view: tuple[float, float] | None = (10, -40),
) -> PlotResult:
    """A frame {b} displaced by T = (Rot(omega_hat, theta), p) in the fixed and in the body frame,
    with the paths its origin takes.

    Fixed frame, T_sb' = T T_sb: the origin swings on an arc about the axis omega_hat through
    the origin of {s}, then moves by p written in {s}. Body frame, T_sb'' = T_sb T: the origin
    moves by p written in {b} (a straight segment), then the frame turns in place.

    Parameters
    ----------
    T_sb : array_like, shape (4, 4)
    omega_hat : array_like, shape (3,)
        Unit rotation axis (read in {s} for {b'}, in {b} for {b''}).
    theta : float
        Angle in radians.
    p : array_like, shape (3,)
        Translation (read in {s} for {b'}, in {b} for {b''}).
    length : float
        Length of the drawn axes.
    view : (elevation, azimuth) in degrees, optional

    Returns
    -------
    PlotResult
        ``data``: ``T_sb1`` (T T_sb), ``T_sb2`` (T_sb T), and the drawn origin paths ``path1``,
        ``path2`` (each (n, 3)).
    """
    from .rotation_exp import rotation_from_axis_angle
    from .se3 import rp_to_transform

    T_sb = as_transform(T_sb, "T_sb")
    w = as_unit_vector(omega_hat, "omega_hat")
    theta = as_scalar(theta, "theta")
    p = as_array(p, "p", (3,), batch=False)
    T = rp_to_transform(rotation_from_axis_angle(w, theta), p)
    T_sb1, T_sb2 = T @ T_sb, T_sb @ T
    o = T_sb[:3, 3]
    arc = np.array([rotation_from_axis_angle(w, a) @ o for a in np.linspace(0, theta, 40)])
    path1 = np.vstack([arc, arc[-1] + np.linspace(0, 1, 20)[:, None] * p])
    path2 = o + np.linspace(0, 1, 20)[:, None] * (T_sb[:3, :3] @ p)
    frames = {"s": np.eye(4), "b": T_sb, "b'": T_sb1, "b''": T_sb2}
    title = r"fixed-frame $\{b'\} = T\,T_{sb}$ and body-frame $\{b''\} = T_{sb}T$"
    fig, ax, lines = _frames_figure(
        frames,
        title,
        length,
        {"s": ":", "b": "-", "b'": "--", "b''": "-."},
        extra_points=np.vstack([path1, path2]),
    )
    ax.plot(
        *path1.T,
        color=PATH_COLOR,
        linestyle="--",
        linewidth=2,
        label=r"origin of $\{b'\}$: rotate about $\hat\omega$ in $\{s\}$, then translate",
    )
    ax.plot(
        *path2.T,
        color=ACCENT,
        linestyle="-.",
        linewidth=2,
        label=r"origin of $\{b''\}$: translate in $\{b\}$, then turn in place",
    )
    ax.legend(loc="upper left", fontsize=9)
    if view is not None:
        ax.view_init(elev=view[0], azim=view[1])
    text = (
        f"T = (Rot({_fmt(w)}, {_fmt(theta)} rad), p = {_fmt(p)})\n"
        f"{{b'}} = T T_sb: the origin swings on an arc about the axis through the origin of {{s}}, "
        f"then moves by p in {{s}}: {_fmt(o)} -> {_fmt(T_sb1[:3, 3])} (dashed path)\n"
        f"{{b''}} = T_sb T: the origin moves by p written in {{b}}, then the frame turns in "
        f"place: {_fmt(o)} -> {_fmt(T_sb2[:3, 3])} (dash-dot path)\n" + "\n".join(lines)
    )
    _show(fig)
    return PlotResult(fig, text, {"T_sb1": T_sb1, "T_sb2": T_sb2, "path1": path1, "path2": path2})


def plot_rotation(omega_hat: Any, theta: float, R_start: Any = None) -> PlotResult:
    """A frame rotated about a fixed axis: the axis omega_hat, the frame before and after.

    Without ``R_start`` the frame starts as {s}; with it, the figure shows {b} (dashed) and the
    rotated {b'} (solid), the plot's own x, y, z axes being those of {s}.

    Parameters
    ----------
    omega_hat : array_like, shape (3,)
        Unit rotation axis, in {s}.
    theta : float
        Angle in radians.
    R_start : array_like, shape (3, 3), optional
        Starting orientation R_sb (default: aligned with {s}); the rotated frame is
        R_sb' = Rot(omega_hat, theta) R_sb (rotation about an axis fixed in {s}).

    Returns
    -------
    PlotResult
        ``data["R"]`` is Rot(omega_hat, theta), ``data["R_sb_new"]`` the rotated frame.
    """
    from .rotation_exp import rotation_from_axis_angle

    w = as_unit_vector(omega_hat, "omega_hat")
    theta = as_scalar(theta, "theta")
    R_sb = np.eye(3) if R_start is None else _as_frame(R_start, "R_start")[:3, :3]
    R = rotation_from_axis_angle(w, theta)
    R_new = R @ R_sb
    frames = {"s": np.eye(3)} if R_start is None else {"b": R_sb}  # the plot's axes are {s}
    frames["b'"] = R_new
    axis_line = np.stack([-0.4 * w, 1.4 * w])
    fig, ax, lines = _frames_figure(
        frames,
        rf"$\mathrm{{Rot}}(\hat\omega, \theta)$, $\theta = {_fmt(theta, 2)}$ rad",
        styles={"s": ":", "b": "--", "b'": "-"},
        extra_points=axis_line,
    )
    ax.plot(*axis_line.T, color=ACCENT, linestyle="--", linewidth=1.5)
    ax.text(*(1.5 * w), r"$\hat\omega$", fontsize=12)
    text = (
        f"rotation about omega_hat = {_fmt(w)} by theta = {_fmt(theta)} rad "
        f"({np.degrees(theta):.1f} deg)\n"
        f"Rot(omega_hat, theta) =\n{np.array2string(np.round(R, 3) + 0.0, precision=3)}\n"
        + "\n".join(lines)
    )
    _show(fig)
    return PlotResult(fig, text, {"R": R, "R_sb_new": R_new})


def plot_exp_coords_ball(rotations: Any = None, antipode: Any = (0.8, 0.6, 0.0)) -> PlotResult:
    """SO(3) as the solid ball of radius pi: each rotation at its exponential coordinates.

    The ball is drawn as a translucent sphere of radius pi; each given rotation is a dot at
    log R (axis times angle, |log R| <= pi); the two antipodal points +-pi u of the surface,
    which are one half turn, are joined by a dashed line.

    Parameters
    ----------
    rotations : array_like, shape (n, 3, 3), optional
        Rotations to place (default: 40 seeded random ones).
    antipode : array_like, shape (3,)
        Direction u of the antipodal pair drawn.

    Returns
    -------
    PlotResult
        ``data["points"]``: the exponential coordinates (n, 3); ``data["antipodes"]``: (2, 3).
    """
    from .rotation_exp import exp_coords_from_rotation, rotation_from_exp_coords

    plt = _pyplot()
    if rotations is None:
        rng = np.random.default_rng(0)
        rotations = rotation_from_exp_coords(rng.uniform(-np.pi, np.pi, (40, 3)))
    rotations = as_array(rotations, "rotations", (3, 3)).reshape(-1, 3, 3)
    points = np.array([exp_coords_from_rotation(R) for R in rotations])
    u = as_unit_vector(antipode, "antipode")
    pair = np.array([np.pi * u, -np.pi * u])
    fig = plt.figure(figsize=(7, 7))
    ax = fig.add_subplot(projection="3d")
    a, b = np.meshgrid(np.linspace(0, 2 * np.pi, 40), np.linspace(0, np.pi, 20))
    ax.plot_surface(
        np.pi * np.cos(a) * np.sin(b),
        np.pi * np.sin(a) * np.sin(b),
        np.pi * np.cos(b),
        color="#EEEEEE",
        alpha=0.15,
        edgecolor="#CCCCCC",
        linewidth=0.2,
    )
    ax.scatter(*points.T, color="#1199EE", s=18, depthshade=False)
    ax.plot(*pair.T, color=PATH_COLOR, linestyle="--", linewidth=2)
    ax.scatter(*pair.T, color=PATH_COLOR, s=60, depthshade=False)
    ax.text(*(pair[0] * 1.08), r"$\pi\hat u$", fontsize=13)
    ax.text(*(pair[1] * 1.08), r"$-\pi\hat u$", fontsize=13)
    ax.text(*(pair[1] * 1.08 - [0, 0, 0.6]), "the same half turn", fontsize=10)
    ax.scatter(0, 0, 0, color="black", s=30)
    ax.text(0, 0, 0.25, "$I$", fontsize=13)
    _set_equal_3d(ax, np.vstack([np.eye(3) * np.pi, -np.eye(3) * np.pi]), margin=0.0)
    ax.set_xlabel(r"$\hat\omega_1\theta$")
    ax.set_ylabel(r"$\hat\omega_2\theta$")
    ax.set_zlabel(r"$\hat\omega_3\theta$")
    ax.set_title(r"$SO(3)$ as the ball $\|\hat\omega\theta\| \leq \pi$, antipodes glued")
    text = (
        f"{len(points)} rotations placed at their exponential coordinates log R: all inside the "
        f"ball of radius pi (largest |log R| = {np.linalg.norm(points, axis=1).max():.3f}); the "
        "centre is the identity; the antipodal surface points "
        f"{_fmt(pair[0])} and {_fmt(pair[1])} are the same half turn"
    )
    _show(fig)
    return PlotResult(fig, text, {"points": points, "antipodes": pair})


# --------------------------------------------------------------------------------------------
# screws


def plot_screw_motion(
    q: Any, s_hat: Any, h: float, theta: float, T_start: Any = None, steps: int = 40
) -> PlotResult:
    """A frame moved along a screw axis: the axis, the start and end frames and the path.

    The screw axis passes through ``q`` along ``s_hat`` with pitch ``h``; the frame moves to
    T_sb' = e^{[S] theta} T_sb (S expressed in {s}). The origin traces a helix around the axis
    (a circle for h = 0, a straight line for h = inf).

    Parameters
    ----------
    q, s_hat : array_like, shape (3,)
    h : float
        Pitch (``np.inf`` for a pure translation).
    theta : float
        Angle (radians), or distance for h = inf.
    T_start : array_like, shape (4, 4), optional
        T_sb at theta = 0 (default: the identity, {b} at {s}).
    steps : int
        Number of points on the drawn path.

    Returns
    -------
    PlotResult
        ``data`` holds ``S``, ``T_end`` and the path of the origin ``path`` (steps, 3).
    """
    from .twists import screw_axis, transform_from_screw_axis

    plt = _pyplot()
    q = as_array(q, "q", (3,), batch=False)
    s = as_unit_vector(s_hat, "s_hat")
    theta = as_scalar(theta, "theta")
    S = screw_axis(q, s, h)
    T0 = np.eye(4) if T_start is None else as_transform(T_start, "T_start")
    thetas = np.linspace(0.0, theta, steps)
    Ts = transform_from_screw_axis(np.broadcast_to(S, (steps, 6)), thetas) @ T0
    path = Ts[:, :3, 3]
    T_end = Ts[-1]

    fig = plt.figure(figsize=(7.5, 7.5))
    ax = fig.add_subplot(projection="3d")
    start_text = draw_frame(ax, T0, "b", 1.0, ":")
    end_text = draw_frame(ax, T_end, "b'", 1.0, "-")
    ax.plot(*path.T, color=ACCENT, linewidth=1.5, linestyle="-.")
    ax.text(*path[(2 * len(path)) // 3], "  path of the origin", fontsize=9)
    # the axis line, long enough to span the path
    along = (path - q) @ s
    t = np.array([min(along.min(), 0.0) - 1.0, max(along.max(), 0.0) + 1.0])
    line = q + t[:, None] * s
    ax.plot(*line.T, color="black", linestyle="--", linewidth=1.2)
    ax.text(*line[0], "  screw axis", fontsize=10)
    ax.scatter(*q, color="black", marker="o")
    ax.text(*q, "  q", fontsize=10)
    _set_equal_3d(
        ax, np.vstack([path, line, T_end[:3, 3] + T_end[:3, :3].T, T0[:3, 3] + T0[:3, :3].T])
    )
    ax.view_init(elev=25, azim=-125)
    pitch = "inf (pure translation)" if np.isinf(h) else _fmt(h)
    pitch_tex = r"\infty" if np.isinf(h) else _fmt(h)
    ax.set_title(rf"screw: $h = {pitch_tex}$, $\theta = {_fmt(theta, 2)}$ rad")
    text = (
        f"screw axis through q = {_fmt(q)} along s_hat = {_fmt(s)}, pitch h = {pitch}\n"
        f"S = (omega, v) = {_fmt(S)}\n"
        f"moving theta = {_fmt(theta)} along it: origin {_fmt(path[0])} -> {_fmt(path[-1])}\n"
        f"start {start_text}\nend   {end_text}"
    )
    _show(fig)
    return PlotResult(fig, text, {"S": S, "T_end": T_end, "path": path})


# --------------------------------------------------------------------------------------------
# the planar 2R arm: workspace and C-space


def _draw_2r(ax, theta, L1, L2):
    """Draw the 2R arm on a 2-D axes; return (elbow, tip)."""
    from .workspace import planar_2r_fk

    theta = np.asarray(theta, dtype=float)
    elbow = L1 * np.array([np.cos(theta[0]), np.sin(theta[0])])
    tip = np.asarray(planar_2r_fk(theta, L1, L2), dtype=float)
    pts = np.array([[0.0, 0.0], elbow, tip])
    ax.plot(pts[:, 0], pts[:, 1], color="black", linewidth=3, marker="o", markersize=7)
    ax.annotate("joint 1", (0, 0), textcoords="offset points", xytext=(6, -14), fontsize=9)
    ax.annotate("joint 2", elbow, textcoords="offset points", xytext=(6, 6), fontsize=9)
    ax.annotate("tip", tip, textcoords="offset points", xytext=(6, 6), fontsize=9)
    return elbow, tip


def plot_2r_workspace(L1: float, L2: float, theta: Any = None, ax=None) -> PlotResult:
    """The workspace of a planar 2R arm, the annulus |L1 - L2| <= ||p|| <= L1 + L2.

    Parameters
    ----------
    L1, L2 : float
        Link lengths.
    theta : array_like, shape (2,), optional
        Joint angles (radians) at which to draw the arm.
    ax : matplotlib axes, optional
        Draw into this 2-D axes instead of a new figure.

    Returns
    -------
    PlotResult
        ``data`` holds ``r_min``, ``r_max`` and, with ``theta``, ``tip``.
    """
    from matplotlib.patches import Wedge

    from .workspace import planar_2r_workspace

    plt = _pyplot()
    L1, L2 = as_positive(L1, "L1"), as_positive(L2, "L2")
    r_min, r_max = (float(r) for r in planar_2r_workspace(L1, L2))
    own = ax is None
    if own:
        fig, ax = plt.subplots(figsize=(5, 5))
    else:
        fig = ax.figure
    ax.add_patch(
        Wedge(
            (0, 0),
            r_max,
            0,
            360,
            width=r_max - r_min,
            facecolor="#DDDDDD",
            edgecolor="black",
            hatch="//",
            label="reachable tip positions",
        )
    )
    ax.set_xlim(-1.15 * r_max, 1.15 * r_max)
    ax.set_ylim(-1.15 * r_max, 1.15 * r_max)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.text(
        0,
        -1.1 * r_max,
        f"radii: inner |L1 - L2| = {_fmt(r_min)}, outer L1 + L2 = {_fmt(r_max)}",
        ha="center",
        va="center",
        fontsize=9,
    )
    text = (
        f"workspace of the 2R arm with L1 = {_fmt(L1)}, L2 = {_fmt(L2)}: the annulus "
        f"{_fmt(r_min)} <= ||p|| <= {_fmt(r_max)} (hatched)"
    )
    data = {"r_min": r_min, "r_max": r_max}
    if theta is not None:
        theta = as_array(theta, "theta", (2,), batch=False)
        elbow, tip = _draw_2r(ax, theta, L1, L2)
        text += (
            f"\narm at theta = {_fmt(np.degrees(theta), 1)} deg: elbow at {_fmt(elbow)}, "
            f"tip at {_fmt(tip)}, ||tip|| = {_fmt(np.linalg.norm(tip))}"
        )
        data["tip"] = tip
    ax.set_title(r"2R arm: task space $\mathbb{R}^2$, workspace an annulus")
    if own:
        _show(fig)
    return PlotResult(fig, text, data)


def _break_jumps(path: np.ndarray) -> np.ndarray:
    """Insert NaN rows where an angle jumps by more than pi (a wrap), so lines are not drawn
    across the plot."""
    jumps = np.any(np.abs(np.diff(path, axis=0)) > np.pi, axis=1)
    out = []
    for i, row in enumerate(path):
        out.append(row)
        if i < len(jumps) and jumps[i]:
            out.append(np.full(row.shape, np.nan))
    return np.array(out).reshape(-1, path.shape[-1])


def _break_wraps(path: np.ndarray) -> np.ndarray:
    """Angles wrapped into [0, 2 pi), broken where they cross an edge."""
    return _break_jumps(np.mod(path, 2 * np.pi))


def _torus_point(theta1, theta2):
    from .topology import torus_point

    return torus_point(theta1, theta2, major_radius=2.0, minor_radius=0.8)


def plot_torus_cspace(path: Any = None, point: Any = None) -> PlotResult:
    """The C-space of a 2R arm, T^2 = S^1 x S^1: the square with glued edges and the torus.

    Parameters
    ----------
    path : array_like, shape (n, 2), optional
        A joint-space path (theta1, theta2) in radians, drawn on both views.
    point : array_like, shape (2,), optional
        One configuration, marked on both views.

    Returns
    -------
    PlotResult
    """
    plt = _pyplot()
    fig = plt.figure(figsize=(10, 4.6))
    flat = fig.add_subplot(1, 2, 1)
    torus = fig.add_subplot(1, 2, 2, projection="3d")
    two_pi = 2 * np.pi
    flat.add_patch(_pyplot().Rectangle((0, 0), two_pi, two_pi, fill=False, linewidth=1))
    # arrows mark which edges are glued: single arrows on the theta2 = 0, 2pi edges, double
    # arrows on the theta1 = 0, 2pi edges
    for y in (0, two_pi):
        flat.annotate(
            "",
            (two_pi * 0.55, y),
            (two_pi * 0.45, y),
            arrowprops={"arrowstyle": "->", "linewidth": 2},
        )
    for x in (0, two_pi):
        for y0 in (0.40, 0.52):
            flat.annotate(
                "",
                (x, two_pi * (y0 + 0.08)),
                (x, two_pi * y0),
                arrowprops={"arrowstyle": "->", "linewidth": 2},
            )
    flat.set_xlim(-0.5, two_pi + 0.5)
    flat.set_ylim(-0.5, two_pi + 0.5)
    flat.set_aspect("equal")
    flat.set_xlabel(r"$\theta_1$ (rad)")
    flat.set_ylabel(r"$\theta_2$ (rad)")
    flat.set_title("joint angles: a square, edges glued")

    u, v = np.meshgrid(np.linspace(0, two_pi, 48), np.linspace(0, two_pi, 24))
    X = _torus_point(u, v)
    torus.plot_surface(
        X[..., 0],
        X[..., 1],
        X[..., 2],
        color="#EEEEEE",
        alpha=0.25,
        edgecolor="#BBBBBB",
        linewidth=0.2,
    )
    circle1 = _torus_point(np.linspace(0, two_pi, 100), 0.0)
    circle2 = _torus_point(0.0, np.linspace(0, two_pi, 100))
    torus.plot(*circle1.T, color="black", linewidth=1, linestyle=":")
    torus.plot(*circle2.T, color="black", linewidth=1, linestyle=":")
    torus.text(*(circle1[25] * 1.1), r"$\theta_1$ circle", fontsize=9)
    torus.text(*(circle2[25] * 1.05 + [0, 0, 0.3]), r"$\theta_2$ circle", fontsize=9)
    _set_equal_3d(torus, X.reshape(-1, 3), margin=0.0)
    torus.set_title(r"the same space: the torus $T^2$")
    text = (
        "C-space of the 2R arm: theta1 and theta2 each live on a circle S^1, so the C-space is "
        "the torus T^2 = S^1 x S^1 (not the sphere S^2). On the square of joint angles the "
        "edges theta1 = 0 and theta1 = 2 pi are the same points (double arrows), and so are "
        "theta2 = 0 and theta2 = 2 pi (single arrows)."
    )
    data = {}
    if path is not None:
        path = as_array(path, "path", (2,)).reshape(-1, 2)
        broken = _break_wraps(path)
        flat.plot(broken[:, 0], broken[:, 1], color=PATH_COLOR, linestyle="-.", linewidth=2.5)
        torus.plot(
            *_torus_point(path[:, 0], path[:, 1]).T,
            color=PATH_COLOR,
            linestyle="-.",
            linewidth=3,
            zorder=10,
        )
        text += (
            f"\npath (dash-dot) from {_fmt(path[0])} to {_fmt(path[-1])} rad; "
            f"it leaves the square {int(np.isnan(broken[:, 0]).sum())} time(s) through an "
            "edge and re-enters at the glued edge"
        )
        data["path"] = path
    if point is not None:
        point = as_array(point, "point", (2,), batch=False)
        flat.plot(*np.mod(point, two_pi), marker="o", color="black", markersize=8)
        torus.scatter(*_torus_point(point[0], point[1]), color="black", s=40)
        text += f"\nconfiguration (black dot) theta = {_fmt(point)} rad"
        data["point"] = point
    _show(fig)
    return PlotResult(fig, text, data)


# --------------------------------------------------------------------------------------------
# closed chains and nonholonomic constraints


def _four_bar_branches(lengths, crank):
    """Closed configurations of the four-bar on both branches (1, -1) at the crank angles
    ``crank`` that can be assembled, and the share of those angles."""
    from .constraints import four_bar_can_close, four_bar_configuration

    ok = np.atleast_1d(four_bar_can_close(crank, lengths))
    return {b: four_bar_configuration(crank[ok], lengths, branch=b) for b in (1, -1)}, ok.mean()


def _four_bar_points(lengths, theta):
    """Joint positions (5, 2) of a four-bar at joint angles theta (4,), starting at (0, 0)."""
    phis = np.cumsum(theta)
    steps = np.array(lengths)[:, None] * np.stack([np.cos(phis), np.sin(phis)], axis=-1)
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def _four_bar_curves(branches, crank_ok):
    """The C-space curves drawn on the (theta1, phi2) square, phi2 = theta1 + theta2 the
    coupler's direction: a list of (points (k, 2), closed, label).

    A crank that turns fully gives one curve per branch from theta1 = 0 to 2 pi, closed by
    the glued edges; a crank that rocks gives one loop, branch 1 out and branch -1 back,
    joined at the two limit angles.
    """
    coupler = {b: np.unwrap(th[:, 0] + th[:, 1]) for b, th in branches.items()}
    crank = {b: th[:, 0] for b, th in branches.items()}
    if crank_ok.all():  # full turns: two curves, each closed on the glued square
        return [
            (np.column_stack([crank[b], np.mod(coupler[b], 2 * np.pi)]), False, name)
            for b, name in ((1, "branch 1"), (-1, "branch -1"))
        ]
    back = coupler[-1] + 2 * np.pi * np.round((coupler[1][-1] - coupler[-1][-1]) / (2 * np.pi))
    loop = np.vstack(
        [
            np.column_stack([crank[1], coupler[1]]),
            np.column_stack([crank[-1], back])[::-1],
        ]
    )
    return [(np.vstack([loop, loop[:1]]), True, "branches 1 and -1, joined at the limits")]


def plot_four_bar_cspace(
    lengths: Sequence[float] = (1.0, 2.0, 2.0, 2.5), n: int = 721, theta1: float = 1.0
) -> PlotResult:
    """The one-dimensional C-space of a planar four-bar linkage, and the linkage itself.

    Joint angles theta = (theta1, ..., theta4) are relative, as in
    :func:`~modernrobotics_lib.constraints.four_bar_loop`: three loop-closure equations in four
    unknowns, so one number and the branch fix a configuration. The right panel draws the
    C-space on the square of the crank angle theta1 and the coupler's direction
    phi2 = theta1 + theta2, unwrapped (no jumps at +-pi): a crank that turns fully gives two
    separate curves, each closed by the glued edges theta1 = 0 and 2 pi; a crank that only
    rocks gives a single closed loop, the two branches joined at the limit angles.

    Parameters
    ----------
    lengths : sequence of 4 floats
        L1 (crank), L2 (coupler), L3 (rocker), L4 (ground).
    n : int
        Number of crank angles sampled in [0, 2 pi].
    theta1 : float
        Crank angle at which the linkage is drawn (branch 1).

    Returns
    -------
    PlotResult
        ``data["branches"]``: {1: (k, 4), -1: (k, 4)} closed configurations at the k sampled
        crank angles that can be assembled; ``data["curves"]``: the drawn curves (points
        (m, 2) in (theta1, phi2)); ``data["theta"]``: the drawn configuration (4,), or None if
        theta1 cannot be assembled; ``data["share"]``: the fraction of crank angles that can be
        assembled.
    """
    plt = _pyplot()
    if len(lengths) != 4:
        raise ValueError(f"lengths must hold 4 link lengths; got {len(lengths)}")
    lengths = tuple(as_positive(x, f"lengths[{i}]") for i, x in enumerate(lengths))
    theta1 = as_scalar(theta1, "theta1")
    crank = np.linspace(0.0, 2 * np.pi, n)
    branches, share = _four_bar_branches(lengths, crank)
    drawn_ok = _four_bar_branches(lengths, np.array([theta1]))[0][1]
    drawn = drawn_ok[0] if len(drawn_ok) else None
    from .constraints import four_bar_can_close

    curves = _four_bar_curves(branches, np.atleast_1d(four_bar_can_close(crank, lengths)))

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.8))
    for (pts, _, name), style, color in zip(curves, ("-", "--"), (ACCENT, "#1199EE")):
        right.plot(*pts.T, color=color, linestyle=style, linewidth=2.2, label=name)
    if share == 1.0:
        for edge in (0.0, 2 * np.pi):
            right.axvline(edge, color="#999999", linestyle=":", linewidth=1.5)
        right.text(
            np.pi,
            0.15,
            r"edges $\theta_1 = 0$ and $2\pi$ glued: two closed curves",
            ha="center",
            fontsize=9,
        )
        right.set_ylim(0, 2 * np.pi)
    else:
        loop = curves[0][0]
        for edge in (loop[:, 0].min(), loop[:, 0].max()):
            right.axvline(edge, color="#999999", linestyle=":", linewidth=1.5)
        right.text(
            0.03,
            0.95,
            "the crank rocks between the dotted limit angles:\none closed curve",
            transform=right.transAxes,
            va="top",
            fontsize=9,
        )
    right.set_xlim(0, 2 * np.pi)
    right.set_xlabel(r"crank angle $\theta_1$ (rad)")
    right.set_ylabel(r"coupler direction $\phi_2 = \theta_1 + \theta_2$ (rad)")
    right.set_title(r"C-space: a curve ($\theta_3$, $\theta_4$ follow)")
    right.legend(fontsize=9, loc="upper right" if share == 1.0 else "lower right")
    left.plot([-lengths[3], 0], [0, 0], color="#999999", linewidth=8, solid_capstyle="round")
    left.text(-lengths[3] / 2, -0.35, "ground (link 4)", ha="center", fontsize=9)
    if drawn is not None:
        pts = _four_bar_points(lengths, drawn)
        left.plot(pts[:, 0], pts[:, 1], color="black", linewidth=3, marker="o")
        for i in range(4):
            left.annotate(
                f"joint {i + 1}", pts[i], textcoords="offset points", xytext=(5, 5), fontsize=9
            )
        phi2 = drawn[0] + drawn[1]
        if share == 1.0:
            phi2 = np.mod(phi2, 2 * np.pi)
        else:
            ref = curves[0][0][:, 1]
            phi2 += 2 * np.pi * np.round((np.median(ref) - phi2) / (2 * np.pi))
        right.plot(np.mod(drawn[0], 2 * np.pi), phi2, "o", color="black", markersize=7)
    left.set_aspect("equal")
    left.set_xlabel("$x$")
    left.set_ylabel("$y$")
    left.set_title(f"the four-bar at $\\theta_1 = {_fmt(theta1, 2)}$ rad")
    left.margins(0.15)
    fig.tight_layout()
    shape = (
        "the crank turns fully: two separate closed curves, one per branch"
        if share == 1.0
        else "the crank rocks between two limit angles, where the branches join into one "
        "closed curve"
    )
    text = (
        f"four-bar with L = {_fmt(lengths)} (link 4 fixed): 4 joint angles, 3 loop-closure "
        "equations, so the C-space is one-dimensional, drawn in (theta1, phi2 = theta1 + "
        f"theta2).\n{shape}.\n"
        f"{share * 100:.0f}% of crank angles theta1 in [0, 2 pi] can be assembled; each gives "
        "two configurations (branch 1 solid, branch -1 dashed)."
    )
    if drawn is not None:
        text += f"\ndrawn configuration (black dot) theta = {_fmt(drawn)} rad, branch 1"
    else:
        text += f"\ntheta1 = {_fmt(theta1)} cannot be assembled: no linkage drawn"
    _show(fig)
    return PlotResult(
        fig,
        text,
        {
            "branches": branches,
            "curves": [c[0] for c in curves],
            "theta": drawn,
            "lengths": lengths,
            "share": share,
        },
    )


def rolling_coin_path(
    r: float, rates: Any, t_end: float, q0: Any = (0, 0, 0, 0), steps: int = 200
) -> np.ndarray:
    """Configurations q(t) = (x, y, phi, theta) of a coin rolling without slipping.

    With constant heading rate phi_dot and rolling rate theta_dot, the contact point moves at
    speed r theta_dot along the heading (cos phi, sin phi): x_dot = r theta_dot cos phi,
    y_dot = r theta_dot sin phi; this integrates in closed form (a circle, or a line when
    phi_dot = 0).

    Parameters
    ----------
    r : float
        Coin radius.
    rates : array_like, shape (2,)
        (phi_dot, theta_dot), rad/s.
    t_end : float
        Duration, s.
    q0 : array_like, shape (4,)
        Start configuration.
    steps : int

    Returns
    -------
    ndarray, shape (steps, 4)
    """
    r = as_positive(r, "r")
    phi_dot, theta_dot = as_array(rates, "rates", (2,), batch=False)
    t_end = as_scalar(t_end, "t_end")
    x0, y0, phi0, th0 = as_array(q0, "q0", (4,), batch=False)
    t = np.linspace(0.0, t_end, steps)
    phi = phi0 + phi_dot * t
    if abs(phi_dot) < _STRAIGHT_BELOW_HEADING_RATE:
        x = x0 + r * theta_dot * np.cos(phi0) * t
        y = y0 + r * theta_dot * np.sin(phi0) * t
    else:
        k = r * theta_dot / phi_dot
        x = x0 + k * (np.sin(phi) - np.sin(phi0))
        y = y0 - k * (np.cos(phi) - np.cos(phi0))
    return np.stack([x, y, phi, th0 + theta_dot * t], axis=-1)


def plot_rolling_coin(
    r: float = 1.0,
    rates: Any = (0.5, 1.0),
    t_end: float = 6.0,
    q0: Any = (0, 0, 0, 0),
    snapshots: int = 4,
) -> PlotResult:
    """A coin rolling upright on a plane without slipping: its path and a few snapshots.

    Each snapshot shows the coin's rim and one spoke, whose angle is the rolling angle theta;
    the path of the contact point is drawn on the floor. The text reports the largest residual
    of the Pfaffian constraint A(q) q_dot = 0 along the motion (library
    :func:`~modernrobotics_lib.constraints.rolling_coin_pfaffian`).

    Parameters
    ----------
    r, rates, t_end, q0
        As in :func:`rolling_coin_path`.
    snapshots : int
        Number of coins drawn along the path.

    Returns
    -------
    PlotResult
        ``data`` holds ``q`` (steps, 4), ``q_dot`` (steps, 4) and ``residual``.
    """
    from .constraints import rolling_coin_pfaffian

    plt = _pyplot()
    q = rolling_coin_path(r, rates, t_end, q0)
    phi_dot, theta_dot = np.asarray(rates, dtype=float)
    q_dot = np.stack(
        [
            r * theta_dot * np.cos(q[:, 2]),
            r * theta_dot * np.sin(q[:, 2]),
            np.full(len(q), phi_dot),
            np.full(len(q), theta_dot),
        ],
        axis=-1,
    )
    A = np.array([rolling_coin_pfaffian(qi, r) for qi in q])
    residual = float(np.abs(np.einsum("nij,nj->ni", A, q_dot)).max())

    fig = plt.figure(figsize=(7.5, 7))
    ax = fig.add_subplot(projection="3d")
    ax.plot(q[:, 0], q[:, 1], 0 * q[:, 0], color=PATH_COLOR, linestyle="--", linewidth=2.5)
    mid = len(q) // 2
    ax.text(q[mid, 0], q[mid, 1], 0, "  contact path (dashed)", fontsize=10, color=PATH_COLOR)
    alpha = np.linspace(0, 2 * np.pi, 60)
    ez = np.array([0.0, 0.0, 1.0])
    pick = np.linspace(0, len(q) - 1, max(int(snapshots), 2)).round().astype(int)
    for i in pick:
        x, y, phi, theta = q[i]
        u = np.array([np.cos(phi), np.sin(phi), 0.0])
        c = np.array([x, y, r])
        rim = c + r * (np.cos(alpha)[:, None] * u + np.sin(alpha)[:, None] * ez)
        ax.plot(*rim.T, color="#1199EE", linewidth=1.5)
        spoke = np.stack([c, c + r * (-np.sin(theta) * u - np.cos(theta) * ez)])
        ax.plot(*spoke.T, color="black", linewidth=2)
        ax.quiver(x, y, 0, *(0.8 * r * u), color="#FF6666", arrow_length_ratio=0.25)
        ax.text(
            *(c + [0, 0, 1.3 * r]),
            f"$t = {i * t_end / (len(q) - 1):.1f}$ s",
            fontsize=10,
            ha="center",
        )
    pts = np.vstack([q[:, :2], q[:, :2]])
    _set_equal_3d(ax, np.column_stack([pts, np.r_[np.zeros(len(q)), np.full(len(q), 2 * r)]]))
    ax.view_init(elev=40, azim=-70)
    ax.set_title(r"rolling coin: heading arrow ($\phi$) and spoke ($\theta$)")
    text = (
        f"coin of radius r = {_fmt(r)} rolling without slipping, phi_dot = {_fmt(phi_dot)}, "
        f"theta_dot = {_fmt(theta_dot)} rad/s for {_fmt(t_end)} s\n"
        f"q = (x, y, phi, theta): start {_fmt(q[0])} -> end {_fmt(q[-1])}\n"
        f"snapshots show the rim, the spoke (rolling angle theta) and the heading arrow (phi); "
        f"the dashed line is the path of the contact point\n"
        f"largest |A(q) q_dot| along the motion: {residual:.1e} (the Pfaffian constraint holds)"
    )
    _show(fig)
    return PlotResult(fig, text, {"q": q, "q_dot": q_dot, "residual": residual})


# --------------------------------------------------------------------------------------------
# sliders


def _interactive(
    render: Callable[..., PlotResult], controls: Mapping[str, tuple], widgets: bool | None
) -> PlotResult:
    """Draw ``render(**initial)`` as a static figure; then, in a live kernel, add sliders.

    ``controls`` maps a keyword of ``render`` to (initial, min, max, step, description).
    """
    values = {name: spec[0] for name, spec in controls.items()}
    result = render(**values)
    live = _widgets_available() if widgets is None else bool(widgets) and _widgets_available()
    if not live:
        return result
    import ipywidgets as w
    from IPython.display import display

    sliders = {
        name: w.FloatSlider(
            value=v0,
            min=lo,
            max=hi,
            step=step,
            description=desc,
            continuous_update=False,
            readout_format=".2f",
            style={"description_width": "initial"},
        )
        for name, (v0, lo, hi, step, desc) in controls.items()
    }
    out = w.Output()

    def redraw(_change=None):
        with out:
            out.clear_output(wait=True)
            print(render(**{n: s.value for n, s in sliders.items()}).text)

    for s in sliders.values():
        s.observe(redraw, names="value")
    note = w.HTML(
        "Move a slider: the static figure above shows the starting values; "
        "the live figure appears below."
    )
    box = w.VBox([note, *sliders.values(), out])
    display(box)
    result.widget = box
    return result


def interactive_rotation(
    omega_hat: Any = (0, 0, 1), theta: float = np.pi / 6, widgets: bool | None = None
) -> PlotResult:
    """Rotate a frame about the axis omega_hat by theta, with a slider for theta.

    Draws :func:`plot_rotation` at the starting angle; in a live notebook a slider
    (theta in radians, -pi to pi, like every slider of the course) redraws it.

    Parameters
    ----------
    omega_hat : array_like, shape (3,)
    theta : float
        Starting angle, radians.
    widgets : bool or None
        None: sliders when a live kernel with ipywidgets runs; False: never.
    """
    w = as_unit_vector(omega_hat, "omega_hat")
    return _interactive(
        lambda theta: plot_rotation(w, theta),
        {"theta": (float(theta), -np.pi, np.pi, 0.05, r"$\theta$ (rad)")},
        widgets,
    )


def interactive_screw(
    q: Any = (3, 0, 0),
    s_hat: Any = (0, 0, 1),
    h: float = 2.0,
    theta: float = np.pi / 2,
    widgets: bool | None = None,
) -> PlotResult:
    """Move a frame along a screw axis by theta, with a slider for theta (radians, 0 to 2 pi).

    Draws :func:`plot_screw_motion` at the starting theta; see it for the parameters.
    """
    return _interactive(
        lambda theta: plot_screw_motion(q, s_hat, h, theta),
        {"theta": (float(theta), 0.0, 2 * np.pi, 0.05, r"$\theta$ (rad)")},
        widgets,
    )


def plot_2r_arm(L1: float, L2: float, theta: Any) -> PlotResult:
    """The 2R arm in its workspace annulus (left) and its configuration on the C-space square
    (right, edges glued into a torus)."""
    plt = _pyplot()
    theta = as_array(theta, "theta", (2,), batch=False)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.6))
    ws = plot_2r_workspace(L1, L2, theta, ax=left)
    two_pi = 2 * np.pi
    right.add_patch(plt.Rectangle((0, 0), two_pi, two_pi, fill=False))
    wrapped = np.mod(theta, two_pi)
    right.plot(*wrapped, marker="o", color="black", markersize=9)
    right.annotate(
        rf"$\theta = {_fmt(wrapped, 2)}$",
        wrapped,
        textcoords="offset points",
        xytext=(8, 8),
        fontsize=9,
    )
    right.set_xlim(-0.3, two_pi + 0.3)
    right.set_ylim(-0.3, two_pi + 0.3)
    right.set_aspect("equal")
    right.set_xlabel(r"$\theta_1$ (rad)")
    right.set_ylabel(r"$\theta_2$ (rad)")
    right.set_title(r"C-space: the square with glued edges, the torus $T^2$")
    text = ws.text + f"\nC-space point (theta1, theta2) = {_fmt(wrapped)} rad on T^2"
    _show(fig)
    return PlotResult(fig, text, ws.data)


def interactive_2r(
    L1: float = 1.0, L2: float = 0.6, theta: Any = (0.8, 1.2), widgets: bool | None = None
) -> PlotResult:
    """Drag the 2R arm's two joints with sliders (radians); draws :func:`plot_2r_arm`."""
    theta = as_array(theta, "theta", (2,), batch=False)
    return _interactive(
        lambda theta1, theta2: plot_2r_arm(L1, L2, [theta1, theta2]),
        {
            "theta1": (float(theta[0]), -np.pi, np.pi, 0.05, r"$\theta_1$ (rad)"),
            "theta2": (float(theta[1]), -np.pi, np.pi, 0.05, r"$\theta_2$ (rad)"),
        },
        widgets,
    )
