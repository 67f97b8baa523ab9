"""An honest Validate: the button runs the self-check; ``nbgrader validate`` says what ran.

nbgrader's Validate runs only the tests a student's copy contains, the visible ones, and then
says "Success! Your notebook passes all the tests." although the hidden tests may still fail.

- The JupyterLab button. This Jupyter server extension serves the two URLs the button calls
  (``/nbgrader_version`` and ``/assignments/validate``, in place of nbgrader's
  ``validate_assignment`` extension, which the course's Jupyter configurations switch off). Validate
  first makes nbgrader's own static checks (a test cell edited or changed in type), then grades the
  saved notebook with the self-check, hidden tests included, as the grader will (``python -m
  course_tools.student.selfcheck --json``, one process per Validate: grading changes the working
  directory and the environment of its process, and runs nbgrader's converters, which have no place
  inside the Jupyter server). The button's dialog then lists each test cell that lost points, with
  its points and the failure message; its "Success!" appears only at full marks on the hidden tests
  too.
- The command line. :func:`install_honest_cli`, called from ``nbgrader_config.py``, makes
  ``nbgrader validate`` say that the visible tests passed and how to self-check, instead of
  claiming that all tests did.

In a class (the hub: no course directory, and nothing of the grading side in the student's
Python), Validate is :func:`validate_visible`: nbgrader's static checks, every test cell of the
release still there, and the notebook run in a kernel of its own with its visible tests, the
worked examples. It shows what those tests say and no hidden case (there is none to show);
``nbgrader validate`` says so (:data:`CLASS_HINT`).
"""

from __future__ import annotations

import asyncio
import html
import io
import json
import subprocess
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbgrader import utils

from ..checking.example_data import FILE
from ..common import cells as nbcells
from ..common.scratch import CellResult, GradingError, NotebookResult, find_course_root

NBGRADER_SUCCESS = "Success! Your notebook passes all the tests.\n"
SELF_CHECK_HINT = (
    "Only the visible tests (the worked examples) ran; the hidden tests that grade the "
    "notebook did not. Grade your saved notebook with the hidden tests too:\n"
    "    make check NB={path}\n"
    "or: python -m course_tools.student.selfcheck {path}\n"
    "(the Validate button in JupyterLab runs that self-check).\n"
)


CLASS_HINT = (
    "Only the visible tests (the worked examples) ran, and every test cell is in place. The "
    "hidden tests run when your notebook is graded; nothing before then shows them.\n"
)
#: How long a cell may run when Validate runs a notebook in a class.
CELL_SECONDS = 60


def _points(score: float, max_score: float) -> str:
    return f"{score:g} / {max_score:g} point{'' if max_score == 1 else 's'}"


def selfcheck_process(notebook: Path, course_root: Path) -> NotebookResult:
    """The self-check of ``notebook``, run as
    ``python -m course_tools.student.selfcheck --json``."""
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "course_tools.student.selfcheck",
            "--json",
            "--course",
            str(course_root),
        ]
        + [str(notebook)],
        cwd=course_root,
        capture_output=True,
        text=True,
        check=False,
    )
    if proc.returncode not in (0, 1):
        prefix = "selfcheck: cannot grade this notebook: "
        said = proc.stderr.strip()
        said = said[said.find(prefix) + len(prefix) :] if prefix in said else said[-3000:]
        raise GradingError(said or f"the self-check stopped (exit status {proc.returncode})")
    try:
        data = json.loads(proc.stdout)
        cells = [CellResult(**c) for c in data.pop("cells")]
        return NotebookResult(**data, cells=cells)
    except (ValueError, TypeError, KeyError) as exc:
        raise GradingError(
            f"the self-check's answer is unreadable ({exc}): {proc.stdout[-500:]}"
        ) from None


def validate(notebook: Path, course_root: Path) -> dict:
    """What the Validate button shows for ``notebook``, in the reply format nbgrader's uses.

    ``{"success": True, "value": {}}`` shows "Success!"; ``value`` with ``changed``,
    ``type_changed`` or ``failed`` lists those cells; ``success: False`` shows ``value`` as an
    error.
    """
    nb = nbformat.read(notebook, as_version=4)
    if not any(nbcells.is_graded(c) for c in nb.cells):
        return {
            "success": False,
            "value": f"{notebook.name} has no tests: Validate checks the exercise notebooks "
            "(under exercises/ in your workspace).",
        }
    static = static_checks(nb)
    if static is not None:
        return static
    try:
        result = selfcheck_process(notebook, course_root)
    except GradingError as exc:
        return {"success": False, "value": f"The self-check could not grade {notebook.name}: {exc}"}
    if result.score == result.max_score:
        return {"success": True, "value": {}}
    sources = {nbcells.grade_id(c): c.source.strip() for c in nb.cells if nbcells.is_graded(c)}
    failed = []
    for cell in result.cells:
        if cell.score < cell.max_score:
            source = (
                f"{sources.get(cell.grade_id, cell.grade_id)}\n"
                f"-> {cell.grade_id}: {_points(cell.score, cell.max_score)} (self-check with "
                f"the hidden tests: {_points(result.score, result.max_score)} for the notebook)"
            )
            failed.append(_failure(source, cell.message or "no message"))
    return {"success": True, "value": {"failed": failed}}


def static_checks(nb) -> dict | None:
    """nbgrader's own checks that need no run: a cell's type changed, a test cell edited (the
    reply that lists them), or None."""
    type_changed = [
        c
        for c in nb.cells
        if (nbcells.is_graded(c) or nbcells.is_solution(c) or nbcells.is_locked(c))
        and nbcells.nbgrader_meta(c).get("cell_type", c.cell_type) != c.cell_type
    ]
    if type_changed:
        return {
            "success": True,
            "value": {
                "type_changed": [
                    {
                        "source": c.source.strip(),
                        "old_type": c.cell_type,
                        "new_type": nbcells.nbgrader_meta(c)["cell_type"],
                    }
                    for c in type_changed
                ]
            },
        }
    changed = [
        c
        for c in nb.cells
        if nbcells.is_locked(c)
        and "checksum" in nbcells.nbgrader_meta(c)
        and nbcells.nbgrader_meta(c)["checksum"] != utils.compute_checksum(c)
    ]
    if changed:
        return {
            "success": True,
            "value": {"changed": [{"source": c.source.strip()} for c in changed]},
        }
    return None


def _failure(source: str, message: str) -> dict:
    return {"source": source, "error": html.escape(message), "raw_error": message}


def validate_visible(notebook: Path) -> dict:
    """What the Validate button shows in a class: nbgrader's static checks, the test cells the
    release had (:data:`~course_tools.checking.example_data.FILE` lists them), then the
    notebook run in a kernel of its own, in its folder, with the failing visible tests listed."""
    nb = nbformat.read(notebook, as_version=4)
    static = static_checks(nb)
    if static is not None:
        return static
    try:
        tests = json.loads((notebook.parent / FILE).read_text(encoding="utf-8"))["tests"]
    except (OSError, ValueError, KeyError, TypeError):
        return {
            "success": False,
            "value": f"{notebook.name} has no {FILE} beside it: Validate checks the notebooks of "
            "a fetched assignment, in the folder they were fetched into.",
        }
    present = {nbcells.grade_id(c) for c in nb.cells if nbcells.is_graded(c)}
    missing = [
        _failure(f"(the test cell {g})", f"The test cell {g} is missing: copy it back from the "
                 "release (fetch the assignment again into another folder); it is graded.")
        for g in tests if g not in present
    ]  # fmt: skip
    if missing:
        return {"success": True, "value": {"failed": missing}}
    client = NotebookClient(
        nb,
        timeout=CELL_SECONDS,
        kernel_name="python3",
        allow_errors=True,
        resources={"metadata": {"path": str(notebook.parent)}},
    )
    client.execute()
    failed = [
        _failure(c.source.strip(), _error_text(c))
        for c in nb.cells
        if nbcells.is_graded(c) and any(o.get("output_type") == "error" for o in c.outputs)
    ]
    return {"success": True, "value": {"failed": failed} if failed else {}}


def _error_text(cell) -> str:
    """A cell's error, as its message (a check's explains itself), without a traceback."""
    error = next(o for o in cell.outputs if o.get("output_type") == "error")
    return f"{error.get('ename', 'Error')}: {error.get('evalue', '')}"


def install_honest_cli(hint: str = SELF_CHECK_HINT) -> None:
    """Make ``nbgrader validate`` say that only the visible tests ran, and how to self-check
    (in a class: :data:`CLASS_HINT`)."""
    from nbgrader.validator import Validator

    Validator.course_tools_hint = hint
    if getattr(Validator, "course_tools_honest", False):
        return
    validate_and_print = Validator.validate_and_print

    def honest(self, filename):
        stream, self.stream = self.stream, io.StringIO()
        try:
            validate_and_print(self, filename)
        finally:
            said, self.stream = self.stream.getvalue(), stream
        visible = "The visible tests pass. " + Validator.course_tools_hint.format(path=filename)
        stream.write(said.replace(NBGRADER_SUCCESS, visible))

    Validator.validate_and_print = honest
    Validator.course_tools_honest = True


# -- the Jupyter server extension ---------------------------------------------------------------


def _jupyter_server_extension_points():
    return [{"module": "course_tools.student.lab_validate"}]


def _load_jupyter_server_extension(server_app):
    from jupyter_server.base.handlers import JupyterHandler
    from jupyter_server.utils import url_path_join
    from nbgrader.server_extensions.validate_assignment.handlers import NbGraderVersionHandler
    from tornado import web

    root_dir = Path(server_app.root_dir).resolve()
    # Self-study: the server runs in the course directory (course_tools.student.workspace starts
    # it there). A class: no course directory, only the visible tests.
    try:
        course_root = find_course_root(Path.cwd())
    except GradingError:
        course_root = None

    class ValidateHandler(JupyterHandler):
        @web.authenticated
        async def post(self):
            path = self.get_argument("path", None) or (self.get_json_body() or {}).get("path")
            if not path:
                raise web.HTTPError(400, "no path given")
            target = (root_dir / path).resolve()
            if not target.is_relative_to(root_dir) or not target.is_file():
                raise web.HTTPError(403, "not a notebook of this server")
            if course_root is None:
                reply = await asyncio.to_thread(validate_visible, target)
            else:
                reply = await asyncio.to_thread(validate, target, course_root)
            self.finish(json.dumps(reply))

    base = server_app.web_app.settings["base_url"]
    server_app.web_app.add_handlers(
        ".*$",
        [
            (url_path_join(base, "assignments/validate"), ValidateHandler),
            (url_path_join(base, "nbgrader_version"), NbGraderVersionHandler),
        ],
    )
    server_app.log.info(
        "course_tools.student.lab_validate: Validate runs %s",
        "the self-check" if course_root else "the visible tests (a class: no course directory)",
    )
