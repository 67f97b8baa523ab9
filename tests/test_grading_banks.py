"""The banks of wrong and correct implementations, run straight against the grading checks.

Fast twin of test_grading_e2e.py (which runs the same banks through nbgrader): every wrong entry
fails at least one part of its exercise, with the named mistake in a message where one is known;
every correct entry passes every part; nothing reaches stderr.
"""

from pathlib import Path

import numpy as np
import pytest

from course_tools.banks import bank_modules, entries
from course_tools.exercises import EXERCISES
from course_tools.grading import CheckFailed

BANKS = Path(__file__).resolve().parent / "banks"
ENTRIES = entries(BANKS)


def load(entry):
    namespace = {"np": np}
    exec(compile(entry.source, f"<bank {entry.student}>", "exec"), namespace)
    return namespace[entry.function]


def grade(entry):
    """Points per part and the failure messages, as the notebook's graded cells would give."""
    func = load(entry)
    exercise = EXERCISES[entry.function]
    points, messages = {}, []
    for part in exercise.parts:
        try:
            exercise.check(func, part)
            points[part] = exercise.points[part]
        except CheckFailed as exc:
            points[part] = 0
            messages.append(str(exc))
    return points, messages


@pytest.mark.parametrize("entry", [e for e in ENTRIES if not e.correct], ids=lambda e: e.student)
def test_wrong_implementation_loses_points_and_is_named(entry, capfd):
    points, messages = grade(entry)
    assert sum(points.values()) < EXERCISES[entry.function].max_score, (
        f"{entry.student} scored full"
    )
    if entry.keyword is not None:
        assert any(entry.keyword in m for m in messages), (
            f"no message names {entry.keyword!r}:\n" + "\n---\n".join(messages)
        )
    assert capfd.readouterr().err == ""


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.correct], ids=lambda e: e.student)
def test_correct_alternative_scores_full(entry, capfd):
    points, messages = grade(entry)
    assert points == dict(EXERCISES[entry.function].points), "\n---\n".join(messages)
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
            {"example": 1, "basic": 1, "random": 2, "edge": 0},
        ),
    ],
)
def test_nearly_right_answers_get_partial_credit(student, expected):
    entry = next(e for e in ENTRIES if e.student == student)
    assert grade(entry)[0] == expected
