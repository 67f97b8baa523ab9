"""The banks of wrong and correct implementations, run straight against the grading checks.

Fast twin of test_grading_e2e.py (which runs the same banks through nbgrader): every wrong entry
fails at least one part of its exercise, with the named mistake in a message where one is known;
every correct entry passes every part; nothing reaches stderr.
"""

import numpy as np
import pytest
from banks import entries

from course_tools.grading import EXERCISES, PARTS, CheckFailed

POINTS = {"example": 1, "basic": 1, "random": 2, "edge": 2}
ENTRIES = entries()


def load(entry):
    namespace = {"np": np}
    exec(compile(entry.source, f"<bank {entry.student}>", "exec"), namespace)  # noqa: S102 - the bank is our own code
    return namespace[entry.function]


def grade(entry):
    """Points per part and the failure messages, as the notebook's graded cells would give."""
    func = load(entry)
    points, messages = {}, []
    for part in PARTS:
        try:
            EXERCISES[entry.function].check(func, part)
            points[part] = POINTS[part]
        except CheckFailed as exc:
            points[part] = 0
            messages.append(str(exc))
    return points, messages


@pytest.mark.parametrize("entry", [e for e in ENTRIES if not e.correct], ids=lambda e: e.student)
def test_wrong_implementation_loses_points_and_is_named(entry, capfd):
    points, messages = grade(entry)
    assert sum(points.values()) < sum(POINTS.values()), f"{entry.student} scored full"
    if entry.keyword is not None:
        assert any(entry.keyword in m for m in messages), (
            f"no message names {entry.keyword!r}:\n" + "\n---\n".join(messages))
    assert capfd.readouterr().err == ""


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.correct], ids=lambda e: e.student)
def test_correct_alternative_scores_full(entry, capfd):
    points, messages = grade(entry)
    assert points == POINTS, "\n---\n".join(messages)
    assert capfd.readouterr().err == ""


def test_every_required_function_has_a_bank():
    for name in ("grubler", "rodrigues", "se3_exp", "change_wrench_frame"):
        wrong = [e for e in ENTRIES if e.function == name and not e.correct]
        right = [e for e in ENTRIES if e.function == name and e.correct]
        assert len(wrong) >= 3 and len(right) >= 3, name


@pytest.mark.parametrize("student, expected", [
    ("wrong-grubler-clipped-at-zero", {"example": 1, "basic": 1, "random": 0, "edge": 0}),
    ("wrong-rodrigues-small-angle-shortcut", {"example": 1, "basic": 1, "random": 2, "edge": 0}),
])
def test_nearly_right_answers_get_partial_credit(student, expected):
    entry = next(e for e in ENTRIES if e.student == student)
    assert grade(entry)[0] == expected
