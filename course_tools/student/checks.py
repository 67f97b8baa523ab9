"""The visible test cells' check: ``check("rodrigues", rodrigues, "example")``.

It runs the student's function on the worked example of the instructions, from the data the
release carries beside the notebook (:data:`~course_tools.checking.example_data.FILE`: the
example's inputs and expected values, and what each declared mistake gives there), and prints
one line when every case passes, or raises :class:`~course_tools.checking.parts.CheckFailed` (an
``AssertionError``) whose message shows the input, the expected (not for a choice: a few tries
would find it) and the received value and names the likely mistake. The student's environment
needs nothing else: no declaration, no reference solution, no hidden case. The hidden parts
(textbook, random, edge and robustness cases) are the grader's
(:mod:`course_tools.grading.checks`); in a graded notebook every verdict is the judge's.

Checks are deterministic, never write to stderr (warnings of the student's code are captured and
shown in the failure message) and never modify the student's inputs.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from ..checking.example_data import FILE, FORMAT, released
from ..checking.parts import CheckFailed, check_part

__all__ = ["CheckFailed", "check"]


def _entries(folder: Path) -> dict:
    path = folder / FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise FileNotFoundError(
            f"{FILE} is missing from {folder}: the worked examples' data of this assignment. "
            "Keep the notebook in the folder it was released in, with that file beside it "
            "(fetch the assignment again, or copy the file back from the release)."
        ) from None
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path} cannot be read ({exc}): fetch the assignment again") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ValueError(f"{path} is not a format {FORMAT} file of worked examples")
    return data["exercises"]


def check(name: str, student: Callable, part: str = "example") -> None:
    """Check the student's function ``student`` on the worked example of the exercise ``name``
    (data from the notebook's folder, the working directory); print a pass or raise
    :class:`CheckFailed`."""
    __tracebackhide__ = True  # IPython leaves the grader's frames out of the traceback
    if part != "example":
        raise ValueError(
            f"part must be 'example' (the visible test); got {part!r}: the hidden parts are "
            "checked by the grader (course_tools.grading.checks)"
        )
    entries = _entries(Path.cwd())
    if name not in entries:
        raise ValueError(f"name must be an exercise, one of {sorted(entries)}; got {name!r}")
    result = check_part(released(name, entries[name]), student, part)
    if not result.passed:
        raise CheckFailed.of(result).with_traceback(None)
    print(result.summary)
