"""Reading nbgrader's cell metadata, in one place, over :mod:`nbgrader.utils`.

Every module that reads a notebook's cells asks here: is a cell graded (a test), is it a
solution, what is its grade id, how is it named in a message, which cell has a grade id.
"""

from __future__ import annotations

import copy

from nbformat import NotebookNode, from_dict
from nbgrader import utils


def nbgrader_meta(cell: NotebookNode) -> dict:
    """The cell's nbgrader metadata (empty for a cell nbgrader does not know)."""
    return cell.metadata.get("nbgrader") or {}


def written_nbgrader_meta(cell: NotebookNode) -> dict | None:
    """The cell's nbgrader metadata as written, even empty; None for a cell without any (what
    nbgrader's own validator tells apart)."""
    return cell.metadata.get("nbgrader")


def set_nbgrader_meta(cell: NotebookNode, meta: dict | None) -> None:
    """Give the cell a copy of ``meta`` as its nbgrader metadata, or none when ``meta`` is None."""
    if meta is None:
        cell.metadata.pop("nbgrader", None)
    else:
        cell.metadata["nbgrader"] = from_dict(copy.deepcopy(meta))


def grade_id(cell: NotebookNode) -> str:
    """The cell's grade id, or "" for a cell without one."""
    return nbgrader_meta(cell).get("grade_id") or ""


def label(cell: NotebookNode, index: int) -> str:
    """How messages name the cell at ``index``: its grade id, else "cell N" (counted from 1)."""
    return grade_id(cell) or f"cell {index + 1}"


def is_graded(cell: NotebookNode) -> bool:
    """A cell that nbgrader grades: a test cell, or a Markdown cell graded by hand."""
    return bool(utils.is_grade(cell))


def is_test(cell: NotebookNode) -> bool:
    """A code cell that nbgrader grades (a test cell)."""
    return cell.cell_type == "code" and is_graded(cell)


def is_solution(cell: NotebookNode) -> bool:
    """A cell the student writes in."""
    return bool(utils.is_solution(cell))


def is_locked(cell: NotebookNode) -> bool:
    """A cell whose source nbgrader restores when it grades."""
    return bool(utils.is_locked(cell))


def find(nb: NotebookNode, wanted: str) -> NotebookNode | None:
    """The last cell whose grade id is ``wanted`` (nbgrader grades the last copy), or None."""
    return next((c for c in reversed(nb.cells) if grade_id(c) == wanted), None)
