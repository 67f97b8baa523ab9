"""One odd submission costs only that submission (issue 25, item 4), off the hub.

- nbgrader metadata nbgrader refuses (a schema version it does not know, a value of the wrong
  type, metadata of the student's own): :class:`~course_tools.grading.autograde.RepairCells`
  repairs it before nbgrader's check, which would refuse the notebook, and at a schema version
  stop the grading of the whole class there. A class of three whose middle student has
  ``schema_version: 4`` in a Markdown cell is graded whole, by ``nbgrader autograde`` and by
  ``python -m course_tools.grading.grade`` alike, and the repair is in the integrity report.
- An inbound entry of the exchange whose name or ``timestamp.txt`` holds no time makes
  nbgrader's collect fail for everyone: the course's collect skips it and says so.

(The same on the hub, as hub students: tests/test_hub.py.)
"""

from __future__ import annotations

import copy
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from test_metadata_check import BROKEN, NOTEBOOKS
from traitlets.config import Config

from course_tools.common import cells as nbcells
from course_tools.common.scratch import ScratchCourse
from course_tools.grading.autograde import RepairCells
from course_tools.grading.metadata_check import MetadataValidator

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.4-workspace"
COURSE_ID = "robot-motion"
CLASS = ["a-first", "b-odd", "c-last"]


# -- the repair itself -----------------------------------------------------------------------


def _repaired(nb, path: Path = NOTEBOOKS[0]):
    """``nb`` (a submission of the source notebook ``path``) after RepairCells, and its notes."""
    config = Config()
    config.CourseDirectory.root = str(ROOT)
    config.CourseDirectory.source_directory = "solutions"
    resources = {"nbgrader": {"assignment": path.parent.name, "notebook": path.stem}}
    nb, _ = RepairCells(config=config).preprocess(nb, resources)
    return nb, nb.metadata.get("course_tools", {}).get("repairs", [])


def _markdown(nb):
    return next(c for c in nb.cells if c.cell_type == "markdown" and not nbcells.nbgrader_meta(c))


def _schema_4_in_markdown(nb):
    _markdown(nb).metadata["nbgrader"] = {"schema_version": 4}


def _not_a_dict(nb):
    _markdown(nb).metadata["nbgrader"] = "yes"


def _own_locked_cell_twice(nb):
    """Two cells of the student's own, locked, with one grade id of no cell of the release:
    nbgrader's DeduplicateIds empties the first one's metadata, and its check then says "old
    version of the metadata format", which stops the class too."""
    meta = {"grade": False, "solution": False, "locked": True, "grade_id": "mine",
            "schema_version": 3}  # fmt: skip
    for cell in [c for c in nb.cells if c.cell_type == "markdown"][:2]:
        cell.metadata["nbgrader"] = dict(meta)


ODD = {
    **{k: v for k, v in BROKEN.items() if k != "duplicate grade id"},  # RepairCells' own case
    "schema 4 in a Markdown cell": _schema_4_in_markdown,
    "metadata that is no dict": _not_a_dict,
    "a locked cell of the student's own, twice": _own_locked_cell_twice,
}


@pytest.mark.parametrize("change", ODD.values(), ids=ODD.keys())
def test_refused_metadata_is_repaired_with_a_note(change):
    nb = nbformat.read(NOTEBOOKS[0], as_version=4)
    change(nb)
    nb, notes = _repaired(nb)
    MetadataValidator().validate_nb(nb)  # nbgrader's check passes now
    assert any("nbgrader metadata" in n for n in notes), notes
    source = nbformat.read(NOTEBOOKS[0], as_version=4)
    graded = [nbcells.nbgrader_meta(c) for c in source.cells if nbcells.grade_id(c)]
    assert [nbcells.nbgrader_meta(c) for c in nb.cells if nbcells.grade_id(c)] == graded


def test_an_honest_notebook_is_not_touched():
    path = ROOT / "exercises" / ASSIGNMENT / "workspace.ipynb"
    nb = nbformat.read(path, as_version=4)
    before = copy.deepcopy(nb)
    after, notes = _repaired(nb, ROOT / "solutions" / ASSIGNMENT / path.name)
    assert notes == [] and after == before


# -- a class of three, graded by both commands ----------------------------------------------


@pytest.fixture(scope="module")
def odd_class(tmp_path_factory):
    course = ScratchCourse(ROOT, tmp_path_factory.mktemp("odd-class"))
    course.generate(ASSIGNMENT)
    name = course.notebook_name(ASSIGNMENT)
    solved = course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb"
    for student in CLASS:
        course.submit(student, ASSIGNMENT, solved)
    odd = course.root / "submitted" / "b-odd" / ASSIGNMENT / f"{name}.ipynb"
    nb = nbformat.read(odd, as_version=4)
    _schema_4_in_markdown(nb)
    nbformat.write(nb, odd)
    plain = course.nbgrader("autograde", ASSIGNMENT, "--force", check=False)
    plain_points = {s: _points(course, s) for s in CLASS}
    plain_reports = {s: _report(course, s) for s in CLASS}
    argv = [sys.executable, "-m", "course_tools.grading.grade", ASSIGNMENT, "--jobs", "2"]
    argv += ["--force", "--course", str(course.root)]
    graded = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, timeout=600)
    return {
        "course": course,
        "plain": plain,
        "plain_points": plain_points,
        "plain_reports": plain_reports,
        "grade": graded,
        "full": float(sum(c.max_score for c in course.result(ASSIGNMENT, "a-first").cells)),
    }


def _points(course: ScratchCourse, student: str) -> float | None:
    try:
        return course.result(ASSIGNMENT, student).score
    except Exception:  # no submission in the gradebook, or no autograded notebook
        return None


def _report(course: ScratchCourse, student: str) -> dict | None:
    path = course.root / "integrity" / ASSIGNMENT / f"{student}.json"
    return json.loads(path.read_text()) if path.is_file() else None


REPAIR = "Schema version is too new: 4"


@pytest.mark.slow
def test_nbgrader_autograde_grades_the_whole_class_and_reports_the_odd_one(odd_class):
    plain = odd_class["plain"]
    assert plain.returncode == 0, plain.stderr[-3000:]
    assert odd_class["plain_points"] == dict.fromkeys(CLASS, odd_class["full"])
    assert "use an newer version" not in plain.stderr
    assert REPAIR in plain.stderr
    repairs = odd_class["plain_reports"]["b-odd"]["repairs"]
    assert any(REPAIR in r for r in repairs), repairs
    assert [odd_class["plain_reports"][s]["repairs"] for s in ("a-first", "c-last")] == [[], []]


@pytest.mark.slow
def test_the_class_grader_grades_the_whole_class_and_reports_the_odd_one(odd_class):
    graded = odd_class["grade"]
    assert graded.returncode == 0, graded.stderr[-3000:]
    done = re.findall(r"^\[\d+/\d+\] (\S+): graded, ([\d.]+)/", graded.stderr, re.M)
    assert sorted(done) == [(s, f"{odd_class['full']:g}") for s in CLASS], graded.stderr
    repairs = _report(odd_class["course"], "b-odd")["repairs"]
    assert any(REPAIR in r for r in repairs), repairs
    listed = subprocess.run(
        [sys.executable, "-m", "course_tools.grading.integrity"]
        + ["--course", str(odd_class["course"].root)],
        capture_output=True,
        text=True,
    )
    assert f"| {ASSIGNMENT} | b-odd | notebook | repaired |" in listed.stdout, listed.stdout


# -- an inbound entry that holds no time ------------------------------------------------------


def test_an_inbound_entry_without_a_time_is_skipped_and_named(tmp_path):
    """bob's entry whose name holds no time, and carol's whose timestamp.txt holds none (it
    would be copied, and break the next collect --update): both skipped with a warning each;
    alice's submission is collected, twice."""
    course = ScratchCourse(ROOT, tmp_path / "course")
    course.generate(ASSIGNMENT)
    exchange = [
        f"--Exchange.root={tmp_path / 'exchange'}",
        f"--CourseDirectory.course_id={COURSE_ID}",
    ]
    course.nbgrader("release_assignment", ASSIGNMENT, *exchange)
    work = tmp_path / "alice"
    (work / ASSIGNMENT).mkdir(parents=True)
    name = f"{course.notebook_name(ASSIGNMENT)}.ipynb"
    (work / ASSIGNMENT / name).write_bytes(
        (course.root / "exercises" / ASSIGNMENT / name).read_bytes()
    )
    argv, env = course.nbgrader_command("submit", ASSIGNMENT, "--student=alice", *exchange)
    submitted = subprocess.run(argv, cwd=work, env=env, capture_output=True, text=True)
    assert submitted.returncode == 0, submitted.stderr
    inbound = tmp_path / "exchange" / COURSE_ID / "inbound"
    (inbound / f"bob+{ASSIGNMENT}+not-a-time").mkdir()
    carol = inbound / f"carol+{ASSIGNMENT}+2026-01-01 00:00:00.000000 UTC+abc"
    carol.mkdir()
    (carol / "timestamp.txt").write_text("whenever\n")
    (carol / name).write_text("{}")
    for _ in range(2):
        collected = course.nbgrader("collect", "--update", ASSIGNMENT, *exchange, check=False)
        log = collected.stderr
        assert collected.returncode == 0, log[-3000:]
        skipped = [line for line in log.splitlines() if "Skipped the inbound entry" in line]
        assert len(skipped) == 2, log
        assert f"'bob+{ASSIGNMENT}+not-a-time' (its name's time 'not-a-time' is no time)" in log
        assert f"'{carol.name}' (its timestamp.txt holds no time)" in log
    assert sorted(os.listdir(course.root / "submitted")) == ["alice"]
    assert (inbound / f"bob+{ASSIGNMENT}+not-a-time").is_dir() and carol.is_dir()
