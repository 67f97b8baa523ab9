"""The banks of wrong and correct implementations, run straight against the grading checks.

Fast twin of test_grading_e2e.py (which runs the same banks through nbgrader): every wrong entry
fails at least one part of its exercise; an entry with a keyword gets that mistake named (and no
other), an entry without one gets no mistake named; every correct entry passes every part; nothing
reaches stderr. Entries run in their notebook's namespace (course_tools.authoring.bankcheck).
"""

from pathlib import Path

import pytest

from course_tools.authoring.bankcheck import grade, naming
from course_tools.authoring.banks import bank_modules, book_entries, entries
from course_tools.authoring.exercises import EXERCISES

BANKS = Path(__file__).resolve().parent / "banks"
ENTRIES = entries(BANKS)
BOOK = book_entries(BANKS)


@pytest.mark.parametrize("entry", [e for e in ENTRIES if not e.correct], ids=lambda e: e.student)
def test_wrong_implementation_loses_points_and_is_named(entry, capfd):
    graded = grade(entry)
    assert graded.score < EXERCISES[entry.function].max_score, f"{entry.student} scored full"
    said = "\n---\n".join(graded.messages)
    verdict = naming(entry, graded)
    if entry.keyword is None:
        # No keyword: the checks must not pretend to know the mistake.
        assert verdict == "unnamed", f"a mistake is named for {entry.student}:\n{said}"
    else:
        # The named mistake is this one, in every part that names one.
        assert verdict == "named", f"{entry.keyword!r} is not what is named ({verdict}):\n{said}"
    assert capfd.readouterr().err == ""


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.correct], ids=lambda e: e.student)
def test_correct_alternative_scores_full(entry, capfd):
    graded = grade(entry)
    assert graded.points == dict(EXERCISES[entry.function].points), "\n---\n".join(graded.messages)
    assert capfd.readouterr().err == ""


@pytest.mark.parametrize("entry", BOOK, ids=lambda e: e.student)
def test_the_books_algorithm_loses_at_most_the_robustness_point(entry, capfd):
    # The book's own algorithm, as a student copies it, passes every part but the one that the
    # task announces as going beyond the book (at most 1 point of 6).
    graded = grade(entry)
    exercise = EXERCISES[entry.function]
    lost = {p: exercise.points[p] - n for p, n in graded.points.items() if n < exercise.points[p]}
    assert set(lost) <= {"robust"}, "\n---\n".join(graded.messages)
    assert 6 * sum(lost.values()) <= exercise.max_score
    assert capfd.readouterr().err == ""


def test_the_bank_registry_is_the_set_of_exercises():
    # One bank module per declared exercise, named after it, and no module for anything else.
    assert sorted(bank_modules(BANKS)) == sorted(EXERCISES)


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_every_exercise_has_wrong_and_right_entries(name):
    wrong = [e for e in ENTRIES if e.function == name and not e.correct]
    right = [e for e in ENTRIES if e.function == name and e.correct]
    assert wrong and right, name
    if name in ("grubler", "rodrigues", "se3_exp", "change_wrench_frame"):
        assert len(wrong) >= 3 and len(right) >= 3, name


@pytest.mark.parametrize(
    "student, expected",
    [
        ("wrong-grubler-clipped-at-zero", {"example": 1, "basic": 1, "random": 0, "edge": 0}),
        (
            "wrong-rodrigues-small-angle-shortcut",
            {"example": 1, "basic": 1, "random": 2, "edge": 0, "robust": 0},
        ),
    ],
)
def test_nearly_right_answers_get_partial_credit(student, expected):
    entry = next(e for e in ENTRIES if e.student == student)
    assert grade(entry).points == expected
