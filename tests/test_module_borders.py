"""No module uses another module's private names: what others import is a public name.

A leading underscore means "this module's own business". Names shared between modules are
public names, in a private module where they are internal to the library (``_kernels``,
``_validation``). The scan reads the source (AST) of every Python file of the library, the
course machinery, the tests and the benchmarks.
"""

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).parents[1]
SCANNED = ["modernrobotics_lib", "course_tools", "tests", "benchmarks"]


def is_private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def is_module(path: pathlib.Path, node: ast.ImportFrom, name: str) -> bool:
    """Whether ``from X import name`` imports a module of this repository (a private module is
    fine to import: its public names are the library's internal interface)."""
    base = path.parent
    for _ in range(node.level - 1):
        base = base.parent
    if node.level == 0:
        base = ROOT
    folder = base.joinpath(*(node.module or "").split(".")) if node.module else base
    return (folder / f"{name}.py").exists() or (folder / name / "__init__.py").exists()


def private_uses(path: pathlib.Path) -> list[str]:
    """``from X import _name`` and ``module._name`` in one file, as "file:line: text"."""
    tree = ast.parse(path.read_text(), filename=str(path))
    imported = set()  # names bound by an import statement: modules, or names from modules
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported.update((a.asname or a.name).split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            imported.update(a.asname or a.name for a in node.names)
            found += [
                f"{node.lineno}: from {'.' * node.level}{node.module or ''} import {a.name}"
                for a in node.names
                if is_private(a.name) and not is_module(path, node, a.name)
            ]
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in imported
            and is_private(node.attr)
        ):
            found.append(f"{node.lineno}: {node.value.id}.{node.attr}")
    return [f"{path.relative_to(ROOT)}:{use}" for use in sorted(found)]


@pytest.mark.parametrize("folder", SCANNED)
def test_no_private_name_crosses_a_module_border(folder):
    uses = [use for path in sorted((ROOT / folder).rglob("*.py")) for use in private_uses(path)]
    assert uses == [], "private names used across modules:\n" + "\n".join(uses)


def test_the_scan_finds_both_kinds_of_use(tmp_path, monkeypatch):
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    (tmp_path / "_kernels.py").write_text("")
    source = tmp_path / "example.py"
    source.write_text(
        "from .so3 import _skew, skew\nimport numpy as np\nfrom . import plotting, _kernels\n"
        "x = plotting._fmt(1) + np.pi\nclass A:\n    def f(self):\n        return self._g\n"
    )
    assert private_uses(source) == [
        "example.py:1: from .so3 import _skew",
        "example.py:4: plotting._fmt",
    ]


# -- the course machinery's own borders ---------------------------------------------------------

TOOLS = ROOT / "course_tools"


def imported_modules(path: pathlib.Path) -> list[tuple[int, str, bool]]:
    """(line, absolute module name, inside a function) of every import in one file of
    course_tools."""
    package = ".".join(path.relative_to(ROOT).with_suffix("").parts)
    if path.name != "__init__.py":
        package = package.rpartition(".")[0]
    found = []

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            inner = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef))
            if isinstance(child, ast.Import):
                found.extend((child.lineno, a.name, inner) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                base = package.split(".")[: len(package.split(".")) - child.level + 1]
                module = ".".join(base + ([child.module] if child.module else []))
                name = child.module if child.level == 0 else module
                found.append((child.lineno, name, inner))
                found.extend((child.lineno, f"{name}.{a.name}", inner) for a in child.names)
            visit(child, inner)

    visit(ast.parse(path.read_text(encoding="utf-8")), False)
    return found


#: Which subpackages of course_tools each may import (itself always): the student side is what
#: a student's JupyterLab runs, the shared ones hold no answer and serve every side.
MAY_IMPORT = {
    "common": set(),
    "checking": {"common"},
    "student": {"common", "checking"},
    "authoring": {"common", "checking"},
    "grading": {"common", "checking", "authoring.exercises"},
    "hub": {"common", "authoring"},
}
#: The judge and its sandbox receive the exercises: only nbgrader's entry points look them up.
JUDGE = ("judge", "session", "remote", "runner", "sandbox", "cgroup")


def subpackage(name: str) -> str | None:
    """The subpackage (``student``, ``authoring.exercises`` ...) a course_tools module is in."""
    parts = name.split(".")
    if parts[0] != "course_tools" or len(parts) < 2:
        return None
    if parts[1:3] == ["authoring", "exercises"]:
        return "authoring.exercises"
    return parts[1]


def border_crossings(folder: str) -> list[str]:
    allowed = MAY_IMPORT[folder] | {folder, f"{folder}.exercises", None}
    return [
        f"{path.relative_to(ROOT)}:{line}: {name}"
        for path in sorted((TOOLS / folder).rglob("*.py"))
        for line, name, _ in imported_modules(path)
        if subpackage(name) not in allowed
    ]


@pytest.mark.parametrize("folder", sorted(MAY_IMPORT))
def test_each_side_imports_only_what_its_border_allows(folder):
    assert border_crossings(folder) == []


def test_every_subpackage_has_a_border_and_a_docstring():
    found = {p.name for p in TOOLS.iterdir() if (p / "__init__.py").exists()}
    assert found == set(MAY_IMPORT)
    for name in found:
        assert ast.get_docstring(ast.parse((TOOLS / name / "__init__.py").read_text())), name
    assert sorted(p.name for p in TOOLS.glob("*.py")) == ["__init__.py"]


def test_the_border_scan_sees_a_crossing(tmp_path, monkeypatch):
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    monkeypatch.setattr(__import__(__name__), "TOOLS", tmp_path / "course_tools")
    student = tmp_path / "course_tools" / "student"
    student.mkdir(parents=True)
    (student / "x.py").write_text(
        "from ..grading import judge\nfrom ..checking import parts\nimport course_tools.hub\n"
    )
    assert border_crossings("student") == [
        "course_tools/student/x.py:1: course_tools.grading",
        "course_tools/student/x.py:1: course_tools.grading.judge",
        "course_tools/student/x.py:3: course_tools.hub",
    ]


def test_the_judge_never_imports_the_exercises():
    """The judge and the checks receive the exercises; only course_tools.grading.autograde
    and course_tools.grading.report (nbgrader's and the instructor's entry points) look them up."""
    offenders = [
        f"{path.relative_to(ROOT)}:{line}: {name}"
        for path in [TOOLS / "grading" / f"{m}.py" for m in JUDGE]
        + sorted((TOOLS / "checking").glob("*.py"))
        for line, name, _ in imported_modules(path)
        if subpackage(name) in ("authoring.exercises", "student")
        or name.startswith("course_tools.grading.autograde")
    ]
    assert offenders == []


def test_no_module_of_the_course_is_imported_inside_a_function():
    """Imports inside functions are for optional third-party packages, never to dodge a cycle."""
    offenders = [
        f"{path.relative_to(ROOT)}:{line}: {name}"
        for path in sorted(TOOLS.rglob("*.py"))
        for line, name, inner in imported_modules(path)
        if inner and name.startswith(("course_tools", "modernrobotics_lib"))
    ]
    assert offenders == []


def test_cell_metadata_is_read_in_one_place():
    offenders = [
        f"{path.relative_to(ROOT)}:{n}"
        for path in sorted(TOOLS.rglob("*.py"))
        if path.name != "cells.py"
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if 'metadata.get("nbgrader"' in line or 'metadata["nbgrader"]' in line
    ]
    assert offenders == [], "read nbgrader's metadata through course_tools.common.cells"


@pytest.mark.parametrize(
    "path",
    [TOOLS / "grading" / f"{m}.py" for m in JUDGE] + sorted((TOOLS / "checking").glob("*.py")),
    ids=lambda p: p.name,
)
def test_every_module_of_the_judge_and_the_checks_has_one_job_in_at_most_400_lines(path):
    assert len(path.read_text(encoding="utf-8").splitlines()) <= 400
