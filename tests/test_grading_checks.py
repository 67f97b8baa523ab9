"""The grading checks themselves: the reference passes, results are compared by value, failures
explain themselves, nothing reaches stderr, inputs are protected, cases are deterministic."""

from __future__ import annotations

import functools
import sys
import warnings

import numpy as np
import pytest

from course_tools.authoring.exercises import ASSIGNMENTS, EXERCISES
from course_tools.authoring.instructions import instructions_text
from course_tools.checking import PartResult, check_part
from course_tools.grading.checks import CheckFailed, check

RIGHT_RODRIGUES = EXERCISES["rodrigues"].reference
check_grubler = functools.partial(check, "grubler")
check_rodrigues = functools.partial(check, "rodrigues")
check_se3_exp = functools.partial(check, "se3_exp")


def grubler(m, N, f):
    return m * (N - 1 - len(f)) + sum(f)


def failure(check, func, part="example") -> str:
    with pytest.raises(CheckFailed) as info:
        check(func, part)
    return str(info.value)


@pytest.mark.parametrize(
    "name, part", [(name, part) for name in sorted(EXERCISES) for part in EXERCISES[name].parts]
)
def test_the_reference_and_the_solution_pass_every_part(name, part, capfd):
    exercise = EXERCISES[name]
    assert check(name, exercise.reference, part) is None
    assert check(name, exercise.solution, part) is None
    out, err = capfd.readouterr()
    assert err == "" and "passed" in out


def same(x, y) -> bool:
    """Equal arguments: strings (joint letters, names of mechanisms), sequences and mappings of
    anything (a linkage's pins, a case's arguments), or numbers and arrays, entry by entry."""
    if isinstance(x, str) or isinstance(y, str):
        return x == y
    if isinstance(x, dict):
        return isinstance(y, dict) and x.keys() == y.keys() and all(same(x[k], y[k]) for k in x)
    if isinstance(x, (list, tuple)):
        return isinstance(y, (list, tuple)) and len(x) == len(y) and all(map(same, x, y))
    return np.array_equal(np.asarray(x, dtype=float), np.asarray(y, dtype=float))


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_cases_are_deterministic_and_the_reference_leaves_them_alone(name):
    exercise = EXERCISES[name]
    for part in exercise.parts:
        first, second = exercise.cases_of(part), exercise.cases_of(part)
        assert len(first) >= 1
        for a, b in zip(first, second):
            assert same(a.args, b.args), (part, a, b)
    if "random" in exercise.parts:
        assert len(exercise.cases_of("random")) >= 10


@pytest.mark.parametrize("result", [1, np.int64(1), 1.0, np.float64(1.0), np.array(1)])
def test_a_count_is_compared_by_value(result):
    assert check_grubler(lambda m, N, f: result, "example") is None


@pytest.mark.parametrize(
    "result, says",
    [
        (None, "forget the `return`"),
        ("1", "Expected a number"),
        (True, "Expected a number"),
        ([1], "Expected a number"),
        (1.5, "received: 1.5"),
    ],
)
def test_a_count_of_the_wrong_kind_is_explained(result, says):
    assert says in failure(check_grubler, lambda m, N, f: result)


def test_a_nested_list_of_the_right_shape_is_an_array():
    assert check_rodrigues(lambda w, t: RIGHT_RODRIGUES(w, t).tolist(), "random") is None


def test_a_wrong_shape_is_explained():
    message = failure(check_rodrigues, lambda w, t: RIGHT_RODRIGUES(w, t).ravel())
    assert "Expected shape (3, 3); received shape (9,)" in message


def test_a_column_vector_gets_a_hint():
    reference = EXERCISES["change_wrench_frame"].reference
    message = failure(
        functools.partial(check, "change_wrench_frame"), lambda T, F: reference(T, F).reshape(6, 1)
    )
    assert "column or row vector" in message


def test_a_message_shows_input_expected_received_and_the_mistake():
    def wrong(w, t):
        return RIGHT_RODRIGUES(w, t).T

    message = failure(check_rodrigues, wrong, "basic")
    for piece in (
        "input:",
        "omega_hat = ",
        "theta = ",
        "expected: ",
        "received: ",
        "likely mistake",
        "sign of the sin θ term",
        "fails 5 of 5 basic cases",
    ):
        assert piece in message


def test_a_result_outside_so3_is_reported():
    message = failure(check_rodrigues, lambda w, t: 2 * RIGHT_RODRIGUES(w, t))
    assert "not in SO(3)" in message


def test_a_result_outside_se3_is_reported():
    def bad_bottom(S, theta):
        T = EXERCISES["se3_exp"].reference(S, theta)
        T[3, 3] = 0.0
        return T

    assert "last row" in failure(check_se3_exp, bad_bottom)


def test_an_exception_becomes_a_failure_with_its_message():
    def crash(w, t):
        raise ZeroDivisionError("boom")

    assert "Your function raised ZeroDivisionError: boom" in failure(check_rodrigues, crash)
    assert "replace `raise NotImplementedError()`" in failure(
        check_rodrigues, lambda w, t: (_ for _ in ()).throw(NotImplementedError())
    )


def test_modifying_an_input_in_place_fails():
    def in_place(w, t):
        w *= t
        return RIGHT_RODRIGUES(w / np.linalg.norm(w) if t else w, abs(t))

    assert "modified its input omega_hat in place" in failure(check_rodrigues, in_place)


def test_the_caller_s_objects_are_never_handed_to_the_student():
    seen = []
    check_grubler(lambda m, N, f: (seen.append(f), grubler(m, N, f))[1], "basic")
    cases = EXERCISES["grubler"].cases_of("basic")
    assert all(s is not c.args[2] for s, c in zip(seen, cases))


def test_warnings_and_stderr_of_the_student_never_reach_stderr(capfd):
    def noisy(w, t):
        print("debug", file=sys.stderr)
        warnings.warn("careful", UserWarning, stacklevel=2)
        np.float64(1.0) / np.float64(0.0)  # RuntimeWarning: divide by zero
        return RIGHT_RODRIGUES(w, t)

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert check_rodrigues(noisy, "edge") is None
    assert caught == []
    assert capfd.readouterr().err == ""

    def noisy_and_wrong(w, t):
        warnings.warn("careful", UserWarning, stacklevel=2)
        return np.full((3, 3), np.nan)

    message = failure(check_rodrigues, noisy_and_wrong)
    assert "NaN" in message and "UserWarning: careful" in message
    assert capfd.readouterr().err == ""


def test_a_non_function_and_an_unknown_part_are_refused():
    assert "must be a function" in failure(check_rodrigues, np.eye(3))
    with pytest.raises(ValueError, match="part must be one of"):
        check_rodrigues(RIGHT_RODRIGUES, "hard")


def test_either_sign_at_pi_is_accepted_by_the_log():
    ref = EXERCISES["log_so3"].reference

    def other_sign(R):
        w = ref(R)
        # only at θ = π itself: the edge cases also visit θ = π - 1e-5
        return -w if abs(np.linalg.norm(w) - np.pi) < 1e-12 else w

    check("log_so3", other_sign, "edge")


def test_the_log_refuses_an_angle_beyond_pi():
    ref = EXERCISES["log_so3"].reference

    def unwrapped(R):
        w = ref(R)
        theta = np.linalg.norm(w)
        return w if theta < 1e-9 else -w / theta * (2 * np.pi - theta)

    failure(functools.partial(check, "log_so3"), unwrapped, "basic")


@pytest.mark.parametrize(
    "wrong, mistake",
    [
        (lambda m, N, f: m * (N - len(f)) + sum(f), "ground link forgotten"),
        (lambda m, N, f: 6 * (N - 1 - len(f)) + sum(f), "m = 6 for a planar"),
    ],
)
def test_grubler_mistakes_are_named(wrong, mistake):
    assert mistake in failure(check_grubler, wrong, "basic")


def test_a_complex_result_is_judged_by_value_and_silently():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert check_rodrigues(lambda w, t: RIGHT_RODRIGUES(w, t) + 0j, "basic") is None
        message = failure(check_rodrigues, lambda w, t: RIGHT_RODRIGUES(w, t) + 1e-3j)
    assert "complex" in message
    assert caught == []


def test_a_ragged_result_is_explained_silently():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        message = failure(check_rodrigues, lambda w, t: [[1, 0, 0], [0, 1], [0]])
    assert "Expected an array of numbers of shape (3, 3)" in message
    assert caught == []


def test_an_unknown_exercise_is_refused_by_name():
    with pytest.raises(
        ValueError, match="name must be an exercise, one of .*'rodrigues'.*; got 'rodriguez'"
    ):
        check("rodriguez", RIGHT_RODRIGUES)


def test_exercise_names_are_unique_and_assignments_in_section_order():
    sections = [tuple(int(n) for n in a.section.split(".")) for a in ASSIGNMENTS]
    assert sections == sorted(sections) and len(set(sections)) == len(sections)
    assert sum(len(a.exercises) for a in ASSIGNMENTS) == len(EXERCISES)


# -- naming a mistake only when it explains the failures ----------------------------------------


def _toy(mistakes, values, output=None):
    """An exercise f(x) = x on the cases x = 0, 1, ..., whose student returns values[x]."""
    from course_tools.checking.model import NUMBER, Case, Exercise

    def f(x):
        ### BEGIN SOLUTION
        return x
        ### END SOLUTION

    exercise = Exercise(
        solution=f,
        instructions="## f\n\nWrite `f(x)`.",
        reference=lambda x: float(x),
        output=output or NUMBER,
        cases={"basic": lambda rng: [Case((float(x),), f"x = {x}") for x in range(len(values))]},
        points={"basic": 1},
        edge_text="",
        mistakes=mistakes,
    )
    return exercise, lambda x: values[int(x)]


def _fails(exercise, student) -> PartResult:
    result = check_part(exercise, student, "basic")
    assert not result.passed
    return result


def test_a_mistake_that_explains_only_a_minority_is_not_named():
    from course_tools.checking.model import Mistake

    # Three failing cases (x = 1, 2, 3); "plus one" reproduces only the first.
    exercise, student = _toy([Mistake("plus one", lambda x: x + 1)], [0.0, 2.0, 7.0, 9.0])
    failed = _fails(exercise, student)
    assert failed.mistake is None and "likely mistake" not in failed.message


def test_a_mistake_that_explains_most_failures_is_named_on_a_case_it_explains():
    from course_tools.checking.model import Mistake

    # Failing: x = 1 (received 7, unexplained), x = 2 and x = 3 (plus one): shown is x = 2.
    exercise, student = _toy([Mistake("plus one", lambda x: x + 1)], [0.0, 7.0, 3.0, 4.0])
    failed = _fails(exercise, student)
    assert failed.mistake == "plus one"
    message = failed.message
    assert "case 3 (x = 2)" in message and "received: 3" in message
    assert "it explains 2 of the 3 failing cases" in message


def test_mistakes_the_cases_cannot_tell_apart_are_named_together():
    from course_tools.checking.model import Mistake

    mistakes = [Mistake("doubled", lambda x: 2 * x), Mistake("squared", lambda x: x * x)]
    exercise, student = _toy(mistakes, [0.0, 1.0, 4.0])  # x = 2: 2x = x^2 = 4
    failed = _fails(exercise, student)
    assert "doubled" in failed.mistake and "squared" in failed.mistake
    assert "one of these" in failed.message


def test_for_a_count_the_mistake_the_passing_cases_contradict_is_dropped():
    from course_tools.checking.model import COUNT, Mistake

    mistakes = [Mistake("doubled", lambda x: 2 * x), Mistake("squared", lambda x: x * x)]
    # x = 1 passes: "doubled" would have failed it (2), "squared" not (1); x = 2 fails with 4.
    exercise, student = _toy(mistakes, [0.0, 1.0, 4.0], COUNT)
    assert _fails(exercise, student).mistake == "squared"


def test_a_received_value_no_mistake_gives_names_nothing():
    exercise, student = _toy([], [0.0, 5.0])
    assert _fails(exercise, student).mistake is None


# -- what is accepted, as the instructions state it ---------------------------------------------

MINE = [e for a in ASSIGNMENTS if a.section in ("1.1", "1.2", "1.3", "1.4") for e in a.exercises]


@pytest.mark.parametrize("exercise", MINE, ids=lambda e: e.name)
def test_instructions_state_what_is_accepted_and_what_may_be_used(exercise):
    text = instructions_text(exercise)
    assert "**What is accepted.**" in text and "scipy is allowed" in text
    assert "Do not modify the inputs" in text
    kind = exercise.output.kind
    if kind == "bool":
        assert "`np.bool_`" in text
    if kind == "array":
        assert "a list or tuple" in text and "to within" in text
    if kind == "count":
        assert "a float with an integral value" in text


@pytest.mark.parametrize("result", [True, np.bool_(True), np.array(True)])
def test_true_or_false_is_accepted_as_a_bool_or_a_numpy_bool(result):
    ref = EXERCISES["is_rotation"].reference
    check("is_rotation", lambda R: result if ref(R) else not result, "basic")


@pytest.mark.parametrize("result", [1, "True", [True]])
def test_anything_else_is_not_a_bool(result):
    message = failure(functools.partial(check, "is_rotation"), lambda R: result)
    assert "Expected True or False" in message


@pytest.mark.parametrize("name", ["planar_2r_fk", "planar_2r_ik", "four_bar_loop"])
def test_nested_lists_and_tuples_pass_as_the_instructions_say(name):
    ref = EXERCISES[name].reference
    check(name, lambda *args: np.asarray(ref(*args)).tolist(), "random")
    assert "a list or tuple" in instructions_text(EXERCISES[name])


def test_a_choice_must_be_one_of_the_strings():
    message = failure(functools.partial(check, "serial_chain_topology"), lambda j: "T2")
    assert "Expected one of the strings" in message
    message = failure(functools.partial(check, "serial_chain_topology"), lambda j: 2)
    assert "Expected one of the strings" in message


def test_a_number_is_not_a_bool():
    message = failure(functools.partial(check, "wrap_angle"), lambda t: True)
    assert "Expected a number" in message


# -- the traps of the instructions --------------------------------------------------------------


def test_grubler_says_a_count_of_zero_means_a_structure_only_for_independent_constraints():
    text = instructions_text(EXERCISES["grubler"])
    assert "zero or less means a structure" not in text
    assert "independent" in text and "parallelogram" in text and "lower bound" in text
    # The parallelogram (N = 5, J = 6 revolute joints) is graded: its count is 0.
    cases = [c.args for c in EXERCISES["grubler"].cases_of("edge")]
    assert (3, 5, [1] * 6) in cases
    assert EXERCISES["grubler"].reference(3, 5, [1] * 6) == 0


def test_away_from_the_poles_is_a_number_that_the_cases_respect():
    exercise = EXERCISES["sphere_chart"]
    assert "$10^{-3}$" in instructions_text(exercise)
    for part in exercise.parts:
        for case in exercise.cases_of(part):
            assert np.hypot(*case.args[0][:2]) >= 1e-3


TOLERANCE_TASKS = {
    "satisfies_pfaffian": lambda tol: lambda A, v: bool(np.abs(A @ v).max() <= tol),
    "planar_2r_reachable": lambda tol: (
        lambda p, L1, L2: bool(abs(L1 - L2) - tol <= np.hypot(p[0], p[1]) <= L1 + L2 + tol)
    ),
}


@pytest.mark.parametrize("name", sorted(TOLERANCE_TASKS))
@pytest.mark.parametrize("factor", [0.5, 2.0])
def test_a_tolerance_off_by_a_factor_of_two_either_way_loses_the_robust_point(name, factor):
    # The cases within a few tolerances of the boundary are the robust part, and only it:
    # the edge part is about understanding, and passes with the tolerance off by two.
    from modernrobotics_lib import TOLERANCE

    exercise = EXERCISES[name]
    assert exercise.tolerance == TOLERANCE and exercise.points["robust"] == 1
    check(name, TOLERANCE_TASKS[name](TOLERANCE), "robust")
    failure(functools.partial(check, name), TOLERANCE_TASKS[name](factor * TOLERANCE), "robust")
    check(name, TOLERANCE_TASKS[name](factor * TOLERANCE), "edge")


def test_reusing_an_earlier_function_of_the_notebook_is_never_punished():
    from course_tools.authoring.bankcheck import namespace_for

    for assignment in ASSIGNMENTS:
        for i, exercise in enumerate(assignment.exercises):
            namespace = namespace_for(exercise.name)
            for earlier in assignment.exercises[:i]:
                assert callable(namespace[earlier.name]), (exercise.name, earlier.name)


# -- the traceback a notebook shows -------------------------------------------------------------


def test_a_failing_check_in_a_notebook_shows_no_grader_frame():
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.v4.new_notebook(
        cells=[
            nbformat.v4.new_code_cell(
                "from course_tools.grading.checks import check\n\n"
                "def grubler(m, N, joint_freedoms):\n"
                "    return m * (N - len(joint_freedoms)) + sum(joint_freedoms)\n\n"
                'check("grubler", grubler, "example")'
            )
        ]
    )
    nbclient.NotebookClient(nb, kernel_name="python3", allow_errors=True, timeout=60).execute()
    (error,) = [o for o in nb.cells[0].outputs if o.output_type == "error"]
    assert error.ename == "CheckFailed"
    shown = "\n".join(error.traceback)
    assert "course_tools" not in shown and "check.py" not in shown
    assert "skipping hidden" not in shown
    # The message comes straight after the student's cell: case, expected, received, mistake.
    last = error.traceback[-1]
    for piece in ("fails 1 of 1 example cases", "expected: 1", "received: 4", "likely mistake"):
        assert piece in last


def test_values_that_print_alike_show_the_digits_that_differ():
    from course_tools.checking.messages import wrong_value_text

    expected = np.eye(3)
    received = expected + np.diag([0.0, 3e-7, 0.0])
    text = wrong_value_text("input: ...", expected, received, None)
    assert text.count("[[1., 0., 0.],") == 2  # at 6 digits the two print alike
    assert "largest difference is 3.00e-07 at [1, 1]" in text
    assert "received 1.0000003" in text
    plain = wrong_value_text("input: ...", expected, 2 * expected, None)
    assert "differ beyond the digits" not in plain


def test_in_an_autograde_a_failed_check_shows_only_its_message(monkeypatch):
    # There the judge's verdict replaces the test cell's output: no IPython traceback is made.
    from course_tools.checking.parts import CheckFailed

    monkeypatch.setenv("NBGRADER_EXECUTION", "autograde")
    assert CheckFailed("rodrigues: 2 of 5 cases fail")._render_traceback_() == [
        "CheckFailed: rodrigues: 2 of 5 cases fail"
    ]
