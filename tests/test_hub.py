"""The class on JupyterHub (``make hub``): the class list, the authentication rule, and the
isolation of the accounts ``course_tools.hub setup`` makes.

The isolation and collect tests need root (they create system users, as ``make hub`` does);
they run the real setup on a scratch class (tests/hub_class.py) and try, as a student, what a
student must not be able to do: read another student's files, the instructor's course directory
or the gradebook, or hand in work under another student's name.
"""

from __future__ import annotations

import json
import os
import pwd
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from hub_class import ROOT, ScratchHub, grades, points, solve

from course_tools.hub import classroom as hub
from course_tools.hub import exchange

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


def answers(course_home) -> list[str]:
    """What a student must never read: the distinctive lines of every reference solution of the
    course (those in neither the releases nor the library, which students read), every hidden
    test's call and the grading secret."""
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


def test_a_link_or_a_stranger_in_a_submission_is_refused(tmp_path):
    """The owner check itself, on folders of this process's own account: a link inside (which
    the instructor's copy would follow) and a claimed student without an account are refused."""
    me = pwd.getpwuid(os.getuid()).pw_name
    entry = tmp_path / f"{me}+a+2026-01-01 00:00:00.000000 UTC+xyz"
    (entry / "sub").mkdir(parents=True)
    (entry / "sub" / "work.ipynb").write_text("{}")
    assert exchange.forgery(str(entry), me) is None
    assert exchange.forgery(str(entry), "no-such-account-x") == (
        me,
        "no account is named no-such-account-x",
    )
    (entry / "answer.ipynb").symlink_to("/etc/passwd")
    assert exchange.forgery(str(entry), me) == (me, "it holds answer.ipynb, a link or special file")


ASSIGNMENT, NOTEBOOK, SOLVED = "1.4-workspace", "workspace.ipynb", "planar_2r_reachable"


def submit(h: ScratchHub, student: str, *options: str) -> Path:
    """``nbgrader submit`` as ``student``; the inbound entry it made."""
    inbound = h.settings.exchange / hub.COURSE_ID / "inbound"
    before = set(inbound.iterdir())
    done = h.nbgrader("submit", ASSIGNMENT, *options, user=student)
    assert done.returncode == 0, done.stdout + done.stderr
    (entry,) = set(inbound.iterdir()) - before
    return entry


def aside(entry: Path, owner: str) -> str:
    """Where collect sets the refused inbound ``entry`` of ``owner`` aside, in the course."""
    claimed, assignment, stamp, _ = entry.name.rsplit("+", 3)
    return f"{exchange.REFUSED}/{claimed}+{owner}+{assignment}+{stamp}"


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
        account = pwd.getpwnam(alice)
        patterns = home / "patterns.txt"
        lines = answers(h.home(h.instructor))
        assert len(lines) > 300  # the scan looks for something real (383 today)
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


def test_a_submission_filed_under_another_students_name_is_refused_at_collect():
    """bob submits his work; then alice submits her blank copy as bob's, twice, and makes the
    second entry one the instructor cannot move. Collect refuses both (the first moved into
    refused/, the second copied there, its original left in the exchange), says so in a line
    each, collects bob's own, and autograde gives bob his own points; the next collect refuses
    the second again."""
    with ScratchHub(ASSIGNMENT) as h:
        h.setup()
        alice, bob = h.students
        assert h.nbgrader("release_assignment", ASSIGNMENT).returncode == 0
        for student in (alice, bob):
            fetched = h.nbgrader("fetch_assignment", ASSIGNMENT, user=student)
            assert fetched.returncode == 0, fetched.stderr
        solve(h.home(bob) / ASSIGNMENT / NOTEBOOK, SOLVED)
        own = submit(h, bob)
        moved = submit(h, alice, f"--student={bob}")
        stuck = submit(h, alice, f"--student={bob}")
        assert moved.stat().st_uid == pwd.getpwnam(alice).pw_uid  # filed as bob's, alice's own
        assert as_user(alice, "chmod", "555", str(stuck)).returncode == 0

        collected = h.nbgrader("collect", ASSIGNMENT)
        log = collected.stdout + collected.stderr
        assert collected.returncode == 0, log
        refusals = [line for line in log.splitlines() if "Refused a submission" in line]
        assert len(refusals) == 2, log
        assert all(f"filed as {bob}'s, owned by {alice}: not collected" in r for r in refusals), log
        assert f"moved aside to {aside(moved, alice)}" in log
        assert f"copied to {aside(stuck, alice)}; the original stays in the exchange" in log
        assert not moved.exists() and stuck.exists()
        forged_work = (h.home(alice) / ASSIGNMENT / NOTEBOOK).read_bytes()
        for entry in (moved, stuck):
            assert (h.course / aside(entry, alice) / NOTEBOOK).read_bytes() == forged_work
        submitted = h.course / "submitted" / bob / ASSIGNMENT
        assert (submitted / "timestamp.txt").read_text() == (own / "timestamp.txt").read_text()
        assert not (h.course / "submitted" / alice).exists()

        graded = h.nbgrader("autograde", ASSIGNMENT)
        assert graded.returncode == 0, graded.stdout + graded.stderr
        assert h.nbgrader("export").returncode == 0
        scores = grades((h.course / "grades.csv").read_text())
        assert scores[(ASSIGNMENT, bob)] == points(
            ROOT / "solutions" / ASSIGNMENT / NOTEBOOK, SOLVED
        )

        again = h.nbgrader("collect", "--update", ASSIGNMENT)
        log = again.stdout + again.stderr
        assert again.returncode == 0, log
        assert f"left in the exchange; set aside before as {aside(stuck, alice)}" in log
        assert (submitted / "timestamp.txt").read_text() == (own / "timestamp.txt").read_text()


@needs_root
@pytest.mark.slow
def test_each_student_fetches_their_own_scene_and_their_own_work_scores_full():
    """With the instructor's secret (made by setup), release writes each student their own copy
    and each student's fetch takes theirs: alice and bob read different scenes, their visible
    checks compare against their own worked examples, and each one's right work scores full."""
    scene, notebook = "1.5-rotation-matrices", "rotation_matrices.ipynb"
    tasks = ("camera_orientation", "gripper_orientation", "gripper_in_camera")
    with ScratchHub(scene) as h:
        h.setup()
        released = h.nbgrader("release_assignment", scene)
        assert released.returncode == 0, released.stderr
        assert f"Released {len(h.students)} students' own copies" in released.stderr
        own = h.settings.exchange / hub.COURSE_ID / "personal" / scene
        texts = {}
        for student in h.students:
            fetched = h.nbgrader("fetch_assignment", scene, user=student)
            assert fetched.returncode == 0, fetched.stderr
            folder = h.home(student) / scene
            for name in (notebook, "example_checks.json"):
                assert (folder / name).read_bytes() == (own / student / name).read_bytes()
            cells = json.loads((folder / notebook).read_text())["cells"]
            texts[student] = next(
                "".join(c["source"]) for c in cells if c["id"] == "camera_orientation-instructions"
            )
            for task in tasks:
                solve(folder / notebook, task)
            done = h.nbgrader("submit", scene, user=student)
            assert done.returncode == 0, done.stdout + done.stderr
        assert len(set(texts.values())) == len(h.students)
        assert h.nbgrader("collect", scene).returncode == 0
        graded = h.nbgrader("autograde", scene)
        assert graded.returncode == 0, graded.stdout + graded.stderr
        assert h.nbgrader("export").returncode == 0
        scores = grades((h.course / "grades.csv").read_text())
        full = sum(points(ROOT / "solutions" / scene / notebook, f"{t}-") for t in tasks)
        assert {scores[(scene, s)] for s in h.students} == {full}


# -- one odd entry of a student's costs no one else (issue 25, item 4) -------------------------


@needs_root
def test_collect_skips_an_entry_without_a_time_and_keeps_only_the_notebooks():
    """alice puts a numpy.py beside her notebook and submits, then makes an inbound entry of her
    own whose time is no time; bob submits. ``collect --update`` (nbgrader's fails at that entry,
    for everyone) collects both students' submissions, names the odd entry in a warning and
    leaves it in the exchange, and keeps alice's numpy.py out of submitted/, named too."""
    with ScratchHub(ASSIGNMENT) as h:
        h.setup()
        alice, bob = h.students
        assert h.nbgrader("release_assignment", ASSIGNMENT).returncode == 0
        for student in (alice, bob):
            fetched = h.nbgrader("fetch_assignment", ASSIGNMENT, user=student)
            assert fetched.returncode == 0, fetched.stderr
        module = h.home(alice) / ASSIGNMENT / "numpy.py"
        assert as_user(alice, "sh", "-c", f"echo 'print(1)' > {module}").returncode == 0
        entries = {alice: submit(h, alice), bob: submit(h, bob)}
        odd = h.settings.exchange / hub.COURSE_ID / "inbound" / f"{alice}+{ASSIGNMENT}+not-a-time"
        assert as_user(alice, "mkdir", str(odd)).returncode == 0

        collected = h.nbgrader("collect", "--update", ASSIGNMENT)
        log = collected.stdout + collected.stderr
        assert collected.returncode == 0, log
        assert (
            f"Skipped the inbound entry '{odd.name}' (its name's time 'not-a-time' is no time)"
            in log
        )
        assert odd.is_dir()
        for student, entry in entries.items():
            submitted = h.course / "submitted" / student / ASSIGNMENT
            assert (submitted / "timestamp.txt").read_text() == (
                entry / "timestamp.txt"
            ).read_text()
            assert (submitted / NOTEBOOK).is_file()
        assert not (h.course / "submitted" / alice / ASSIGNMENT / "numpy.py").exists()
        assert f"{alice}'s submission of {ASSIGNMENT}: left out of submitted/" in log
        assert (entries[alice] / "numpy.py").is_file()  # hers, in the exchange


@needs_root
def test_a_student_cannot_make_the_exchanges_course_folder_before_the_first_release():
    """Setup makes the course's folder of the exchange the instructor's, with nbgrader's modes:
    a student who tries to make it (and would own it: every release would fail with "You don't
    own the directory", and only root could remove it) cannot, and the release works."""
    with ScratchHub(ASSIGNMENT) as h:
        h.setup()
        alice = h.students[0]
        course = h.settings.exchange / hub.COURSE_ID
        made = as_user(alice, "mkdir", "-p", str(course / "outbound" / ASSIGNMENT))
        assert made.returncode != 0, "a student made the course's folder of the exchange"
        released = h.nbgrader("release_assignment", ASSIGNMENT)
        assert released.returncode == 0, released.stderr
        teacher = pwd.getpwnam(h.instructor).pw_uid
        for path, mode in ((course, 0o755), (course / "outbound", 0o755),
                           (course / "inbound", 0o2733)):  # fmt: skip
            info = path.lstat()
            assert (info.st_uid, stat.S_IMODE(info.st_mode)) == (teacher, mode), path
        fetched = h.nbgrader("fetch_assignment", ASSIGNMENT, user=alice)
        assert fetched.returncode == 0, fetched.stderr


@needs_root
def test_a_course_folder_someone_else_made_is_set_aside(tmp_path):
    """A course folder of the exchange made by another account before setup ran is renamed aside
    (never deleted), and the instructor's own made in its place."""
    me = pwd.getpwuid(os.getuid()).pw_name
    theirs = tmp_path / hub.COURSE_ID
    (theirs / "inbound").mkdir(parents=True)
    (theirs / "inbound" / "planted").write_text("")
    for path in (theirs, theirs / "inbound", theirs / "inbound" / "planted"):
        os.chown(path, 54321, 54321)
    said = hub.exchange_course(tmp_path, me)
    assert len(said) == 1 and "was not" in said[0] and "uid 54321" in said[0], said
    (aside,) = [p for p in tmp_path.iterdir() if p.name != hub.COURSE_ID]
    assert (aside / "inbound" / "planted").exists()
    assert sorted(os.listdir(theirs)) == ["inbound", "outbound"]
    assert os.listdir(theirs / "inbound") == []
    assert hub.exchange_course(tmp_path, me) == []  # again: nothing to set aside
