"""What the grader takes of a student's submitted folder: its notebooks, nbgrader's own files
(``timestamp.txt``, ``submission_secret.txt``) and the files the assignment's release holds
(``example_checks.json``), nothing else.

Anything else a student hands in beside the notebook would be run or imported by a kernel that
works in the folder it is copied to: an ``ipykernel_launcher.py`` is what ``python -m
ipykernel_launcher`` runs, a ``numpy.py`` is what ``import numpy`` imports, and the instructor's
own JupyterLab starts such a kernel, outside any sandbox, when it opens the graded notebook.
nbgrader copies the whole folder, at collect (into ``submitted/``) and at autograde (into
``autograded/``); the course's collect (:class:`course_tools.hub.exchange.CourseCollect`) and
autograde (:class:`course_tools.grading.autograde.LeaveOutStudentFiles`) then take out, with
:func:`prune`, what this rule does not keep, and say so.
"""

from __future__ import annotations

import os
import shutil
import stat
from collections.abc import Iterable
from pathlib import Path, PurePosixPath

#: nbgrader's record of when the work was submitted (``nbgrader submit`` writes it; collect
#: and autograde compare it).
TIMESTAMP = "timestamp.txt"
#: What ``nbgrader submit`` writes into a submission: the time, and the secret that names the
#: student's feedback in the exchange (release_feedback reads it in feedback/).
NBGRADER_FILES = frozenset({TIMESTAMP, "submission_secret.txt"})


def declared_files(*folders: Path) -> frozenset[str]:
    """The files of the instructor's folders (the assignment's release, its source), as paths
    relative to each folder, with ``/`` between parts."""
    found = set()
    for folder in folders:
        if folder.is_dir():
            for path in folder.rglob("*"):
                if path.is_file() and not path.is_symlink():
                    found.add(path.relative_to(folder).as_posix())
    return frozenset(found)


def is_kept(relative: str, declared: frozenset[str]) -> bool:
    """Whether the file at ``relative`` (inside the submitted folder, ``/`` between parts) is
    taken: a notebook or one of :data:`NBGRADER_FILES` at the top of the folder, or a declared
    file."""
    path = PurePosixPath(relative)
    at_top = len(path.parts) == 1
    return relative in declared or (
        at_top and (path.suffix == ".ipynb" or relative in NBGRADER_FILES)
    )


def prune(folder: Path, declared: Iterable[str]) -> list[str]:
    """Remove from ``folder`` what :func:`is_kept` does not keep; return what was removed, sorted
    (a folder of which nothing is kept named once, with a trailing ``/``). Links are removed,
    never followed."""
    declared = frozenset(declared)
    kept_folders = {str(p) for d in declared for p in PurePosixPath(d).parents}
    removed: list[str] = []
    for top, dirs, files in os.walk(folder):
        base = Path(top).relative_to(folder).as_posix()
        prefix = "" if base == "." else f"{base}/"
        for name in sorted(dirs):
            relative = prefix + name
            path = Path(top) / name
            if path.is_symlink():  # a link to a folder: os.walk does not go in
                path.unlink()
                removed.append(relative)
            elif relative not in kept_folders:
                shutil.rmtree(path)
                removed.append(f"{relative}/")
            else:
                continue
            dirs.remove(name)
        for name in sorted(files):
            relative = prefix + name
            path = Path(top) / name
            if not is_kept(relative, declared) or not stat.S_ISREG(path.lstat().st_mode):
                path.unlink()
                removed.append(relative)
    return sorted(removed)


def listed(names: list[str], most: int = 20) -> str:
    """``names`` as one line of a log or a report, at most ``most`` of them, escaped (a file's
    name is the student's choice: no line break or control character reaches the log)."""
    shown = ["".join(c if c.isprintable() else repr(c)[1:-1] for c in n) for n in names]
    more = f" and {len(shown) - most} more" if len(shown) > most else ""
    return ", ".join(shown[:most]) + more
