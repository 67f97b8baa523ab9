"""The reading of cells that show nothing when run (course_tools/grading/quiet_cells.py), checked
against a real IPython kernel: every notebook it calls quiet runs there with no output at all,
and every one it calls loud for something it would show does show it. The grader runs no kernel
for a quiet notebook, so a quiet verdict that is wrong would lose a student's output."""

from __future__ import annotations

import nbformat
import pytest
from nbclient import NotebookClient

from course_tools.grading.quiet_cells import shows_nothing

# Each case: the cells of one notebook, in order.
QUIET = {
    "the course's first cell": ["import numpy as np\n\nTOLERANCE = 1e-06"],
    "functions, a docstring, pass": [
        "import numpy as np",
        '"""Helpers."""\ndef skew(w):\n    """[w]."""\n    return np.array([[0, -w[2], w[1]], '
        "[w[2], 0, -w[0]], [-w[1], w[0], 0]])\n\ndef nothing():\n    pass",
    ],
    "a stub": ["def rodrigues(omega_hat, theta):\n    raise NotImplementedError()"],
    "defaults and annotations": [
        "import numpy as np\nTOL = 1e-6",
        "def f(R: np.ndarray, tol: float = TOL, k=-2, axis=(0, 0, 1), s=np.pi, *a, "
        "out: np.ndarray | None = None, **kw) -> tuple[np.ndarray, float] | None:\n"
        "    return None",
        "def g(x: 'np.ndarray', y: list[float | int] = [1.0]) -> dict[str, np.ndarray]:\n"
        "    return {}",
    ],
    "imports of the maths": [
        "import math, cmath\nimport numpy.linalg as la\nfrom numpy import pi as PI, linalg\n"
        "import itertools, functools\nfrom math import sqrt",
        "norm = la.norm\nHALF = -PI\nx: float = math.tau",
    ],
    "an empty cell and comments": ["", "# only a comment\n"],
}

# Each case shows something in a kernel, and is read as loud.
LOUD = {
    "print": ["print('hi')"],
    "a last expression": ["x = 1\nx"],
    "a last string": ["'a string'"],
    "a name not bound": ["def f(tol=TOLERANCE):\n    return tol"],
    "an attribute that does not exist": ["import numpy as np\ndef f(x=np.nope):\n    return x"],
    "a deprecated attribute": ["import numpy as np\nc = np.chararray"],
    "a syntax warning": ["def f(x):\n    return x is 1"],
    "an annotation that fails": ["TOL = 1e-6\ndef f(x: TOL | None):\n    return x"],
    "a syntax error": ["def f(:\n    pass"],
    "a magic": ["%who"],
    "a module that is not there": ["import numpy.nothere as n"],
}

# Quiet in a kernel, but read as loud: the reading is conservative (the kernel then runs).
CONSERVATIVE = {
    "scipy": ["from scipy.linalg import expm"],
    # a DeprecationWarning of Python 3.11 that IPython does not show (3.12's SyntaxWarning is)
    "an invalid escape": ["def f():\n    return '\\d'"],
    "arithmetic in a default": ["import numpy as np\ndef f(t=2 * np.pi):\n    return t"],
    "a class": ["class A:\n    pass"],
    "a call": ["import numpy as np\nR = np.eye(3)"],
    "a decorator": ["import functools\n@functools.lru_cache\ndef f(x):\n    return x"],
    "a typing generic": ["from typing import Optional\ndef f(x: Optional[float]):\n    return x"],
    "a loop": ["for i in range(3):\n    pass"],
}


def _run_in_a_kernel(cases: dict[str, list[str]]) -> dict[str, list]:
    """Every case in one kernel, each after ``%reset -f``: the outputs of its cells."""
    cells, owner = [], []
    for name, sources in cases.items():
        cells.append(nbformat.v4.new_code_cell("%reset -f"))
        owner.append(None)
        for source in sources:
            cells.append(nbformat.v4.new_code_cell(source))
            owner.append(name)
    nb = nbformat.v4.new_notebook(cells=cells)
    NotebookClient(nb, kernel_name="python3", allow_errors=True, timeout=60).execute()
    outputs: dict[str, list] = {name: [] for name in cases}
    for cell, name in zip(nb.cells, owner):
        if name is None:
            assert cell.outputs == [], cell.outputs
        else:
            outputs[name] += cell.outputs
    return outputs


@pytest.mark.parametrize("name", QUIET)
def test_quiet_cells_are_read_as_quiet(name):
    assert shows_nothing(QUIET[name])


@pytest.mark.parametrize("name", [*LOUD, *CONSERVATIVE])
def test_loud_and_doubtful_cells_are_read_as_loud(name):
    assert not shows_nothing({**LOUD, **CONSERVATIVE}[name])


def test_the_reading_agrees_with_a_real_kernel():
    outputs = _run_in_a_kernel({**QUIET, **LOUD, **CONSERVATIVE})
    assert {n: outputs[n] for n in QUIET if outputs[n]} == {}
    assert [n for n in LOUD if not outputs[n]] == []
    assert [n for n in CONSERVATIVE if outputs[n]] == []  # quiet in fact, as said above


def test_the_course_notebooks_cells_are_read():
    # Not a ceiling: what the grader gains on the course as it is (the released notebooks of
    # functions run no kernel when every test passes or is still the stub).
    from pathlib import Path

    from course_tools.common import cells as nbcells

    root = Path(__file__).resolve().parent.parent
    quiet = []
    for path in sorted((root / "exercises").glob("*/*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        code = [c.source for c in nb.cells if c.cell_type == "code" and not nbcells.is_test(c)]
        if shows_nothing(code):
            quiet.append(path.parent.name)
    assert "1.7-exponential-coordinates" in quiet


@pytest.mark.parametrize(
    "beside", ["numpy.py", "numpy", "ipykernel_launcher.py", "mymod.py", "math.cpython-311.so"]
)
def test_a_module_beside_the_notebook_makes_every_cell_loud(tmp_path, beside):
    """A kernel imports what sits in its working folder before its own modules: a numpy.py
    there is what ``import numpy`` runs, so nothing is quiet there."""
    (tmp_path / "notebook.ipynb").write_text("{}")
    (tmp_path / "example_checks.json").write_text("{}")
    assert shows_nothing(QUIET["the course's first cell"], tmp_path)
    (tmp_path / beside).mkdir() if "." not in beside else (tmp_path / beside).write_text("")
    assert not shows_nothing(QUIET["the course's first cell"], tmp_path)
