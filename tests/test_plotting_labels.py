"""Every scene figure the exercises draw, in the shared release and for every entry of the
per-student pools, keeps its labels apart: no two labels (nor a label and a title) overlap on
the canvas. The 1.5 camera shows the tilt's sign (x_c and z_c apart, a side view with the tilt's
arc), and the 1.1 linkage puts each label on its own part."""

import itertools

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")  # in this test module only: no display needed

import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d import proj3d

from course_tools.authoring.exercises import EXERCISES
from course_tools.authoring.exercises.s1_5_rotation_matrices import SCENES as CAMERAS
from modernrobotics_lib.plotting.scene_orientation import CAMERA_AT, plot_camera_scene


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


class Entry:
    """A stand-in for a numpy Generator whose ``integers(n)`` draws pool entry ``i``; it
    remembers ``n``, the pool's size (see ``course_tools.checking.model.pick``)."""

    def __init__(self, i: int):
        self.i, self.n = i, None

    def integers(self, n, *args, **kwargs):
        self.n = int(n)
        return self.i


def _figures():
    """(exercise, figure function) once per figure function the scene exercises declare."""
    seen = {}
    for name, exercise in EXERCISES.items():
        if exercise.figure is not None and exercise.figure not in seen.values():
            seen[name] = exercise.figure
    return sorted(seen.items())


def _pool_size(figure) -> int:
    entry = Entry(0)
    plt.close(figure(entry).figure)
    return entry.n or 1


FIGURES = _figures()
CASES = [(name, i) for name, figure in FIGURES for i in [None, *range(_pool_size(figure))]]
plt.close("all")


def label_box(t, renderer) -> np.ndarray:
    """A label's box on the canvas (x0, y0, x1, y1), where its 3-D position projects to."""
    if hasattr(t, "get_position_3d"):
        xyz = t.get_position_3d()
        x, y, _ = proj3d.proj_transform(*xyz, t.axes.get_proj())
        t.set_position((x, y))
        b = t.get_window_extent(renderer)
        t.set_position_3d(xyz)
    else:
        b = t.get_window_extent(renderer)
    return np.array([b.x0, b.y0, b.x1, b.y1])


def overlapping_labels(fig) -> list[tuple[str, str]]:
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    labels = [t for t in fig.texts if t.get_visible() and t.get_text().strip()]
    for ax in fig.axes:
        names = [ax.title, ax.xaxis.label, ax.yaxis.label]
        names += [ax.zaxis.label] if hasattr(ax, "zaxis") else []
        labels += [t for t in [*ax.texts, *names] if t.get_visible() and t.get_text().strip()]
    boxes = [label_box(t, renderer) for t in labels]
    return [
        (labels[i].get_text(), labels[j].get_text())
        for i, j in itertools.combinations(range(len(labels)), 2)
        if (np.minimum(boxes[i][2:], boxes[j][2:]) > np.maximum(boxes[i][:2], boxes[j][:2])).all()
    ]


def test_every_scene_exercise_and_pool_is_covered():
    names = {name for name, _ in FIGURES}
    assert {"linkage_dof", "camera_orientation", "car_transform"} <= names
    sizes = {name: sum(1 for n, i in CASES if n == name and i is not None) for name in names}
    assert sizes["camera_orientation"] == 8 and sizes["car_transform"] == 6
    assert sorted(sizes.values()).count(6) >= 3  # the wheel, the turn and the car


@pytest.mark.parametrize(("name", "entry"), CASES, ids=[f"{n}-{i}" for n, i in CASES])
def test_scene_labels_do_not_overlap(name, entry):
    figure = dict(FIGURES)[name]
    fig = figure(None if entry is None else Entry(entry)).figure
    assert overlapping_labels(fig) == []


def _pixel(ax, point) -> np.ndarray:
    x, y, _ = proj3d.proj_transform(*point, ax.get_proj())
    return ax.transData.transform((x, y))


@pytest.mark.parametrize("scene", CAMERAS)
def test_camera_axes_are_drawn_apart(scene):
    result = plot_camera_scene(*np.radians(scene))
    fig, R = result.figure, result.data["R_sc"]
    fig.canvas.draw()
    ax = fig.axes[0]
    origin = _pixel(ax, CAMERA_AT)
    d = [_pixel(ax, CAMERA_AT + 0.8 * R[:, i]) - origin for i in range(3)]
    full = np.linalg.norm(_pixel(ax, CAMERA_AT + [0, 0, 0.8]) - origin)  # a vertical 0.8 m
    for i, j in itertools.combinations(range(3), 2):
        cos = d[i] @ d[j] / np.linalg.norm(d[i]) / np.linalg.norm(d[j])
        assert np.degrees(np.arccos(np.clip(abs(cos), 0, 1))) > 20, (scene, i, j)
    assert min(np.linalg.norm(v) for v in d) > 0.25 * full


@pytest.mark.parametrize("scene", CAMERAS)
def test_camera_side_view_keeps_its_labels_inside(scene):
    fig = plot_camera_scene(*np.radians(scene)).figure
    fig.canvas.draw()
    side, renderer = fig.axes[1], fig.canvas.get_renderer()
    inside = side.get_window_extent(renderer)
    for t in side.texts:
        box = label_box(t, renderer)
        assert inside.x0 <= box[0] and box[2] <= inside.x1, t.get_text()
        assert inside.y0 <= box[1] and box[3] <= inside.y1, t.get_text()


@pytest.mark.parametrize("tilt", [30.0, -20.0])
def test_camera_side_view_shows_the_tilts_sign(tilt):
    fig = plot_camera_scene(np.radians(40.0), np.radians(tilt), 0.0).figure
    side = fig.axes[1]
    texts = {t.get_text(): t.get_position() for t in side.texts}
    assert f"tilt {tilt:.0f}°" in texts
    x, y = texts["$z_c$"]  # across: the optical axis at rest; up: z_s
    assert x > 0 and np.sign(y) == -np.sign(tilt)
    assert np.isclose(np.degrees(np.arctan2(-y, x)), tilt, atol=5)
    assert np.sign(texts[f"tilt {tilt:.0f}°"][1]) == -np.sign(tilt)  # between rest and z_c
    assert any("out of" in t for t in texts)  # x_c out of the page, not drawn on z_c


def _to_segment(box, p, q) -> float:
    t = np.linspace(0.0, 1.0, 200)[:, None]
    line = p + t * (q - p)
    dx = np.maximum(np.maximum(box[0] - line[:, 0], line[:, 0] - box[2]), 0)
    dy = np.maximum(np.maximum(box[1] - line[:, 1], line[:, 1] - box[3]), 0)
    return float(np.hypot(dx, dy).min())


def test_linkage_labels_sit_on_their_own_parts():
    """A link's number on its link, touching no other; a pin's name nearer its pin than any
    line not at that pin (by 4 pixels at least), and touching no line at all."""
    result = dict(FIGURES)["linkage_dof"](None)
    fig, ax = result.figure, result.figure.axes[0]
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    px = ax.transData.transform
    joints = {k: px(v) for k, v in result.data["joints"].items()}
    links = result.data["links"]
    base = ax.patches[0].get_path().vertices[:, 1].max()  # the top of the hatched ground
    pins = result.data["joints"]
    # link number -> its lines on the canvas (0: the ground's posts)
    bars = {0: [(joints[j], px((pins[j][0], base))) for j in links[0]]}
    for i, link in enumerate(links[1:], start=1):
        ring = list(link) + ([link[0]] if len(link) >= 3 else [])
        bars[i] = [(joints[a], joints[b]) for a, b in zip(ring, ring[1:])]
    for t in ax.texts:
        box, text = label_box(t, renderer), t.get_text()
        near = {i: min(_to_segment(box, p, q) for p, q in s) for i, s in bars.items()}
        if text.isdigit():  # a link's number: on its own link, touching no other
            assert near[int(text)] == 0, text
            assert min(d for i, d in near.items() if i != int(text)) > 0, text
        else:  # a pin's name: next to its pin, on no line
            name = text.split("$")[1]
            own = _to_segment(box, joints[name], joints[name])
            at_pin = {0 if name in links[0] else -1} | {
                i for i, link in enumerate(links) if name in link and i
            }
            assert min(near.values()) > 0, text
            others = [d for i, d in near.items() if i not in at_pin]
            assert min(others) > own + 4, (text, own, near)
