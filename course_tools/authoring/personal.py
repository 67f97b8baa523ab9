"""A class's student's own copy of a release: their scene, their worked examples, their data.

nbgrader makes one release of an assignment for the whole class (``release/<assignment>/``).
Where a task allows it, each student of a class gets numbers of their own, drawn from the
instructor's secret and the student's id (:func:`~course_tools.checking.model.graded_seed`): the
scene of the figure and the worked examples (the instructions cells), what the visible checks
compare against (:data:`~course_tools.checking.example_data.FILE`), and the hidden textbook cases
the judge draws from the same seed. :func:`personalise` writes that copy of a release folder;
every other cell, the stubs and the test cells nbgrader checks against its gradebook, stays the
release's own, byte for byte. The class's exchange delivers it
(:class:`course_tools.hub.exchange.PersonalRelease`, fetched by
:class:`course_tools.student.fetch.PersonalFetch`); self-study keeps the shared release.
"""

from __future__ import annotations

import functools
import json
import shutil
from collections.abc import Callable
from pathlib import Path

import nbformat

from ..checking.example_data import FILE, assignment_data
from ..checking.model import Exercise, graded_seed
from .build_exercises import instructions_cell
from .exercises import ASSIGNMENTS, EXERCISES, Assignment
from .instructions import instructions_text


def assignment_named(name: str) -> Assignment | None:
    """The declared assignment ``name``, None for one the course does not declare."""
    return next((a for a in ASSIGNMENTS if a.name == name), None)


def example_seed(secret: str, student: str, assignment: str) -> int:
    """The seed of a student's worked examples (and scene) in ``assignment``."""
    return graded_seed(secret, student, assignment, "", "example")


def personal_notebook(assignment: Assignment, released, secret: str, student: str):
    """The released notebook ``released`` (nbformat) with each task's instructions drawn for
    ``student``, from the seeds the judge draws their cases from; every other cell as
    released."""
    nb = nbformat.from_dict(json.loads(json.dumps(released)))
    fresh = {}
    for exercise in assignment.exercises:

        def seed_of(part: str, name=exercise.name) -> int:
            return graded_seed(secret, student, assignment.name, name, part)

        if shows_own_numbers(exercise, seed_of):
            fresh[f"{exercise.name}-instructions"] = instructions_cell(exercise, seed_of)
    for index, cell in enumerate(nb.cells):
        if cell.get("id") in fresh:
            nb.cells[index] = fresh[cell.id]
    return nb


@functools.cache
def shared_text(name: str) -> str:
    """The instructions text of the exercise ``name`` in the shared release, without its figure
    (the same for every student: drawn once per process)."""
    return instructions_text(EXERCISES[name], "")


def shows_own_numbers(exercise: Exercise, seed_of: Callable[[str], int]) -> bool:
    """Whether the instructions of ``exercise`` drawn from ``seed_of`` differ from the shared
    release's: their text, or the figure, which is drawn from the worked example's numbers (only
    then is it drawn again: a figure costs most of a copy)."""
    if instructions_text(exercise, "", seed_of) != shared_text(exercise.name):
        return True
    if exercise.figure is None:
        return False
    return repr(exercise.cases_of("example", seed_of("example"))) != repr(
        exercise.cases_of("example")
    )


def personalise(release: Path, dest: Path, secret: str, student: str) -> bool:
    """Write ``student``'s copy of the release folder ``release`` (named by its assignment) to
    ``dest``; False, writing nothing, for an assignment the course does not declare."""
    assignment = assignment_named(release.name)
    if assignment is None:
        return False
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(release, dest)
    notebook = dest / f"{assignment.notebook}.ipynb"
    if notebook.exists():
        released = nbformat.read(notebook, as_version=4)
        nbformat.write(personal_notebook(assignment, released, secret, student), notebook)
    seed = example_seed(secret, student, assignment.name)
    data = assignment_data(list(assignment.exercises), seed)
    (dest / FILE).write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    return True
