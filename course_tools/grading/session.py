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
        self.process = sandbox.start(
            argv,
            self.scratch,
            forbidden,
            pass_fds=(to_child, from_child),
            stdin=quiet,
            stdout=quiet,
            stderr=quiet,
        )
        os.close(to_child)
        os.close(from_child)
        self._buffer = b""

    def request(self, message: dict, timeout: float) -> dict:
        try:
            os.write(self._to_child, (json.dumps(message) + "\n").encode())
        except OSError:
            raise RunnerDied(self._how_it_ended()) from None
        deadline = time.monotonic() + timeout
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


@dataclass
class Session:
    """The student's code cells, run in a :class:`Runner` started on first use and started
    again (without the cell to blame) when one hangs or ends the process."""

    cells: list[tuple[str, str]]  # (label, source)
    forbidden: tuple[str, ...] = FORBIDDEN
    skipped: dict[str, str] = field(default_factory=dict)  # label -> why
    findings: list[tuple[str, str, str]] = field(default_factory=list)  # (where, kind, text)
    dead: dict[str, str] = field(default_factory=dict)  # function -> why it can't be called
    _runner: Runner | None = None

    def runner(self) -> Runner:
        while self._runner is None:
            runner = Runner(self.forbidden)
            try:
                for label, source in self.cells:
                    if label in self.skipped:
                        continue
                    try:
                        reply = runner.request({"op": "cell", "source": source}, CELL_TIMEOUT)
                    except RunnerDied as died:
                        self.skipped[label] = str(died)
                        raise
                    self._note(label, reply)
                self._runner = runner
            except RunnerDied:
                runner.close()
        return self._runner

    def _note(self, where: str, reply: dict) -> None:
        for finding in reply.get("findings", []):
            if isinstance(finding, list) and len(finding) == 2:
                kind, text = str(finding[0]), str(finding[1])
                if kind == "reference" and text.split()[-1].split(".")[0] not in REFERENCE:
                    kind = "grader"  # course_tools, nbgrader
                entry = (where, kind, text)
                if entry not in self.findings:
                    self.findings.append(entry)

    def call(self, name: str, args: tuple) -> dict:
        if name in self.dead:
            raise RunnerDied(self.dead[name])
        runner = self.runner()
        try:
            reply = runner.request(
                {"op": "call", "name": name, "args": [encode(a) for a in args]}, CALL_TIMEOUT
            )
        except RunnerDied as died:
            runner.close()
            self._runner = None
            self.dead[name] = f"{died}; the remaining cases were not run"
            raise
        self._note(name, reply)
        return reply

    def close(self) -> None:
        if self._runner is not None:
            self._runner.close()
            self._runner = None
