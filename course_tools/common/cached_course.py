"""The self-check's course: a copy of the course built once per version in a cache folder, its
assignments generated on demand, and each notebook graded with nbgrader's converters in the
calling process, in a fresh folder of its own (about 4 s where the command line took 16-21 s:
no nbgrader processes to start, no release to regenerate). :class:`CachedCourse`.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import logging
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

from .scratch import (
    GradingError,
    NotebookResult,
    explain_log,
    notebook_name_of,
    quiet_sqlalchemy,
    read_result,
)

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
        with quiet_sqlalchemy():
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


def run_converter(converter, what: str) -> None:
    """``converter.start()`` in this process, with what it changes put back; a failure is a
    GradingError that carries nbgrader's log."""
    with _converter_run() as log:
        try:
            converter.start()
        except Exception as exc:  # nbgrader's NbGraderException and anything else it lets out
            raise GradingError(f"{what} failed: {exc}\n{explain_log(log.getvalue())}") from None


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
                run_converter(app, f"generating {assignment}")
            except GradingError as exc:
                raise GradingError(
                    f"{exc}\n(the self-check's copy of the course is {self.root}: if this "
                    "persists, delete that folder and check again)"
                ) from None
            done.touch()

    def notebook_name(self, assignment: str) -> str:
        return notebook_name_of(self.root, assignment)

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
            run_converter(app, f"nbgrader autograde {assignment}")
            return read_result(tmp, assignment, nb_name, student)
