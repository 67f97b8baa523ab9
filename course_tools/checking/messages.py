"""How the checks word what they found: inputs and values rendered compactly, exceptions and
odd results described in plain words, and the message of a failing part."""

from __future__ import annotations

import math
from collections.abc import Sequence
from numbers import Integral
from typing import Any

import numpy as np

from .model import Case, Exercise, Mistake, Output

#: How a failing part's message names its likely mistake: ``MISTAKE: text`` (with a count in
#: parentheses before the colon when several cases fail), or, when the cases cannot tell
#: several apart, ``MISTAKES:`` followed by one ``- text`` line each (:func:`part_message`
#: writes them, :func:`mistakes_named_in` reads them back).
MISTAKE = "likely mistake"
MISTAKES = "likely mistake, one of these (the cases cannot tell)"


#: What a wrong choice says instead of the expected option (see :func:`wrong_choice_text`).
CHOICE_WITHHELD = (
    "(wrong for this item; a choice's feedback names the misconception, never the answer)"
)

#: What a case says of a function that is still the exercise's stub.
NOT_IMPLEMENTED = (
    "Your function raised NotImplementedError: replace `raise NotImplementedError()` "
    "with your code."
)


def describe_error(exc: BaseException) -> str:
    if isinstance(exc, NotImplementedError):
        return NOT_IMPLEMENTED
    return f"Your function raised {type(exc).__name__}: {exc}"


def options(out: Output) -> str:
    return ", ".join(repr(o) for o in out.options)


def group_name(group: str) -> str:
    return {"SO3": "SO(3)", "SE3": "SE(3)"}[group]


def shape_hint(want: tuple[int, ...], got: tuple[int, ...]) -> str:
    if len(got) == 2 and 1 in got and math.prod(got) == math.prod(want) and len(want) == 1:
        return " (a column or row vector: return a flat array, e.g. with .ravel())"
    return ""


def short(x: Any) -> str:
    """A one-line description of any value, at most 120 characters."""
    text = repr(x)
    if isinstance(x, np.ndarray):
        text = f"an array of shape {x.shape} and dtype {x.dtype}"
    elif not isinstance(x, (int, float, bool, str, type(None))):
        text = f"{type(x).__name__} {text}"
    return text if len(text) <= 120 else text[:117] + "..."


def format_value(x: Any, indent: int = 10) -> str:
    """A compact, readable rendering of an input or a result."""
    if isinstance(x, (bool, np.bool_)):
        return str(bool(x))
    if isinstance(x, str):
        return short(x)
    if isinstance(x, (Integral, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        return number(float(x))
    if isinstance(x, (list, tuple)) and all(isinstance(e, (int, np.integer)) for e in x):
        return repr([int(e) for e in x]) if isinstance(x, list) else repr(tuple(int(e) for e in x))
    if isinstance(x, (list, tuple, np.ndarray)):
        try:
            a = np.asarray(x, dtype=np.float64)
        except (TypeError, ValueError):
            return short(x)
        if a.ndim == 0:
            return number(float(a))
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
    return short(x)


def hidden_difference(expected: Any, received: Any) -> str:
    """Where two values that print alike differ: the entry that differs most, in full digits."""
    try:
        e = np.asarray(expected, dtype=np.float64)
        r = np.asarray(received, dtype=np.float64).reshape(e.shape)
    except (TypeError, ValueError):
        return "(they print alike but differ: compare their types)"
    gap = np.abs(r - e)
    if not np.isfinite(gap).all() or gap.max() == 0:
        return "(they print alike but differ: compare their types)"
    at = np.unravel_index(int(np.argmax(gap)), gap.shape)
    where = f" at [{', '.join(map(str, at))}]" if at else ""
    return (
        f"(they differ beyond the digits shown: the largest difference is {gap[at]:.2e}{where},"
        f" expected {float(e[at])!r}, received {float(r[at])!r})"
    )


def number(v: float) -> str:
    if v == 0:
        return "0"
    if abs(v) < 1e-4 or abs(v) >= 1e6:
        return f"{v:.3e}"
    return f"{v:.6g}"


def inputs_text(exercise: Exercise, case: Case) -> str:
    """The case's arguments, one per line, by the names of the student's parameters."""
    pairs = [
        f"  {p} = {format_value(a, indent=len(p) + 5)}" for p, a in zip(exercise.params, case.args)
    ]
    return "input:\n" + "\n".join(pairs)


def wrong_value_text(inputs: str, expected: Any, received: Any, trouble: str | None) -> str:
    shown = format_value(expected), format_value(received)
    lines = [inputs, f"expected: {shown[0]}", f"received: {shown[1]}"]
    if shown[0] == shown[1]:
        lines.append(hidden_difference(expected, received))
    if trouble:
        lines.append(trouble)
    return "\n".join(lines)


def wrong_choice_text(inputs: str, received: Any, trouble: str | None) -> str:
    """A wrong choice: the item and the received option, never the expected one. With a few
    options per item, showing the answer lets a student who returns constants read off every
    answer in a handful of runs; the named misconception is what teaches."""
    if trouble:
        return f"{inputs}\nreceived: {format_value(received)}\n{trouble}"
    return f"{inputs}\nreceived: {format_value(received)} {CHOICE_WITHHELD}"


def part_message(
    exercise: Exercise,
    part: str,
    cases: int,
    failing: int,
    shown: tuple[int, Case, str],
    mistakes: Sequence[Mistake],
    explained: int,
) -> tuple[str, str | None]:
    """The message of a failing part and the named mistake's text (None when none is named).

    ``shown`` is the index, the case and the failure text of the case the message details;
    ``explained`` how many failing cases the named mistakes explain.
    """
    index, case, text = shown
    note = f" ({case.note})" if case.note else ""
    lines = [
        f"{exercise.signature} fails {failing} of {cases} {part} cases; case {index + 1}{note}:",
        text,
    ]
    if not mistakes:
        return "\n".join(lines), None
    it = "it explains" if len(mistakes) == 1 else "each explains"
    also = f" ({it} {explained} of the {failing} failing cases)" if failing > 1 else ""
    if len(mistakes) == 1:
        named = mistakes[0].description
        lines.append(f"{MISTAKE}{also}: {named}")
    else:
        named = "\n".join(f"- {m.description}" for m in mistakes)
        lines.append(f"{MISTAKES}{also}:")
        lines.append(named)
    return "\n".join(lines), named


def mistakes_named_in(message: str) -> list[str]:
    """The texts of the mistakes a message of :func:`part_message` names, in order ([] when it
    names none). The message also holds what the student's code printed or raised, which may
    imitate these lines: a caller that must not be fooled keeps only the texts of the
    exercise's own mistakes."""
    lines = message.splitlines()
    found = []
    for i, line in enumerate(lines):
        head, colon, text = line.partition(":")
        counted = head.endswith(")") and " (" in head
        if colon and (head == MISTAKES or (counted and head.startswith(MISTAKES + " ("))):
            for item in lines[i + 1 :]:
                if not item.startswith("- "):
                    break
                found.append(item[2:].strip())
        elif (
            colon
            and text.strip()
            and (head == MISTAKE or (counted and head.startswith(MISTAKE + " (")))
        ):
            found.append(text.strip())
    return found
