"""Grading a class with course_tools.grading.grade: 1 worker on 1 core, 1 worker and 2, in one run.

    .venv/bin/python benchmarks/bench_class.py [--class-size N] [--jobs-b N] [--every-kernel]

Three scratch copies of the course (nothing in the repository is written) get the same synthetic
class of --class-size submissions of assignment 1.7, a third each solved (the instructor's solution
or a right bank entry), wrong (the wrong bank entries in turn) and blank (the release); with
--every-kernel each submission has one more cell, which prints, so that every notebook needs its
sandboxed kernel (without it, a solved or blank notebook of functions runs none:
course_tools/grading/quiet_cells.py). The copies are graded by
``course_tools.grading.grade.grade_class`` (the code behind ``python -m
course_tools.grading.grade``, its time including the workers' start): one with one worker pinned to
one core (the serial baseline), one with one worker, one with --jobs-b (default 2). Printed: seconds
per notebook for each and the speed-up over the baseline (one worker on every core already uses the
second core part of the time: a notebook's kernel boots while the judge works); the gradebooks must
agree on every student's points.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import itertools
import os
import tempfile
import time
from pathlib import Path

import nbformat

from course_tools.authoring.banks import entries, submission
from course_tools.common.scratch import ScratchCourse
from course_tools.grading.grade import grade_class

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"


def build(tmp: Path, size: int, every_kernel: bool = False) -> ScratchCourse:
    course = ScratchCourse(ROOT, tmp)
    course.generate(ASSIGNMENT)
    name = course.notebook_name(ASSIGNMENT)
    bank = [e for e in entries(ROOT / "tests" / "banks") if e.assignment == ASSIGNMENT]
    notebooks = tmp / "bank"
    notebooks.mkdir()
    right = [course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb"]
    right += [submission(course, e, notebooks) for e in bank if e.correct]
    wrong = [submission(course, e, notebooks) for e in bank if not e.correct]
    blank = course.root / "exercises" / ASSIGNMENT / f"{name}.ipynb"
    if every_kernel:
        copies = itertools.count()

        def loud(notebook: Path) -> Path:
            return printing(notebook, notebooks / f"printing-{next(copies)}.ipynb")

        right, wrong, blank = [loud(p) for p in right], [loud(p) for p in wrong], loud(blank)
    for i in range(size):
        kind, n = i % 3, i // 3
        notebook = [right[n % len(right)], wrong[n % len(wrong)], blank][kind]
        course.submit(f"student{i:04d}", ASSIGNMENT, notebook)
    return course


def printing(notebook: Path, dest: Path) -> Path:
    """``notebook`` written to ``dest`` with a cell that prints after its first code cell: it
    then needs its kernel (the grader starts none for a run that would show nothing)."""
    nb = nbformat.read(notebook, as_version=4)
    nb.cells.insert(2, nbformat.v4.new_code_cell('print("trying things out")'))
    nbformat.write(nb, dest)
    return dest


def points(course: ScratchCourse, size: int) -> dict[str, float]:
    return {
        f"student{i:04d}": course.result(ASSIGNMENT, f"student{i:04d}").score for i in range(size)
    }


@contextlib.contextmanager
def one_core():
    """This process and what it starts (workers, kernels, judges) on one CPU only."""
    cores = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(cores)})
    try:
        yield
    finally:
        os.sched_setaffinity(0, cores)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--class-size", type=int, default=100)
    parser.add_argument("--jobs-b", type=int, default=2)
    parser.add_argument(
        "--every-kernel",
        action="store_true",
        help="each submission with a cell that prints, so that each needs its kernel",
    )
    args = parser.parse_args(argv)
    size, b = args.class_size, args.jobs_b
    # (label, workers, on one core): one worker on one core is the serial baseline; one
    # worker on every core already overlaps its kernel's start with the judge.
    runs = [("1 worker, 1 core", 1, True), ("1 worker", 1, False), (f"{b} workers", b, False)]
    if not hasattr(os, "sched_setaffinity"):
        runs = runs[1:]
    with tempfile.TemporaryDirectory(prefix="bench-class-") as tmp:
        tmp = Path(tmp)
        start = time.perf_counter()
        courses = {
            label: build(tmp / f"class{i}", size, args.every_kernel)
            for i, (label, _, _) in enumerate(runs)
        }
        print(f"built {len(runs)} classes of {size} in {time.perf_counter() - start:.0f} s")
        outcomes = {}
        for label, jobs, pinned in runs:
            log = io.StringIO()
            with one_core() if pinned else contextlib.nullcontext():
                outcome = grade_class(courses[label].root, ASSIGNMENT, jobs, stream=log)
            if outcome["failed"] or len(outcome["graded"]) != size:
                print(log.getvalue())
                raise SystemExit(f"{label}: not every notebook was graded")
            outcomes[label] = outcome
            print(
                f"{label}: {outcome['seconds']:.1f} s for {size} notebooks; the gradebook's "
                f"lock held {outcome['lock_held']:.1f} s, waited for {outcome['lock_wait']:.1f} s "
                "(workers' totals)",
                flush=True,
            )
        scores = [points(course, size) for course in courses.values()]
        if any(other != scores[0] for other in scores[1:]):
            raise SystemExit("the gradebooks disagree on some student's points")
    base = outcomes[runs[0][0]]["seconds"]
    extra = ", each with a cell that prints" if args.every_kernel else ""
    print(f"\nAssignment {ASSIGNMENT}, a class of {size} (solved, wrong and blank mixed{extra}):\n")
    print(f"| run | class (s) | per notebook (s) | speed-up over {runs[0][0]} |")
    print("|---|---|---|---|")
    for label, _, _ in runs:
        seconds = outcomes[label]["seconds"]
        print(f"| {label} | {seconds:.1f} | {seconds / size:.2f} | {base / seconds:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
