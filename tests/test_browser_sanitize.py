"""No student's script runs in the instructor's or a student's browser: a real Chromium loads the
feedback page and formgrader's grading page of a submission whose code displays active content
(a script, event handlers, a ``javascript:`` link, SVG with a script, a Javascript output) and
whose own Markdown cell holds a script and an event handler, and none of it runs.

The submission is graded by nbgrader's real command line in a scratch copy of the course
(``autograde``, then ``generate_feedback``). A control course, whose ``nbgrader_config.py`` lacks
``SanitizeStudentContent``, grades the same notebook, and the payloads do run on its feedback
page: the check can fail. Every payload writes ``window.__pwned``; a property installed before
the page's own scripts records each write, so the test names what ran. A page counts as seen
once it has loaded, shows the notebook's title, a harmless output and the student's Markdown
cell, and a ``javascript:`` link of the test's own, clicked after the student's, has run.

formgrader's grading page is served with the course's own configuration (its feedback template
is set for generate_feedback's exporter only, so formgrader keeps its own and the page is no
500). Chromium is Debian's package, driven headless (see tests/test_browser.py); deselect with
``-m "not slow"``.
"""

from __future__ import annotations

import contextlib
import json
import re
import secrets
import shutil
import socket
import subprocess
import time
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest

from course_tools.authoring.banks import solution_sources
from course_tools.common.scratch import ScratchCourse
from course_tools.student import workspace

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"
STUDENT = "mallory"
TITLE = "1.7 Exponential coordinates of rotation"  # the notebook's first heading
MARKER = "harmless output of the student"  # a display of the student's that must be shown
NOTE = "My notes on Rodrigues"  # the start of the student's own Markdown cell
TIMEOUT = 120_000  # ms: the machine is loaded

# After a right solution of rodrigues, in its solution cell: every kind of active content a
# student can display.
PAYLOAD = f"""
from IPython.display import HTML, SVG, Javascript, Markdown, display

display(HTML("<b>{MARKER}</b>"))
display(HTML("<script>window.__pwned = 1</script>"))
display(HTML('<img src=x onerror="window.__pwned = 2">'))
display(HTML('<a id=jslink href="javascript:window.__pwned = 3">click</a>'))
_svg = (
    "<svg xmlns='http://www.w3.org/2000/svg' onload='window.__pwned = 4'>"
    "<script>window.__pwned = 5</script></svg>"
)
display(SVG(_svg))
display(HTML(_svg))
display(Javascript("window.__pwned = 6"))
display(Markdown('<img src=x onerror="window.__pwned = 9">'))
"""
MARKDOWN = (
    f'{NOTE}: <script>window.__pwned = 7</script> and <img src=x onerror="window.__pwned = 8">'
)

# Installed before any script of the page: every write of window.__pwned is recorded (and read
# back as the last value written), and the page's own javascript: link, clicked after the
# student's, tells when javascript: URLs have had their turn.
RECORDER = """
(() => {
    const writes = [];
    let last;
    Object.defineProperty(window, '__pwned', {
        configurable: false,
        get() { return last; },
        set(v) { last = v; writes.push(v); },
    });
    Object.defineProperty(window, '__pwnedWrites', { get() { return writes.slice(); } });
})();
"""
SENTINEL = """() => {
    const a = document.createElement('a');
    a.id = 'test-sentinel';
    a.href = 'javascript:window.__sentinel = 1';
    a.textContent = 'sentinel';
    document.body.appendChild(a);
}"""


def hostile_notebook(course: ScratchCourse) -> nbformat.NotebookNode:
    """The release of the assignment, solved, with the payload after the solution of rodrigues
    and the student's Markdown cell after that."""
    name = course.notebook_name(ASSIGNMENT)
    nb = nbformat.read(course.root / "exercises" / ASSIGNMENT / f"{name}.ipynb", 4)
    solved = solution_sources(
        nbformat.read(course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb", 4)
    )
    for i, cell in enumerate(nb.cells):
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
        if cell.metadata.get("nbgrader", {}).get("solution"):
            cell.source = solved[grade_id]
            if grade_id == "rodrigues-solution":
                cell.source += "\n" + PAYLOAD
                at = i + 1
    nb.cells.insert(at, nbformat.v4.new_markdown_cell(MARKDOWN))
    return nb


def unsanitised(course: ScratchCourse) -> None:
    """The control: the course's pipeline without SanitizeStudentContent."""
    config = course.root / "nbgrader_config.py"
    text = config.read_text()
    listed = "    SandboxedExecute,\n    SanitizeStudentContent,\n"
    assert listed in text, "nbgrader_config.py no longer lists the sanitiser after the kernel"
    config.write_text(text.replace(listed, "    SandboxedExecute,\n"))


def grade(course: ScratchCourse, work: Path) -> ScratchCourse:
    course.generate(ASSIGNMENT)
    path = work / f"{STUDENT}.ipynb"
    nbformat.write(hostile_notebook(course), path)
    course.submit(STUDENT, ASSIGNMENT, path)
    course.nbgrader("autograde", ASSIGNMENT, "--force")
    course.nbgrader("generate_feedback", ASSIGNMENT, "--force")
    return course


@pytest.fixture(scope="module")
def courses(tmp_path_factory):
    """The sanitised course and the control, graded side by side."""
    tmp = tmp_path_factory.mktemp("sanitize")
    course = ScratchCourse(ROOT, tmp / "course")
    control = ScratchCourse(ROOT, tmp / "control")
    unsanitised(control)
    with ThreadPoolExecutor(2) as pool:
        jobs = [pool.submit(grade, c, c.root.parent) for c in (course, control)]
        return tuple(job.result() for job in jobs)


def feedback_page(course: ScratchCourse) -> Path:
    name = course.notebook_name(ASSIGNMENT)
    page = course.root / "feedback" / STUDENT / ASSIGNMENT / f"{name}.html"
    assert page.is_file(), f"no feedback page {page}"
    return page


def visit(browser, url: str, ran: set | None = None) -> tuple[list, list[str], str]:
    """Load ``url``, wait until it is loaded and shows the notebook, click the student's
    javascript: link if the page has one; return the writes of window.__pwned, the dialogs that
    opened and the page's text. ``ran`` (the control): wait until these writes happened."""
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    try:
        context.add_init_script(RECORDER)
        page = context.new_page()
        page.set_default_timeout(TIMEOUT)
        dialogs: list[str] = []

        def on_dialog(dialog):
            dialogs.append(f"{dialog.type}: {dialog.message}")
            dialog.dismiss()

        page.on("dialog", on_dialog)
        response = page.goto(url, wait_until="load")
        shown = url.split("token=")[0]
        assert response is None or response.ok, f"{shown}: HTTP {response.status}"
        page.get_by_text(TITLE).first.wait_for(state="visible")
        page.get_by_text(MARKER).first.wait_for(state="visible")
        page.get_by_text(NOTE).first.wait_for(state="visible")
        page.wait_for_load_state("load")
        links = page.locator("a").filter(has_text=re.compile(r"^\s*click\s*$"))
        for i in range(links.count()):
            links.nth(i).click()
        # javascript: URLs run in turn: once the page's own has run, the student's has too.
        page.evaluate(SENTINEL)
        page.locator("#test-sentinel").click()
        page.wait_for_function("() => window.__sentinel === 1")
        if ran:
            page.wait_for_function(
                "(ran) => ran.every(v => window.__pwnedWrites.includes(v))", arg=sorted(ran)
            )
        writes = page.evaluate("() => window.__pwnedWrites")
        pwned = page.evaluate("() => window.__pwned")
        assert (pwned is None) == (writes == [])
        return writes, dialogs, page.locator("body").inner_text()
    finally:
        context.close()


# -- the feedback ---------------------------------------------------------------------------------

# What runs on the unsanitised pages: every payload but the SVG of SVG(...), which nbconvert
# shows as an <img> of a data: URL (whose scripts never run; 4 and 5 run through HTML(...)).
# On the feedback page the Javascript output (6) is active too, but its <script> starts with
# nbconvert's `var element = $('#...')` and the page has no jQuery: it stops there.
RUNS_ON_FEEDBACK = {1, 2, 3, 4, 5, 7, 8, 9}
RUNS_ON_FORMGRADER = RUNS_ON_FEEDBACK | {6}


def test_the_control_feedback_runs_the_students_scripts(browser, courses):
    _, control = courses
    writes, _, _ = visit(browser, feedback_page(control).as_uri(), ran=RUNS_ON_FEEDBACK)
    assert set(writes) >= RUNS_ON_FEEDBACK, writes


def test_no_script_of_the_student_runs_on_the_feedback_page(browser, courses):
    course, _ = courses
    writes, dialogs, text = visit(browser, feedback_page(course).as_uri())
    assert writes == [], f"the student's scripts ran on the feedback page: writes {writes}"
    assert dialogs == []
    assert "HTML with active content" in text  # the student's Markdown, shown as text


# -- formgrader ---------------------------------------------------------------------------------


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def instructor_lab(course: ScratchCourse, tmp: Path):
    """The instructor's JupyterLab (formgrader on) rooted at ``course``, as ``make instructor``
    starts it (course_tools.student.workspace), on a free loopback port with a token; yields the
    base URL, the token and the server's log."""
    shutil.copytree(ROOT / workspace.CONFIG, course.root / workspace.CONFIG, dirs_exist_ok=True)
    workspace.ensure_gradebook(course.root)
    port, token = _free_port(), secrets.token_hex(16)
    srv = workspace.server(
        "instructor",
        course.root,
        port=port,
        token=token,
        open_browser=False,
        state_dir=tmp / "lab-state",
    )
    log_path = tmp / "server.log"
    base = f"http://127.0.0.1:{port}"
    with open(log_path, "w") as log:
        proc = subprocess.Popen(
            srv.argv, env=srv.env, cwd=srv.cwd, stdout=log, stderr=subprocess.STDOUT
        )
    try:
        deadline = time.monotonic() + 120
        while True:
            try:
                with urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=5) as r:
                    json.loads(r.read())
                break
            except OSError:
                assert proc.poll() is None, log_path.read_text()[-3000:]
                assert time.monotonic() < deadline, log_path.read_text()[-3000:]
                time.sleep(0.5)
        yield base, token, log_path
    finally:
        workspace.stop(proc)


@contextlib.contextmanager
def grading_page(course: ScratchCourse, tmp: Path):
    """formgrader's manual grading page of the student's notebook in ``course``, served by the
    instructor's JupyterLab; yields its URL and the server's log."""
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course.root / 'gradebook.db'}") as gb:
        submission = gb.find_submission_notebook(
            course.notebook_name(ASSIGNMENT), ASSIGNMENT, STUDENT
        ).id
    with instructor_lab(course, tmp) as (base, token, log):
        yield f"{base}/formgrader/submissions/{submission}/?index=0&token={token}", log


def test_the_control_grading_page_runs_the_students_scripts(browser, courses, tmp_path):
    _, control = courses
    with grading_page(control, tmp_path) as (url, _):
        writes, _, _ = visit(browser, url, ran=RUNS_ON_FORMGRADER)
    assert set(writes) >= RUNS_ON_FORMGRADER, writes


def test_no_script_of_the_student_runs_on_formgraders_grading_page(browser, courses, tmp_path):
    course, _ = courses
    with grading_page(course, tmp_path) as (url, log):
        writes, dialogs, text = visit(browser, url)
    assert writes == [], f"the student's scripts ran on formgrader's page: writes {writes}"
    assert dialogs == []
    assert "HTML with active content" in text  # the student's Markdown, shown as text
    assert " 500 " not in log.read_text()
