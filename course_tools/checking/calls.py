"""Calling a student's function quietly: on private copies of its inputs, with its warnings and
its writes to stderr captured (nbgrader scores a cell that writes to stderr zero), its exceptions
returned rather than raised, and in-place changes of its inputs reported."""

from __future__ import annotations

import contextlib
import copy
import io
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass
class Run:
    """What one call gave: its result or its exception, the inputs it modified, its noise."""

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
