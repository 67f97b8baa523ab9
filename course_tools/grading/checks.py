"""The check of the hidden test cells: ``check("rodrigues", rodrigues, "edge")``, with the
declarations (the grader's kernel, nbval on ``solutions/``, the self-check of self-study).

It runs the student's function on the cases of one part of the exercise declared under that name
(see :mod:`course_tools.authoring.exercises`): it prints one line when every case passes, or raises
:class:`~course_tools.checking.parts.CheckFailed` (an ``AssertionError``) whose message shows the
input, the expected (not for a choice: a few tries would find it) and the received value and
names the likely mistake. Parts, each graded in its
own cell for partial credit:

``"example"``  the worked example of the instructions (the visible test)
``"basic"``    fixed textbook cases
``"random"``   seeded random cases
``"edge"``     the cases that matter: θ = 0, tiny θ, θ = π, pure translations, negative counts, ...

Checks are deterministic, never write to stderr (warnings of the student's code are captured and
shown in the failure message) and never modify the student's inputs. In a graded notebook the
verdict is the judge's (:mod:`course_tools.grading.judge`), not this cell's.
"""

from __future__ import annotations

from collections.abc import Callable

from ..authoring.exercises import EXERCISES
from ..checking.model import PARTS
from ..checking.parts import CheckFailed, check_part

__all__ = ["PARTS", "CheckFailed", "check"]


def check(name: str, student: Callable, part: str = "example") -> None:
    """Check the student's function ``student`` against the exercise ``name`` on the cases of
    ``part`` (one of :data:`PARTS`); print a pass or raise :class:`CheckFailed`."""
    __tracebackhide__ = True  # IPython leaves the grader's frames out of the traceback
    if name not in EXERCISES:
        raise ValueError(f"name must be an exercise, one of {sorted(EXERCISES)}; got {name!r}")
    result = check_part(EXERCISES[name], student, part)
    if not result.passed:
        raise CheckFailed.of(result).with_traceback(None)
    print(result.summary)
