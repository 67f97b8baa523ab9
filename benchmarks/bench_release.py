"""How long a release takes when every student gets a copy of their own, on this machine.

    .venv/bin/python benchmarks/bench_release.py [--students 0,10,30] [--assignments A,B]

For each assignment (default: 1.5, whose scene is drawn in each copy's figure, and 1.8, whose
copies differ only in their worked examples' data), ``nbgrader release_assignment`` in a
scratch course with the grading secret set and the given number of students in the gradebook,
timed from the command's start to its end: the first column (0 students) is nbgrader's own
release, the anchor; the others add every student's copy
(:class:`course_tools.hub.exchange.PersonalRelease`). Prints the wall times, the seconds per
student beyond the anchor and the ratio to the anchor. Nothing in the repository is written.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from course_tools.common.scratch import ScratchCourse
from course_tools.common.secret import SECRET_ENV

ROOT = Path(__file__).resolve().parent.parent


def timed_release(assignment: str, students: int, folder: Path) -> float:
    course = ScratchCourse(ROOT, folder / "course")
    course.generate(assignment)
    for i in range(students):
        course.nbgrader("db", "student", "add", f"student{i:03d}")
    exchange = [f"--Exchange.root={folder / 'exchange'}", "--CourseDirectory.course_id=bench"]
    start = time.perf_counter()
    course.nbgrader("release_assignment", assignment, *exchange)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", default="0,10,30")
    parser.add_argument("--assignments", default="1.5-rotation-matrices,1.8-homogeneous-transforms")
    args = parser.parse_args()
    counts = [int(n) for n in args.students.split(",")]
    os.environ[SECRET_ENV] = "a benchmark secret"
    print(f"load average at start: {os.getloadavg()[0]:.2f}")
    print("| assignment | " + " | ".join(f"{n} students" for n in counts) + " | per student |")
    print("|---|" + "---|" * (len(counts) + 1))
    for assignment in args.assignments.split(","):
        times = []
        for n in counts:
            with tempfile.TemporaryDirectory() as folder:
                times.append(timed_release(assignment, n, Path(folder)))
        anchor = times[0]
        per = (times[-1] - anchor) / counts[-1] if counts[-1] else 0.0
        cells = [f"{t:.1f} s ({t / anchor:.1f}×)" for t in times]
        print(f"| {assignment} | " + " | ".join(cells) + f" | {per:.2f} s |")
    print(f"load average at end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
