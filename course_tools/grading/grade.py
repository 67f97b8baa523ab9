"""Grading a class: every collected submission of one assignment, autograded by N workers.

    python -m course_tools.grading.grade ASSIGNMENT [--jobs N] [--force] [--course DIR]
                                         [--shard K/N]

Each worker is a ``python -m course_tools.grading.grade --worker`` process that imports nbgrader
once and autogrades one student after another in-process, with nbgrader's own ``Autograde``
converter and the course's ``nbgrader_config.py`` (judge, sandboxed kernel): no nbgrader start-up
per student. The students are handed out from one queue (a worker gets the next student when it
reports the last), so a slow notebook does not hold up a shard.

The gradebook (SQLite) is shared: the workers take turns at it (:mod:`.gradebook_lock`) while
their kernels and judges run in parallel.

A student counts as graded when ``autograded/<student>/<assignment>/<notebook>.ipynb`` exists,
the gradebook has that student's submission with an automatic score for every grade cell, and
that submission is the one collected: nbgrader's ``submitted/<student>/<assignment>/
timestamp.txt`` (written by ``nbgrader submit``, copied by ``collect``) has the timestamp that
autograde recorded in the gradebook. A different timestamp (a newer submission collected with
``--update``, or an earlier one with ``--before-duedate``) makes the student one to grade again,
counted as resubmitted. Without ``--force`` only the other collected students are graded, so a
run that was killed (a worker or the whole command) is resumed by running it again; what was
half-done is graded again from scratch (nbgrader's ``--force`` for that student). Before it
grades, the manual scores of the students to grade are written down with the submission they
were made on (:mod:`.manual_scores`); the summary lists those that now stand on another one.

``--shard K/N`` (K from 0 to N-1) grades only every N-th collected student, from the K-th in
their sorted order: N machines, each with its own K (a Kubernetes Indexed Job's completion
index, ``deploy/autograde-job.yaml``), grade the class between them, each student once.

Progress goes to stderr: one bar updated in place on a terminal (done/total, failures, elapsed,
time left), a line per student otherwise; then a summary. Exit code 0 when every student to
grade was graded, 1 when some failed (listed with the reason), 2 when nothing could start.

Test hook: ``ROBOT_MOTION_GRADE_KILL_AFTER=N`` makes each worker SIGKILL itself in the middle of
the autograde of its (N+1)-th student (after nbgrader's ``init_assignment`` has made the
submission and its grade rows in the gradebook, before anything is scored).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import selectors
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from ..common.cached_course import load_course_config, run_converter
from ..common.log_lines import shown
from ..common.scratch import (
    GradingError,
    find_course_root,
    notebook_name_of,
    quiet_sqlalchemy,
    read_points,
)
from . import manual_scores
from .gradebook_lock import gradebook_lock, serialise_gradebook

KILL_AFTER = "ROBOT_MOTION_GRADE_KILL_AFTER"


# -- what there is to grade -----------------------------------------------------------------------


def collected(root: Path, assignment: str) -> list[str]:
    """The students with a submission of ``assignment`` in ``submitted/``."""
    base = root / "submitted"
    if not base.is_dir():
        return []
    return sorted(p.name for p in base.iterdir() if (p / assignment).is_dir())


#: Why a folder of submitted/ whose name cannot be a student id is not graded.
ODD_NAME = (
    "not graded: the folder's name is not a student id (it is not valid UTF-8, or holds a line "
    "break or a control character); rename the folder to the student's id and grade again"
)


def is_student_id(name: str) -> bool:
    """Whether a folder name of submitted/ can be a student id: nbgrader keeps ids in the
    gradebook as UTF-8 text and the workers receive them one a line. A name that is not valid
    UTF-8 reaches Python with surrogate escapes, which are not printable either."""
    return name.isprintable()


def parse_shard(text: str) -> tuple[int, int]:
    """``"K/N"`` -> (K, N), with 0 <= K < N."""
    k, slash, n = text.partition("/")
    if not (slash and k.isdigit() and n.isdigit() and 0 <= int(k) < int(n)):
        raise ValueError(f"a shard is K/N with 0 <= K < N, e.g. 0/4; got {text!r}")
    return int(k), int(n)


def shard_of(students: list[str], shard: tuple[int, int] | None) -> list[str]:
    """The students of shard (K, N): every N-th of the sorted list, from the K-th."""
    if shard is None:
        return students
    k, n = shard
    return sorted(students)[k::n]


@dataclass
class GradedState:
    """Who is graded: on the submission collected now, or on one they have replaced since."""

    current: set[str] = field(default_factory=set)
    resubmitted: set[str] = field(default_factory=set)


def collected_at(root: Path, assignment: str, student: str) -> datetime | str | None:
    """The UTC time of the collected submission (nbgrader's ``timestamp.txt``), None without
    one, or the file's text when nbgrader could not read it either (its autograde says why)."""
    from nbgrader.utils import parse_utc

    path = root / "submitted" / student / assignment / "timestamp.txt"
    text = path.read_text(encoding="utf-8", errors="replace").strip() if path.is_file() else ""
    try:
        return parse_utc(text) if text else None
    except (ValueError, OverflowError):
        return text


def graded_students(root: Path, assignment: str) -> GradedState:
    """The students whose ``assignment`` is fully graded, split by whether the graded
    submission is still the collected one (see the module's docstring)."""
    from nbgrader.api import Gradebook, MissingEntry

    nb_name = notebook_name_of(root, assignment)
    have = {
        s
        for s in collected(root, assignment)
        if (root / "autograded" / s / assignment / f"{nb_name}.ipynb").is_file()
    }
    state = GradedState()
    with gradebook_lock(root), quiet_sqlalchemy(), Gradebook(db_url(root)) as gb:
        for student in sorted(have):
            try:
                nb = gb.find_submission_notebook(nb_name, assignment, student)
            except MissingEntry:
                continue
            grades = list(nb.grades)
            if not grades or any(g.auto_score is None for g in grades):
                continue
            stamp = collected_at(root, assignment, student)
            if stamp is None or stamp == nb.assignment.timestamp:
                state.current.add(student)
            else:
                state.resubmitted.add(student)
    return state


def db_url(root: Path) -> str:
    return f"sqlite:///{root / 'gradebook.db'}"


def check_assignment(root: Path, assignment: str) -> None:
    """The gradebook must exist and hold the assignment (nbgrader generate_assignment)."""
    from nbgrader.api import Gradebook, MissingEntry

    if not (root / "gradebook.db").is_file():
        raise GradingError(f"no gradebook in {root}: run nbgrader generate_assignment first")
    with gradebook_lock(root), quiet_sqlalchemy(), Gradebook(db_url(root)) as gb:
        try:
            gb.find_assignment(assignment)
        except MissingEntry:
            raise GradingError(
                f"the gradebook has no assignment {assignment!r}: run "
                f"nbgrader generate_assignment {assignment}"
            ) from None


# -- a worker ------------------------------------------------------------------------------------


def grade_one(root: Path, assignment: str, student: str, kill: bool = False) -> dict:
    """Autograde ``student``'s ``assignment`` in this process (nbgrader's Autograde, forced)."""
    from nbgrader.converters import Autograde
    from nbgrader.coursedir import CourseDirectory

    config = load_course_config(root, root, root / "gradebook.db")
    coursedir = CourseDirectory(config=config)
    coursedir.assignment_id, coursedir.student_id = assignment, student
    app = Autograde(coursedir=coursedir, config=config)
    app.force = True  # a half-made autograded folder (a killed run) is graded again
    app.create_student = True
    if kill:  # the test hook: die once nbgrader has started on this student
        init = app.init_assignment

        def init_then_die(*args, **kwargs):
            init(*args, **kwargs)
            os.kill(os.getpid(), signal.SIGKILL)

        app.init_assignment = init_then_die
    run_converter(app, f"nbgrader autograde {assignment} --student={student}")
    score, max_score = read_points(root, assignment, notebook_name_of(root, assignment), student)
    return {"score": score, "max_score": max_score}


def worker(root: Path, assignment: str) -> int:
    """Read student ids from stdin, one a line; answer each with a JSON line on stdout."""
    lock = serialise_gradebook(root)
    kill_after = os.environ.get(KILL_AFTER)
    # The replies get a private copy of stdout; anything else printed goes to stderr.
    sys.stdout.flush()
    out = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)
    count = 0
    for line in sys.stdin:
        student = line.strip()
        if not student:
            continue
        kill = kill_after is not None and count >= int(kill_after)
        start = time.perf_counter()
        waited, held = lock.waited, lock.held
        reply = {"student": student}
        try:
            reply.update(grade_one(root, assignment, student, kill), ok=True)
        except Exception as exc:  # GradingError and anything nbgrader lets out
            reply.update(ok=False, error=str(exc).strip() or type(exc).__name__)
        finally:
            lock.reset()  # a Gradebook nbgrader forgot to close must not block the others
        reply["seconds"] = time.perf_counter() - start
        reply["lock_wait"], reply["lock_held"] = lock.waited - waited, lock.held - held
        count += 1
        out.write(json.dumps(reply) + "\n")
        out.flush()
    return 0


# -- progress ------------------------------------------------------------------------------------


def _duration(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 60}:{seconds % 60:02d}"


@dataclass
class Progress:
    total: int
    stream: object = sys.stderr
    done: int = 0
    failed: int = 0
    start: float = field(default_factory=time.monotonic)

    def __post_init__(self):
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()

    def line(self) -> str:
        elapsed = time.monotonic() - self.start
        left = (elapsed / self.done) * (self.total - self.done) if self.done else None
        width = 30
        filled = int(width * self.done / self.total) if self.total else width
        eta = _duration(left) if left is not None else "?"
        return (
            f"[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} students, "
            f"{self.failed} failed, {_duration(elapsed)} elapsed, {eta} left"
        )

    def update(self, student: str, reply: dict) -> None:
        self.done += 1
        if not reply.get("ok"):
            self.failed += 1
        if self.tty:
            self.stream.write("\r\x1b[K" + self.line())
        else:
            if reply.get("ok"):
                what = f"graded, {reply['score']:g}/{reply['max_score']:g} points"
            else:
                what = "FAILED: " + brief(reply["error"])
            self.stream.write(
                f"[{self.done}/{self.total}] {shown(student)}: {what} ({reply['seconds']:.1f} s)\n"
            )
        self.stream.flush()

    def finish(self) -> None:
        if self.tty:
            self.stream.write("\r\x1b[K" + self.line() + "\n")
            self.stream.flush()


# -- the class -----------------------------------------------------------------------------------


@dataclass
class _Worker:
    proc: subprocess.Popen
    log: object
    student: str | None = None
    buffer: bytes = b""


def _spawn(root: Path, assignment: str, log) -> subprocess.Popen:
    env = dict(os.environ)
    package_parent = str(Path(__file__).resolve().parents[2])
    env["PYTHONPATH"] = package_parent + (
        os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else ""
    )
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    argv = [sys.executable, "-m", "course_tools.grading.grade", "--worker"]
    argv += ["--course", str(root), assignment]
    return subprocess.Popen(
        argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=log, cwd=root, env=env
    )


def _tail(log) -> str:
    log.flush()
    log.seek(0)
    lines = log.read().decode(errors="replace").strip().splitlines()
    return lines[-1] if lines else ""


def grade_class(
    root: Path,
    assignment: str,
    jobs: int,
    force: bool = False,
    stream=sys.stderr,
    shard: tuple[int, int] | None = None,
) -> dict:
    """Grade the class (or one shard of it, see :func:`shard_of`); return {"graded": [...],
    "failed": {student: reason}, "skipped": n, "resubmitted": [...], "earlier_manual":
    [EarlierScore, ...], "seconds": s, "jobs": n}."""
    root = Path(root).resolve()
    check_assignment(root, assignment)
    folders = shard_of(collected(root, assignment), shard)
    students = [s for s in folders if is_student_id(s)]
    odd = [s for s in folders if not is_student_id(s)]
    state = graded_students(root, assignment)
    already = set() if force else state.current & set(students)
    todo = [s for s in students if s not in already]
    resubmitted = sorted(state.resubmitted & set(todo))
    jobs = max(1, min(jobs, len(todo)))
    outcome = {"graded": [], "failed": dict.fromkeys(odd, ODD_NAME), "skipped": len(already)}
    outcome |= {"jobs": jobs, "seconds": 0.0}
    outcome["lock_wait"] = outcome["lock_held"] = 0.0  # the workers' totals, in seconds
    outcome["resubmitted"] = resubmitted
    of = f" (shard {shard[0]}/{shard[1]})" if shard else ""
    again = f" ({len(resubmitted)} resubmitted since graded)" if resubmitted else ""
    named = f" ({len(odd)} folders whose names are no student id)" if odd else ""
    stream.write(
        f"{assignment}: {len(students)} submissions collected{of}{named}, "
        f"{len(already)} already graded, "
        f"{len(todo)} to grade{again} with {jobs} worker{'s' if jobs > 1 else ''}\n"
    )
    stream.flush()
    if todo:
        unfinished = set(todo) - state.current - state.resubmitted
        manual_scores.record(root, assignment, todo, db_url(root), unfinished)
        _grade(root, assignment, jobs, todo, outcome, stream)
    outcome["earlier_manual"] = manual_scores.earlier(root, assignment, db_url(root), students)
    return outcome


def _grade(root: Path, assignment: str, jobs: int, todo: list[str], outcome: dict, stream) -> None:
    """Grade ``todo`` with ``jobs`` workers, filling in ``outcome``."""
    start = time.perf_counter()
    progress = Progress(len(todo), stream)
    queue = list(reversed(todo))
    sel = selectors.DefaultSelector()
    workers = []
    try:
        for _ in range(jobs):
            log = tempfile.TemporaryFile()  # noqa: SIM115 (closed in the finally)
            w = _Worker(_spawn(root, assignment, log), log)
            workers.append(w)
            sel.register(w.proc.stdout, selectors.EVENT_READ, w)
            _hand_out(w, queue)
        while sel.get_map():
            for key, _ in sel.select():
                w = key.data
                chunk = os.read(w.proc.stdout.fileno(), 65536)
                if not chunk:  # the worker is gone
                    sel.unregister(w.proc.stdout)
                    code = w.proc.wait()
                    if w.student is not None:
                        reason = f"its worker died (exit code {code})"
                        if _tail(w.log):
                            reason += f": {_tail(w.log)}"
                        reply = {"student": w.student, "ok": False, "error": reason, "seconds": 0}
                        outcome["failed"][w.student] = reason
                        progress.update(w.student, reply)
                        w.student = None
                    continue
                w.buffer += chunk
                while b"\n" in w.buffer:
                    line, w.buffer = w.buffer.split(b"\n", 1)
                    reply = json.loads(line)
                    outcome["lock_wait"] += reply.get("lock_wait", 0.0)
                    outcome["lock_held"] += reply.get("lock_held", 0.0)
                    if reply.get("ok"):
                        outcome["graded"].append(reply["student"])
                    else:
                        outcome["failed"][reply["student"]] = reply["error"]
                    progress.update(reply["student"], reply)
                    w.student = None
                    _hand_out(w, queue)
    finally:
        for w in workers:
            with contextlib.suppress(OSError):
                w.proc.stdin.close()
        for w in workers:
            try:
                w.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                w.proc.kill()
                w.proc.wait()
            w.log.close()
        sel.close()
    progress.finish()
    outcome["seconds"] = time.perf_counter() - start
    # Students no worker was left to take (every worker died).
    for student in queue:
        outcome["failed"][student] = "not graded: no worker left"


def _hand_out(w: _Worker, queue: list[str]) -> None:
    if w.student is None and queue and w.proc.poll() is None:
        w.student = queue.pop()
        try:
            w.proc.stdin.write(w.student.encode() + b"\n")
            w.proc.stdin.flush()
        except OSError:  # died meanwhile: reported when its stdout closes
            pass
    elif not queue:
        with contextlib.suppress(OSError):
            w.proc.stdin.close()


GENERIC = ("Please see the", "There was an error processing", "Traceback (most recent")


def brief(error: str) -> str:
    """The telling line of a failure: nbgrader's first lines are generic, the cause comes last."""
    lines = [line.strip() for line in error.splitlines() if line.strip()]
    telling = [line for line in lines[1:] if not any(g in line for g in GENERIC)]
    return (telling[-1] if telling else lines[0] if lines else "unknown error")[:300]


def summary(outcome: dict) -> str:
    graded, failed = len(outcome["graded"]), outcome["failed"]
    lines = [
        f"graded {graded} of {graded + len(failed)} in {outcome['seconds']:.1f} s"
        + (f" ({outcome['seconds'] / graded:.2f} s per notebook)" if graded else "")
        + f" with {outcome['jobs']} worker(s); {outcome['skipped']} already graded before"
    ]
    resubmitted = [s for s in outcome.get("resubmitted", []) if s in outcome["graded"]]
    if resubmitted:
        lines.append(
            f"{len(resubmitted)} graded again because they resubmitted: "
            + ", ".join(map(shown, resubmitted))
        )
    if graded:
        lines.append(
            f"the gradebook's lock: held {outcome['lock_held']:.1f} s, waited for "
            f"{outcome['lock_wait']:.1f} s, in total over the workers"
        )
    if failed:
        lines.append(f"{len(failed)} failed:")
        lines.extend(f"  {shown(s)}: {brief(reason)}" for s, reason in sorted(failed.items()))
        lines.append("run the same command again to grade what is missing")
    earlier = outcome.get("earlier_manual", [])
    if earlier:
        lines.append(
            f"{len(earlier)} manual score(s) made on an earlier submission, kept and counted: "
            "confirm (Resolve) or clear each in formgrader's Manual Grading"
        )
        lines.extend(f"  {m.describe()}" for m in earlier)
    return "\n".join(lines)


def cores() -> int:
    """The cores this process may run on (its CPU affinity where the system has one)."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except AttributeError:  # macOS, Windows
        return os.cpu_count() or 1


def _shard_argument(text: str) -> tuple[int, int]:
    try:
        return parse_shard(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.grading.grade", description=__doc__.splitlines()[0]
    )
    parser.add_argument("assignment")
    parser.add_argument(
        "--jobs", "-j", type=int, default=cores(), help="workers (default: the cores usable)"
    )
    parser.add_argument("--force", action="store_true", help="grade again who is graded")
    parser.add_argument("--course", type=Path, help="the course root (default: found from cwd)")
    parser.add_argument(
        "--shard",
        type=_shard_argument,
        metavar="K/N",
        help="grade only every N-th collected student, from the K-th (K from 0)",
    )
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    try:
        root = (args.course or find_course_root(Path.cwd())).resolve()
        if args.worker:
            return worker(root, args.assignment)
        outcome = grade_class(
            root, args.assignment, max(1, args.jobs), args.force, shard=args.shard
        )
    except GradingError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # the workers got the same signal; what they finished is kept
        print("\ninterrupted: run the same command again to grade what is missing", file=sys.stderr)
        return 130
    print(summary(outcome), file=sys.stderr)
    return 1 if outcome["failed"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
