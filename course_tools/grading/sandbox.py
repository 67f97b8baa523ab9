"""Where student code runs: a fresh process, in a Linux sandbox when the platform has one.

With Debian's ``bubblewrap`` (``bwrap``) the process gets new namespaces (no network, its own
process tree), sees the system's read-only directories and the Python installation, and
nothing else: not the course directory (``solutions/``, ``gradebook.db``, other students'
folders), not the reference libraries (their folders are masked even inside the Python
installation), not ``/tmp`` or the home directories. It may write only in its own scratch
folder. When root grades, the process runs as a user id of its own that no account has
(:func:`sandbox_ids`), so files only root may read stay unreadable and its process-count limit
is its own. Resource limits cap its memory, CPU time, file sizes and processes. Where ``bwrap``
is missing or
cannot create namespaces (macOS, Windows, some containers), the process runs with the limits
only, and :func:`sandbox_warning` says so loudly.
"""

from __future__ import annotations

import functools
import importlib.util
import itertools
import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

from ..common.bwrap import NOT_SANDBOXED, SYSTEM_DIRS, bwrap_works

#: Memory a graded process may map: numpy and a notebook's arrays fit in far less. It also
#: bounds the memory of a judged process's whole tree where control groups can be made
#: (:mod:`.cgroup`); a kernel's tree gets twice as much.
MEMORY_LIMIT = 2 * 1024**3
#: CPU seconds a graded process may use in all (each call also has a wall-clock limit).
CPU_LIMIT = 60
#: Largest file a graded process may write.
FILE_LIMIT = 16 * 1024**2
#: Processes and threads one sandbox may run at once when it has a user id of its own: the
#: runner needs one; a kernel a dozen threads. A fork bomb stops here.
PROCESS_LIMIT = 64
#: The first user (and group) id of the sandboxes when root grades: ids no account has.
FIRST_SANDBOX_ID = 200_000
_sandbox_number = itertools.count()


def sandbox_ids() -> tuple[int, int] | None:
    """The unprivileged (uid, gid) a new sandbox runs as when the grader is root, one pair per
    sandbox (a process-count limit counts the processes of a user id), or None when the grader
    is not root: then the sandbox runs as the grader, in a user namespace."""
    if os.geteuid() != 0:
        return None
    n = FIRST_SANDBOX_ID + (os.getpid() % 4096) * 64 + next(_sandbox_number) % 64
    return n, n


def sandbox_warning() -> str | None:
    """A loud warning when grading is not sandboxed, else None."""
    return None if bwrap_works() else NOT_SANDBOXED


@functools.cache
def masked_paths(forbidden: tuple[str, ...]) -> tuple[Path, ...]:
    """Where the forbidden modules are installed (without importing them)."""
    out = []
    for name in forbidden:
        try:
            spec = importlib.util.find_spec(name)
        except (ImportError, ValueError):
            continue
        if spec is None:
            continue
        for location in spec.submodule_search_locations or [spec.origin]:
            if location and os.path.exists(location):
                out.append(Path(location).resolve())
    return tuple(out)


#: The limits of a judged process, as (resource name, value) pairs of the ``resource`` module.
LIMITS = (
    ("RLIMIT_AS", MEMORY_LIMIT),
    ("RLIMIT_CPU", CPU_LIMIT),
    ("RLIMIT_FSIZE", FILE_LIMIT),
    ("RLIMIT_CORE", 0),
)
#: A kernel runs a whole notebook: twice the memory and four times the CPU time of a judged one.
KERNEL_LIMITS = (
    ("RLIMIT_AS", 2 * MEMORY_LIMIT),
    ("RLIMIT_CPU", 4 * CPU_LIMIT),
    ("RLIMIT_FSIZE", FILE_LIMIT),
    ("RLIMIT_CORE", 0),
)


def with_process_limit(limits, ids: tuple[int, int] | None):
    """``limits`` and, for a sandbox with a user id of its own, the process-count limit (for the
    grader's own id it would count every process of the grader)."""
    return (*limits, ("RLIMIT_NPROC", PROCESS_LIMIT)) if ids is not None else tuple(limits)


def _limiter(limits, group=None):
    procs = str(group.procs) if group is not None else None

    def limit_resources() -> None:  # runs in the child, before exec
        import resource

        if procs is not None:  # join the tree's memory group before any child starts
            with open(procs, "w") as f:
                f.write(str(os.getpid()))
        for name, value in limits:
            resource.setrlimit(getattr(resource, name), (value, value))
        os.setsid()

    return limit_resources


def limited(argv: list[str], limits=KERNEL_LIMITS, group=None) -> list[str]:
    """``argv`` started by a small Python that first sets the resource ``limits`` (and joins the
    memory ``group``, a :class:`~.cgroup.MemoryGroup`): for processes that others start (a
    Jupyter kernel), where no preexec hook can be given."""
    if os.name != "posix":
        return argv
    join = f"open({str(group.procs)!r}, 'w').write(str(os.getpid()))\n" if group is not None else ""
    code = (
        "import os, resource, sys\n" + join + f"for name, value in {list(limits)!r}:\n"
        "    resource.setrlimit(getattr(resource, name), (value, value))\n"
        "os.execvp(sys.argv[1], sys.argv[1:])"
    )
    return [sys.executable, "-I", "-c", code, *argv]


def _bwrap(
    argv: list[str],
    *,
    writable: list[Path],
    readable: list[Path] = (),
    masked: tuple[str, ...] = (),
    ids: tuple[int, int] | None = None,
) -> list[str]:
    """``argv`` in bubblewrap: the system and Python read-only, ``readable`` read-only,
    ``writable`` read-write (the first is the working directory), the installed folders of the
    ``masked`` modules hidden, no network, its own process tree; run as ``ids`` (uid, gid)
    when given (root grading: no user namespace, so that the ids are real ones)."""
    if ids is None:
        namespaces = ["--unshare-all"]
    else:
        namespaces = [f"--unshare-{n}" for n in ("ipc", "pid", "net", "uts", "cgroup-try")]
    args = [
        shutil.which("bwrap"),
        *namespaces,
        "--die-with-parent",
        "--new-session",
        "--dev",
        "/dev",
        "--proc",
        "/proc",
    ]
    for d in SYSTEM_DIRS:
        if os.path.isdir(d):
            args += ["--ro-bind", d, d]
    prefixes = {os.path.realpath(sys.prefix), os.path.realpath(sys.base_prefix), sys.prefix}
    made: set[str] = set()
    for path in [*sorted(prefixes), *map(str, readable)]:
        args += [*_parents(path, made), "--ro-bind", path, path]
    for path in masked_paths(masked):  # an empty read-only folder, or /dev/null for a file
        if path.is_dir():
            args += ["--tmpfs", str(path), "--remount-ro", str(path)]
        else:
            args += ["--ro-bind", "/dev/null", str(path)]
    for path in writable:
        if ids is not None:
            os.chown(path, *ids)
        args += [*_parents(str(path), made), "--bind", str(path), str(path)]
    # Everything else, the mount points bwrap made included, is read-only.
    args += ["--remount-ro", "/", "--chdir", str(writable[0]), "--"]
    if ids is not None:  # root's privileges end here, once the mounts are made
        uid, gid = ids
        args += ["setpriv", f"--reuid={uid}", f"--regid={gid}", "--clear-groups", "--no-new-privs"]
        args += ["--"]
    return [*args, *argv]


def _parents(path: str, made: set[str]) -> list[str]:
    """bwrap's options that make the folders above ``path`` traversable by anyone (bwrap makes
    them 0700, which an unprivileged user id cannot enter)."""
    out = []
    parent = Path(path).parent
    for folder in reversed([parent, *parent.parents]):
        if str(folder) != "/" and str(folder) not in made:
            made.add(str(folder))
            out += ["--perms", "0755", "--dir", str(folder)]
    return out


def command(
    argv: list[str], scratch: Path, forbidden: tuple[str, ...], ids: tuple[int, int] | None = None
) -> list[str]:
    """``argv`` (the judge's runner) in the sandbox, run from ``scratch``, where the forbidden
    modules do not exist."""
    if not bwrap_works():
        return argv
    return _bwrap(argv, writable=[scratch], masked=forbidden, ids=ids)


def kernel_command(
    argv: list[str],
    workdir: Path,
    scratch: Path,
    ids: tuple[int, int] | None = None,
    group=None,
) -> list[str]:
    """A Jupyter kernel's command in the sandbox: it writes only in the notebook's folder
    ``workdir`` and its own ``scratch`` (connection file, sockets); it sees the course's
    library and checks (its test cells import them; they decide nothing), not the course
    directory, the book's library or nbgrader. Nor debugpy: a graded run has no debugger,
    and ipykernel, which imports it when it is there, starts 0.15 s sooner without it."""
    if not bwrap_works():
        return limited(argv, group=group)
    readable = masked_paths(("course_tools", "modernrobotics_lib"))
    return limited(
        _bwrap(
            argv,
            writable=[workdir, scratch],
            readable=readable,
            masked=("modern_robotics", "nbgrader", "debugpy"),
            ids=ids,
        ),
        with_process_limit(KERNEL_LIMITS, ids),
        group,
    )


def copy_regular_files(source: Path, dest: Path) -> list[str]:
    """Copy the regular files under ``source`` into the new folder ``dest`` (for a process that
    must not write where they came from); return what was left out: symlinks, FIFOs, devices,
    sockets, and files with other hard links (their content belongs to another name)."""
    dest.mkdir(parents=True)
    skipped = []
    for folder, subfolders, files in os.walk(source):  # does not follow symlinked folders
        here = Path(folder)
        for name in subfolders:
            if (here / name).is_symlink():
                skipped.append(str((here / name).relative_to(source)))
            else:
                (dest / (here / name).relative_to(source)).mkdir()
        for name in files:
            path = here / name
            info = path.lstat()
            if stat.S_ISREG(info.st_mode) and info.st_nlink == 1:
                shutil.copyfile(path, dest / path.relative_to(source), follow_symlinks=False)
            else:
                skipped.append(str(path.relative_to(source)))
    return skipped


def start(
    argv: list[str], scratch: Path, forbidden: tuple[str, ...], pass_fds=(), group=None, **kwargs
):
    """Start ``argv`` in the sandbox with the resource limits; a ``subprocess.Popen``."""
    env = {
        "PATH": "/usr/bin:/bin",
        "OPENBLAS_NUM_THREADS": "1",
        "OMP_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        "HOME": str(scratch),
        "MPLBACKEND": "Agg",
    }
    for key in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"):  # see the machine notes: keep them
        if key in os.environ:
            env[key] = os.environ[key]
    ids = sandbox_ids() if bwrap_works() else None
    return subprocess.Popen(
        command(argv, scratch, forbidden, ids),
        cwd=scratch,
        env=env,
        pass_fds=pass_fds,
        preexec_fn=_limiter(with_process_limit(LIMITS, ids), group),
        **kwargs,
    )
