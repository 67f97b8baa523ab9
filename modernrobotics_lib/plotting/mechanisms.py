"""Planar bodies and the mechanisms of section 1.1."""

from __future__ import annotations

import numpy as np

from .._validation import as_scalar
from ._base import ACCENT, PlotResult, fmt, pyplot, show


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
    plt = pyplot()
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
        f"planar rigid body: A = {fmt(A)} (2 numbers), B = {fmt(B)} at angle "
        f"phi = {fmt(phi)} rad from A (1 number), C = {fmt(C)} fixed by |AC| and |BC| "
        "(0 numbers): 3 dof, q = (x_A, y_A, phi)"
    )
    show(fig)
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
            pyplot().Rectangle(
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
    from ..dof import grubler_from_joints

    plt = pyplot()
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
    show(fig)
    data = {
        "counts": {k: (*v, grubler_from_joints(*v)) for k, v in counts.items()},
        "schematics": _MECHANISMS,
    }
    return PlotResult(fig, text, data)


def _box_to_segment(box: np.ndarray, p: np.ndarray, q: np.ndarray) -> float:
    """The distance (pixels) from the box (x0, y0, x1, y1) to the segment pq; 0 if they meet."""
    t = np.linspace(0.0, 1.0, 60)[:, None]
    line = p + t * (q - p)
    dx = np.maximum(np.maximum(box[0] - line[:, 0], line[:, 0] - box[2]), 0)
    dy = np.maximum(np.maximum(box[1] - line[:, 1], line[:, 1] - box[3]), 0)
    return float(np.hypot(dx, dy).min())


def _label_pins(fig, ax, pts: dict, meeting: dict, segments: list) -> None:
    """Each pin's name beside it, on the side where it keeps farthest from the lines of the
    links that do not carry it and from the names already placed, touching none of its own
    links' lines (``segments``: (start, end, the pins of its link)); 16 directions tried, the
    outward one first."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    to_pixels = ax.transData.transform
    lines = [(to_pixels(p), to_pixels(q), at) for p, q, at in segments]
    center = np.mean(list(pts.values()), axis=0)
    placed: list[np.ndarray] = []
    for name, xy in pts.items():
        label = f"${name}$" + (f" ({meeting[name]} links)" if meeting[name] > 2 else "")
        out = np.arctan2(*(xy - center)[::-1])
        best = None
        for k in range(16):
            angle = out + 2 * np.pi * k / 16
            away = np.array([np.cos(angle), np.sin(angle)])
            text = ax.annotate(
                label,
                tuple(xy),
                xytext=tuple(10 * away),
                textcoords="offset points",
                fontsize=10,
                ha="left" if away[0] > 0.3 else "right" if away[0] < -0.3 else "center",
                va="bottom" if away[1] > 0.3 else "top" if away[1] < -0.3 else "center",
            )
            b = text.get_window_extent(renderer)
            box = np.array([b.x0, b.y0, b.x1, b.y1])
            own = min(_box_to_segment(box, p, q) for p, q, at in lines if name in at)
            clear = min(
                [3 * own] + [_box_to_segment(box, p, q) for p, q, at in lines if name not in at]
            )
            for other in placed:
                gap = np.maximum(np.maximum(other[:2] - box[2:], box[:2] - other[2:]), 0)
                clear = min(clear, float(np.hypot(*gap)))
            if best is None or clear > best[0] + 0.5:
                if best is not None:
                    best[1].remove()
                best = (clear, text, box)
            else:
                text.remove()
        placed.append(best[2])


def plot_linkage(
    joints: dict, links: list, title: str = "a planar linkage of revolute joints"
) -> PlotResult:
    """A planar linkage drawn from its joints and links, for counting it by Grübler's formula.

    Every joint is a revolute joint (a pin); a link is the list of the pins it carries, the
    first link the ground (hatched). A pin that several links share is drawn once and labelled
    with how many links meet there (a pin through k links joins them pairwise, as k - 1 joints).

    Parameters
    ----------
    joints : dict
        Pin name -> (x, y).
    links : list of tuples of str
        The pins of each link; ``links[0]`` is the ground.
    title : str
        The figure's title.

    Returns
    -------
    PlotResult
        ``data["links"]``, ``data["joints"]`` as given; ``data["meeting"]``: pin name -> the
        number of links that carry it.
    """
    plt = pyplot()
    pts = {k: np.asarray(v, dtype=float) for k, v in joints.items()}
    for link in links:
        for name in link:
            if name not in pts:
                raise ValueError(f"link {link} names the pin {name!r}, which has no position")
    meeting = {name: sum(name in link for link in links) for name in pts}
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ground = np.array([pts[j] for j in links[0]])
    lo, hi = ground[:, 0].min() - 0.5, ground[:, 0].max() + 0.5
    base = ground[:, 1].min() - 0.4
    ax.fill(
        [lo, hi, hi, lo],
        [base - 0.25, base - 0.25, base, base],
        facecolor="white",
        edgecolor=ACCENT,
        hatch="///",
        linewidth=1,
    )
    for x, y in ground:
        ax.plot([x, x], [y, base], color=ACCENT, linewidth=2)
    for i, link in enumerate(links[1:], start=1):
        xy = np.array([pts[j] for j in link])
        if len(link) >= 3:
            ax.fill(*xy.T, facecolor="#BBDDF5", edgecolor="black", linewidth=2)
        else:
            ax.plot(*xy.T, color="black", linewidth=3)
        middle = xy.mean(axis=0)
        ax.text(
            *middle,
            f"{i}",
            fontsize=9,
            ha="center",
            va="center",
            color="#1199EE",
            bbox={"facecolor": "white", "edgecolor": "#1199EE", "boxstyle": "circle"},
        )
    for x, y in pts.values():
        ax.plot(
            x,
            y,
            marker="o",
            markersize=9,
            markerfacecolor="white",
            markeredgecolor="black",
            markeredgewidth=1.5,
            zorder=4,
        )
    ax.set_title(
        title + "\nground hatched, links numbered, every pin a revolute joint", fontsize=10
    )
    ax.set_aspect("equal")
    ax.axis("off")
    ax.margins(0.12)
    segments = [(pts[j], np.array([pts[j][0], base]), {j}) for j in links[0]]
    for link in links[1:]:
        ring = list(link) + ([link[0]] if len(link) >= 3 else [])
        segments += [(pts[a], pts[b], set(link)) for a, b in zip(ring, ring[1:])]
    _label_pins(fig, ax, pts, meeting, segments)
    words = [f"the ground carries the pins {', '.join(links[0])}"]
    words += [f"link {i} carries {', '.join(link)}" for i, link in enumerate(links[1:], start=1)]
    shared = [f"{k} links meet at {name}" for name, k in meeting.items() if k > 2]
    text = f"{title}: " + "; ".join(words) + (" (" + ", ".join(shared) + ")" if shared else "")
    show(fig)
    return PlotResult(fig, text, {"links": links, "joints": joints, "meeting": meeting})
