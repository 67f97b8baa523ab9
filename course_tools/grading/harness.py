"""The machinery shared by every grading check: run the student's function on a list of cases,
compare with the reference by value, and explain a failure.

A check (see :class:`Exercise`) runs the student's function on the cases of one *part*
(``"example"``, ``"basic"``, ``"random"``, ``"edge"``). For each case it

1. calls the student's function on private copies of the inputs, with every warning and every
   write to ``sys.stderr`` captured (nbgrader scores a cell that writes to stderr zero), and any
   exception turned into a failure;
2. checks that the inputs were not modified in place;
3. converts the result by value (an int, a numpy integer or an integral float are all a count; a
   nested list of the right shape is an array) and checks its shape, finiteness and, where it
   applies, membership of SO(3) or SE(3);
4. compares it with the reference.

A part with a failing case raises :class:`CheckFailed` (an ``AssertionError``) whose message
starts with a failing case: its input, the expected and the received value. It names a likely
mistake only when one of the exercise's known wrong formulas reproduces the received value on
more than half of the part's failing cases, and then shows a case that mistake explains; a
mistake that does not give the received value on the case shown is never named. The grader's own
frames are hidden from the traceback a notebook shows (``__tracebackhide__``, which IPython
honours). Nothing is printed to stderr.
"""

from __future__ import annotations

import contextlib
import copy
import functools
import hashlib
import inspect
import io
import math
import textwrap
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from numbers import Integral, Real
from pathlib import Path
from types import MappingProxyType, TracebackType
from typing import Any

import numpy as np

from modernrobotics_lib import TOLERANCE

#: Default absolute tolerance of the comparison with the reference: far above the rounding of
#: any correct formula (about 1e-15 here, 1e-12 for translations of 1e3) and far below the
#: smallest effect of a real mistake the cases provoke (1e-4 and up).
ATOL = 1e-7
#: Default relative tolerance (matters only for large entries, e.g. translations of a few metres).
RTOL = 1e-7
#: A count (Grübler's dof) is a whole number: any float within this of it is that number.
COUNT_TOL = 1e-9
#: The last row of a returned transform must be (0, 0, 0, 1) to within this: it is assembled
#: from exact zeros and ones, so anything larger is a wrong row, not rounding.
LAST_ROW_TOL = 1e-9


class CheckFailed(AssertionError):
    """A student's function gave a wrong result (or none) on a grading case.

    Besides the message, it tells the tests and the benchmark what it said: ``mistake`` is the
    description of the named likely mistake (None when none is named), ``diagnosis`` what was
    wrong with the result itself on the case shown (None returned, a wrong shape, an exception,
    a modified input, ...; None when the result was just a wrong value).
    """

    def __init__(self, message: str, mistake: str | None = None, diagnosis: str | None = None):
        super().__init__(message)
        self.mistake = mistake
        self.diagnosis = diagnosis

    def _render_traceback_(self) -> list[str]:
        """The traceback IPython shows (it calls this hook): the notebook's own frames, none of
        the grader's, then the message. IPython's ``__tracebackhide__`` alone would still show
        the frame that raised."""
        __tracebackhide__ = True
        try:
            from IPython import get_ipython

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


@dataclass(frozen=True)
class Case:
    """One input of a check: positional arguments and a short note shown on failure."""

    args: tuple
    note: str = ""


@dataclass(frozen=True)
class Mistake:
    """A known wrong formula, with the same signature as the student's function (or, with
    ``of_expected``, a function of the expected result, for generic mistakes)."""

    description: str
    formula: Callable[..., Any]
    of_expected: bool = False


@dataclass(frozen=True)
class Output:
    """What a function must return.

    kind: ``"count"`` (a whole number), ``"number"`` (a real number), ``"bool"``, ``"choice"``
    (one of the strings ``options``) or ``"array"`` (of ``shape``).
    group: ``"SO3"`` or ``"SE3"`` when the array must be a rotation or a rigid transform.
    """

    kind: str
    shape: tuple[int, ...] = ()
    group: str | None = None
    options: tuple[str, ...] = ()


COUNT = Output("count")
NUMBER = Output("number")
BOOL = Output("bool")


def array(*shape: int, group: str | None = None) -> Output:
    return Output("array", tuple(shape), group)


def choice(*options: str) -> Output:
    """One of the strings ``options``, exactly."""
    return Output("choice", options=tuple(options))


#: The parts of every exercise, in the order of their graded cells, with their default points.
PARTS = ("example", "basic", "random", "edge")
POINTS = MappingProxyType({"example": 1, "basic": 1, "random": 2, "edge": 2})
#: What the cases of a part cover, as the hidden-test cells say (the edge part says its own).
PART_TEXT = MappingProxyType(
    {"example": "the worked example", "basic": "textbook cases", "random": "seeded random cases"}
)


def seed_from(text: str) -> int:
    """A 64-bit seed for numpy's generator, the same for the same text on every machine."""
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "big")


def public_seed(name: str, part: str) -> int:
    """The seed of the cases everyone can reproduce (the visible test, the self-check): one per
    exercise and part. Graded cases may come from a seed of their own (see ``seed=``)."""
    return seed_from(f"{name}/{part}")


@dataclass(frozen=True)
class Exercise:
    """One autograded task, declared once; the notebooks, the checks and the bank are derived.

    ``solution`` is the reference solution as a real function: its name and parameters are the
    ones the student writes, and its source (with the ``### BEGIN/END SOLUTION`` lines nbgrader
    strips from the release) is the instructor's solution cell. ``reference`` gives the
    expected values (the library). ``cases`` maps each of :data:`PARTS` to a function
    ``(rng) -> cases``: fixed parts ignore the numpy Generator ``rng``, random ones draw from
    it and from nothing else, so that a seed decides the cases (see :func:`public_seed`).
    ``accept(case, expected, received)`` replaces the plain comparison when several answers
    are right (``compared`` then says, for the instructions, how results are compared);
    ``equivalent(a, b)``, for arrays, is an equivalence (angles equal up to 2π) that replaces
    the plain comparison both in grading and in recognising a known mistake;
    ``atol``/``rtol`` are the comparison's tolerances, ``tolerance`` the one the instructions
    state to the student (filled in where they say ``{{tolerance}}``). Where the instructions
    say ``{{accepted}}``, :meth:`accepted_text` states what is accepted (types, shapes, the
    comparison's tolerance, inputs left alone, the tools needed), derived from ``output``.
    """

    solution: Callable[..., Any]
    instructions: str
    reference: Callable[..., Any]
    output: Output
    cases: Mapping[str, Callable[[], Sequence[Case]]]
    edge_text: str
    mistakes: Sequence[Mistake] = ()
    accept: Callable[[Case, Any, Any], bool] | None = None
    points: Mapping[str, int] = field(default_factory=lambda: POINTS)
    tolerance: float | None = None
    atol: float = ATOL
    rtol: float = RTOL
    compared: str | None = None
    equivalent: Callable[[np.ndarray, np.ndarray], bool] | None = None

    def __post_init__(self):
        if (
            not self.points
            or tuple(self.cases) != tuple(self.points)
            or tuple(self.points) != tuple(p for p in PARTS if p in self.points)
        ):
            raise ValueError(
                f"{self.name}: cases and points must name the same parts, some of {PARTS} in "
                f"order; got {tuple(self.cases)} and {tuple(self.points)}"
            )
        if "{{tolerance}}" in self.instructions and self.tolerance is None:
            raise ValueError(f"{self.name}: the instructions state a tolerance; declare it")

    @property
    def name(self) -> str:
        return self.solution.__name__

    @property
    def params(self) -> tuple[str, ...]:
        return tuple(inspect.signature(self.solution).parameters)

    @property
    def signature(self) -> str:
        return f"{self.name}({', '.join(self.params)})"

    @property
    def parts(self) -> tuple[str, ...]:
        """The graded parts, in order: all of :data:`PARTS`, or some of them (a task whose
        answer is one number has no visible example, which would give the answer away)."""
        return tuple(self.points)

    @property
    def max_score(self) -> int:
        return sum(self.points.values())

    def part_text(self, part: str) -> str:
        return f"edge cases: {self.edge_text}" if part == "edge" else PART_TEXT[part]

    def solution_source(self) -> str:
        """The solution function's source, as the instructor's notebook shows it."""
        return textwrap.dedent(inspect.getsource(self.solution)).strip("\n")

    def accepted_text(self) -> str:
        """What the checks accept, as the instructions state it: the types and shape of the
        result, how it is compared, that inputs stay unmodified, and what may be used."""
        out = self.output
        tol = _tolerance_text(self.atol, self.rtol)
        if out.kind == "count":
            what = (
                "Return a whole number: an `int`, a numpy integer, or a float with an integral "
                "value (`3`, `np.int64(3)` and `3.0` are all accepted; `True` is not a number "
                "here)."
            )
        elif out.kind == "number":
            what = (
                "Return a real number: an `int`, a `float` or a numpy scalar (a 0-d array is "
                f"also accepted). It must match the expected value to within {tol}."
            )
        elif out.kind == "bool":
            what = (
                "Return `True` or `False`: a Python `bool` or a numpy bool (`np.bool_`, what a "
                "numpy comparison gives) are both accepted; `0`, `1` or a string are not."
            )
        elif out.kind == "choice":
            listed = ", ".join(f'`"{o}"`' for o in out.options)
            what = f"Return exactly one of the strings {listed} (spelled as shown)."
        else:
            shape = ", ".join(map(str, out.shape)) + ("," if len(out.shape) == 1 else "")
            also = (
                f"a list or tuple of {out.shape[0]} numbers"
                if len(out.shape) == 1
                else "a list or tuple of that shape (nested: one inner list per row)"
            )
            what = (
                f"Return a numpy array of shape ({shape}); {also} is accepted too. Each entry "
                f"must match the expected one to within {tol}."
            )
        if self.compared is not None:
            what += " " + self.compared
        return (
            f"**What is accepted.** {what}\n\n**What you may use.** numpy and Python's `math` "
            "are all you need. scipy is allowed too (the checks judge only the values you "
            "return), but nothing here needs it. Do not modify the inputs: the checks give your "
            "function copies and fail it if it changes one in place (`x = np.array(x, "
            "dtype=float)` makes a copy you may change)."
        )

    def instructions_text(self) -> str:
        """The instructions, with the stated tolerance and what is accepted filled in."""
        text = self.instructions.strip("\n")
        if "{{accepted}}" in text:
            text = text.replace("{{accepted}}", self.accepted_text())
        if self.tolerance is not None:
            text = text.replace("{{tolerance}}", latex_number(self.tolerance))
            text += (
                "\n\nThe setup cell at the top of the notebook defines this tolerance as "
                "`TOLERANCE`: use the name."
            )
        return text

    def cases_of(self, part: str, seed: int | None = None) -> list[Case]:
        """The cases of ``part``, drawn from ``seed`` (default: the public seed of the part)."""
        if part not in self.cases:
            raise ValueError(
                f"part must be one of {', '.join(map(repr, self.parts))}; got {part!r}"
            )
        rng = np.random.default_rng(public_seed(self.name, part) if seed is None else seed)
        return list(self.cases[part](rng))

    def check(self, student: Callable[..., Any], part: str, seed: int | None = None) -> None:
        """Run every case of ``part`` (drawn from ``seed``, default the public one); raise
        :class:`CheckFailed` if any is wrong.

        The message details a failing case and names the likely mistake when a known one
        explains most failing cases of the part (see :meth:`_name`).
        """
        __tracebackhide__ = True  # IPython leaves the grader's frames out of the traceback
        if not callable(student):
            raise CheckFailed(
                f"{self.name} must be a function {self.signature}; got {_short(student)}",
                diagnosis="not a function",
            )
        with warnings.catch_warnings():
            # The grader's own conversions of odd results (complex, ragged, ...) stay silent;
            # the student's warnings are recorded separately by call_quietly.
            warnings.simplefilter("ignore")
            failed = self._check(student, part, seed)
        if failed is not None:
            raise failed.with_traceback(None)

    def _check(
        self, student: Callable[..., Any], part: str, seed: int | None
    ) -> CheckFailed | None:
        """The failure of ``part`` (not raised), or None when every case passes."""
        cases = self.cases_of(part, seed)
        failures, passed = [], []
        for index, case in enumerate(cases):
            expected = self.reference(*copy.deepcopy(case.args))
            failure = self._failure(student, case, expected)
            if failure is not None:
                failures.append((index, case, expected, failure))
            else:
                passed.append((case, expected))
        if not failures:
            print(f"{self.name}: all {len(cases)} {part} cases passed")
            return None
        mistakes, explained = self._name(failures, passed)
        index, case, expected, failure = explained[0] if mistakes else failures[0]
        note = f" ({case.note})" if case.note else ""
        lines = [
            (
                f"{self.signature} fails {len(failures)} of {len(cases)} {part} cases; "
                f"case {index + 1}{note}:"
            ),
            failure.text,
        ]
        named = None
        if mistakes:
            it = "it explains" if len(mistakes) == 1 else "each explains"
            also = (
                f" ({it} {len(explained)} of the {len(failures)} failing cases)"
                if len(failures) > 1
                else ""
            )
            if len(mistakes) == 1:
                named = mistakes[0].description
                lines.append(f"likely mistake{also}: {named}")
            else:
                named = "\n".join(f"- {m.description}" for m in mistakes)
                lines.append(f"likely mistake, one of these (the cases cannot tell){also}:")
                lines.append(named)
        return CheckFailed(
            "\n".join(lines) + failure.noise, mistake=named, diagnosis=failure.diagnosis
        )

    def _name(self, failures: list, passed: Sequence = ()) -> tuple[list[Mistake], list]:
        """The known mistakes that explain the failing cases, and the failures they explain.

        A mistake is named only when it reproduces the received value on more than half of
        the failing cases. For a bool, a count or a choice, where wrong formulas often agree by
        chance, of those that explain as many the ones the passing cases contradict least are
        kept (a mistake that would have failed a case the student passed is a worse
        explanation); when several remain (the cases cannot tell them apart, e.g. a heading of
        0 in a swapped sine and cosine), all of them that explain a common case are named
        together. The message shows the first failure they all explain, so a named mistake
        always explains the case shown.
        """
        scored = []
        for mistake in self._candidates():
            explained = [f for f in failures if self._explains(mistake, f[1], f[2], f[3].value)]
            if 2 * len(explained) > len(failures):
                scored.append((mistake, explained))
        if not scored:
            return [], []
        top = max(len(explained) for _, explained in scored)
        tied = [(m, e) for m, e in scored if len(e) == top]
        if len(tied) > 1 and passed and self.output.kind in ("bool", "count", "choice"):
            against = [sum(self._contradicts(m, c, e) for c, e in passed) for m, _ in tied]
            tied = [t for t, n in zip(tied, against) if n == min(against)]
        first, shown = tied[0]
        names, common = [first], [f[0] for f in shown]
        for mistake, explained in tied[1:]:
            together = [i for i in common if i in {f[0] for f in explained}]
            if together:
                names.append(mistake)
                common = together
        return names, [f for f in shown if f[0] in common]

    # -- one case -------------------------------------------------------------------------------

    def _failure(self, student: Callable, case: Case, expected: Any) -> Failure | None:
        """None if the student's result on ``case`` is right, else what is wrong."""
        inputs = self._format_inputs(case)
        run = call_quietly(student, case.args, self.params)
        if run.error is not None:
            described = _describe_error(run.error)
            return Failure(f"{inputs}\n{described}", None, run.noise, described)
        if run.modified:
            modified = (
                f"Your function modified its input {', '.join(run.modified)} in place; work on "
                "a copy (e.g. np.array(x, dtype=float)) instead."
            )
            return Failure(f"{inputs}\n{modified}", None, run.noise, modified)
        value, trouble = self._convert(run.result)
        if trouble is None:
            trouble = self._membership(value)
            if trouble is None and self._right(case, expected, value):
                return None
        shown = _format(run.result if value is None else value)
        lines = [inputs, f"expected: {_format(expected)}", f"received: {shown}"]
        if trouble:
            lines.append(trouble)
        return Failure("\n".join(lines), value, run.noise, trouble)

    def _format_inputs(self, case: Case) -> str:
        pairs = [f"  {p} = {_format(a, indent=len(p) + 5)}" for p, a in zip(self.params, case.args)]
        return "input:\n" + "\n".join(pairs)

    def _convert(self, result: Any) -> tuple[Any, str | None]:
        """The result as a comparable value, or (None, what is wrong with it)."""
        out = self.output
        if result is None:
            return None, "Your function returned None: did you forget the `return` statement?"
        if out.kind == "bool":
            if isinstance(result, (bool, np.bool_)) or (
                isinstance(result, np.ndarray) and result.shape == () and result.dtype == bool
            ):
                return bool(result), None
            return None, f"Expected True or False; received {_short(result)}."
        if out.kind == "choice":
            if not isinstance(result, str):
                return (
                    None,
                    f"Expected one of the strings {_options(out)}; received {_short(result)}.",
                )
            if result not in out.options:
                return (
                    None,
                    f"Expected one of the strings {_options(out)}, exactly as spelled there.",
                )
            return result, None
        if out.kind in ("count", "number"):
            if isinstance(result, np.ndarray) and result.shape == ():
                result = result[()]
            if isinstance(result, (bool, np.bool_)) or not isinstance(result, Real):
                return None, f"Expected a number; received {_short(result)}."
            number = float(result)
            if not math.isfinite(number):
                return None, "Expected a finite number."
            if out.kind == "count" and abs(number - round(number)) >= COUNT_TOL:
                return number, f"A count is a whole number; received {number:g}."
            return number, None
        try:
            value = np.asarray(result)
            if np.iscomplexobj(value):
                if np.abs(value.imag).max(initial=0.0) > ATOL:
                    return None, (
                        "Your result is complex; the answer is real (np.real drops a "
                        "rounding-size imaginary part)."
                    )
                value = value.real
            value = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            return None, (
                f"Expected an array of numbers of shape {out.shape}; received {_short(result)}."
            )
        if value.shape != out.shape:
            return None, (
                f"Expected shape {out.shape}; received shape {value.shape}"
                f"{_shape_hint(out.shape, value.shape)}."
            )
        if not np.isfinite(value).all():
            return value, (
                "Your result contains NaN or inf: a division by zero "
                "(by θ, sin θ or a norm that is 0 here)?"
            )
        return value, None

    def _membership(self, value: np.ndarray) -> str | None:
        group = self.output.group
        if group is None:
            return None
        R = value[:3, :3]
        err = float(np.abs(R.T @ R - np.eye(3)).max())
        if err > TOLERANCE:
            return f"Your result is not in {_group(group)}: R^T R differs from I by {err:.1e}."
        if np.linalg.det(R) < 0:
            return f"Your result is not in {_group(group)}: det R = -1 (a reflection)."
        if group == "SE3":
            bottom = value[3]
            if not np.allclose(bottom, [0, 0, 0, 1], atol=LAST_ROW_TOL):
                return (
                    f"Your result is not in SE(3): its last row is "
                    f"{_format(bottom)}, not [0, 0, 0, 1]."
                )
        return None

    def _right(self, case: Case, expected: Any, value: Any) -> bool:
        if self.accept is not None:
            return bool(self.accept(case, expected, value))
        if self.equivalent is not None:
            return self._equivalent(expected, value)
        return _same_value(self.output, expected, value, self.atol, self.rtol)

    def _candidates(self) -> list[Mistake]:
        """The exercise's known mistakes, then generic ones."""
        generic = []
        if self.output.kind == "array" and len(self.output.shape) == 2:
            generic.append(
                Mistake(
                    "you returned the transpose of the expected matrix",
                    lambda expected: np.asarray(expected, dtype=float).T,
                    True,
                )
            )
        if self.output.kind == "array":
            generic.append(
                Mistake(
                    "the sign of your whole result is flipped",
                    lambda expected: -np.asarray(expected, dtype=float),
                    True,
                )
            )
        return [*self.mistakes, *generic]

    def _explains(self, mistake: Mistake, case: Case, expected: Any, value: Any) -> bool:
        """Whether ``mistake`` gives the received ``value`` on ``case`` (and is wrong there)."""
        if value is None:
            return False
        if mistake.of_expected:
            wrong = mistake.formula(expected)
        else:
            wrong = quiet_value(mistake.formula, case.args)
        if wrong is None:
            return False
        if self.equivalent is not None:
            same = self._equivalent
        else:
            same = functools.partial(_same_value, self.output, atol=self.atol, rtol=self.rtol)
        return same(wrong, value) and not same(wrong, expected)

    def _contradicts(self, mistake: Mistake, case: Case, expected: Any) -> bool:
        """Whether ``mistake`` would have failed ``case``, which the student passed."""
        wrong = mistake.formula(expected) if mistake.of_expected else None
        if not mistake.of_expected:
            wrong = quiet_value(mistake.formula, case.args)
        if wrong is None:
            return True
        if self.equivalent is not None:
            return not self._equivalent(wrong, expected)
        return not _same_value(self.output, wrong, expected, self.atol, self.rtol)

    def _equivalent(self, a: Any, b: Any) -> bool:
        try:
            x = np.asarray(a, dtype=np.float64)
            y = np.asarray(b, dtype=np.float64)
        except (TypeError, ValueError):
            return False
        return x.shape == y.shape and bool(self.equivalent(x, y))


@dataclass
class Failure:
    text: str
    value: Any
    noise: str = ""
    diagnosis: str | None = None


# -- running the student's code quietly ---------------------------------------------------------


@dataclass
class Run:
    result: Any = None
    error: BaseException | None = None
    modified: list[str] = field(default_factory=list)
    noise: str = ""


def call_quietly(func: Callable, args: tuple, names: Sequence[str] | None = None) -> Run:
    """Call ``func`` on a private copy of ``args``: warnings and stderr are captured (and
    summarised in ``noise``), exceptions are returned, never raised, and in-place changes of the
    copies are reported by argument position or name."""
    mine = copy.deepcopy(args)
    pristine = copy.deepcopy(args)
    run = Run()
    stderr = io.StringIO()
    with warnings.catch_warnings(record=True) as caught, contextlib.redirect_stderr(stderr):
        warnings.simplefilter("always")
        with np.errstate(all="warn"):
            try:
                run.result = func(*mine)
            except Exception as exc:
                run.error = exc
    labels = list(names) if names is not None else [f"#{i + 1}" for i in range(len(args))]
    run.modified = [label for label, a, b in zip(labels, mine, pristine) if not _identical(a, b)]
    notes = [f"{w.category.__name__}: {w.message}" for w in caught[:3]]
    if stderr.getvalue().strip():
        notes.append("stderr: " + stderr.getvalue().strip()[:200])
    if notes:
        run.noise = "\n(your function also warned: " + "; ".join(notes) + ")"
    return run


def quiet_value(func: Callable, args: tuple) -> Any:
    """``func(*args)`` with warnings silenced, or None if it raises."""
    run = call_quietly(func, args)
    return None if run.error is not None else run.result


def _identical(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (
            isinstance(a, np.ndarray)
            and isinstance(b, np.ndarray)
            and a.shape == b.shape
            and np.array_equal(a, b, equal_nan=True)
        )
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return (
            type(a) is type(b) and len(a) == len(b) and all(_identical(x, y) for x, y in zip(a, b))
        )
    try:
        return bool(a == b)
    except (TypeError, ValueError):  # e.g. an object whose == gives no truth value
        return False


def _same_value(out: Output, a: Any, b: Any, atol: float = ATOL, rtol: float = RTOL) -> bool:
    if a is None or b is None:
        return False
    if out.kind == "bool":
        return bool(a) == bool(b) and isinstance(b, (bool, np.bool_))
    if out.kind == "choice":
        return isinstance(a, str) and isinstance(b, str) and a == b
    if out.kind == "count":
        try:
            return abs(float(a) - float(b)) < COUNT_TOL
        except (TypeError, ValueError):
            return False
    if out.kind == "number":
        try:
            return bool(np.isclose(float(b), float(a), rtol=rtol, atol=atol))
        except (TypeError, ValueError):
            return False
    try:
        x = np.asarray(a, dtype=np.float64)
        y = np.asarray(b, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    return x.shape == y.shape and bool(np.allclose(x, y, rtol=rtol, atol=atol))


# -- messages -----------------------------------------------------------------------------------


def _describe_error(exc: BaseException) -> str:
    if isinstance(exc, NotImplementedError):
        return (
            "Your function raised NotImplementedError: replace `raise NotImplementedError()` "
            "with your code."
        )
    return f"Your function raised {type(exc).__name__}: {exc}"


def _options(out: Output) -> str:
    return ", ".join(repr(o) for o in out.options)


def _group(group: str) -> str:
    return {"SO3": "SO(3)", "SE3": "SE(3)"}[group]


def _shape_hint(want: tuple[int, ...], got: tuple[int, ...]) -> str:
    if len(got) == 2 and 1 in got and math.prod(got) == math.prod(want) and len(want) == 1:
        return " (a column or row vector: return a flat array, e.g. with .ravel())"
    return ""


def _short(x: Any) -> str:
    text = repr(x)
    if isinstance(x, np.ndarray):
        text = f"an array of shape {x.shape} and dtype {x.dtype}"
    elif not isinstance(x, (int, float, bool, str, type(None))):
        text = f"{type(x).__name__} {text}"
    return text if len(text) <= 120 else text[:117] + "..."


def _format(x: Any, indent: int = 10) -> str:
    """A compact, readable rendering of an input or a result."""
    if isinstance(x, (bool, np.bool_)):
        return str(bool(x))
    if isinstance(x, str):
        return repr(x)
    if isinstance(x, (Integral, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        return _number(float(x))
    if isinstance(x, (list, tuple)) and all(isinstance(e, (int, np.integer)) for e in x):
        return repr([int(e) for e in x]) if isinstance(x, list) else repr(tuple(int(e) for e in x))
    if isinstance(x, (list, tuple, np.ndarray)):
        try:
            a = np.asarray(x, dtype=np.float64)
        except (TypeError, ValueError):
            return _short(x)
        if a.ndim == 0:
            return _number(float(a))
        text = np.array2string(
            a,
            precision=6,
            suppress_small=True,
            separator=", ",
            max_line_width=100,
            floatmode="maxprec",
        )
        if isinstance(x, tuple) and a.ndim == 1:
            text = "(" + text[1:-1] + ")"
        return text.replace("\n", "\n" + " " * indent)
    return _short(x)


def _number(v: float) -> str:
    if v == 0:
        return "0"
    if abs(v) < 1e-4 or abs(v) >= 1e6:
        return f"{v:.3e}"
    return f"{v:.6g}"


def _tolerance_text(atol: float, rtol: float) -> str:
    """|received - expected| <= atol + rtol |expected|, as the instructions state it."""
    a, r = latex_number(atol)[1:-1], latex_number(rtol)[1:-1]
    return rf"${a} + {r}\,|\text{{expected}}|$ (absolute difference)"


def latex_number(x: float) -> str:
    """``1e-06`` as ``$10^{-6}$``, other numbers as they are, in inline math."""
    mantissa, _, exponent = f"{x:.0e}".partition("e")
    if float(mantissa) == 1 and float(f"1e{exponent}") == x:
        return f"$10^{{{int(exponent)}}}$"
    return f"${x:g}$"
