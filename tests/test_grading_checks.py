"""The grading checks themselves: the reference passes, results are compared by value, failures
explain themselves, nothing reaches stderr, inputs are protected, cases are deterministic."""

from __future__ import annotations

import functools
import sys
import warnings

import numpy as np
import pytest

from course_tools.exercises import ASSIGNMENTS, EXERCISES
from course_tools.grading import CheckFailed, check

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


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_cases_are_deterministic_and_the_reference_leaves_them_alone(name):
    exercise = EXERCISES[name]
    for part in exercise.parts:
        first, second = exercise.cases_of(part), exercise.cases_of(part)
        assert len(first) >= 1
        for a, b in zip(first, second):
            for x, y in zip(a.args, b.args):
                np.testing.assert_array_equal(
                    np.asarray(x, dtype=float), np.asarray(y, dtype=float)
                )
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
