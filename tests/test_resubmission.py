"""The latest submission counts: ``python -m course_tools.grading.grade`` grades a resubmission
again without ``--force``, and flags the manual scores made on the earlier one.

A scratch course of assignment 1.7 is released to an nbgrader exchange of its own; everything
then goes through nbgrader's real command line (``submit --student``, ``collect --update``,
``export``) and the course's grader:

1. alice submits the blank release, bob the solution; both are collected and graded;
2. the instructor types a manual score into one grade cell of each, through nbgrader's
   ``Gradebook`` as formgrader's grade handler does; grading again finds nothing to grade;
3. alice submits the solution; ``collect --update`` picks it up; grading again, without
   ``--force``, grades alice alone: ``export`` has her new points, with her manual score kept,
   and the summary and the class report name it as made on an earlier submission (nbgrader left
   it "needs manual grade"); bob's score, made on the submission still graded, is not named;
4. the instructor resolves alice's score (formgrader's Resolve); it is named no more, and
   nothing is graded again;
5. alice submits once more; her grading is killed halfway (the test hook of
   ``course_tools.grading.grade``, after nbgrader has recorded the new submission) and resumed:
   she is graded again, and her resolved score is named again, made on her second submission.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
from datetime import datetime
from pathlib import Path

import pytest

from course_tools.common.scratch import GradingError, ScratchCourse
from course_tools.grading import manual_scores
from course_tools.grading.grade import KILL_AFTER
from course_tools.grading.report import write_report

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"
COURSE_ID = "robot-motion"


class Class:
    """The scratch course, its exchange and its students' folders."""

    def __init__(self, tmp: Path):
        self.course = ScratchCourse(ROOT, tmp / "course")
        self.course.generate(ASSIGNMENT)
        self.tmp = tmp
        self.exchange = [
            f"--Exchange.root={tmp / 'exchange'}",
            f"--CourseDirectory.course_id={COURSE_ID}",
        ]
        self.course.nbgrader("release_assignment", ASSIGNMENT, *self.exchange)
        self.name = self.course.notebook_name(ASSIGNMENT)

    def db(self) -> str:
        return f"sqlite:///{self.course.root / 'gradebook.db'}"

    def submit(self, student: str, notebook: Path) -> None:
        """nbgrader submit, from the student's own folder, of ``notebook``."""
        work = self.tmp / "students" / student / ASSIGNMENT
        work.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(notebook, work / f"{self.name}.ipynb")
        argv, env = self.course.nbgrader_command(
            "submit", ASSIGNMENT, f"--student={student}", *self.exchange
        )
        proc = subprocess.run(argv, cwd=work.parent, env=env, capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr

    def collect(self) -> None:
        self.course.nbgrader("collect", ASSIGNMENT, "--update", *self.exchange)

    def grade(self, kill_after: int | None = None) -> subprocess.CompletedProcess:
        argv = [sys.executable, "-m", "course_tools.grading.grade", ASSIGNMENT, "--jobs", "2"]
        argv += ["--course", str(self.course.root)]
        env = {k: v for k, v in os.environ.items() if k != KILL_AFTER}
        if kill_after is not None:
            env[KILL_AFTER] = str(kill_after)
        return subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)

    def export(self) -> dict[str, float]:
        self.course.nbgrader("export")
        with open(self.course.root / "grades.csv", newline="") as f:
            return {r["student_id"]: float(r["score"]) for r in csv.DictReader(f)}

    def formgrader_save(self, student: str, grade_id: str, manual_score: float | None) -> None:
        """What formgrader's GradeHandler.put does when a score is typed or resolved."""
        from nbgrader.api import Gradebook

        with Gradebook(self.db()) as gb:
            grade = gb.find_grade(grade_id, self.name, ASSIGNMENT, student)
            grade.manual_score, grade.extra_credit = manual_score, None
            grade.needs_manual_grade = grade.manual_score is None and grade.auto_score is None
            gb.db.commit()

    def grade_row(self, student: str, grade_id: str) -> tuple[float | None, float, bool]:
        from nbgrader.api import Gradebook

        with Gradebook(self.db()) as gb:
            g = gb.find_grade(grade_id, self.name, ASSIGNMENT, student)
            return g.manual_score, g.auto_score, g.needs_manual_grade

    def graded_mtime(self, student: str) -> int:
        path = self.course.root / "autograded" / student / ASSIGNMENT / f"{self.name}.ipynb"
        return path.stat().st_mtime_ns

    def submitted_at(self, student: str) -> str:
        path = self.course.root / "submitted" / student / ASSIGNMENT / "timestamp.txt"
        return path.read_text().strip()


def graded_in(proc: subprocess.CompletedProcess) -> list[str]:
    return sorted(
        line.split("] ", 1)[1].split(":", 1)[0]
        for line in proc.stderr.splitlines()
        if line.startswith("[") and ": graded, " in line
    )


@pytest.fixture(scope="module")
def story(tmp_path_factory):
    c = Class(tmp_path_factory.mktemp("resubmission"))
    solution = c.course.root / "solutions" / ASSIGNMENT / f"{c.name}.ipynb"
    release = c.course.root / "exercises" / ASSIGNMENT / f"{c.name}.ipynb"
    c.submit("alice", release)
    c.submit("bob", solution)
    c.collect()
    s = {"class": c, "first": c.grade(), "first_points": c.export()}
    s["cell"] = cell = c.course.result(ASSIGNMENT, "alice").cells[0]
    c.formgrader_save("alice", cell.grade_id, cell.max_score / 2)
    c.formgrader_save("bob", cell.grade_id, 0.0)
    s["unchanged"] = c.grade()
    s["alice_first"] = c.submitted_at("alice")
    bob_graded = c.graded_mtime("bob")
    c.submit("alice", solution)
    c.collect()
    s["alice_second"] = c.submitted_at("alice")
    s["resubmitted"] = c.grade()
    s["bob_untouched"] = c.graded_mtime("bob") == bob_graded
    s["points"] = c.export()
    s["row"] = c.grade_row("alice", cell.grade_id)
    s["page"] = write_report(c.course.root, ASSIGNMENT).read_text()
    record = c.course.root / manual_scores.FILE
    s["record"] = json.loads(record.read_text()) if record.is_file() else {}
    c.formgrader_save("alice", cell.grade_id, cell.max_score / 2)  # Resolve: the same score
    s["resolved"] = c.grade()
    c.submit("alice", solution)
    c.collect()
    s["killed"] = c.grade(kill_after=0)
    s["third"] = c.grade()
    return s


def test_first_grading_grades_both(story):
    first = story["first"]
    assert first.returncode == 0, first.stderr
    assert graded_in(first) == ["alice", "bob"], first.stderr
    assert story["first_points"]["alice"] == 0.0
    assert story["first_points"]["bob"] > 0.0


def test_an_unchanged_class_is_not_graded_again(story):
    unchanged = story["unchanged"]
    assert unchanged.returncode == 0, unchanged.stderr
    assert "2 already graded, 0 to grade" in unchanged.stderr
    assert "earlier submission" not in unchanged.stderr  # both scores made on what is graded


def test_a_resubmission_is_graded_again_without_force(story):
    proc = story["resubmitted"]
    assert story["alice_second"] > story["alice_first"]  # collect --update took the new one
    assert proc.returncode == 0, proc.stderr
    assert "1 already graded, 1 to grade (1 resubmitted since graded)" in proc.stderr
    assert graded_in(proc) == ["alice"], proc.stderr
    assert "1 graded again because they resubmitted: alice" in proc.stderr
    assert story["bob_untouched"], "bob's submission did not change but was graded again"


def test_export_has_the_new_points_with_the_manual_score_kept(story):
    full, half = story["first_points"]["bob"], story["cell"].max_score / 2
    # alice's solution has every point but the one cell, where her manual half stands; bob's
    # manual 0 stands on his.
    assert story["points"] == {"alice": full - half, "bob": full - 2 * half}


def test_the_earlier_manual_score_is_flagged_not_confirmed(story):
    proc, cell = story["resubmitted"], story["cell"]
    manual, auto, needs_review = story["row"]
    assert (manual, auto) == (cell.max_score / 2, cell.max_score)
    assert needs_review  # formgrader shows it to review, with its Resolve button
    assert "1 manual score(s) made on an earlier submission" in proc.stderr
    lines = proc.stderr.splitlines()
    flagged = [line.strip() for line in lines if "made on the submission" in line]
    made_on = story["alice_first"].rsplit(".", 1)[0]
    assert flagged == [
        f"alice {cell.grade_id}: manual score {cell.max_score / 2:g}, made on the submission of "
        f"{made_on} UTC, now graded: {story['alice_second'].rsplit('.', 1)[0]} UTC"
    ]
    record = story["record"]["assignments"][ASSIGNMENT]
    assert record["alice"][cell.grade_id]["submission"].replace("T", " ").startswith(made_on)
    assert set(record) == {"alice"}  # only who is graded again is written down


def test_the_report_lists_it(story):
    page, cell = story["page"], story["cell"]
    section = page[page.index('<h2 id="earlier-manual">') :]
    assert "<td>alice</td>" in section and f"<td>{cell.grade_id}</td>" in section
    assert "bob" not in section


def test_resolving_it_in_formgrader_ends_the_flag(story):
    resolved = story["resolved"]
    assert resolved.returncode == 0, resolved.stderr
    assert "0 to grade" in resolved.stderr
    assert "earlier submission" not in resolved.stderr


def test_a_resolved_score_is_flagged_again_after_the_next_resubmission(story):
    killed, third = story["killed"], story["third"]
    assert killed.returncode == 1 and "alice: FAILED: its worker died" in killed.stderr
    assert third.returncode == 0, third.stderr
    assert graded_in(third) == ["alice"], third.stderr
    flagged = [line for line in third.stderr.splitlines() if "made on the submission" in line]
    assert len(flagged) == 1
    assert f"made on the submission of {story['alice_second'].rsplit('.', 1)[0]} UTC" in flagged[0]


def test_a_broken_record_is_named(tmp_path):
    (tmp_path / manual_scores.FILE).write_text('{"version": 7}')
    with pytest.raises(GradingError, match="manual-scores.json: expected version 1.*got 7"):
        manual_scores.load(tmp_path)
    (tmp_path / manual_scores.FILE).write_text("{")
    with pytest.raises(GradingError, match="manual-scores.json: expected the manual scores"):
        manual_scores.load(tmp_path)
    assert manual_scores.load(tmp_path / "none") == {"version": 1, "assignments": {}}
    assert manual_scores.when(datetime(2026, 12, 22, 10, 47, 5, 5)) == "2026-12-22 10:47:05 UTC"
