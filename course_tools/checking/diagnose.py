"""Naming the likely mistake behind a failing part.

A mistake is named only when one of the exercise's known wrong formulas (or a generic one: the
transpose, the flipped sign) reproduces the received value on more than half of the part's
failing cases; the message then shows a case that mistake explains, so a named mistake always
explains the case shown. Values are compared with the exercise's one
:func:`~.compare.comparator`, the same equality that grades them.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .calls import quiet_value
from .compare import comparator
from .model import Case, Exercise, Mistake


@dataclass
class Failing:
    """One failing case of a part: its index, the case, the expected and the received value
    (None when there was no value to compare: an exception, a wrong type), and how to write
    its text (:attr:`text`, written once, when a message shows this case)."""

    index: int
    case: Case
    expected: Any
    value: Any
    describe: Callable[[], str]

    @functools.cached_property
    def text(self) -> str:
        return self.describe()


def generic_mistakes(exercise: Exercise) -> list[Mistake]:
    """Mistakes any array exercise can show: a transposed matrix, a flipped sign."""
    out = exercise.output
    generic = []
    if out.kind == "array" and len(out.shape) == 2:
        generic.append(
            Mistake(
                "you returned the transpose of the expected matrix",
                lambda expected: np.asarray(expected, dtype=float).T,
                True,
            )
        )
    if out.kind == "array":
        generic.append(
            Mistake(
                "the sign of your whole result is flipped",
                lambda expected: -np.asarray(expected, dtype=float),
                True,
            )
        )
    return generic


def _wrong_value(mistake: Mistake, case: Case, expected: Any) -> Any:
    """What ``mistake`` gives on ``case`` (None if its formula raises)."""
    if mistake.of_expected:
        return mistake.formula(expected)
    return quiet_value(mistake.formula, case.args)


def explains(
    same: Callable[[Any, Any], bool], mistake: Mistake, case: Case, expected: Any, value: Any
) -> bool:
    """Whether ``mistake`` gives the received ``value`` on ``case`` (and is wrong there)."""
    if value is None:
        return False
    wrong = _wrong_value(mistake, case, expected)
    return wrong is not None and same(wrong, value) and not same(wrong, expected)


def contradicts(
    same: Callable[[Any, Any], bool], mistake: Mistake, case: Case, expected: Any
) -> bool:
    """Whether ``mistake`` would have failed ``case``, which the student passed."""
    wrong = _wrong_value(mistake, case, expected)
    return wrong is None or not same(wrong, expected)


def name_mistakes(
    exercise: Exercise, failures: Sequence[Failing], passed: Sequence[tuple[Case, Any]] = ()
) -> tuple[list[Mistake], list[Failing]]:
    """The known mistakes that explain the failing cases, and the failures they explain.

    A mistake is named only when it reproduces the received value on more than half of the
    failing cases. For a bool, a count or a choice, where wrong formulas often agree by chance,
    of those that explain as many the ones the passing cases contradict least are kept (a
    mistake that would have failed a case the student passed is a worse explanation); when
    several remain (the cases cannot tell them apart, e.g. a heading of 0 in a swapped sine and
    cosine), all of them that explain a common case are named together.
    """
    same = comparator(exercise)
    scored = []
    for mistake in [*exercise.mistakes, *generic_mistakes(exercise)]:
        explained = [f for f in failures if explains(same, mistake, f.case, f.expected, f.value)]
        if 2 * len(explained) > len(failures):
            scored.append((mistake, explained))
    if not scored:
        return [], []
    top = max(len(explained) for _, explained in scored)
    tied = [(m, e) for m, e in scored if len(e) == top]
    if len(tied) > 1 and passed and exercise.output.kind in ("bool", "count", "choice"):
        against = [sum(contradicts(same, m, c, e) for c, e in passed) for m, _ in tied]
        tied = [t for t, n in zip(tied, against) if n == min(against)]
    first, shown = tied[0]
    names, common = [first], [f.index for f in shown]
    for mistake, explained in tied[1:]:
        together = [i for i in common if i in {f.index for f in explained}]
        if together:
            names.append(mistake)
            common = together
    return names, [f for f in shown if f.index in common]
