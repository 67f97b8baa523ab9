"""The student's and the instructor's JupyterLab in a real browser (Playwright and Chromium).

The servers are the ones ``make lab`` and ``make instructor`` start
(``course_tools.student.workspace``),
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
import secrets
import shutil
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest

from course_tools.student import workspace

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
SHOTS = ROOT / "tests" / "screenshots"
CHAPTER = "course/1.4-task-space-and-workspace.ipynb"  # figures and two joint sliders
EXERCISE = "exercises/1.4-workspace/workspace.ipynb"  # planar_2r_reachable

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
        workspace.stop(self.proc)


def _contents() -> dict[str, bytes | None]:
    return {p: (ROOT / p).read_bytes() if (ROOT / p).is_file() else None for p in OPENED}


@pytest.fixture(scope="module")
def tracked():
    """git's view of the tracked notebooks the browser opens, and their bytes, before any
    server runs."""
    return _git_status(), _contents()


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
    SHOTS.mkdir(parents=True, exist_ok=True)
    pg.screenshot(path=str(SHOTS / f"{name}.png"))


# Every wait below is for a state that holds whatever JupyterLab's windowing shows. A notebook
# in a background tab is hidden with `content-visibility: hidden` (no lm-mod-hidden class), and
# the cells of the current one out of view need not be rendered: a notebook is found by its tab's
# path, its cells by their index in the file, their text read with textContent, the kernel's
# state from the toolbar and /api/sessions.
CURRENT_PANEL = """(path) => {
    const tab = document.querySelector('#jp-main-dock-panel .lm-TabBar-tab.jp-mod-current');
    return tab && tab.title.split('\\n').includes('Path: ' + path) ? tab.dataset.id : null;
}"""
NUMBERED = r"/^\[\d+\]:?$/"  # an input prompt once its cell has run: [12]:
PROMPT = (
    "(el, i) => el.querySelector("
    "`.jp-Cell[data-windowed-list-index='${i}'] .jp-InputPrompt`)?.textContent.trim()"
)


class Notebook:
    """The notebook ``path`` (relative to the server's root) in the current tab of the page."""

    def __init__(self, pg, lab: Lab, path: str):
        self.pg, self.lab, self.path = pg, lab, path
        self.cells = json.loads((lab.root / path).read_text())["cells"]
        panel_id = pg.wait_for_function(CURRENT_PANEL, arg=path).json_value()
        self.panel = pg.locator(f"[id='{panel_id}']")
        # Loaded: the first cell shows the file's first line, and the kernel is idle.
        first = "".join(self.cells[0]["source"]).splitlines()[0].lstrip("# ").strip("*_` ")
        pg.wait_for_function(
            "([el, text]) => el.querySelector(\".jp-Cell[data-windowed-list-index='0']\")"
            "?.textContent.includes(text)",
            arg=[self.panel.element_handle(), first],
        )
        self.panel.locator(".jp-Notebook-ExecutionIndicator[data-status='idle']").wait_for(
            state="attached"
        )
        self.wait_until_idle()

    def index_of(self, text: str) -> int:
        """The index of the first cell of the file whose source holds ``text``."""
        return next(i for i, c in enumerate(self.cells) if text in "".join(c["source"]))

    def cell(self, index: int):
        return self.panel.locator(f".jp-Cell[data-windowed-list-index='{index}']")

    def code_cells(self) -> list[int]:
        return [i for i, c in enumerate(self.cells) if c["cell_type"] == "code"]

    def prompts(self, indices: list[int]) -> list[str | None]:
        """The input prompts of the cells ``indices``: [ ], [*] or [12]:."""
        return self.panel.evaluate(f"(el, indices) => indices.map(i => ({PROMPT})(el, i))", indices)

    def wait_until_run(self, indices: list[int], before: list, timeout: float = 180) -> None:
        """Every cell of ``indices`` shows a new execution count; then the kernel is idle."""
        ran = (
            f"([el, indices, before]) => indices.every((i, k) => {{ const p = ({PROMPT})(el, i);"
            f" return p != null && {NUMBERED}.test(p) && p !== before[k]; }})"
        )
        try:
            self.pg.wait_for_function(
                ran, arg=[self.panel.element_handle(), indices, before], timeout=timeout * 1000
            )
        except Exception as exc:
            raise AssertionError(
                f"cells {indices} of {self.path} did not all run: prompts {self.prompts(indices)}, "
                f"error outputs {self.error_outputs()}"
            ) from exc
        self.wait_until_idle(timeout)

    def wait_until_idle(self, timeout: float = 180) -> None:
        """No cell shows [*], the toolbar says idle, and the kernel of the notebook has been
        idle (by /api/sessions) for about 2 s."""
        deadline, quiet_since = time.monotonic() + timeout, None
        while time.monotonic() < deadline:
            busy = self.panel.evaluate(
                "el => [...el.querySelectorAll('.jp-InputPrompt')]"
                ".some(e => e.textContent.includes('[*]')) || el.querySelector("
                "'.jp-Notebook-ExecutionIndicator')?.dataset.status !== 'idle'"
            )
            kernels = [s["kernel"] for s in self.lab.api("sessions") if s["path"] == self.path]
            if not busy and kernels and all(k["execution_state"] == "idle" for k in kernels):
                quiet_since = quiet_since or time.monotonic()
                if time.monotonic() - quiet_since > 2:
                    return
            else:
                quiet_since = None
            time.sleep(0.3)
        raise AssertionError(f"the kernel of {self.path} did not become idle")

    def run_all(self) -> None:
        code = self.code_cells()
        before = self.prompts(code)
        self.pg.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
        self.pg.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
        self.wait_until_run(code, before)

    def run_cell(self, index: int) -> None:
        before = self.prompts([index])
        self.cell(index).locator(".cm-content").click()
        self.pg.keyboard.press("Shift+Enter")
        self.wait_until_run([index], before)

    def type_into(self, index: int, code: str) -> None:
        self.cell(index).locator(".cm-content").click()
        self.pg.keyboard.press("Control+A")
        self.pg.keyboard.press("Delete")
        self.pg.keyboard.insert_text(code)

    def output_text(self, index: int) -> str:
        return self.cell(index).locator(".jp-OutputArea").evaluate("e => e.textContent")

    def error_outputs(self) -> list[str]:
        return self.panel.evaluate(
            "el => [...el.querySelectorAll('[data-mime-type=\"application/vnd.jupyter.stderr\"]')]"
            ".map(e => e.textContent)"
        )


def wait_until_kernels_idle(lab: Lab, timeout: float = 60) -> None:
    """Every kernel of the server has been idle (by /api/kernels) for about 2 s."""
    deadline, quiet_since = time.monotonic() + timeout, None
    while time.monotonic() < deadline:
        if all(k["execution_state"] == "idle" for k in lab.api("kernels")):
            quiet_since = quiet_since or time.monotonic()
            if time.monotonic() - quiet_since > 2:
                return
        else:
            quiet_since = None
        time.sleep(0.3)
    raise AssertionError(f"the kernels did not become idle: {lab.api('kernels')}")


def open_notebook(pg, lab: Lab, path: str) -> Notebook:
    pg.goto(lab.url(f"lab/tree/{path}?reset"))  # only this notebook, no restored tabs
    return Notebook(pg, lab, path)


# -- the student ---------------------------------------------------------------------------------


def test_start_page_shows_the_course_and_no_instructor_tools(page, student):
    start = open_notebook(page, student, "course/index.ipynb")
    assert start.cell(0).locator("h1", has_text="Foundations of Robot Motion").count() == 1
    menus = page.locator(".lm-MenuBar-itemLabel").all_text_contents()
    assert "Nbgrader" not in menus, menus
    assert page.locator("#nbgrader-create_assignemnt").count() == 0  # the sidebar
    assert start.panel.locator(".jp-Toolbar :text-is('Validate')").count() == 1
    shot(page, "01-student-start-page")
    # A link of the start page opens the student's copy of the exercise, not the release.
    start.panel.locator(".jp-MarkdownOutput a", has_text="1.4").last.click()
    Notebook(page, student, EXERCISE)
    assert page.url.split("?")[0].endswith(f"/lab/tree/{EXERCISE}"), page.url
    assert (student.root / EXERCISE).exists()


def test_a_chapter_runs_with_figures_and_a_slider_that_redraws(page, student):
    chapter = open_notebook(page, student, CHAPTER)
    chapter.run_all()
    assert chapter.error_outputs() == []
    figures = chapter.panel.locator(".jp-OutputArea-output img")
    assert figures.count() >= 2
    slider = chapter.panel.locator(".widget-slider, .widget-hslider").first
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
    chapter.wait_until_idle()
    assert chapter.error_outputs() == []
    shot(page, "03-chapter-after-drag")


def test_an_exercise_copy_reports_a_wrong_and_a_right_answer(page, student):
    exercise = open_notebook(page, student, EXERCISE)
    setup = exercise.code_cells()[0]  # numpy and the tolerance
    solution = exercise.index_of("def planar_2r_reachable")
    visible_test = exercise.index_of('check("planar_2r_reachable"')
    exercise.run_cell(setup)
    exercise.type_into(solution, WRONG)
    exercise.run_cell(solution)
    exercise.run_cell(visible_test)
    message = exercise.output_text(visible_test)
    assert "CheckFailed" in message and "expected: True" in message and "received: False" in message
    exercise.cell(visible_test).scroll_into_view_if_needed()
    shot(page, "04-exercise-wrong")
    exercise.type_into(solution, STRICT)
    exercise.run_cell(solution)
    exercise.run_cell(visible_test)
    message = exercise.output_text(visible_test)
    assert "CheckFailed" not in message and "example cases passed" in message, message
    exercise.cell(visible_test).scroll_into_view_if_needed()
    shot(page, "05-exercise-visible-test-passes")


def _validate(page, notebook: Notebook) -> str:
    """Click Validate and read its dialog (nbgrader opens it once the result is there)."""
    notebook.panel.locator(".jp-Toolbar :text-is('Validate')").click()
    dialog = page.locator(".jp-Dialog")
    dialog.wait_for(timeout=120_000)
    return dialog.locator(".jp-Dialog-body").evaluate("e => e.textContent")


def _close_dialog(page) -> None:
    page.locator(".jp-Dialog .jp-mod-accept").click()
    page.locator(".jp-Dialog").wait_for(state="detached")


def test_validate_reports_the_hidden_tests_honestly(page, student):
    exercise = Notebook(page, student, EXERCISE)  # still open from the test before
    # STRICT passes the visible example but not the hidden edge cases (the boundary circles):
    # nbgrader's Validate said "Success!" here.
    text = _validate(page, exercise)
    page.locator(".jp-Dialog pre", has_text="planar_2r_reachable-edge").scroll_into_view_if_needed()
    shot(page, "06-validate-hidden-tests-fail")
    assert "Success" not in text, text
    assert "planar_2r_reachable-edge" in text and "self-check with the hidden tests" in text
    _close_dialog(page)
    solution = exercise.index_of("def planar_2r_reachable")
    exercise.type_into(solution, right_answer())
    exercise.run_cell(solution)
    text = _validate(page, exercise)
    shot(page, "07-validate-right")
    assert "planar_2r_reachable-" not in text, text
    _close_dialog(page)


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
    pg.locator(".lm-Menu-itemLabel", has_text="Formgrader").first.wait_for()  # the menu is open
    items = pg.locator(".lm-Menu-item:not(.lm-mod-hidden) .lm-Menu-itemLabel").all_text_contents()
    assert "Formgrader" in items and "Create assignment" in items, items
    assert "Assignment List" not in items and "Course List" not in items, items
    shot(pg, "09-instructor-nbgrader-menu")
    context.close()
    assert " 500 " not in instructor.log.read_text()


# -- afterwards ----------------------------------------------------------------------------------


def test_the_tracked_notebooks_are_unchanged(page, student, tracked):
    # The lab once more, with the workspace it restores: wait until it is up and every kernel
    # has been idle for about 2 s, so that anything it would write is written.
    page.goto(student.url("lab"))
    page.locator("#jp-main-dock-panel").wait_for(state="attached")
    wait_until_kernels_idle(student)
    # Compared with git, and a change of git's view only where the bytes changed too: a colleague
    # may commit a notebook meanwhile, which changes its status but not the file.
    status, contents = tracked
    now = _git_status()
    changed = {line[3:] for line in set(now.splitlines()) ^ set(status.splitlines())}
    written = {path for path in changed if _contents().get(path, b"") != contents.get(path)}
    assert not written, f"written: {sorted(written)}\nbefore:\n{status}\nafter:\n{now}"
    assert {path: _ran_cells(path) for path in OPENED} == {path: [] for path in OPENED}
    copy = json.loads((student.root / EXERCISE).read_text())
    saved = "".join("".join(c["source"]) for c in copy["cells"])
    assert right_answer().strip() in saved, "the student's work is saved in the workspace copy"
    assert "language_info" in json.dumps(copy["metadata"]), "JupyterLab wrote into the copy"
