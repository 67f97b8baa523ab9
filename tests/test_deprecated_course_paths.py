"""The test cells of the exercises released in 0.1.0 say ``from course_tools.grading import
check``: a student's copy keeps them, so that spelling keeps working, with a DeprecationWarning
naming ``course_tools.grading.checks``, until its removal version. The spellings of 0.0.x
(``modernrobotics_lib.grading``, ``python -m modernrobotics_lib.selfcheck``) are gone: the
library never imports the course machinery."""

import importlib
import importlib.util
import subprocess
import sys

import pytest

import modernrobotics_lib
from course_tools.authoring.exercises import EXERCISES
from course_tools.common.deprecations import MOVED, MOVED_MODULES, REMOVED_IN
from course_tools.grading import checks


def test_an_old_test_cell_still_checks_and_says_where_the_check_went():
    code = (
        "import warnings; warnings.simplefilter('error', DeprecationWarning)\n"
        "try:\n"
        "    from course_tools.grading import check\n"
        "except DeprecationWarning as w:\n"
        "    print(w)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "from course_tools.grading.checks import check" in out.stdout
    assert REMOVED_IN in out.stdout

    with pytest.warns(DeprecationWarning) as record:
        from course_tools.grading import check
    assert record[0].filename == __file__  # the warning points at the cell's import
    assert check is checks.check
    right = EXERCISES["rodrigues"].reference
    assert check("rodrigues", right, "edge") is None
    with pytest.raises(checks.CheckFailed, match="sign of the sin θ term"):
        check("rodrigues", lambda w, t: right(w, t).T, "basic")


def test_every_moved_name_is_served_from_its_new_home():
    for module, names in MOVED.items():
        old = importlib.import_module(module)
        for name, home in names.items():
            with pytest.warns(DeprecationWarning):
                assert getattr(old, name) is getattr(importlib.import_module(home), name)
    with pytest.raises(AttributeError, match="has no attribute 'nope'"):
        _ = importlib.import_module("course_tools.grading").nope


def test_the_old_spellings_are_gone_by_their_removal_version():
    """Fails on the release that should have removed them: then empty the table."""
    version = tuple(int(n) for n in modernrobotics_lib.__version__.split(".")[:3])
    removal = tuple(int(n) for n in REMOVED_IN.split("."))
    assert version < removal, (
        f"version {modernrobotics_lib.__version__} still serves the spellings deprecated "
        f"until {REMOVED_IN}: remove them from course_tools/common/deprecations.py"
    )


def test_the_spellings_of_0_0_are_gone():
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("modernrobotics_lib.grading")
    proc = subprocess.run(
        [sys.executable, "-m", "modernrobotics_lib.selfcheck", "--help"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode != 0 and "No module named modernrobotics_lib.selfcheck" in proc.stderr


def test_a_module_path_of_before_the_split_is_the_module_of_its_new_home():
    code = (
        "import warnings; warnings.simplefilter('error', DeprecationWarning)\n"
        "try:\n"
        "    from course_tools.checks import check\n"
        "except DeprecationWarning as w:\n"
        "    print(w)\n"
        "warnings.simplefilter('ignore')\n"
        "import course_tools.checks, course_tools.grading.checks as new\n"
        "print(course_tools.checks is new, new.__spec__.name)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "course_tools.checks moved to course_tools.grading.checks" in out.stdout
    assert REMOVED_IN in out.stdout
    assert "True course_tools.grading.checks" in out.stdout  # one module, its own spec kept


def test_every_moved_module_has_its_new_home_and_runs_under_its_old_name():
    for old, home in MOVED_MODULES.items():
        assert importlib.util.find_spec(home) is not None, home
        assert importlib.util.find_spec(old) is not None, old
    out = subprocess.run(
        [sys.executable, "-m", "course_tools.selfcheck", "--help"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "usage: python -m course_tools.student.selfcheck" in out.stdout
    assert "course_tools.selfcheck moved to course_tools.student.selfcheck" in out.stderr
