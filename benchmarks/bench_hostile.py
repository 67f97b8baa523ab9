"""What the hostile class costs: one `nbgrader autograde` of every submission of
tests/test_grading_hostile.py (the first and the second hostile round, with the honest ones),
on a scratch copy of the course.

    .venv/bin/python benchmarks/bench_hostile.py

Prints the whole class's seconds, each notebook's seconds (from nbgrader's own log, between the
lines where it starts one student and the next), the worst notebook against the judge's budget,
and nbgrader's peak memory (the largest resident set of nbgrader's process and what it waited
for, from the kernel's accounting). A budget to read, not a timed assertion.
"""

from __future__ import annotations

import datetime
import importlib.util
import os
import re
import resource
import tempfile
import time
from pathlib import Path

import nbformat

from course_tools.grading.session import Budget
from course_tools.scratch import ScratchCourse

ROOT = Path(__file__).resolve().parent.parent
STARTS = re.compile(r"^(\S+ \S+) .*Autograding (?:notebook )?\S*/submitted/([^/]+)/", re.M)


def hostile_class():
    """The test's class, loaded from its file as the bank loader loads banks."""
    path = ROOT / "tests" / "test_grading_hostile.py"
    spec = importlib.util.spec_from_file_location("hostile_class", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def per_notebook(log: str, ended: datetime.datetime) -> dict[str, float]:
    """Seconds per student, from the time nbgrader starts one to the time it starts the next."""
    starts = [
        (datetime.datetime.strptime(stamp, "%Y-%m-%d %H:%M:%S,%f"), student)
        for stamp, student in STARTS.findall(log)
    ]
    times = {}
    for (start, student), (after, _) in zip(starts, [*starts[1:], (ended, "")]):
        times[student] = times.get(student, 0.0) + (after - start).total_seconds()
    return times


def main() -> None:
    hostile = hostile_class()
    with tempfile.TemporaryDirectory() as tmp:
        course = ScratchCourse(ROOT, Path(tmp) / "course")
        course.generate(hostile.ASSIGNMENT)
        outside = Path(tmp) / "outside"
        specs = hostile.students(port=9, outside=outside)  # nothing listens on port 9
        for student, spec in specs.items():
            path = Path(tmp) / f"{student}.ipynb"
            nbformat.write(hostile.notebook_for(course, spec), path)
            course.submit(student, hostile.ASSIGNMENT, path)
        os.environ[hostile.judge.SECRET_ENV] = hostile.SECRET
        started = time.monotonic()
        proc = course.nbgrader(
            "autograde",
            hostile.ASSIGNMENT,
            "--force",
            "--AutogradeApp.log_format=%(asctime)s %(message)s",
            check=False,
        )
        whole = time.monotonic() - started
        times = per_notebook(proc.stderr, datetime.datetime.now())
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # KiB -> MiB
        written_outside = outside.exists() or outside.is_symlink()
    budget = Budget()
    print(f"hostile class: {len(specs)} notebooks in one autograde, {whole:.1f} s in all")
    print("| notebook | seconds |\n|---|---|")
    for student, seconds in sorted(times.items(), key=lambda kv: -kv[1]):
        print(f"| {student} | {seconds:.1f} |")
    worst = max(times.items(), key=lambda kv: kv[1]) if times else ("-", 0.0)
    print(
        f"worst notebook: {worst[0]}, {worst[1]:.1f} s (the judge's budget: "
        f"{budget.notebook_seconds:g} s, the kernel's: 120 s)"
    )
    print(f"peak memory of nbgrader and what it waited for: {peak:.0f} MiB")
    print(f"file outside the course written: {written_outside}")


if __name__ == "__main__":
    main()
