"""Every committed notebook is clean, and the course notebooks are what their sources build.

Clean: valid nbformat 4, kernel python3, no outputs and no execution counts. The course notebooks
in course/ must equal what tools/build_course.py writes from tools/course_src/ (edit the source,
then run the script), and every link of theirs to a file of the repository must resolve.
"""

import importlib.util
import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted(p for folder in ("course", "solutions", "exercises")
                   for p in (ROOT / folder).rglob("*.ipynb")
                   if ".ipynb_checkpoints" not in p.parts)


def _builder():
    spec = importlib.util.spec_from_file_location("build_course", ROOT / "tools" / "build_course.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: str(p.relative_to(ROOT)))
def test_notebook_is_clean(path):
    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    assert nb.nbformat == 4, f"{path.name}: nbformat {nb.nbformat}, expected 4"
    nbformat.validate(nb)
    kernel = nb.metadata.get("kernelspec", {}).get("name")
    assert kernel == "python3", f"{path.name}: kernelspec {kernel!r}, expected 'python3'"
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            assert cell.outputs == [], f"{path.name}: cell {i} has outputs; clear them"
            assert cell.execution_count is None, f"{path.name}: cell {i} has an execution count"


def test_course_notebooks_are_built_from_their_sources():
    builder = _builder()
    committed = sorted(p.name for p in (ROOT / "course").glob("*.ipynb"))
    assert committed == sorted(builder.NOTEBOOKS), "course/ and tools/build_course.py disagree"
    for name in builder.NOTEBOOKS:
        text = (ROOT / "course" / name).read_text(encoding="utf-8")
        assert text == builder.render(name), (
            f"course/{name} differs from its source; run .venv/bin/python tools/build_course.py")


def test_course_links_resolve():
    link = re.compile(r"\]\((\.\./[^)#\s]+|[^):#\s]+\.ipynb)\)")
    for path in (ROOT / "course").glob("*.ipynb"):
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            if cell.cell_type != "markdown":
                continue
            for target in link.findall(cell.source):
                assert (path.parent / target).resolve().exists(), f"{path.name}: broken link {target}"
