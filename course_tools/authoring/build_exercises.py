"""Write the instructor's notebooks solutions/<assignment>/<notebook>.ipynb from the declarations.

    python -m course_tools.authoring.build_exercises          # rewrite solutions/, the table
    python -m course_tools.authoring.build_exercises --check  # write nothing; exit 1 if stale

The exercises are declared in :mod:`course_tools.authoring.exercises`; this only lays them out as
cells with nbgrader's metadata: per exercise its instructions, its solution cell (the reference
solution's source), a visible test of the worked example and one hidden test cell per other part.
The notebooks are clean (no outputs, kernel python3) and building twice gives the same bytes.
nbgrader then makes the student releases from them: ``nbgrader generate_assignment "*" --force``
(``make exercises`` runs both). The table of the exercises in docs/exercises.md (each task, its kind
and points) is written from them too.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path

import nbformat

from ..checking.example_data import FILE, assignment_data
from ..checking.model import Exercise
from .exercises import ASSIGNMENTS, Assignment
from .figures import comparable, scene
from .instructions import instructions_text, shared

ROOT = Path(__file__).resolve().parents[2]
SOLUTIONS = ROOT / "solutions"
TABLE_DOC = ROOT / "docs" / "exercises.md"
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}


def _nbgrader(grade_id: str, *, grade: bool, solution: bool, points: int | None = None) -> dict:
    meta = {
        "grade": grade,
        "grade_id": grade_id,
        "locked": not solution,
        "schema_version": 3,
        "solution": solution,
    }
    if points is not None:
        meta["points"] = points
    return {"nbgrader": meta}


def _cell(kind: str, source: str, cell_id: str, metadata: dict | None = None):
    make = nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell
    cell = make(source.strip("\n"), metadata=metadata or {})
    cell.id = cell_id
    return cell


def test_source(exercise: Exercise, part: str) -> str:
    """The code of the test cell of ``part``: one call of the check."""
    # The visible check reads the release's data; the hidden ones are the grader's.
    side = "student" if part == "example" else "grading"
    call = (
        f"from course_tools.{side}.checks import check\n\n"
        f'check("{exercise.name}", {exercise.name}, "{part}")'
    )
    if part == "example":
        return call
    points = exercise.points[part]
    return (
        f"# Hidden tests ({points} point{'s' if points != 1 else ''}): "
        f"{exercise.part_text(part)}.\n### BEGIN HIDDEN TESTS\n{call}\n### END HIDDEN TESTS"
    )


def _points(n: int) -> str:
    return f"{n} point{'s' if n != 1 else ''}"


def _testing_text(exercise: Exercise) -> str:
    p = exercise.points
    hidden = [
        f"{exercise.part_text(part)} ({_points(p[part])})"
        for part in exercise.parts
        if part != "example"
    ]
    if "example" in p:
        opening = (
            f"The next cell checks `{exercise.signature}` on the worked example "
            f"({_points(p['example'])}). The cells after it hold hidden tests"
        )
    else:
        opening = (
            "This task has no visible test (its answer would give it away). The next "
            "cells hold hidden tests"
        )
    return (
        f"{opening}, run when your notebook is graded: {', '.join(hidden)}; "
        f"{_points(exercise.max_score)} in all. A failing test shows the input, the expected "
        "and the received value, and names the likely mistake when it recognises it."
    )


def instructions_cell(exercise: Exercise, seed_of: Callable[[str], int | None] = shared):
    """The instructions of ``exercise``, the one cell that shows its scene and its numbers,
    each part's drawn from ``seed_of(part)`` (a student's seeds; by default the shared
    release's)."""
    figure, attachments = scene(exercise, seed_of("example"))
    text = instructions_text(exercise, figure, seed_of)
    cell = _cell("markdown", text, f"{exercise.name}-instructions")
    if attachments:
        cell.attachments = attachments
    return cell


def exercise_cells(exercise: Exercise) -> list:
    name = exercise.name
    cells = [
        instructions_cell(exercise),
        _cell(
            "code",
            exercise.solution_source(),
            f"{name}-solution",
            _nbgrader(f"{name}-solution", grade=False, solution=True),
        ),
        _cell("markdown", _testing_text(exercise), f"{name}-testing"),
    ]
    for part in exercise.parts:
        cells.append(
            _cell(
                "code",
                test_source(exercise, part),
                f"{name}-{part}",
                _nbgrader(
                    f"{name}-{part}", grade=True, solution=False, points=exercise.points[part]
                ),
            )
        )
    return cells


def notebook(assignment: Assignment) -> nbformat.NotebookNode:
    cells = [
        _cell("markdown", assignment.intro_text, "intro"),
        _cell("code", assignment.setup, "setup"),
    ]
    for exercise in assignment.exercises:
        cells.extend(exercise_cells(exercise))
    nb = nbformat.v4.new_notebook(cells=cells)
    nb.metadata = {"kernelspec": KERNELSPEC, "language_info": {"name": "python"}}
    nbformat.validate(nb)
    return nb


def path_of(assignment: Assignment) -> Path:
    return SOLUTIONS / assignment.name / f"{assignment.notebook}.ipynb"


def render(assignment: Assignment) -> str:
    return nbformat.writes(notebook(assignment)) + "\n"


def exercise_table() -> str:
    """The table of docs/exercises.md: one row per task, with its kind and points."""
    rows = [
        "| section | function the student writes | kind | points (per part) |",
        "|---|---|---|---|",
    ]
    for a in ASSIGNMENTS:
        for e in a.exercises:
            parts = ", ".join(f"{part} {n}" for part, n in e.points.items())
            rows.append(f"| {a.section} | `{e.signature}` | {e.kind} | {e.max_score} ({parts}) |")
    return "\n".join(rows) + "\n"


def documented(text: str) -> str:
    """docs/exercises.md's ``text`` with its table (its lines that start with ``|``) replaced."""
    lines = text.splitlines(keepends=True)
    rows = [i for i, line in enumerate(lines) if line.startswith("|")]
    if not rows:
        return text
    return "".join(lines[: rows[0]]) + exercise_table() + "".join(lines[rows[-1] + 1 :])


def example_file(assignment: Assignment) -> str:
    """The release's data of the visible checks (:mod:`course_tools.checking.example_data`),
    beside the notebook in ``solutions/``: nbgrader copies it into the release."""
    return json.dumps(assignment_data(list(assignment.exercises)), indent=1) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.authoring.build_exercises", description=__doc__.splitlines()[0]
    )
    parser.add_argument(
        "--check",
        action="store_true",
        help="write nothing; exit 1 if a notebook in solutions/ is stale",
    )
    args = parser.parse_args(argv)
    expected = {path_of(a): render(a) for a in ASSIGNMENTS}
    expected |= {path_of(a).with_name(FILE): example_file(a) for a in ASSIGNMENTS}

    # --check forgives a figure's pixels (matplotlib's version draws them); a build rewrites them.
    def same(path: Path, text: str) -> bool:
        written = path.read_text(encoding="utf-8")
        if args.check and path.suffix == ".ipynb":
            return comparable(written) == comparable(text)
        return written == text

    stale = [p for p, text in expected.items() if not p.exists() or not same(p, text)]
    extra = sorted(set(SOLUTIONS.glob("*/*.ipynb")) - set(expected))
    doc = TABLE_DOC.read_text(encoding="utf-8")
    table = documented(doc)
    if table != doc:
        stale.append(TABLE_DOC)
        expected[TABLE_DOC] = table
    if args.check:
        for path in stale:
            print(f"stale: {path.relative_to(ROOT)} (run python -m {__spec__.name})")
        for path in extra:
            print(
                f"no declaration: {path.relative_to(ROOT)} "
                "(declare it in course_tools/authoring/exercises)"
            )
        return 1 if stale or extra else 0
    for path in stale:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(expected[path], encoding="utf-8")
        print(f"wrote {path.relative_to(ROOT)}")
    for path in extra:
        print(f"warning: {path.relative_to(ROOT)} has no declaration; delete it", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
