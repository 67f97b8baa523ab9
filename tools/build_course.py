"""Build the course notebooks in course/ from their sources in tools/course_src/.

This script is the only way to edit the course notebooks: change the Python source of a notebook
(tools/course_src/<name>.py, whose CELLS list holds the cells as plain strings, so a diff reads
like text), then run

    .venv/bin/python tools/build_course.py          # write course/*.ipynb
    .venv/bin/python tools/build_course.py --check  # exit 1 if course/ is not what the sources give

The notebooks are written clean: no outputs, no execution counts, kernel python3, nbformat 4.5
with cell ids derived from the notebook name, so building twice gives the same bytes.
tests/test_notebooks_clean.py runs the check.
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
SOURCES = Path(__file__).resolve().parent / "course_src"
COURSE = ROOT / "course"

#: Output notebook -> source module in tools/course_src/, in course order.
NOTEBOOKS = {
    "index.ipynb": "index",
    "1.1-degrees-of-freedom.ipynb": "s1_1_dof",
    "1.2-configuration-space-topology.ipynb": "s1_2_topology",
    "1.3-holonomic-constraints.ipynb": "s1_3_constraints",
    "1.4-task-space-and-workspace.ipynb": "s1_4_workspace",
    "1.5-rotation-matrices.ipynb": "s1_5_rotations",
    "1.6-angular-velocities.ipynb": "s1_6_angular_velocity",
    "1.7-exponential-coordinates-of-rotation.ipynb": "s1_7_exp_coords",
    "1.8-homogeneous-transformation-matrices.ipynb": "s1_8_transforms",
    "1.9-twists-and-wrenches.ipynb": "s1_9_twists_wrenches",
}

KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
LANGUAGE_INFO = {"name": "python", "pygments_lexer": "ipython3"}


def _load(module: str):
    spec = importlib.util.spec_from_file_location(f"course_src.{module}", SOURCES / f"{module}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(SOURCES))
    try:
        spec.loader.exec_module(mod)
    finally:
        sys.path.remove(str(SOURCES))
    return mod


def build(name: str) -> nbformat.NotebookNode:
    """The notebook ``name`` (a key of NOTEBOOKS) as built from its source."""
    stem = Path(name).stem.split("-")[0].replace(".", "-")
    cells = []
    for i, (kind, source) in enumerate(_load(NOTEBOOKS[name]).CELLS):
        make = {"md": nbformat.v4.new_markdown_cell, "code": nbformat.v4.new_code_cell}[kind]
        cell = make(source.strip("\n"))
        cell["id"] = f"s{stem}-{i:02d}"
        cells.append(cell)
    nb = nbformat.v4.new_notebook(cells=cells)
    nb["metadata"] = {"kernelspec": dict(KERNELSPEC), "language_info": dict(LANGUAGE_INFO)}
    nbformat.validate(nb)
    return nb


def render(name: str) -> str:
    """The file contents of notebook ``name``."""
    return nbformat.writes(build(name)) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="do not write; exit 1 if a notebook differs from its source")
    parser.add_argument("names", nargs="*", metavar="NOTEBOOK",
                        help="build only these notebooks (file names in course/); default all")
    args = parser.parse_args(argv)
    unknown = sorted(set(args.names) - set(NOTEBOOKS))
    if unknown:
        parser.error(f"unknown notebooks {unknown}; known: {list(NOTEBOOKS)}")
    stale = []
    for name in args.names or NOTEBOOKS:
        path = COURSE / name
        text = render(name)
        if args.check:
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                stale.append(name)
        else:
            path.write_text(text, encoding="utf-8")
    extra = sorted(p.name for p in COURSE.glob("*.ipynb") if p.name not in NOTEBOOKS)
    if args.check and (stale or extra):
        for name in stale:
            print(f"course/{name} differs from tools/course_src/{NOTEBOOKS[name]}.py: "
                  "run tools/build_course.py")
        for name in extra:
            print(f"course/{name} has no source in tools/build_course.py NOTEBOOKS")
        return 1
    if not args.check:
        print(f"wrote {len(args.names or NOTEBOOKS)} notebook(s) to {COURSE.relative_to(ROOT)}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
