"""How well the checks catch and name the banks' mistakes, and how long nbgrader takes to
autograde the course's notebooks, on this machine.

    .venv/bin/python benchmarks/bench_grading.py [--repeat N] [--checks-only]

Prints first, computed straight with the checks (no nbgrader, a few seconds):

* per task: the bank's size (wrong + correct entries), how many wrong entries the checks catch
  (less than full marks), how many get the right mistake named (the entry's keyword in every
  named mistake and in some failure), how many get a wrong one named, how many correct
  entries score full, and how many of the book's own algorithms (the banks' ``BOOK``) lose at
  most the robustness point; then the totals against the targets (every entry caught, >= 90% of
  the wrong entries named right, none named wrongly, every correct entry full, no book
  algorithm losing more than 1 point of 6).

Then, unless ``--checks-only``, in a scratch copy of the course (nothing in the repository is
written):

* one notebook: the wall time of `nbgrader autograde <assignment> --student <one>` for the
  solution notebook of each assignment, one call each (process start-up, kernel start-up, the
  hidden tests, the gradebook), and their median;
* the banks: the wall time of ONE `nbgrader autograde` call grading a sample of the banks
  (per task a wrong and a correct entry; ``--whole-banks``: every entry) plus the untouched
  releases, and the time per notebook.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from course_tools.authoring.bankcheck import grade, naming
from course_tools.authoring.banks import book_entries, entries, sample, submission
from course_tools.authoring.exercises import ASSIGNMENTS
from course_tools.common.scratch import ScratchCourse

ROOT = Path(__file__).resolve().parent.parent


def timed(fn, *args) -> float:
    start = time.perf_counter()
    fn(*args)
    return time.perf_counter() - start


def book_keeps_its_points(entry, exercise) -> bool:
    """Whether a book algorithm loses nothing but the robustness part, at most 1 point of 6."""
    points = grade(entry).points
    lost = {p: exercise.points[p] - n for p, n in points.items() if n < exercise.points[p]}
    return set(lost) <= {"robust"} and 6 * sum(lost.values()) <= exercise.max_score


def bank_table(bank_entries, book) -> bool:
    """Print the catch-and-name table; return whether the targets are met."""
    print(
        "| section | task | kind | bank (wrong + correct + book) | caught | named right | "
        "named wrongly | correct score full | book loses <= 1 of 6 |\n"
        "|---|---|---|---|---|---|---|---|---|"
    )
    totals = dict(wrong=0, correct=0, book=0, caught=0, named=0, misnamed=0, full=0, kept=0)
    for assignment in ASSIGNMENTS:
        for exercise in assignment.exercises:
            mine = [e for e in bank_entries if e.function == exercise.name]
            wrong = [e for e in mine if not e.correct]
            right = [e for e in mine if e.correct]
            caught = named = misnamed = full = 0
            for entry in wrong:
                graded = grade(entry)
                caught += graded.score < exercise.max_score
                verdict = naming(entry, graded)
                named += verdict == "named"
                misnamed += verdict == "misnamed"
            for entry in right:
                full += grade(entry).score == exercise.max_score
            books = [e for e in book if e.function == exercise.name]
            kept = sum(book_keeps_its_points(e, exercise) for e in books)
            print(
                f"| {assignment.section} | `{exercise.name}` | {exercise.kind} | {len(wrong)} + "
                f"{len(right)} + {len(books)} | {caught}/{len(wrong)} | {named}/{len(wrong)} | "
                f"{misnamed} | {full}/{len(right)} | {kept}/{len(books)} |"
            )
            counts = (len(wrong), len(right), len(books), caught, named, misnamed, full, kept)
            for key, n in zip(totals, counts):
                totals[key] += n
    t = totals
    share = t["named"] / t["wrong"] if t["wrong"] else 1.0
    exercises = [e for a in ASSIGNMENTS for e in a.exercises]
    problems = sum(e.kind != "transcribe" for e in exercises)
    print(
        f"| all | {len(exercises)} tasks | {problems} problems | {t['wrong']} + {t['correct']} + "
        f"{t['book']} | {t['caught']}/{t['wrong']} | {t['named']}/{t['wrong']} ({share:.0%}) | "
        f"{t['misnamed']} | {t['full']}/{t['correct']} | {t['kept']}/{t['book']} |"
    )
    met = (
        t["caught"] == t["wrong"]
        and t["full"] == t["correct"]
        and share >= 0.9
        and t["misnamed"] == 0
        and t["kept"] == t["book"]
    )
    print(
        "\ntargets (every entry caught, correct ones full, >= 90% named right, none named "
        f"wrongly, no book algorithm losing more than 1 point of 6): "
        f"{'met' if met else 'NOT met'}\n"
    )
    return met


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--repeat",
        type=int,
        default=1,
        help="grade each solution notebook this many times (default 1)",
    )
    parser.add_argument(
        "--whole-banks",
        action="store_true",
        help="autograde every bank entry (default: a sample, per task a wrong and a correct one)",
    )
    parser.add_argument(
        "--checks-only",
        action="store_true",
        help="print only the catch-and-name table (no nbgrader run)",
    )
    args = parser.parse_args(argv)
    bank_entries = entries(ROOT / "tests" / "banks")
    started = time.perf_counter()
    bank_table(bank_entries, book_entries(ROOT / "tests" / "banks"))
    print(f"(computed straight with the checks in {time.perf_counter() - started:.1f} s)\n")
    if args.checks_only:
        return 0
    assignments = sorted(p.name for p in (ROOT / "solutions").iterdir() if p.is_dir())
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        single = ScratchCourse(ROOT, Path(tmp) / "single")
        generate = timed(single.generate, "*")
        print(f"generate_assignment, all {len(assignments)} assignments: {generate:.1f} s\n")
        print(
            "| assignment | graded tasks | autograde one notebook (s) | per graded task (s) |"
            "\n|---|---|---|---|"
        )
        times, per_task = [], []
        tasks = {a.name: len(a.exercises) for a in ASSIGNMENTS}
        for a in assignments:
            name = single.notebook_name(a)
            single.submit("solo", a, single.root / "solutions" / a / f"{name}.ipynb")
            runs = [timed(single.autograde, a, "solo") for _ in range(args.repeat)]
            times.extend(runs)
            per_task.extend(t / tasks[a] for t in runs)
            print(
                f"| {a} | {tasks[a]} | {' / '.join(f'{t:.2f}' for t in runs)} | "
                f"{' / '.join(f'{t / tasks[a]:.2f}' for t in runs)} |"
            )
        print(
            f"\nmedian per notebook, one autograde call each: {statistics.median(times):.2f} s "
            f"(max {max(times):.2f} s, {len(times)} calls); median per graded task: "
            f"{statistics.median(per_task):.2f} s\n"
        )

        bank = ScratchCourse(ROOT, Path(tmp) / "bank")
        bank.generate("*")
        work = Path(tmp) / "work"
        work.mkdir()
        graded = bank_entries if args.whole_banks else sample(bank_entries)
        for entry in graded:
            bank.submit(entry.student, entry.assignment, submission(bank, entry, work))
        for a in assignments:
            name = bank.notebook_name(a)
            bank.submit("release", a, bank.root / "exercises" / a / f"{name}.ipynb")
        count = len(graded) + len(assignments)
        total = timed(bank.autograde, "*", "*")
        wrong = sum(not e.correct for e in graded)
        print(
            f"banks{'' if args.whole_banks else ' (a sample)'}: {wrong} wrong + "
            f"{len(graded) - wrong} correct entries + "
            f"{len(assignments)} releases = {count} notebooks in one autograde call: "
            f"{total:.1f} s total, {total / count:.2f} s per notebook"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
