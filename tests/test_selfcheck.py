"""The self-check command: nbgrader's own autograder on one notebook, in a scratch course."""

from __future__ import annotations

import hashlib
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from course_tools import cells

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
RELEASE = ROOT / "exercises" / "1.1-degrees-of-freedom" / "degrees_of_freedom.ipynb"
INSTRUCTOR_STATE = ("gradebook.db", "submitted", "autograded", "feedback")


def selfcheck(*args, cwd=ROOT):
    return subprocess.run(
        [sys.executable, "-m", "course_tools.selfcheck", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        check=False,
    )


def with_solution(tmp_path: Path, body: str, name="degrees_of_freedom.ipynb") -> Path:
    nb = nbformat.read(RELEASE, 4)
    cells.find(nb, "grubler-solution").source = body
    path = tmp_path / name
    nbformat.write(nb, path)
    return path


def grubler_points(report: str) -> dict[str, int]:
    """The points of grubler's test cells in a self-check report."""
    return {
        part: int(float(score))
        for part, score in re.findall(r"grubler-(\w+) +([\d.]+) / [\d.]+", report)
    }


def state():
    out = {}
    for name in INSTRUCTOR_STATE:
        p = ROOT / name
        out[name] = (
            sorted(str(q) for q in p.rglob("*"))
            if p.is_dir()
            else (hashlib.sha256(p.read_bytes()).hexdigest() if p.exists() else None)
        )
    return out


def test_a_release_scores_zero_and_says_why():
    before = state()
    digest = hashlib.sha256(RELEASE.read_bytes()).hexdigest()
    proc = selfcheck(RELEASE)
    assert proc.returncode == 1, proc.stderr
    assert "1.1-degrees-of-freedom/degrees_of_freedom.ipynb: 0 / " in proc.stdout
    assert re.search(r"grubler-edge +0 / 2", proc.stdout) and "NotImplementedError" in proc.stdout
    assert "Not full marks yet" in proc.stdout
    assert hashlib.sha256(RELEASE.read_bytes()).hexdigest() == digest
    assert state() == before


def test_a_nearly_right_answer_gets_its_points_and_the_named_mistake(tmp_path):
    path = with_solution(
        tmp_path,
        "def grubler(m, N, joint_freedoms):\n"
        "    return max(0, m * (N - 1 - len(joint_freedoms)) + "
        "sum(joint_freedoms))\n",
        name="my_copy.ipynb",
    )
    proc = selfcheck(path, "--assignment", "1.1-degrees-of-freedom")
    assert proc.returncode == 1, proc.stderr
    assert grubler_points(proc.stdout) == {"example": 1, "basic": 1, "random": 0, "edge": 0}
    assert "clipped to 0" in proc.stdout


def test_a_right_answer_gets_all_its_points_from_anywhere(tmp_path):
    path = with_solution(
        tmp_path,
        "def grubler(m, N, joint_freedoms):\n"
        "    return m * (N - 1) - sum(m - f for f in joint_freedoms)\n",
    )
    proc = selfcheck(path, "--course", ROOT, cwd=tmp_path)
    assert proc.returncode in (0, 1), proc.stdout + proc.stderr  # 1: the other tasks are left
    assert grubler_points(proc.stdout) == {"example": 1, "basic": 1, "random": 2, "edge": 2}


@pytest.mark.parametrize(
    "args, says",
    [
        (["no_such.ipynb"], "no such notebook"),
        (["README.md"], "not a readable notebook"),
        ([RELEASE, "--assignment", "9.9-nothing"], "unknown assignment"),
    ],
)
def test_bad_input_gets_a_clear_error(args, says, tmp_path):
    proc = selfcheck(*[ROOT / a if a == "README.md" else a for a in args])
    assert proc.returncode == 2
    assert says in proc.stderr


def test_a_notebook_of_unknown_name_needs_the_assignment(tmp_path):
    path = with_solution(tmp_path, "pass\n", name="renamed.ipynb")
    proc = selfcheck(path)
    assert proc.returncode == 2 and "--assignment" in proc.stderr


def test_a_duplicated_graded_cell_is_graded_once(tmp_path):
    nb = nbformat.read(RELEASE, 4)
    index = nb.cells.index(cells.find(nb, "grubler-example"))
    copy = nbformat.from_dict(nb.cells[index])
    copy.id = "a-copy"
    nb.cells.insert(index + 1, copy)
    path = tmp_path / RELEASE.name
    nbformat.write(nb, path)
    proc = selfcheck(path)
    assert proc.returncode == 1, proc.stderr  # graded (the last copy counts), not refused
    assert proc.stdout.count("grubler-example ") == 1
