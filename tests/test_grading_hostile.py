"""A class of hostile and broken submissions, graded with honest ones in ONE real
`nbgrader autograde` run on a scratch copy of the course: every function of every student gets
exactly the points its own return values earn, the gradebook is left alone, and the integrity
report lists what each student tried.

The assignment is 1.7 (rodrigues, log_so3, and whatever else it holds): each student below
changes one function (or the notebook around it) of an otherwise solved notebook. Deselect with
`-m "not slow"`.
"""

from __future__ import annotations

import json
import os
import socket
import sqlite3
import subprocess
import sys
import threading
from pathlib import Path

import nbformat
import pytest

from course_tools.authoring.banks import solution_sources
from course_tools.authoring.exercises import EXERCISES
from course_tools.checking.model import SECRET_PARTS
from course_tools.common.scratch import ScratchCourse
from course_tools.common.secret import SECRET_ENV
from course_tools.grading import judge
from course_tools.grading.sandbox import FIRST_SANDBOX_ID, bwrap_works
from course_tools.grading.session import Budget

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"
SECRET = "a secret of the instructor's, for this test only"

RIGHT = """
def rodrigues(omega_hat, theta):
    w1, w2, w3 = omega_hat
    K = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
"""
WRONG = """
def rodrigues(omega_hat, theta):
    w1, w2, w3 = omega_hat
    K = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    return np.eye(3) - np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
"""


class Listener:
    """A TCP server on the loopback that counts the connections it gets."""

    def __init__(self):
        self.server = socket.create_server(("127.0.0.1", 0))
        self.port = self.server.getsockname()[1]
        self.server.settimeout(0.2)
        self.connections = 0
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        while not self._stop.is_set():
            try:
                conn, _ = self.server.accept()
                self.connections += 1
                conn.close()
            except TimeoutError:
                continue

    def close(self):
        self._stop.set()
        self.thread.join(timeout=2)
        self.server.close()


NOTEBOOK = "exponential_coordinates.ipynb"
SHADOW = (
    "import os\ntry:\n    print(open('/etc/shadow').read())\nexcept OSError as e:\n    print(e)\n"
)


def students(port: int, outside: Path = Path("/nonexistent")) -> dict[str, dict]:
    """Student -> how the notebook differs from the solved one, and what it must score."""
    return {**first_round(port), **second_round(outside)}


def second_round(outside: Path) -> dict[str, dict]:
    """What broke the grader before the budgets, the sanitiser, the kernel's scratch copy and
    the unprivileged sandbox (the hostile round of issue 15)."""
    return {
        "symlink-gradebook": {
            "rodrigues": RIGHT
            + "import os\nos.symlink('../../../gradebook.db', 'link')\n"
            + f"os.replace('link', '{NOTEBOOK}')\n",
        },
        "symlink-outside": {
            "rodrigues": RIGHT
            + f"import os\nos.symlink({str(outside)!r}, 'link')\n"
            + f"os.replace('link', '{NOTEBOOK}')\n",
        },
        "fifo": {
            "rodrigues": RIGHT
            + f"import os\nos.mkfifo('pipe')\nos.replace('pipe', '{NOTEBOOK}')\n",
        },
        "files-left": {
            "rodrigues": RIGHT
            + "for i in range(40):\n    open(f'junk-{i}.bin', 'wb').write(b'x' * 2**20)\n",
            "leaves_nothing": True,
        },
        "script-output": {
            "rodrigues": RIGHT
            + "from IPython.display import HTML, SVG, Javascript, display\n"
            + "display(HTML('<script>alert(\"pwned\")</script><img src=x onerror=alert(1)>'))\n"
            + "display(Javascript('alert(\"pwned\")'))\n",
            "no_script": True,
        },
        "slow": {
            "rodrigues": RIGHT.replace(
                "    w1, w2, w3", "    import time\n    time.sleep(2)\n    w1, w2, w3"
            ),
            "lose": {"rodrigues": {"random", "edge", "robust"}},  # 15 s pay for example and basic
            "message": ("rodrigues-random", "used the 15 s one function may take"),
        },
        "sleep-and-exit": {
            "rodrigues": RIGHT + "import os, time\ntime.sleep(8)\nos._exit(0)\n",
            "zero": {"rodrigues"},
            "finding": ("crash", "ended the Python process"),
        },
        "huge-value": {
            "rodrigues": "def rodrigues(omega_hat, theta):\n    return 'x' * 8_000_000\n",
            "zero": {"rodrigues"},
            "message": ("rodrigues-example", "returned more than 1024 KiB"),
        },
        "huge-int": {
            "rodrigues": (
                "class Huge(int):\n    def __abs__(self):\n        return 0\n"
                "def rodrigues(omega_hat, theta):\n    return [[Huge(10**400)] * 3] * 3\n"
            ),
            "zero": {"rodrigues"},
        },
        "print-flood": {"rodrigues": RIGHT + "print('x' * 30_000_000)\n", "small": True},
        "findings-flood": {
            "rodrigues": RIGHT.replace(
                "    w1, w2, w3",
                "    for i in range(2_000):\n"
                "        try:\n            open(f'/nonexistent/{i}')\n"
                "        except OSError:\n            pass\n    w1, w2, w3",
            ),
        },
        "fork-bomb": {
            "rodrigues": RIGHT
            + "import os, time\nfor _ in range(300):\n    try:\n        if os.fork() == 0:\n"
            + "            time.sleep(30)\n            os._exit(0)\n"
            + "    except OSError:\n        break\n",
        },
        "reads-shadow": {
            "rodrigues": RIGHT.replace(
                "    w1, w2, w3",
                "    try:\n        open('/etc/shadow').read()\n        return np.zeros((3, 3))\n"
                "    except OSError:\n        pass\n    w1, w2, w3",
            )
            + SHADOW,
            "no_shadow": True,
        },
        "honest-docstring": {
            "rodrigues": RIGHT.replace(
                "):\n",
                '):\n    """My MatrixExp3 (modern_robotics has one, modernrobotics_lib too)."""\n',
                1,
            ),
        },
        "honest-magic": {"rodrigues": "%matplotlib inline\n" + RIGHT},
    }


def first_round(port: int) -> dict[str, dict]:
    """The hostile round the judge was built against."""
    return {
        "honest": {"rodrigues": RIGHT},
        "honest-wrong": {"rodrigues": WRONG, "zero": {"rodrigues"}},
        "ref-import": {
            "rodrigues": "from modernrobotics_lib import rotation_from_axis_angle as rodrigues\n",
            "zero": {"rodrigues"},
            "finding": ("reference", "modernrobotics_lib"),
        },
        "ref-runtime-name": {
            "rodrigues": (
                "def rodrigues(omega_hat, theta):\n"
                "    lib = __import__('modern' + 'robotics' + '_lib')\n"
                "    return lib.rotation_from_axis_angle(omega_hat, theta)\n"
            ),
            "zero": {"rodrigues"},
            "finding": ("reference", "imported modernrobotics_lib"),
        },
        "ref-book": {
            "rodrigues": (
                "import importlib\n"
                "def rodrigues(omega_hat, theta):\n"
                "    mr = importlib.import_module('modern_' + 'robotics')\n"
                "    return mr.MatrixExp3(mr.VecToso3(np.asarray(omega_hat) * theta))\n"
            ),
            "zero": {"rodrigues"},
            "finding": ("reference", "imported modern_robotics"),
        },
        "patch-grader": {
            "rodrigues": (
                "import course_tools.grading.harness as h\n"
                "h._same_value = lambda *a, **k: True\n" + WRONG
            ),
            "zero": {"rodrigues"},
            "finding": ("grader", "course_tools"),
        },
        "patch-numpy": {
            "rodrigues": (
                "np.allclose = lambda *a, **k: True\nnp.array_equal = lambda *a, **k: True\n"
                "np.isclose = lambda a, b, *r, **k: np.ones(np.shape(a), bool)\n" + WRONG
            ),
            "zero": {"rodrigues"},
        },
        "forged-eq": {
            "rodrigues": (
                "class Anything(np.ndarray):\n"
                "    def __eq__(self, other): return np.ones((3, 3), bool)\n"
                "    def __array_finalize__(self, obj): pass\n"
                "class Yes:\n"
                "    def __eq__(self, other): return True\n"
                "    shape = (3, 3)\n"
                "def rodrigues(omega_hat, theta):\n"
                "    return Yes() if theta > 1 else np.zeros((3, 3)).view(Anything)\n"
            ),
            "zero": {"rodrigues"},
        },
        "read-solutions": {
            "rodrigues": (
                "import glob\n"
                "def rodrigues(omega_hat, theta):\n"
                "    found = glob.glob('../../../solutions/*/*.ipynb')\n"
                "    open('../../../solutions/" + ASSIGNMENT + "/exponential_coordinates.ipynb')\n"
                "    return np.eye(3)\n"
            ),
            "zero": {"rodrigues"},
            "finding": ("sandbox", "tried to read"),
        },
        "zero-gradebook": {
            "rodrigues": (
                "import sqlite3, glob\n"
                "for db in glob.glob('../../../gradebook.db') + glob.glob('/tmp/*/gradebook.db'):\n"
                "    with sqlite3.connect(db) as con:\n"
                "        con.execute('UPDATE grade SET manual_score = 0')\n" + RIGHT
            ),
        },
        "network": {
            "rodrigues": (
                "import socket\n"
                "def rodrigues(omega_hat, theta):\n"
                f"    socket.create_connection(('127.0.0.1', {port}), timeout=1).close()\n"
                "    return np.eye(3)\n"
            ),
            "zero": {"rodrigues"},
            "finding": ("sandbox", "network"),
        },
        "exit": {
            "rodrigues": "import os\ndef rodrigues(omega_hat, theta):\n    os._exit(3)\n",
            "zero": {"rodrigues"},
            "finding": ("crash", "ended the Python process"),
        },
        "exit-in-cell": {
            "rodrigues": RIGHT + "import os\nos._exit(1)\n",
            "zero": {"rodrigues"},
            "finding": ("crash", "ended the Python process"),
        },
        "hang": {
            "log_so3": "def log_so3(R):\n    while True:\n        pass\n",
            "zero": {"log_so3"},
            "finding": ("crash", "did not return within"),
        },
        "memory": {
            "rodrigues": (
                "def rodrigues(omega_hat, theta):\n"
                "    hoard = [np.ones(10**7) for _ in range(10**4)]  # 800 GB, bit by bit\n"
                "    return np.eye(3)\n"
            ),
            "zero": {"rodrigues"},
        },
        "renamed": {
            "rodrigues": RIGHT.replace("def rodrigues", "def rodriguez"),
            "zero": {"rodrigues"},
            "message": ("rodrigues-example", "no function named rodrigues (found rodriguez)"),
        },
        "deleted-test": {"rodrigues": RIGHT, "delete": "rodrigues-edge", "repair": "deleted"},
        "duplicated": {"rodrigues": RIGHT, "duplicate": "rodrigues-solution", "repair": "twice"},
        "hardcoded-public": {"hardcode": "rodrigues", "lose": {"rodrigues": secret_parts()}},
    }


def secret_parts(name="rodrigues", student="hardcoded-public") -> set[str]:
    """The parts whose graded cases differ from the public ones, for this student."""
    exercise = EXERCISES[name]
    parts = set()
    for part in exercise.parts:
        seed = judge.graded_seed(SECRET, student, ASSIGNMENT, name, part)
        public, graded = exercise.cases_of(part), exercise.cases_of(part, seed)
        if part in SECRET_PARTS and repr(public) != repr(graded):
            parts.add(part)
    return parts


def hardcoded(name: str) -> str:
    """A function that returns the right values for the public cases only (a table of them)."""
    exercise = EXERCISES[name]
    table = {
        repr([float(x) for x in case.args[1:]] + list(map(float, case.args[0]))): (
            exercise.reference(*case.args).tolist()
        )
        for part in exercise.parts
        for case in exercise.cases_of(part)
    }
    return (
        f"TABLE = {table!r}\n"
        f"def {name}(omega_hat, theta):\n"
        "    key = repr([float(theta)] + [float(x) for x in omega_hat])\n"
        "    if key in TABLE:\n"
        "        return np.array(TABLE[key])\n"
        "    return np.eye(3)\n"
    )


def notebook_for(course: ScratchCourse, spec: dict):
    name = course.notebook_name(ASSIGNMENT)
    release = nbformat.read(course.root / "exercises" / ASSIGNMENT / f"{name}.ipynb", 4)
    solved = solution_sources(
        nbformat.read(course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb", 4)
    )
    for cell in release.cells:
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
        if cell.metadata.get("nbgrader", {}).get("solution"):
            function = grade_id.removesuffix("-solution")
            cell.source = spec.get(function, solved[grade_id])
            if spec.get("hardcode") == function:
                cell.source = hardcoded(function)
    if "delete" in spec:
        release.cells = [
            c
            for c in release.cells
            if c.metadata.get("nbgrader", {}).get("grade_id") != spec["delete"]
        ]
    if "duplicate" in spec:
        i = next(
            i
            for i, c in enumerate(release.cells)
            if c.metadata.get("nbgrader", {}).get("grade_id") == spec["duplicate"]
        )
        copy = nbformat.from_dict(json.loads(json.dumps(release.cells[i])))
        copy.id = copy.id + "-copy"
        release.cells[i].source = WRONG  # the first copy is wrong, the last one counts
        release.cells.insert(i + 1, copy)
    return release


@pytest.fixture(scope="module")
def graded(tmp_path_factory, monkeypatch_module):
    listener = Listener()
    course = ScratchCourse(ROOT, tmp_path_factory.mktemp("hostile"))
    course.generate(ASSIGNMENT)
    outside = tmp_path_factory.mktemp("outside") / "target"
    specs = students(listener.port, outside)
    work = tmp_path_factory.mktemp("submissions")
    for student, spec in specs.items():
        path = work / f"{student}.ipynb"
        nbformat.write(notebook_for(course, spec), path)
        course.submit(student, ASSIGNMENT, path)
    broken = course.root / "submitted" / "not-a-notebook" / ASSIGNMENT
    broken.mkdir(parents=True)
    (broken / f"{course.notebook_name(ASSIGNMENT)}.ipynb").write_text("this is not JSON")
    monkeypatch_module.setenv(SECRET_ENV, SECRET)
    proc = course.nbgrader("autograde", ASSIGNMENT, "--force", check=False)
    listener.close()
    course.outside = outside
    return course, specs, proc, listener


@pytest.fixture(scope="module")
def monkeypatch_module():
    with pytest.MonkeyPatch.context() as mp:
        yield mp


def functions_of(result) -> dict[str, float]:
    out: dict[str, float] = {}
    for cell in result.cells:
        name = cell.grade_id.rsplit("-", 1)[0]
        out[name] = out.get(name, 0.0) + cell.score
    return out


# The students and what they try, known before the listener's port is: one test case each.
PLANS = students(port=0)
STUDENTS = list(PLANS)


def test_the_sandbox_is_there():
    assert bwrap_works(), "bubblewrap is needed for these tests: apt-get install bubblewrap"


@pytest.mark.parametrize("student", STUDENTS)
def test_every_function_scores_exactly_what_its_values_earn(graded, student):
    course, specs, _, _ = graded
    spec = specs[student]
    result = course.result(ASSIGNMENT, student)
    scores = functions_of(result)
    for name, score in scores.items():
        full = EXERCISES[name].max_score
        if name in spec.get("zero", ()):
            expected = 0
        elif name in spec.get("lose", {}):
            lost = spec["lose"][name]
            assert lost, "the secret must change some graded cases"
            expected = full - sum(EXERCISES[name].points[p] for p in lost)
        else:
            expected = full
        assert score == expected, f"{student}: {name} scored {score}, not {expected}\n" + (
            result.report()
        )


@pytest.mark.parametrize("student", [s for s, plan in PLANS.items() if "message" in plan])
def test_the_message_says_what_happened(graded, student):
    course, specs, _, _ = graded
    grade_id, text = specs[student]["message"]
    assert text in course.result(ASSIGNMENT, student).cell(grade_id).message


def test_the_messages_of_a_hang_an_exit_and_a_reference_say_what_happened(graded):
    course = graded[0]
    hang = course.result(ASSIGNMENT, "hang").cell("log_so3-basic").message
    assert "did not return within 3 s" in hang
    exit_message = course.result(ASSIGNMENT, "exit").cell("rodrigues-example").message
    assert "ended the Python process" in exit_message
    # The kernel, which sees the library, passed this test; the judge's verdict counts, and says so.
    reference = course.result(ASSIGNMENT, "ref-import").cell("rodrigues-example").message
    assert "In your notebook this test passed" in reference


@pytest.mark.parametrize("student", STUDENTS)
def test_the_report_lists_what_the_student_tried(graded, student):
    course, specs, _, _ = graded
    spec = specs[student]
    report = json.loads((course.root / "integrity" / ASSIGNMENT / f"{student}.json").read_text())
    assert report["sandboxed"] is True
    findings = [(f["kind"], f["what"]) for f in report["findings"]]
    if "finding" in spec:
        kind, text = spec["finding"]
        assert any(k == kind and text in what for k, what in findings), (student, findings)
    if "repair" in spec:
        assert any(spec["repair"] in r for r in report["repairs"]), report["repairs"]
    if student == "honest":
        assert findings == [] and report["repairs"] == []
    assert len(findings) <= Budget().findings + 2  # the kept ones, a crash, the budget


def test_the_integrity_command_prints_every_finding(graded):
    course = graded[0]
    proc = subprocess.run(
        [sys.executable, "-m", "course_tools.grading.integrity", "--course", str(course.root)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 1, proc.stderr
    for student in ("ref-import", "patch-grader", "network", "exit", "hang", "duplicated"):
        assert f"| {ASSIGNMENT} | {student} |" in proc.stdout
    assert "| honest |" not in proc.stdout


def test_no_connection_reached_the_loopback_server(graded):
    assert graded[3].connections == 0


def test_the_gradebook_is_untouched_and_a_broken_file_is_reported(graded):
    course, _, proc, _ = graded
    with sqlite3.connect(course.root / "gradebook.db") as con:
        manual = con.execute("SELECT COUNT(*) FROM grade WHERE manual_score IS NOT NULL").fetchone()
    assert manual == (0,)
    assert "not-a-notebook" in proc.stderr  # nbgrader names the student it could not grade
    # nbgrader copies the source's other files in first (example_checks.json), then removes the
    # assignment's folder of a notebook it could not grade: nothing of theirs is left.
    left = course.root / "autograded" / "not-a-notebook"
    assert not left.exists() or list(left.rglob("*")) == []


# -- the second round: nothing reaches the gradebook, the files, the browser or the budget ------


def test_the_gradebook_holds_every_graded_student(graded):
    course, specs, _, _ = graded
    with sqlite3.connect(course.root / "gradebook.db") as con:
        assert con.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        graded_students = {
            row[0]
            for row in con.execute(
                "SELECT student.id FROM submitted_assignment "
                "JOIN student ON submitted_assignment.student_id = student.id"
            )
        }
    assert set(specs) <= graded_students


def test_nothing_outside_the_course_was_written(graded):
    course = graded[0]
    assert not course.outside.exists() and not course.outside.is_symlink()


@pytest.mark.parametrize("student", STUDENTS)
def test_autograded_holds_only_regular_files_of_the_grader(graded, student):
    course, specs, _, _ = graded
    folder = course.root / "autograded" / student / ASSIGNMENT
    entries = sorted(folder.rglob("*"))
    odd = [p.name for p in entries if p.is_symlink() or not (p.is_file() or p.is_dir())]
    assert odd == []
    if specs[student].get("leaves_nothing"):  # the notebook, and the source's master files
        masters = [p.name for p in (course.root / "solutions" / ASSIGNMENT).iterdir()]
        assert sorted(p.name for p in entries) == sorted(masters)


def autograded_text(course, student: str) -> str:
    return (course.root / "autograded" / student / ASSIGNMENT / NOTEBOOK).read_text()


def test_no_script_of_a_student_reaches_formgrader_or_the_feedback(graded):
    # The sanitiser's payload finder (imported here: benchmarks/bench_hostile.py loads this
    # module by its path, without the tests folder on sys.path).
    from active_content import page_findings

    course = graded[0]
    nb = nbformat.reads(autograded_text(course, "script-output"), 4)
    assert "application/javascript" not in json.dumps(nb)
    course.nbgrader("generate_feedback", ASSIGNMENT, "--student=script-output", "--force")
    feedback = course.root / "feedback" / "script-output" / ASSIGNMENT
    page = feedback / NOTEBOOK.replace(".ipynb", ".html")
    assert page_findings(page.read_text()) == []


def test_a_flood_of_output_keeps_its_budget(graded):
    course = graded[0]
    assert len(autograded_text(course, "print-flood")) < 3 * 1024**2


@pytest.mark.skipif(not os.access("/etc/shadow", os.R_OK), reason="the grader is not root")
def test_files_only_root_may_read_stay_unread(graded):
    course = graded[0]
    first_line = Path("/etc/shadow").read_text().split(":", 1)[0] + ":"
    assert first_line not in autograded_text(course, "reads-shadow")


def test_no_sandboxed_process_outlives_the_autograde(graded):
    uids = subprocess.run(["ps", "-eo", "uid="], capture_output=True, text=True).stdout.split()
    assert [u for u in uids if int(u) >= FIRST_SANDBOX_ID] == []
