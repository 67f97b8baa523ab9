"""The class's exchange on the hub: each student's own release, and a submission counts only as
its owner's.

**Release.** :class:`PersonalRelease` (``ExchangeFactory.release_assignment``) releases as
nbgrader does, into ``outbound/<assignment>/``, and then, when the instructor's secret is set
(:mod:`course_tools.common.secret`), writes every student of the gradebook their own copy,
``personal/<assignment>/<student>/``, with their scene and worked examples
(:mod:`course_tools.authoring.personal`); the students' fetch
(:class:`course_tools.student.fetch.PersonalFetch`) takes a student's own copy when there is one.
The judge draws that student's graded cases from the same seed. A student added to the class
after the release gets the shared one until the instructor releases again (``--force``).

**Collect.** :class:`CourseCollect` (the course's ``ExchangeFactory.collect``) is nbgrader's
collect. Of each submission it keeps in ``submitted/`` the notebooks, nbgrader's own files and
the files of the release (:mod:`course_tools.common.submission_files`): anything else a student
put beside the notebook (an ``ipykernel_launcher.py``, a ``numpy.py``) would run in any kernel
started there. An inbound entry whose name or ``timestamp.txt`` holds no time
(``alice+A+not-a-time``, which ``nbgrader submit`` never writes and anyone can) makes nbgrader's
collect fail for the whole class; here it is skipped and stays in the exchange. Both are named
in a warning of the log.

nbgrader's filesystem exchange files a submission as ``inbound/<student>+<assignment>+<time>+…``,
a folder every member may write to, so ``nbgrader submit A --student=bob`` run by alice files
her work under bob's name. nbgrader's own collect only warns ("claims to be submitted by bob but
is owned by alice") and collects it as bob's, in place of bob's own. :class:`OwnerCheckedCollect`
(the hub's ``ExchangeFactory.collect``, course_tools.hub.classroom) sets such an entry apart before
nbgrader chooses each student's latest submission, so the claimed student's own latest one is
collected; the refused entry is moved into ``refused/`` of the course directory (never deleted)
and named in a warning of the log, which formgrader's Collect shows under "Log Output".

An entry is its claimed student's when the system account of that name owns it and everything in
it, and it holds only folders and plain files: a link would be followed by the instructor's copy
(to the instructor's own solutions, say), and ``nbgrader submit`` never makes one.
"""

from __future__ import annotations

import datetime
import os
import pwd
import shutil
import stat
from pathlib import Path

from nbgrader.api import Gradebook
from nbgrader.exchange.default.collect import ExchangeCollect
from nbgrader.exchange.default.release_assignment import ExchangeReleaseAssignment
from nbgrader.utils import parse_utc

from ..authoring.personal import personalise
from ..common import submission_files
from ..common.exchange_layout import PERSONAL
from ..common.secret import read_secret

REFUSED = "refused"  # the folder of the course directory that receives refused entries


class PersonalRelease(ExchangeReleaseAssignment):
    """nbgrader's release, then each student's own copy of it beside the shared one."""

    def copy_files(self):
        super().copy_files()
        secret = read_secret(self.config.JudgeSubmission.get("secret_file", ""))
        if secret is None:
            self.log.info("No grading secret: every student fetches the shared release")
            return
        folder = Path(self.course_path, PERSONAL, self.coursedir.assignment_id)
        if folder.exists():
            shutil.rmtree(folder)  # the copies of an earlier release of this assignment
        with Gradebook(self.coursedir.db_url) as gradebook:
            students = sorted(s.id for s in gradebook.students)
        written = 0
        for student in students:
            if not student or student.startswith(".") or os.sep in student:
                self.log.warning("No copy of its own for the student id %r: not a folder name",
                                 student)  # fmt: skip
                continue
            if not personalise(Path(self.dest_path), folder / student, secret, student):
                self.log.info("%s is none of the course's assignments: no copies of its own",
                              self.coursedir.assignment_id)  # fmt: skip
                return
            written += 1
        self.set_perms(
            str(folder.parent),
            fileperms=stat.S_IRUSR | stat.S_IWUSR | stat.S_IRGRP | stat.S_IROTH,
            dirperms=stat.S_IRWXU | stat.S_IRGRP | stat.S_IXGRP | stat.S_IROTH | stat.S_IXOTH,
        )
        self.log.info("Released %d students' own copies: %s", written, folder)


def account_name(uid: int) -> str:
    try:
        return pwd.getpwuid(uid).pw_name
    except KeyError:
        return f"uid {uid}"


def forgery(path: str, claimed: str) -> tuple[str, str] | None:
    """``(real owner, what else is wrong)`` when the inbound entry ``path`` is not ``claimed``'s
    own submission (an owner other than ``claimed`` needs no more words), None when it is."""
    top = os.lstat(path)
    owner = account_name(top.st_uid)
    try:
        uid = pwd.getpwnam(claimed).pw_uid
    except KeyError:
        return owner, f"no account is named {claimed}"
    if top.st_uid != uid:
        return owner, ""
    if not stat.S_ISDIR(top.st_mode):
        return owner, "it is not a folder"
    try:
        for folder, dirs, files in os.walk(path, onerror=raise_it):
            for name in dirs + files:
                inner = os.lstat(os.path.join(folder, name))
                where = os.path.relpath(os.path.join(folder, name), path)
                if inner.st_uid != uid:
                    other = account_name(inner.st_uid)
                    return other, f"it holds {where}, owned by {other}"
                if not (stat.S_ISDIR(inner.st_mode) or stat.S_ISREG(inner.st_mode)):
                    return owner, f"it holds {where}, a link or special file"
    except OSError as e:
        return owner, f"it cannot be read ({e.strerror}: {e.filename})"
    return None


def raise_it(error: OSError) -> None:
    raise error


def move_aside(src: str, dest: str, shown: str) -> str:
    """Move ``src`` to ``dest`` (``shown`` in messages) and say where it went. When it cannot be
    renamed (another filesystem, or an owner who made it immovable) it is copied, then removed as
    far as the exchange allows: what cannot be removed stays where it was."""
    if os.path.lexists(dest):
        return f"left in the exchange; set aside before as {shown}"
    os.makedirs(os.path.dirname(dest), exist_ok=True)
    try:
        os.rename(src, dest)
        return f"moved aside to {shown}"
    except OSError:
        pass
    try:
        shutil.copytree(src, dest, symlinks=True)  # never follow the submitter's links
    except OSError as e:
        return f"left in the exchange: it could not be copied to {shown} ({e})"
    try:
        shutil.rmtree(src)
    except OSError as e:
        return f"copied to {shown}; the original stays in the exchange ({e.strerror})"
    return f"moved aside to {shown}"


#: The time of an inbound entry that holds none: before any other, never a student's latest.
NO_TIME = datetime.datetime.min


def no_time(path: str) -> str | None:
    """What of the inbound entry ``path`` holds no time nbgrader can read (the time in its
    name, its ``timestamp.txt``), or None when both are times."""
    parts = os.path.basename(path).rsplit("+", 3)
    if len(parts) < 3:
        return "its name is not <student>+<assignment>+<time>"
    stamp = parts[2]
    try:
        parse_utc(stamp)
    except (ValueError, OverflowError):
        return f"its name's time {stamp!r} is no time"
    timestamp = os.path.join(path, submission_files.TIMESTAMP)
    if not os.path.lexists(timestamp):
        return None  # nbgrader's autograde takes a submission without one
    try:  # a link is not followed, a pipe not waited for
        fd = os.open(timestamp, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
        with open(fd, encoding="utf-8", errors="replace") as f:
            if not stat.S_ISREG(os.fstat(fd).st_mode):
                return f"its {submission_files.TIMESTAMP} is no file"
            text = f.read(200).strip()
        if text:
            parse_utc(text)
    except (ValueError, OverflowError, OSError):
        return f"its {submission_files.TIMESTAMP} holds no time"
    return None


class CourseCollect(ExchangeCollect):
    """nbgrader's collect, keeping of each submission its notebooks and the release's files, and
    skipping an inbound entry that holds no time; both named in a warning."""

    def init_src(self):
        self.malformed = []
        super().init_src()
        self.src_records = [r for r in self.src_records if r["username"] is not None]

    def _path_to_record(self, path):
        problem = no_time(path)
        if problem is None:
            return super()._path_to_record(path)
        filename = os.path.basename(path)
        self.malformed.append(f"{filename!r} ({problem})")
        # a group of its own, never a student's latest: the other entries are collected
        return {"username": None, "filename": filename, "timestamp": NO_TIME}

    def copy_files(self):
        for entry in self.malformed:
            self.log.warning(
                "Skipped the inbound entry %s: not collected, left in the exchange "
                "(nbgrader submit never writes one)",
                entry,
            )
        super().copy_files()

    def do_copy(self, src, dest, log=None):
        """nbgrader's copy of a submission into ``submitted/``, then what is not a notebook or a
        file of the release taken out again and named."""
        super().do_copy(src, dest, log)
        coursedir, assignment = self.coursedir, self.coursedir.assignment_id
        declared = submission_files.declared_files(
            Path(coursedir.format_path(coursedir.release_directory, ".", assignment)),
            Path(coursedir.format_path(coursedir.source_directory, ".", assignment)),
        )
        left_out = submission_files.prune(Path(dest), declared)
        if left_out:
            self.log.warning(
                "%s's submission of %s: left out of submitted/ (neither a notebook nor a file "
                "of the release; it stays in the exchange, %s): %s",
                submission_files.listed([Path(dest).parent.name]),
                assignment,
                submission_files.listed([os.path.basename(src)]),
                submission_files.listed(left_out),
            )


class OwnerCheckedCollect(CourseCollect):
    """The course's collect, refusing every submission that is not its claimed student's own."""

    def init_src(self):
        self.refused = []
        super().init_src()

    def _path_to_record(self, path):
        record = super()._path_to_record(path)
        if record["username"] is None:  # an entry that holds no time: skipped already
            return record
        found = forgery(path, record["username"])
        if found:
            owner, problem = found
            self.refused.append({**record, "owner": owner, "problem": problem})
            record["username"] = None  # a group of its own: never the claimed student's latest
        return record

    def copy_files(self):
        for record in self.refused:
            self.log.warning(self.refuse(record))
        super().copy_files()

    def refuse(self, record: dict) -> str:
        """Set the refused entry of ``record`` aside; the line that reports it."""
        claimed, owner = record["username"], record["owner"]
        stamp = record["filename"].rsplit("+", 3)[2]
        name = "+".join([claimed, owner, self.coursedir.assignment_id, stamp])
        shown = os.path.join(REFUSED, name)  # the course directory's, where collect runs
        dest = os.path.join(self.coursedir.root, shown)
        where = move_aside(os.path.join(self.inbound_path, record["filename"]), dest, shown)
        # Who filed it and whose it is first: formgrader's log panel shows a line's start.
        problem = f" ({record['problem']})" if record["problem"] else ""
        return (
            f"Refused a submission filed as {claimed}'s, owned by {owner}{problem}: "
            f"not collected, {where}"
        )
