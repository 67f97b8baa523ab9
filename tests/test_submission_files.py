"""Nothing of a submission runs outside a sandbox (issue 25, item 1): of a student's folder,
collect keeps in ``submitted/`` and autograde in ``autograded/`` only the notebooks,
``timestamp.txt`` and the files of the release; the rest is named in the log and the integrity
report (:mod:`course_tools.common.submission_files`).

One scratch course of assignment 1.4, released to an exchange of its own, and three students
with the same solved notebook (plus a cell that prints, so that the grader's kernel runs):
``honest`` hands in nothing else; ``submitter`` submits, through nbgrader's submit and collect,
an ``ipykernel_launcher.py``, a ``sitecustomize.py``, a ``numpy.py``, a ``mymod.py`` and a
package folder beside it; ``dropped``'s folder, with the same files, is put into ``submitted/``
by hand (an unzipped download). Each of those files writes a marker when Python runs it. After
``nbgrader autograde``, a kernel the instructor starts in the autograded folder (as JupyterLab
does, outside any sandbox) imports numpy's numpy and runs no file of the student's.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from course_tools.common.scratch import ScratchCourse
from course_tools.common.submission_files import declared_files, is_kept, prune

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.4-workspace"
COURSE_ID = "robot-motion"
LOUD_CELL = "print('two and two make', np.add(2, 2))\n"
STUDENT_FILES = ["ipykernel_launcher.py", "mymod.py", "numpy.py", "sitecustomize.py"]
STUDENT_FOLDER = "helpers"
NBGRADER = ["submission_secret.txt", "timestamp.txt"]  # what nbgrader submit writes


# -- the rule ---------------------------------------------------------------------------------


def test_only_notebooks_the_timestamp_and_declared_files_are_kept():
    declared = frozenset({"example_checks.json", "data/points.csv"})
    for kept in ("work.ipynb", "Untitled.ipynb", "timestamp.txt", "submission_secret.txt",
                 "example_checks.json", "data/points.csv"):  # fmt: skip
        assert is_kept(kept, declared), kept
    for out in ("numpy.py", "ipykernel_launcher.py", "a.pth", "sub/work.ipynb",
                "sub/timestamp.txt", "data/other.csv", ".ipython", "kernel.json"):  # fmt: skip
        assert not is_kept(out, declared), out


def test_prune_removes_the_rest_and_names_it(tmp_path):
    release = tmp_path / "release"
    (release / "data").mkdir(parents=True)
    (release / "example_checks.json").write_text("{}")
    (release / "data" / "points.csv").write_text("1,2\n")
    work = tmp_path / "work"
    shutil.copytree(release, work)
    (work / "work.ipynb").write_text("{}")
    (work / "numpy.py").write_text("")
    (work / "data" / "extra.py").write_text("")
    (work / "pkg" / "deeper").mkdir(parents=True)
    (work / "pkg" / "__init__.py").write_text("")
    (work / "linked").symlink_to(release)
    (work / "line\nbreak.py").write_text("")
    outside = tmp_path / "outside.txt"
    outside.write_text("the grader's")
    (work / "timestamp.txt").symlink_to(outside)
    removed = prune(work, declared_files(release))
    assert removed == sorted(
        ["data/extra.py", "line\nbreak.py", "linked", "numpy.py", "pkg/", "timestamp.txt"]
    )
    left = sorted(p.relative_to(work).as_posix() for p in work.rglob("*"))
    assert left == ["data", "data/points.csv", "example_checks.json", "work.ipynb"]
    assert outside.read_text() == "the grader's" and (release / "data").is_dir()


# -- a class through the exchange, autograde and the instructor's kernel ----------------------


def student_files(folder: Path, marks: Path) -> None:
    """What a student hands in beside the notebook; each file marks that it ran."""

    def marking(name: str) -> str:
        return f"try:\n    open({str(marks / name)!r}, 'w').close()\nexcept OSError:\n    pass\n"

    launcher = "from ipykernel import kernelapp\nkernelapp.launch_new_instance()\n"
    (folder / "ipykernel_launcher.py").write_text(marking("ipykernel_launcher") + launcher)
    (folder / "sitecustomize.py").write_text(marking("sitecustomize"))
    (folder / "numpy.py").write_text(marking("numpy") + 'print("the student\'s numpy")\n')
    (folder / "mymod.py").write_text(marking("mymod") + "def helper():\n    return 42\n")
    (folder / STUDENT_FOLDER).mkdir()
    (folder / STUDENT_FOLDER / "__init__.py").write_text(marking(STUDENT_FOLDER))
    (folder / STUDENT_FOLDER / "notes.txt").write_text("my notes\n")


def instructors_kernel(folder: Path, code: str) -> str:
    """What ``code`` prints in a kernel started in ``folder`` as JupyterLab starts one (the
    python3 kernel, the notebook's folder its working directory, no sandbox)."""
    from jupyter_client.manager import start_new_kernel

    km, kc = start_new_kernel(kernel_name="python3", cwd=str(folder), startup_timeout=60)
    out = []
    try:
        reply = kc.execute_interactive(
            code,
            timeout=60,
            output_hook=lambda msg: out.append(msg["content"].get("text", "")),
        )
        assert reply["content"]["status"] == "ok", reply["content"]
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    return "".join(out)


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("submission-files")
    marks = tmp / "marks"
    marks.mkdir()
    course = ScratchCourse(ROOT, tmp / "course")
    course.generate(ASSIGNMENT)
    exchange = [f"--Exchange.root={tmp / 'exchange'}", f"--CourseDirectory.course_id={COURSE_ID}"]
    course.nbgrader("release_assignment", ASSIGNMENT, *exchange)
    name = f"{course.notebook_name(ASSIGNMENT)}.ipynb"
    solved = nbformat.read(course.root / "solutions" / ASSIGNMENT / name, as_version=4)
    solved.cells.append(nbformat.v4.new_code_cell(LOUD_CELL))
    notebook = tmp / name
    nbformat.write(solved, notebook)

    work = tmp / "students" / "submitter" / ASSIGNMENT  # the release as fetched, then solved
    shutil.copytree(course.root / "exercises" / ASSIGNMENT, work)
    shutil.copyfile(notebook, work / name)
    student_files(work, marks)
    argv, env = course.nbgrader_command("submit", ASSIGNMENT, "--student=submitter", *exchange)
    done = subprocess.run(argv, cwd=work.parent, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    collected = course.nbgrader("collect", ASSIGNMENT, *exchange)

    course.submit("honest", ASSIGNMENT, notebook)
    student_files(course.submit("dropped", ASSIGNMENT, notebook).parent, marks)
    autograded = course.nbgrader("autograde", ASSIGNMENT, "--force", check=False)
    return {
        "course": course,
        "marks": marks,
        "name": name,
        "collected": collected.stderr,
        "autograded": autograded,
    }


def entries(folder: Path) -> list[str]:
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*"))


LEFT_OUT = sorted([*STUDENT_FILES, f"{STUDENT_FOLDER}/"])


@pytest.mark.slow
def test_collect_keeps_only_the_notebook_and_the_releases_files(graded):
    course = graded["course"]
    folder = course.root / "submitted" / "submitter" / ASSIGNMENT
    assert entries(folder) == sorted(["example_checks.json", *NBGRADER, graded["name"]])
    line = next(
        (line for line in graded["collected"].splitlines() if "left out of submitted/" in line),
        "",
    )
    assert line.startswith("[CollectApp | WARNING] submitter's submission of 1.4-workspace"), line
    assert line.endswith(": " + ", ".join(LEFT_OUT)), line


@pytest.mark.slow
@pytest.mark.parametrize("student", ["submitter", "dropped"])
def test_autograde_keeps_only_the_notebook_and_the_releases_files(graded, student):
    course, log = graded["course"], graded["autograded"].stderr
    assert graded["autograded"].returncode == 0, log[-3000:]
    folder = course.root / "autograded" / student / ASSIGNMENT
    expected = ["example_checks.json", graded["name"]]
    expected += NBGRADER if student == "submitter" else []
    assert entries(folder) == sorted(expected)
    report = json.loads((course.root / "integrity" / ASSIGNMENT / f"{student}.json").read_text())
    if student == "dropped":  # the submitter's were left out at collect already
        assert f"dropped's submission of {ASSIGNMENT}: left out of autograded/" in log
        assert ": " + ", ".join(LEFT_OUT) in log
        assert report["left_out"] == LEFT_OUT
    else:
        assert report["left_out"] == [] and "submitter's submission" not in log


@pytest.mark.slow
def test_the_instructors_kernel_in_the_autograded_folder_runs_no_file_of_the_students(graded):
    folder = graded["course"].root / "autograded" / "dropped" / ASSIGNMENT
    said = instructors_kernel(
        folder,
        "import importlib.util, numpy\nprint(numpy.__file__)\n"
        "print([importlib.util.find_spec(m) for m in ('mymod', 'helpers')])\n",
    )
    assert os.listdir(graded["marks"]) == []  # not one file of the student's ran, anywhere
    numpy_file, specs = said.strip().splitlines()
    assert Path(numpy_file).parent.parent == Path(sys.prefix, "lib", PYTHON, "site-packages")
    assert specs == "[None, None]"


PYTHON = f"python{sys.version_info.major}.{sys.version_info.minor}"


def cells(course: ScratchCourse, student: str, name: str) -> list:
    """(grade id or source, outputs) of every code cell of the student's autograded notebook."""
    nb = nbformat.read(course.root / "autograded" / student / ASSIGNMENT / name, as_version=4)
    return [
        (c.metadata.get("nbgrader", {}).get("grade_id") or c.source, c.outputs)
        for c in nb.cells
        if c.cell_type == "code"
    ]


@pytest.mark.slow
def test_the_judges_and_the_kernels_verdicts_are_the_honest_ones(graded):
    course, name = graded["course"], graded["name"]
    honest = course.result(ASSIGNMENT, "honest")
    assert honest.score == honest.max_score > 0
    for student in ("submitter", "dropped"):
        result = course.result(ASSIGNMENT, student)
        assert [(c.grade_id, c.score, c.message) for c in result.cells] == [
            (c.grade_id, c.score, c.message) for c in honest.cells
        ], student
        assert cells(course, student, name) == cells(course, "honest", name), student
    printed = cells(course, "honest", name)[-1][1]
    assert [o.get("text") for o in printed] == ["two and two make 4\n"]
