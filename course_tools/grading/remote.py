"""The student's function as a check sees it (:class:`RemoteFunction`), and the plain values
that come back from the student's process (:func:`decode`): numbers, strings, lists, float
arrays; anything else is a :class:`Foreign` placeholder that no check accepts.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from . import sandbox
from .session import RunnerDied, Session

#: Integers from the student's process at least this large are not numbers any answer needs
#: (the runner sends larger ones as floats): refused, so that no conversion overflows.
LARGEST_INT = 2**63


def decode(x: Any, depth: int = 0) -> Any:
    """Plain values from the runner's JSON: numbers, strings, lists, float arrays. Anything
    else becomes a :class:`Foreign` placeholder, which no check accepts."""
    if depth > 20:
        return Foreign("a value nested too deeply")
    if isinstance(x, int) and not isinstance(x, bool) and abs(x) >= LARGEST_INT:
        return Foreign("an integer too large to be a number here")
    if x is None or isinstance(x, (bool, int, float, str)):
        return x
    if isinstance(x, list):
        return [decode(e, depth + 1) for e in x]
    if isinstance(x, dict):
        if "__ndarray__" in x:
            data = decode(x["__ndarray__"], depth + 1)
            try:
                array = np.array(data)
            except (ValueError, TypeError):
                return Foreign("an array of odd values")
            if array.dtype.kind not in "biufc":
                return Foreign(f"an array of {array.dtype}")
            return array
        if "__tuple__" in x:
            return tuple(decode(e, depth + 1) for e in x["__tuple__"])
        if "__float__" in x:
            return float(x["__float__"]) if x["__float__"] in ("nan", "inf", "-inf") else None
        if "__complex__" in x:
            parts = [decode(e, depth + 1) for e in x["__complex__"]]
            return complex(*parts) if all(isinstance(p, float | int) for p in parts) else None
        if "__object__" in x:
            return Foreign(f"a {str(x['__object__'])[:40]} object")
    return Foreign("a value the judge cannot read")


class Foreign:
    """A value the student's process returned that is not plain data."""

    def __init__(self, what: str):
        self.what = what

    def __repr__(self) -> str:
        return self.what


class RemoteFunction:
    """The student's function as the exercise's check sees it: a call sends the arguments to
    the student's process and returns the plain value that comes back (or raises what was
    raised there, by name). Changes the student's code made to its arguments are made to the
    check's copies too, so that the check reports them."""

    def __init__(self, session: Session, name: str):
        self.session, self.name = session, name

    def send_ahead(self, calls: list[tuple]) -> None:
        """The calls about to be made, in order (:meth:`.Session.send_ahead`)."""
        self.session.send_ahead(self.name, calls)

    def __call__(self, *args):
        try:
            reply = self.session.call(self.name, args)
        except RunnerDied as died:
            raise StudentProcessError(str(died)) from None
        if reply.get("missing"):
            skipped = self.session.skipped.get(f"{self.name}-solution")
            if skipped:
                how = skipped.removeprefix("your code ")
                raise MissingFunction(
                    f"the cell that defines {self.name} {how}, so it was left "
                    "out and the function is missing"
                )
            found = reply.get("candidates") or []
            hint = f" (found {', '.join(map(str, found))})" if found else ""
            raise MissingFunction(f"no function named {self.name}{hint} in your notebook")
        for note in filter(None, str(reply.get("noise") or "").split("; ")):
            warnings.warn(note, StudentWarning, stacklevel=1)
        error = reply.get("error")
        if isinstance(error, dict):
            raise _student_exception(str(error.get("type")), str(error.get("message")))
        for mine, after in zip(args, reply.get("after") or [], strict=False):
            _copy_back(mine, decode(after))
        return decode(reply.get("result"))


class StudentProcessError(Exception):
    """The student's process hung or ended."""


class MissingFunction(Exception):
    """The notebook defines no function of the exercise's name."""


class StudentWarning(UserWarning):
    """A warning (or stderr output) of the student's code, passed on from its process."""


def _student_exception(type_name: str, message: str) -> BaseException:
    if type_name == "NotImplementedError":
        return NotImplementedError(message)
    if type_name == "MemoryError":
        return StudentProcessError(
            f"ran out of memory (the limit is {sandbox.MEMORY_LIMIT // 1024**3} GiB)"
        )
    name = type_name if type_name.isidentifier() else "Exception"
    return type(name, (Exception,), {})(message)


def _copy_back(mine, after) -> None:
    """Make the check's argument ``mine`` what the student's call left of it."""
    if isinstance(mine, np.ndarray):
        try:
            changed = np.asarray(after, dtype=mine.dtype)
            if changed.shape == mine.shape and not np.array_equal(changed, mine, equal_nan=True):
                mine[...] = changed
        except (TypeError, ValueError):
            mine[...] = np.nan if mine.dtype.kind == "f" else mine
    elif isinstance(mine, list) and mine != after:
        mine[:] = after if isinstance(after, list) else [after]
