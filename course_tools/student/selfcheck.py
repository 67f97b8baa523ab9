"""Grade one notebook with nbgrader's own autograder, hidden tests included, in a scratch course.

    python -m course_tools.student.selfcheck path/to/rodrigues_work.ipynb [--assignment NAME]

The scratch course is a copy of the course's nbgrader_config.py and solutions/ (the source
notebooks, which hold the hidden tests) with a gradebook into which nbgrader's
GenerateAssignment put the assignment. It is made once per version of the course, in
``~/.cache/robot-motion-course/selfcheck/``
(:class:`course_tools.common.cached_course.CachedCourse`). Each
check copies its gradebook into a fresh temporary folder, drops the notebook in as the
submission of a student ``selfcheck``, grades it with nbgrader's Autograde (the course's
preprocessors: the judge, the sandboxed kernel) in this process, and prints the points per test
cell and the failure messages. Nothing else is written: an instructor's gradebook.db,
submitted/ and autograded/ are never touched, and the notebook itself is only read.

Exit status: 0 full marks, 1 fewer points, 2 the notebook could not be graded. Needs nbgrader
(installed by ``pip install -e ".[dev]"``).
"""

from __future__ import annotations

# First, before anything imports jsonschema: rfc3987_syntax would compile its grammars (1.5 s).
from ..common import fast_imports

fast_imports.install()

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import traceback  # noqa: E402
from dataclasses import asdict  # noqa: E402
from pathlib import Path  # noqa: E402

import nbformat  # noqa: E402

from ..common.bwrap import NOT_SANDBOXED, bwrap_works  # noqa: E402
from ..common.cached_course import CachedCourse  # noqa: E402
from ..common.scratch import (  # noqa: E402
    GradingError,
    NotebookResult,
    ScratchCourse,
    find_course_root,
)

STUDENT = "selfcheck"


def identify(course_root: Path, notebook: Path) -> str:
    """The assignment whose source notebook has the same file name as ``notebook``."""
    matches = sorted(p.parent.name for p in (course_root / "solutions").glob(f"*/{notebook.name}"))
    if len(matches) != 1:
        raise GradingError(
            f"cannot tell the assignment of {notebook.name} "
            f"({'none' if not matches else 'several'} in solutions/ has that "
            "name): pass --assignment NAME"
        )
    return matches[0]


def selfcheck(
    notebook: Path,
    assignment: str | None = None,
    course_root: Path | None = None,
    *,
    cache: Path | None = None,
    pipeline: str = "cached",
) -> NotebookResult:
    """Grade ``notebook`` as the grader will; raise GradingError if it cannot be graded.

    ``pipeline="cached"`` (the default) grades in this process in the cached course (``cache``:
    default :func:`course_tools.common.cached_course.default_cache`); ``"subprocess"`` is the
    pipeline of 0.1.x, kept for the benchmark's comparison: a new scratch course, ``nbgrader
    generate_assignment`` and ``nbgrader autograde`` as commands (16-21 s).
    """
    notebook = Path(notebook).resolve()
    if not notebook.is_file():
        raise GradingError(f"no such notebook: {notebook}")
    try:
        nbformat.read(notebook, as_version=4)
    except (OSError, ValueError) as exc:  # nbformat's NotJSONError is a ValueError
        raise GradingError(f"{notebook} is not a readable notebook: {exc}") from None
    root = Path(course_root).resolve() if course_root else find_course_root(Path.cwd())
    assignment = assignment or identify(root, notebook)
    if not (root / "solutions" / assignment).is_dir():
        known = ", ".join(sorted(p.name for p in (root / "solutions").iterdir() if p.is_dir()))
        raise GradingError(f"unknown assignment {assignment!r}; known: {known}")
    if pipeline == "cached":
        course = CachedCourse(root, cache)
        try:
            return course.grade(assignment, notebook, STUDENT)
        except OSError as exc:  # e.g. a cache folder that cannot be written
            raise GradingError(
                f"{exc} (the self-check keeps its copy of the course in {course.cache}; "
                "choose another folder with --cache DIR or ROBOT_MOTION_SELFCHECK_CACHE)"
            ) from None
    if pipeline != "subprocess":
        raise ValueError(f"unknown pipeline {pipeline!r}")
    with tempfile.TemporaryDirectory(prefix="selfcheck-") as tmp:
        course = ScratchCourse(root, Path(tmp))
        course.generate(assignment)
        course.submit(STUDENT, assignment, notebook)
        course.autograde(assignment, STUDENT)
        return course.result(assignment, STUDENT)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.student.selfcheck",
        description="Grade one exercise notebook against the hidden tests, with nbgrader's own "
        "autograder in a scratch course directory.",
        epilog="Exit status: 0 full marks, 1 fewer points, 2 the notebook cannot be graded.",
    )
    parser.add_argument("notebook", type=Path, help="your copy of an exercise notebook")
    parser.add_argument(
        "--assignment",
        help="e.g. 1.7-exponential-coordinates (default: found from the notebook's file name)",
    )
    parser.add_argument(
        "--course",
        type=Path,
        help="the course directory (default: the nearest "
        "directory above the current one with nbgrader_config.py)",
    )
    parser.add_argument(
        "--cache",
        type=Path,
        help="where the graded copy of the course is kept (default: "
        "$ROBOT_MOTION_SELFCHECK_CACHE, else ~/.cache/robot-motion-course/selfcheck)",
    )
    parser.add_argument(
        "--json",
        action="store_true",
        help="print the result as JSON (the Validate button reads it) instead of the report",
    )
    parser.add_argument(
        "--pipeline",
        choices=["cached", "subprocess"],
        default="cached",
        help=argparse.SUPPRESS,  # "subprocess": the 0.1.x pipeline, for the benchmark
    )
    args = parser.parse_args(argv)
    try:
        result = selfcheck(
            args.notebook, args.assignment, args.course, cache=args.cache, pipeline=args.pipeline
        )
    except GradingError as exc:
        print(f"selfcheck: cannot grade this notebook: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug, not fewer points: exit 2, not Python's 1
        traceback.print_exc()
        print(
            f"selfcheck: cannot grade this notebook: {type(exc).__name__}: {exc}", file=sys.stderr
        )
        return 2
    full = result.score == result.max_score
    print(json.dumps(asdict(result)) if args.json else result.report())
    if not bwrap_works():  # grading worked, but the student's code ran without the sandbox
        print(f"selfcheck: {NOT_SANDBOXED}", file=sys.stderr)
    if args.json:
        return 0 if full else 1
    if full:
        print("Full marks: the visible and the hidden tests pass.")
        return 0
    print(
        "Not full marks yet: each test cell above that lost points says what went wrong. "
        "Fix it, save, and check again."
    )
    return 1


if __name__ == "__main__":
    sys.exit(main())
