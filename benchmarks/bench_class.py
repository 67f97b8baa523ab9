"""Grading a class with course_tools.grade: one worker against two, in the same run.

    .venv/bin/python benchmarks/bench_class.py [--class-size N] [--jobs-b N]

Two scratch copies of the course (nothing in the repository is written) get the same synthetic
class of --class-size submissions of assignment 1.7, a third each solved (the instructor's
solution or a right bank entry), wrong (the wrong bank entries in turn) and blank (the
release). The first copy is graded with one worker, the second with --jobs-b (default 2), by
``course_tools.grade.grade_class`` (the code behind ``python -m course_tools.grade``), whose
time includes starting the workers. Printed: seconds per notebook for each and the speed-up;
the two gradebooks must agree on every student's points.
"""

from __future__ import annotations

import argparse
import io
import tempfile
import time
from pathlib import Path

from course_tools.banks import entries, submission
from course_tools.grade import grade_class
from course_tools.scratch import ScratchCourse

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"


def build(tmp: Path, size: int) -> ScratchCourse:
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
    for i in range(size):
        kind, n = i % 3, i // 3
        notebook = [right[n % len(right)], wrong[n % len(wrong)], blank][kind]
        course.submit(f"student{i:04d}", ASSIGNMENT, notebook)
    return course


def points(course: ScratchCourse, size: int) -> dict[str, float]:
    return {
        f"student{i:04d}": course.result(ASSIGNMENT, f"student{i:04d}").score for i in range(size)
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--class-size", type=int, default=100)
    parser.add_argument("--jobs-b", type=int, default=2)
    args = parser.parse_args(argv)
    size = args.class_size
    with tempfile.TemporaryDirectory(prefix="bench-class-") as tmp:
        tmp = Path(tmp)
        start = time.perf_counter()
        courses = {1: build(tmp / "one", size), args.jobs_b: build(tmp / "many", size)}
        print(f"built two classes of {size} in {time.perf_counter() - start:.0f} s", flush=True)
        per_notebook, outcomes = {}, {}
        for jobs, course in courses.items():
            log = io.StringIO()
            outcome = grade_class(course.root, ASSIGNMENT, jobs, stream=log)
            if outcome["failed"] or len(outcome["graded"]) != size:
                print(log.getvalue())
                raise SystemExit(f"{jobs} worker(s): not every notebook was graded")
            outcomes[jobs] = outcome
            per_notebook[jobs] = outcome["seconds"] / size
            print(
                f"{jobs} worker(s): {outcome['seconds']:.1f} s for {size} notebooks; the "
                f"gradebook's lock held {outcome['lock_held']:.1f} s, waited for "
                f"{outcome['lock_wait']:.1f} s (workers' totals)",
                flush=True,
            )
        one, many = (points(c, size) for c in courses.values())
        if one != many:
            raise SystemExit("the two gradebooks disagree on some student's points")
    b = args.jobs_b
    print(f"\nAssignment {ASSIGNMENT}, a class of {size} (solved, wrong and blank mixed):\n")
    print("| workers | class (s) | per notebook (s) | speed-up |\n|---|---|---|---|")
    for jobs in (1, b):
        print(
            f"| {jobs} | {outcomes[jobs]['seconds']:.1f} | {per_notebook[jobs]:.2f} | "
            f"{per_notebook[1] / per_notebook[jobs]:.2f} |"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
