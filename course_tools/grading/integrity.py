"""The integrity report: what the judge found in each graded submission.

    python -m course_tools.grading.integrity [--assignment NAME] [--course DIR] [--json]

``nbgrader autograde`` writes one file per student and assignment, ``integrity/<assignment>/
<student>.json`` in the course directory (see :mod:`course_tools.grading.autograde`); this
prints them as one table: per student and function (or cell), every finding (the reference
used, the grader touched, a sandbox rule broken, a time-out, a crash), every repaired cell, the
files of the submission left out of grading, and whether grading ran sandboxed. Exit status 0
when nothing was found, 1 otherwise, 2 when there is no report to read.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..common.scratch import GradingError, find_course_root
from ..common.submission_files import listed


def load(course: Path, assignment: str | None = None) -> list[dict]:
    folder = course / "integrity"
    pattern = f"{assignment}/*.json" if assignment else "*/*.json"
    return [json.loads(p.read_text(encoding="utf-8")) for p in sorted(folder.glob(pattern))]


def rows(reports: list[dict]) -> list[tuple[str, str, str, str, str]]:
    """(assignment, student, where, kind, what), one per finding or repair."""
    out = []
    for r in reports:
        for f in r["findings"]:
            out.append((r["assignment"], r["student"], f["where"], f["kind"], f["what"]))
        for repair in r["repairs"]:
            out.append((r["assignment"], r["student"], "notebook", "repaired", repair))
        if r.get("left_out"):  # reports written before files were left out have no such key
            what = "not graded, kept in submitted/ only: " + listed(r["left_out"])
            out.append((r["assignment"], r["student"], "submission", "files left out", what))
        if not r["sandboxed"]:
            out.append(
                (
                    r["assignment"],
                    r["student"],
                    "grading",
                    "not sandboxed",
                    "bubblewrap was not available: student code ran with limits only",
                )
            )
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.grading.integrity", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--assignment", help="one assignment (default: all)")
    parser.add_argument(
        "--course",
        type=Path,
        help="the course directory (default: found above the current directory)",
    )
    parser.add_argument("--json", action="store_true", help="print the findings as JSON lines")
    args = parser.parse_args(argv)
    try:
        course = args.course or find_course_root(Path.cwd())
    except GradingError as exc:
        print(f"integrity: {exc}", file=sys.stderr)
        return 2
    reports = load(course, args.assignment)
    if not reports:
        print(
            f"integrity: no reports in {course / 'integrity'} (run nbgrader autograde first)",
            file=sys.stderr,
        )
        return 2
    found = rows(reports)
    if args.json:
        keys = ("assignment", "student", "where", "kind", "what")
        for row in found:
            print(json.dumps(dict(zip(keys, row, strict=True)), ensure_ascii=False))
    elif found:
        print("| assignment | student | function or cell | finding | what |\n|---|---|---|---|---|")
        for row in found:
            print("| " + " | ".join(s.replace("|", "/").replace("\n", " ") for s in row) + " |")
    print(f"{len(reports)} graded notebook(s), {len(found)} finding(s)", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
