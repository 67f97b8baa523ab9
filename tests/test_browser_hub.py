"""A class on JupyterHub in a real browser, from release to feedback (Playwright and Chromium).

The hub is ``make hub``'s (hub/jupyterhub_config.py, ``course_tools.hub setup``) on a scratch
class of one instructor and two students with fresh system accounts, on free loopback ports
(tests/hub_class.py), removed at the end whatever happens. The steps, each in the browser of the
user who takes it:

1. the instructor releases the assignment in formgrader (Manage Assignments, Release);
2. both students log in and fetch it from the Assignment List; the first submits it blank,
   then solves one function in JupyterLab and submits again (the later submission counts); the
   second submits it blank; then the first files her solved copy as the second's from her
   command line (``nbgrader submit --student=...``);
3. the instructor collects (formgrader's dialog shows the forged submission refused, moved
   into ``refused/`` of the course; the second student's own blank one is collected),
   autogrades each submission (Manage Submissions), grades one cell by hand (Manual Grading: a
   score typed into the cell of the first student), generates and releases the feedback
   (Manage Assignments);
4. the first student fetches the feedback from the Assignment List and opens the page, with
   every request that leaves this machine aborted: the math is typeset (MathJax from the
   student's own server);
5. ``nbgrader export``, typed into a terminal of the instructor's lab, has the right points
   for both.

Two steps go by the same server's URL instead of a click, as noted where they happen: opening
the fetched notebook (/lab/tree/...) and the feedback page (/files/..., which *Open in New
Browser Tab* of the file browser opens). Every wait is for a state (a modal, a list entry, a
saved tab, a row of the gradebook), never for a time.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import sqlite3
import time
import urllib.parse
from pathlib import Path

import pytest
from hub_class import PASSWORD, ROOT, ScratchHub, grades, points, right_answer, solution_cell
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from course_tools.hub import classroom as hub

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(os.geteuid() != 0, reason="creates system users: run as root"),
]

ASSIGNMENT = "1.4-workspace"
NOTEBOOK = "workspace.ipynb"
SOLVED = "planar_2r_reachable"  # the function the first student solves
MANUAL_CELL, MANUAL_SCORE = "planar_2r_fk-basic", 1.0  # graded by hand for the first student
SHOTS = ROOT / "tests" / "screenshots"
TIMINGS: dict[str, float] = {}


@pytest.fixture(scope="module")
def klass():
    h = ScratchHub(ASSIGNMENT)
    try:
        TIMINGS["setup"] = h.setup()
        TIMINGS["hub start"] = h.start()
        yield h
    finally:
        h.remove()
        print("hub timings:", {k: round(v, 1) for k, v in TIMINGS.items()})


class User:
    """One member's browser: a context of their own (their cookies), logged in to the hub."""

    def __init__(self, browser, h: ScratchHub, name: str):
        self.h, self.name = h, name
        self.context = browser.new_context(viewport={"width": 1400, "height": 1000})
        self.page = self.context.new_page()
        self.page.set_default_timeout(90_000)
        self.page.goto(f"{h.url}/hub/login")
        self.page.fill("#username_input", name)
        self.page.fill("#password_input", PASSWORD)
        self.page.click("#login_submit")  # the hub starts the server; the page waits for it

    def wait_for_lab(self) -> None:
        self.page.wait_for_url(f"**/user/{self.name}/lab**", timeout=240_000)
        self.page.locator("#jp-main-dock-panel").wait_for()

    def shot(self, name: str) -> None:
        SHOTS.mkdir(parents=True, exist_ok=True)
        self.page.screenshot(path=str(SHOTS / f"hub-{name}.png"))

    def menu(self, menu: str, item: str) -> None:
        # A menu still open (or closing) would take the click on the menu bar for a close.
        self.page.locator(".lm-Menu").first.wait_for(state="hidden")
        self.page.locator(".lm-MenuBar-itemLabel", has_text=menu).click()
        self.page.locator(".lm-Menu-itemLabel").get_by_text(item, exact=True).click()


class Student(User):
    def assignment_list(self):
        """The Assignment List, opened from the Nbgrader menu and refreshed."""
        self.menu("Nbgrader", "Assignment List")
        panel = self.page.locator("#assignments")
        panel.wait_for()
        panel.locator("#refresh_assignments_list").click()
        return panel

    def fetch(self) -> None:
        panel = self.assignment_list()
        released = panel.locator("#released_assignments_list .list_item", has_text=ASSIGNMENT)
        released.get_by_role("button", name="Fetch").click()
        panel.locator("#fetched_assignments_list .list_item", has_text=ASSIGNMENT).wait_for()

    def submit(self, count: int) -> None:
        """Submit; the Assignment List then shows ``count`` submissions."""
        panel = self.assignment_list()
        fetched = panel.locator("#fetched_assignments_list .list_item", has_text=ASSIGNMENT)
        fetched.get_by_role("button", name="Submit", exact=True).first.click()
        submitted = panel.locator("#submitted_assignments_list .nested_list_item")
        self.page.wait_for_function(
            "n => document.querySelectorAll("
            "'#submitted_assignments_list .nested_list_item').length === n",
            arg=count,
        )
        assert submitted.count() == count

    def solve(self, code: str) -> None:
        """Open the fetched notebook (by its /lab/tree URL), type ``code`` into the solution
        cell of the function, save, and check the saved file."""
        copy = self.h.home(self.name) / ASSIGNMENT / NOTEBOOK
        index = solution_cell(copy, SOLVED)
        self.page.goto(f"{self.h.url}/user/{self.name}/lab/tree/{ASSIGNMENT}/{NOTEBOOK}")
        panel = self.page.locator(".jp-NotebookPanel:not(.lm-mod-hidden)")
        panel.locator(".jp-MarkdownOutput").first.wait_for()
        cell = panel.locator(f".jp-Cell[data-windowed-list-index='{index}']")
        cell.scroll_into_view_if_needed()
        cell.locator(".cm-content").click()
        self.page.keyboard.press("Control+A")
        self.page.keyboard.press("Delete")
        self.page.keyboard.insert_text(code)
        # Save with the toolbar's button until the file holds the code (a click that lands
        # while JupyterLab is still taking in the typed text can be lost).
        save = panel.locator(".jp-Toolbar-item[data-jp-item-name='save'] button")
        clean = self.page.locator(
            "#jp-main-dock-panel .lm-TabBar-tab.jp-mod-current:not(.jp-mod-dirty)"
        )
        for _ in range(5):
            save.click()
            with contextlib.suppress(PlaywrightTimeout):
                clean.wait_for(timeout=15_000)
            saved = json.loads(copy.read_text())["cells"][index]
            if "".join(saved["source"]).strip() == code.strip():
                return
        raise AssertionError(f"{copy} was not saved with the code:\n{saved['source']}")


# A terminal of the page's Jupyter server, as JupyterLab opens one: create it, send a command,
# collect what it prints up to a marker.
TERMINAL = """async ([base, command, marker]) => {
    const xsrf = decodeURIComponent((document.cookie.match(/_xsrf=([^;]+)/) || [])[1] || '');
    const r = await fetch(base + 'api/terminals', {method: 'POST',
                                                  headers: {'X-XSRFToken': xsrf}});
    const {name} = await r.json();
    const ws = new WebSocket(`ws://${location.host}${base}terminals/websocket/${name}`);
    let out = '';
    return await new Promise((resolve, reject) => {
        ws.onopen = () => ws.send(JSON.stringify(['stdin', command + '\\r']));
        ws.onmessage = (e) => {
            const [kind, data] = JSON.parse(e.data);
            if (kind === 'stdout') {
                out += data;
                if (out.includes(marker)) { ws.close(); resolve(out); }
            }
        };
        ws.onerror = () => reject(new Error('terminal: ' + out));
    });
}"""


class Instructor(User):
    def terminal(self, command: str, marker: str) -> str:
        return self.page.evaluate(TERMINAL, [f"/user/{self.name}/", command, marker])

    @property
    def formgrader(self):
        return self.page.frame_locator("#formgrader-iframe iframe")

    def row(self):
        return self.formgrader.locator(
            "tr", has=self.formgrader.locator("td.name", has_text=ASSIGNMENT)
        )

    def confirm(self, what: str, shot: str = "") -> str:
        """Wait for formgrader's success dialog of ``what``, screenshot it as ``shot`` if named,
        close it, and return its text (an error dialog fails with its log)."""
        fg = self.formgrader
        fg.locator("#success-modal, #error-modal").first.wait_for(timeout=240_000)
        error = fg.locator("#error-modal")
        assert error.count() == 0, error.inner_text()
        modal = fg.locator("#success-modal")
        text = modal.inner_text()
        assert what in text
        if shot:
            self.shot(shot)
        modal.locator("button[data-dismiss='modal']").first.click()
        modal.wait_for(state="detached")
        return text

    def manage_assignments(self) -> None:
        self.formgrader.get_by_role("link", name="Manage Assignments").first.click()
        self.row().wait_for()

    def assignment_action(self, column: str, what: str, shot: str = "") -> str:
        self.row().locator(f"td.{column} a").click()
        return self.confirm(what, shot)


def gradebook_rows(course: Path, sql: str, *args):
    with contextlib.closing(sqlite3.connect(course / "gradebook.db", timeout=30)) as con:
        return con.execute(sql, args).fetchall()


def wait_until(predicate, timeout: float, what: str):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.3)
    raise AssertionError(f"timed out waiting for {what}")


def test_a_class_from_release_to_feedback(browser, klass):
    h = klass
    started = time.monotonic()
    alice_name, bob_name = h.students
    # Everyone logs in at once: the hub starts the three servers side by side.
    teacher = Instructor(browser, h, h.instructor)
    alice, bob = Student(browser, h, alice_name), Student(browser, h, bob_name)
    try:
        teacher.wait_for_lab()
        assert "formgrader=true" in teacher.page.url  # the instructor's lab opens formgrader
        TIMINGS["first lab"] = time.monotonic() - started

        # 1. Release.
        teacher.row().wait_for()
        teacher.assignment_action("release", "Successfully released")
        teacher.row().locator("td.status", has_text="released").wait_for()

        # 2. Fetch and submit: alice blank, then solved in part; bob blank.
        alice.wait_for_lab()
        bob.wait_for_lab()
        menus = alice.page.locator(".lm-MenuBar-itemLabel").all_inner_texts()
        assert "Nbgrader" in menus
        alice.page.locator(".lm-MenuBar-itemLabel", has_text="Nbgrader").click()
        alice.page.locator(".lm-Menu-itemLabel").get_by_text("Assignment List").wait_for()
        items = alice.page.locator(".lm-Menu-itemLabel").all_inner_texts()
        assert "Assignment List" in items and "Formgrader" not in items, items
        alice.page.keyboard.press("Escape")
        alice.fetch()
        bob.fetch()
        # Formgrader's Release wrote each student a copy of their own (their worked examples),
        # and the Assignment List's Fetch took it.
        own = h.settings.exchange / hub.COURSE_ID / "personal" / ASSIGNMENT
        data = "example_checks.json"
        for name in (alice_name, bob_name):
            fetched = (h.home(name) / ASSIGNMENT / data).read_bytes()
            assert fetched == (own / name / data).read_bytes(), name
        assert (own / alice_name / data).read_bytes() != (own / bob_name / data).read_bytes()
        alice.submit(1)
        bob.submit(1)
        alice.solve(right_answer(SOLVED))
        alice.submit(2)
        # alice files her solved copy as bob's from her command line (the Assignment List
        # cannot), with a cache of its own so that her Assignment List stays as it was.
        forged = h.nbgrader(
            "submit",
            ASSIGNMENT,
            f"--student={bob_name}",
            f"--Exchange.cache={h.home(alice_name) / '.forged-cache'}",
            user=alice_name,
        )
        assert forged.returncode == 0, forged.stdout + forged.stderr
        TIMINGS["submitted"] = time.monotonic() - started

        # 3. Collect (which refuses alice's copy filed as bob's), autograde, grade by hand,
        # feedback.
        log = teacher.assignment_action("collect", "Successfully collected", "collect-refused")
        (refused,) = (h.course / "refused").iterdir()
        assert refused.name.startswith(f"{bob_name}+{alice_name}+{ASSIGNMENT}+")
        assert (refused / NOTEBOOK).exists()
        refusal = f"Refused a submission filed as {bob_name}'s, owned by {alice_name}: "
        where = f"moved aside to {refused.relative_to(h.course)}"
        assert f"{refusal}not collected, {where}" in log, log
        teacher.row().locator("td.num-submissions", has_text="2").wait_for()
        teacher.row().locator("td.num-submissions a").click()
        fg = teacher.formgrader
        for student in (alice_name, bob_name):
            row = fg.locator("tr", has=fg.locator("td.student-id", has_text=student))
            row.locator("td.autograde a").click()
            teacher.confirm(f"Successfully autograded '{ASSIGNMENT}' for student '{student}'")
        TIMINGS["autograded"] = time.monotonic() - started
        teacher.shot("autograded")

        (notebook_id,) = gradebook_rows(
            h.course,
            "SELECT sn.id FROM submitted_notebook sn"
            " JOIN submitted_assignment sa ON sn.assignment_id = sa.id"
            " JOIN assignment a ON sa.assignment_id = a.id"
            " WHERE sa.student_id = ? AND a.name = ?",
            alice_name,
            ASSIGNMENT,
        )[0]
        fg.get_by_role("link", name="Manual Grading").first.click()
        fg.get_by_role("link", name=ASSIGNMENT, exact=True).first.click()
        fg.get_by_role("link", name=Path(NOTEBOOK).stem, exact=True).first.click()
        fg.locator(f"a[href*='/submissions/{notebook_id}']").first.click()
        # Ready once formgrader's model of the cell has rendered (its auto score as placeholder).
        score = fg.locator(f"input.score[id='{MANUAL_CELL}'][placeholder]")
        score.wait_for()
        score.fill(str(MANUAL_SCORE))
        score.press("Tab")  # formgrader saves a score when its input changes
        wait_until(
            lambda: (
                gradebook_rows(
                    h.course,
                    "SELECT g.manual_score FROM grade g JOIN base_cell gc ON g.cell_id = gc.id"
                    " WHERE g.notebook_id = ? AND gc.name = ?",
                    notebook_id,
                    MANUAL_CELL,
                )
                == [(MANUAL_SCORE,)]
            ),
            60,
            "the score typed in Manual Grading to reach the gradebook",
        )
        teacher.shot("manual-grade")

        fg.get_by_role("link", name="Manual Grading").first.click()  # the breadcrumb, back
        teacher.manage_assignments()
        teacher.assignment_action("generate-feedback", "Successfully generated feedback")
        teacher.assignment_action("release-feedback", "Successfully released feedback")

        # 4. The feedback, offline.
        aborted = []

        def offline(route):
            host = urllib.parse.urlsplit(route.request.url).hostname
            if host in ("127.0.0.1", "localhost"):
                route.continue_()
            else:
                aborted.append(route.request.url)
                route.abort()

        alice.context.route("**/*", offline)
        panel = alice.assignment_list()
        submitted = panel.locator("#submitted_assignments_list")
        submitted.get_by_role("button", name="Fetch Feedback").click()
        submitted.get_by_text("(view feedback)").first.wait_for()
        feedback_dir = h.home(alice_name) / ASSIGNMENT / "feedback"
        (page,) = [p for p in feedback_dir.glob("*/*.html")]
        rel = page.relative_to(h.home(alice_name)).as_posix()
        view = alice.context.new_page()
        view.goto(f"{h.url}/user/{alice_name}/files/{urllib.parse.quote(rel)}")
        view.wait_for_function(
            "() => document.querySelectorAll('.MathJax, .MathJax_Display').length > 0"
            " && !document.querySelector('#MathJax_Message:not([style*=\"none\"])')",
            timeout=90_000,
        )
        text = view.locator("body").inner_text()
        assert not re.search(r"\$[^$\n]{0,80}\\[A-Za-z]+", text), "raw LaTeX left on the page"
        view.locator(".MathJax").first.scroll_into_view_if_needed()
        SHOTS.mkdir(parents=True, exist_ok=True)
        view.screenshot(path=str(SHOTS / "hub-feedback.png"))
        TIMINGS["feedback seen"] = time.monotonic() - started

        # 5. The points: nbgrader export in a terminal of the instructor's lab.
        out = teacher.terminal(
            f'cd ~/{hub.COURSE_DIR} && nbgrader export; echo "export-exit:$((40+2))-$?"',
            "export-exit:42-",
        )
        assert "export-exit:42-0" in out, out[-3000:]
        scores = grades((h.course / "grades.csv").read_text())
        solved = points(ROOT / "solutions" / ASSIGNMENT / NOTEBOOK, SOLVED)
        assert solved > 0
        assert scores[(ASSIGNMENT, alice_name)] == solved + MANUAL_SCORE
        assert scores[(ASSIGNMENT, bob_name)] == 0  # his own blank copy, not alice's filed as his
    except Exception:
        for who, user in (("instructor", teacher), ("alice", alice), ("bob", bob)):
            with contextlib.suppress(Exception):
                user.shot(f"failed-{who}")
        raise
    finally:
        for user in (teacher, alice, bob):
            user.context.close()
