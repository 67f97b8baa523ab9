"""What the judge and the sandbox cost: nbgrader's stock pipeline and the course's, side by side.

    .venv/bin/python benchmarks/bench_judge.py [--repeat N] [--class-size N]

Two scratch copies of the course (nothing in the repository is written), one with nbgrader's
stock autograde preprocessors, one with the course's (judge, sandboxed kernel, verdicts), grade
the same submissions of assignment 1.7 in the same run, interleaved, so that the ratios hold on
a busy machine whose absolute timings vary:

* one honest notebook per `nbgrader autograde` call (the median of --repeat calls);
* a class of --class-size honest notebooks in one call (seconds per notebook);
* a notebook whose log_so3 never returns: the whole notebook's grading time (the course's
  pipeline only; the stock one spends nbgrader's 30 s cell timeout on each of its test cells).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import nbformat

from course_tools.common import cells
from course_tools.common.scratch import ScratchCourse

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"
#: Where nbgrader_config.py's course-specific autograde pipeline starts.
MARKER = "# Verdicts student code cannot reach"


def scratch(tmp: Path, stock: bool) -> ScratchCourse:
    course = ScratchCourse(ROOT, tmp)
    if stock:
        config = course.root / "nbgrader_config.py"
        text = config.read_text(encoding="utf-8")
        config.write_text(text[: text.index(MARKER)], encoding="utf-8")
    course.generate(ASSIGNMENT)
    return course


def autograde(course: ScratchCourse, student: str) -> float:
    start = time.perf_counter()
    course.nbgrader("autograde", ASSIGNMENT, f"--student={student}", "--force", check=False)
    return time.perf_counter() - start


def hanging(course: ScratchCourse, folder: Path) -> Path:
    name = course.notebook_name(ASSIGNMENT)
    nb = nbformat.read(course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb", 4)
    cells.find(nb, "log_so3-solution").source = "def log_so3(R):\n    while True:\n        pass\n"
    path = folder / "hang.ipynb"
    nbformat.write(nb, path)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--class-size", type=int, default=50)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="bench-judge-") as tmp:
        tmp = Path(tmp)
        courses = {"stock": scratch(tmp / "stock", True), "judged": scratch(tmp / "judged", False)}
        name = courses["stock"].notebook_name(ASSIGNMENT)
        single = {k: [] for k in courses}
        for i in range(args.repeat):
            for kind, course in courses.items():
                solved = course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb"
                course.submit(f"solo{i}", ASSIGNMENT, solved)
                single[kind].append(autograde(course, f"solo{i}"))
        per_class = {}
        for kind, course in courses.items():
            solved = course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb"
            for i in range(args.class_size):
                course.submit(f"class{i:03d}", ASSIGNMENT, solved)
            per_class[kind] = autograde(course, "class*") / args.class_size
        judged = courses["judged"]
        judged.submit("hang", ASSIGNMENT, hanging(judged, tmp))
        hang = autograde(judged, "hang")
    median = {k: statistics.median(v) for k, v in single.items()}
    print(f"Assignment {ASSIGNMENT}, stock nbgrader pipeline vs the course's (judge, sandbox):\n")
    print("| measure | stock (s) | judged (s) | judged / stock |\n|---|---|---|---|")
    print(
        f"| one honest notebook, median of {args.repeat} calls | {median['stock']:.2f} | "
        f"{median['judged']:.2f} | {median['judged'] / median['stock']:.2f} |"
    )
    print(
        f"| a class of {args.class_size} in one call, per notebook | {per_class['stock']:.2f} | "
        f"{per_class['judged']:.2f} | {per_class['judged'] / per_class['stock']:.2f} |"
    )
    print(f"| a notebook whose log_so3 never returns | - | {hang:.2f} | - |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
