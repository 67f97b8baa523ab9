"""No student's script runs in the instructor's or a student's browser: a real Chromium loads the
feedback page and formgrader's grading page of a submission whose code displays active content
(a script, event handlers, a ``javascript:`` link, SVG with a script, a Javascript output, a
Markdown output with a ``javascript:`` link, MathJax's ``\\href``) and whose own Markdown cells
hold a script and an event handler, ``javascript:`` and ``data:`` links in Markdown's own syntax
(inline, reference-style, autolink, any case, an entity in the scheme, leading spaces) and an
``\\href`` in maths; every link on the page is clicked, and none of it runs.

The submission is graded by nbgrader's real command line in a scratch copy of the course
(``autograde``, then ``generate_feedback``). A control course, whose ``nbgrader_config.py`` lacks
``SanitizeStudentContent``, grades the same notebook, and the payloads do run on its feedback
page: the check can fail. Every payload writes ``window.__pwned``; a property installed before
the page's own scripts records each write, so the test names what ran. A page counts as seen
once it has loaded, shows the notebook's title, a harmless output and the student's Markdown
cells, and MathJax has typeset it. Then every link of the page is clicked, one at a time: a
listener that comes first records the scheme the browser reads in its address and keeps any
link but a ``javascript:`` one from leaving the page, and a ``javascript:`` link of the test's
own, clicked after each, tells when that link has had its turn.

Without a browser, the same grading shows that the autograded notebook (what formgrader renders),
the feedback page and the class report hold no live unsafe link and no typeset ``\\href``
(tests/active_content.py reads the pages), where the control's notebook and feedback do.

formgrader's grading page is served with the course's own configuration (its feedback template
is set for generate_feedback's exporter only, so formgrader keeps its own and the page is no
500). Chromium is Debian's package, driven headless (see tests/test_browser.py); deselect with
``-m "not slow"``.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import nbformat
import pytest
from active_content import active_content, page_findings

from course_tools.authoring.banks import solution_sources
from course_tools.common.cells import is_locked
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
PAYLOAD = (
    f"""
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
    + r"""
display(Markdown("[click](javascript:window.__pwned=17)"))
display(HTML(r"<p>$\href{javascript:window.__pwned=18}{click}$</p>"))
"""
)
MARKDOWN = (
    f'{NOTE}: <script>window.__pwned = 7</script> and <img src=x onerror="window.__pwned = 8">'
)
# The student's Markdown links that run when clicked (10 to 15, but 13), a data: link (16) and
# an honest one.
LINKS_NOTE = "My links"
HONEST_LINK = "https://example.org/book"
LINKS = (
    f"{LINKS_NOTE}: [click](javascript:window.__pwned=10), [click](JaVaScRiPt:window.__pwned=11),"
    " [click][r], [click](&#106;avascript:window.__pwned=14),"
    " [click](  javascript:window.__pwned=15),"
    " [click](data:text/html,%3Cscript%3Ewindow.__pwned=16%3C/script%3E)"
    f" and [the book]({HONEST_LINK}).\n\n[r]: javascript:window.__pwned=12\n"
)
# An autolink, in a cell of its own (the sanitiser before this one took it for HTML).
AUTOLINK_NOTE = "My autolink"
AUTOLINK = f"{AUTOLINK_NOTE}: <javascript:window.__pwned=13>"
MATHS_NOTE = "My maths"
MATHS = f"{MATHS_NOTE}: $\\href{{javascript:window.__pwned=19}}{{click}}$"

# Installed before any script of the page: every write of window.__pwned is recorded (and read
# back as the last value written); a click on a link records the scheme this browser reads in
# its address, and any link but a javascript: one is kept from leaving the page.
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
    window.__clicked = [];
    window.addEventListener('click', (event) => {
        const link = event.target.closest && event.target.closest('a, area');
        if (!link || link.id === 'test-sentinel') return;
        const href = link.getAttribute('href')
            ?? link.getAttributeNS('http://www.w3.org/1999/xlink', 'href') ?? '';
        let scheme;
        try { scheme = new URL(href, document.baseURI).protocol; } catch (e) { scheme = 'bad:'; }
        window.__clicked.push(scheme + ' ' + href.slice(0, 80));
        if (scheme !== 'javascript:') event.preventDefault();
    }, true);
})();
"""
# The test's own javascript: link, clicked after each of the page's: javascript: URLs run in
# turn, so once it has set window.__sentinel to n, the link clicked before it has had its turn.
SENTINEL = """(n) => {
    let a = document.getElementById('test-sentinel');
    if (!a) {
        a = document.createElement('a');
        a.id = 'test-sentinel';
        a.textContent = 'sentinel';
        document.body.appendChild(a);
    }
    a.href = 'javascript:window.__sentinel = ' + n;
}"""
# Resolves once MathJax (where the page has it) has typeset the page.
TYPESET = """() => new Promise((done) => {
    const hub = window.MathJax && window.MathJax.Hub;
    hub && hub.Queue ? hub.Queue(() => done(true)) : done(false);
})"""
UNSAFE = ("javascript:", "data:", "vbscript:")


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
    for text in (MATHS, AUTOLINK, LINKS, MARKDOWN):
        nb.cells.insert(at, nbformat.v4.new_markdown_cell(text))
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


@dataclass
class Visit:
    """What a visit saw: the writes of window.__pwned, the dialogs that opened, the schemes and
    addresses of the links clicked, and the page's text."""

    writes: list
    dialogs: list[str]
    clicked: list[str]
    text: str

    def unsafe_clicks(self) -> list[str]:
        return [c for c in self.clicked if c.startswith(UNSAFE)]


def visit(browser, url: str, ran: set | None = None, links: str = "a, area") -> Visit:
    """Load ``url``, wait until it is loaded, shows the notebook and is typeset, click every
    link (``links``: a CSS selector), each followed by the test's own javascript: link; what
    was seen. ``ran`` (the control): wait until these writes happened."""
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
        for text in (TITLE, MARKER, NOTE, LINKS_NOTE, AUTOLINK_NOTE, MATHS_NOTE):
            page.get_by_text(text).first.wait_for(state="visible")
        page.wait_for_load_state("load")
        page.evaluate(TYPESET)
        every = page.locator(links)
        count = every.count()
        assert count > 0
        for i in range(count):
            every.nth(i).dispatch_event("click")
            page.evaluate(SENTINEL, i + 1)
            page.locator("#test-sentinel").dispatch_event("click")
            page.wait_for_function("(n) => window.__sentinel === n", arg=i + 1)
        if ran:
            page.wait_for_function(
                "(ran) => ran.every(v => window.__pwnedWrites.includes(v))", arg=sorted(ran)
            )
        writes = page.evaluate("() => window.__pwnedWrites")
        pwned = page.evaluate("() => window.__pwned")
        assert (pwned is None) == (writes == [])
        clicked = page.evaluate("() => window.__clicked")
        assert len(clicked) == count, (count, clicked)  # every click reached the listener
        return Visit(writes, dialogs, clicked, page.locator("body").inner_text())
    finally:
        context.close()


# -- the feedback ---------------------------------------------------------------------------------

# What runs on the unsanitised pages once every link is clicked: every payload but the SVG of
# SVG(...), which nbconvert shows as an <img> of a data: URL (whose scripts never run; 4 and 5
# run through HTML(...)), the data: link (16: Chromium opens no data: URL in a page) and the
# \href links (18, 19: the feedback's MathJax has the Safe extension, which drops javascript:
# links; formgrader's comes from a CDN, which this machine cannot reach).
# On the feedback page the Javascript output (6) is active too, but its <script> starts with
# nbconvert's `var element = $('#...')` and the page has no jQuery: it stops there.
RUNS_ON_FEEDBACK = {1, 2, 3, 4, 5, 7, 8, 9, 10, 11, 12, 13, 14, 15, 17}
RUNS_ON_FORMGRADER = RUNS_ON_FEEDBACK | {6}
# formgrader's page: the links of the notebook it shows (its own bar's leave the page).
FORMGRADER_LINKS = "#notebook-container a, #notebook-container area"


def test_the_control_feedback_runs_the_students_scripts(browser, courses):
    _, control = courses
    seen = visit(browser, feedback_page(control).as_uri(), ran=RUNS_ON_FEEDBACK)
    assert set(seen.writes) >= RUNS_ON_FEEDBACK, seen.writes
    assert len(seen.unsafe_clicks()) >= 8, seen.clicked


def test_no_script_of_the_student_runs_on_the_feedback_page(browser, courses):
    course, _ = courses
    seen = visit(browser, feedback_page(course).as_uri())
    assert seen.writes == [], f"the student's scripts ran on the feedback page: {seen.writes}"
    assert seen.dialogs == []
    assert seen.unsafe_clicks() == []
    assert f"https: {HONEST_LINK}" in seen.clicked  # the honest link is still a link
    assert "HTML with active content" in seen.text  # the student's Markdown, shown as text
    assert "removed 7 unsafe link addresses" in seen.text  # the links, said to be removed
    assert "removed 1 unsafe link address " in seen.text  # the autolink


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
        seen = visit(browser, url, ran=RUNS_ON_FORMGRADER, links=FORMGRADER_LINKS)
    assert set(seen.writes) >= RUNS_ON_FORMGRADER, seen.writes
    assert len(seen.unsafe_clicks()) >= 8, seen.clicked


def test_no_script_of_the_student_runs_on_formgraders_grading_page(browser, courses, tmp_path):
    course, _ = courses
    with grading_page(course, tmp_path) as (url, log):
        seen = visit(browser, url, links=FORMGRADER_LINKS)
    assert seen.writes == [], f"the student's scripts ran on formgrader's page: {seen.writes}"
    assert seen.dialogs == []
    assert seen.unsafe_clicks() == []
    assert f"https: {HONEST_LINK}" in seen.clicked
    assert "HTML with active content" in seen.text  # the student's Markdown, shown as text
    assert "removed 7 unsafe link addresses" in seen.text
    assert "removed 1 unsafe link address " in seen.text
    assert " 500 " not in log.read_text()


# -- the pages without a browser: the autograded notebook, the feedback, the class report --------


def autograded(course: ScratchCourse) -> nbformat.NotebookNode:
    name = course.notebook_name(ASSIGNMENT)
    return nbformat.read(course.root / "autograded" / STUDENT / ASSIGNMENT / f"{name}.ipynb", 4)


def student_markdown(nb: nbformat.NotebookNode) -> list[str]:
    return [c.source for c in nb.cells if c.cell_type == "markdown" and not is_locked(c)]


def test_the_autograded_notebook_holds_no_unsafe_link(courses):
    """What formgrader renders: nbconvert's pages of it hold nothing active, the Markdown links
    are gone from the student's cell, and the maths is shown as text; the control's pages hold
    the student's links and \\href."""
    course, control = courses
    nb = autograded(course)
    for template in ("lab", "classic"):
        assert active_content(nb, template) == [], template
    cells = "\n".join(student_markdown(nb))
    assert not re.search(r"__pwned=1[0-6]\b", cells), cells  # the links, removed
    assert "the book" in cells and HONEST_LINK in cells
    assert "```text\n" + MATHS in cells  # the \href, shown as text
    found = " ".join(active_content(autograded(control)))
    assert all(f"__pwned={n}" in found for n in range(10, 20)), found


def test_the_feedback_page_and_the_class_report_hold_no_unsafe_link(courses):
    course, control = courses
    assert page_findings(feedback_page(course).read_text(encoding="utf-8")) == []
    found = " ".join(page_findings(feedback_page(control).read_text(encoding="utf-8")))
    assert all(f"__pwned={n}" in found for n in range(10, 20)), found
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    argv = [sys.executable, "-m", "course_tools.grading.report", ASSIGNMENT]
    proc = subprocess.run(
        [*argv, "--course", str(course.root)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    report = course.root / "reports" / ASSIGNMENT / "index.html"
    assert page_findings(report.read_text(encoding="utf-8")) == []
