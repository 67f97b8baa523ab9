"""The spellings of the notebooks released before course_tools keep working for one release:
`from modernrobotics_lib.grading import check_rodrigues` in a copied test cell, and
`python -m modernrobotics_lib.selfcheck`, each with a FutureWarning naming the new spelling."""

import subprocess
import sys

import pytest

from course_tools.exercises import EXERCISES
from course_tools.grading import CheckFailed


def test_an_old_test_cell_still_checks_and_says_where_the_check_went():
    code = (
        "import warnings; warnings.simplefilter('error', FutureWarning)\n"
        "try:\n"
        "    from modernrobotics_lib.grading import check_rodrigues\n"
        "except FutureWarning as w:\n"
        "    print(w)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "course_tools.grading" in out.stdout

    sys.modules.pop("modernrobotics_lib.grading", None)  # so that importing it warns again
    with pytest.warns(FutureWarning):
        from modernrobotics_lib.grading import check_rodrigues
    right = EXERCISES["rodrigues"].reference
    assert check_rodrigues(right, "edge") is None
    with pytest.raises(CheckFailed, match="sign of the sin θ term"):
        check_rodrigues(lambda w, t: right(w, t).T, "basic")


def test_the_old_selfcheck_command_forwards_with_a_warning():
    proc = subprocess.run(
        [sys.executable, "-m", "modernrobotics_lib.selfcheck", "--help"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert "course_tools.selfcheck" in proc.stderr and "usage:" in proc.stdout
