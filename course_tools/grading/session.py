"""The student's process: one fresh sandboxed Python (:mod:`.sandbox`) running the student's
code cells (:mod:`.runner`) and serving calls of their functions over pipes, as JSON lines.

A :class:`Session` starts its :class:`Runner` on first use and starts it again, without the cell
to blame, when a cell hangs or ends the process; a function whose call did so is dead for the
rest of the notebook.
"""

from __future__ import annotations

import contextlib
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from . import sandbox
from .cgroup import MemoryGroup
from .runner import encode

#: Modules a solution may not use: the course's reference, the book's library, the grader.
FORBIDDEN = ("modernrobotics_lib", "modern_robotics", "course_tools", "nbgrader")
#: Which of them are the reference (the others are the grader).
REFERENCE = ("modernrobotics_lib", "modern_robotics")
#: Wall-clock seconds one call of a student's function may take: the cases take milliseconds.
CALL_TIMEOUT = 3.0
#: Wall-clock seconds the student's cells may take to run (imports, definitions).
CELL_TIMEOUT = 10.0
RUNNER = Path(__file__).with_name("runner.py")
#: Bytes of calls sent ahead of their results (:meth:`Session.send_ahead`): well within the
#: 64 KiB a Linux pipe holds, so that sending them never waits.
AHEAD_BYTES = 32 * 1024


@dataclass(frozen=True)
class Budget:
    """What judging one notebook may cost; past a limit, that function (or the rest of the
    notebook) scores 0, with the reason. Honest notebooks use a small fraction of each: a
    solved assignment is judged in about a second, a call takes milliseconds, a value a few
    hundred bytes. ``nbgrader_config.py`` sets them (``JudgeSubmission``)."""

    #: Wall-clock seconds for the whole notebook: every cell and every call.
    notebook_seconds: float = 60.0
    #: Wall-clock seconds for one function across all its cases and parts.
    function_seconds: float = 15.0
    #: Wall-clock seconds for one call, and for one cell of the student's code.
    call_seconds: float = CALL_TIMEOUT
    cell_seconds: float = CELL_TIMEOUT
    #: Bytes of one reply of the student's process: a returned value and its arguments.
    reply_bytes: int = 1 << 20
    #: Findings kept for the report (the first ones; the rest are counted).
    findings: int = 100
    #: Fresh processes after one hung or ended: each reruns the student's cells.
    restarts: int = 3


class RunnerDied(Exception):
    """The student's process ended or hung: the message says how, in plain words."""


class Runner:
    """One fresh sandboxed process running the student's cells, serving calls."""

    def __init__(self, forbidden: tuple[str, ...]):
        self.scratch = Path(tempfile.mkdtemp(prefix="judge-"))
        shutil.copy(RUNNER, self.scratch / "runner.py")
        to_child, self._to_child = os.pipe()
        self._from_child, from_child = os.pipe()
        argv = [
            sys.executable,
            "-I",
            "runner.py",
            str(to_child),
            str(from_child),
            ",".join(forbidden),
        ]
        quiet = subprocess.DEVNULL
        self.group = MemoryGroup.create(sandbox.MEMORY_LIMIT)  # the whole tree's memory
        self.process = sandbox.start(
            argv,
            self.scratch,
            forbidden,
            pass_fds=(to_child, from_child),
            group=self.group,
            stdin=quiet,
            stdout=quiet,
            stderr=quiet,
        )
        os.close(to_child)
        os.close(from_child)
        os.set_blocking(self._to_child, False)
        self._buffer = b""

    def request(self, message: bytes | None, timeout: float, limit: int = 1 << 20) -> dict:
        """Send ``message`` (a JSON line; None: it was sent ahead) and return the reply, both
        within ``timeout`` seconds."""
        deadline = time.monotonic() + timeout
        if message is not None:
            self.send(message, deadline)
        while b"\n" not in self._buffer:
            left = deadline - time.monotonic()
            ready, _, _ = select.select([self._from_child], [], [], max(left, 0))
            if not ready:
                self.close()
                raise RunnerDied(f"did not return within {timeout:g} s")
            chunk = os.read(self._from_child, 1 << 20)
            if not chunk:
                raise RunnerDied(self._how_it_ended())
            self._buffer += chunk
            if len(self._buffer) > limit:
                self.close()
                raise RunnerDied(
                    f"returned more than {limit // 1024} KiB (a value that large is no answer)"
                )
        line, _, self._buffer = self._buffer.partition(b"\n")
        try:
            reply = json.loads(line)
        except (ValueError, RecursionError):
            self.close()
            raise RunnerDied(
                "wrote something that is not a reply (it tampered with the judge's channel)"
            ) from None
        if not isinstance(reply, dict):
            raise RunnerDied("wrote something that is not a reply")
        return reply

    def send(self, message: bytes, deadline: float) -> None:
        """Write ``message`` to the process by ``deadline`` (the pipe is non-blocking: a process
        that stops reading its requests cannot hold the judge up)."""
        data = memoryview(message)
        while data:
            _, ready, _ = select.select(
                [], [self._to_child], [], max(deadline - time.monotonic(), 0)
            )
            if not ready:
                self.close()
                raise RunnerDied("stopped reading the judge's requests")
            try:
                data = data[os.write(self._to_child, data) :]
            except BlockingIOError:
                continue
            except OSError:
                raise RunnerDied(self._how_it_ended()) from None

    def _how_it_ended(self) -> str:
        try:
            code = self.process.wait(timeout=5)
        except Exception:
            self.close()
            return "your code ended the Python process"
        if code == -signal.SIGXCPU or code == -signal.SIGKILL:
            return f"your code used more than the {sandbox.CPU_LIMIT} s of CPU time allowed"
        if code < 0:
            return (
                f"your code ended the Python process (signal {-code}: {signal.Signals(-code).name})"
            )
        return f"your code ended the Python process (exit status {code})"

    def close(self) -> None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(self.process.pid, signal.SIGKILL)
        with contextlib.suppress(Exception):
            self.process.wait(timeout=5)
        for fd in (self._to_child, self._from_child):
            with contextlib.suppress(OSError):
                os.close(fd)
        self._to_child = self._from_child = -1
        shutil.rmtree(self.scratch, ignore_errors=True)
        if self.group is not None:
            self.group.remove()


@dataclass
class Session:
    """The student's code cells, run in a :class:`Runner` started on first use and started
    again (without the cell to blame) when one hangs or ends the process, within ``budget``."""

    cells: list[tuple[str, str]]  # (label, source)
    forbidden: tuple[str, ...] = FORBIDDEN
    budget: Budget = field(default_factory=Budget)
    skipped: dict[str, str] = field(default_factory=dict)  # label -> why
    findings: list[tuple[str, str, str]] = field(default_factory=list)  # (where, kind, text)
    dead: dict[str, str] = field(default_factory=dict)  # function -> why it can't be called
    exhausted: str | None = None  # why nothing more of this notebook runs
    _runner: Runner | None = None
    _starts: int = 0
    _deadline: float | None = None
    _spent: dict[str, float] = field(default_factory=dict)  # function -> seconds of calls
    _seen: set = field(default_factory=set)
    _dropped: int = 0
    _ahead: list[tuple[str, bytes]] = field(default_factory=list)  # calls sent ahead, in order

    def runner(self) -> Runner:
        if self._deadline is None:
            self._deadline = time.monotonic() + self.budget.notebook_seconds
        while self._runner is None:
            if self.exhausted:
                raise RunnerDied(self.exhausted)
            if self._starts > self.budget.restarts:
                self.exhausted = (
                    f"your code hung or ended the Python process {self._starts} times, so "
                    "the rest of this notebook was not run"
                )
                raise RunnerDied(self.exhausted)
            self._starts += 1
            runner = Runner(self.forbidden)
            try:
                for label, source in self.cells:
                    if label in self.skipped:
                        continue
                    try:
                        reply = self._request(runner, _line({"op": "cell", "source": source}), None)
                    except RunnerDied as died:
                        self.skipped[label] = str(died)
                        raise
                    self._note(label, reply)
                self._runner = runner
            except RunnerDied:
                runner.close()
            except BaseException:  # whatever went wrong, no runner outlives its session
                runner.close()
                raise
        return self._runner

    def _request(self, runner: Runner, message: bytes | None, name: str | None) -> dict:
        """One request (None: a call sent ahead), within the call's or the cell's limit and
        what is left of the notebook's and (for a call) the function's budget."""
        budget = self.budget
        left = self._deadline - time.monotonic()
        if left <= 0:
            raise self._exhaust()
        limit = budget.cell_seconds
        if name is not None:
            limit = min(budget.call_seconds, budget.function_seconds - self._spent.get(name, 0))
        started = time.monotonic()
        try:
            return runner.request(message, min(limit, left), budget.reply_bytes)
        except RunnerDied:
            took = time.monotonic() - started
            if took >= left:
                raise self._exhaust() from None
            if name is not None and limit < budget.call_seconds and took >= limit:
                raise RunnerDied(
                    f"used the {budget.function_seconds:g} s one function may take across its cases"
                ) from None
            raise
        finally:
            if name is not None:
                self._spent[name] = self._spent.get(name, 0) + time.monotonic() - started

    def _exhaust(self) -> RunnerDied:
        self.exhausted = (
            f"this notebook used the {self.budget.notebook_seconds:g} s it may take to be "
            "judged, so the rest of it was not run"
        )
        return RunnerDied(self.exhausted)

    def _note(self, where: str, reply: dict) -> None:
        for finding in reply.get("findings", []):
            if isinstance(finding, list) and len(finding) == 2:
                kind, text = str(finding[0])[:40], str(finding[1])[:300]
                if (
                    kind == "reference"
                    and text.split()[-1:]
                    and (text.split()[-1].split(".")[0] not in REFERENCE)
                ):
                    kind = "grader"  # course_tools, nbgrader
                self.add_finding((where, kind, text))

    def add_finding(self, entry: tuple[str, str, str]) -> None:
        """Keep ``entry`` once; past the budget's number of findings, only count it."""
        if entry in self._seen:
            return
        if len(self.findings) >= self.budget.findings:
            self._dropped += 1
            return
        self._seen.add(entry)
        self.findings.append(entry)

    @property
    def dropped(self) -> int:
        """Findings past the budget, counted but not kept."""
        return self._dropped

    def call(self, name: str, args: tuple) -> dict:
        if name in self.dead:
            raise RunnerDied(self.dead[name])
        message = _call_line(name, args)
        if self._ahead and self._ahead[0] != (name, message):
            self._drain()
        runner = self.runner()
        sent = bool(self._ahead)
        if sent:
            self._ahead.pop(0)
        try:
            reply = self._request(runner, None if sent else message, name)
        except RunnerDied as died:
            self._lose_runner(name, died)
            raise
        self._note(name, reply)
        return reply

    def send_ahead(self, name: str, calls: list[tuple]) -> None:
        """Send the calls of ``name`` on each of ``calls`` (argument tuples) before they are
        made: the student's process runs one while the judge checks the result of the last,
        instead of both waiting for each other (about 200 calls a notebook). They must then be
        made in this order (:meth:`call` answers them from what comes back; a call out of
        order first takes the replies of those sent ahead). At most :data:`AHEAD_BYTES`, a part
        of what a pipe holds, are in flight."""
        if self._ahead or name in self.dead:
            return
        try:
            runner = self.runner()
        except RunnerDied:
            return  # exhausted: the calls say so themselves
        lines, size = [], 0
        for args in calls:
            line = _call_line(name, args)
            size += len(line)
            if size > AHEAD_BYTES:
                break
            lines.append(line)
        deadline = time.monotonic() + self.budget.call_seconds
        try:
            for line in lines:
                runner.send(line, deadline)
                self._ahead.append((name, line))
        except RunnerDied as died:
            self._lose_runner(name, died)

    def _drain(self) -> None:
        """Take the replies of the calls sent ahead, each within its own limits."""
        while self._ahead and self._runner is not None:
            name, _ = self._ahead.pop(0)
            try:
                self._note(name, self._request(self._runner, None, name))
            except RunnerDied as died:
                self._lose_runner(name, died)
        self._ahead.clear()

    def _lose_runner(self, name: str, died: RunnerDied) -> None:
        """The process hung or ended in a call of ``name``: that function is dead."""
        if self._runner is not None:
            self._runner.close()
            self._runner = None
        self._ahead.clear()
        self.dead[name] = f"{died}; the remaining cases were not run"

    def close(self) -> None:
        self._ahead.clear()
        if self._runner is not None:
            self._runner.close()
            self._runner = None


def _line(message: dict) -> bytes:
    return (json.dumps(message) + "\n").encode()


def _call_line(name: str, args: tuple) -> bytes:
    return _line({"op": "call", "name": name, "args": [encode(a) for a in args]})
