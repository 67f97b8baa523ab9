"""Comparing a student's result with the expected one, by value.

:func:`convert` turns a result into a comparable value (an int, a numpy integer or an integral
float are all a count; a nested list of the right shape is an array) or says what is wrong with
it; :func:`membership` checks SO(3) or SE(3) where the exercise asks for it; :func:`comparator`
is the one equality of an exercise, shared by grading and by the naming of mistakes.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from numbers import Real
from typing import Any

import numpy as np

from modernrobotics_lib import TOLERANCE

from .messages import format_value, group_name, options, shape_hint, short
from .model import ATOL, RTOL, Case, Exercise, Output

#: A count (Grübler's dof) is a whole number: any float within this of it is that number.
COUNT_TOL = 1e-9
#: The last row of a returned transform must be (0, 0, 0, 1) to within this: it is assembled
#: from exact zeros and ones, so anything larger is a wrong row, not rounding.
LAST_ROW_TOL = 1e-9


def convert(out: Output, result: Any) -> tuple[Any, str | None]:
    """The result as a comparable value, or (None, what is wrong with it)."""
    if result is None:
        return None, "Your function returned None: did you forget the `return` statement?"
    if out.kind == "bool":
        if isinstance(result, (bool, np.bool_)) or (
            isinstance(result, np.ndarray) and result.shape == () and result.dtype == bool
        ):
            return bool(result), None
        return None, f"Expected True or False; received {short(result)}."
    if out.kind == "choice":
        if not isinstance(result, str):
            return None, f"Expected one of the strings {options(out)}; received {short(result)}."
        if result not in out.options:
            return None, f"Expected one of the strings {options(out)}, exactly as spelled there."
        return result, None
    if out.kind in ("count", "number"):
        return _convert_number(out, result)
    return _convert_array(out, result)


def _convert_number(out: Output, result: Any) -> tuple[Any, str | None]:
    if isinstance(result, np.ndarray) and result.shape == ():
        result = result[()]
    if isinstance(result, (bool, np.bool_)) or not isinstance(result, Real):
        return None, f"Expected a number; received {short(result)}."
    number = float(result)
    if not math.isfinite(number):
        return None, "Expected a finite number."
    if out.kind == "count" and abs(number - round(number)) >= COUNT_TOL:
        return number, f"A count is a whole number; received {number:g}."
    return number, None


def _convert_array(out: Output, result: Any) -> tuple[Any, str | None]:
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
            f"Expected an array of numbers of shape {out.shape}; received {short(result)}."
        )
    if value.shape != out.shape:
        return None, (
            f"Expected shape {out.shape}; received shape {value.shape}"
            f"{shape_hint(out.shape, value.shape)}."
        )
    if not np.isfinite(value).all():
        return value, (
            "Your result contains NaN or inf: a division by zero "
            "(by θ, sin θ or a norm that is 0 here)?"
        )
    return value, None


def membership(out: Output, value: np.ndarray) -> str | None:
    """What keeps ``value`` out of the group the exercise asks for, or None."""
    if out.group is None:
        return None
    R = value[:3, :3]
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if err > TOLERANCE:
        return f"Your result is not in {group_name(out.group)}: R^T R differs from I by {err:.1e}."
    if np.linalg.det(R) < 0:
        return f"Your result is not in {group_name(out.group)}: det R = -1 (a reflection)."
    if out.group == "SE3" and not np.allclose(value[3], [0, 0, 0, 1], atol=LAST_ROW_TOL):
        return (
            f"Your result is not in SE(3): its last row is "
            f"{format_value(value[3])}, not [0, 0, 0, 1]."
        )
    return None


def comparator(exercise: Exercise) -> Callable[[Any, Any], bool]:
    """The exercise's equality of two values: its ``equivalent`` for arrays where it declares
    one, else equality by value within its tolerances."""
    if exercise.equivalent is not None:
        return functools.partial(_equivalent, exercise.equivalent)
    return functools.partial(same_value, exercise.output, atol=exercise.atol, rtol=exercise.rtol)


def is_right(exercise: Exercise, case: Case, expected: Any, value: Any) -> bool:
    """Whether ``value`` is a right answer to ``case``: the exercise's ``accept`` where it
    declares one (several answers are right), else its :func:`comparator`."""
    if exercise.accept is not None:
        return bool(exercise.accept(case, expected, value))
    return comparator(exercise)(expected, value)


def same_value(out: Output, a: Any, b: Any, atol: float = ATOL, rtol: float = RTOL) -> bool:
    if a is None or b is None:
        return False
    if out.kind == "bool":
        return bool(a) == bool(b) and isinstance(b, (bool, np.bool_))
    if out.kind == "choice":
        return isinstance(a, str) and isinstance(b, str) and a == b
    try:
        if out.kind == "count":
            return abs(float(a) - float(b)) < COUNT_TOL
        if out.kind == "number":
            return bool(np.isclose(float(b), float(a), rtol=rtol, atol=atol))
        x = np.asarray(a, dtype=np.float64)
        y = np.asarray(b, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    return x.shape == y.shape and bool(np.allclose(x, y, rtol=rtol, atol=atol))


def _equivalent(equivalent: Callable[[np.ndarray, np.ndarray], bool], a: Any, b: Any) -> bool:
    try:
        x = np.asarray(a, dtype=np.float64)
        y = np.asarray(b, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    return x.shape == y.shape and bool(equivalent(x, y))
