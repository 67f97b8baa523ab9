"""``make lab`` and ``make instructor`` on one machine, without the hub
(course_tools.student.workspace).

- Each role has its own default port, cookie secret and JupyterLab state.
- The URL ``make lab`` prints opens the start page; JupyterLab's terminal, at the workspace's
  root, runs ``make check NB=...`` (the workspace's Makefile hands it to the course's).
- On a fresh course directory, the instructor's start tells the gradebook every assignment, so
  that a collected submission autogrades without *Generate*; ``exercises/`` is not rewritten.
- A student's tab left open while the instructor's server then starts on the same port (the
  worst case) is not logged in there: its save of ``course/index.ipynb`` is refused, and the
  tracked files stay as they are; the instructor's lab opens formgrader at its first start.

The servers run in temporary folders (workspaces, JupyterLab state); the instructor's server
of the last test is rooted at this repository, whose tracked files it must not change.
"""

from __future__ import annotations

import asyncio
import json
import re
import secrets
import shutil
import subprocess
import sys
import time
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from hub_class import free_port

from course_tools.student import workspace

ROOT = Path(__file__).resolve().parent.parent
START = "course/index.ipynb"
EXERCISE = "exercises/1.4-workspace/workspace.ipynb"
TRACKED = (START, EXERCISE, "exercises", workspace.CONFIG)


def git_status() -> str:
    return subprocess.run(
        ["git", "status", "--porcelain", "--", *TRACKED],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout


def test_the_roles_have_their_own_port_cookie_secret_and_state(tmp_path):
    student = workspace.server("student", ROOT, tmp_path / "w", open_browser=False)
    instructor = workspace.server(
        "instructor", ROOT, open_browser=False, state_dir=tmp_path / "instructor-state"
    )

    def option(srv, name):
        return next(a.split("=", 1)[1] for a in srv.argv if a.startswith(f"--{name}="))

    assert option(student, "ServerApp.port") != option(instructor, "ServerApp.port")
    assert option(student, "ServerApp.cookie_secret_file") != option(
        instructor, "ServerApp.cookie_secret_file"
    )
    for var in ("JUPYTERLAB_SETTINGS_DIR", "JUPYTERLAB_WORKSPACES_DIR", "JUPYTER_CONFIG_DIR"):
        assert student.env[var] != instructor.env[var]
    assert option(student, "LabApp.default_url") == f"/lab/tree/{START}"


class Server:
    """A server of ``role`` as ``workspace.main`` starts it, on ``port`` (a token unless
    ``token`` is None: then it prints one, as ``make lab`` does)."""

    def __init__(self, role, port, tmp: Path, token=None, course=ROOT, **kwargs):
        self.port, self.token = port, token
        srv = workspace.server(
            role,
            course,
            port=port,
            token=token,
            open_browser=False,
            state_dir=tmp / f"{role}-state",
            **kwargs,
        )
        self.log = tmp / f"{role}.log"
        with open(self.log, "w") as log:
            self.proc = subprocess.Popen(
                srv.argv, env=srv.env, cwd=srv.cwd, stdout=log, stderr=subprocess.STDOUT
            )
        self.printed = self.wait_for(r"(http://127\.0\.0\.1:\d+/\S+)")
        if self.token is None:
            self.token = re.search(r"token=(\w+)", self.printed).group(1)

    def wait_for(self, pattern: str, timeout: float = 120) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            assert self.proc.poll() is None, self.log.read_text()[-3000:]
            found = re.search(pattern, self.log.read_text(errors="replace"), re.M)
            if found:
                return found.group(1)
            time.sleep(0.3)
        raise AssertionError(f"no {pattern!r} in the log:\n{self.log.read_text()[-3000:]}")

    def url(self, path: str) -> str:
        sep = "&" if "?" in path else "?"
        return f"http://127.0.0.1:{self.port}/{path}{sep}token={self.token}"

    def stop(self) -> None:
        workspace.stop(self.proc)


async def run_in_terminal(port: int, token: str, command: str, marker: str, timeout: float):
    """What a terminal of the server at ``port`` prints for ``command``, up to ``marker``."""
    from tornado.httpclient import HTTPRequest
    from tornado.websocket import websocket_connect

    request = urllib.request.Request(
        f"http://127.0.0.1:{port}/api/terminals?token={token}", data=b"{}", method="POST"
    )
    with urllib.request.urlopen(request, timeout=30) as r:
        name = json.loads(r.read())["name"]
    ws = await websocket_connect(
        HTTPRequest(f"ws://127.0.0.1:{port}/terminals/websocket/{name}?token={token}")
    )
    ws.write_message(json.dumps(["stdin", command + "\r"]))
    out = ""
    deadline = time.monotonic() + timeout
    while marker not in out:
        left = deadline - time.monotonic()
        assert left > 0, f"no {marker!r} in the terminal:\n{out[-3000:]}"
        message = await asyncio.wait_for(ws.read_message(), left)
        assert message is not None, out
        kind, *data = json.loads(message)
        if kind == "stdout":
            out += data[0]
    ws.close()
    return out


@pytest.mark.slow
def test_make_lab_opens_the_start_page_and_its_terminal_runs_make_check(browser, tmp_path):
    work = tmp_path / "my-work"
    workspace.sync(ROOT, work)
    lab = Server("student", free_port(), tmp_path, workspace=work)
    try:
        assert f"/lab/tree/{START}?token=" in lab.printed
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(lab.printed)
        current = page.locator("#jp-main-dock-panel .lm-TabBar-tab.jp-mod-current")
        current.wait_for(timeout=90_000)
        page.wait_for_function(
            "path => document.querySelector('#jp-main-dock-panel .lm-TabBar-tab.jp-mod-current')"
            "?.title.split('\\n').includes('Path: ' + path)",
            arg=START,
            timeout=90_000,
        )
        page.close()
        # The terminal starts at the workspace's root, where the student's copies are.
        command = f'make check NB={EXERCISE}; echo "check-exit:$((40+2))-$?"'
        with ThreadPoolExecutor(1) as pool:  # Playwright's loop runs in this thread
            out = pool.submit(
                asyncio.run, run_in_terminal(lab.port, lab.token, command, "check-exit:42-", 240)
            ).result()
        assert "check-exit:42-0" in out, out[-3000:]
        assert "Not full marks yet" in out, out[-3000:]
    finally:
        lab.stop()


@pytest.mark.slow
def test_a_fresh_course_autogrades_a_submission_without_generate(tmp_path):
    course = tmp_path / "course"
    course.mkdir()
    shutil.copy2(ROOT / "nbgrader_config.py", course / "nbgrader_config.py")
    shutil.copytree(ROOT / "solutions", course / "solutions")
    shutil.copytree(ROOT / "exercises", course / "exercises")
    before = {p: p.read_bytes() for p in (course / "exercises").rglob("*.ipynb")}
    workspace.ensure_gradebook(course, assignments=True)
    assert {p: p.read_bytes() for p in (course / "exercises").rglob("*.ipynb")} == before
    submitted = course / "submitted" / "alice" / "1.4-workspace"
    submitted.mkdir(parents=True)
    shutil.copy2(ROOT / EXERCISE, submitted / "workspace.ipynb")
    bindir = Path(sys.executable).parent
    result = subprocess.run(
        [str(bindir / "nbgrader"), "autograde", "1.4-workspace"],
        cwd=course,
        env={"PATH": workspace.venv_path(), "HOME": str(tmp_path)},
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert (course / "autograded" / "alice" / "1.4-workspace" / "workspace.ipynb").exists()
    assert workspace.add_assignments(course, course / "gradebook.db") == []  # once


@pytest.mark.slow
def test_a_student_tab_left_open_cannot_save_into_the_instructors_course(browser, tmp_path):
    before = git_status(), (ROOT / START).read_bytes()
    work = tmp_path / "my-work"
    workspace.sync(ROOT, work)
    port = free_port()
    student = Server("student", port, tmp_path, token=secrets.token_hex(16), workspace=work)
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    try:
        tab = context.new_page()
        tab.goto(student.url(f"lab/tree/{START}"))
        tab.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-MarkdownOutput").first.wait_for(
            timeout=90_000
        )
        student.stop()
        # The instructor's server on the very same port, the student's tab still open.
        instructor = Server("instructor", port, tmp_path, token=secrets.token_hex(16))
        try:
            # What the tab's autosave would send, with the tab's cookies and XSRF token.
            status = tab.evaluate(
                """async (path) => {
                    const xsrf = (document.cookie.match(/_xsrf=([^;]+)/) || [])[1] || '';
                    const model = {type: 'notebook', format: 'json',
                                   content: {cells: [], metadata: {}, nbformat: 4,
                                             nbformat_minor: 5}};
                    const r = await fetch('/api/contents/' + path, {method: 'PUT',
                        headers: {'X-XSRFToken': decodeURIComponent(xsrf),
                                  'Content-Type': 'application/json'},
                        body: JSON.stringify(model)});
                    return r.status;
                }""",
                START,
            )
            assert status in (401, 403), status
            # And the instructor's own lab (another window: a second one of the same workspace
            # would get a fresh one) opens formgrader at its first start.
            own = browser.new_context(viewport={"width": 1400, "height": 1000})
            try:
                fresh = own.new_page()
                fresh.goto(instructor.url("lab"))
                fresh.frame_locator("#formgrader-iframe iframe").locator("body").get_by_text(
                    "Manage Assignments"
                ).first.wait_for(timeout=120_000)
            finally:
                own.close()
        finally:
            instructor.stop()
    finally:
        context.close()
        if student.proc.poll() is None:
            student.stop()
    assert (git_status(), (ROOT / START).read_bytes()) == before
