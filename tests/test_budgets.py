"""The kernel's side of a notebook's budget, with a real sandboxed kernel: the kernel works in a
copy of the notebook's folder (nothing it writes reaches the folder nbgrader writes into), its
outputs keep at most their budget, with a note, a notebook that runs past its wall-time
budget stops, a stub's tests are not run again, a kernel started before the judge runs
the notebook and goes with it, and a notebook whose run would show nothing runs no kernel;
and the budgets nbgrader_config.py states are the ones in force."""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest
from jupyter_core.utils import run_sync

from course_tools.grading.autograde import JudgeSubmission
from course_tools.grading.kernel import (
    START_KERNEL_LATER,
    STARTED_KERNEL,
    SandboxedExecute,
    StartKernel,
)
from course_tools.grading.session import Budget

ROOT = Path(__file__).resolve().parent.parent


def _new_notebook(*sources: str):
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(s) for s in sources])
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    return nb


def run(folder: Path, *sources: str, **traits) -> nbformat.NotebookNode:
    executor = SandboxedExecute(kernel_name="python3", **traits)
    nb, _ = executor.preprocess(_new_notebook(*sources), {"metadata": {"path": str(folder)}})
    return nb


def text_of(cell) -> str:
    return "".join(o.get("text", "") + o.get("evalue", "") for o in cell.outputs)


def test_the_kernel_writes_only_in_a_copy_of_the_notebook_folder(tmp_path):
    (tmp_path / "data.csv").write_text("1,2\n")
    (tmp_path / "link").symlink_to("/etc/passwd")
    before = sorted(p.name for p in tmp_path.iterdir())
    nb = run(
        tmp_path,
        "import os\nprint(open('data.csv').read().strip(), os.path.exists('link'))",
        "open('planted.txt', 'w').write('x')\nos.symlink('/etc/passwd', 'notebook.ipynb')",
    )
    assert text_of(nb.cells[0]).strip() == "1,2 False"  # the regular file, not the symlink
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_outputs_keep_their_budget_and_say_so(tmp_path):
    nb = run(tmp_path, "print('x' * 1_000_000)\nprint('y' * 10)", "print('ok')")
    first = text_of(nb.cells[0])
    assert len(first) < 70_000 and "[output cut" in first
    assert text_of(nb.cells[1]).strip() == "ok"


def test_a_notebook_past_its_wall_time_stops(tmp_path):
    sleep = "import time\ntime.sleep(2)"
    nb = run(tmp_path, sleep, sleep, sleep, "print('late')", notebook_seconds=3)
    assert "late" not in text_of(nb.cells[-1])
    assert "used the 3 s it may take to run" in text_of(nb.cells[-1])


def test_the_tests_of_a_stub_are_not_run_again_in_the_kernel(tmp_path):
    # The judge found rodrigues still the stub: the kernel would say the same, so its test cell
    # is not run; exp_so3 is wrong, and its test runs (a pass there would be worth a note).
    from course_tools.authoring.exercises import EXERCISES
    from course_tools.grading import judge

    sources = [
        "import numpy as np",
        "def rodrigues(omega_hat, theta):\n    raise NotImplementedError()",
        "def exp_so3(omega_theta):\n    return np.eye(3)",
    ]
    cells = [nbformat.v4.new_code_cell(s) for s in sources]
    for name in ("rodrigues", "exp_so3"):
        test = nbformat.v4.new_code_cell(
            f'from course_tools.grading.checks import check\ncheck("{name}", {name}, "basic")'
        )
        test.metadata["nbgrader"] = {"grade": True, "grade_id": f"{name}-basic", "points": 1}
        cells.append(test)
    nb = nbformat.v4.new_notebook(cells=cells)
    judgement = judge.judge(nb, "s", "1.7-exponential-coordinates", exercises=EXERCISES)
    assert judgement.verdicts["rodrigues-basic"].unanswered
    assert not judgement.verdicts["exp_so3-basic"].unanswered
    executor = SandboxedExecute(kernel_name="python3")
    nb, _ = executor.preprocess(nb, {"metadata": {"path": str(tmp_path)}, "judge": judgement})
    stub, wrong = nb.cells[3].outputs, nb.cells[4].outputs
    assert [o.ename for o in stub] == ["NotRun"]
    assert "rodrigues still raises NotImplementedError" in stub[0].evalue
    assert [o.get("ename") for o in wrong if o.output_type == "error"] == ["CheckFailed"]


def _judged(*sources: str, tests=("rodrigues",)):
    """A notebook of these cells and a basic test of each function in ``tests``, judged."""
    from course_tools.authoring.exercises import EXERCISES
    from course_tools.grading import judge

    nb = _new_notebook(*sources)
    for name in tests:
        test = nbformat.v4.new_code_cell(
            f'from course_tools.grading.checks import check\ncheck("{name}", {name}, "basic")'
        )
        test.metadata["nbgrader"] = {"grade": True, "grade_id": f"{name}-basic", "points": 1}
        nb.cells.append(test)
    return nb, judge.judge(nb, "s", "1.7-exponential-coordinates", exercises=EXERCISES)


RODRIGUES = (
    "import numpy as np\n"
    "def rodrigues(omega_hat, theta):\n"
    "    w = np.array([[0, -omega_hat[2], omega_hat[1]], [omega_hat[2], 0, -omega_hat[0]],\n"
    "                  [-omega_hat[1], omega_hat[0], 0]])\n"
    "    return np.eye(3) + np.sin(theta) * w + (1 - np.cos(theta)) * w @ w"
)


def test_a_notebook_that_would_show_nothing_runs_no_kernel(tmp_path):
    # Every test passed and the student's cells only define: no kernel is started, before the
    # judge or after it; one cell more that prints, and the kernel runs the notebook.
    nb, judgement = _judged(RODRIGUES)
    assert judgement.verdicts["rodrigues-basic"].passed
    resources = {"metadata": {"path": str(tmp_path)}}
    StartKernel().preprocess(nb, resources)
    assert STARTED_KERNEL not in resources
    nb, _ = SandboxedExecute(kernel_name="python3").preprocess(nb, resources | {"judge": judgement})
    assert [(c.outputs, c.execution_count) for c in nb.cells] == [([], None)] * 2

    nb, judgement = _judged(RODRIGUES, "print(rodrigues([0, 0, 1], 0.5)[0, 0])")
    resources = {"metadata": {"path": str(tmp_path)}}
    StartKernel().preprocess(nb, resources)
    assert STARTED_KERNEL in resources
    nb, _ = SandboxedExecute(kernel_name="python3").preprocess(nb, resources | {"judge": judgement})
    assert text_of(nb.cells[1]).strip() == "0.8775825618903728"
    assert nb.cells[0].execution_count == 1 and nb.cells[2].outputs == []  # passed: not run


def test_a_quiet_notebook_gets_its_kernel_at_the_first_test_it_fails(tmp_path):
    # Its cells show nothing, so no kernel before the judge; the judge fails the transpose and
    # starts it then, while it goes on; the kernel runs the failed test and goes with it.
    from course_tools.authoring.exercises import EXERCISES
    from course_tools.grading import judge

    wrong = RODRIGUES.replace("w @ w", "w @ w).T").replace("return np.eye", "return (np.eye")
    nb, _ = _judged(wrong)
    nb.cells = nb.cells[:2]  # its source and test, judged again below with the hook
    resources = {"metadata": {"path": str(tmp_path)}}
    StartKernel().preprocess(nb, resources)
    assert STARTED_KERNEL not in resources
    later = resources[START_KERNEL_LATER]
    judgement = judge.judge(
        nb, "s", "1.7-exponential-coordinates", exercises=EXERCISES, on_failure=later
    )
    assert not judgement.verdicts["rodrigues-basic"].passed
    km = resources[STARTED_KERNEL]
    nb, resources = SandboxedExecute(kernel_name="python3").preprocess(
        nb, resources | {"judge": judgement}
    )
    assert [o.get("ename") for o in nb.cells[1].outputs] == ["CheckFailed"]
    assert not run_sync(km.is_alive)()


WHICH_KERNEL = "from ipykernel import get_connection_file\nprint(get_connection_file())"


def test_a_kernel_started_before_the_judge_runs_the_notebook_and_goes_with_it(tmp_path):
    nb, resources = _new_notebook(WHICH_KERNEL), {"metadata": {"path": str(tmp_path)}}
    StartKernel().preprocess(nb, resources)
    km = resources[STARTED_KERNEL]
    connection = Path(km.connection_file).name
    nb, resources = SandboxedExecute(kernel_name="python3").preprocess(nb, resources)
    assert text_of(nb.cells[0]).strip().endswith(connection)  # that kernel ran the notebook
    assert STARTED_KERNEL not in resources
    assert not run_sync(km.is_alive)()


def test_a_started_kernel_nobody_took_is_stopped_and_a_dead_one_replaced(tmp_path):
    first, second = {"metadata": {"path": str(tmp_path)}}, {"metadata": {"path": str(tmp_path)}}
    StartKernel().preprocess(_new_notebook("print('one')"), first)
    StartKernel().preprocess(_new_notebook("print('two')"), second)  # the first stopped halfway
    assert not run_sync(first[STARTED_KERNEL].is_alive)()
    run_sync(second[STARTED_KERNEL].shutdown_kernel)(now=True)  # died while the judge ran
    nb, _ = SandboxedExecute(kernel_name="python3").preprocess(_new_notebook("print('ok')"), second)
    assert text_of(nb.cells[0]).strip() == "ok"


def stated_defaults() -> dict[str, str]:
    text = (ROOT / "nbgrader_config.py").read_text(encoding="utf-8")
    return dict(re.findall(r"^# c\.(\w+\.\w+) = (\S+)", text, re.M))


@pytest.mark.parametrize("setting", sorted(stated_defaults()))
def test_nbgrader_config_states_the_defaults_in_force(setting):
    owner, name = setting.split(".")
    cls = {"JudgeSubmission": JudgeSubmission, "SandboxedExecute": SandboxedExecute}[owner]
    assert float(stated_defaults()[setting]) == float(getattr(cls, name).default_value)


def test_the_judge_budget_and_its_settings_agree():
    budget = JudgeSubmission().budget()
    assert budget == Budget(), "JudgeSubmission's defaults are Budget's"
