"""Write the instructor (source) notebooks solutions/<assignment>/<notebook>.ipynb.

The notebooks are authored here, as data, so that every graded cell carries the right nbgrader
metadata and the notebooks stay clean (no outputs, no execution counts, kernel python3). Edit the
text in tools/exercise_specs.py, then rebuild the sources and the student releases:

    .venv/bin/python tools/build_exercises.py
    .venv/bin/nbgrader generate_assignment "*" --force

Usage: build_exercises.py [--check]   (--check: fail if a committed notebook differs, write nothing)
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))
from exercise_specs import ASSIGNMENTS, Assignment, Function

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"

KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}


def _meta(grade_id: str, *, grade: bool, solution: bool, locked: bool, points: int | None = None):
    meta = {"grade": grade, "grade_id": grade_id, "locked": locked, "schema_version": 3,
            "solution": solution}
    if points is not None:
        meta["points"] = points
    return {"nbgrader": meta}


def _cell(kind: str, source: str, cell_id: str, metadata: dict | None = None):
    make = nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell
    cell = make(source.strip("\n"), metadata=metadata or {})
    cell.id = cell_id
    return cell


def function_cells(f: Function) -> list:
    """The cells of one exercise: instructions, the solution, a visible and hidden tests."""
    name = f.name
    cells = [
        _cell("markdown", f.instructions, f"{name}-instructions"),
        _cell("code", f.solution, f"{name}-solution",
              _meta(f"{name}-solution", grade=False, solution=True, locked=False)),
        _cell("markdown", _testing_text(f), f"{name}-testing"),
        _cell("code", f"from course_tools.grading import {f.check}\n\n"
              f"{f.check}({name}, \"example\")", f"{name}-example",
              _meta(f"{name}-example", grade=True, solution=False, locked=True,
                    points=f.points["example"])),
    ]
    for part, what in (("basic", "textbook cases"), ("random", "seeded random cases"),
                       ("edge", f.edge_text)):
        points = f.points[part]
        cells.append(_cell(
            "code",
            f"# Hidden tests ({points} point{'s' if points > 1 else ''}): {what}.\n"
            "### BEGIN HIDDEN TESTS\n"
            f"from course_tools.grading import {f.check}\n\n"
            f"{f.check}({name}, \"{part}\")\n"
            "### END HIDDEN TESTS",
            f"{name}-{part}",
            _meta(f"{name}-{part}", grade=True, solution=False, locked=True, points=points)))
    return cells


def _testing_text(f: Function) -> str:
    p = f.points
    total = sum(p.values())
    return (f"The next cell checks `{f.signature}` on the worked example ({p['example']} point). "
            f"The cells after it hold hidden tests, run when your notebook is graded: textbook "
            f"cases ({p['basic']}), seeded random cases ({p['random']}) and edge cases "
            f"({p['edge']}), {total} points in all. A failing test shows the input, the expected "
            "and the received value, and names the likely mistake when it recognises it.")


def notebook(a: Assignment):
    cells = [_cell("markdown", a.intro, "intro"),
             _cell("code", a.setup, "setup")]
    for f in a.functions:
        cells.extend(function_cells(f))
    nb = nbformat.v4.new_notebook(cells=cells)
    nb.metadata = {"kernelspec": KERNELSPEC, "language_info": {"name": "python"}}
    nbformat.validate(nb)
    return nb


def render(a: Assignment) -> str:
    return nbformat.writes(notebook(a)) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if a notebook in solutions/ differs from its spec")
    args = parser.parse_args(argv)
    stale = []
    for a in ASSIGNMENTS:
        path = SOLUTIONS / a.name / f"{a.notebook}.ipynb"
        text = render(a)
        if args.check:
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                stale.append(path)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path.relative_to(ROOT)}")
    for path in stale:
        print(f"stale: {path.relative_to(ROOT)} (run tools/build_exercises.py)", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
