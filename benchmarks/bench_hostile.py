"""What the hostile class costs: one `nbgrader autograde` of every submission of
tests/test_grading_hostile.py (the first and the second hostile round, with the honest ones),
on a scratch copy of the course.

    .venv/bin/python benchmarks/bench_hostile.py

Prints the whole class's seconds, each notebook's seconds (from the moment nbgrader's log starts
one student to the moment it starts the next), the worst notebook against the judge's budget,
and nbgrader's peak memory (the largest resident set of nbgrader's process and what it waited
for, from the kernel's accounting). A budget to read, not a timed assertion.
"""

from __future__ import annotations

import importlib.util
import os
import re
import resource
import subprocess
import tempfile
import time
from pathlib import Path

import nbformat

from course_tools.common.scratch import ScratchCourse
from course_tools.grading.session import Budget

ROOT = Path(__file__).resolve().parent.parent
#: nbgrader's log line that starts a student's notebook.
STARTS = re.compile(r"Sanitizing \S*/submitted/([^/]+)/")


def hostile_class():
    """The test's class, loaded from its file as the bank loader loads banks."""
    path = ROOT / "tests" / "test_grading_hostile.py"
    spec = importlib.util.spec_from_file_location("hostile_class", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def autograde_timed(course: ScratchCourse, assignment: str) -> tuple[float, dict, float]:
    """One ``nbgrader autograde`` of the class: its seconds, each student's (from the moment
    nbgrader's log starts that student to the moment it starts the next) and the peak resident
    memory of nbgrader and what it waited for (MiB)."""
    argv, env = course.nbgrader_command("autograde", assignment, "--force")
    started = time.monotonic()
    marks = []
    with subprocess.Popen(
        argv, cwd=course.root, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
    ) as proc:
        for line in proc.stderr:
            found = STARTS.search(line)
            if found:
                marks.append((time.monotonic(), found.group(1)))
    ended = time.monotonic()
    times: dict[str, float] = {}
    for (start, student), (after, _) in zip(marks, [*marks[1:], (ended, "")]):
        times[student] = times.get(student, 0.0) + after - start
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # KiB -> MiB
    return ended - started, times, peak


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
        os.environ[hostile.SECRET_ENV] = hostile.SECRET
        whole, times, peak = autograde_timed(course, hostile.ASSIGNMENT)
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
