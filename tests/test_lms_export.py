"""Grades to an LMS: ``nbgrader export`` with the course's Canvas and Moodle plugins, run by
nbgrader's real command line on a gradebook made here (two assignments, three students: one
with a comma and a quote in the name, one late, one who submitted nothing)."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from nbgrader.api import Gradebook

from course_tools.common.scratch import ScratchCourse

ROOT = Path(__file__).resolve().parent.parent
PLUGINS = "course_tools.grading.lms_export"
# The fixture fills a gradebook through nbgrader's API, whose session warns as it autoflushes.
pytestmark = pytest.mark.filterwarnings("ignore::sqlalchemy.exc.SAWarning")


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    course = ScratchCourse(ROOT, tmp_path_factory.mktemp("course"))
    # nbgrader's command makes the gradebook (it runs alembic from the venv's bin/)
    course.nbgrader("db", "student", "add", "carol", "--first-name=Carol", "--last-name=Diaz")
    with Gradebook(f"sqlite:///{course.root / 'gradebook.db'}") as gb:
        for name, points in (("1.1-dof", (2, 4)), ("1.2-cspace", (6,))):
            gb.add_assignment(name)
            gb.add_notebook("nb", name)
            for i, p in enumerate(points):
                gb.add_grade_cell(f"cell{i}", "nb", name, max_score=p, cell_type="code")
        gb.add_student("alice", first_name="Alice", last_name="Smith", email="alice@example.org")
        gb.add_student("bob", first_name='Bob "B"', last_name="O'Neil, Jr.")
        marks = {("alice", "1.1-dof"): (2, 3), ("alice", "1.2-cspace"): (6,)}
        marks |= {("bob", "1.1-dof"): (1, 4)}
        for (student, assignment), given in marks.items():
            gb.add_submission(assignment, student)
            for i, score in enumerate(given):
                gb.find_grade(f"cell{i}", "nb", assignment, student).manual_score = score
        late = gb.find_submission_notebook("nb", "1.1-dof", "bob")
        late.late_submission_penalty = 1.5
        gb.db.commit()
    return course


def exported(course: ScratchCourse, exporter: str, *options: str) -> list[list[str]]:
    dest = course.root / f"{exporter}.csv"
    course.nbgrader("export", f"--exporter={PLUGINS}.{exporter}", f"--to={dest}", *options)
    with open(dest, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def test_canvas_gets_its_columns_the_points_possible_and_each_students_scores(course):
    rows = exported(course, "CanvasExport")
    assert rows[0] == [
        "Student", "ID", "SIS User ID", "SIS Login ID", "Section", "1.1-dof", "1.2-cspace"
    ]  # fmt: skip
    assert rows[1] == ["Points Possible", "", "", "", "", "6", "6"]
    by_login = {r[3]: r for r in rows[2:]}
    assert by_login["alice"] == ["Smith, Alice", "", "", "alice", "", "5", "6"]
    assert by_login["bob"] == ['O\'Neil, Jr., Bob "B"', "", "", "bob", "", "3.5", "0"]
    assert by_login["carol"][5:] == ["0", "0"]  # nothing submitted


def test_canvas_can_match_students_by_another_id_and_a_section(course):
    rows = exported(
        course, "CanvasExport", "--CanvasExport.id_column=SIS User ID", "--CanvasExport.section=A"
    )
    alice = next(r for r in rows if r[0] == "Smith, Alice")
    assert alice[1:5] == ["", "alice", "", "A"]


def test_moodle_gets_a_username_column_and_one_column_per_assignment(course):
    rows = exported(course, "MoodleExport", "--assignment=1.1-dof")
    assert rows[0] == ["Username", "First name", "Last name", "Email address", "1.1-dof"]
    assert sorted(rows[1:]) == [
        ["alice", "Alice", "Smith", "alice@example.org", "5"],
        ["bob", 'Bob "B"', "O'Neil, Jr.", "", "3.5"],
        ["carol", "Carol", "Diaz", "", "0"],
    ]


def test_the_exports_agree_with_nbgraders_own_csv_where_it_can_be_read(course):
    """Each score is the one nbgrader's own export writes, for the students whose row it writes
    readably: bob's name holds a comma, which nbgrader's CSV does not quote, so his row there
    has a column too many (its "score" column holds his late penalty)."""
    course.nbgrader("export", f"--to={course.root / 'grades.csv'}")
    with open(course.root / "grades.csv", newline="", encoding="utf-8") as f:
        own = {(r["student_id"], r["assignment"]): r for r in csv.DictReader(f)}
    rows = exported(course, "MoodleExport")
    header = rows[0]
    ours = {(r[0], a): float(v) for r in rows[1:] for a, v in zip(header[4:], r[4:])}
    assert set(ours) == set(own)
    for key, row in own.items():
        if key[0] == "bob":
            assert None in row  # the extra column DictReader files under None
        else:
            assert ours[key] == float(row["score"]), key
    assert ours[("bob", "1.1-dof")] == 5 - 1.5
