"""Banks of wrong and correct student implementations (see README.md)."""

from __future__ import annotations

import importlib
from dataclasses import dataclass

MODULES = ("grubler", "sphere_chart", "chart_is_singular", "four_bar_pfaffian",
           "rolling_coin_pfaffian",
           "planar_2r_reachable", "is_rotation", "skew", "spatial_angular_velocity", "rodrigues",
           "log_so3", "transform_inverse", "se3_exp", "change_wrench_frame", "adjoint", "screw_axis")


@dataclass(frozen=True)
class Entry:
    assignment: str
    function: str
    id: str
    source: str
    correct: bool
    keyword: str | None = None

    @property
    def student(self) -> str:
        """A student id for nbgrader: one per entry."""
        return f"{'right' if self.correct else 'wrong'}-{self.function}-{self.id}"


def entries() -> list[Entry]:
    out = []
    for name in MODULES:
        mod = importlib.import_module(f"{__name__}.{name}")
        for key, (keyword, source) in mod.WRONG.items():
            out.append(Entry(mod.ASSIGNMENT, mod.FUNCTION, key, source.strip() + "\n", False,
                             keyword))
        for key, source in mod.CORRECT.items():
            out.append(Entry(mod.ASSIGNMENT, mod.FUNCTION, key, source.strip() + "\n", True))
    return out


def solution_sources(nb) -> dict[str, str]:
    """grade_id -> source of the solution cells of a notebook."""
    return {c.metadata["nbgrader"]["grade_id"]: c.source for c in nb.cells
            if c.metadata.get("nbgrader", {}).get("solution")}


def submission(course, entry: Entry, dest):
    """Write, in the folder ``dest``, the student release of ``entry``'s assignment (taken from
    the ScratchCourse ``course``) with the entry in its function's solution cell and the
    instructor's solution in every other solution cell; return the notebook's path."""
    import nbformat

    name = course.notebook_name(entry.assignment)
    release = nbformat.read(course.root / "exercises" / entry.assignment / f"{name}.ipynb", 4)
    solved = solution_sources(nbformat.read(
        course.root / "solutions" / entry.assignment / f"{name}.ipynb", 4))
    target = f"{entry.function}-solution"
    if target not in solved:
        raise KeyError(f"no solution cell {target} in {entry.assignment}")
    for cell in release.cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("solution"):
            cell.source = entry.source if meta["grade_id"] == target else solved[meta["grade_id"]]
    path = dest / f"{entry.student}.ipynb"
    nbformat.write(release, path)
    return path
