"""The class on JupyterHub (``make hub``): the class list, the authentication rule, and the
isolation of the accounts ``course_tools.hub setup`` makes.

The isolation test needs root (it creates system users, as ``make hub`` does); it runs the real
setup on a scratch class (tests/hub_class.py) and tries, as a student, what a student must not
be able to do: read another student's files, the instructor's course directory or the gradebook.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import pytest
from hub_class import ROOT, ScratchHub

from course_tools.hub import classroom as hub

needs_root = pytest.mark.skipif(os.geteuid() != 0, reason="creates system users: run as root")


def write_class(tmp_path, text: str):
    path = tmp_path / "class.csv"
    path.write_text("username,role,first_name,last_name\n" + text)
    return path


def test_the_class_list_of_the_repository_reads():
    members = hub.read_class(ROOT / "hub" / "class.csv")
    assert hub.instructor(members).username == "instructor"
    assert {m.role for m in members} == {"instructor", "student"}


@pytest.mark.parametrize(
    "rows, message",
    [
        ("teach,instructor,,\nAlice,student,,\n", "is not a user name"),
        ("teach,instructor,,\nalice,grader,,\n", "neither of"),
        ("teach,instructor,,\nalice,student,,\nalice,student,,\n", "listed twice"),
        ("alice,student,,\n", "0 instructors"),
        ("t1,instructor,,\nt2,instructor,,\n", "2 instructors"),
    ],
)
def test_a_wrong_class_list_names_its_mistake(tmp_path, rows, message):
    with pytest.raises(hub.ClassListError, match=message):
        hub.read_class(write_class(tmp_path, rows))


def test_a_system_account_is_never_a_member(tmp_path, monkeypatch):
    """root (uid 0) in the class list: setup refuses it, and remove neither kills its
    processes nor deletes it (both recorded here instead of done)."""
    root = hub.Member("root", "student")
    with pytest.raises(SystemExit, match="system account"):
        hub.ensure_account(root, tmp_path)
    done = []
    monkeypatch.setattr(hub.os, "kill", lambda *a: done.append(("kill", a)))
    monkeypatch.setattr(hub.subprocess, "run", lambda *a, **k: done.append(("run", a)))
    settings = hub.Settings(tmp_path / "class.csv", tmp_path, tmp_path, tmp_path)
    hub.remove(settings, [root])
    assert done == []


def test_the_fixed_password_is_refused_off_loopback(tmp_path):
    """DummyAuthenticator gives every account one password: the hub must not listen beyond
    this machine with it."""
    env = {
        **os.environ,
        "ROBOT_MOTION_HUB_CLASS": str(write_class(tmp_path, "teach,instructor,,\n")),
        "ROBOT_MOTION_HUB_STATE": str(tmp_path / "state"),
        "ROBOT_MOTION_HUB_IP": "0.0.0.0",
    }
    jupyterhub = os.path.join(os.path.dirname(sys.executable), "jupyterhub")
    result = subprocess.run(
        [jupyterhub, "-f", "hub/jupyterhub_config.py"],
        env=env,
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode != 0
    assert "not a loopback address" in result.stdout + result.stderr


def as_user(name: str, *argv: str) -> subprocess.CompletedProcess:
    return subprocess.run(["runuser", "-u", name, "--", *argv], capture_output=True, text=True)


@pytest.mark.slow
@needs_root
def test_no_student_reads_another_or_the_instructors_files():
    with ScratchHub() as h:
        h.setup()
        alice, bob = h.students
        secret = h.home(bob) / "my-answer.py"
        assert as_user(bob, "sh", "-c", f"echo 'x = 42' > {secret}").returncode == 0
        gradebook = h.course / "gradebook.db"
        assert gradebook.exists()
        for target in [secret, gradebook, h.course / "solutions", h.course / "nbgrader_config.py"]:
            denied = as_user(alice, "cat", str(target))
            assert denied.returncode != 0 and "Permission denied" in denied.stderr, target
        assert as_user(alice, "ls", str(h.home(bob))).returncode != 0
        assert as_user(alice, "ls", str(h.settings.hub_dir)).returncode != 0  # the hub's secrets
        for home in (h.home(alice), h.home(bob), h.home(h.instructor)):
            assert home.stat().st_mode & 0o777 == 0o700
        assert h.settings.exchange.stat().st_mode & 0o7777 == 0o1777
        # What they share: the exchange, where a student may write but not delete others' files.
        note = h.settings.exchange / "alice-was-here"
        assert as_user(alice, "touch", str(note)).returncode == 0
        assert as_user(bob, "rm", "-f", str(note)).returncode != 0
        # The instructor's account grades: it runs the course's nbgrader configuration.
        listed = h.nbgrader("db", "student", "list")
        assert listed.returncode == 0 and alice in listed.stdout, listed.stdout + listed.stderr


# -- what a student's server can read and import -----------------------------------------------

SCAN = r"""
import importlib, json, os, pkgutil, subprocess, sys
report = {"visible": sorted(os.listdir("/")), "checkout": os.path.exists(sys.argv[1])}
import course_tools, modernrobotics_lib
modules = [m.name for pkg in (course_tools, modernrobotics_lib)
           for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + ".")]
for name in modules:
    importlib.import_module(name)
report["modules"] = modules
report["refused"] = []
for name in ("course_tools.authoring", "course_tools.grading", "course_tools.hub",
             "course_tools.checks", "course_tools.authoring.exercises"):
    try:
        importlib.import_module(name)
    except ImportError:
        report["refused"].append(name)
grep = subprocess.run(
    ["grep", "-rlsaF", "-f", sys.argv[2], "--exclude-dir=proc", "--exclude-dir=sys",
     "--exclude-dir=dev", "/"], capture_output=True, text=True)
report["found"] = [p for p in grep.stdout.splitlines() if p != sys.argv[2]]
print(json.dumps(report))
"""


def answers(assignment_names, course_home) -> list[str]:
    """What a student must never read: the distinctive lines of every reference solution (those
    in neither the releases nor the library, which students read), every hidden test's call and
    the grading secret."""
    from course_tools.authoring.exercises import ASSIGNMENTS

    allowed = "\n".join(
        p.read_text(encoding="utf-8")
        for p in [
            *(ROOT / "exercises").rglob("*.ipynb"),
            *(ROOT / "modernrobotics_lib").rglob("*.py"),
        ]
    )
    found = []
    for a in ASSIGNMENTS:
        if a.name not in assignment_names:
            continue
        for e in a.exercises:
            body = e.solution_source().split("### BEGIN SOLUTION", 1)[-1]
            found += [
                line.strip()
                for line in body.splitlines()
                if len(line.strip()) >= 30 and line.strip() not in allowed
            ]
            found += [f'check("{e.name}", {e.name}, "{p}")' for p in e.points if p != "example"]
    found.append((course_home / hub.SECRET).read_text().strip())
    return sorted(set(found))


@pytest.mark.slow
@needs_root
def test_a_hub_student_can_read_or_import_no_answer_and_the_visible_check_works():
    """As a student, in the sandbox their server runs in: import every module of the course and
    the library there is, grep every file that can be read for every reference solution's
    distinctive lines, every hidden test and the grading secret; then run the visible check of
    a release on a right and a wrong answer."""
    names = ["1.7-exponential-coordinates", "1.9-twists-and-wrenches"]
    with ScratchHub(assignments="1.[79]-*") as h:
        h.setup()
        alice = h.students[0]
        home = h.home(alice)
        account = __import__("pwd").getpwnam(alice)
        patterns = home / "patterns.txt"
        lines = answers(names, h.home(h.instructor))
        assert len(lines) > 100  # the scan looks for something real
        patterns.write_text("\n".join(lines) + "\n")
        release = home / names[0]
        shutil.copytree(ROOT / "exercises" / names[0], release)
        for path in (patterns, release, *release.iterdir()):
            os.chown(path, account.pw_uid, account.pw_gid)

        def in_sandbox(*argv: str, cwd=home) -> subprocess.CompletedProcess:
            python = str(h.settings.student_bin() / "python")
            command = hub.student_server_command(h.settings, home, [python, *argv])
            command[command.index("--chdir") + 1] = str(cwd)
            env = hub.user_env(alice, home, h.settings.student_bin())
            return subprocess.run(
                command, env=env, user=account.pw_uid, group=account.pw_gid, extra_groups=[],
                capture_output=True, text=True, timeout=600,
            )  # fmt: skip

        scan = in_sandbox("-c", SCAN, str(ROOT), str(patterns))
        assert scan.returncode == 0, scan.stderr
        report = json.loads(scan.stdout)
        assert report["found"] == [], report["found"]
        assert not report["checkout"] and "home" not in report["visible"], report["visible"]
        assert "course_tools.student.checks" in report["modules"]
        assert not [m for m in report["modules"] if ".authoring" in m or ".grading" in m]
        assert len(report["refused"]) == 5, report["refused"]

        right = "from modernrobotics_lib import rotation_from_axis_angle as rodrigues\n"
        wrong = (
            "from modernrobotics_lib import rotation_from_axis_angle\n"
            "def rodrigues(w, t):\n    return rotation_from_axis_angle(w, t).T\n"
        )
        check = "from course_tools.student.checks import check\ncheck('rodrigues', rodrigues)\n"
        passed = in_sandbox("-c", right + check, cwd=release)
        assert passed.returncode == 0 and "all 1 example cases passed" in passed.stdout, passed
        failed = in_sandbox("-c", wrong + check, cwd=release)
        assert failed.returncode == 1 and "sign of the sin θ term" in failed.stderr, failed
