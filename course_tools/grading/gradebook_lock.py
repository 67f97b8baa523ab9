"""The gradebook's lock: concurrent graders of one course take turns at its SQLite gradebook.

:func:`serialise_gradebook` makes every ``nbgrader.api.Gradebook`` of the process hold an
exclusive lock on ``gradebook.db.lock`` (beside the gradebook, fcntl) from its creation to its
``close``. nbgrader opens a gradebook for each short step that reads or writes it, never across
the kernel's or the judge's run, so graders run their notebooks in parallel and write in turn
(concurrent SQLite writers otherwise fail with "database is locked" past the busy timeout).
nbgrader offers no hook for this, hence the wrapping of its class, in this module alone.
"""

from __future__ import annotations

import contextlib
import fcntl
import time
from pathlib import Path

LOCK_NAME = "gradebook.db.lock"


class GradebookLock:
    """A re-entrant (within the process) exclusive fcntl lock on a file."""

    def __init__(self, path: Path):
        self.path, self.depth, self.handle = path, 0, None
        self.waited = self.held = 0.0  # seconds spent waiting for it, and holding it
        self._since = 0.0

    def acquire(self) -> None:
        if self.depth == 0:
            handle = open(self.path, "a")  # noqa: SIM115 (held until release)
            start = time.perf_counter()
            fcntl.flock(handle, fcntl.LOCK_EX)
            self._since = time.perf_counter()
            self.waited += self._since - start
            self.handle = handle
        self.depth += 1

    def release(self) -> None:
        if self.depth == 0:
            return
        self.depth -= 1
        if self.depth == 0:
            self.held += time.perf_counter() - self._since
            fcntl.flock(self.handle, fcntl.LOCK_UN)
            self.handle.close()
            self.handle = None

    def reset(self) -> None:
        while self.depth:
            self.release()


LOCKS: dict[Path, GradebookLock] = {}


def lock_for(root: Path) -> GradebookLock:
    path = Path(root) / LOCK_NAME
    return LOCKS.setdefault(path, GradebookLock(path))


@contextlib.contextmanager
def gradebook_lock(root: Path):
    lock = lock_for(root)
    lock.acquire()
    try:
        yield
    finally:
        lock.release()


def serialise_gradebook(root: Path) -> GradebookLock:
    """Make every ``nbgrader.api.Gradebook`` of this process hold the course's gradebook lock
    from its creation to its ``close`` (nbgrader's modules all use the one class)."""
    from nbgrader import api

    lock = lock_for(root)
    if getattr(api.Gradebook, "_course_tools_locked", False):
        return lock
    init, close = api.Gradebook.__init__, api.Gradebook.close

    def locked_init(self, *args, **kwargs):
        lock.acquire()
        self._course_tools_lock = lock
        try:
            init(self, *args, **kwargs)
        except BaseException:
            self._course_tools_lock = None
            lock.release()
            raise

    def locked_close(self):
        try:
            close(self)
        finally:
            held = getattr(self, "_course_tools_lock", None)
            if held is not None:
                self._course_tools_lock = None
                held.release()

    api.Gradebook.__init__ = locked_init
    api.Gradebook.close = locked_close
    api.Gradebook._course_tools_locked = True
    return lock
