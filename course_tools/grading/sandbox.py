"""Where student code runs: a fresh process, in a Linux sandbox when the platform has one.

With Debian's ``bubblewrap`` (``bwrap``) the process gets new namespaces (no network, its own
process tree), sees the system's read-only directories and the Python installation, and
nothing else: not the course directory (``solutions/``, ``gradebook.db``, other students'
folders), not the reference libraries (their folders are masked even inside the Python
installation), not ``/tmp`` or the home directories. It may write only in its own scratch
folder. Resource limits cap its memory, CPU time and file sizes. Where ``bwrap`` is missing or
cannot create namespaces (macOS, Windows, some containers), the process runs with the limits
only, and :func:`sandbox_warning` says so loudly.
"""

from __future__ import annotations

import functools
import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

#: Memory a graded process may map: numpy and a notebook's arrays fit in far less.
MEMORY_LIMIT = 2 * 1024**3
#: CPU seconds a graded process may use in all (each call also has a wall-clock limit).
CPU_LIMIT = 60
#: Largest file a graded process may write.
FILE_LIMIT = 16 * 1024**2
#: The system folders a sandboxed process sees, read-only, where they exist.
SYSTEM_DIRS = ("/usr", "/lib", "/lib32", "/lib64", "/bin", "/sbin", "/etc")


@functools.cache
def bwrap_works() -> bool:
    """Whether bubblewrap is installed and can create the namespaces it needs here."""
    bwrap = shutil.which("bwrap")
    if bwrap is None:
        return False
    probe = [bwrap, "--unshare-all", "--die-with-parent", "--ro-bind", "/", "/", "true"]
    try:
        return subprocess.run(probe, capture_output=True, timeout=10, check=False).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def sandbox_warning() -> str | None:
    """A loud warning when grading is not sandboxed, else None."""
    if bwrap_works():
        return None
    return (
        "NOT SANDBOXED: bubblewrap (bwrap) is missing or cannot create namespaces here, so "
        "student code runs with resource limits only: it can read files this user can read "
        "and reach the network. Install bubblewrap on Linux (apt-get install bubblewrap)."
    )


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


def _limit_resources() -> None:  # runs in the child, before exec
    import resource

    for name, value in LIMITS:
        resource.setrlimit(getattr(resource, name), (value, value))
    os.setsid()


def limited(argv: list[str], limits=KERNEL_LIMITS) -> list[str]:
    """``argv`` started by a small Python that first sets the resource ``limits``: for processes
    that others start (a Jupyter kernel), where no preexec hook can be given."""
    if os.name != "posix":
        return argv
    code = (
        "import os, resource, sys\n"
        f"for name, value in {list(limits)!r}:\n"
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
) -> list[str]:
    """``argv`` in bubblewrap: the system and Python read-only, ``readable`` read-only,
    ``writable`` read-write (the first is the working directory), the installed folders of the
    ``masked`` modules hidden, no network, its own process tree."""
    args = [
        shutil.which("bwrap"),
        "--unshare-all",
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
    for path in [*sorted(prefixes), *map(str, readable)]:
        args += ["--ro-bind", path, path]
    for path in masked_paths(masked):  # an empty read-only folder, or /dev/null for a file
        if path.is_dir():
            args += ["--tmpfs", str(path), "--remount-ro", str(path)]
        else:
            args += ["--ro-bind", "/dev/null", str(path)]
    for path in writable:
        args += ["--bind", str(path), str(path)]
    # Everything else, the mount points bwrap made included, is read-only.
    return [*args, "--remount-ro", "/", "--chdir", str(writable[0]), "--", *argv]


def command(argv: list[str], scratch: Path, forbidden: tuple[str, ...]) -> list[str]:
    """``argv`` (the judge's runner) in the sandbox, run from ``scratch``, where the forbidden
    modules do not exist."""
    if not bwrap_works():
        return argv
    return _bwrap(argv, writable=[scratch], masked=forbidden)


def kernel_command(argv: list[str], workdir: Path, scratch: Path) -> list[str]:
    """A Jupyter kernel's command in the sandbox: it writes only in the notebook's folder
    ``workdir`` and its own ``scratch`` (connection file, sockets); it sees the course's
    library and checks (its test cells import them; they decide nothing), not the course
    directory, the book's library or nbgrader."""
    if not bwrap_works():
        return limited(argv)
    readable = masked_paths(("course_tools", "modernrobotics_lib"))
    return limited(
        _bwrap(
            argv,
            writable=[workdir, scratch],
            readable=readable,
            masked=("modern_robotics", "nbgrader"),
        )
    )


def start(argv: list[str], scratch: Path, forbidden: tuple[str, ...], pass_fds=(), **kwargs):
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
    return subprocess.Popen(
        command(argv, scratch, forbidden),
        cwd=scratch,
        env=env,
        pass_fds=pass_fds,
        preexec_fn=_limit_resources,
        **kwargs,
    )
