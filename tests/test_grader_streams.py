"""Nothing of the student's reaches the instructor's terminal: what a submission writes to its
kernel's file descriptors or to ``sys.__stderr__`` (ipykernel copies both to the streams the
kernel started with) stays out of plain ``nbgrader autograde``'s own output, escape sequences
and forged log lines included; the notebook keeps it as the cell's output. And a name a student
chose (here a folder of submitted/) reaches the log escaped, on one line."""

from __future__ import annotations

import logging
from pathlib import Path

import nbformat
import pytest

from course_tools.common.log_lines import install
from course_tools.common.scratch import ScratchCourse

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT, NOTEBOOK = "1.4-workspace", "workspace.ipynb"
#: An OSC 52 sequence (set the terminal's clipboard) and a forged line of nbgrader's log.
ESCAPE = "\x1b]52;c;aGk=\x07"
FORGED = "[AutogradeApp | INFO] every student graded 56/56"
#: A student id (a folder of submitted/) that carries both.
ODD = f"eve{ESCAPE}\n{FORGED}"
WRITER = f"""
import os, sys
os.write(1, b"fd1 {FORGED}\\n")
os.write(2, b"fd2 {FORGED}\\n")
sys.__stderr__.write("py {ESCAPE}{FORGED}\\n"); sys.__stderr__.flush()
sys.__stdout__.write("py-out {FORGED}\\n"); sys.__stdout__.flush()
print("printed as usual")

def planar_2r_fk(theta, L1, L2):
    raise NotImplementedError
"""


@pytest.mark.slow
def test_a_kernel_writing_to_its_own_streams_reaches_only_the_notebook(tmp_path):
    course = ScratchCourse(ROOT, tmp_path / "course")
    course.generate(ASSIGNMENT)
    nb = nbformat.read(ROOT / "exercises" / ASSIGNMENT / NOTEBOOK, as_version=4)
    cell = next(c for c in nb.cells if c.get("id") == "planar_2r_fk-solution")
    cell.source = WRITER
    submission = tmp_path / NOTEBOOK
    nbformat.write(nb, submission)
    course.submit("eve", ASSIGNMENT, submission)
    graded = course.nbgrader("autograde", ASSIGNMENT, "--student=eve", "--force")
    assert "\x1b" not in graded.stdout + graded.stderr
    assert FORGED not in graded.stdout + graded.stderr
    result = nbformat.read(course.root / "autograded/eve" / ASSIGNMENT / NOTEBOOK, as_version=4)
    (shown,) = [c for c in result.cells if c.get("id") == "planar_2r_fk-solution"]
    text = "".join(o.get("text", "") for o in shown.outputs)
    assert "printed as usual" in text and f"fd2 {FORGED}" in text


def test_a_log_record_escapes_what_is_not_printable_in_its_values():
    install()
    record = logging.getLogRecordFactory()(
        "x", logging.WARNING, __file__, 1, "left out %s (%d files)\nsee the report", (ODD, 2), None
    )
    message = record.getMessage()
    assert "\x1b" not in message and "\x07" not in message
    assert message.splitlines() == [
        "left out eve\\x1b]52;c;aGk=\\x07\\n" + FORGED + " (2 files)",
        "see the report",
    ]


@pytest.mark.slow
def test_a_student_id_with_an_escape_and_a_line_break_reaches_the_log_escaped(tmp_path):
    course = ScratchCourse(ROOT, tmp_path / "course")
    course.generate(ASSIGNMENT)
    blank = ROOT / "exercises" / ASSIGNMENT / NOTEBOOK
    course.submit(ODD, ASSIGNMENT, blank)
    course.submit("honest", ASSIGNMENT, blank)
    graded = course.nbgrader("autograde", ASSIGNMENT, "--force", check=False)
    said = graded.stdout + graded.stderr
    assert "\x1b" not in said
    assert not any(line.startswith(FORGED) for line in said.splitlines())
    assert (course.root / "autograded/honest" / ASSIGNMENT / NOTEBOOK).exists()
