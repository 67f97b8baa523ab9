"""The checks that the exercises' test cells call.

A test cell is one short call, ``check("rodrigues", rodrigues, "edge")``: it runs the student's
function on the cases of one part of the exercise declared under that name (see
:mod:`course_tools.exercises`) and returns None, or raises :class:`CheckFailed` (an
``AssertionError``) whose message shows the input, the expected and the received value and
names the likely mistake. Parts, each graded in its own cell for partial credit:

``"example"``  the worked example of the instructions (the visible test)
``"basic"``    fixed textbook cases
``"random"``   seeded random cases
``"edge"``     the cases that matter: θ = 0, tiny θ, θ = π, pure translations, negative counts, ...

Checks are deterministic, never write to stderr (warnings of the student's code are captured and
shown in the failure message) and never modify the student's inputs.
"""

from __future__ import annotations

from collections.abc import Callable

from .harness import PARTS, CheckFailed

__all__ = ["PARTS", "CheckFailed", "check"]


def check(name: str, student: Callable, part: str = "example") -> None:
    """Check the student's function ``student`` against the exercise ``name`` on the cases of
    ``part`` (one of :data:`PARTS`); return None or raise :class:`CheckFailed`."""
    __tracebackhide__ = True  # IPython leaves the grader's frames out of the traceback
    from ..exercises import EXERCISES  # the declarations import this package's harness

    if name not in EXERCISES:
        raise ValueError(f"name must be an exercise, one of {sorted(EXERCISES)}; got {name!r}")
    EXERCISES[name].check(student, part)
