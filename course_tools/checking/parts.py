"""Running one part of an exercise on a student's function: :func:`check_part`.

For each case of the part it

1. calls the student's function on private copies of the inputs (:mod:`.calls`), any exception
   turned into a failure;
2. checks that the inputs were not modified in place;
3. converts the result by value and checks its shape, finiteness and, where it applies,
   membership of SO(3) or SE(3) (:mod:`.compare`);
4. compares it with the reference.

It returns a :class:`PartResult`, never prints and never raises for a wrong answer: the
notebook-facing checks (:mod:`course_tools.student.checks`, :mod:`course_tools.grading.checks`)
print a pass and raise :class:`CheckFailed` for a failure, the judge and the bank read the
result. A failure's message starts with a failing case: its input, the expected and the received
value (for a choice, the received option only: see :func:`.messages.wrong_choice_text`), and
names a likely mistake when :mod:`.diagnose` finds one.
"""

from __future__ import annotations

import copy
import os
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any

from .calls import call_quietly
from .compare import convert, is_right, membership
from .diagnose import Failing, name_mistakes
from .messages import (
    NOT_IMPLEMENTED,
    describe_error,
    inputs_text,
    part_message,
    short,
    wrong_choice_text,
    wrong_value_text,
)
from .model import Case, Exercise


@dataclass(frozen=True)
class PartResult:
    """The outcome of one part: how many cases ran and failed, and, for a failure, its message,
    the named mistake (None when none is named) and what was wrong with the result itself on
    the case shown (None returned, a wrong shape, an exception, a modified input, ...; None when
    the result was just a wrong value)."""

    name: str
    part: str
    cases: int
    failed: int
    message: str = ""
    mistake: str | None = None
    diagnosis: str | None = None
    #: Every case raised NotImplementedError: the function is still the stub.
    unanswered: bool = False

    @property
    def passed(self) -> bool:
        return self.failed == 0

    @property
    def summary(self) -> str:
        """One line for a passing part, as a test cell prints it."""
        return f"{self.name}: all {self.cases} {self.part} cases passed"


class CheckFailed(AssertionError):
    """A student's function gave a wrong result (or none) on a grading case.

    Besides the message, ``mistake`` and ``diagnosis`` are those of the :class:`PartResult`.
    """

    def __init__(self, message: str, mistake: str | None = None, diagnosis: str | None = None):
        super().__init__(message)
        self.mistake = mistake
        self.diagnosis = diagnosis

    @classmethod
    def of(cls, result: PartResult) -> CheckFailed:
        return cls(result.message, mistake=result.mistake, diagnosis=result.diagnosis)

    def _render_traceback_(self) -> list[str]:
        """The traceback IPython shows (it calls this hook): the notebook's own frames, none of
        the grader's, then the message. IPython's ``__tracebackhide__`` alone would still show
        the frame that raised."""
        __tracebackhide__ = True
        if os.environ.get("NBGRADER_EXECUTION") == "autograde":
            # The judge's verdict replaces this output
            # (course_tools.grading.autograde.ApplyVerdicts),
            # and IPython's traceback of it costs more than the check: 0.6 s a blank 1.7.
            return [f"{type(self).__name__}: {self}"]
        try:
            from IPython import get_ipython  # only where IPython runs the notebook

            shell = get_ipython()
            if shell is not None:
                tb = _without_grader_frames(self.__traceback__)
                return shell.InteractiveTB.structured_traceback(type(self), self, tb)
        except Exception:  # never let the rendering hide the message
            pass
        return [f"{type(self).__name__}: {self}"]


#: The folder of the course's tools: frames of code in it are the grader's.
_TOOLS = str(Path(__file__).resolve().parent.parent)


def _without_grader_frames(tb: TracebackType | None) -> TracebackType | None:
    """The traceback ``tb`` without the entries of the grader's own code."""
    kept = []
    while tb is not None:
        if not str(Path(tb.tb_frame.f_code.co_filename).resolve()).startswith(_TOOLS):
            kept.append(tb)
        tb = tb.tb_next
    out = None
    for entry in reversed(kept):
        out = TracebackType(out, entry.tb_frame, entry.tb_lasti, entry.tb_lineno)
    return out


def check_part(
    exercise: Exercise, student: Callable[..., Any], part: str, seed: int | None = None
) -> PartResult:
    """Run every case of ``part`` (drawn from ``seed``, default the public one) on ``student``.

    The result details a failing case and names the likely mistake when a known one explains
    most failing cases of the part (see :func:`.diagnose.name_mistakes`).
    """
    cases = exercise.cases_of(part, seed)
    if not callable(student):
        message = f"{exercise.name} must be a function {exercise.signature}; got {short(student)}"
        return PartResult(
            exercise.name, part, len(cases), len(cases), message, None, "not a function"
        )
    with warnings.catch_warnings():
        # The grader's own conversions of odd results (complex, ragged, ...) stay silent;
        # the student's warnings are recorded separately by call_quietly.
        warnings.simplefilter("ignore")
        return _run_cases(exercise, student, part, cases)


def _run_cases(exercise: Exercise, student: Callable, part: str, cases: list[Case]) -> PartResult:
    failures, passed = [], []
    if hasattr(type(student), "send_ahead"):  # a function in the student's process (remote.py)
        student.send_ahead([case.args for case in cases])
    for index, case in enumerate(cases):
        expected = exercise.reference(*copy.deepcopy(case.args))
        failure = _failure(exercise, student, index, case, expected)
        if failure is None:
            passed.append((case, expected))
        else:
            failures.append(failure)
    if not failures:
        return PartResult(exercise.name, part, len(cases), 0)
    mistakes, explained = name_mistakes(exercise, [f for f, _, _ in failures], passed)
    by_index = {f.index: (f, noise, diagnosis) for f, noise, diagnosis in failures}
    shown, noise, diagnosis = by_index[explained[0].index] if mistakes else failures[0]
    message, named = part_message(
        exercise,
        part,
        len(cases),
        len(failures),
        (shown.index, shown.case, shown.text),
        mistakes,
        len(explained),
    )
    unanswered = len(failures) == len(cases) and all(d == NOT_IMPLEMENTED for *_, d in failures)
    return PartResult(
        exercise.name,
        part,
        len(cases),
        len(failures),
        message + noise,
        named,
        diagnosis,
        unanswered,
    )


def _failure(
    exercise: Exercise, student: Callable, index: int, case: Case, expected: Any
) -> tuple[Failing, str, str | None] | None:
    """None if the student's result on ``case`` is right, else the failing case, the noise of
    the call (warnings, stderr) and what was wrong with the result itself.

    The failing case's text is written only if a message shows it: formatting the inputs and
    values costs more than most calls, and a blank notebook fails every case."""
    run = call_quietly(student, case.args, exercise.params)  # on copies: case.args stay as drawn

    def with_inputs(detail: str) -> Callable[[], str]:
        return lambda: f"{inputs_text(exercise, case)}\n{detail}"

    if run.error is not None:
        described = describe_error(run.error)
        return Failing(index, case, expected, None, with_inputs(described)), run.noise, described
    if run.modified:
        modified = (
            f"Your function modified its input {', '.join(run.modified)} in place; work on "
            "a copy (e.g. np.array(x, dtype=float)) instead."
        )
        return Failing(index, case, expected, None, with_inputs(modified)), run.noise, modified
    try:
        value, trouble = convert(exercise.output, run.result)
        if trouble is None:
            trouble = membership(exercise.output, value)
            if trouble is None and is_right(exercise, case, expected, value):
                return None
    except Exception as exc:  # a value that breaks conversion or comparison is a wrong value
        unreadable = _unreadable(exc)
        return Failing(index, case, expected, None, with_inputs(unreadable)), run.noise, unreadable
    received = run.result if value is None else value

    def wrong_value() -> str:
        try:
            inputs = inputs_text(exercise, case)
            if exercise.output.kind == "choice":
                return wrong_choice_text(inputs, received, trouble)
            return wrong_value_text(inputs, expected, received, trouble)
        except Exception as exc:  # a value that cannot even be shown
            return with_inputs(_unreadable(exc))()

    return Failing(index, case, expected, value, wrong_value), run.noise, trouble


def _unreadable(exc: Exception) -> str:
    return f"Your result could not be read as an answer ({type(exc).__name__}: {exc})."
