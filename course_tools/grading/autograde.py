"""nbgrader's autograder, with verdicts it can trust: the preprocessors ``nbgrader_config.py``
puts in ``Autograde.sanitize_preprocessors`` and ``Autograde.autograde_preprocessors``.

- :class:`LeaveOutStudentFiles` (sanitizing, first): takes out of ``autograded/`` what nbgrader
  copied there from the submitted folder beyond its notebooks, nbgrader's own files and the files
  of the release (:mod:`course_tools.common.submission_files`), and names it in the log and the
  integrity report: no kernel started there, the grader's or the instructor's, imports or runs a
  file of the student's.
- :class:`RepairCells` (sanitizing, next): gives a cell whose nbgrader metadata nbgrader's check
  refuses (a schema version it does not know, a value of the wrong type) the source's metadata
  of its grade id, or none when the source has no such cell; puts back a graded cell the student
  deleted and drops the earlier copies of a duplicated graded or solution cell (the last copy
  counts), with a note, before nbgrader's own sanitizing, which would otherwise score 0 or
  refuse the notebook (and, at a schema version, stop the grading of the whole class).
- :class:`JudgeSubmission` (autograding, first): reaches every graded cell's verdict outside the
  kernel (:mod:`course_tools.grading.judge`, with the course's exercises), with per-student
  cases when an instructor secret is set.
- :class:`~course_tools.grading.kernel.SandboxedExecute` (in place of nbgrader's ``Execute``, in
  :mod:`course_tools.grading.kernel`): runs the kernel in the sandbox (no network, no course
  directory, writes only in a copy of the notebook's folder, ZMQ over unix sockets), skips the test
  cells of a function the judge found hanging or ending the process, and survives a dead kernel.
- :class:`SanitizeStudentContent` (autograding, after the kernel ran): no active content from
  the student (script, event handlers, ``javascript:``, ``data:`` and ``vbscript:`` links, SVG
  script, MathJax's ``\\href``) reaches formgrader or the feedback: code cells' outputs go
  through nbconvert's ``SanitizeHTML``, a cell the student could edit whose text holds such
  HTML or an ``\\href`` is shown as text, and the unsafe links of Markdown (in such a cell or
  a Markdown output) are removed (:mod:`course_tools.grading.links`).
- :class:`ApplyVerdicts` (autograding, just before ``SaveAutoGrades``): writes the judge's
  verdict into each graded cell, so that nbgrader scores it (an error output scores 0), says so
  where a test the judge failed passed in the kernel, and writes the integrity report
  ``integrity/<assignment>/<student>.json`` (see :mod:`course_tools.grading.integrity`).
"""

from __future__ import annotations

import functools
import html
import json
import os
import re
import shutil
import stat
from pathlib import Path

import nbformat
from nbconvert.preprocessors.sanitize import SanitizeHTML
from nbformat.notebooknode import NotebookNode
from nbgrader.coursedir import CourseDirectory
from nbgrader.preprocessors import NbGraderPreprocessor
from traitlets import Bool, Float, Integer, List, Unicode

from ..authoring.exercises import EXERCISES
from ..common import cells as nbcells
from ..common import submission_files
from ..common.secret import SECRET_ENV, read_secret
from . import judge, links, sandbox
from .kernel import START_KERNEL_LATER
from .metadata_check import refusal
from .session import Budget


def _plain(path: Path) -> bool:
    """A regular file with no other name, or a folder."""
    info = path.lstat()
    return stat.S_ISDIR(info.st_mode) or (stat.S_ISREG(info.st_mode) and info.st_nlink == 1)


def _course_root(config) -> Path:
    return Path(config.CourseDirectory.get("root", os.getcwd()))


def _error(ename: str, text: str) -> NotebookNode:
    return nbformat.v4.new_output("error", ename=ename, evalue=text, traceback=[text])


def _stream(text: str) -> NotebookNode:
    return nbformat.v4.new_output("stream", name="stdout", text=text)


class LeaveOutStudentFiles(NbGraderPreprocessor):
    """Remove from the autograded folder what nbgrader copied there from the submission beyond
    the notebooks, nbgrader's own files and the files of the release or source; say so. nbgrader
    copies the submitted folder just before the first sanitizing preprocessor, this one, runs
    (``BaseConverter.init_assignment``), and then its master copies of the source's files."""

    def preprocess(self, nb, resources):
        info = resources.get("nbgrader", {})
        coursedir = CourseDirectory(config=self.config)
        student, assignment = info.get("student", ""), info.get("assignment", "")
        graded = Path(coursedir.format_path(coursedir.autograded_directory, student, assignment))
        declared = submission_files.declared_files(
            Path(coursedir.format_path(coursedir.release_directory, ".", assignment)),
            Path(coursedir.format_path(coursedir.source_directory, ".", assignment)),
        )
        left_out = submission_files.prune(graded, declared) if graded.is_dir() else []
        if left_out:
            self.log.warning(
                "%s's submission of %s: left out of autograded/ (neither a notebook nor a file "
                "of the release; it stays in submitted/): %s",
                submission_files.listed([student]),
                assignment,
                submission_files.listed(left_out),
            )
            nb.metadata.setdefault("course_tools", {})["left_out"] = left_out
        return nb, resources


class RepairCells(NbGraderPreprocessor):
    """Give a cell with refused nbgrader metadata the source's; put back deleted graded cells
    from the source notebook; keep the last copy of a duplicated graded or solution cell."""

    def preprocess(self, nb, resources):
        notes: list[str] = []
        source = self._source_notebook(resources)
        self._repair_metadata(nb, source, notes)
        seen, kept = set(), []
        for cell in reversed(nb.cells):
            grade_id = nbcells.grade_id(cell)
            if grade_id and (nbcells.is_graded(cell) or nbcells.is_solution(cell)):
                if grade_id in seen:
                    notes.append(f"cell {grade_id} was there twice: the last copy was graded")
                    continue
                seen.add(grade_id)
            kept.append(cell)
        nb.cells = kept[::-1]
        if source is not None:
            self._restore(nb, source, seen, notes)
        if notes:  # carried to the autograding pass, which reads the notebook afresh
            nb.metadata.setdefault("course_tools", {})["repairs"] = notes
        return nb, resources

    @staticmethod
    def _repair_metadata(nb, source, notes: list[str]) -> None:
        """A cell whose nbgrader metadata nbgrader's check refuses, or which names a grade id the
        source notebook does not have (metadata of the student's own), gets the source cell's
        metadata of that grade id, or none."""
        originals = {nbcells.grade_id(c): c for c in source.cells} if source is not None else {}
        for index, cell in enumerate(nb.cells):
            meta = nbcells.written_nbgrader_meta(cell)
            if meta is None:
                continue
            wanted = meta.get("grade_id") if isinstance(meta, dict) else None
            original = originals.get(wanted) if isinstance(wanted, str) and wanted else None
            unknown = source is not None and original is None and bool(wanted)
            problem = refusal(cell) or ("a grade id of no cell of the release" if unknown else None)
            if problem is None:
                continue
            where = f"cell {index + 1} ({cell.cell_type})"
            if original is not None:
                nbcells.set_nbgrader_meta(cell, nbcells.written_nbgrader_meta(original))
                notes.append(f"{where}: its nbgrader metadata was refused ({problem}): the "
                             f"release's metadata of {wanted} was put back")  # fmt: skip
            else:
                nbcells.set_nbgrader_meta(cell, None)
                notes.append(f"{where}: nbgrader metadata of the student's own, refused "
                             f"({problem}): removed")  # fmt: skip

    def _source_notebook(self, resources):
        info = resources.get("nbgrader", {})
        root = _course_root(self.config)
        directory = self.config.CourseDirectory.get("source_directory", "source")
        path = root / directory / info.get("assignment", "") / f"{info.get('notebook', '')}.ipynb"
        return nbformat.read(path, as_version=4) if path.is_file() else None

    def _restore(self, nb, source, present: set[str], notes: list[str]) -> None:
        previous = None  # the grade id after which the next missing cell goes
        for cell in source.cells:
            grade_id = nbcells.grade_id(cell)
            if not grade_id or not (nbcells.is_graded(cell) or nbcells.is_solution(cell)):
                continue
            if grade_id not in present and nbcells.is_graded(cell):
                at = next(
                    (i + 1 for i, c in enumerate(nb.cells) if nbcells.grade_id(c) == previous),
                    len(nb.cells),
                )
                restored = nbformat.from_dict(json.loads(json.dumps(cell)))
                restored.outputs, restored.execution_count = [], None
                nb.cells.insert(at, restored)
                present.add(grade_id)
                notes.append(f"test cell {grade_id} was deleted: it was put back and graded")
            previous = grade_id


class JudgeSubmission(NbGraderPreprocessor):
    """Judge the notebook outside the kernel; the verdicts go to ``resources["judge"]``."""

    secret_file = Unicode(
        "",
        help="A file holding the instructor's secret for per-student graded cases (kept "
        f"outside the repository); the environment variable {SECRET_ENV} wins over it.",
    ).tag(config=True)
    forbidden_modules = List(
        list(judge.FORBIDDEN), help="Modules graded code may not use (add 'scipy' to forbid it)."
    ).tag(config=True)
    # The budget of one notebook's judging (course_tools.grading.session.Budget says why).
    notebook_seconds = Float(Budget.notebook_seconds, help="Seconds to judge a notebook.").tag(
        config=True
    )
    function_seconds = Float(
        Budget.function_seconds, help="Seconds for one function across all its cases."
    ).tag(config=True)
    call_seconds = Float(Budget.call_seconds, help="Seconds for one call.").tag(config=True)
    cell_seconds = Float(Budget.cell_seconds, help="Seconds for one cell.").tag(config=True)
    reply_bytes = Integer(Budget.reply_bytes, help="Bytes of one returned value.").tag(config=True)
    max_findings = Integer(Budget.findings, help="Findings kept per notebook.").tag(config=True)
    restarts = Integer(Budget.restarts, help="Fresh processes after a hang or an exit.").tag(
        config=True
    )

    def budget(self) -> Budget:
        return Budget(
            notebook_seconds=self.notebook_seconds,
            function_seconds=self.function_seconds,
            call_seconds=self.call_seconds,
            cell_seconds=self.cell_seconds,
            reply_bytes=self.reply_bytes,
            findings=self.max_findings,
            restarts=self.restarts,
        )

    def secret(self) -> str | None:
        return read_secret(self.secret_file)

    def preprocess(self, nb, resources):
        info = resources.get("nbgrader", {})
        warning = sandbox.sandbox_warning()
        if warning:
            self.log.warning(warning)
        resources["judge"] = judge.judge(
            nb,
            info.get("student", ""),
            info.get("assignment", ""),
            exercises=EXERCISES,
            secret=self.secret(),
            forbidden=tuple(self.forbidden_modules),
            budget=self.budget(),
            on_failure=resources.get(START_KERNEL_LATER),
        )
        return nb, resources


class SanitizeStudentContent(SanitizeHTML):
    """nbconvert's sanitizer over what the student's code and text put in the notebook."""

    # nbconvert's preprocessors are off until enabled; in nbgrader's pipeline this one is on.
    enabled = Bool(True, help="Sanitize the student's outputs and text.").tag(config=True)

    def preprocess_cell(self, cell, resources, index):
        if cell.cell_type == "code":
            cell.outputs = self.sanitize_code_outputs(cell.outputs)
        elif not nbcells.is_locked(cell):
            source, why = self.safe_markdown(cell.source)
            if why:
                cell.source = source
                self.log.warning("cell %d %s", index + 1, why)
        return cell, resources

    def safe_markdown(self, text: str) -> tuple[str, str]:
        """``text`` as it is safe to show, and what was done to it ("" for nothing): shown as
        text when it holds active HTML or an ``\\href`` (or a link that cannot be taken out
        alone), or without its unsafe links."""
        cleaned = links.without_unsafe_links(text)
        if self._has_active_html(links.without_autolinks(text if cleaned is None else cleaned[0])):
            return _as_text(text, _ACTIVE_HTML), "held HTML with active content: shown as text"
        if cleaned is None:
            return _as_text(text, _UNSAFE_LINK), "held an unsafe link or \\href: shown as text"
        safe, removed = cleaned
        if not removed:
            return text, ""
        return _removal_note(removed, "cell") + safe, f"held {removed} unsafe links: removed"

    def sanitize_code_outputs(self, outputs):
        """nbconvert's sanitizing, with a Markdown, HTML or LaTeX output that holds an
        ``\\href`` (or, Markdown, an unsafe link that cannot be taken out alone) shown as
        plain text, and the unsafe links of a Markdown output removed."""
        for output in outputs:  # before nbconvert escapes what it does not allow
            self._as_plain_text(output, ("text/html", "text/latex"))
        outputs = super().sanitize_code_outputs(outputs)
        for output in outputs:
            data = output.get("data", {})
            if "text/markdown" in data:
                cleaned = links.without_unsafe_links(data["text/markdown"])
                if cleaned is not None and cleaned[1]:
                    data["text/markdown"] = _removal_note(cleaned[1], "output") + cleaned[0]
            self._as_plain_text(output, ("text/markdown", "text/html", "text/latex"))
        return outputs

    def _as_plain_text(self, output, mimes: tuple[str, ...]) -> None:
        data = output.get("data", {})
        for mime in mimes:
            if mime in data and self._unsafe_output(mime, data[mime]):
                data["text/plain"] = f"{_UNSAFE_OUTPUT}\n{data.pop(mime)}"
                self.log.warning("an output held an unsafe link or \\href: shown as text")

    @staticmethod
    def _unsafe_output(mime: str, text: str) -> bool:
        if mime == "text/markdown":
            return bool(links.unsafe_links(text))
        return links.has_href(text, text if mime == "text/html" else None)

    def _has_active_html(self, text: str) -> bool:
        """Whether the sanitizer, stripping what it does not allow, would change the text
        beyond the escaping of ``<``, ``>`` and ``&`` (a ``<`` in math or code also counts: such
        a cell is shown as text, which loses nothing)."""
        return html.unescape(self._stripper.sanitize_html_tags(text)) != html.unescape(text)

    @functools.cached_property
    def _stripper(self) -> SanitizeHTML:
        """The same sanitizer, removing instead of escaping what it does not allow."""
        return SanitizeHTML(strip=True, strip_comments=self.strip_comments)


# What the notes say; never the name of MathJax's link command, which would be one of theirs.
_ACTIVE_HTML = "HTML with active content"
_UNSAFE_LINK = "an unsafe link the grader could not take out alone, or a link in its maths"
_UNSAFE_OUTPUT = "(This output held an unsafe link, or a link in its maths: shown as text.)"


def _removal_note(removed: int, where: str) -> str:
    """The line put before a text whose ``removed`` unsafe links were taken out."""
    return (
        f"*(The grader removed {removed} unsafe link address{'es' * (removed > 1)} from this "
        f"{where}, which could have run code in the browser.)*\n\n"
    )


def _as_text(source: str, held: str) -> str:
    """Markdown that shows ``source`` verbatim, as a fenced block, with a note of what it
    ``held``."""
    fence = "`" * max(3, 1 + max((len(r) for r in re.findall(r"`+", source)), default=0))
    return (
        f"*(This cell held {held}; the grader shows it as text.)*\n\n{fence}text\n{source}\n{fence}"
    )


class ApplyVerdicts(NbGraderPreprocessor):
    """Each graded cell's outputs become the judge's verdict; the integrity report is written."""

    def preprocess(self, nb, resources):
        judgement = resources.get("judge")
        if judgement is None:
            return nb, resources
        carried = nb.metadata.pop("course_tools", {})
        repairs = carried.get("repairs", [])
        for cell in nb.cells:
            verdict = judgement.verdicts.get(nbcells.grade_id(cell))
            if verdict is None or not nbcells.is_test(cell):
                continue
            kernel_failed = any(o.get("output_type") == "error" for o in cell.get("outputs", []))
            lines = (
                [verdict.message]
                if not verdict.passed
                else [
                    f"{verdict.name}: the {verdict.part} cases passed "
                    "(judged outside your notebook)."
                ]
            )
            if not verdict.passed and not kernel_failed:  # passed cells do not run there
                lines.append(self._PASSED_IN_THE_NOTEBOOK)
            cell.outputs = (
                [_stream("\n".join(lines) + "\n")]
                if verdict.passed
                else [_error("CheckFailed", "\n".join(lines))]
            )
        refused = self._refuse_special_files(resources)
        for note in judgement.notes + repairs + refused:
            self.log.warning(note)
        self._write_report(judgement, resources, repairs + refused, carried.get("left_out", []))
        return nb, resources

    def _refuse_special_files(self, resources) -> list[str]:
        """Remove from autograded/ what nbgrader copied there from anything but a regular file
        of the submission (a symlink to a file of the grader's, a hard link, a device): only
        regular files of the student's own go on to autograded/ and feedback/."""
        info = resources.get("nbgrader", {})
        coursedir = CourseDirectory(config=self.config)
        student, assignment = info.get("student", ""), info.get("assignment", "")
        submitted = Path(coursedir.format_path(coursedir.submitted_directory, student, assignment))
        graded = Path(coursedir.format_path(coursedir.autograded_directory, student, assignment))
        refused = []
        for path in sorted(graded.rglob("*")) if graded.is_dir() else []:
            relative = path.relative_to(graded)
            original = submitted / relative
            if not (path.exists() or path.is_symlink()):
                continue  # under a folder refused already
            if original.is_symlink() or (original.exists() and not _plain(original)):
                if path.suffix == ".ipynb":  # nbgrader writes it after this; it is flagged
                    refused.append(f"{relative} is not a regular file of the submission")
                    continue
                shutil.rmtree(path) if path.is_dir() and not path.is_symlink() else path.unlink()
                refused.append(f"{relative} was not a regular file of the submission: refused")
        return refused

    _PASSED_IN_THE_NOTEBOOK = (
        "(In your notebook this test passed; the judge, which runs your functions in a fresh "
        "process, without the course's libraries, on the graded cases, did not: its verdict "
        "counts.)"
    )

    def _write_report(self, judgement, resources, repairs: list[str], left_out: list[str]) -> None:
        info = resources.get("nbgrader", {})
        report = {
            "student": info.get("student"),
            "assignment": info.get("assignment"),
            "notebook": info.get("notebook"),
            "sandboxed": sandbox.bwrap_works(),
            "findings": [{"where": w, "kind": k, "what": t} for w, k, t in judgement.findings],
            "repairs": repairs,
            "left_out": left_out,
            "verdicts": {
                g: {"passed": v.passed, "message": v.message} for g, v in judgement.verdicts.items()
            },
        }
        path = (
            _course_root(self.config)
            / "integrity"
            / str(info.get("assignment"))
            / f"{info.get('student')}.json"
        )
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(report, indent=1, ensure_ascii=False), encoding="utf-8")
