"""The instructor's grading secret: where a class's per-student numbers come from.

One secret decides a student's numbers twice: when their release is drawn
(:class:`course_tools.hub.exchange.PersonalRelease`) and when their work is judged
(:class:`course_tools.grading.autograde.JudgeSubmission`). Both read it here, from the
environment variable :data:`SECRET_ENV` or else the file nbgrader's configuration names as
``JudgeSubmission.secret_file``, so the two cannot disagree.
"""

from __future__ import annotations

import os
from pathlib import Path

#: The environment variable that holds the instructor's secret; it wins over the file.
SECRET_ENV = "COURSE_GRADING_SECRET"


def read_secret(secret_file: str = "") -> str | None:
    """The secret of :data:`SECRET_ENV`, else of ``secret_file`` (``~`` expanded); None when
    neither gives one (self-study: the shared numbers)."""
    if os.environ.get(SECRET_ENV):
        return os.environ[SECRET_ENV]
    path = Path(secret_file).expanduser() if secret_file else None
    if path is not None and path.is_file():
        return path.read_text(encoding="utf-8").strip() or None
    return None
