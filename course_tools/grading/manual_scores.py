"""Manual scores made on an earlier submission: kept, and flagged until the instructor decides.

nbgrader's autograde keeps a grade's ``manual_score`` (typed in formgrader's *Manual Grading*)
when it grades a newer submission of the same student, so a score given to the old notebook
counts for the new one. Its only trace is ``needs_manual_grade``, which it sets on every regrade,
also of an unchanged submission, and which formgrader clears when it saves the cell (its
*Resolve* button, or a new score). The gradebook does not say which submission a manual score
was made on, so :mod:`.grade` writes that down before it regrades, in
``<course>/manual-scores.json`` (beside ``gradebook.db``, kept out of git):

    {"version": 1, "assignments": {ASSIGNMENT: {STUDENT: {GRADE_ID:
        {"manual_score": 1.0, "submission": "2026-12-22T10:47:05.560072" or null}}}}}

``submission`` is the gradebook's timestamp (UTC, nbgrader's ``timestamp.txt``) of the
submission that was graded when the score was found there. A record made earlier is kept while
the score stands unresolved and unchanged, so it keeps naming the submission the score was
typed for. A score is *made on an earlier submission* while the gradebook still has it,
unchanged and unresolved, and the submission graded now has another timestamp. The score keeps
counting (nothing is lost); Resolve in formgrader confirms it, an emptied score box clears it
(the autograder's score counts again), a new score replaces it; each ends the flag.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

from ..common.scratch import GradingError, quiet_sqlalchemy
from .gradebook_lock import gradebook_lock

FILE = "manual-scores.json"
VERSION = 1


@dataclass(frozen=True)
class EarlierScore:
    """A manual score standing on a submission other than the one it was made on."""

    student: str
    grade_id: str
    manual_score: float
    made_on: datetime | None  # the submission's timestamp when the score was found
    graded_on: datetime | None  # the timestamp of the submission graded now

    def describe(self) -> str:
        return (
            f"{self.student} {self.grade_id}: manual score {self.manual_score:g}, made on the "
            f"submission of {when(self.made_on)}, now graded: {when(self.graded_on)}"
        )


def when(stamp: datetime | None) -> str:
    """A submission's timestamp in words."""
    return f"{stamp:%Y-%m-%d %H:%M:%S} UTC" if stamp else "one without a timestamp"


def _stamp(text: str | None) -> datetime | None:
    return datetime.fromisoformat(text) if text else None


def load(root: Path) -> dict:
    """The records of the course at ``root`` (empty without a file)."""
    path = Path(root) / FILE
    if not path.is_file():
        return {"version": VERSION, "assignments": {}}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise GradingError(f"{path}: expected the manual scores' record (JSON), {exc}") from None
    if not isinstance(data, dict) or data.get("version") != VERSION:
        raise GradingError(
            f"{path}: expected version {VERSION} of the manual scores' record, "
            f"got {data.get('version') if isinstance(data, dict) else data!r}"
        )
    return data


def _save(root: Path, data: dict) -> None:
    """Written whole or not at all (a new file renamed over the old)."""
    path = Path(root) / FILE
    new = path.with_suffix(".json.new")
    new.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(new, path)


def _manual_grades(gb, assignment: str, student: str):
    """(the submission's timestamp, {grade id: grade} of the grades holding a manual score)."""
    from nbgrader.api import MissingEntry

    try:
        submission = gb.find_submission(assignment, student)
    except MissingEntry:
        return None, {}
    grades = {g.name: g for nb in submission.notebooks for g in nb.grades}
    return submission.timestamp, {n: g for n, g in grades.items() if g.manual_score is not None}


def record(
    root: Path, assignment: str, students: list[str], db_url: str, unfinished=frozenset()
) -> None:
    """Write down, before ``students`` are graded again, each manual score they have and the
    submission it was made on; the other students' records are kept as they are. For the
    ``unfinished`` (a grading of theirs was killed, after nbgrader had recorded the new
    submission but before it marked the scores for review) an unchanged score keeps its record."""
    from nbgrader.api import Gradebook

    with gradebook_lock(root), quiet_sqlalchemy(), Gradebook(db_url) as gb:
        data = load(root)
        unchanged = json.dumps(data, sort_keys=True)
        kept = data["assignments"].setdefault(assignment, {})
        for student in students:
            stamp, grades = _manual_grades(gb, assignment, student)
            before = kept.pop(student, {})
            now = {}
            for name, g in grades.items():
                old = before.get(name)
                same = old is not None and old["manual_score"] == g.manual_score
                # Unresolved since: still the score typed for that submission.
                if same and (g.needs_manual_grade or student in unfinished):
                    now[name] = old
                else:
                    now[name] = {
                        "manual_score": g.manual_score,
                        "submission": stamp.isoformat() if stamp else None,
                    }
            if now:
                kept[student] = now
        if not kept:
            del data["assignments"][assignment]
        if json.dumps(data, sort_keys=True) != unchanged:
            _save(root, data)


def earlier(root: Path, assignment: str, db_url: str, students=None) -> list[EarlierScore]:
    """The manual scores of ``assignment`` (of ``students``, default all) made on a submission
    other than the one graded now and neither resolved nor changed since."""
    from nbgrader.api import Gradebook

    records = load(root)["assignments"].get(assignment, {})
    found = []
    with gradebook_lock(root), quiet_sqlalchemy(), Gradebook(db_url) as gb:
        for student, cells in sorted(records.items()):
            if students is not None and student not in students:
                continue
            stamp, grades = _manual_grades(gb, assignment, student)
            for name, rec in sorted(cells.items()):
                g = grades.get(name)
                made_on = _stamp(rec["submission"])
                if g is None or g.manual_score != rec["manual_score"] or not g.needs_manual_grade:
                    continue  # cleared, changed or resolved in formgrader since
                if made_on != stamp:
                    found.append(EarlierScore(student, name, g.manual_score, made_on, stamp))
    return found
