"""The declaration model of an autograded task: its cases, its known mistakes, what it returns.

An :class:`Exercise` is declared once, in :mod:`course_tools.authoring.exercises`; the notebooks,
the checks and the bank are derived from it. Nothing here runs a student's function: running a part
is :func:`course_tools.checking.parts.check_part`, comparing a result :mod:`.compare`, naming a
mistake :mod:`.diagnose`, and the instruction text the builder writes
:mod:`course_tools.authoring.instructions`.
"""

from __future__ import annotations

import hashlib
import inspect
import textwrap
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

#: Default absolute tolerance of the comparison with the reference: far above the rounding of
#: any correct formula (about 1e-15 here, 1e-12 for translations of 1e3) and far below the
#: smallest effect of a real mistake the cases provoke (1e-4 and up).
ATOL = 1e-7
#: Default relative tolerance (matters only for large entries, e.g. translations of a few metres).
RTOL = 1e-7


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
#: ``edge`` holds the cases that test understanding (θ = 0, θ = π with both axes, a pure
#: translation, a singular chart); ``robust`` the cases that test numerical robustness beyond the
#: book (angles under its 1e-6 shortcut, a few ulp from π): at most 1 point of 6, announced in
#: the task's text, so that an answer written the book's way loses at most that point.
PARTS = ("example", "basic", "random", "edge", "robust")
POINTS = MappingProxyType({"example": 1, "basic": 1, "random": 2, "edge": 2})
#: The points of a task with a robustness part.
POINTS_WITH_ROBUST = MappingProxyType(
    {"example": 1, "basic": 1, "random": 2, "edge": 1, "robust": 1}
)
#: The parts whose cases a class's student gets drawn for them alone (:func:`graded_seed`): the
#: worked example (and the scene it shows) and the textbook cases, each picked from a declared
#: list of equivalent ones (:func:`pick`, :func:`picks`). The shared release, the one self-study
#: uses, shows the first of each list.
PERSONAL_PARTS = ("example", "basic")
#: The parts whose graded cases come from the instructor's secret in a class (see ``seed=``):
#: every part, the personal ones and the random, edge and robustness draws.
SECRET_PARTS = PARTS
#: What the cases of a part cover, as the hidden-test cells say (edge and robust say their own).
PART_TEXT = MappingProxyType(
    {"example": "the worked example", "basic": "textbook cases", "random": "seeded random cases"}
)
#: The kinds of task, and how the notebook labels each: a warm-up transcribes a formula the text
#: shows; a problem asks to derive it, to read a drawn scene, or to choose and know why.
KINDS = MappingProxyType(
    {
        "transcribe": "Warm-up (transcribe): the formula is given; code it.",
        "derive": "Problem (derive, then code): the situation and the definitions are given; "
        "the formula is yours to derive.",
        "scene": "Problem (a scene): the figure and its caption give the frames, lengths and "
        "angles; build what the scene asks for.",
        "choose": "Problem (choose): answer with one of the options; each wrong one reveals a "
        "misconception, which the feedback names.",
    }
)


def seed_from(text: str) -> int:
    """A 64-bit seed for numpy's generator, the same for the same text on every machine."""
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "big")


def graded_seed(secret: str, student: str, assignment: str, name: str, part: str) -> int:
    """The seed of a student's cases in a class: the same secret and student give the same cases.

    The worked examples of an assignment share one seed, so that the tasks of one scene (a camera
    and a gripper, a car on its floor) draw the same scene, which the figure shows."""
    task = "" if part == "example" else name
    return seed_from("\0".join((secret, student, assignment, task, part)))


def pick(rng: np.random.Generator | None, pool: Sequence[Any]) -> Any:
    """One of the equivalent ``pool``: the first in the shared release (``rng`` None), else a
    draw of ``rng`` (a student's own)."""
    return pool[0] if rng is None else pool[int(rng.integers(len(pool)))]


def picks(rng: np.random.Generator | None, pool: Sequence[Any], k: int) -> list:
    """``k`` of the equivalent ``pool``, in the pool's order: its first ``k`` in the shared
    release, a draw of ``rng`` otherwise."""
    if rng is None:
        return list(pool[:k])
    return [pool[i] for i in sorted(rng.choice(len(pool), size=k, replace=False))]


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
    it and from nothing else, so that a seed decides the cases (see :func:`public_seed`); a
    personal part (:data:`PERSONAL_PARTS`) gets None in the shared release and picks its cases
    from declared lists with :func:`pick` and :func:`picks`.
    ``accept(case, expected, received)`` replaces the plain comparison when several answers
    are right (``compared`` then says, for the instructions, how results are compared);
    ``equivalent(a, b)``, for arrays, is an equivalence (angles equal up to 2π) that replaces
    the plain comparison both in grading and in recognising a known mistake;
    ``atol``/``rtol`` are the comparison's tolerances, ``tolerance`` the one the instructions
    state to the student (filled in where they say ``{{tolerance}}``; where they say
    ``{{accepted}}``, the builder states what is accepted, see
    :mod:`course_tools.authoring.instructions`).
    ``robust_text`` says what the ``robust`` part tests (required with that part); ``kind`` is
    one of :data:`KINDS`; ``figure(rng)`` draws the task's scene (a
    :class:`modernrobotics_lib.plotting.PlotResult` or a matplotlib figure) from the numbers its
    cases use, shown where the instructions say ``{{figure}}``; ``listed(cases)`` writes the
    items a choice task lists where its instructions say ``{{items}}``, from the cases of every
    part (by part): a student whose items are drawn from a pool reads their own. ``drawn``
    names the parts that pick their cases from declared lists (:func:`pick`), which get None
    in the shared release: :data:`PERSONAL_PARTS` unless a task draws more (a choice task's
    edge items).
    """

    solution: Callable[..., Any]
    instructions: str
    reference: Callable[..., Any]
    output: Output
    cases: Mapping[str, Callable[[np.random.Generator | None], Sequence[Case]]]
    edge_text: str
    mistakes: Sequence[Mistake] = ()
    accept: Callable[[Case, Any, Any], bool] | None = None
    points: Mapping[str, int] = field(default_factory=lambda: POINTS)
    tolerance: float | None = None
    atol: float = ATOL
    rtol: float = RTOL
    compared: str | None = None
    equivalent: Callable[[np.ndarray, np.ndarray], bool] | None = None
    robust_text: str | None = None
    kind: str = "transcribe"
    figure: Callable[[np.random.Generator | None], Any] | None = None
    listed: Callable[[Mapping[str, Sequence[Case]]], str] | None = None
    drawn: tuple[str, ...] = PERSONAL_PARTS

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
        if ("robust" in self.points) != (self.robust_text is not None):
            raise ValueError(f"{self.name}: a robust part and its robust_text go together")
        if 6 * self.points.get("robust", 0) > self.max_score:
            raise ValueError(
                f"{self.name}: robustness may weigh at most 1 point of 6; got "
                f"{self.points['robust']} of {self.max_score}"
            )
        if self.kind not in KINDS:
            raise ValueError(f"{self.name}: kind must be one of {tuple(KINDS)}; got {self.kind!r}")
        if ("{{figure}}" in self.instructions) != (self.figure is not None):
            raise ValueError(f"{self.name}: a figure and its {{{{figure}}}} place go together")
        if ("{{items}}" in self.instructions) != (self.listed is not None):
            raise ValueError(f"{self.name}: listed items and their {{{{items}}}} place go together")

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
        if part == "edge":
            return f"edge cases: {self.edge_text}"
        if part == "robust":
            return f"numerical robustness beyond the book: {self.robust_text}"
        return PART_TEXT[part]

    def solution_source(self) -> str:
        """The solution function's source, as the instructor's notebook shows it."""
        return textwrap.dedent(inspect.getsource(self.solution)).strip("\n")

    def cases_of(self, part: str, seed: int | None = None) -> list[Case]:
        """The cases of ``part``, drawn from ``seed``; without one, the shared release's (a
        personal part's first picks, the public seed of a random one)."""
        if part not in self.cases:
            raise ValueError(
                f"part must be one of {', '.join(map(repr, self.parts))}; got {part!r}"
            )
        return list(self.cases[part](self.case_rng(part, seed)))

    def figure_of(self, seed: int | None = None) -> Any:
        """The task's figure, drawn for the example's ``seed`` (None: the shared release's)."""
        return self.figure(self.case_rng("example", seed))

    def case_rng(self, part: str, seed: int | None) -> np.random.Generator | None:
        """The generator the cases of ``part`` are drawn from: None for a part of
        :attr:`drawn` in the shared release (:func:`pick` takes the first), else a fresh one
        from ``seed`` or the public seed."""
        if seed is None and part in self.drawn:
            return None
        return np.random.default_rng(public_seed(self.name, part) if seed is None else seed)
