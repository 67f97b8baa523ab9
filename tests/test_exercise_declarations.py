"""The exercise declarations (course_tools/exercises) are whole, and what is derived from them
agrees: each solution runs in its notebook's namespace, stated tolerances are filled in, and
the table of exercises in docs/exercises.md is the one the declarations give."""

from __future__ import annotations

import builtins
import dis
import types
from pathlib import Path

import pytest

from course_tools.bankcheck import namespace_for
from course_tools.exercises import ASSIGNMENTS, EXERCISES
from course_tools.grading import PARTS, check_part
from course_tools.instructions import instructions_text

ROOT = Path(__file__).resolve().parent.parent


def exercise_table() -> str:
    rows = [
        "| section | assignment (notebook) | functions the student writes (points) |",
        "|---|---|---|",
    ]
    for a in ASSIGNMENTS:
        functions = ", ".join(f"`{e.signature}` ({e.max_score})" for e in a.exercises)
        rows.append(f"| {a.section} | `{a.name}` (`{a.notebook}.ipynb`) | {functions} |")
    return "\n".join(rows)


def test_the_table_of_exercises_is_derived_from_the_declarations():
    table = exercise_table()
    assert table in (ROOT / "docs" / "exercises.md").read_text(encoding="utf-8"), (
        "docs/exercises.md must hold the table of exercises as the declarations give it:\n" + table
    )


def global_names(code: types.CodeType) -> set[str]:
    """The global names a function's code (and the code nested in it) reads."""
    names = {i.argval for i in dis.get_instructions(code) if i.opname == "LOAD_GLOBAL"}
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            names |= global_names(const)
    return names


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_the_solution_needs_only_what_its_notebook_defines(name):
    exercise = EXERCISES[name]
    # The setup cell and the solutions of the tasks before it: a later task may reuse them.
    namespace = namespace_for(name)
    missing = global_names(exercise.solution.__code__) - set(namespace) - set(dir(builtins))
    assert not missing, f"{name}'s solution uses {missing}, which its notebook does not define"
    # The source pasted into the notebook defines the function the check calls.
    exec(exercise.solution_source(), namespace)
    result = check_part(exercise, namespace[name], exercise.parts[0])
    assert result.passed, result.message


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_the_solution_cell_marks_what_the_release_strips(name):
    source = EXERCISES[name].solution_source()
    assert source.startswith(f"def {name}(")
    assert source.count("### BEGIN SOLUTION") == 1 and source.count("### END SOLUTION") == 1


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_instructions_name_the_function_and_leave_no_placeholder(name):
    exercise = EXERCISES[name]
    text = instructions_text(exercise)
    assert f"`{exercise.signature}`" in text
    assert "{{" not in text
    if exercise.tolerance is not None:
        assert "{{tolerance}}" in exercise.instructions, "a declared tolerance is stated"


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_every_part_has_cases_and_points(name):
    exercise = EXERCISES[name]
    assert set(exercise.parts) <= set(PARTS) and all(p > 0 for p in exercise.points.values())
    for part in exercise.parts:
        assert exercise.cases_of(part)
