"""Importing the library is light: numpy only; matplotlib and the grading code stay out."""

import subprocess
import sys


def test_import_does_not_pull_in_matplotlib_or_grading():
    code = (
        "import sys, modernrobotics_lib; "
        "print(sorted(m for m in ('matplotlib', 'modernrobotics_lib.grading', 'course_tools', "
        "'modernrobotics_lib.plotting', 'scipy', 'nbformat') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_core_modules_never_import_the_facade_grading_or_plotting():
    import pathlib
    import re

    core = pathlib.Path(__file__).parents[1] / "modernrobotics_lib"
    offenders = [
        path.name
        for path in core.glob("*.py")
        if path.name not in ("mr.py", "plotting.py", "selfcheck.py", "grading.py", "__init__.py")
        and re.search(
            r"^\s*(from|import)\s+.*\b(mr|grading|plotting|matplotlib)\b", path.read_text(), re.M
        )
    ]
    assert offenders == []
