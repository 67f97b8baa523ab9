"""The student's and the instructor's JupyterLab in a real browser (Playwright and Chromium).

The servers are the ones ``make lab`` and ``make instructor`` start (``course_tools.workspace``),
each on a free loopback port with a token of its own; the student's is rooted at a fresh
workspace in a temporary folder, the instructor's at a scratch copy of the course directory, so
that a developer's my-work/ and gradebook.db are never touched. Chromium is Debian's package
(``apt-get install chromium``), driven headless through its executable path: nothing is
downloaded. Screenshots go to tests/screenshots/ (git-ignored).

The tests run in order and share one student server and one browser page: the start page, a
chapter run with Run All (figures, a slider that redraws, no error output), an exercise copy
(a wrong and then a right implementation typed into the solution cell, the visible test's
message read), Validate (what it claims), formgrader as instructor (the nine assignments), and
at the end the tracked notebooks, which must be unchanged.
"""

from __future__ import annotations

import importlib.util
import json
import os
import secrets
import shutil
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest

from course_tools import workspace

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
SHOTS = ROOT / "tests" / "screenshots"
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
LAUNCH_ARGS = ["--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu"]
CHAPTER = "course/1.4-task-space-and-workspace.ipynb"  # figures and two joint sliders
EXERCISE = "exercises/1.4-workspace/workspace.ipynb"  # planar_2r_reachable
READY = ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-MarkdownOutput"
CURRENT = ".jp-NotebookPanel:not(.lm-mod-hidden)"

# Wrong on the worked example: the test of the annulus turned round.
WRONG = """def planar_2r_reachable(p, L1, L2):
    r = np.linalg.norm(p)
    return not (abs(L1 - L2) <= r <= L1 + L2)
"""
# Right on the worked example, wrong on the hidden edge cases (the boundary circles).
STRICT = """def planar_2r_reachable(p, L1, L2):
    r = np.linalg.norm(p)
    return bool(abs(L1 - L2) < r < L1 + L2)
"""


def right_answer() -> str:
    """A right implementation from the bank of the grading tests (kept in step with the checks)."""
    spec = importlib.util.spec_from_file_location(
        "bank", ROOT / "tests/banks/planar_2r_reachable.py"
    )
    bank = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bank)
    return next(iter(bank.CORRECT.values())).strip() + "\n"


# The tracked notebooks whose copies the browser opens, runs and saves, checked with the
# Jupyter configuration folders that the servers read. (Only these: other engineers may be
# editing the rest of a shared work tree while the test runs.)
OPENED = ("course/index.ipynb", CHAPTER, EXERCISE)


def _ran_cells(path: str) -> list[int]:
    """The cells of a tracked notebook that carry outputs or an execution count."""
    nb = json.loads((ROOT / path).read_text())
    return [
        i
        for i, c in enumerate(nb["cells"])
        if c.get("outputs") or c.get("execution_count") is not None
    ]


def _git_status() -> str:
    return subprocess.run(
        ["git", "status", "--porcelain", "--", *OPENED, workspace.CONFIG],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Lab:
    """A running JupyterLab server of one role."""

    def __init__(self, role: str, course_root: Path, tmp: Path):
        self.port, self.token = _free_port(), secrets.token_hex(16)
        kwargs = {"workspace": tmp / "my-work"} if role == "student" else {}
        if role == "student":
            workspace.sync(course_root, tmp / "my-work")
        else:
            workspace.ensure_gradebook(course_root)
        srv = workspace.server(
            role,
            course_root,
            port=self.port,
            token=self.token,
            open_browser=False,
            state_dir=tmp / f"{role}-lab-state",
            **kwargs,
        )
        self.root = Path(kwargs.get("workspace", course_root))
        self.log = tmp / f"{role}-server.log"
        with open(self.log, "w") as log:
            self.proc = subprocess.Popen(
                srv.argv, env=srv.env, cwd=srv.cwd, stdout=log, stderr=subprocess.STDOUT
            )
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                self.api("status")
                return
            except OSError:
                assert self.proc.poll() is None, self.log.read_text()[-3000:]
                time.sleep(0.5)
        raise AssertionError(f"JupyterLab did not start:\n{self.log.read_text()[-3000:]}")

    def url(self, path: str) -> str:
        sep = "&" if "?" in path else "?"
        return f"http://127.0.0.1:{self.port}/{path}{sep}token={self.token}"

    def api(self, path: str):
        with urllib.request.urlopen(self.url(f"api/{path}"), timeout=5) as r:
            return json.loads(r.read())

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(
            f"no Chromium at {CHROMIUM}: install Debian's package with "
            "`apt-get install -y chromium` (.ci/run does), or set CHROMIUM to its path"
        )
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.fail('playwright is missing: pip install -e ".[dev]"')
    SHOTS.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=LAUNCH_ARGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def tracked():
    """git's view of the tracked notebooks the browser opens, before any server runs."""
    return _git_status()


@pytest.fixture(scope="module")
def student(tmp_path_factory, tracked):
    lab = Lab("student", ROOT, tmp_path_factory.mktemp("student"))
    yield lab
    lab.stop()


@pytest.fixture(scope="module")
def page(browser, student):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    pg = context.new_page()
    pg.set_default_timeout(60_000)
    yield pg
    context.close()


def shot(pg, name: str) -> None:
    pg.screenshot(path=str(SHOTS / f"{name}.png"))


def open_notebook(pg, lab: Lab, path: str) -> None:
    pg.goto(lab.url(f"lab/tree/{path}?reset"))  # only this notebook, no restored tabs
    pg.wait_for_selector(READY)
    pg.wait_for_function(
        "() => document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) "
        ".jp-Notebook-ExecutionIndicator, .jp-KernelStatus') !== null"
    )


def wait_until_idle(pg, lab: Lab, path: str, timeout: float = 180) -> None:
    """No cell shows [*] and the kernel of ``path`` has been idle for about 2 s."""
    deadline, quiet_since = time.monotonic() + timeout, None
    while time.monotonic() < deadline:
        busy = pg.evaluate(
            "() => [...document.querySelectorAll('.jp-InputPrompt')]"
            ".some(e => e.textContent.includes('[*]'))"
        )
        kernels = [s["kernel"] for s in lab.api("sessions") if s["path"] == path]
        if not busy and kernels and all(k["execution_state"] == "idle" for k in kernels):
            quiet_since = quiet_since or time.monotonic()
            if time.monotonic() - quiet_since > 2:
                return
        else:
            quiet_since = None
        time.sleep(0.3)
    raise AssertionError("the notebook did not finish running")


def run_all(pg, lab: Lab, path: str) -> None:
    pg.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
    pg.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
    time.sleep(1)
    wait_until_idle(pg, lab, path)


def error_outputs(pg) -> list[str]:
    return pg.evaluate(
        f"() => [...document.querySelectorAll('{CURRENT} "
        '[data-mime-type="application/vnd.jupyter.stderr"]\')].map(e => e.textContent)'
    )


def cell_with(pg, text: str):
    return pg.locator(f"{CURRENT} .jp-CodeCell").filter(has_text=text).first


def type_into(pg, cell, code: str) -> None:
    cell.locator(".cm-content").click()
    pg.keyboard.press("Control+A")
    pg.keyboard.press("Delete")
    pg.keyboard.insert_text(code)


def output_text(cell) -> str:
    return cell.locator(".jp-OutputArea").evaluate("e => e.textContent")


# -- the student ---------------------------------------------------------------------------------


def test_start_page_shows_the_course_and_no_instructor_tools(page, student):
    open_notebook(page, student, "course/index.ipynb")
    page.locator(f"{CURRENT} h1", has_text="Foundations of Robot Motion").wait_for()
    menus = page.locator(".lm-MenuBar-itemLabel").all_text_contents()
    assert "Nbgrader" not in menus, menus
    assert page.locator("#nbgrader-create_assignemnt").count() == 0  # the sidebar
    assert page.locator(".jp-Toolbar :text-is('Validate')").count() == 1
    shot(page, "01-student-start-page")
    # A link of the start page opens the student's copy of the exercise, not the release.
    page.locator(f"{CURRENT} .jp-MarkdownOutput a", has_text="1.4").last.click()
    page.wait_for_selector(".lm-TabBar-tab:has-text('workspace.ipynb')")
    page.wait_for_selector(READY)
    assert page.url.split("?")[0].endswith(f"/lab/tree/{EXERCISE}"), page.url
    assert (student.root / EXERCISE).exists()


def test_a_chapter_runs_with_figures_and_a_slider_that_redraws(page, student):
    open_notebook(page, student, CHAPTER)
    run_all(page, student, CHAPTER)
    assert error_outputs(page) == []
    figures = page.locator(f"{CURRENT} .jp-OutputArea-output img")
    assert figures.count() >= 2
    slider = page.locator(f"{CURRENT} .widget-slider, {CURRENT} .widget-hslider").first
    slider.scroll_into_view_if_needed()
    # The cell's output: the static figure at the starting values, the sliders, and below them
    # the live figure, drawn when a slider moves.
    widget_area = slider.locator("xpath=ancestor::div[contains(@class,'jp-OutputArea')][1]")
    images = "el => [...el.querySelectorAll('img')].map(i => i.getAttribute('src')).join('|')"
    before = widget_area.evaluate(images)
    readout = slider.locator(".widget-readout").first.text_content()
    shot(page, "02-chapter-before-drag")
    handle = slider.locator(".noUi-handle").first
    box = handle.bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + 120, box["y"] + box["height"] / 2, steps=8)
    page.mouse.up()
    page.wait_for_function(
        f"([el, before]) => ({images})(el) !== before && el.querySelector('.widget-output img')",
        arg=[widget_area.element_handle(), before],
    )
    assert slider.locator(".widget-readout").first.text_content() != readout
    wait_until_idle(page, student, CHAPTER)
    assert error_outputs(page) == []
    shot(page, "03-chapter-after-drag")


def run_cell(pg, lab: Lab, cell) -> None:
    cell.locator(".cm-content").click()
    pg.keyboard.press("Shift+Enter")
    time.sleep(0.5)
    wait_until_idle(pg, lab, EXERCISE)


def test_an_exercise_copy_reports_a_wrong_and_a_right_answer(page, student):
    open_notebook(page, student, EXERCISE)
    setup = page.locator(f"{CURRENT} .jp-CodeCell").first  # numpy and the tolerance
    solution = cell_with(page, "def planar_2r_reachable")
    visible_test = cell_with(page, 'check("planar_2r_reachable"')
    run_cell(page, student, setup)
    type_into(page, solution, WRONG)
    run_cell(page, student, solution)
    run_cell(page, student, visible_test)
    message = output_text(visible_test)
    assert "CheckFailed" in message and "expected: True" in message and "received: False" in message
    visible_test.scroll_into_view_if_needed()
    shot(page, "04-exercise-wrong")
    type_into(page, solution, STRICT)
    run_cell(page, student, solution)
    run_cell(page, student, visible_test)
    message = output_text(visible_test)
    assert "CheckFailed" not in message and "example cases passed" in message, message
    visible_test.scroll_into_view_if_needed()
    shot(page, "05-exercise-visible-test-passes")


def _validate(page) -> str:
    page.locator(f"{CURRENT} .jp-Toolbar :text-is('Validate')").click()
    dialog = page.locator(".jp-Dialog")
    dialog.wait_for(timeout=120_000)
    return dialog.locator(".jp-Dialog-body").inner_text()


def test_validate_reports_the_hidden_tests_honestly(page, student):
    # STRICT passes the visible example but not the hidden edge cases (the boundary circles):
    # nbgrader's Validate said "Success!" here.
    text = _validate(page)
    page.locator(".jp-Dialog pre", has_text="planar_2r_reachable-edge").scroll_into_view_if_needed()
    shot(page, "06-validate-hidden-tests-fail")
    assert "Success" not in text, text
    assert "planar_2r_reachable-edge" in text and "self-check with the hidden tests" in text
    page.locator(".jp-Dialog .jp-mod-accept").click()
    solution = cell_with(page, "def planar_2r_reachable")
    type_into(page, solution, right_answer())
    run_cell(page, student, solution)
    text = _validate(page)
    shot(page, "07-validate-right")
    assert "planar_2r_reachable-" not in text, text
    page.locator(".jp-Dialog .jp-mod-accept").click()


# -- the instructor ------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def instructor(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("instructor")
    course = tmp / "course-dir"
    course.mkdir()
    shutil.copy2(ROOT / "nbgrader_config.py", course)
    for folder in ("solutions", "exercises", "course", workspace.CONFIG):
        shutil.copytree(ROOT / folder, course / folder)
    lab = Lab("instructor", course, tmp)
    yield lab
    lab.stop()


def test_formgrader_lists_the_nine_assignments(browser, instructor):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    pg = context.new_page()
    pg.set_default_timeout(60_000)
    pg.goto(instructor.url("lab?formgrader=true"))
    frame = pg.frame_locator("#formgrader iframe")
    names = frame.locator("tbody tr td:first-child a")
    names.nth(8).wait_for()
    found = sorted(names.all_text_contents())
    expected = sorted(p.name for p in (ROOT / "solutions").iterdir() if p.is_dir())
    assert found == expected and len(found) == 9
    shot(pg, "08-instructor-formgrader")
    # Create Assignment in the right sidebar; the Nbgrader menu without the exchange's views.
    assert pg.locator(".lm-TabBar-tab[title='Nbgrader Create Assignment']").count() == 1
    pg.locator(".lm-MenuBar-itemLabel", has_text="Nbgrader").click()
    items = pg.locator(".lm-Menu-item:not(.lm-mod-hidden) .lm-Menu-itemLabel").all_text_contents()
    assert "Formgrader" in items and "Create assignment" in items, items
    assert "Assignment List" not in items and "Course List" not in items, items
    shot(pg, "09-instructor-nbgrader-menu")
    context.close()
    assert " 500 " not in instructor.log.read_text()


# -- afterwards ----------------------------------------------------------------------------------


def test_the_tracked_notebooks_are_unchanged(page, student, tracked):
    page.goto(student.url("lab"))  # let autosave and the kernels run a little longer
    time.sleep(3)
    # Compared with git rather than byte for byte: a colleague may commit meanwhile.
    assert _git_status() == tracked
    assert {path: _ran_cells(path) for path in OPENED} == {path: [] for path in OPENED}
    copy = json.loads((student.root / EXERCISE).read_text())
    saved = "".join("".join(c["source"]) for c in copy["cells"])
    assert right_answer().strip() in saved, "the student's work is saved in the workspace copy"
    assert "language_info" in json.dumps(copy["metadata"]), "JupyterLab wrote into the copy"
