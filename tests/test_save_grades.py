"""SaveAutoGradesAtOnce (course_tools/grading/save_grades.py): the scores nbgrader's SaveAutoGrades
saves, in one commit, all of them or none."""

from __future__ import annotations

import copy
from pathlib import Path

import nbformat
import pytest
from nbgrader.api import Gradebook, MissingEntry
from nbgrader.preprocessors import SaveAutoGrades, SaveCells
from sqlalchemy import event
from sqlalchemy.engine import Engine

from course_tools.common import cells as nbcells
from course_tools.common.cached_course import new_gradebook
from course_tools.grading.save_grades import SaveAutoGradesAtOnce

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT / "solutions" / "1.7-exponential-coordinates" / "exponential_coordinates.ipynb"
ASSIGNMENT, NOTEBOOK = "1.7-exponential-coordinates", "exponential_coordinates"


def _resources(db: Path, student: str | None = None) -> dict:
    info = {"notebook": NOTEBOOK, "assignment": ASSIGNMENT, "db_url": f"sqlite:///{db}"}
    return {"nbgrader": info | ({"student": student} if student else {})}


@pytest.fixture
def gradebook(tmp_path):
    """A gradebook holding the 1.7 notebook and a submission of it by two students."""
    db = tmp_path / "gradebook.db"
    new_gradebook(db)
    with Gradebook(f"sqlite:///{db}") as gb:
        gb.add_assignment(ASSIGNMENT)
    SaveCells().preprocess(nbformat.read(SOURCE, as_version=4), _resources(db))
    with Gradebook(f"sqlite:///{db}") as gb:
        for student in ("stock", "once"):
            gb.add_student(student)
            gb.add_submission(ASSIGNMENT, student)
    return db


def _graded(nb):
    """The notebook as the kernel left it: every other test cell failed."""
    nb = copy.deepcopy(nb)
    for index, cell in enumerate(c for c in nb.cells if nbcells.is_test(c)):
        if index % 2:
            cell.outputs = [nbformat.v4.new_output("error", ename="E", evalue="", traceback=[])]
    return nb


def _scores(db: Path, student: str) -> dict[str, float | None]:
    with Gradebook(f"sqlite:///{db}") as gb:
        nb = gb.find_submission_notebook(NOTEBOOK, ASSIGNMENT, student)
        return {g.name: g.auto_score for g in nb.grades}


def _commits(run) -> int:
    count = [0]

    def on_commit(conn):
        count[0] += 1

    event.listen(Engine, "commit", on_commit)
    try:
        run()
    finally:
        event.remove(Engine, "commit", on_commit)
    return count[0]


pytestmark = pytest.mark.filterwarnings("ignore::sqlalchemy.exc.SAWarning")  # nbgrader's own


def test_it_saves_what_nbgraders_own_saves_in_one_commit(gradebook):
    nb = _graded(nbformat.read(SOURCE, as_version=4))
    stock = _commits(lambda: SaveAutoGrades().preprocess(nb, _resources(gradebook, "stock")))
    once = _commits(lambda: SaveAutoGradesAtOnce().preprocess(nb, _resources(gradebook, "once")))
    assert _scores(gradebook, "once") == _scores(gradebook, "stock")
    assert set(_scores(gradebook, "once").values()) == {0.0, 1.0, 2.0}  # passed and failed
    opening = _commits(lambda: Gradebook(f"sqlite:///{gradebook}").close())
    assert once == opening + 1  # the scores: one commit
    assert stock > opening + 30  # nbgrader's: a commit per grade and per comment


def test_a_notebook_that_fails_halfway_leaves_no_score(gradebook):
    # Its fifth graded cell is not in the gradebook: nbgrader stops there, and what the first
    # four scored is not saved.
    nb = _graded(nbformat.read(SOURCE, as_version=4))
    fifth = [c for c in nb.cells if nbcells.is_graded(c)][4]
    fifth.metadata["nbgrader"]["grade_id"] = "not-in-the-gradebook"
    with pytest.raises(MissingEntry):
        SaveAutoGradesAtOnce().preprocess(nb, _resources(gradebook, "once"))
    assert set(_scores(gradebook, "once").values()) == {None}
