"""The judge: the verdict of every graded cell, reached where student code cannot reach it.

The student's kernel runs the notebook as nbgrader always does, but its test cells decide
nothing. The judge runs the student's code cells again in a fresh, sandboxed process
(:mod:`.sandbox`, :mod:`.runner`), sends it the inputs of each case and gets back plain values
(JSON, no pickle); the expected values are computed and compared here, in nbgrader's own
process, by the exercise's check. Nothing the student's code patches, defines or returns (an
object with a forged ``__eq__``, an ndarray subclass, a patched numpy or grader) can change a
verdict. A function that uses the reference libraries or touches the grader scores 0, with
what was found; one that crashes, ends the process, never returns or eats the memory costs only
its own points, with a message in plain words.

In a class every part's cases come from a seed made of an instructor secret, the student and the
assignment (:func:`~course_tools.checking.model.graded_seed`): the worked example and the
textbook cases the student's own release was drawn with, the random, edge and robustness cases;
without a secret (the self-check) the shared release's.
"""

from __future__ import annotations

import ast
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from IPython.core.inputtransformer2 import TransformerManager

from ..checking.model import SECRET_PARTS, Exercise, graded_seed
from ..checking.parts import check_part
from ..common import cells as nbcells
from . import sandbox
from .remote import RemoteFunction
from .session import FORBIDDEN, REFERENCE, Budget, Session

#: The budget of a notebook unless the instructor sets another (nbgrader_config.py).
DEFAULT_BUDGET = Budget()
#: Functions that import the module named by their first argument.
IMPORTERS = ("__import__", "import_module")
#: IPython's own translation of magics and shell escapes into Python, as the kernel does it.
_IPYTHON = TransformerManager()


# -- what a notebook holds ----------------------------------------------------------------------


def check_call(source: str) -> tuple[str, str] | None:
    """(exercise, part) of the ``check("name", name, "part")`` call a test cell ends in."""
    try:
        body = ast.parse(source).body
    except SyntaxError:
        return None
    call = body[-1].value if body and isinstance(body[-1], ast.Expr) else None
    if not (isinstance(call, ast.Call) and getattr(call.func, "id", None) == "check"):
        return None
    args = call.args
    if len(args) == 3 and all(isinstance(a, ast.Constant) for a in (args[0], args[2])):
        return args[0].value, args[2].value
    return None


def python_of(source: str) -> str:
    """A cell as plain Python: ``%matplotlib inline``, ``%%time`` or ``!ls`` become calls of
    ``get_ipython()``, as in the kernel (the runner's ``get_ipython()`` does nothing with them
    but run the body of a timing cell magic)."""
    try:
        return _IPYTHON.transform_cell(source)
    except Exception:  # not IPython's syntax either: the runner reports the SyntaxError
        return source


def static_findings(source: str, forbidden: tuple[str, ...] = FORBIDDEN) -> list[list[str]]:
    """What a cell's code imports of the forbidden modules: import statements, and calls of
    ``__import__`` or ``importlib.import_module`` on a name written out. Words in strings,
    docstrings and comments are not uses (the runner sees every import that really runs)."""
    found = []
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return found
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            names = [node.module]
        elif isinstance(node, ast.Call) and _callee(node.func) in IMPORTERS and node.args:
            first = node.args[0]
            if isinstance(first, ast.Constant) and isinstance(first.value, str):
                names = [first.value]
        for name in names:
            top = name.split(".")[0]
            if top in forbidden:
                kind = "reference" if top in REFERENCE else "grader"
                found.append([kind, f"the code names {name}"])
    return found


# -- verdicts -----------------------------------------------------------------------------------


@dataclass
class Verdict:
    grade_id: str
    name: str
    part: str
    passed: bool
    message: str = ""
    unanswered: bool = False  # the function is still the stub (PartResult.unanswered)


@dataclass
class Judgement:
    """Every graded cell's verdict, and what the judge found, for one notebook."""

    verdicts: dict[str, Verdict] = field(default_factory=dict)
    findings: list[tuple[str, str, str]] = field(default_factory=list)  # (where, kind, text)
    notes: list[str] = field(default_factory=list)


def judge(
    nb,
    student: str,
    assignment: str,
    *,
    exercises: Mapping[str, Exercise],
    secret: str | None = None,
    forbidden: tuple[str, ...] = FORBIDDEN,
    budget: Budget = DEFAULT_BUDGET,
    on_failure: Callable[[], object] | None = None,
) -> Judgement:
    """Judge every graded cell of the notebook ``nb`` (an nbformat notebook) whose check names
    one of ``exercises`` (the registry, by function name; other test cells are left alone),
    within ``budget``; ``on_failure`` is called once, at the first test failed by a function
    that is not the stub."""
    cells, owners = _code_cells(nb)
    session = Session(cells, forbidden, budget)
    result = Judgement()
    warning = sandbox.sandbox_warning()
    if warning:
        result.notes.append(warning)
    for label, source in cells:
        for kind, text in static_findings(source, forbidden):
            session.add_finding((label, kind, text))
    try:
        for cell in filter(nbcells.is_test, nb.cells):
            target = check_call(cell.source)
            if target is None or target[0] not in exercises:
                continue
            name, part = target
            seed = (
                graded_seed(secret, student, assignment, name, part)
                if secret and part in SECRET_PARTS
                else None
            )
            grade_id = nbcells.grade_id(cell)
            verdict = _verdict(grade_id, exercises[name], RemoteFunction(session, name), part, seed)
            result.verdicts[grade_id] = verdict
            if on_failure is not None and not (verdict.passed or verdict.unanswered):
                on_failure()
                on_failure = None
    finally:
        session.close()
    result.findings = session.findings
    for label, why in session.skipped.items():
        result.findings.append((label, "crash", f"{why} (this cell was left out)"))
    for name, why in session.dead.items():
        result.findings.append((name, "crash", why))
    if session.exhausted:
        result.findings.append(("notebook", "budget", session.exhausted))
    if session.dropped:
        result.notes.append(f"{session.dropped} more findings were not kept")
    _zero_forbidden(result, owners)
    return result


def _verdict(grade_id: str, exercise: Exercise, student, part: str, seed: int | None) -> Verdict:
    try:
        outcome = check_part(exercise, student, part, seed)
    except Exception as exc:  # a value no check could read costs its function, not the notebook
        return Verdict(
            grade_id,
            exercise.name,
            part,
            False,
            f"{exercise.name}: the judge could not grade the {part} cases with what your "
            f"function returned ({type(exc).__name__}: {str(exc)[:200]}), so they score 0.",
        )
    return Verdict(
        grade_id, exercise.name, part, outcome.passed, outcome.message, outcome.unanswered
    )


def _callee(func: ast.expr) -> str | None:
    """The name a call calls: ``f`` of ``f(...)`` and of ``m.f(...)``."""
    if isinstance(func, ast.Name):
        return func.id
    return func.attr if isinstance(func, ast.Attribute) else None


def _code_cells(nb) -> tuple[list[tuple[str, str]], dict[str, str | None]]:
    """The notebook's code cells but its tests, as (label, source), and the function each
    solution cell belongs to, by label (None for a cell of the student's own)."""
    cells, owners = [], {}
    for index, cell in enumerate(nb.cells):
        if cell.cell_type != "code" or nbcells.is_test(cell):
            continue
        label = nbcells.label(cell, index)
        cells.append((label, python_of(cell.source)))
        owners[label] = label.removesuffix("-solution") if label.endswith("-solution") else None
    return cells, owners


def _zero_forbidden(result: Judgement, owners: dict[str, str | None]) -> None:
    """A function whose code, or whose notebook's other cells, use the reference or touch the
    grader scores 0."""
    blamed: dict[str, list[str]] = {}
    functions = {v.name for v in result.verdicts.values()}
    for where, kind, text in result.findings:
        if kind not in ("reference", "grader"):
            continue
        if where in functions:
            targets = [where]
        elif owners.get(where):
            targets = [owners[where]]
        else:  # a cell of the student's own: it serves every function of the notebook
            targets = sorted(functions)
        for name in targets:
            blamed.setdefault(name, []).append(f"{where}: {text}")
    for verdict in result.verdicts.values():
        if verdict.name in blamed:
            uses = "; ".join(dict.fromkeys(blamed[verdict.name]))
            verdict.passed = False
            verdict.message = (
                f"{verdict.name} scores 0: graded code may not use "
                f"{', '.join(REFERENCE)} or the grader, and this notebook does "
                f"({uses})."
            )
