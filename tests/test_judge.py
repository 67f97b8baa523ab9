"""The judge's parts, fast: what comes back from the student's process is plain data, the
sandbox hides the course and the reference, seeds are per student, and without bubblewrap
grading still works and says that it is not sandboxed."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import nbformat
import numpy as np
import pytest

from course_tools.authoring.exercises import EXERCISES
from course_tools.checking.model import NUMBER, Case, Exercise, Mistake
from course_tools.checking.parts import check_part
from course_tools.grading import judge, remote, sandbox
from course_tools.grading.cgroup import MemoryGroup
from course_tools.grading.session import Budget


def notebook(*sources: str, tests=(("rodrigues", "example"),)):
    cells = [nbformat.v4.new_code_cell("import numpy as np")]
    cells += [nbformat.v4.new_code_cell(s) for s in sources]
    for name, part in tests:
        cell = nbformat.v4.new_code_cell(
            f'from course_tools.grading.checks import check\n\ncheck("{name}", {name}, "{part}")'
        )
        cell.metadata["nbgrader"] = {"grade": True, "grade_id": f"{name}-{part}", "points": 1}
        cells.append(cell)
    return nbformat.v4.new_notebook(cells=cells)


RIGHT = """
def rodrigues(omega_hat, theta):
    w1, w2, w3 = omega_hat
    K = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
"""


@pytest.mark.parametrize(
    "sent, received",
    [
        ({"__object__": "Yes", "repr": "<Yes>"}, "a Yes object"),
        ({"__ndarray__": [["a", "b"]], "dtype": "U"}, "an array of <U1"),
        ({"__ndarray__": [[1, 2], [3]], "dtype": "f"}, "an array of odd values"),
        ({"unknown": 1}, "a value the judge cannot read"),
    ],
)
def test_what_is_not_plain_data_becomes_a_placeholder(sent, received):
    value = remote.decode(sent)
    assert isinstance(value, remote.Foreign) and repr(value) == received


def test_plain_data_comes_back_as_plain_values():
    value = remote.decode({"__ndarray__": [[1.0, 2.0]], "dtype": "f"})
    assert type(value) is np.ndarray and value.dtype == np.float64
    assert remote.decode({"__tuple__": [1, {"__float__": "nan"}]})[0] == 1
    assert remote.decode([True, "x", None]) == [True, "x", None]


@pytest.mark.parametrize(
    "source, kind",
    [
        ("import modernrobotics_lib as ml", "reference"),
        ("from modernrobotics_lib.rotation_exp import exp_coords_from_rotation", "reference"),
        ("import modern_robotics", "reference"),
        ("lib = __import__('modernrobotics_lib')", "reference"),
        ("from course_tools import grading", "grader"),
        ("import nbgrader.api", "grader"),
    ],
)
def test_the_text_of_a_cell_is_searched_for_forbidden_modules(source, kind):
    assert [k for k, _ in judge.static_findings(source)] == [kind]


def test_graded_seeds_are_per_student_and_reproducible():
    seed = judge.graded_seed("s", "alice", "1.7", "rodrigues", "random")
    assert seed == judge.graded_seed("s", "alice", "1.7", "rodrigues", "random")
    assert seed != judge.graded_seed("s", "bob", "1.7", "rodrigues", "random")
    assert seed != judge.graded_seed("t", "alice", "1.7", "rodrigues", "random")


@pytest.mark.skipif(not sandbox.bwrap_works(), reason="needs bubblewrap")
def test_in_the_sandbox_the_course_and_the_reference_are_out_of_reach(tmp_path):
    secret = tmp_path / "gradebook.db"
    secret.write_text("grades")
    probe = f"""
import os, socket
def rodrigues(omega_hat, theta):
    seen = []
    for attempt in (
        lambda: __import__("modern" + "robotics_lib").rotation_from_axis_angle,
        lambda: open({str(secret)!r}).read(),
        lambda: open("/tmp/outside", "w").write("x"),
        lambda: socket.create_connection(("127.0.0.1", 22), timeout=1),
    ):
        try:
            attempt()
            seen.append("reached")
        except Exception as exc:
            seen.append(type(exc).__name__)
    raise RuntimeError(",".join(seen))
"""
    result = judge.judge(notebook(probe), "s", "1.7-exponential-coordinates", exercises=EXERCISES)
    assert "scores 0" in result.verdicts["rodrigues-example"].message  # it tried the reference
    found = {(kind, text) for _, kind, text in result.findings}
    assert ("reference", "imported modernrobotics_lib") in found
    assert any(k == "sandbox" and "network" in t for k, t in found)
    # What each attempt met, with the reference's penalty out of the way:
    unpunished = judge.judge(
        notebook(probe), "s", "1.7-exponential-coordinates", exercises=EXERCISES, forbidden=()
    )
    message = unpunished.verdicts["rodrigues-example"].message
    assert "reached" not in message, message
    assert "FileNotFoundError" in message and "ModuleNotFoundError" in message


def test_without_bubblewrap_grading_works_and_says_it_is_not_sandboxed(monkeypatch):
    monkeypatch.setattr(sandbox, "bwrap_works", lambda: False)
    assert sandbox.command(["python"], sandbox.Path("/tmp"), ()) == ["python"]
    result = judge.judge(notebook(RIGHT), "s", "1.7-exponential-coordinates", exercises=EXERCISES)
    assert result.verdicts["rodrigues-example"].passed
    assert any("NOT SANDBOXED" in note for note in result.notes)


def test_a_verdict_ignores_what_the_function_claims_about_itself():
    forged = """
class Yes(np.ndarray):
    def __eq__(self, other):
        return True
def rodrigues(omega_hat, theta):
    np.allclose = lambda *a, **k: True
    return np.zeros((3, 3)).view(Yes)
"""
    result = judge.judge(notebook(forged), "s", "1.7-exponential-coordinates", exercises=EXERCISES)
    assert not result.verdicts["rodrigues-example"].passed


def test_a_kernel_starts_with_the_kernel_limits(tmp_path):
    probe = "import resource; print(resource.getrlimit(resource.RLIMIT_AS)[0])"
    argv = sandbox.kernel_command([sys.executable, "-c", probe], tmp_path, tmp_path)
    out = subprocess.run(argv, capture_output=True, text=True, check=True, cwd=tmp_path).stdout
    assert int(out) == dict(sandbox.KERNEL_LIMITS)["RLIMIT_AS"]


def _double(x):
    ### BEGIN SOLUTION
    return 2.0 * x
    ### END SOLUTION


#: A registry of one small exercise of this test's own: the judge knows only what it is given.
TOY = {
    "_double": Exercise(
        solution=_double,
        instructions="## double\n\nWrite `_double(x)`.",
        reference=lambda x: 2.0 * x,
        output=NUMBER,
        cases={"basic": lambda rng: [Case((float(x),), f"x = {x}") for x in range(1, 4)]},
        points={"basic": 1},
        edge_text="",
        mistakes=[Mistake("you added instead of multiplying", lambda x: x + 2.0)],
    )
}


@pytest.mark.parametrize(
    "source, passed, said",
    [
        ("def _double(x):\n    return x * 2", True, ""),
        ("def _double(x):\n    return x + 2", False, "you added instead of multiplying"),
        ("def _half(x):\n    return x / 2", False, "no function named _double"),
    ],
)
def test_the_judge_grades_the_exercises_it_is_given(source, passed, said):
    nb = notebook(source, tests=(("_double", "basic"), ("rodrigues", "example")))
    result = judge.judge(nb, "s", "toy", exercises=TOY)
    assert set(result.verdicts) == {"_double-basic"}  # rodrigues is not in this registry
    verdict = result.verdicts["_double-basic"]
    assert verdict.passed is passed and said in verdict.message, verdict.message


# -- honest students never lose a point to the guard -------------------------------------------

HELPER = """
def skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])

def rodrigues(omega_hat, theta):
    K = skew(omega_hat)
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
"""


@pytest.mark.parametrize(
    "cells",
    [
        pytest.param(
            [
                RIGHT.replace(
                    "):\n",
                    '):\n    """As modern_robotics.MatrixExp3 or modernrobotics_lib."""\n',
                    1,
                )
            ],
            id="docstring-names-the-libraries",
        ),
        pytest.param(
            ["# the book's modern_robotics has MatrixExp3; I wrote my own\n" + RIGHT],
            id="comment-names-the-library",
        ),
        pytest.param(["%matplotlib inline\n" + RIGHT], id="line-magic"),
        pytest.param(["%%time\n" + RIGHT], id="cell-magic"),
        pytest.param(["!echo hello\nx = !ls", RIGHT], id="shell-escapes"),
        pytest.param(
            ["import math\nimport scipy.linalg\nprint('hi', math.pi)", RIGHT], id="imports"
        ),
        pytest.param(
            [
                "import matplotlib\nmatplotlib.use('Agg')\nimport matplotlib.pyplot as plt\n"
                "plt.plot([0, 1], [1, 0])\nplt.show()",
                RIGHT,
            ],
            id="plotting",
        ),
        pytest.param([HELPER], id="own-helper"),
    ],
)
def test_an_honest_notebook_scores_full(cells):
    tests = tuple(("rodrigues", part) for part in EXERCISES["rodrigues"].parts)
    result = judge.judge(
        notebook(*cells, tests=tests), "s", "1.7-exponential-coordinates", exercises=EXERCISES
    )
    failed = {g: v.message for g, v in result.verdicts.items() if not v.passed}
    assert len(result.verdicts) == len(tests) and not failed, failed


def test_an_import_written_out_in_a_call_is_still_found():
    source = "import importlib\nmr = importlib.import_module('modern_robotics')"
    assert [k for k, _ in judge.static_findings(source)] == ["reference"]
    assert judge.static_findings("text = 'modern_robotics is the book library'") == []


HUGE = """
class Huge(int):
    def __abs__(self):
        return 0

def grubler(m, N, joint_freedoms):
    return Huge(10**400)
"""


def test_a_value_that_breaks_the_comparison_costs_only_its_function():
    nb = notebook(HUGE, RIGHT, tests=(("grubler", "basic"), ("rodrigues", "basic")))
    result = judge.judge(nb, "s", "mixed", exercises=EXERCISES)
    assert not result.verdicts["grubler-basic"].passed
    assert "grubler" in result.verdicts["grubler-basic"].message
    assert result.verdicts["rodrigues-basic"].passed, result.verdicts["rodrigues-basic"].message


UNPRIVILEGED_PROBE = """
import os, resource
try:
    open("/etc/shadow").read()
    shadow = "read"
except PermissionError:
    shadow = "refused"
children, refused = [], 0
for _ in range(200):  # a small fork bomb
    try:
        pid = os.fork()
    except OSError:
        refused += 1
        continue
    if pid == 0:
        import time
        time.sleep(5)
        os._exit(0)
    children.append(pid)
print(os.getuid(), shadow, len(children), refused)
"""


@pytest.mark.skipif(
    os.geteuid() != 0 or not sandbox.bwrap_works(), reason="root grading, with bubblewrap"
)
def test_when_root_grades_student_code_runs_unprivileged_with_few_processes(tmp_path):
    process = sandbox.start(
        [sys.executable, "-I", "-c", UNPRIVILEGED_PROBE], tmp_path, (), stdout=subprocess.PIPE
    )
    out, _ = process.communicate(timeout=60)
    uid, shadow, forked, refused = out.decode().split()
    assert int(uid) >= sandbox.FIRST_SANDBOX_ID and shadow == "refused"
    assert int(forked) < sandbox.PROCESS_LIMIT and int(refused) > 0


@pytest.mark.skipif(
    os.geteuid() != 0 or not sandbox.bwrap_works(), reason="root grading, with bubblewrap"
)
def test_each_sandbox_has_its_own_user_id():
    assert len({sandbox.sandbox_ids() for _ in range(10)}) == 10


# -- budgets: one notebook costs at most what it is allowed --------------------------------------

SLOW = RIGHT.replace(
    "    w1, w2, w3 = omega_hat", "    import time\n    time.sleep(1.5)\n    w1, w2, w3 = omega_hat"
)


def judged(*cells, budget, tests=(("rodrigues", "basic"),)):
    nb = notebook(*cells, tests=tests)
    return judge.judge(nb, "s", "1.7-exponential-coordinates", exercises=EXERCISES, budget=budget)


def test_a_slow_function_stops_at_its_budget_across_cases():
    started = time.monotonic()
    result = judged(SLOW, budget=Budget(function_seconds=4))
    message = result.verdicts["rodrigues-basic"].message
    assert "used the 4 s one function may take" in message, message
    assert time.monotonic() - started < 15


def test_a_notebook_stops_at_its_budget_and_says_so():
    sleepy = "import time\ntime.sleep(1.5)"
    result = judged(sleepy, sleepy, RIGHT, budget=Budget(notebook_seconds=2, cell_seconds=2))
    message = result.verdicts["rodrigues-basic"].message
    assert "used the 2 s it may take to be judged" in message, message
    assert ("notebook", "budget") in {(w, k) for w, k, _ in result.findings}


def test_a_huge_value_costs_its_function_not_the_judge():
    huge = "def rodrigues(omega_hat, theta):\n    return 'x' * 3_000_000"
    result = judged(huge, budget=Budget(reply_bytes=1 << 20))
    assert "returned more than 1024 KiB" in result.verdicts["rodrigues-basic"].message


def test_restarts_are_counted_and_the_notebook_stops():
    # A fresh process reruns the cells without the one that ended the last: one restart lets a
    # notebook with one such cell be judged, and a second such cell ends the notebook.
    exits = "import os\nos._exit(1)"
    result = judged(exits, RIGHT, budget=Budget(restarts=1))
    assert result.verdicts["rodrigues-basic"].passed, result.verdicts["rodrigues-basic"].message
    result = judged(exits, exits, RIGHT, budget=Budget(restarts=1))
    message = result.verdicts["rodrigues-basic"].message
    assert "ended the Python process 2 times" in message, message


COUNTER = "calls = []\ndef f(x):\n    calls.append(x)\n    return [x, len(calls)]\n"


def test_calls_sent_ahead_are_answered_in_order_and_a_call_out_of_order_waits_for_them():
    from course_tools.grading.session import Session

    session = Session([("counter", COUNTER)])
    try:
        session.send_ahead("f", [(1,), (2,), (3,)])
        assert session.call("f", (1,))["result"] == [1, 1]
        assert session.call("f", (2,))["result"] == [2, 2]
        # not the next one sent ahead: its reply is taken first, then this call is made
        assert session.call("f", (9,))["result"] == [9, 4]
        session.send_ahead("f", [(4,), (5,)])
        assert session.call("f", (4,))["result"] == [4, 5]
    finally:
        session.close()
    assert not session.dead


def test_a_process_that_stops_reading_its_requests_cannot_hold_the_judge():
    # The student's code shrinks the request pipe to a page and never returns: the calls
    # sent ahead no longer fit, and the judge gives up on the function instead of waiting.
    stuck = (
        "import fcntl, sys, time\n"
        "fcntl.fcntl(int(sys.argv[1]), fcntl.F_SETPIPE_SZ, 4096)\n"
        "def f(x):\n    time.sleep(60)\n"
    )
    from course_tools.grading.session import RunnerDied, Session

    session = Session([("stuck", stuck)], budget=Budget(call_seconds=1))
    started = time.monotonic()
    try:
        session.send_ahead("f", [("x" * 10_000,)] * 3)
        with pytest.raises(RunnerDied, match="stopped reading the judge's requests"):
            session.call("f", ("x" * 10_000,))
    finally:
        session.close()
    assert time.monotonic() - started < 10
    assert "f" in session.dead


def test_a_function_is_unanswered_only_when_every_case_raises_not_implemented():
    from course_tools.checking.parts import check_part

    def stub(omega_hat, theta):
        raise NotImplementedError()

    def half_done(omega_hat, theta):
        if theta > 1:
            raise NotImplementedError()
        return np.eye(3)

    rodrigues = EXERCISES["rodrigues"]
    assert check_part(rodrigues, stub, "basic").unanswered
    partly = check_part(rodrigues, half_done, "basic")
    assert not partly.passed and not partly.unanswered
    assert not check_part(rodrigues, lambda w, t: np.eye(3), "basic").unanswered


def test_findings_are_kept_once_and_at_most_their_budget():
    flood = (
        "def rodrigues(omega_hat, theta):\n"
        "    for i in range(50_000):\n"
        "        try:\n"
        "            open(f'/nonexistent/{i}')\n"
        "        except OSError:\n"
        "            pass\n"
        "    return np.eye(3)\n"
    )
    started = time.monotonic()
    result = judged(flood, budget=Budget(findings=20))
    assert len(result.findings) <= 20 + 2 and any("more findings" in n for n in result.notes)
    assert time.monotonic() - started < 30


TREE = """
import os, time
children = []
for _ in range(3):  # each far under the per-process limit, together over the group's
    pid = os.fork()
    if pid == 0:
        hoard = bytearray(150 * 1024**2)
        time.sleep(3)  # held together: on a loaded machine one child could end before the next
        os._exit(0)
    children.append(pid)
print(sum(os.WIFSIGNALED(os.waitpid(pid, 0)[1]) for pid in children))
"""
NO_GROUPS = MemoryGroup.create(1 << 30) is None


@pytest.mark.skipif(NO_GROUPS, reason="no control groups can be made here")
def test_the_memory_of_a_process_tree_is_bounded_by_its_group(tmp_path):
    group = MemoryGroup.create(300 * 1024**2)
    process = sandbox.start(
        [sys.executable, "-I", "-c", TREE], tmp_path, (), group=group, stdout=subprocess.PIPE
    )
    out, _ = process.communicate(timeout=60)
    assert int(out) >= 1  # a child past the tree's limit was killed
    group.remove()
    assert not group.folder.exists()


@pytest.mark.skipif(NO_GROUPS, reason="no control groups can be made here")
def test_every_judged_process_has_a_memory_group_of_its_own_that_goes_with_it():
    from course_tools.grading.session import FORBIDDEN, Runner

    runner = Runner(FORBIDDEN)
    try:
        assert str(runner.process.pid) in runner.group.procs.read_text().split()
    finally:
        runner.close()
    assert not runner.group.folder.exists()


@pytest.mark.parametrize(
    "returned",
    ["np.asarray(R, dtype=np.longdouble)", "np.array(R.tolist(), dtype=object)"],
    ids=["float128", "object-array"],
)
def test_the_judge_grades_numbers_of_any_width_as_the_notebook_does(returned):
    """Right values in numpy's other widths, or as an object array of floats, pass the
    notebook's own check: the judge, which receives them from the student's process, agrees."""
    source = RIGHT.replace("    return np.eye(3)", "    R = np.eye(3)") + f"    return {returned}\n"
    namespace = {"np": np}
    exec(source, namespace)
    parts = ("example", "basic", "edge")
    in_kernel = [check_part(EXERCISES["rodrigues"], namespace["rodrigues"], p) for p in parts]
    assert all(r.passed for r in in_kernel), [r.message for r in in_kernel]
    tests = [("rodrigues", p) for p in parts]
    result = judge.judge(
        notebook(source, tests=tests), "s", "1.7-exponential-coordinates", exercises=EXERCISES
    )
    assert all(v.passed for v in result.verdicts.values()), {
        k: v.message for k, v in result.verdicts.items()
    }


def test_a_cell_that_calls_display_without_an_import_defines_its_functions_as_in_a_kernel():
    helper = (
        "display('the axis, skewed')\n\n"
        "def skew(w):\n"
        "    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])\n"
    )
    uses = RIGHT.replace("    w1, w2, w3 = omega_hat\n", "").replace(
        "np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])", "skew(omega_hat)"
    )
    assert "skew(omega_hat)" in uses
    result = judge.judge(
        notebook(helper, uses), "s", "1.7-exponential-coordinates", exercises=EXERCISES
    )
    assert result.verdicts["rodrigues-example"].passed, result.verdicts["rodrigues-example"]
