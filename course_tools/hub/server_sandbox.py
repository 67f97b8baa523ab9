"""A student's server on the hub in a sandbox of its own (Debian's bubblewrap, run as the
student: a user namespace, no privilege).

Inside, the server and every kernel it starts see the system's read-only folders, the class's
student Python (:func:`course_tools.hub.classroom.make_student_runtime`: the library and the
student side of the course, no declaration, no grader), the student servers' configuration,
the exchange and the student's own home; nothing else: not the checkout the hub runs from
(``solutions/`` and its hidden tests, the banks, ``nbgrader_config.py``), not the instructor's
course, the gradebook or the grading secret, not the other homes or the hub's state. It keeps
the network (the server answers the hub and its proxy on loopback) and gets its own process
tree, ``/tmp`` and ``/dev``. Where bubblewrap cannot run, the server runs as the student's user
alone and :func:`unsandboxed_warning` says what that leaves readable.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from ..common.bwrap import SYSTEM_DIRS, bwrap_works


def server_command(
    argv: list[str], *, home: Path, readable: list[Path], writable: list[Path]
) -> list[str]:
    """``argv`` in the sandbox: the system and ``readable`` read-only, ``home`` (the working
    directory) and ``writable`` read-write. ``argv`` unchanged where bubblewrap cannot run."""
    if not bwrap_works():
        return argv
    args = [shutil.which("bwrap"), "--die-with-parent", "--new-session"]
    args += ["--unshare-pid", "--unshare-ipc", "--unshare-uts", "--unshare-cgroup-try"]
    args += ["--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp"]
    for folder in SYSTEM_DIRS:
        if os.path.isdir(folder):
            args += ["--ro-bind", folder, folder]
    for path in readable:
        args += ["--ro-bind", str(path), str(path)]
    for path in [home, *writable]:
        args += ["--bind", str(path), str(path)]
    return [*args, "--chdir", str(home), "--", *argv]


def unsandboxed_warning() -> str | None:
    """What a student can read where the servers cannot be sandboxed, else None."""
    if bwrap_works():
        return None
    return (
        "NOT SANDBOXED: bubblewrap (bwrap) is missing or cannot create user namespaces here, "
        "so the students' servers run as their own users only: each can read every file the "
        "system leaves readable to all, the course's checkout with its solutions/ among them. "
        "Install bubblewrap (apt-get install bubblewrap) before a class uses this hub."
    )
