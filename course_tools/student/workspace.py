"""The student's workspace and the two JupyterLab roles, student and instructor.

    python -m course_tools.student.workspace lab         # make lab: sync my-work/, JupyterLab
    python -m course_tools.student.workspace instructor  # make instructor: JupyterLab on the course
    python -m course_tools.student.workspace sync        # only copy what is new into my-work/

**Student.** The tracked notebooks (``course/*.ipynb``, ``exercises/*/*.ipynb``) are copied once
into a git-ignored workspace, ``my-work/course/`` and ``my-work/exercises/<assignment>/``, with
the same layout, so the start page's relative links lead to the student's copies. A copy is never
overwritten: a later sync adds the notebooks a course update brought and lists them, and names
the notebooks whose course version changed since they were copied (the student's copy is kept).
JupyterLab is rooted at the workspace and configured by ``jupyter_config/student``: it cannot
reach the tracked files, so opening (JupyterLab writes ``language_info``), running and autosaving
never change them. The nbgrader views that need an instructor or an exchange are switched off;
Validate runs the self-check (:mod:`course_tools.student.lab_validate`). The URL it prints opens the
start page, ``course/index.ipynb``; the workspace's ``Makefile`` (written by each sync) makes
``make check NB=exercises/<assignment>/<notebook>.ipynb`` work in JupyterLab's terminal, which
starts at the workspace's root.

**Instructor.** JupyterLab on the course directory itself, configured by
``jupyter_config/instructor``: formgrader and Create Assignment on, the venv's ``bin`` on ``PATH``
(nbgrader runs ``alembic`` by name), formgrader open at the first start (a layout of JupyterLab's
default workspace), and the gradebook created, or repaired, and told every assignment of
``solutions/`` before the server starts, so that a collected submission can be autograded
without pressing *Generate* first.

**Both.** Each role has its own port (8888 and 8890 unless given), its own cookie secret and its
own JupyterLab state (settings, workspaces): a student's tab left open, when the instructor's
server later starts on that port, is not logged in there and cannot save into the course
directory's tracked notebooks.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from ..common.scratch import find_course_root

WORKSPACE = "my-work"
# What the workspace remembers: the digest of each course notebook when it was copied.
MANIFEST = ".workspace.json"
CONFIG = "jupyter_config"
# nbgrader's formgrader tab in JupyterLab's layout (its tracker's namespace and name).
FORMGRADER = "nbgrader-formgrader:nbgrader-formgrader"
# The default ports of the two roles: never the same, whichever was started first.
PORTS = {"student": 8888, "instructor": 8890}
# The workspace's Makefile: the course's self-check from JupyterLab's terminal in the workspace.
MAKEFILE = """\
# Written by make lab (course_tools.student.workspace) at each start: the self-check from here.
#   make check NB=exercises/<assignment>/<notebook>.ipynb
COURSE := {course}

check:
\t@$(MAKE) --no-print-directory -C "$(COURSE)" check NB="$(abspath $(NB))"

.PHONY: check
"""
# Copied into the workspace: the reading notebooks and the exercise releases, nothing else.
SOURCES = ("course/*.ipynb", "exercises/*/*.ipynb", "exercises/*/example_checks.json")


@dataclass
class SyncReport:
    workspace: Path
    added: list[str] = field(default_factory=list)
    updated_upstream: list[str] = field(default_factory=list)
    first_time: bool = False

    def text(self) -> str:
        lines = []
        if self.first_time:
            lines.append(
                f"Your workspace is {self.workspace}: your own copies of the course and the "
                "exercises (git ignores it). Work there; the files under course/ and "
                "exercises/ stay as the course ships them."
            )
        elif self.added:
            lines.append(f"New in this version of the course, copied into {self.workspace}:")
            lines.extend(f"  {name}" for name in self.added)
        elif not self.updated_upstream:
            lines.append(f"Your workspace is {self.workspace}: nothing new in the course.")
        if self.updated_upstream:
            lines.append(
                "Changed in the course since you copied them (your copies are kept as they are):"
            )
            lines.extend(f"  {name}" for name in self.updated_upstream)
            lines.append(
                "  To take the new version of one, rename your copy (e.g. to NAME-old.ipynb) "
                "and run make lab again."
            )
        return "\n".join(lines)


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def course_notebooks(course_root: Path) -> list[str]:
    """The tracked notebooks a workspace holds copies of, as paths relative to the course root."""
    found = set()
    for pattern in SOURCES:
        found.update(
            p.relative_to(course_root).as_posix()
            for p in course_root.glob(pattern)
            if ".ipynb_checkpoints" not in p.parts
        )
    return sorted(found)


def sync(course_root: Path, workspace: Path) -> SyncReport:
    """Copy every course notebook that the workspace lacks; never overwrite a copy."""
    course_root, workspace = Path(course_root).resolve(), Path(workspace).resolve()
    manifest_path = workspace / MANIFEST
    report = SyncReport(workspace, first_time=not manifest_path.exists())
    manifest = json.loads(manifest_path.read_text()) if manifest_path.exists() else {}
    for rel in course_notebooks(course_root):
        source, copy = course_root / rel, workspace / rel
        digest = _digest(source)
        if not copy.exists():
            copy.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, copy)
            manifest[rel] = digest
            report.added.append(rel)
        elif rel not in manifest:
            manifest[rel] = digest  # a copy made by hand: from now on, changes are reported
        elif manifest[rel] != digest:
            report.updated_upstream.append(rel)
    manifest_path.parent.mkdir(parents=True, exist_ok=True)
    manifest_path.write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    (workspace / "Makefile").write_text(MAKEFILE.format(course=course_root))
    return report


# -- the gradebook ------------------------------------------------------------------------------


def venv_path() -> str:
    """PATH with this interpreter's bin first: nbgrader runs ``alembic`` by name."""
    bindir = str(Path(sys.executable).parent)
    return bindir + os.pathsep + os.environ.get("PATH", "")


def ensure_gradebook(course_root: Path, assignments: bool = False) -> Path:
    """Create ``gradebook.db`` the way nbgrader does, or repair one left half-made; with
    ``assignments``, also tell it every assignment of ``solutions/`` it does not know
    (:func:`add_assignments`).

    nbgrader creates the tables first and then asks ``alembic`` (by name) for the schema
    version; when alembic is not on PATH it stops in between, leaving tables without an
    ``alembic_version``, which ``nbgrader db upgrade`` then refuses. Such a file is stamped
    with the version here.
    """
    os.environ["PATH"] = venv_path()
    from nbgrader.api import Gradebook, get_alembic_version

    db = Path(course_root) / "gradebook.db"
    if db.exists():
        with sqlite3.connect(db) as con:
            tables = {
                r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")
            }
            if tables and "alembic_version" not in tables:
                version = get_alembic_version()
                con.execute("CREATE TABLE alembic_version (version_num VARCHAR(32) NOT NULL)")
                con.execute("INSERT INTO alembic_version (version_num) VALUES (?)", (version,))
    with Gradebook(f"sqlite:///{db}"):
        pass
    if assignments:
        add_assignments(Path(course_root), db)
    return db


def add_assignments(course_root: Path, db: Path) -> list[str]:
    """Record in the gradebook each assignment of ``solutions/`` it lacks, as *Generate* does
    (its notebooks, grade cells and checksums: what autograde needs), by nbgrader's
    ``generate_assignment`` writing its release into a temporary folder: the tracked
    ``exercises/`` is not rewritten. Returns the assignments added."""
    with sqlite3.connect(db) as con:
        known = {r[0] for r in con.execute("SELECT name FROM assignment")}
    sources = sorted(p.name for p in (Path(course_root) / "solutions").iterdir() if p.is_dir())
    missing = [a for a in sources if a not in known]
    if not missing:
        return []
    print(f"Telling the gradebook the assignments it lacks ({len(missing)}), once...", flush=True)
    with tempfile.TemporaryDirectory() as release:
        for pattern in ["*"] if len(missing) == len(sources) else missing:
            subprocess.run(
                [str(Path(sys.executable).parent / "nbgrader"), "generate_assignment", pattern]
                + [f"--CourseDirectory.release_directory={release}", "--log-level=WARN"],
                cwd=course_root,
                env={**os.environ, "PATH": venv_path()},
                check=True,
            )
    return missing


def seed_layout(state: Path, widget: str, data: dict) -> None:
    """Open ``widget`` (a layout-restorer key, with its ``data``) in JupyterLab's default
    workspace of ``state`` at the first start; a layout the user made is kept."""
    from jupyterlab_server.workspaces_handler import WORKSPACE_EXTENSION, slugify

    path = state / "workspaces" / (slugify("default") + WORKSPACE_EXTENSION)
    if path.exists():
        return
    main = {"type": "tab-area", "currentIndex": 0, "widgets": [widget]}
    layout = {
        "data": {"layout-restorer:data": {"main": {"dock": main, "current": widget}}, widget: data},
        "metadata": {"id": "default"},
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(layout))


# -- the server ---------------------------------------------------------------------------------


@dataclass
class Server:
    """How to start JupyterLab for a role: the command, its environment and working directory."""

    argv: list[str]
    env: dict[str, str]
    cwd: Path


def stop(proc: subprocess.Popen, timeout: float = 20) -> None:
    """End a server started from :func:`server` (the tests and benchmarks start them):
    terminate it, and kill it if it is still there after ``timeout`` seconds."""
    proc.terminate()
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def server(
    role: str,
    course_root: Path,
    workspace: Path | None = None,
    port: int | None = None,
    token: str | None = None,
    open_browser: bool = True,
    state_dir: Path | None = None,
) -> Server:
    """The JupyterLab server of ``role`` ("student" or "instructor"), as ``make lab`` starts it.

    The working directory is the course root, where nbgrader and the Validate handler read
    ``nbgrader_config.py``; the student's server is rooted at the workspace, the instructor's at
    the course root. JupyterLab's settings and layouts live in ``state_dir`` (default: a hidden
    folder of the workspace, or ``.instructor-lab/`` for the instructor, both git-ignored), with
    the role's cookie secret; the port is the role's (``PORTS``) unless given.
    """
    course_root = Path(course_root).resolve()
    if role == "student":
        root = Path(workspace or course_root / WORKSPACE).resolve()
        state = Path(state_dir or root / ".jupyterlab")
        start = str(root / "course" / "index.ipynb")
    elif role == "instructor":
        root = course_root
        state = Path(state_dir or course_root / ".instructor-lab")
        start = None
    else:
        raise ValueError(f"role must be 'student' or 'instructor', not {role!r}")
    state.mkdir(parents=True, exist_ok=True)  # the cookie secret is written there
    env = dict(os.environ)
    env.update(
        PATH=venv_path(),
        JUPYTER_CONFIG_DIR=str(course_root / CONFIG / role),
        JUPYTERLAB_SETTINGS_DIR=str(state / "user-settings"),
        JUPYTERLAB_WORKSPACES_DIR=str(state / "workspaces"),
    )
    bindir = Path(sys.executable).parent
    argv = [
        str(bindir / "jupyter"),
        "lab",
        f"--ServerApp.root_dir={root}",
        "--ServerApp.ip=127.0.0.1",
    ]
    # JupyterLab's own default URL is the one printed and opened (ServerApp's is overridden).
    if role == "student":
        argv.append("--LabApp.default_url=/lab/tree/course/index.ipynb")
    else:  # formgrader at the first start; /lab?formgrader=true would not survive the token
        seed_layout(state, FORMGRADER, {"data": {}})
    argv.append(f"--ServerApp.cookie_secret_file={state / 'cookie_secret'}")
    if port is not None:
        argv += [f"--ServerApp.port={port}", "--ServerApp.port_retries=0"]
    else:
        argv.append(f"--ServerApp.port={PORTS[role]}")
    if token is not None:
        argv.append(f"--IdentityProvider.token={token}")
    if not open_browser:
        argv.append("--no-browser")
    if os.geteuid() == 0:  # Jupyter refuses to run as root unless told to (containers, CI)
        argv.append("--allow-root")
    if start:
        argv.append(start)
    return Server(argv, env, course_root)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.student.workspace",
        description="The student's workspace (my-work/) and JupyterLab for students and "
        "instructors.",
    )
    parser.add_argument("command", choices=["lab", "instructor", "sync"])
    parser.add_argument("--workspace", type=Path, help=f"default: {WORKSPACE}/ in the course")
    parser.add_argument("--course", type=Path, help="default: the course directory above here")
    parser.add_argument("--no-browser", action="store_true", help="do not open a browser")
    args = parser.parse_args(argv)
    course_root = (args.course or find_course_root(Path.cwd())).resolve()
    workspace = (args.workspace or course_root / WORKSPACE).resolve()
    if args.command in ("lab", "sync"):
        report = sync(course_root, workspace)
        if report.text():
            print(report.text(), flush=True)
        if args.command == "sync":
            return 0
        srv = server("student", course_root, workspace, open_browser=not args.no_browser)
    else:
        ensure_gradebook(course_root, assignments=True)
        srv = server("instructor", course_root, open_browser=not args.no_browser)
    os.chdir(srv.cwd)
    os.execve(srv.argv[0], srv.argv, srv.env)
    return 0  # not reached


if __name__ == "__main__":
    sys.exit(main())
