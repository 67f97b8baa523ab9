"""Copies of the course in which nbgrader grades, away from an instructor's files.

:class:`ScratchCourse` copies the course's ``nbgrader_config.py`` and ``solutions/`` into a
directory of its own and runs ``nbgrader``'s command line there, pinned to that directory and
its gradebook, so that an instructor's ``gradebook.db``, ``submitted/`` and ``autograded/`` are
never touched. The end-to-end grading tests and the grading benchmark grade in one.

:mod:`course_tools.common.cached_course` holds the self-check's cached copy; both read a graded
notebook's points with :func:`read_result`.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import subprocess
import sys
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

from . import cells as nbcells


class GradingError(RuntimeError):
    """nbgrader could not grade a notebook (not a failed test: a broken setup or submission)."""


@dataclass
class CellResult:
    grade_id: str
    score: float
    max_score: float
    message: str = ""


@dataclass
class NotebookResult:
    assignment: str
    notebook: str
    student: str
    cells: list[CellResult] = field(default_factory=list)

    @property
    def score(self) -> float:
        return sum(c.score for c in self.cells)

    @property
    def max_score(self) -> float:
        return sum(c.max_score for c in self.cells)

    def cell(self, grade_id: str) -> CellResult:
        for c in self.cells:
            if c.grade_id == grade_id:
                return c
        raise KeyError(f"no grade cell {grade_id!r} in {self.notebook}")

    def report(self) -> str:
        width = max([len(c.grade_id) for c in self.cells] + [10])
        lines = [
            (
                f"{self.assignment}/{self.notebook}.ipynb: {_num(self.score)} / "
                f"{_num(self.max_score)} points"
            )
        ]
        for c in self.cells:
            lines.append(f"  {c.grade_id:<{width}}  {_num(c.score)} / {_num(c.max_score)}")
            if c.message:
                lines.extend("      " + line for line in c.message.splitlines())
        return "\n".join(lines)


def _num(x: float) -> str:
    return f"{x:g}"


def find_course_root(start: Path) -> Path:
    """The nearest directory at or above ``start`` holding nbgrader_config.py and solutions/."""
    for d in [start, *start.parents]:
        if (d / "nbgrader_config.py").is_file() and (d / "solutions").is_dir():
            return d
    raise GradingError(
        f"no course directory (nbgrader_config.py and solutions/) at or above {start}"
    )


class ScratchCourse:
    """A throw-away copy of the course in which nbgrader's real command line runs."""

    def __init__(self, course_root: Path, directory: Path):
        self.source_root = Path(course_root).resolve()
        self.root = Path(directory).resolve()
        self.root.mkdir(parents=True, exist_ok=True)
        shutil.copy2(self.source_root / "nbgrader_config.py", self.root / "nbgrader_config.py")
        shutil.copytree(
            self.source_root / "solutions",
            self.root / "solutions",
            ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"),
            dirs_exist_ok=True,
        )

    # -- nbgrader's command line ----------------------------------------------------------------

    def nbgrader_command(self, *args: str) -> tuple[list[str], dict[str, str]]:
        """The command line and environment of ``nbgrader ARGS`` in the scratch course."""
        bindir = str(Path(sys.executable).parent)
        env = dict(os.environ)
        # nbgrader calls `alembic` by name when it creates a gradebook: it must be on PATH.
        env["PATH"] = bindir + os.pathsep + env.get("PATH", "")
        # Pin the course and its gradebook to the scratch directory, whatever a user-wide
        # nbgrader configuration says: an instructor's gradebook is never touched.
        pinned = [
            f"--CourseDirectory.root={self.root}",
            f"--CourseDirectory.db_url=sqlite:///{self.root / 'gradebook.db'}",
        ]
        return [os.path.join(bindir, "nbgrader"), *args, *pinned], env

    def nbgrader(self, *args: str, check: bool = True) -> subprocess.CompletedProcess:
        """Run ``nbgrader ARGS`` in the scratch course; raise GradingError if it fails."""
        argv, env = self.nbgrader_command(*args)
        proc = subprocess.run(
            argv, cwd=self.root, env=env, capture_output=True, text=True, check=False
        )
        if check and proc.returncode != 0:
            raise GradingError(
                f"nbgrader {' '.join(args)} failed ({proc.returncode}):\n{explain_log(proc.stderr)}"
            )
        return proc

    def generate(self, assignment: str = "*") -> None:
        self.nbgrader("generate_assignment", assignment, "--force")

    def submit(
        self, student: str, assignment: str, notebook: Path, name: str | None = None
    ) -> Path:
        """Drop ``notebook`` in as ``student``'s submission (a copy, under its source name)."""
        nb_name = name or self.notebook_name(assignment)
        dest = self.root / "submitted" / student / assignment / f"{nb_name}.ipynb"
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(notebook, dest)
        return dest

    def autograde(self, assignment: str = "*", student: str = "*") -> None:
        """Autograde the submissions matching the globs (one nbgrader process for all)."""
        self.nbgrader("autograde", assignment, f"--student={student}", "--force")

    # -- results --------------------------------------------------------------------------------

    def notebook_name(self, assignment: str) -> str:
        return notebook_name_of(self.root, assignment)

    def result(self, assignment: str, student: str) -> NotebookResult:
        """Points per grade cell, from the gradebook; failure messages from the autograded
        notebook."""
        return read_result(self.root, assignment, self.notebook_name(assignment), student)


def notebook_name_of(root: Path, assignment: str) -> str:
    names = sorted(p.stem for p in (root / "solutions" / assignment).glob("*.ipynb"))
    if len(names) != 1:
        raise GradingError(
            f"assignment {assignment!r} must have exactly one notebook; found {names}"
        )
    return names[0]


def _graded_copy(root: Path, assignment: str, nb_name: str, student: str) -> Path:
    graded = root / "autograded" / student / assignment / f"{nb_name}.ipynb"
    if not graded.exists():
        raise GradingError(f"{student}'s {assignment} was not autograded (no {graded})")
    return graded


@contextlib.contextmanager
def _graded_submission(root: Path, assignment: str, nb_name: str, student: str):
    """The gradebook of the course at ``root`` and ``student``'s submitted notebook in it."""
    from nbgrader.api import Gradebook, MissingEntry

    with quiet_sqlalchemy(), Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        try:
            submission = gb.find_submission_notebook(nb_name, assignment, student)
        except MissingEntry:
            raise GradingError(f"no graded submission of {assignment} by {student}") from None
        yield gb, submission


def read_result(root: Path, assignment: str, nb_name: str, student: str) -> NotebookResult:
    """The points of ``student``'s graded notebook in the course at ``root`` (its gradebook.db)
    and the failure messages of its autograded copy."""
    graded = _graded_copy(root, assignment, nb_name, student)
    messages = _messages(nbformat.read(graded, as_version=4))
    result = NotebookResult(assignment, nb_name, student)
    with _graded_submission(root, assignment, nb_name, student) as (gb, submission):
        order = {c.name: i for i, c in enumerate(gb.find_notebook(nb_name, assignment).grade_cells)}
        grades = sorted(submission.grades, key=lambda g: order.get(g.name, 0))
        for g in grades:
            result.cells.append(
                CellResult(
                    g.name, float(g.score or 0.0), float(g.max_score), messages.get(g.name, "")
                )
            )
    return result


def read_points(root: Path, assignment: str, nb_name: str, student: str) -> tuple[float, float]:
    """The points and the maximum of ``student``'s graded notebook, as two of the gradebook's
    own sums (what a progress line needs; :func:`read_result` reads every grade)."""
    _graded_copy(root, assignment, nb_name, student)
    with _graded_submission(root, assignment, nb_name, student) as (_, submission):
        return float(submission.score), float(submission.max_score)


@contextlib.contextmanager
def quiet_sqlalchemy():
    """SQLAlchemy 2.1 warns "Object of type <SubmittedAssignment> not in session" from
    nbgrader's gradebook code; the scores are unaffected (docs: nbgrader notes)."""
    from sqlalchemy.exc import SAWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SAWarning)
        yield


def explain_log(stderr: str) -> str:
    """nbgrader's log, led by a plain explanation of the failures it words misleadingly."""
    duplicated = sorted(set(re.findall(r"Cell with id '([^']+)' exists multiple times", stderr)))
    if duplicated:
        return (
            f"the notebook holds more than one copy of the graded cell(s) "
            f"{', '.join(duplicated)}: delete the copies (nbgrader then wrongly blames an old "
            "metadata format)"
        )
    errors = [line for line in stderr.splitlines() if "ERROR" in line or "Error" in line]
    return "\n".join(errors[-10:]) if errors else stderr[-3000:]


def _messages(nb) -> dict[str, str]:
    """The error (or stderr) each grade cell of an autograded notebook produced."""
    out = {}
    for cell in nb.cells:
        if not nbcells.is_test(cell):
            continue
        texts = []
        for o in cell.get("outputs", []):
            if o.output_type == "error":
                texts.append(f"{o.ename}: {o.evalue}")
            elif o.output_type == "stream" and o.name == "stderr":
                texts.append("stderr: " + o.text.strip())
        if texts:
            out[nbcells.grade_id(cell)] = "\n".join(texts)
    return out
