"""Bank entries run straight against the grading checks, without nbgrader (fast).

Shared by tests/test_grading_banks.py and benchmarks/bench_grading.py. An entry runs in the
namespace its notebook gives it: the assignment's setup cell, then the solutions of the
exercises before it (a student may reuse their own earlier functions), then the entry.

The verdict on a wrong entry's names, over the failing parts:

- ``"named"``: some part names a mistake (or diagnoses the result) with the entry's keyword, and
  no part names a mistake without it;
- ``"misnamed"``: some part names a known mistake that is not the entry's (for an entry without
  a keyword: any named mistake);
- ``"unnamed"``: nothing wrong is named, but the keyword is not found either (for an entry without
  a keyword this is the right outcome).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..checking.parts import PartResult, check_part
from .banks import Entry
from .exercises import ASSIGNMENT_OF, EXERCISES


def namespace_for(function: str) -> dict:
    """The globals a solution of ``function`` sees in its notebook, run top to bottom."""
    assignment = ASSIGNMENT_OF[function]
    namespace: dict = {}
    exec(assignment.setup, namespace)
    for exercise in assignment.exercises:
        if exercise.name == function:
            break
        exec(exercise.solution_source(), namespace)
    return namespace


def load(entry: Entry):
    namespace = namespace_for(entry.function)
    exec(compile(entry.source, f"<bank {entry.student}>", "exec"), namespace)
    return namespace[entry.function]


@dataclass
class Graded:
    points: dict[str, int]
    failures: list[PartResult] = field(default_factory=list)

    @property
    def score(self) -> int:
        return sum(self.points.values())

    @property
    def messages(self) -> list[str]:
        return [f.message for f in self.failures]


def grade(entry: Entry) -> Graded:
    """Points per part and the failures, as the notebook's graded cells would give them."""
    func = load(entry)
    exercise = EXERCISES[entry.function]
    graded = Graded({})
    for part in exercise.parts:
        result = check_part(exercise, func, part)
        graded.points[part] = exercise.points[part] if result.passed else 0
        if not result.passed:
            graded.failures.append(result)
    return graded


def naming(entry: Entry, graded: Graded) -> str:
    """``"named"``, ``"misnamed"`` or ``"unnamed"``: see the module's docstring."""
    keyword = entry.keyword
    names = [f.mistake for f in graded.failures if f.mistake is not None]
    if keyword is None:
        return "misnamed" if names else "unnamed"
    if any(keyword not in name for name in names):
        return "misnamed"
    said = names + [f.diagnosis for f in graded.failures if f.diagnosis is not None]
    return "named" if any(keyword in s for s in said) else "unnamed"
