"""The student's workspace (course_tools.student.workspace), the two JupyterLab configurations,
   Validate's wording, feedback pages.

The browser drives all of these in tests/test_browser.py; here each piece is checked alone.
"""

from __future__ import annotations

import io
import json
import re
import shutil
import sqlite3
import subprocess
import sys
from html import escape as html_escape
from pathlib import Path

import nbformat
import pytest

from course_tools.authoring.exercises import ASSIGNMENT_OF, EXERCISES
from course_tools.common import cells as nbcells
from course_tools.common.scratch import ScratchCourse
from course_tools.grading import feedback
from course_tools.student import lab_validate, workspace

ROOT = Path(__file__).resolve().parent.parent
RELEASE = ROOT / "exercises" / "1.1-degrees-of-freedom" / "degrees_of_freedom.ipynb"


def fake_course(tmp_path: Path) -> Path:
    """A course directory with two chapters and one exercise."""
    root = tmp_path / "course-dir"
    for rel in ("course/index.ipynb", "course/a.ipynb", "exercises/x/x.ipynb"):
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(rel)]), path)
    return root


def test_the_first_sync_copies_every_course_and_exercise_notebook(tmp_path):
    report = workspace.sync(ROOT, tmp_path / "my-work")
    expected = workspace.course_notebooks(ROOT)
    assert report.first_time and sorted(report.added) == expected
    assert "course/index.ipynb" in expected and any(r.startswith("exercises/") for r in expected)
    for rel in expected:
        assert (tmp_path / "my-work" / rel).read_bytes() == (ROOT / rel).read_bytes()
    assert "Your workspace is" in report.text()


def test_the_start_page_links_lead_to_the_students_copies(tmp_path):
    work = tmp_path / "my-work"
    workspace.sync(ROOT, work)
    index = nbformat.read(work / "course" / "index.ipynb", 4)
    text = "".join(c.source for c in index.cells if c.cell_type == "markdown")
    links = re.findall(r"\]\(([^)#]+\.ipynb)", text)
    assert any(link.startswith("../exercises/") for link in links), links
    for link in links:
        target = (work / "course" / link).resolve()
        assert target.is_relative_to(work) and target.exists(), link


def test_a_copy_is_never_overwritten_and_an_update_is_reported(tmp_path):
    root, work = fake_course(tmp_path), tmp_path / "my-work"
    workspace.sync(root, work)
    mine = work / "course" / "a.ipynb"
    mine.write_text(mine.read_text().replace("course/a.ipynb", "my notes"))
    # The course changes a.ipynb and brings a new chapter.
    nbformat.write(nbformat.v4.new_notebook(), root / "course" / "a.ipynb")
    nbformat.write(nbformat.v4.new_notebook(), root / "course" / "b.ipynb")
    report = workspace.sync(root, work)
    assert not report.first_time
    assert report.added == ["course/b.ipynb"] and report.updated_upstream == ["course/a.ipynb"]
    assert "my notes" in mine.read_text()
    assert "course/b.ipynb" in report.text() and "rename your copy" in report.text()
    # Renamed aside, the copy is made afresh from the new version, and no longer reported.
    mine.rename(work / "course" / "a-old.ipynb")
    report = workspace.sync(root, work)
    assert report.added == ["course/a.ipynb"] and report.updated_upstream == []
    assert "nothing new" in workspace.sync(root, work).text()


def test_the_student_server_is_rooted_at_the_workspace(tmp_path):
    srv = workspace.server("student", ROOT, tmp_path / "w", port=9999, token="t")
    assert f"--ServerApp.root_dir={(tmp_path / 'w').resolve()}" in srv.argv
    assert "--ServerApp.ip=127.0.0.1" in srv.argv and "--ServerApp.port=9999" in srv.argv
    assert srv.argv[-1] == str((tmp_path / "w" / "course" / "index.ipynb").resolve())
    assert srv.env["JUPYTER_CONFIG_DIR"] == str(ROOT / "jupyter_config" / "student")
    assert srv.cwd == ROOT  # where the Validate handler finds nbgrader_config.py
    assert srv.env["PATH"].split(":")[0] == str(Path(sys.executable).parent)
    instructor = workspace.server("instructor", ROOT)
    assert f"--ServerApp.root_dir={ROOT}" in instructor.argv
    assert instructor.env["JUPYTER_CONFIG_DIR"] == str(ROOT / "jupyter_config" / "instructor")


def _config(role: str, name: str) -> dict:
    return json.loads((ROOT / "jupyter_config" / role / name).read_text())


def test_students_see_no_instructor_or_exchange_views():
    disabled = _config("student", "labconfig/page_config.json")["disabledExtensions"]
    for plugin in ("menu", "formgrader", "create-assignment", "assignment-list", "course-list"):
        assert disabled.get(f"@jupyter/nbgrader:{plugin}") is True
    assert "@jupyter/nbgrader:validate-assignment" not in disabled
    server = _config("student", "jupyter_server_config.json")["ServerApp"]["jpserver_extensions"]
    for ext in ("formgrader", "assignment_list", "course_list", "validate_assignment"):
        assert server[f"nbgrader.server_extensions.{ext}"] is False
    assert server["course_tools.student.lab_validate"] is True


def test_instructors_keep_formgrader_and_create_assignment():
    disabled = _config("instructor", "labconfig/page_config.json")["disabledExtensions"]
    assert "@jupyter/nbgrader:formgrader" not in disabled
    assert "@jupyter/nbgrader:create-assignment" not in disabled
    assert disabled["@jupyter/nbgrader:assignment-list"] is True  # needs an exchange
    server = _config("instructor", "jupyter_server_config.json")["ServerApp"]["jpserver_extensions"]
    assert "nbgrader.server_extensions.formgrader" not in server  # on, as installed
    assert server["course_tools.student.lab_validate"] is True


def test_a_half_made_gradebook_is_repaired(tmp_path):
    from nbgrader.api import Base
    from sqlalchemy import create_engine

    db = tmp_path / "gradebook.db"
    Base.metadata.create_all(bind=create_engine(f"sqlite:///{db}"))  # tables, no alembic stamp
    workspace.ensure_gradebook(tmp_path)
    with sqlite3.connect(db) as con:
        (version,) = con.execute("SELECT version_num FROM alembic_version").fetchone()
    assert version
    workspace.ensure_gradebook(tmp_path)  # a whole gradebook is left as it is
    with sqlite3.connect(db) as con:
        assert con.execute("SELECT count(*) FROM alembic_version").fetchone() == (1,)


def test_nbgrader_validate_says_only_the_visible_tests_ran(tmp_path):
    from nbgrader.validator import Validator

    cell = nbformat.v4.new_code_cell("assert 1 + 1 == 2")
    cell.metadata.nbgrader = {
        "grade": True,
        "solution": False,
        "locked": False,
        "grade_id": "visible",
        "points": 1,
        "schema_version": 3,
    }
    nb = nbformat.v4.new_notebook(cells=[cell])
    nb.metadata.kernelspec = {"name": "python3", "display_name": "Python 3", "language": "python"}
    path = tmp_path / "x.ipynb"
    nbformat.write(nb, path)
    lab_validate.install_honest_cli()
    validator = Validator()
    validator.stream = io.StringIO()
    validator.validate_and_print(str(path))
    said = validator.stream.getvalue()
    assert "Success" not in said and "visible tests pass" in said
    assert f"make check NB={path}" in said and "python -m course_tools.student.selfcheck" in said

    lab_validate.install_honest_cli(lab_validate.CLASS_HINT)  # a class: no self-check to offer
    validator.stream = io.StringIO()
    validator.validate_and_print(str(path))
    said = validator.stream.getvalue()
    assert "Success" not in said and "hidden tests run when your notebook is graded" in said
    assert "make check" not in said
    lab_validate.install_honest_cli()


def _release_copy(tmp_path: Path, solved: set[str] = frozenset()) -> Path:
    """A fetched copy of the 1.7 release, with the functions named in ``solved`` written."""
    assignment = ASSIGNMENT_OF["rodrigues"]
    folder = tmp_path / assignment.name
    shutil.copytree(ROOT / "exercises" / assignment.name, folder)
    path = folder / f"{assignment.notebook}.ipynb"
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        name = nbcells.grade_id(cell).removesuffix("-solution") if nbcells.is_solution(cell) else ""
        if name in solved:
            cell.source = EXERCISES[name].solution_source()
    nbformat.write(nb, path)
    return path


def test_validate_in_a_class_runs_the_visible_tests_and_no_hidden_one(tmp_path):
    """The hub's Validate: the worked examples only, from the release's data."""
    solved = {e.name for e in ASSIGNMENT_OF["rodrigues"].exercises}
    right = lab_validate.validate_visible(_release_copy(tmp_path / "right", solved))
    assert right == {"success": True, "value": {}}
    blank = lab_validate.validate_visible(_release_copy(tmp_path / "blank", solved - {"rodrigues"}))
    failed = blank["value"]["failed"]
    assert [f["source"] for f in failed] == [
        'from course_tools.student.checks import check\n\ncheck("rodrigues", rodrigues, "example")'
    ]
    assert "NotImplementedError" in failed[0]["raw_error"], failed[0]["raw_error"]
    for part in ("basic", "random", "edge", "robust"):
        assert f'"{part}")' not in str(blank)


def test_validate_in_a_class_finds_a_deleted_test_cell(tmp_path):
    path = _release_copy(tmp_path)
    nb = nbformat.read(path, as_version=4)
    nb.cells = [c for c in nb.cells if nbcells.grade_id(c) != "rodrigues-edge"]
    nbformat.write(nb, path)
    reply = lab_validate.validate_visible(path)
    assert [f["source"] for f in reply["value"]["failed"]] == ["(the test cell rodrigues-edge)"]
    (path.parent / "example_checks.json").unlink()
    reply = lab_validate.validate_visible(path)
    assert reply["success"] is False and "example_checks.json" in reply["value"]


def test_validate_explains_a_notebook_without_tests():
    reply = lab_validate.validate(ROOT / "course" / "index.ipynb", ROOT)
    assert reply["success"] is False and "no tests" in reply["value"]


@pytest.mark.slow
def test_validate_lists_the_cells_that_lost_points_from_one_selfcheck_process(tmp_path):
    reply = lab_validate.validate(RELEASE, ROOT)
    assert reply["success"] is True
    failed = reply["value"]["failed"]
    edge = next(f for f in failed if "-> grubler-edge:" in f["source"])
    total = sum(e.max_score for e in ASSIGNMENT_OF["grubler"].exercises)
    assert edge["source"].endswith(
        f"-> grubler-edge: 0 / 2 points (self-check with the hidden tests: 0 / {total} points "
        "for the notebook)"
    )
    assert "NotImplementedError" in edge["raw_error"] and edge["error"] == html_escape(
        edge["raw_error"]
    )
    renamed = tmp_path / "renamed.ipynb"
    shutil.copyfile(RELEASE, renamed)
    reply = lab_validate.validate(renamed, ROOT)
    assert reply["success"] is False
    assert reply["value"].startswith("The self-check could not grade renamed.ipynb: cannot tell")


def test_feedback_pages_carry_no_paths_of_the_grading_machine():
    scrub = feedback.path_scrubber(ROOT)
    numpy_file = f"{sys.prefix}/lib/python3.11/site-packages/numpy/linalg/_linalg.py"
    assert scrub(f"File {numpy_file}:12") == "File site-packages/numpy/linalg/_linalg.py:12"
    assert scrub(f"File {ROOT}/course_tools/grading/x.py") == "File course_tools/grading/x.py"


@pytest.mark.slow
def test_feedback_renders_math_from_a_local_mathjax(tmp_path):
    course = ScratchCourse(ROOT, tmp_path)
    assignment = "1.1-degrees-of-freedom"
    course.generate(assignment)
    course.submit("alice", assignment, RELEASE)
    course.autograde(assignment, "alice")
    course.nbgrader("generate_feedback", assignment, "--force")
    page = tmp_path / "feedback" / "alice" / assignment / "degrees_of_freedom.html"
    html = page.read_text()
    src = re.search(r'<script src="([^"]*MathJax\.js[^"]*)"', html).group(1)
    assert src.startswith("../../mathjax/MathJax.js")
    assert (page.parent / src.split("?")[0]).resolve().is_file()
    assert "cdnjs" not in html and str(tmp_path) not in html and str(ROOT) not in html


@pytest.mark.slow
def test_make_check_prints_no_make_error_for_fewer_points():
    if shutil.which("make") is None:
        pytest.skip("no make")
    proc = subprocess.run(
        ["make", "--no-print-directory", "check", f"NB={RELEASE.relative_to(ROOT)}"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "make: ***" not in proc.stdout + proc.stderr
    assert "0 / " in proc.stdout and "Not full marks yet" in proc.stdout
    missing = subprocess.run(
        ["make", "--no-print-directory", "check", "NB=no/such.ipynb"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert missing.returncode == 2 and "cannot grade" in missing.stderr
