"""How long nbgrader takes to autograde the course's notebooks, on this machine.

    .venv/bin/python benchmarks/bench_grading.py [--repeat N]

Prints, in a scratch copy of the course (nothing in the repository is written):

* one notebook: the wall time of `nbgrader autograde <assignment> --student <one>` for the
  solution notebook of each assignment, one call each (process start-up, kernel start-up, the
  hidden tests, the gradebook), and their median;
* the banks: the wall time of ONE `nbgrader autograde` call grading every bank entry
  (tests/banks) plus the untouched releases, and the time per notebook.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from course_tools.banks import entries, submission
from course_tools.scratch import ScratchCourse

ROOT = Path(__file__).resolve().parent.parent


def timed(fn, *args) -> float:
    start = time.perf_counter()
    fn(*args)
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--repeat",
        type=int,
        default=1,
        help="grade each solution notebook this many times (default 1)",
    )
    args = parser.parse_args(argv)
    assignments = sorted(p.name for p in (ROOT / "solutions").iterdir() if p.is_dir())
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        single = ScratchCourse(ROOT, Path(tmp) / "single")
        generate = timed(single.generate, "*")
        print(f"generate_assignment, all {len(assignments)} assignments: {generate:.1f} s\n")
        print("| assignment | autograde one notebook (s) |\n|---|---|")
        times = []
        for a in assignments:
            name = single.notebook_name(a)
            single.submit("solo", a, single.root / "solutions" / a / f"{name}.ipynb")
            runs = [timed(single.autograde, a, "solo") for _ in range(args.repeat)]
            times.extend(runs)
            print(f"| {a} | {' / '.join(f'{t:.2f}' for t in runs)} |")
        print(
            f"\nmedian per notebook, one autograde call each: {statistics.median(times):.2f} s "
            f"(max {max(times):.2f} s, {len(times)} calls)\n"
        )

        bank = ScratchCourse(ROOT, Path(tmp) / "bank")
        bank.generate("*")
        work = Path(tmp) / "work"
        work.mkdir()
        bank_entries = entries(ROOT / "tests" / "banks")
        for entry in bank_entries:
            bank.submit(entry.student, entry.assignment, submission(bank, entry, work))
        for a in assignments:
            name = bank.notebook_name(a)
            bank.submit("release", a, bank.root / "exercises" / a / f"{name}.ipynb")
        count = len(bank_entries) + len(assignments)
        total = timed(bank.autograde, "*", "*")
        wrong = sum(not e.correct for e in bank_entries)
        print(
            f"banks: {wrong} wrong + {len(bank_entries) - wrong} correct entries + "
            f"{len(assignments)} releases = {count} notebooks in one autograde call: "
            f"{total:.1f} s total, {total / count:.2f} s per notebook"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
