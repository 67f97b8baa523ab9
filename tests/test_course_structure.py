"""Each chapter notebook keeps the course's promises: learning goals, a figure drawn by the
library, worked examples checked by asserts, and a check-yourself part linking its exercise."""

import re
from pathlib import Path

import nbformat
import pytest

COURSE = Path(__file__).resolve().parent.parent / "course"
CHAPTERS = sorted(p for p in COURSE.glob("1.*.ipynb"))


def test_there_is_a_chapter_per_section_and_a_start_page():
    sections = [p.name.split("-")[0] for p in CHAPTERS]
    assert sections == [f"1.{i}" for i in range(1, 10)]
    assert (COURSE / "index.ipynb").exists()


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.stem)
def test_chapter_has_goals_figure_checked_examples_and_exercise(path):
    nb = nbformat.read(path, as_version=4)
    markdown = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    section = path.name.split("-")[0]
    assert "**Learning goals.**" in markdown
    assert re.search(r"plotting\.(plot|interactive)_\w+\(", code), "no figure from the library"
    assert re.search(r"\bassert\b|np\.testing\.assert_", code), "no checked worked example"
    assert re.search(
        rf"## Check yourself.*\(\.\./exercises/{re.escape(section)}-[\w-]+/\w+\.ipynb\)",
        markdown,
        re.DOTALL,
    ), "no check-yourself link to this section's exercise"
    assert "import matplotlib" not in code and "ipywidgets" not in code, (
        "plotting and widget code belongs in modernrobotics_lib.plotting"
    )
