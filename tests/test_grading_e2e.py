"""End to end: nbgrader's real command line grades the course in a scratch copy.

Scratch courses (tmp_path) get every assignment generated from solutions/, then these
submissions, graded by `nbgrader autograde "*"` on a real python3 kernel (the assignments are
split over two scratch courses, graded in parallel, one autograde call each):

- student `solution`: the instructor notebooks themselves -> full marks;
- student `release`: the untouched student releases -> zero;
- one student per sampled wrong bank entry (tests/banks, course_tools.authoring.banks.sample): the
  release with that function's solution cell replaced by the entry (the other functions of the
  notebook solved) -> less than full on the function's cells, with the named mistake in a
  failure message;
- student `right-alternatives`: the release with the sampled correct entry of every function
  side by side -> full marks;
- and for each, per part, the points the checks give when run in place (test_grading_banks.py
  runs every entry that way).

Every correct entry also goes through the judge alone (no nbgrader, no kernel), side by side
with correct entries of the notebook's other functions.

`nbgrader export` must then write a grades.csv with the expected totals. Scores are read from the
gradebook, never from an exit code (`nbgrader validate` exits 0 even when tests fail).
Deselect with `-m "not slow"`.
"""

from __future__ import annotations

import csv
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest

from course_tools.authoring.bankcheck import grade
from course_tools.authoring.banks import (
    combined_submission,
    entries,
    sample,
    side_by_side,
    submission,
)
from course_tools.authoring.exercises import ASSIGNMENT_OF, EXERCISES
from course_tools.common import cells
from course_tools.common.scratch import ScratchCourse
from course_tools.grading import judge

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENTS = sorted(p.name for p in (ROOT / "solutions").iterdir() if p.is_dir())
ALL_ENTRIES = entries(ROOT / "tests" / "banks")
#: Entries the tests below name.
NAMED = {"wrong-grubler-clipped-at-zero", "wrong-rodrigues-small-angle-shortcut"}


# The banks are too big to autograde whole here: every entry goes straight through the checks
# (test_grading_banks.py) and every correct one through the judge (below).
ENTRIES = sample(ALL_ENTRIES, NAMED)
#: The sample's correct entries (one per function) are graded side by side, one notebook per
#: assignment, as this student; each wrong entry as its own student (it may break the functions
#: that reuse it).
ALTERNATIVES = "right-alternatives"


def student_of(entry) -> str:
    return ALTERNATIVES if entry.correct else entry.student


class Graded:
    """The graded course, split by assignment over two scratch courses graded in parallel
    (two nbgrader processes on two cores; each course has its own gradebook)."""

    def __init__(self, courses: list[ScratchCourse], owner: dict[str, ScratchCourse]):
        self.courses, self.owner = courses, owner

    def result(self, assignment: str, student: str):
        return self.owner[assignment].result(assignment, student)


def _split(assignments: list[str]) -> list[list[str]]:
    """Two groups of assignments with about as many notebooks to grade each."""
    load = {a: 3 + sum(e.assignment == a and not e.correct for e in ENTRIES) for a in assignments}
    groups: list[list[str]] = [[], []]
    for a in sorted(assignments, key=lambda a: -load[a]):
        min(groups, key=lambda g: sum(load[x] for x in g)).append(a)
    return groups


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    started = time.perf_counter()
    work = tmp_path_factory.mktemp("bank")
    courses, owner = [], {}
    for group in _split(ASSIGNMENTS):
        course = ScratchCourse(ROOT, tmp_path_factory.mktemp("course"))
        courses.append(course)
        course.generate("*")
        for a in group:
            owner[a] = course
            name = course.notebook_name(a)
            course.submit("solution", a, course.root / "solutions" / a / f"{name}.ipynb")
            course.submit("release", a, course.root / "exercises" / a / f"{name}.ipynb")
        for entry in ENTRIES:
            if entry.assignment in group and not entry.correct:
                course.submit(entry.student, entry.assignment, submission(course, entry, work))
        for a in group:
            right = [e for e in ENTRIES if e.assignment == a and e.correct]
            (work / a).mkdir()
            notebook = combined_submission(course, right, work / a, ALTERNATIVES)
            course.submit(ALTERNATIVES, a, notebook)
    with ThreadPoolExecutor(max_workers=len(courses)) as pool:
        list(pool.map(lambda c: (c.autograde("*", "*"), c.nbgrader("export")), courses))
    print(
        f"\ngraded {3 * len(ASSIGNMENTS) + sum(not e.correct for e in ENTRIES)} notebooks in "
        f"{time.perf_counter() - started:.1f} s"
    )
    return Graded(courses, owner)


def test_solutions_score_full_marks(graded):
    for a in ASSIGNMENTS:
        r = graded.result(a, "solution")
        assert r.max_score > 0
        assert r.score == r.max_score, r.report()


def test_untouched_releases_score_zero(graded):
    for a in ASSIGNMENTS:
        r = graded.result(a, "release")
        assert r.score == 0, r.report()
        assert all("NotImplementedError" in c.message for c in r.cells), r.report()


@pytest.mark.parametrize("entry", [e for e in ENTRIES if not e.correct], ids=lambda e: e.student)
def test_wrong_implementation_scores_less_than_full(graded, entry):
    r = graded.result(entry.assignment, entry.student)
    mine = [c for c in r.cells if c.grade_id.startswith(f"{entry.function}-")]
    others = [c for c in r.cells if not c.grade_id.startswith(f"{entry.function}-")]
    assert mine, r.report()
    assert sum(c.score for c in mine) < sum(c.max_score for c in mine), r.report()
    assert all(c.score == c.max_score for c in others), r.report()
    if entry.keyword is not None:
        assert any(entry.keyword in c.message for c in mine), r.report()


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.correct], ids=lambda e: e.student)
def test_correct_alternative_scores_full_marks(graded, entry):
    r = graded.result(entry.assignment, ALTERNATIVES)
    mine = [c for c in r.cells if c.grade_id.startswith(f"{entry.function}-")]
    assert mine and all(c.score == c.max_score for c in mine), r.report()
    assert r.score == r.max_score, r.report()


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: e.student)
def test_nbgrader_scores_each_part_as_the_checks_do(graded, entry):
    # The judge (another process, JSON values) and the checks run in place agree, part by part.
    cells = {c.grade_id: c.score for c in graded.result(entry.assignment, student_of(entry)).cells}
    direct = grade(entry).points
    assert {p: cells[f"{entry.function}-{p}"] for p in direct} == direct


@pytest.fixture(scope="module")
def judged_alternatives():
    """Every correct entry's verdicts from the judge alone (no nbgrader, no kernel): the
    entries side by side, one per function, in as few solution notebooks as hold them."""
    verdicts = {}
    for group in side_by_side([e for e in ALL_ENTRIES if e.correct]):
        assignment = ASSIGNMENT_OF[group[0].function]
        source = ROOT / "solutions" / assignment.name / f"{assignment.notebook}.ipynb"
        nb = nbformat.read(source, 4)
        for entry in group:
            cells.find(nb, f"{entry.function}-solution").source = entry.source
        judgement = judge.judge(nb, "alternatives", assignment.name, exercises=EXERCISES)
        for entry in group:
            verdicts[entry.student] = [
                v for v in judgement.verdicts.values() if v.name == entry.function
            ]
    return verdicts


@pytest.mark.parametrize("entry", [e for e in ALL_ENTRIES if e.correct], ids=lambda e: e.student)
def test_judge_banks_every_correct_entry_scores_full(judged_alternatives, entry):
    mine = judged_alternatives[entry.student]
    assert mine and all(v.passed for v in mine), [v.message for v in mine]


def test_partial_credit_between_zero_and_full(graded):
    for student, assignment in [
        ("wrong-grubler-clipped-at-zero", "1.1-degrees-of-freedom"),
        ("wrong-rodrigues-small-angle-shortcut", "1.7-exponential-coordinates"),
    ]:
        r = graded.result(assignment, student)
        assert 0 < r.score < r.max_score, r.report()


def test_export_writes_the_expected_totals(graded):
    by_key = {}
    for course in graded.courses:
        with open(course.root / "grades.csv", newline="") as f:
            for row in csv.DictReader(f):
                if graded.owner[row["assignment"]] is course:
                    by_key[(row["assignment"], row["student_id"])] = row
    for a in ASSIGNMENTS:
        full = graded.result(a, "solution").max_score
        assert float(by_key[(a, "solution")]["score"]) == full
        assert float(by_key[(a, "solution")]["max_score"]) == full
        assert float(by_key[(a, "release")]["score"]) == 0
    for entry in ENTRIES:
        row = by_key[(entry.assignment, student_of(entry))]
        assert float(row["score"]) == graded.result(entry.assignment, student_of(entry)).score


def test_feedback_shows_the_points_and_the_named_mistake(graded):
    student, assignment = "wrong-grubler-clipped-at-zero", "1.1-degrees-of-freedom"
    course = graded.owner[assignment]
    course.nbgrader("generate_feedback", assignment, f"--student={student}", "--force")
    (html,) = (course.root / "feedback" / student / assignment).glob("*.html")
    text = html.read_text(encoding="utf-8")
    assert "clipped to 0" in text
    # grubler loses its random (2) and edge (2) points; the notebook's other tasks are solved.
    total = sum(e.max_score for e in ASSIGNMENT_OF["grubler"].exercises)
    assert f"{total - 4:.1f} / {total:.1f}" in text
