"""A throw-away class on JupyterHub for the hub tests (test_hub.py, test_browser_hub.py).

:class:`ScratchHub` writes a class list of one instructor and two students with fresh names (no
clash with real accounts or an earlier run), runs ``python -m course_tools.hub setup`` on it as
``make hub`` does (system users with private homes in a temporary folder, the exchange, the
instructor's course with the assignments of ``assignments``), starts ``hub/jupyterhub_config.py``
on free loopback ports with a fixed test password, and removes everything again: the hub (which
stops the servers it spawned), any process left running as one of the class's users, the
accounts, their homes and the folder. The servers' Python (``course_tools.hub.make_runtime``, on
a machine whose venv interpreter is private) is kept between runs in ``RUNTIME`` and made again
when the venv changes.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import pwd
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

from course_tools.hub import classroom as hub

ROOT = Path(__file__).resolve().parent.parent
# One per checkout: two checkouts side by side would each make it again for their own venv.
RUNTIME = (
    Path(tempfile.gettempdir())
    / f"robot-motion-hub-test-runtime-{hashlib.sha1(bytes(ROOT)).hexdigest()[:8]}"
)
PASSWORD = "robot-motion-test"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ScratchHub:
    def __init__(self, assignments: str = "1.4-workspace"):
        self.base = Path(tempfile.mkdtemp(prefix="robot-motion-hub-"))
        self.base.chmod(0o755)  # the members' servers reach the exchange below it
        tag = secrets.token_hex(3)
        self.instructor = f"rmi{tag}"
        self.students = [f"rma{tag}", f"rmb{tag}"]
        self.class_list = self.base / "class.csv"
        rows = [f"{self.instructor},instructor,Ada,Teacher"] + [
            f"{name},student,Student,{name[:3].upper()}" for name in self.students
        ]
        self.class_list.write_text("username,role,first_name,last_name\n" + "\n".join(rows) + "\n")
        self.port = free_port()
        self.env = {
            **os.environ,
            "ROBOT_MOTION_HUB_CLASS": str(self.class_list),
            "ROBOT_MOTION_HUB_STATE": str(self.base / "state"),
            "ROBOT_MOTION_HUB_HOMES": str(self.base / "home"),
            "ROBOT_MOTION_HUB_RUNTIME": str(RUNTIME),
            "ROBOT_MOTION_HUB_ASSIGNMENTS": assignments,
            "ROBOT_MOTION_HUB_PORT": str(self.port),
            "ROBOT_MOTION_HUB_API_PORT": str(free_port()),
            "ROBOT_MOTION_HUB_PROXY_API_PORT": str(free_port()),
            "ROBOT_MOTION_HUB_PASSWORD": PASSWORD,
        }
        self.settings = hub.Settings.from_env(self.env)
        self.proc: subprocess.Popen | None = None
        self.log = self.base / "jupyterhub.log"

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def home(self, name: str) -> Path:
        return self.settings.homes / name

    @property
    def course(self) -> Path:
        return self.home(self.instructor) / hub.COURSE_DIR

    def setup(self) -> float:
        """``python -m course_tools.hub setup`` on this class; returns its seconds."""
        start = time.monotonic()
        result = subprocess.run(
            [sys.executable, "-m", "course_tools.hub", "setup"],
            env=self.env,
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
        assert result.returncode == 0, result.stdout + result.stderr
        return time.monotonic() - start

    def start(self, timeout: float = 120) -> float:
        """Start the hub; returns the seconds until /hub/login answers."""
        proxy = ROOT / "node_modules" / ".bin" / "configurable-http-proxy"
        assert proxy.exists(), f"no {proxy}: run `make {proxy.relative_to(ROOT)}` (npm install)"
        start = time.monotonic()
        with open(self.log, "w") as log:
            self.proc = subprocess.Popen(
                [str(Path(sys.executable).parent / "jupyterhub"), "-f", "hub/jupyterhub_config.py"],
                env=self.env,
                cwd=ROOT,
                stdout=log,
                stderr=subprocess.STDOUT,
            )
        while time.monotonic() - start < timeout:
            assert self.proc.poll() is None, self.log.read_text()[-3000:]
            try:
                with urllib.request.urlopen(f"{self.url}/hub/login", timeout=5) as r:
                    if r.status == 200:
                        return time.monotonic() - start
            except (OSError, urllib.error.URLError):
                time.sleep(0.3)
        raise AssertionError(f"the hub did not answer:\n{self.log.read_text()[-3000:]}")

    def nbgrader(self, *args: str, user: str | None = None) -> subprocess.CompletedProcess:
        """nbgrader's command line as the instructor, in the course directory; or as the student
        ``user``, in their home with their server's configuration (hub/jupyterhub_config.py)."""
        name = user or self.instructor
        bindir = self.settings.server_bin()
        account = pwd.getpwnam(name)
        env = hub.user_env(name, Path(account.pw_dir), bindir)
        if user is not None:
            env |= {
                "JUPYTER_CONFIG_PATH": str(ROOT / "hub" / "jupyter_config" / "student"),
                "ROBOT_MOTION_EXCHANGE": str(self.settings.exchange),
                "ROBOT_MOTION_COURSE_ID": hub.COURSE_ID,
            }
        return subprocess.run(
            [str(bindir / "nbgrader"), *args],
            cwd=self.home(name) if user is not None else self.course,
            env=env,
            user=account.pw_uid,
            group=account.pw_gid,
            extra_groups=[],
            capture_output=True,
            text=True,
        )

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()  # JupyterHub stops the servers it spawned
            try:
                self.proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()

    def remove(self) -> None:
        """Stop the hub, then remove the accounts (and whatever still runs as them), their
        homes and the folder."""
        try:
            self.stop()
        finally:
            hub.remove(self.settings, hub.read_class(self.class_list))
            shutil.rmtree(self.base, ignore_errors=True)

    def __enter__(self) -> ScratchHub:
        return self

    def __exit__(self, *exc) -> None:
        self.remove()


def grades(csv_text: str) -> dict[tuple[str, str], float]:
    """(assignment, student) -> score of ``nbgrader export``'s grades.csv."""
    import csv
    import io

    return {
        (row["assignment"], row["student_id"]): float(row["score"])
        for row in csv.DictReader(io.StringIO(csv_text))
    }


def points(notebook: Path, prefix: str = "") -> float:
    """The points of the grade cells of ``notebook`` whose grade id starts with ``prefix``."""
    cells = json.loads(notebook.read_text())["cells"]
    return sum(
        c["metadata"]["nbgrader"].get("points", 0)
        for c in cells
        if c.get("metadata", {}).get("nbgrader", {}).get("grade")
        and c["metadata"]["nbgrader"]["grade_id"].startswith(prefix)
    )


def right_answer(function: str) -> str:
    """A right implementation of ``function`` from its test bank (tests/banks/)."""
    spec = importlib.util.spec_from_file_location("bank", ROOT / f"tests/banks/{function}.py")
    bank = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bank)
    return next(iter(bank.CORRECT.values())).strip() + "\n"


def solution_cell(notebook: Path, function: str) -> int:
    """The index of the solution cell of ``notebook`` that defines ``function``."""
    cells = json.loads(notebook.read_text())["cells"]
    return next(
        i
        for i, c in enumerate(cells)
        if c["cell_type"] == "code"
        and c.get("metadata", {}).get("nbgrader", {}).get("solution")
        and f"def {function}" in "".join(c["source"])
    )


def solve(notebook: Path, function: str) -> None:
    """Write the right answer of ``function`` into its solution cell of ``notebook`` (in place:
    the file keeps its owner)."""
    nb = json.loads(notebook.read_text())
    nb["cells"][solution_cell(notebook, function)]["source"] = right_answer(function)
    notebook.write_text(json.dumps(nb, indent=1))
