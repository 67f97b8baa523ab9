"""The course's autograded exercises, one module per assignment (section 1.1-1.9).

Each module declares one :class:`Assignment` named ``ASSIGNMENT``, whose exercises
(:class:`~course_tools.checking.model.Exercise`) hold everything about a task: the function
the student writes and its reference solution, the instructions, the points per part, the
cases, the known mistakes and the tolerances. Everything else is derived from these
declarations: the instructor's notebooks in ``solutions/`` (:mod:`course_tools.authoring.build_exercises`),
the checks the test cells call (:func:`course_tools.student.checks.check`), the bank registry of the
tests and the table in docs/exercises.md (both checked by tests). Adding an exercise means adding it to an
assignment's module; a new module here is a new assignment, found by its name.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass

from modernrobotics_lib import TOLERANCE

from ...checking.model import Exercise

#: What every exercise notebook says about how to work in it.
HOW = """
Write your code where it says `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line),
run the cell, then run the test cell below it. Do not copy, delete or rename the test cells:
they are graded. Save the notebook before you submit it.

**What you may use.** numpy, scipy and Python's standard library (`math`, ...). You may call
your own functions from earlier tasks of this notebook. You may not use the course's library
`modernrobotics_lib` (nor its `mr` facade), the book's `modern_robotics`, or the grader
(`course_tools`, `nbgrader`), anywhere in this notebook, not even in a scratch cell: a function
whose notebook does scores 0. Graded code runs in a fresh process without network or files;
each call has 3 seconds.
"""

#: The setup cell of an assignment whose instructions state a tolerance: its solutions use the
#: name ``TOLERANCE``, so the number is stated once (the library's).
SETUP_WITH_TOLERANCE = (
    "import numpy as np\n\n# The tolerance the instructions state: use this name in your code.\n"
    f"TOLERANCE = {TOLERANCE!r}"
)


@dataclass(frozen=True)
class Assignment:
    """One exercise notebook: nbgrader's assignment ``name`` (its section first, e.g.
    ``"1.7-exponential-coordinates"``), the notebook's file stem, its introduction (Markdown,
    followed by :data:`HOW`), the exercises in the order the student meets them, and the
    setup cell that runs before them."""

    name: str
    notebook: str
    intro: str
    exercises: tuple[Exercise, ...]
    setup: str = "import numpy as np"

    @property
    def section(self) -> str:
        return self.name.split("-", 1)[0]

    @property
    def intro_text(self) -> str:
        return self.intro.strip("\n") + "\n" + HOW


def _declared() -> tuple[Assignment, ...]:
    modules = sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))
    found = [importlib.import_module(f"{__name__}.{m}").ASSIGNMENT for m in modules]
    return tuple(sorted(found, key=lambda a: tuple(int(n) for n in a.section.split("."))))


ASSIGNMENTS = _declared()
#: Every exercise by the name of the function the student writes.
EXERCISES: dict[str, Exercise] = {e.name: e for a in ASSIGNMENTS for e in a.exercises}
#: The assignment of every exercise.
ASSIGNMENT_OF: dict[str, Assignment] = {e.name: a for a in ASSIGNMENTS for e in a.exercises}

if len(EXERCISES) != sum(len(a.exercises) for a in ASSIGNMENTS):
    raise ImportError("two exercises share a function name; each name must be unique")
