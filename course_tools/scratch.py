"""Copies of the course in which nbgrader grades, away from an instructor's files.

:class:`ScratchCourse` copies the course's ``nbgrader_config.py`` and ``solutions/`` into a
directory of its own and runs ``nbgrader``'s command line there, pinned to that directory and
its gradebook, so that an instructor's ``gradebook.db``, ``submitted/`` and ``autograded/`` are
never touched. The end-to-end grading tests and the grading benchmark grade in one.

:class:`CachedCourse` is the self-check's: the same copy, built once per version of the course
in a cache folder, its assignments generated on demand, and each notebook graded with
nbgrader's converters in the calling process, in a fresh folder of its own (about 4 s where the
command line took 16-21 s: no nbgrader processes to start, no release to regenerate).
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import logging
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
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
                f"nbgrader {' '.join(args)} failed ({proc.returncode}):\n{_explain(proc.stderr)}"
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
        return _notebook_name(self.root, assignment)

    def result(self, assignment: str, student: str) -> NotebookResult:
        """Points per grade cell, from the gradebook; failure messages from the autograded
        notebook."""
        return _read_result(self.root, assignment, self.notebook_name(assignment), student)


def _notebook_name(root: Path, assignment: str) -> str:
    names = sorted(p.stem for p in (root / "solutions" / assignment).glob("*.ipynb"))
    if len(names) != 1:
        raise GradingError(
            f"assignment {assignment!r} must have exactly one notebook; found {names}"
        )
    return names[0]


def _read_result(root: Path, assignment: str, nb_name: str, student: str) -> NotebookResult:
    """The points of ``student``'s graded notebook in the course at ``root`` (its gradebook.db)
    and the failure messages of its autograded copy."""
    from nbgrader.api import Gradebook, MissingEntry

    graded = root / "autograded" / student / assignment / f"{nb_name}.ipynb"
    if not graded.exists():
        raise GradingError(f"{student}'s {assignment} was not autograded (no {graded})")
    messages = _messages(nbformat.read(graded, as_version=4))
    result = NotebookResult(assignment, nb_name, student)
    with _quiet_sqlalchemy(), Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        try:
            submission = gb.find_submission_notebook(nb_name, assignment, student)
        except MissingEntry:
            raise GradingError(f"no graded submission of {assignment} by {student}") from None
        order = {c.name: i for i, c in enumerate(gb.find_notebook(nb_name, assignment).grade_cells)}
        grades = sorted(submission.grades, key=lambda g: order.get(g.name, 0))
        for g in grades:
            result.cells.append(
                CellResult(
                    g.name, float(g.score or 0.0), float(g.max_score), messages.get(g.name, "")
                )
            )
    return result


# -- the self-check's course: cached, graded in-process ----------------------------------------

IGNORED = shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__")


def default_cache() -> Path:
    """Where the self-check keeps its courses: ``$ROBOT_MOTION_SELFCHECK_CACHE``, else
    ``$XDG_CACHE_HOME/robot-motion-course/selfcheck`` (``~/.cache`` by default)."""
    if os.environ.get("ROBOT_MOTION_SELFCHECK_CACHE"):
        return Path(os.environ["ROBOT_MOTION_SELFCHECK_CACHE"]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "robot-motion-course" / "selfcheck"


def course_key(course_root: Path) -> str:
    """The version of the course a self-check grades against: a hash of nbgrader's version,
    ``nbgrader_config.py`` and every file under ``solutions/`` (what the gradebook is made of)."""
    import nbgrader

    root = Path(course_root)
    h = hashlib.sha256(f"nbgrader {nbgrader.__version__}\n".encode())
    h.update((root / "nbgrader_config.py").read_bytes())
    for path in sorted((root / "solutions").rglob("*")):
        rel = path.relative_to(root)
        if path.is_file() and not {".ipynb_checkpoints", "__pycache__"} & set(rel.parts):
            h.update(rel.as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


@contextlib.contextmanager
def _lock(path: Path, exclusive: bool):
    """A lock on ``path`` shared between processes (none where fcntl is missing: Windows)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - Windows: concurrent self-checks are rare there
        yield
        return
    with open(path, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


@contextlib.contextmanager
def _quiet_sqlalchemy():
    """SQLAlchemy 2.1 warns "Object of type <SubmittedAssignment> not in session" from
    nbgrader's gradebook code; the scores are unaffected (docs: nbgrader notes)."""
    from sqlalchemy.exc import SAWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SAWarning)
        yield


def new_gradebook(db: Path) -> None:
    """An empty gradebook as nbgrader makes one, made without running ``alembic heads``.

    nbgrader's ``Gradebook`` creates the tables of a new database and then stamps it with the
    schema version from ``nbgrader.api.get_alembic_version``, which runs the ``alembic heads``
    command: a second Python process that imports nbgrader again (2-4 s here, and it must be on
    PATH). The same answer comes from alembic's ``ScriptDirectory`` in this process; a database
    that already has its tables is left as it is by ``Gradebook``, so nothing is patched.
    """
    from alembic.script import ScriptDirectory
    from nbgrader.api import Base
    from nbgrader.dbutil import ALEMBIC_DIR
    from sqlalchemy import create_engine, text

    head = ScriptDirectory(ALEMBIC_DIR).get_current_head()
    engine = create_engine(f"sqlite:///{db}")
    try:
        Base.metadata.create_all(bind=engine)
        with engine.begin() as con:
            con.execute(text("CREATE TABLE alembic_version (version_num VARCHAR(32) NOT NULL)"))
            con.execute(text("INSERT INTO alembic_version (version_num) VALUES (:v)"), {"v": head})
    finally:
        engine.dispose()


def load_course_config(config_dir: Path, root: Path, db: Path):
    """The course's ``nbgrader_config.py`` (its preprocessors included), pinned to ``root``
    and the gradebook ``db`` whatever the file says: the course's preprocessors read
    ``config.CourseDirectory.root``, so it is set in the config itself."""
    from traitlets.config.loader import PyFileConfigLoader

    try:
        config = PyFileConfigLoader("nbgrader_config.py", path=str(config_dir)).load_config()
    except Exception as exc:  # a broken configuration: nothing can be graded
        raise GradingError(f"cannot load nbgrader_config.py: {exc}") from None
    config.CourseDirectory.root = str(root)
    config.CourseDirectory.db_url = f"sqlite:///{db}"
    return config


@contextlib.contextmanager
def _converter_run():
    """What an in-process nbgrader converter changes, put back: the working directory (its
    ``start`` changes into the course), ``NBGRADER_EXECUTION`` (set by Autograde) and PATH; its
    log (traitlets' logger) is captured, for the error messages, and SQLAlchemy's warning
    silenced."""
    cwd, saved = os.getcwd(), {k: os.environ.get(k) for k in ("NBGRADER_EXECUTION", "PATH")}
    # As for the command line: the venv's bin first, for anything nbgrader runs by name.
    os.environ["PATH"] = str(Path(sys.executable).parent) + os.pathsep + (saved["PATH"] or "")
    log = io.StringIO()
    handler = logging.StreamHandler(log)
    handler.setFormatter(logging.Formatter("[%(levelname)s] %(message)s"))
    logger = logging.getLogger("traitlets")
    level, propagate = logger.level, logger.propagate
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    logger.propagate = False
    try:
        with _quiet_sqlalchemy():
            yield log
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)
        logger.propagate = propagate
        os.chdir(cwd)
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def _convert(converter, what: str) -> None:
    with _converter_run() as log:
        try:
            converter.start()
        except Exception as exc:  # nbgrader's NbGraderException and anything else it lets out
            raise GradingError(f"{what} failed: {exc}\n{_explain(log.getvalue())}") from None


class CachedCourse:
    """The self-check's copy of the course: built once per version of the course.

    ``<cache>/<course_key>/`` holds ``nbgrader_config.py``, ``solutions/`` and a gradebook into
    which each assignment is generated the first time it is checked (under a lock; the copy is
    built in a temporary folder and renamed into place, so concurrent checks are safe). A check
    (:meth:`grade`) runs in a fresh temporary folder with copies of the gradebook and of the
    assignment's source: the cache never holds a submission.
    """

    KEEP_DAYS = 30  # other versions of the course unused this long are removed

    def __init__(self, course_root: Path, cache: Path | None = None):
        self.source_root = Path(course_root).resolve()
        self.cache = Path(cache) if cache is not None else default_cache()
        self.root = self.cache / course_key(self.source_root)

    @property
    def db(self) -> Path:
        return self.root / "gradebook.db"

    def build(self) -> None:
        """Make the cached copy if it is missing."""
        if self.root.is_dir():
            return
        self.cache.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix="building-", dir=self.cache))
        try:
            shutil.copy2(self.source_root / "nbgrader_config.py", tmp / "nbgrader_config.py")
            shutil.copytree(self.source_root / "solutions", tmp / "solutions", ignore=IGNORED)
            new_gradebook(tmp / "gradebook.db")
            (tmp / ".generated").mkdir()
            tmp.rename(self.root)
        except OSError:
            if not self.root.is_dir():  # not merely built by another check meanwhile
                raise
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        self._prune()

    def _prune(self) -> None:
        """Remove other versions of the course unused for KEEP_DAYS, and copies left half-built
        an hour ago (by a check that was killed)."""
        now = time.time()
        for other in self.cache.iterdir():
            if other == self.root or not other.is_dir():
                continue
            stamp = other / ".last-used"
            if other.name.startswith("building-"):
                stale = now - other.stat().st_mtime > 3600
            else:
                stale = stamp.exists() and now - stamp.stat().st_mtime > self.KEEP_DAYS * 86400
            if stale:
                shutil.rmtree(other, ignore_errors=True)

    def ensure(self, assignment: str) -> None:
        """The cached copy, its gradebook holding ``assignment`` (generated the first time)."""
        from nbgrader.converters import GenerateAssignment
        from nbgrader.coursedir import CourseDirectory

        self.build()
        done = self.root / ".generated" / assignment
        if done.exists():
            return
        with _lock(self.root / ".lock", exclusive=True):
            if done.exists():  # generated by another check while this one waited
                return
            config = load_course_config(self.root, self.root, self.db)
            coursedir = CourseDirectory(config=config)
            coursedir.assignment_id = assignment
            app = GenerateAssignment(coursedir=coursedir, config=config)
            app.force = True
            try:
                _convert(app, f"generating {assignment}")
            except GradingError as exc:
                raise GradingError(
                    f"{exc}\n(the self-check's copy of the course is {self.root}: if this "
                    "persists, delete that folder and check again)"
                ) from None
            done.touch()

    def notebook_name(self, assignment: str) -> str:
        return _notebook_name(self.root, assignment)

    def grade(self, assignment: str, notebook: Path, student: str = "selfcheck") -> NotebookResult:
        """Autograde ``notebook`` as ``student``'s submission of ``assignment``, in-process."""
        from nbgrader.converters import Autograde
        from nbgrader.coursedir import CourseDirectory

        self.ensure(assignment)
        (self.root / ".last-used").touch()
        nb_name = self.notebook_name(assignment)
        with tempfile.TemporaryDirectory(prefix="selfcheck-") as tmpdir:
            tmp = Path(tmpdir)
            with _lock(self.root / ".lock", exclusive=False):
                shutil.copyfile(self.db, tmp / "gradebook.db")
                # The source notebook: RepairCells and OverwriteCells read it.
                shutil.copytree(
                    self.root / "solutions" / assignment,
                    tmp / "solutions" / assignment,
                    ignore=IGNORED,
                )
            submitted = tmp / "submitted" / student / assignment / f"{nb_name}.ipynb"
            submitted.parent.mkdir(parents=True)
            shutil.copyfile(notebook, submitted)
            config = load_course_config(self.root, tmp, tmp / "gradebook.db")
            coursedir = CourseDirectory(config=config)
            coursedir.assignment_id, coursedir.student_id = assignment, student
            app = Autograde(coursedir=coursedir, config=config)
            app.force = True
            app.create_student = True
            _convert(app, f"nbgrader autograde {assignment}")
            return _read_result(tmp, assignment, nb_name, student)


def _explain(stderr: str) -> str:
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
