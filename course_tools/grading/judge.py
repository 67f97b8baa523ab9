"""The judge: the verdict of every graded cell, reached where student code cannot reach it.

The student's kernel runs the notebook as nbgrader always does, but its test cells decide
nothing. The judge runs the student's code cells again in a fresh, sandboxed process
(:mod:`.sandbox`, :mod:`.runner`), sends it the inputs of each case and gets back plain values
(JSON, no pickle); the expected values are computed and compared here, in nbgrader's own
process, by the exercise's check. Nothing the student's code patches, defines or returns (an
object with a forged ``__eq__``, an ndarray subclass, a patched numpy or grader) can change a
verdict. A function that uses the reference libraries or touches the grader scores 0, with
what was found; one that crashes, ends the process, never returns or eats the memory costs only
its own points, with a message in plain words.

Graded cases of the random and edge parts come from a seed made of an instructor secret, the
student and the assignment (:func:`graded_seed`); without a secret (the self-check) the public
seeds are used.
"""

from __future__ import annotations

import ast
import contextlib
import io
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import sandbox
from .harness import CheckFailed, seed_from
from .runner import encode

#: Modules a solution may not use: the course's reference, the book's library, the grader.
FORBIDDEN = ("modernrobotics_lib", "modern_robotics", "course_tools", "nbgrader")
#: Which of them are the reference (the others are the grader).
REFERENCE = ("modernrobotics_lib", "modern_robotics")
#: Wall-clock seconds one call of a student's function may take: the cases take milliseconds.
CALL_TIMEOUT = 3.0
#: Wall-clock seconds the student's cells may take to run (imports, definitions).
CELL_TIMEOUT = 10.0
#: The environment variable that holds the instructor's secret for per-student cases.
SECRET_ENV = "COURSE_GRADING_SECRET"
RUNNER = Path(__file__).with_name("runner.py")


def graded_seed(secret: str, student: str, assignment: str, name: str, part: str) -> int:
    """The seed of a student's graded cases: the same secret and student give the same cases."""
    return seed_from("\0".join((secret, student, assignment, name, part)))


# -- what a notebook holds ----------------------------------------------------------------------


def is_graded(cell) -> bool:
    return cell.cell_type == "code" and bool(cell.metadata.get("nbgrader", {}).get("grade"))


def check_call(source: str) -> tuple[str, str] | None:
    """(exercise, part) of the ``check("name", name, "part")`` call a test cell ends in."""
    try:
        body = ast.parse(source).body
    except SyntaxError:
        return None
    call = body[-1].value if body and isinstance(body[-1], ast.Expr) else None
    if not (isinstance(call, ast.Call) and getattr(call.func, "id", None) == "check"):
        return None
    args = call.args
    if len(args) == 3 and all(isinstance(a, ast.Constant) for a in (args[0], args[2])):
        return args[0].value, args[2].value
    return None


def static_findings(source: str, forbidden: tuple[str, ...] = FORBIDDEN) -> list[list[str]]:
    """What a cell's text says it uses: forbidden imports, in any spelling the text shows."""
    found = []
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return found
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            names = [node.module]
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            names = [f for f in forbidden if f in node.value]
        for name in names:
            top = name.split(".")[0]
            if top in forbidden:
                kind = "reference" if top in REFERENCE else "grader"
                found.append([kind, f"the code names {name}"])
    return found


# -- the student's process ----------------------------------------------------------------------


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
        except ValueError:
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


def decode(x: Any, depth: int = 0) -> Any:
    """Plain values from the runner's JSON: numbers, strings, lists, float arrays. Anything
    else becomes a :class:`Foreign` placeholder, which no check accepts."""
    if depth > 20:
        return Foreign("a value nested too deeply")
    if x is None or isinstance(x, (bool, int, float, str)):
        return x
    if isinstance(x, list):
        return [decode(e, depth + 1) for e in x]
    if isinstance(x, dict):
        if "__ndarray__" in x:
            data = decode(x["__ndarray__"], depth + 1)
            try:
                array = np.array(data)
            except (ValueError, TypeError):
                return Foreign("an array of odd values")
            if array.dtype.kind not in "biufc":
                return Foreign(f"an array of {array.dtype}")
            return array
        if "__tuple__" in x:
            return tuple(decode(e, depth + 1) for e in x["__tuple__"])
        if "__float__" in x:
            return float(x["__float__"]) if x["__float__"] in ("nan", "inf", "-inf") else None
        if "__complex__" in x:
            parts = [decode(e, depth + 1) for e in x["__complex__"]]
            return complex(*parts) if all(isinstance(p, float | int) for p in parts) else None
        if "__object__" in x:
            return Foreign(f"a {str(x['__object__'])[:40]} object")
    return Foreign("a value the judge cannot read")


class Foreign:
    """A value the student's process returned that is not plain data."""

    def __init__(self, what: str):
        self.what = what

    def __repr__(self) -> str:
        return self.what


class RemoteFunction:
    """The student's function as the exercise's check sees it: a call sends the arguments to
    the student's process and returns the plain value that comes back (or raises what was
    raised there, by name). Changes the student's code made to its arguments are made to the
    check's copies too, so that the check reports them."""

    def __init__(self, session: Session, name: str):
        self.session, self.name = session, name

    def __call__(self, *args):
        try:
            reply = self.session.call(self.name, args)
        except RunnerDied as died:
            raise StudentProcessError(str(died)) from None
        if reply.get("missing"):
            skipped = self.session.skipped.get(f"{self.name}-solution")
            if skipped:
                how = skipped.removeprefix("your code ")
                raise MissingFunction(
                    f"the cell that defines {self.name} {how}, so it was left "
                    "out and the function is missing"
                )
            found = reply.get("candidates") or []
            hint = f" (found {', '.join(map(str, found))})" if found else ""
            raise MissingFunction(f"no function named {self.name}{hint} in your notebook")
        for note in filter(None, str(reply.get("noise") or "").split("; ")):
            warnings.warn(note, StudentWarning, stacklevel=1)
        error = reply.get("error")
        if isinstance(error, dict):
            raise _student_exception(str(error.get("type")), str(error.get("message")))
        for mine, after in zip(args, reply.get("after") or [], strict=False):
            _copy_back(mine, decode(after))
        return decode(reply.get("result"))


class StudentProcessError(Exception):
    """The student's process hung or ended."""


class MissingFunction(Exception):
    """The notebook defines no function of the exercise's name."""


class StudentWarning(UserWarning):
    """A warning (or stderr output) of the student's code, passed on from its process."""


def _student_exception(type_name: str, message: str) -> BaseException:
    if type_name == "NotImplementedError":
        return NotImplementedError(message)
    if type_name == "MemoryError":
        return StudentProcessError(
            f"ran out of memory (the limit is {sandbox.MEMORY_LIMIT // 1024**3} GiB)"
        )
    name = type_name if type_name.isidentifier() else "Exception"
    return type(name, (Exception,), {})(message)


def _copy_back(mine, after) -> None:
    """Make the check's argument ``mine`` what the student's call left of it."""
    if isinstance(mine, np.ndarray):
        try:
            changed = np.asarray(after, dtype=mine.dtype)
            if changed.shape == mine.shape and not np.array_equal(changed, mine, equal_nan=True):
                mine[...] = changed
        except (TypeError, ValueError):
            mine[...] = np.nan if mine.dtype.kind == "f" else mine
    elif isinstance(mine, list) and mine != after:
        mine[:] = after if isinstance(after, list) else [after]


# -- verdicts -----------------------------------------------------------------------------------


@dataclass
class Verdict:
    grade_id: str
    name: str
    part: str
    passed: bool
    message: str = ""


@dataclass
class Judgement:
    """Every graded cell's verdict, and what the judge found, for one notebook."""

    verdicts: dict[str, Verdict] = field(default_factory=dict)
    findings: list[tuple[str, str, str]] = field(default_factory=list)  # (where, kind, text)
    notes: list[str] = field(default_factory=list)


def judge(
    nb,
    student: str,
    assignment: str,
    secret: str | None = None,
    forbidden: tuple[str, ...] = FORBIDDEN,
) -> Judgement:
    """Judge every graded cell of the notebook ``nb`` (an nbformat notebook)."""
    from ..exercises import EXERCISES

    cells, owners = [], {}
    for index, cell in enumerate(nb.cells):
        if cell.cell_type != "code" or is_graded(cell):
            continue
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id", "")
        label = grade_id or f"cell {index + 1}"
        cells.append((label, cell.source))
        owners[label] = (
            grade_id.removesuffix("-solution") if grade_id.endswith("-solution") else None
        )
    session = Session(cells, forbidden)
    result = Judgement()
    warning = sandbox.sandbox_warning()
    if warning:
        result.notes.append(warning)
    for label, source in cells:
        for kind, text in static_findings(source, forbidden):
            session.findings.append((label, kind, text))
    try:
        for cell in nb.cells:
            if not is_graded(cell):
                continue
            grade_id = cell.metadata["nbgrader"]["grade_id"]
            target = check_call(cell.source)
            if target is None or target[0] not in EXERCISES:
                continue
            name, part = target
            exercise = EXERCISES[name]
            seed = (
                graded_seed(secret, student, assignment, name, part)
                if secret and part in ("random", "edge")
                else None
            )
            try:
                with contextlib.redirect_stdout(io.StringIO()):  # "all N cases passed"
                    exercise.check(RemoteFunction(session, name), part, seed)
                result.verdicts[grade_id] = Verdict(grade_id, name, part, True)
            except CheckFailed as failed:
                result.verdicts[grade_id] = Verdict(grade_id, name, part, False, str(failed))
    finally:
        session.close()
    result.findings = session.findings
    for label, why in session.skipped.items():
        result.findings.append((label, "crash", f"{why} (this cell was left out)"))
    for name, why in session.dead.items():
        result.findings.append((name, "crash", why))
    _zero_forbidden(result, owners)
    return result


def _zero_forbidden(result: Judgement, owners: dict[str, str | None]) -> None:
    """A function whose code, or whose notebook's other cells, use the reference or touch the
    grader scores 0."""
    blamed: dict[str, list[str]] = {}
    functions = {v.name for v in result.verdicts.values()}
    for where, kind, text in result.findings:
        if kind not in ("reference", "grader"):
            continue
        if where in functions:
            targets = [where]
        elif owners.get(where):
            targets = [owners[where]]
        else:  # a cell of the student's own: it serves every function of the notebook
            targets = sorted(functions)
        for name in targets:
            blamed.setdefault(name, []).append(f"{where}: {text}")
    for verdict in result.verdicts.values():
        if verdict.name in blamed:
            uses = "; ".join(dict.fromkeys(blamed[verdict.name]))
            verdict.passed = False
            verdict.message = (
                f"{verdict.name} scores 0: graded code may not use "
                f"{', '.join(REFERENCE)} or the grader, and this notebook does "
                f"({uses})."
            )
