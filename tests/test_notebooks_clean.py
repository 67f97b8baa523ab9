"""Every committed notebook is clean, and the course notebooks are what their sources build.

Clean: valid nbformat 4, kernel python3, no outputs and no execution counts. The course notebooks
course/*.ipynb must equal what course_tools.authoring.build_course writes from their sources
course/*.md (edit the .md, then run ``python -m course_tools.authoring.build_course``), and every
link of theirs to a file of the repository must resolve. The sources share one setup cell, import
the library as ``ml`` and use none of its deprecated names.
"""

import importlib
import re
import warnings
from pathlib import Path

import nbformat
import pytest

from course_tools.authoring import build_course

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted(
    p
    for folder in ("course", "solutions", "exercises")
    for p in (ROOT / folder).rglob("*.ipynb")
    if ".ipynb_checkpoints" not in p.parts
)
CHAPTERS = [stem for stem in build_course.sources() if stem != "index"]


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
    committed = sorted(p.stem for p in (ROOT / "course").glob("*.ipynb"))
    assert committed == sorted(build_course.sources()), "course/*.ipynb and course/*.md disagree"
    for stem in build_course.sources():
        text = (ROOT / "course" / f"{stem}.ipynb").read_text(encoding="utf-8")
        assert text == build_course.render(stem), (
            f"course/{stem}.ipynb differs from course/{stem}.md; "
            "run .venv/bin/python -m course_tools.authoring.build_course"
        )


def test_build_check_names_stale_and_orphaned_notebooks(tmp_path, monkeypatch, capsys):
    for name in ("index.md", "index.ipynb", "1.5-rotation-matrices.md"):
        (tmp_path / name).write_bytes((ROOT / "course" / name).read_bytes())
    (tmp_path / "orphan.ipynb").write_text("{}", encoding="utf-8")
    monkeypatch.setattr(build_course, "COURSE", tmp_path)
    assert build_course.main(["--check"]) == 1
    report = capsys.readouterr().out
    assert "course/1.5-rotation-matrices.ipynb is missing" in report
    assert "course/orphan.ipynb has no source" in report
    assert "index" not in report
    assert build_course.main(["1.5-rotation-matrices.md"]) == 0
    assert (tmp_path / "1.5-rotation-matrices.ipynb").read_bytes() == (
        ROOT / "course" / "1.5-rotation-matrices.ipynb"
    ).read_bytes()


def test_cell_ids_follow_the_cell_source(tmp_path, monkeypatch):
    monkeypatch.setattr(build_course, "COURSE", tmp_path)
    cell = "```{code-cell} ipython3\nx = 1\n```\n"
    (tmp_path / "a.md").write_text(f"# A\n\n{cell}\n{cell}", encoding="utf-8")
    ids = [c.id for c in build_course.build("a").cells]
    assert len(set(ids)) == 3, f"ids not unique: {ids}"
    (tmp_path / "a.md").write_text(f"# A, edited\n\n{cell}\n{cell}", encoding="utf-8")
    edited = [c.id for c in build_course.build("a").cells]
    assert edited[0] != ids[0] and edited[1:] == ids[1:], (ids, edited)


def test_every_chapter_starts_with_the_same_setup_cell():
    setups = {}
    for stem in CHAPTERS:
        cells = build_course.build(stem).cells
        setups[stem] = next(cell.source for cell in cells if cell.cell_type == "code")
    first = setups[CHAPTERS[0]]
    assert "import modernrobotics_lib as ml\n" in first
    different = [stem for stem, source in setups.items() if source != first]
    assert not different, f"setup cell differs from {CHAPTERS[0]}'s in {different}"


def _library_uses(text: str) -> dict[str, set[str]]:
    """The attributes a course source names on the library and its modules, by module:
    ``ml.<name>`` and ``<module>.<name>`` for each ``from modernrobotics_lib import <module>``."""
    modules = {"ml": "modernrobotics_lib"} | {
        module: f"modernrobotics_lib.{module}"
        for module in re.findall(r"from modernrobotics_lib import (\w+)", text)
    }
    uses: dict[str, set[str]] = {}
    for alias, name in re.findall(r"(?<![\w/.-])(\w+)\.([A-Za-z_]\w*)", text):
        if alias in modules:
            uses.setdefault(modules[alias], set()).add(name)
    return uses


@pytest.mark.parametrize("stem", build_course.sources())
def test_course_uses_the_current_library_names(stem):
    """The library's module ``__getattr__`` serves each old name with a DeprecationWarning (its
    table of old -> new names is private): every name a source uses must come without one."""
    text = (ROOT / "course" / f"{stem}.md").read_text(encoding="utf-8")
    assert not re.search(r"\bimport modernrobotics_lib as mr\b|\bmr\.[a-z_]", text), (
        f"course/{stem}.md: import the library as ml (mr is the book-name facade)"
    )
    bad = []
    for module, names in _library_uses(text).items():
        for name in sorted(names):
            with warnings.catch_warnings():
                warnings.simplefilter("error", DeprecationWarning)
                try:
                    getattr(importlib.import_module(module), name)
                except (AttributeError, DeprecationWarning) as error:
                    bad.append(f"{module}.{name}: {error}")
    assert not bad, f"course/{stem}.md uses old or unknown library names:\n" + "\n".join(bad)
    assert not re.search(r"torus_(point|angles)\([^)]*\b[Rr]=", text), (
        f"course/{stem}.md: torus_point/torus_angles take major_radius=/minor_radius="
    )


def test_course_links_resolve():
    link = re.compile(r"\]\((\.\./[^)#\s]+|[^):#\s]+\.ipynb)\)")
    for path in (ROOT / "course").glob("*.ipynb"):
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            if cell.cell_type != "markdown":
                continue
            for target in link.findall(cell.source):
                assert (path.parent / target).resolve().exists(), (
                    f"{path.name}: broken link {target}"
                )
