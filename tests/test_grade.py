"""Grading a class with ``python -m course_tools.grading.grade``: workers, the shared gradebook,
   resume.

One scratch course of assignment 1.7 with six submissions (solved, the blank release, wrong and
right bank entries) is graded by the real command line with ``--jobs 2`` in three runs:

1. with the test hook ``ROBOT_MOTION_GRADE_KILL_AFTER=1``: each of the two workers grades one
   student, then SIGKILLs itself in the middle of its second (nbgrader has made the submission
   and its grade rows, nothing scored): exit 1, the two half-done students listed as failed;
2. without the hook and without ``--force``: exactly the four others are graded (the two done
   in run 1 are not touched), exit 0;
3. again: nothing left to grade.

Then ``nbgrader export`` (nbgrader's own command line) must give every student the right
points: full for solved and right entries, zero for the release, and for a wrong entry full
minus what its function's graded cells lose when the checks run in place.
"""

from __future__ import annotations

import csv
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from course_tools.authoring.bankcheck import grade as check_in_place
from course_tools.authoring.banks import entries, submission
from course_tools.common.scratch import ScratchCourse
from course_tools.grading.grade import KILL_AFTER, parse_shard, shard_of

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"
BANK = {e.student: e for e in entries(ROOT / "tests" / "banks") if e.assignment == ASSIGNMENT}
WRONG = ["wrong-rodrigues-small-angle-shortcut"]
WRONG += [next(s for s, e in BANK.items() if not e.correct and e.function != "rodrigues")]
RIGHT = [next(s for s, e in BANK.items() if e.correct)]
STUDENTS = ["solved-a", "solved-b", "blank", *WRONG, *RIGHT]


def run(course: ScratchCourse, env_extra: dict | None = None) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env.pop(KILL_AFTER, None)
    env.update(env_extra or {})
    argv = [sys.executable, "-m", "course_tools.grading.grade", ASSIGNMENT, "--jobs", "2"]
    argv += ["--course", str(course.root)]
    return subprocess.run(
        argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300, check=False
    )


def graded_in(proc: subprocess.CompletedProcess) -> list[str]:
    return re.findall(r"^\[\d+/\d+\] (\S+): graded", proc.stderr, re.M)


def submitted_in_gradebook(course: ScratchCourse, students: list[str]) -> list[str]:
    """Those of ``students`` of whom the gradebook has a submission of the assignment."""
    from nbgrader.api import Gradebook, MissingEntry

    found = []
    with Gradebook(f"sqlite:///{course.root / 'gradebook.db'}") as gb:
        for student in students:
            try:
                gb.find_submission(ASSIGNMENT, student)
            except MissingEntry:
                continue
            found.append(student)
    return found


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("grade-class")
    course = ScratchCourse(ROOT, tmp / "course")
    course.generate(ASSIGNMENT)
    name = course.notebook_name(ASSIGNMENT)
    course.submit("solved-a", ASSIGNMENT, course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb")
    course.submit("solved-b", ASSIGNMENT, course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb")
    course.submit("blank", ASSIGNMENT, course.root / "exercises" / ASSIGNMENT / f"{name}.ipynb")
    for student in WRONG + RIGHT:
        course.submit(student, ASSIGNMENT, submission(course, BANK[student], tmp))
    graded = course.root / "autograded"
    killed = run(course, {KILL_AFTER: "1"})
    first = graded_in(killed)
    half_done = submitted_in_gradebook(course, [s for s in STUDENTS if s not in first])
    stamps = {s: (graded / s / ASSIGNMENT / f"{name}.ipynb").stat().st_mtime_ns for s in first}
    resumed = run(course)
    again = run(course)
    after = {s: (graded / s / ASSIGNMENT / f"{name}.ipynb").stat().st_mtime_ns for s in first}
    course.nbgrader("export")
    with open(course.root / "grades.csv", newline="") as f:
        rows = {r["student_id"]: r for r in csv.DictReader(f) if r["assignment"] == ASSIGNMENT}
    return {
        "course": course,
        "killed": killed,
        "first": first,
        "half_done": half_done,
        "resumed": resumed,
        "again": again,
        "untouched": stamps == after,
        "rows": rows,
    }


def test_killed_workers_lose_only_their_current_student(runs):
    killed = runs["killed"]
    assert killed.returncode == 1, killed.stderr
    assert len(runs["first"]) == 2, killed.stderr  # one per worker before it died
    assert len(re.findall(r"^\[.*FAILED: its worker died", killed.stderr, re.M)) == 2
    # The kill left the two students it interrupted half-graded: a submission in the gradebook
    # without scores (the next run must grade them, and only them and the untouched two).
    assert len(runs["half_done"]) == 2, killed.stderr


def test_rerun_grades_what_is_missing_once(runs):
    resumed = runs["resumed"]
    assert resumed.returncode == 0, resumed.stderr
    again = graded_in(resumed)
    assert sorted(again) == sorted(set(STUDENTS) - set(runs["first"])), resumed.stderr
    assert len(again) == len(set(again))
    assert runs["untouched"], "a student graded in the first run was graded again"
    assert runs["again"].returncode == 0, runs["again"].stderr
    assert "0 to grade" in runs["again"].stderr, runs["again"].stderr


def test_export_has_each_students_points(runs):
    rows = runs["rows"]
    assert set(rows) == set(STUDENTS)
    full = float(rows["solved-a"]["max_score"])
    assert full > 0
    expected = {"solved-a": full, "solved-b": full, "blank": 0.0}
    course = runs["course"]
    for student in WRONG + RIGHT:
        entry = BANK[student]
        cells = course.result(ASSIGNMENT, student).cells
        mine = sum(c.max_score for c in cells if c.grade_id.startswith(f"{entry.function}-"))
        expected[student] = full - mine + sum(check_in_place(entry).points.values())
    got = {s: float(r["score"]) for s, r in rows.items()}
    assert got == expected
    for student in WRONG:
        assert got[student] < full
    for student in RIGHT:
        assert got[student] == full


def test_the_progress_lines_say_each_students_points(runs):
    said = {}
    for proc in (runs["killed"], runs["resumed"]):
        line = r"^\[\d+/\d+\] (\S+): graded, ([\d.]+)/([\d.]+) points"
        said |= {s: (float(a), float(b)) for s, a, b in re.findall(line, proc.stderr, re.M)}
    rows = runs["rows"]
    assert said == {s: (float(r["score"]), float(r["max_score"])) for s, r in rows.items()}


def test_shards_split_the_class_between_them():
    students = [f"s{i:02d}" for i in range(10)][::-1]
    shards = [shard_of(students, (k, 3)) for k in range(3)]
    assert sorted(sum(shards, [])) == sorted(students)  # each student in exactly one shard
    assert [len(s) for s in shards] == [4, 3, 3]
    assert shard_of(students, None) == students
    assert parse_shard("2/3") == (2, 3)
    for bad in ("3/3", "-1/3", "1", "a/b", "1/0"):
        with pytest.raises(ValueError, match="K/N"):
            parse_shard(bad)


def test_a_shard_grades_only_its_students(runs):
    course = runs["course"]
    argv = [
        sys.executable,
        "-m",
        "course_tools.grading.grade",
        ASSIGNMENT,
        "--jobs",
        "1",
        "--force",
    ]
    argv += ["--shard", "1/2", "--course", str(course.root)]
    proc = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == 0, proc.stderr
    assert sorted(graded_in(proc)) == shard_of(STUDENTS, (1, 2)), proc.stderr
    assert "(shard 1/2)" in proc.stderr
    bad = subprocess.run(
        [*argv[:-4], "--shard", "2/2"], cwd=ROOT, capture_output=True, text=True, check=False
    )
    assert bad.returncode == 2 and "--shard" in bad.stderr


def test_a_folder_whose_name_is_no_student_id_is_reported_and_the_class_goes_on(tmp_path):
    """Folders an unzipped download leaves (a name that is not UTF-8, one with an escape
    sequence or a line break) are each reported, escaped, and the others are graded."""
    course = ScratchCourse(ROOT, tmp_path / "course")
    course.generate(ASSIGNMENT)
    name = course.notebook_name(ASSIGNMENT)
    solved = course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb"
    course.submit("honest", ASSIGNMENT, solved)
    for raw in (b"caf\xe9", b"red\x1b[31m", b"two\nlines"):
        folder = os.path.join(os.fsencode(course.root / "submitted"), raw, ASSIGNMENT.encode())
        os.makedirs(folder)
        shutil.copyfile(solved, os.path.join(folder, f"{name}.ipynb".encode()))
    proc = run(course)
    assert proc.returncode == 1, proc.stderr
    assert graded_in(proc) == ["honest"], proc.stderr
    assert "3 folders whose names are no student id" in proc.stderr
    for escaped in (r"caf\udce9", r"red\x1b[31m", r"two\nlines"):
        assert f"  {escaped}: not graded: the folder's name is not a student id" in proc.stderr
    assert "\x1b" not in proc.stderr and "two\nlines" not in proc.stderr
