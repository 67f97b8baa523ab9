"""Build the course notebooks course/*.ipynb from their sources, the text notebooks course/*.md.

To edit the course, edit course/<name>.md, a MyST Markdown notebook (jupytext's ``md:myst``
format: plain Markdown, code cells in ```{code-cell} ipython3 blocks, ``+++`` between two
Markdown cells). Any editor will do; JupyterLab opens it as a notebook through jupytext
(right click, Open With > Jupytext Notebook). Then rebuild and check:

    .venv/bin/python -m course_tools.authoring.build_course            # every course/*.ipynb
    .venv/bin/python -m course_tools.authoring.build_course 1.5-rotation-matrices.md  # only these
    .venv/bin/python -m course_tools.authoring.build_course --check    # exit 1 if one is stale

The .ipynb files are generated: never edit them. jupytext is used only to read the .md (no
pairing, which would write jupytext metadata into the notebooks); nbformat writes them clean: no
outputs, no execution counts, nbformat 4.5, kernel python3, and cell ids from a hash of each
cell's source, so that a rebuild gives the same bytes and editing one cell changes one id.
tests/test_notebooks_clean.py runs the check.
"""

from __future__ import annotations

import argparse
import hashlib
import re
import sys
from pathlib import Path

import jupytext
import nbformat

COURSE = Path(__file__).resolve().parents[2] / "course"

KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
LANGUAGE_INFO = {"name": "python", "pygments_lexer": "ipython3"}


def _order(stem: str) -> tuple:
    """index first, then the chapters by their numbers (1.2 before 1.10)."""
    return (stem != "index", [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", stem)])


def sources() -> list[str]:
    """The stems of the course notebooks: one per course/*.md, index first."""
    return sorted((p.stem for p in COURSE.glob("*.md")), key=_order)


def build(stem: str) -> nbformat.NotebookNode:
    """The notebook built from course/<stem>.md."""
    nb = jupytext.read(COURSE / f"{stem}.md", fmt="md:myst")
    seen: dict[str, int] = {}
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
        base = hashlib.sha256(cell.source.encode("utf-8")).hexdigest()[:8]
        seen[base] = seen.get(base, 0) + 1
        cell.id = base if seen[base] == 1 else f"{base}-{seen[base]}"
    nb.metadata.pop("jupytext", None)
    nb.metadata.update(kernelspec=dict(KERNELSPEC), language_info=dict(LANGUAGE_INFO))
    nb.nbformat, nb.nbformat_minor = 4, 5
    nbformat.validate(nb)
    return nb


def render(stem: str) -> str:
    """The file contents of course/<stem>.ipynb."""
    return nbformat.writes(build(stem)) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--check",
        action="store_true",
        help="do not write; exit 1 if an .ipynb is stale, missing or has no source",
    )
    parser.add_argument(
        "names",
        nargs="*",
        metavar="NAME",
        help="build only these (file names in course/, .md or .ipynb); default all",
    )
    args = parser.parse_args(argv)
    known = sources()
    stems = [name.removesuffix(".md").removesuffix(".ipynb") for name in args.names] or known
    unknown = [stem for stem in stems if stem not in known]
    if unknown:
        parser.error(f"no course/<name>.md for {unknown}; known: {known}")
    problems = []
    for stem in stems:
        path = COURSE / f"{stem}.ipynb"
        text = render(stem)
        if not args.check:
            path.write_text(text, encoding="utf-8")
        elif not path.exists():
            problems.append(
                f"course/{stem}.ipynb is missing: run python -m course_tools.authoring.build_course"
            )
        elif path.read_text(encoding="utf-8") != text:
            problems.append(
                f"course/{stem}.ipynb differs from course/{stem}.md: run "
                "python -m course_tools.authoring.build_course"
            )
    if args.check:
        problems += [
            f"course/{p.name} has no source course/{p.stem}.md"
            for p in sorted(COURSE.glob("*.ipynb"))
            if p.stem not in known
        ]
        print("\n".join(problems) or f"course/: {len(stems)} notebook(s) up to date")
        return 1 if problems else 0
    print(f"wrote {len(stems)} notebook(s) to course/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
