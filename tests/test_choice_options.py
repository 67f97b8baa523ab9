"""Every option of a choice task is the right answer of at least one of its graded items.

An option no item has as its answer is dead: a student learns to never pick it, and a task that
offers it tests nothing by it. Checked on the shared release's cases of every part, and for a
task whose items are drawn per student (``task_space``) also on each of a sample of students'
own draws (the seeds a class's judge uses, :func:`graded_seed`)."""

from __future__ import annotations

import pytest

from course_tools.authoring.exercises import ASSIGNMENT_OF, EXERCISES
from course_tools.checking.model import Exercise, graded_seed

CHOICE = sorted(name for name, e in EXERCISES.items() if e.output.kind == "choice")
SECRET = "choice-options-secret"
STUDENTS = [f"student{i}" for i in range(12)]
#: The tasks whose listed items differ from student to student.
DRAWN = ("task_space",)


def answers(exercise: Exercise, seeds: dict[str, int | None]) -> set[str]:
    """The right answers of the task's items, drawn from ``seeds`` (part -> seed)."""
    return {
        exercise.reference(*case.args)
        for part in exercise.parts
        for case in exercise.cases_of(part, seeds.get(part))
    }


def test_there_are_choice_tasks():
    assert len(CHOICE) >= 8
    assert set(DRAWN) <= set(CHOICE)


@pytest.mark.parametrize("name", CHOICE)
def test_every_option_is_right_for_some_item(name):
    exercise = EXERCISES[name]
    right = answers(exercise, {})
    assert right <= set(exercise.output.options), f"{name}: an answer that is no option"
    dead = [o for o in exercise.output.options if o not in right]
    assert not dead, f"{name}: no item of the shared release has the answer {dead}"


@pytest.mark.parametrize("name", DRAWN)
@pytest.mark.parametrize("student", STUDENTS)
def test_every_option_is_right_in_each_students_draw(name, student):
    exercise = EXERCISES[name]
    assignment = ASSIGNMENT_OF[name].name
    seeds = {p: graded_seed(SECRET, student, assignment, name, p) for p in exercise.parts}
    right = answers(exercise, seeds)
    dead = [o for o in exercise.output.options if o not in right]
    assert not dead, f"{name}, {student}: no item of their draw has the answer {dead}"
