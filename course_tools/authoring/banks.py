"""Banks of student implementations, wrong and right, that test the exercises' checks.

A bank is a folder of modules, one per exercise, named after the function the student writes
(``tests/banks/rodrigues.py``). Each defines

- ``WRONG``: ``{id: (keyword, source)}``, implementations modelled on real student mistakes; each
  must score less than full, and when ``keyword`` is not None a failure message must contain it
  (the named likely mistake);
- ``CORRECT``: ``{id: source}``, right implementations written differently from the solution;
  each must score full;
- ``BOOK`` (optional): ``{id: source}``, the book's own algorithm written out in numpy as a
  student copies it from the book (its ``MatrixLog3``, ``Adjoint``, ...); each may lose the
  robustness part's point, and nothing else (:func:`book_entries`).

The exercise, and so the assignment, of each module comes from its name: the registry of the
bank is derived from the declarations in :mod:`course_tools.authoring.exercises`.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import nbformat

from ..common import cells as nbcells
from .exercises import ASSIGNMENT_OF


@dataclass(frozen=True)
class Entry:
    function: str
    id: str
    source: str
    correct: bool
    keyword: str | None = None
    book: bool = False

    @property
    def assignment(self) -> str:
        return ASSIGNMENT_OF[self.function].name

    @property
    def student(self) -> str:
        """A student id for nbgrader: one per entry."""
        kind = "book" if self.book else "right" if self.correct else "wrong"
        return f"{kind}-{self.function}-{self.id}"


def bank_modules(folder: Path) -> dict[str, Path]:
    """Exercise name -> its bank module in ``folder``."""
    return {p.stem: p for p in sorted(Path(folder).glob("*.py")) if not p.stem.startswith("_")}


def _load(path: Path):
    spec = importlib.util.spec_from_file_location(f"bank_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def entries(folder: Path) -> list[Entry]:
    """Every entry of the bank in ``folder``; a module that names no exercise is an error."""
    out = []
    for name, path in bank_modules(folder).items():
        if name not in ASSIGNMENT_OF:
            raise ValueError(
                f"bank module {path} names no exercise; exercises: {sorted(ASSIGNMENT_OF)}"
            )
        module = _load(path)
        for key, (keyword, source) in module.WRONG.items():
            out.append(Entry(name, key, source.strip() + "\n", False, keyword))
        for key, source in module.CORRECT.items():
            out.append(Entry(name, key, source.strip() + "\n", True))
    return out


def book_entries(folder: Path) -> list[Entry]:
    """The book's algorithms of the bank in ``folder`` (its modules' ``BOOK``)."""
    return [
        Entry(name, key, source.strip() + "\n", correct=False, book=True)
        for name, path in bank_modules(folder).items()
        for key, source in getattr(_load(path), "BOOK", {}).items()
    ]


def sample(every: list[Entry], also: set[str] = frozenset()) -> list[Entry]:
    """A few entries that stand for the bank: per exercise its first wrong entry with a keyword
    (else its first wrong one) and its first correct one, and the entries whose students are
    in ``also`` (what nbgrader grades end to end when the whole bank would take too long)."""
    chosen: dict[tuple[str, bool], Entry] = {}
    for entry in every:
        kind = (entry.function, entry.correct)
        upgrade = (
            kind in chosen
            and not entry.correct
            and chosen[kind].keyword is None
            and entry.keyword is not None
        )
        if kind not in chosen or upgrade:
            chosen[kind] = entry
    picked = {e.student for e in chosen.values()} | set(also)
    return [e for e in every if e.student in picked]


def side_by_side(chosen: Sequence[Entry]) -> list[list[Entry]]:
    """``chosen`` in as few groups as :func:`combined_submission` takes (one assignment, one
    entry per function): per assignment, the k-th entry of each function in its k-th group."""
    per_function: dict[tuple[str, str], list[Entry]] = {}
    for entry in chosen:
        per_function.setdefault((entry.assignment, entry.function), []).append(entry)
    groups: dict[tuple[str, int], list[Entry]] = {}
    for (assignment, _), listed in per_function.items():
        for k, entry in enumerate(listed):
            groups.setdefault((assignment, k), []).append(entry)
    return list(groups.values())


def solution_sources(nb) -> dict[str, str]:
    """grade_id -> source of the solution cells of a notebook."""
    return {nbcells.grade_id(c): c.source for c in nb.cells if nbcells.is_solution(c)}


def submission(course, entry: Entry, dest: Path) -> Path:
    """Write, in the folder ``dest``, the student release of ``entry``'s assignment (taken from
    the ScratchCourse ``course``) with the entry in its function's solution cell and the
    instructor's solution in every other solution cell; return the notebook's path."""
    return combined_submission(course, [entry], dest, entry.student)


def combined_submission(course, chosen: Sequence[Entry], dest: Path, student: str) -> Path:
    """As :func:`submission`, with several entries of one assignment, each of another function,
    in their solution cells: ``dest/<student>.ipynb``."""
    (assignment,) = {e.assignment for e in chosen}
    by_cell = {f"{e.function}-solution": e.source for e in chosen}
    if len(by_cell) != len(chosen):
        raise ValueError(f"two entries for one function in {[e.student for e in chosen]}")
    name = course.notebook_name(assignment)
    release = nbformat.read(course.root / "exercises" / assignment / f"{name}.ipynb", 4)
    solved = solution_sources(
        nbformat.read(course.root / "solutions" / assignment / f"{name}.ipynb", 4)
    )
    missing = sorted(set(by_cell) - set(solved))
    if missing:
        raise KeyError(f"no solution cell {', '.join(missing)} in {assignment}")
    for cell in release.cells:
        if nbcells.is_solution(cell):
            grade_id = nbcells.grade_id(cell)
            cell.source = by_cell.get(grade_id, solved[grade_id])
    path = Path(dest) / f"{student}.ipynb"
    nbformat.write(release, path)
    return path
