"""A bound on the memory of a sandbox's whole process tree: a Linux control group of its own.

Each process of a sandbox has its own memory limit (``RLIMIT_AS``) and a sandbox at most
:data:`~.sandbox.PROCESS_LIMIT` processes, but a tree of processes could still add up. Where the
grader may make control groups (root, with the memory controller mounted: cgroup v1's
``memory`` hierarchy, or cgroup v2 where this process's group delegates ``memory``), a sandbox's
first process is put into a group of its own whose memory limit is the tree's; its children
inherit the group, and the kernel's out-of-memory killer ends one of them past the limit. Where
groups cannot be made, :func:`MemoryGroup.create` returns None and the per-process limits
remain.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import signal
import time
from pathlib import Path

ROOT = Path("/sys/fs/cgroup")
_numbers = itertools.count()


def _own_group() -> tuple[Path, str] | None:
    """This process's memory group folder and the name of its limit file, or None."""
    try:
        lines = Path("/proc/self/cgroup").read_text().splitlines()
    except OSError:
        return None
    for line in lines:
        _, controllers, path = line.split(":", 2)
        if "memory" in controllers.split(","):  # cgroup v1
            return ROOT / "memory" / path.lstrip("/"), "memory.limit_in_bytes"
    for line in lines:
        if line.startswith("0::"):  # cgroup v2: only where "memory" is delegated to children
            folder = ROOT / line[3:].lstrip("/")
            with contextlib.suppress(OSError):
                if "memory" in (folder / "cgroup.subtree_control").read_text().split():
                    return folder, "memory.max"
    return None


class MemoryGroup:
    """A control group that bounds the memory of the processes put into it."""

    def __init__(self, folder: Path):
        self.folder = folder

    @classmethod
    def create(cls, limit: int) -> MemoryGroup | None:
        """A new group of ``limit`` bytes under this process's own, or None where none can be
        made (not root, no memory controller, a container that does not delegate it)."""
        own = _own_group() if os.geteuid() == 0 else None
        if own is None:
            return None
        parent, limit_file = own
        folder = parent / f"course-sandbox-{os.getpid()}-{next(_numbers)}"
        try:
            folder.mkdir()
            (folder / limit_file).write_text(str(limit))
        except OSError:
            with contextlib.suppress(OSError):
                folder.rmdir()
            return None
        return cls(folder)

    @property
    def procs(self) -> Path:
        """The file a process writes its pid into to join the group (before it starts any
        child: children inherit the group of their parent when they start)."""
        return self.folder / "cgroup.procs"

    def remove(self) -> None:
        """End every process still in the group, then remove it (waiting, up to a second, for
        the processes to be gone)."""
        for _ in range(50):
            with contextlib.suppress(OSError, ValueError):
                for pid in self.procs.read_text().split():
                    os.kill(int(pid), signal.SIGKILL)
            try:
                self.folder.rmdir()
                return
            except FileNotFoundError:
                return
            except OSError:  # busy: its processes are still ending
                time.sleep(0.02)
