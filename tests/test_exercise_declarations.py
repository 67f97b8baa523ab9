"""The exercise declarations (course_tools/authoring/exercises) are whole, and what is derived from
them agrees: each solution runs in its notebook's namespace, stated tolerances are filled in, and
the table of exercises in docs/exercises.md is the one the declarations give."""

from __future__ import annotations

import builtins
import dis
import types
from pathlib import Path

import pytest

from course_tools.authoring.bankcheck import namespace_for
from course_tools.authoring.build_exercises import exercise_table
from course_tools.authoring.exercises import EXERCISES
from course_tools.authoring.instructions import instructions_text
from course_tools.checking import PARTS, check_part
from course_tools.checking.model import POINTS, POINTS_WITH_ROBUST, Case, Exercise, array

ROOT = Path(__file__).resolve().parent.parent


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


def toy(**changes) -> Exercise:
    declared = dict(
        solution=lambda x: x,
        instructions="## Exercise: a toy\n\nWrite `<lambda>(x)`.",
        reference=lambda x: x,
        output=array(3),
        cases={p: (lambda rng: [Case(((1.0, 2.0, 3.0),))]) for p in POINTS},
        edge_text="none",
    )
    return Exercise(**(declared | changes))


def test_robustness_weighs_at_most_one_point_of_six_and_is_announced():
    cases = {p: (lambda rng: [Case(((1.0, 2.0, 3.0),))]) for p in POINTS_WITH_ROBUST}
    exercise = toy(cases=cases, points=POINTS_WITH_ROBUST, robust_text="θ = 5e-7")
    text = instructions_text(exercise)
    assert "Numerical robustness (1 point of 6)" in text and "θ = 5e-7" in text
    assert exercise.part_text("robust").endswith("θ = 5e-7")
    with pytest.raises(ValueError, match="robust part and its robust_text"):
        toy(cases=cases, points=POINTS_WITH_ROBUST)
    with pytest.raises(ValueError, match="at most 1 point of 6"):
        toy(
            cases=cases,
            points=dict(POINTS_WITH_ROBUST, robust=2),
            robust_text="θ = 5e-7",
        )


def test_a_kind_is_one_of_four_and_labels_the_task():
    assert "*Warm-up (transcribe)" in instructions_text(toy())
    assert "*Problem (choose)" in instructions_text(toy(kind="choose"))
    with pytest.raises(ValueError, match="kind must be one of"):
        toy(kind="puzzle")


def test_a_figure_and_its_place_go_together():
    with pytest.raises(ValueError, match="figure"):
        toy(figure=lambda: None)
    with pytest.raises(ValueError, match="figure"):
        toy(instructions="## Exercise: a toy\n\n{{figure}}")
