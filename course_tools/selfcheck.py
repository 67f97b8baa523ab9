"""Grade one notebook with nbgrader's own autograder, hidden tests included, in a scratch course.

    python -m course_tools.selfcheck path/to/rodrigues_work.ipynb [--assignment NAME]

The scratch course directory is a temporary copy of the course's nbgrader_config.py and
solutions/ (the source notebooks, which hold the hidden tests): ``nbgrader generate_assignment``
fills its gradebook, the notebook is dropped in as the submission of a student ``selfcheck``,
``nbgrader autograde`` grades it, and the points per test cell and the failure messages are
printed. Nothing outside the temporary directory is written: an instructor's gradebook.db,
submitted/ and autograded/ are never touched, and the notebook itself is only read.

Exit status: 0 full marks, 1 fewer points, 2 the notebook could not be graded. Needs nbgrader
(installed by ``pip install -e ".[dev]"``).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import nbformat

from .grading.sandbox import sandbox_warning
from .scratch import GradingError, NotebookResult, ScratchCourse, find_course_root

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
    notebook: Path, assignment: str | None = None, course_root: Path | None = None
) -> NotebookResult:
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
    with tempfile.TemporaryDirectory(prefix="selfcheck-") as tmp:
        course = ScratchCourse(root, Path(tmp))
        course.generate(assignment)
        course.submit(STUDENT, assignment, notebook)
        course.autograde(assignment, STUDENT)
        return course.result(assignment, STUDENT)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.selfcheck",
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
    args = parser.parse_args(argv)
    try:
        result = selfcheck(args.notebook, args.assignment, args.course)
    except GradingError as exc:
        print(f"selfcheck: cannot grade this notebook: {exc}", file=sys.stderr)
        return 2
    print(result.report())
    warning = sandbox_warning()
    if warning:  # grading worked, but the student's code ran without the sandbox
        print(f"selfcheck: {warning}", file=sys.stderr)
    if result.score == result.max_score:
        print("Full marks: the visible and the hidden tests pass.")
        return 0
    print(
        "Not full marks yet: each test cell above that lost points says what went wrong. "
        "Fix it, save, and check again."
    )
    return 1


if __name__ == "__main__":
    sys.exit(main())
