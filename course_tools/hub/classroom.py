"""The class on JupyterHub: the class list, one system account per member, the shared exchange.

    python -m course_tools.hub setup    # make hub, as root: accounts, exchange, the course
    python -m course_tools.hub remove    # delete the accounts of the class list and their homes

The class list (``hub/class.csv``, the instructor edits it) has the columns
``username,role,first_name,last_name``, one member a line, ``role`` ``instructor`` (exactly one)
or ``student``. :func:`setup` makes, for each member, a system user of that name with a private
home (mode 700), so that JupyterHub's local process spawner runs each server as its own user and
no student reads another's files, the instructor's course directory or the gradebook. The
instructor's course directory is ``~/course`` in the instructor's home: the course's
``nbgrader_config.py`` and ``solutions/``, the releases generated there (which also fills the
gradebook with the assignments) and the students of the class list in the gradebook. The
exchange, where nbgrader's release, fetch, submit, collect and feedback meet, is
``<state>/exchange``, writable by all with the sticky bit (nbgrader's documentation), with the
course's folder in it made at once, the instructor's (:func:`exchange_course`); the hub's
own files (database, cookie secret) are in ``<state>/hub``, readable by root alone.

Where things are is read from the environment, so that ``hub/jupyterhub_config.py``, this setup
and the tests agree: ``ROBOT_MOTION_HUB_CLASS`` (default ``hub/class.csv``),
``ROBOT_MOTION_HUB_STATE`` (default ``/srv/robot-motion-hub``), ``ROBOT_MOTION_HUB_HOMES``
(default ``/home``), ``ROBOT_MOTION_HUB_RUNTIME`` (default ``<state>/runtime``: see
:func:`make_runtime`) and ``ROBOT_MOTION_HUB_ASSIGNMENTS`` (a glob of ``solutions/``, default
``*``: the assignments of the instructor's course).
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import os
import pwd
import re
import secrets
import shutil
import signal
import sqlite3
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from . import server_sandbox

ROOT = Path(__file__).resolve().parents[2]
COURSE_ID = "robot-motion"
ROLES = ("instructor", "student")
COLUMNS = ("username", "role", "first_name", "last_name")
# A portable system user name (useradd's default rule, lower case only), which is also a valid
# JupyterHub user name and nbgrader student id.
USERNAME = re.compile(r"^[a-z_][a-z0-9_-]{0,31}$")
# The instructor's copy of the course, in the instructor's home.
COURSE_DIR = "course"
SECRET = ".config/robot-motion-course/grading-secret"  # nbgrader_config.py's secret_file
# Accounts below this uid are the system's (root, daemons; useradd's UID_MIN): never a member.
FIRST_UID = 1000


@dataclass(frozen=True)
class Member:
    username: str
    role: str
    first_name: str = ""
    last_name: str = ""


@dataclass(frozen=True)
class Settings:
    """Where the class list, the hub's state and the homes are (see the module's docstring)."""

    class_list: Path
    state: Path
    homes: Path
    runtime: Path
    assignments: str = "*"

    @classmethod
    def from_env(cls, env=os.environ) -> Settings:
        state = Path(env.get("ROBOT_MOTION_HUB_STATE", "/srv/robot-motion-hub"))
        return cls(
            Path(env.get("ROBOT_MOTION_HUB_CLASS", ROOT / "hub" / "class.csv")),
            state,
            Path(env.get("ROBOT_MOTION_HUB_HOMES", "/home")),
            Path(env.get("ROBOT_MOTION_HUB_RUNTIME", state / "runtime")),
            env.get("ROBOT_MOTION_HUB_ASSIGNMENTS", "*"),
        )

    @property
    def exchange(self) -> Path:
        return self.state / "exchange"

    @property
    def hub_dir(self) -> Path:
        return self.state / "hub"

    @property
    def student_config(self) -> Path:
        """The students' servers' Jupyter configuration: a copy of hub/jupyter_config/student,
        outside the checkout their sandbox hides."""
        return self.state / "student-config"

    def student_bin(self) -> Path:
        """The bin folder of the students' Python (:func:`make_student_runtime`)."""
        return self.runtime / STUDENT_RUNTIME / "bin"

    def server_bin(self) -> Path:
        """The bin folder of the Python the members' servers run: the course's venv, or the
        bridge :func:`make_runtime` made when that venv's interpreter is private."""
        bridge = self.runtime / "venv" / "bin"
        return bridge if bridge.exists() else venv_bin()


class ClassListError(ValueError):
    pass


def read_class(path: Path) -> list[Member]:
    """The members of the class list at ``path``, checked: known roles, valid and unique user
    names, exactly one instructor. Each error names its line."""
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        missing = [c for c in COLUMNS[:2] if c not in (reader.fieldnames or [])]
        if missing:
            raise ClassListError(f"{path}: no column {', '.join(missing)} (columns: {COLUMNS})")
        members, seen = [], set()
        for line, row in enumerate(reader, start=2):
            name, role = (row["username"] or "").strip(), (row["role"] or "").strip().lower()
            if not USERNAME.match(name):
                raise ClassListError(
                    f"{path}:{line}: {name!r} is not a user name (lower-case letters, digits, "
                    "_ and -, starting with a letter or _, at most 32)"
                )
            if role not in ROLES:
                raise ClassListError(f"{path}:{line}: role {role!r} is neither of {ROLES}")
            if name in seen:
                raise ClassListError(f"{path}:{line}: {name!r} is listed twice")
            seen.add(name)
            members.append(
                Member(
                    name,
                    role,
                    (row.get("first_name") or "").strip(),
                    (row.get("last_name") or "").strip(),
                )
            )
    instructors = [m for m in members if m.role == "instructor"]
    if len(instructors) != 1:
        raise ClassListError(f"{path}: {len(instructors)} instructors; the hub needs exactly one")
    return members


def instructor(members: list[Member]) -> Member:
    return next(m for m in members if m.role == "instructor")


def venv_bin() -> Path:
    return Path(sys.executable).parent


def user_env(name: str, home: Path, bindir: Path) -> dict[str, str]:
    """The environment of a command run as the user ``name``: ``bindir`` first on PATH."""
    return {
        "HOME": str(home),
        "USER": name,
        "LOGNAME": name,
        "PATH": f"{bindir}:/usr/local/bin:/usr/bin:/bin",
        "LANG": "C.UTF-8",
    }


def usable_by(name: str, bindir: Path) -> bool:
    """Whether the user ``name`` can run the course's Python of ``bindir``."""
    try:
        run_as(name, [str(bindir / "python"), "-c", "import nbgrader, course_tools"], Path("/"))
    except (OSError, RuntimeError):
        return False
    return True


def relocated_python(base: Path, dest: Path) -> Path:
    """The Python installation ``base`` at ``dest``, as hard links (same files, no copy), with
    the interpreter's own copy told to find ``libpython`` beside itself: a pyenv build's
    interpreter looks for it under its build prefix by an absolute RUNPATH, patched here to
    ``$ORIGIN/../lib`` (shorter, padded with NULs). Returns the interpreter."""
    subprocess.run(["cp", "-al", str(base), str(dest)], check=True)
    exe = dest / "bin" / PYTHON
    data = exe.read_bytes()
    old, new = str(base / "lib").encode() + b"\0", b"$ORIGIN/../lib\0"
    if old in data and len(new) <= len(old):
        data = data.replace(old, new.ljust(len(old), b"\0"))
    exe.unlink()  # a file of its own, not a link to the original
    exe.write_bytes(data)
    exe.chmod(0o755)
    return exe


STAMP = "made-from"
#: The interpreter's folder name under lib/ (and its executable's name under bin/).
PYTHON = f"python{sys.version_info.major}.{sys.version_info.minor}"


def runtime_stamp() -> str:
    """What the runtime was made from: the interpreter, and when the venv's packages changed."""
    site = Path(sys.prefix) / "lib" / PYTHON / "site-packages"
    return f"{sys.base_prefix} {site.stat().st_mtime_ns}\n"


def make_runtime(runtime: Path) -> Path:
    """A Python for the members' servers when the course's venv has a private interpreter (a
    pyenv build under /root, mode 700): that interpreter at ``runtime/python``
    (:func:`relocated_python`) and a venv of it at ``runtime/venv`` whose site-packages are the
    course venv's, as hard links (a real folder: the grading sandbox mounts ``sys.prefix``,
    not what links point to), with the venv's scripts re-pointed at it and its share/ and
    etc/ (JupyterLab's assets, the extensions' switches) linked. Made again when the venv's
    packages change. Returns the venv's bin folder."""
    stamp = runtime_stamp()
    if (runtime / STAMP).exists() and (runtime / STAMP).read_text() == stamp:
        return runtime / "venv" / "bin"
    if runtime.exists():
        shutil.rmtree(runtime)
    runtime.mkdir(parents=True)
    python = relocated_python(Path(sys.base_prefix), runtime / "python")
    venv = runtime / "venv"
    linked_venv(python, venv)
    for folder in ("share", "etc"):
        (venv / folder).symlink_to(Path(sys.prefix) / folder)
    (runtime / STAMP).write_text(stamp)
    return venv / "bin"


def linked_venv(python: Path, venv: Path) -> Path:
    """A venv of ``python`` at ``venv`` whose site-packages are the course venv's, as hard links,
    and whose scripts are the course venv's, re-pointed at it. Returns its site-packages."""
    subprocess.run([str(python), "-m", "venv", "--without-pip", str(venv)], check=True)
    lib = venv / "lib" / PYTHON
    shutil.rmtree(lib / "site-packages")
    subprocess.run(
        ["cp", "-al", str(Path(sys.prefix) / "lib" / PYTHON / "site-packages"), str(lib)],
        check=True,
    )
    repoint_scripts(venv_bin(), venv / "bin")
    return lib / "site-packages"


#: The students' venv, in the runtime folder.
STUDENT_RUNTIME = "student"
#: What a student's Python holds of the repository: the library (the course's reading) and the
#: student side of the course machinery, copied; no declaration, no grader, no path back here.
STUDENT_SIDE = (
    "modernrobotics_lib",
    "course_tools/__init__.py",
    "course_tools/common",
    "course_tools/checking",
    "course_tools/student",
)
#: The files of the course's editable install in the venv: they point into the checkout.
EDITABLE = ("__editable__*", "modernrobotics_lib-*.dist-info")


def make_student_runtime(runtime: Path) -> Path:
    """The students' Python, ``runtime/student``: a venv of the interpreter the instructor's
    servers run (:func:`make_runtime`'s relocated one where the course venv's is private) with
    the course venv's third-party packages as hard links, without the course's editable
    install, and with copies of :data:`STUDENT_SIDE`; its scripts re-pointed at it, its share/
    and etc/ hard links too (no link into the checkout). Made again at every setup, so that it
    follows the course's student side. Returns its bin folder."""
    relocated = runtime / "python" / "bin" / PYTHON
    python = relocated if relocated.exists() else Path(sys.base_prefix) / "bin" / PYTHON
    venv = runtime / STUDENT_RUNTIME
    if venv.exists():
        shutil.rmtree(venv)
    runtime.mkdir(parents=True, exist_ok=True)
    install_student_side(linked_venv(python, venv))
    for folder in ("share", "etc"):
        subprocess.run(["cp", "-al", str(Path(sys.prefix) / folder), str(venv)], check=True)
    return venv / "bin"


def install_student_side(site: Path) -> None:
    """The course's editable install taken out of ``site`` (a venv's site-packages) and
    :data:`STUDENT_SIDE` copied in, compiled."""
    for pattern in EDITABLE:
        for path in site.glob(pattern):
            shutil.rmtree(path) if path.is_dir() else path.unlink()
    for rel in STUDENT_SIDE:
        source, dest = ROOT / rel, site / rel
        if source.is_dir():
            shutil.copytree(source, dest, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, dest)
    packages = [str(site / "course_tools"), str(site / "modernrobotics_lib")]
    subprocess.run([sys.executable, "-m", "compileall", "-q", *packages], check=True)


def repoint_scripts(source: Path, dest: Path) -> None:
    """The course venv's scripts (``jupyterhub-singleuser``, ``nbgrader`` ...) in the venv of
    ``dest``, their shebang pointed at its Python."""
    shebang = f"#!{source / 'python'}"
    for script in source.iterdir():
        target = dest / script.name
        if script.is_file() and not target.exists():
            with open(script, "rb") as f:
                first = f.readline().decode(errors="replace").rstrip()
            if first == shebang:
                text = script.read_text()
                target.write_text(f"#!{dest / 'python'}" + text[len(first) :])
                target.chmod(0o755)


def python_home(bindir: Path) -> Path:
    """The Python installation the venv of ``bindir`` was made from (its pyvenv.cfg's home)."""
    cfg = (bindir.parent / "pyvenv.cfg").read_text(encoding="utf-8")
    home = next(
        line.partition("=")[2].strip() for line in cfg.splitlines() if line.startswith("home")
    )
    return Path(home).parent


def student_server_command(settings: Settings, home: Path, argv: list[str]) -> list[str]:
    """``argv`` as a student's server runs it (and so every kernel it starts): in the sandbox
    of :mod:`.server_sandbox`, with the students' Python, their configuration and the
    exchange."""
    bindir = settings.student_bin()
    readable = [bindir.parent, python_home(bindir), settings.student_config]
    return server_sandbox.server_command(
        argv, home=home, readable=readable, writable=[settings.exchange]
    )


def student_config(settings: Settings) -> Path:
    """The students' Jupyter configuration copied where their sandbox shows it."""
    dest = settings.student_config
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(ROOT / "hub" / "jupyter_config" / "student", dest)
    return dest


def run_as(name: str, argv: list[str], cwd: Path, bindir: Path | None = None) -> None:
    """Run ``argv`` as the system user ``name`` (its own uid, group and no other groups)."""
    account = pwd.getpwnam(name)
    home = Path(account.pw_dir)
    result = subprocess.run(
        argv,
        cwd=cwd,
        env=user_env(name, home, bindir or venv_bin()),
        user=account.pw_uid,
        group=account.pw_gid,
        extra_groups=[],
        capture_output=True,
        text=True,
    )
    if result.returncode:
        raise RuntimeError(
            f"{' '.join(argv)} as {name} failed ({result.returncode}):\n"
            f"{result.stdout[-2000:]}{result.stderr[-2000:]}"
        )


def ensure_account(member: Member, homes: Path) -> Path:
    """The system user of ``member`` (created when missing) and its private home."""
    try:
        account = pwd.getpwnam(member.username)
    except KeyError:
        account = None
    if account is not None:
        if account.pw_uid < FIRST_UID:
            raise SystemExit(
                f"{member.username!r} of the class list is a system account (uid "
                f"{account.pw_uid}): the hub would start a server as it; rename the member"
            )
        home = Path(account.pw_dir)
    else:
        home = homes / member.username
        comment = f"{member.first_name} {member.last_name}".strip() or member.username
        subprocess.run(
            ["useradd", "--create-home", "--home-dir", str(home), "--user-group"]
            + ["--shell", "/bin/bash", "--comment", comment, member.username],
            check=True,
        )
    home.chmod(0o700)
    return home


#: The course's folders in the exchange and their modes, as nbgrader's release makes them: the
#: course and outbound/ readable by all, inbound/ writable but not listable by all, its entries
#: in the instructor's group (setgid).
EXCHANGE_COURSE = (("", 0o755), ("outbound", 0o755), ("inbound", 0o2733))


def exchange_course(exchange: Path, owner: str) -> list[str]:
    """The course's folder of the exchange, ``<exchange>/<course id>/`` with outbound/ and
    inbound/, the instructor's, made before any student can make it: nbgrader's release refuses
    a course folder it does not own ("You don't own the directory"), and in the sticky exchange
    only its maker (or root) could remove a student's. A folder someone else made there first
    is renamed aside (never deleted); returns what was set aside, one line each."""
    account = pwd.getpwnam(owner)
    course = exchange / COURSE_ID
    aside = []
    for name, mode in EXCHANGE_COURSE:
        path = course / name if name else course
        if path.is_symlink() or (path.exists() and path.lstat().st_uid != account.pw_uid):
            made_by = path.lstat().st_uid
            moved = path.with_name(f"{path.name}.made-by-uid-{made_by}-{secrets.token_hex(3)}")
            path.rename(moved)
            aside.append(f"{path} was not {owner}'s (uid {made_by}): renamed to {moved}")
        path.mkdir(exist_ok=True)
        os.chown(path, account.pw_uid, account.pw_gid)
        path.chmod(mode)
    return aside


def course_config(exchange: Path) -> str:
    """The instructor's ``nbgrader_config.py`` on the hub: the course's, the exchange, and
    the collect that refuses a submission filed under another's name (:mod:`.exchange`).

    nbgrader reads a course directory's ``nbgrader_config.py`` after every other configuration
    file, so what the hub adds is written into the copy (rewritten at each setup)."""
    return (ROOT / "nbgrader_config.py").read_text() + HUB_CONFIG.format(
        exchange=str(exchange), course_id=COURSE_ID, templates=str(ROOT / "hub" / "templates")
    )


HUB_CONFIG = """
# -- The class on JupyterHub: written by `python -m course_tools.hub setup` (make hub) into the
# instructor's copy of this file at each setup; edit course_tools/hub/classroom.py, not this copy.
c.Exchange.root = {exchange!r}
c.CourseDirectory.course_id = {course_id!r}
# Feedback fetched through the exchange sits in the student's home without feedback/mathjax/:
# its page loads MathJax from the student's own server (hub/templates/offline_feedback).
c.OfflineFeedbackExporter.extra_template_basedirs = [{templates!r}] + list(
    c.OfflineFeedbackExporter.extra_template_basedirs
)
# Anyone may write into the exchange: collect takes a submission only from its claimed student's
# own account and moves any other into refused/ here (course_tools/hub/exchange.py).
c.ExchangeFactory.collect = "course_tools.hub.exchange.OwnerCheckedCollect"
"""


def generated(course: Path) -> set[str]:
    """The assignments the gradebook of ``course`` knows."""
    db = course / "gradebook.db"
    if not db.exists():
        return set()
    with contextlib.closing(sqlite3.connect(db)) as con:
        return {r[0] for r in con.execute("SELECT name FROM assignment")}


def prepare_course(
    teacher: Member,
    home: Path,
    students: list[Member],
    exchange: Path,
    bindir: Path,
    assignments: str = "*",
) -> Path:
    """The instructor's course directory: the course's nbgrader configuration and sources, the
    releases generated there (filling the gradebook with every assignment) and the students."""
    course = home / COURSE_DIR
    name = teacher.username
    run_as(name, ["mkdir", "-p", str(course / "solutions")], home)
    wanted = sorted(p.name for p in (ROOT / "solutions").glob(assignments) if p.is_dir())
    for a in wanted:
        if not (course / "solutions" / a).exists():
            run_as(name, ["cp", "-r", str(ROOT / "solutions" / a), "solutions/"], course)
    config = course / "nbgrader_config.py"
    run_as(name, ["touch", str(config)], course)
    config.write_text(course_config(exchange))
    nbgrader = str(bindir / "nbgrader")
    if set(wanted) - generated(course):  # the releases and the gradebook (made ones skipped)
        run_as(name, [nbgrader, "generate_assignment", assignments], course, bindir)
    roster = course / "class-list-students.csv"
    run_as(name, ["touch", str(roster)], course)
    with open(roster, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["id", "first_name", "last_name"])
        w.writerows([s.username, s.first_name, s.last_name] for s in students)
    run_as(name, [nbgrader, "db", "student", "import", str(roster)], course, bindir)
    secret = home / SECRET
    if not secret.exists():
        run_as(name, ["mkdir", "-p", "-m", "700", str(secret.parent)], home)
        run_as(name, ["touch", str(secret)], home)
        secret.chmod(0o600)
        secret.write_text(secrets.token_hex(32) + "\n")
    return course


def setup(settings: Settings) -> list[Member]:
    """Everything the hub needs before it starts (root only); safe to run again."""
    if os.geteuid() != 0:
        raise SystemExit("course_tools.hub setup creates system users: run it as root")
    members = read_class(settings.class_list)
    settings.state.mkdir(parents=True, exist_ok=True)
    settings.state.chmod(0o755)
    settings.hub_dir.mkdir(exist_ok=True)
    settings.hub_dir.chmod(0o700)
    settings.exchange.mkdir(exist_ok=True)
    settings.exchange.chmod(0o1777)  # everyone writes, only the owner removes (sticky)
    settings.homes.mkdir(parents=True, exist_ok=True)
    homes = {m.username: ensure_account(m, settings.homes) for m in members}
    teacher = instructor(members)
    for line in exchange_course(settings.exchange, teacher.username):
        print(f"warning: {line}", file=sys.stderr, flush=True)
    students = [m for m in members if m.role == "student"]
    if usable_by(teacher.username, venv_bin()):
        for made in ("venv", "python", STAMP):  # the instructor's bridge, no longer needed
            path = settings.runtime / made
            shutil.rmtree(path) if path.is_dir() else path.unlink(missing_ok=True)
        bindir = venv_bin()
    else:
        bindir = make_runtime(settings.runtime)
    make_student_runtime(settings.runtime)
    student_config(settings)
    prepare_course(
        teacher,
        homes[teacher.username],
        students,
        settings.exchange,
        bindir,
        settings.assignments,
    )
    return members


def processes_of(name: str) -> list[int]:
    """The ids of the processes that run as the user ``name``."""
    uid = pwd.getpwnam(name).pw_uid
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            with contextlib.suppress(FileNotFoundError):
                if entry.stat().st_uid == uid:
                    found.append(int(entry.name))
    return found


def remove(settings: Settings, members: list[Member] | None = None) -> None:
    """Delete the accounts of the class list, their processes and their homes (root only)."""
    for m in members if members is not None else read_class(settings.class_list):
        try:
            account = pwd.getpwnam(m.username)
        except KeyError:
            continue
        if account.pw_uid < FIRST_UID:  # never a system account, whatever the list says
            continue
        for pid in processes_of(m.username):
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        subprocess.run(["userdel", "--remove", m.username], capture_output=True)
        home = settings.homes / m.username
        if home.exists():
            shutil.rmtree(home)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.hub",
        description="The class on JupyterHub: accounts from the class list, the exchange, the "
        "instructor's course directory (see docs/instructor-guide.md).",
    )
    parser.add_argument("command", choices=["setup", "remove"])
    args = parser.parse_args(argv)
    settings = Settings.from_env()
    if args.command == "setup":
        members = setup(settings)
        print(
            f"{len(members)} accounts from {settings.class_list}; exchange {settings.exchange}; "
            f"course {settings.homes / instructor(members).username / COURSE_DIR}",
            flush=True,
        )
    else:
        remove(settings)
    return 0


if __name__ == "__main__":
    sys.exit(main())
