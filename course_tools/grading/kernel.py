"""The student's kernel as nbgrader's autograder runs it: in the sandbox, as its own user id
when root grades, in a copy of the notebook's folder, within a wall-time budget for the notebook and
a size budget for its outputs (:class:`SandboxedExecute`, in place of nbgrader's ``Execute`` in
``nbgrader_config.py``). The kernel's cells decide nothing: the judge's verdicts do
(:mod:`course_tools.grading.autograde`)."""

from __future__ import annotations

import functools
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import nbformat
from jupyter_client.manager import AsyncKernelManager
from jupyter_core.utils import run_sync
from nbclient.exceptions import CellTimeoutError, DeadKernelError
from nbformat.notebooknode import NotebookNode
from nbgrader.preprocessors import Execute, NbGraderPreprocessor
from traitlets import Float, Integer

from ..common import cells as nbcells
from . import quiet_cells, sandbox
from .cgroup import MemoryGroup

#: Seconds a test cell may take in the kernel: its check runs in milliseconds, and the judge,
#: not the kernel, decides its score.
TEST_CELL_TIMEOUT = 10


def _error(ename: str, text: str) -> NotebookNode:
    return nbformat.v4.new_output("error", ename=ename, evalue=text, traceback=[text])


def _stream(text: str) -> NotebookNode:
    return nbformat.v4.new_output("stream", name="stdout", text=text)


#: The variables of the grader's environment a sandboxed kernel gets (not the secret).
#: NBGRADER_EXECUTION is how nbgrader tells a notebook that it is being graded.
KERNEL_ENV = (
    "NBGRADER_EXECUTION",
    "PATH",
    "LANG",
    "LC_ALL",
    "LC_CTYPE",
    "TERM",
    "JPY_SESSION_NAME",
    "OPENBLAS_CORETYPE",
    "OPENBLAS_L2_SIZE",
    "PYDEVD_DISABLE_FILE_VALIDATION",
)


class SandboxedKernelManager(AsyncKernelManager):
    """A kernel in the sandbox, talking ZMQ over unix sockets in a folder of its own (a new
    network namespace cannot reach the grader's loopback ports)."""

    _notebook_dir: str | None = None  # the folder the kernel works in a copy of
    _group: MemoryGroup | None = None  # the memory group of the kernel's process tree

    async def _async_pre_start_kernel(self, **kw):
        self._scratch = Path(tempfile.mkdtemp(prefix="kernel-"))
        self._ids = sandbox.sandbox_ids() if sandbox.bwrap_works() else None
        # The kernel works in a copy of the notebook's folder: nothing it does reaches
        # autograded/, where nbgrader writes the graded notebook.
        work = self._scratch / "work"
        # (a restart copies the notebook's folder again, not the last copy)
        self._notebook_dir = self._notebook_dir or kw.get("cwd") or "."
        skipped = sandbox.copy_regular_files(Path(self._notebook_dir), work)
        if skipped:
            self.log.warning("not given to the kernel (not regular files): %s", skipped)
        kw["cwd"] = str(work)
        self.transport = "ipc"
        self.connection_file = str(self._scratch / "kernel.json")
        self.ip = str(self._scratch / "ipc")
        env = kw.get("env") or dict(os.environ)
        kw["env"] = {k: env[k] for k in KERNEL_ENV if k in env} | {
            "HOME": str(self._scratch),
            "TMPDIR": str(self._scratch),
        }
        # The kernel's own streams are not the grader's: ipykernel copies what reaches its file
        # descriptors (os.write, C code) and sys.__stderr__ to the streams it started with, which
        # would be nbgrader's, the instructor's terminal (forged log lines, escape sequences).
        # The notebook's outputs get what a cell prints, as in any kernel.
        kw["stdout"] = kw["stderr"] = subprocess.DEVNULL
        return await super()._async_pre_start_kernel(**kw)

    def format_kernel_cmd(self, extra_arguments=None):
        # In its own process tree the kernel's parent looks like init (pid 1), which ipykernel
        # takes for "my parent died"; a parent handle of 1 turns that poll off, and bwrap's
        # --die-with-parent does its job. A graded run keeps no input history (IPython writes
        # it to an SQLite file in a thread, cell by cell).
        cmd = [
            *super().format_kernel_cmd(extra_arguments),
            "--IPKernelApp.parent_handle=1",
            "--HistoryManager.enabled=False",
        ]
        workdir = Path(self._launch_args["cwd"]).resolve()
        if self._ids is not None:  # the kernel, as its own user id, reads its connection
            os.chown(self.connection_file, *self._ids)
        if self._group is None:  # the memory of the kernel's whole tree
            self._group = MemoryGroup.create(2 * sandbox.MEMORY_LIMIT)
        return sandbox.kernel_command(cmd, workdir, self._scratch, self._ids, self._group)

    async def _async_cleanup_resources(self, restart=False):
        await super()._async_cleanup_resources(restart=restart)
        shutil.rmtree(getattr(self, "_scratch", ""), ignore_errors=True)
        if self._group is not None and not restart:
            self._group.remove()
            self._group = None


class SandboxedExecute(Execute):
    """nbgrader's Execute with the kernel in the sandbox; test cells the judge passed, or whose
    function it found hanging, ending the process or still the stub, are not run (its verdicts
    replace their outputs: :class:`~course_tools.grading.autograde.ApplyVerdicts`); a dead kernel
    ends execution, not the grading of the notebook; the notebook has a wall-time budget and its
    outputs a size budget (past it, a cell's outputs end with a note); the kernel is killed once
    done. Where the cells left to run show nothing (:func:`_runs_quietly`), no kernel runs."""

    notebook_seconds = Float(
        120.0, help="Seconds the kernel may take for the whole notebook; the rest is not run."
    ).tag(config=True)
    cell_output_bytes = Integer(
        64 * 1024, help="Bytes of output one cell keeps (text, HTML, images)."
    ).tag(config=True)
    notebook_output_bytes = Integer(
        2 * 1024**2, help="Bytes of output the whole notebook keeps."
    ).tag(config=True)

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("kernel_manager_class", SandboxedKernelManager)
        # Nothing the kernel does at exit is kept (its folder is a scratch copy): killed, not
        # asked to shut down and waited for (0.1-0.2 s of every notebook).
        kwargs.setdefault("shutdown_kernel", "immediate")
        super().__init__(*args, **kwargs)
        self.timeout_func = self._timeout

    def _timeout(self, cell) -> int | None:
        return TEST_CELL_TIMEOUT if nbcells.is_test(cell) else self.timeout

    def preprocess(self, nb, resources=None, km=None):
        self._dead = None
        self._started = time.monotonic()
        self._output_bytes: dict[int, int] = {}
        resources = {} if resources is None else resources
        self._skip = self._cells_to_skip(nb, resources)
        resources.pop(START_KERNEL_LATER, None)  # the judge is done with it
        started = _take_started_kernel(resources) if km is None else None
        if km is None and _runs_quietly(nb, self._skip, resources):  # nothing to show: no kernel
            if started is not None:
                _stop(started)
            for index, cell in enumerate(nb.cells):
                label = nbcells.label(cell, index)
                if cell.cell_type == "code" and label in self._skip:
                    cell.outputs = _not_run(self._skip[label])
            return nb, resources
        if started is None:
            return super().preprocess(nb, resources, km)
        try:  # nbclient leaves a kernel it was given running: this one is ours to stop
            return super().preprocess(nb, resources, started)
        finally:
            if self.km is not None:
                self._cleanup_kernel()

    def start_kernel(self, nb, resources) -> AsyncKernelManager:
        """Start the kernel that :meth:`preprocess` would start for ``nb``, as nbclient does
        (the kernel name, the notebook's folder, the session name, the extra arguments),
        without waiting for it to be ready."""
        name = self.kernel_name or nb.metadata.get("kernelspec", {}).get("name", "")
        km = self.kernel_manager_class(kernel_name=name, config=self.config)
        metadata = (resources or {}).get("metadata", {})
        kwargs = {"cwd": metadata.get("path") or None}
        if metadata.get("filename"):
            kwargs["env"] = {**os.environ, "JPY_SESSION_NAME": metadata["filename"]}
        run_sync(km.start_kernel)(extra_arguments=list(self.extra_arguments), **kwargs)
        return km

    def output(self, outs, msg, display_id, cell_index):
        """Keep an output while the cell's and the notebook's output budgets last; an error
        is always kept (it decides a cell's score), its text cut to the cell's budget."""
        if msg.get("msg_type") == "error":
            out = super().output(outs, msg, display_id, cell_index)
            if out is not None:
                out.evalue = out.evalue[: self.cell_output_bytes]
                out.traceback = _cut(out.traceback, self.cell_output_bytes)
            return out
        size = _size(msg.get("content", {}))
        used = self._output_bytes.get(cell_index, 0)
        total = sum(self._output_bytes.values())
        if used + size > self.cell_output_bytes or total + size > self.notebook_output_bytes:
            if used <= self.cell_output_bytes:  # the note, once per cell
                self._output_bytes[cell_index] = self.cell_output_bytes + 1
                outs.append(
                    _stream(
                        f"[output cut: a cell keeps {self.cell_output_bytes // 1024} KiB and "
                        f"a notebook {self.notebook_output_bytes // 1024} KiB of output]\n"
                    )
                )
            return None
        self._output_bytes[cell_index] = used + size
        return super().output(outs, msg, display_id, cell_index)

    @staticmethod
    def _cells_to_skip(nb, resources) -> dict[str, str | None]:
        """The cells not run, and why (None: the judge passed it, and its pass is the cell's
        output, ApplyVerdicts). The test cells the judge passed; what the kernel adds is the
        note where a test the judge failed passes in the student's notebook (0.2-0.4 s of a
        solved 1.7 notebook's grading). The cells of a function the judge found hanging or
        ending the process. The test cells of a function still the stub (every case raised
        NotImplementedError: the kernel can only say the same, at 10-20 ms a cell, all of a
        blank notebook's tests)."""
        judgement = resources.get("judge")
        if judgement is None:
            return {}
        # A finding's "where" is a function, a cell's grade id, or "cell N" (see judge.judge).
        dead = {where: why for where, kind, why in judgement.findings if kind == "crash"}
        skip = {}
        for index, cell in enumerate(nb.cells):
            label = nbcells.label(cell, index)
            verdict = judgement.verdicts.get(label)  # only test cells have one
            if verdict is not None and verdict.passed:
                skip[label] = None
            elif verdict is not None and verdict.name in dead:
                skip[label] = dead[verdict.name]
            elif label in dead:  # a cell that hangs or ends the process
                skip[label] = dead[label]
            elif verdict is not None and verdict.unanswered:
                skip[label] = f"{verdict.name} still raises NotImplementedError"
        return skip

    def preprocess_cell(self, cell, resources, index):
        label = nbcells.label(cell, index)
        if cell.cell_type == "code" and label in self._skip:
            cell.outputs = _not_run(self._skip[label])
            return cell, resources
        if cell.cell_type == "code" and time.monotonic() - self._started > self.notebook_seconds:
            self._dead = f"the notebook used the {self.notebook_seconds:g} s it may take to run"
        if cell.cell_type == "code" and self._dead:
            cell.outputs = [_error("NotRun", f"Not run: {self._dead}.")]
            return cell, resources
        try:
            return super().preprocess_cell(cell, resources, index)
        except DeadKernelError:
            self._dead = "your code ended the Python kernel in an earlier cell"
            cell.outputs = [_error("DeadKernel", "Your code ended the Python kernel here.")]
            return cell, resources
        except CellTimeoutError:  # the kernel is still busy with it: nothing more can run
            self._dead = "an earlier cell did not finish in time"
            cell.outputs = [_error("CellTimeoutError", "This cell did not finish in time.")]
            return cell, resources


def _not_run(why: str | None) -> list[NotebookNode]:
    """The outputs of a cell not run (:meth:`SandboxedExecute._cells_to_skip`)."""
    return [] if why is None else [_error("NotRun", f"Not run in the kernel: {why}.")]


def _runs_quietly(nb, skip, resources) -> bool:
    """Whether the code cells the kernel would run (those not in ``skip``) are no test cells
    and show nothing when run in the notebook's folder (:mod:`.quiet_cells`): a kernel would
    add nothing to the feedback. So a solved or a blank notebook of functions is graded with no
    kernel at all, 0.8 of the 2 core-seconds of a 1.7 notebook."""
    to_run = [
        cell
        for index, cell in enumerate(nb.cells)
        if cell.cell_type == "code" and nbcells.label(cell, index) not in skip
    ]
    if any(nbcells.is_test(cell) for cell in to_run):
        return False
    folder = (resources or {}).get("metadata", {}).get("path")
    return quiet_cells.shows_nothing(
        (cell.source for cell in to_run), Path(folder) if folder else None
    )


#: Where :class:`StartKernel` leaves the started kernel for :class:`SandboxedExecute`.
STARTED_KERNEL = "course_tools_started_kernel"
#: Where :class:`StartKernel` leaves, for a notebook whose cells show nothing, what starts its
#: kernel: ``JudgeSubmission`` calls it at the first test the judge fails.
START_KERNEL_LATER = "course_tools_start_kernel_later"
#: The kernel started and not yet taken: stopped when the next is started (a notebook whose
#: pipeline stopped between the two, on a grader's error, leaves no kernel running).
_waiting: list[AsyncKernelManager] = []


class StartKernel(NbGraderPreprocessor):
    """Start the notebook's sandboxed kernel before the judge runs: it boots (0.5-0.7 s of
    Python imports, in its own process) while the judge works, and :class:`SandboxedExecute`
    runs the notebook on it. Listed before ``JudgeSubmission`` in ``nbgrader_config.py``. Where
    the student's cells show nothing when run, only a test the judge fails needs a kernel (to
    say whether it passes in the notebook): the kernel is started at the first such test, while
    the judge goes on with the others."""

    def preprocess(self, nb, resources):
        _stop_waiting()
        tests = {nbcells.label(c, i) for i, c in enumerate(nb.cells) if nbcells.is_test(c)}
        if _runs_quietly(nb, tests, resources):  # a kernel only if a test fails
            resources[START_KERNEL_LATER] = functools.partial(self._start, nb, resources)
        else:
            self._start(nb, resources)
        return nb, resources

    def _start(self, nb, resources) -> None:
        executor = SandboxedExecute(config=self.config)
        km = executor.start_kernel(nb, resources)
        _waiting.append(km)
        resources[STARTED_KERNEL] = km


def _take_started_kernel(resources) -> AsyncKernelManager | None:
    """The kernel :class:`StartKernel` started for this notebook, if it is still alive."""
    km = resources.pop(STARTED_KERNEL, None)
    if km is None:
        return None
    if km in _waiting:
        _waiting.remove(km)
    if run_sync(km.is_alive)():
        return km
    _stop(km)
    return None


def _stop_waiting() -> None:
    while _waiting:
        _stop(_waiting.pop())


def _stop(km: AsyncKernelManager) -> None:
    try:
        run_sync(km.shutdown_kernel)(now=True)
    except RuntimeError:  # no kernel running any more
        run_sync(km.cleanup_resources)()


def _size(content: dict) -> int:
    """Bytes of an output message's text or data."""
    if "text" in content:
        return len(str(content["text"]))
    return sum(len(str(v)) for v in (content.get("data") or {}).values())


def _cut(lines: list[str], limit: int) -> list[str]:
    """The first lines of a traceback that fit in ``limit`` characters."""
    kept, used = [], 0
    for line in lines:
        if used + len(line) > limit:
            kept.append("[traceback cut]")
            break
        kept.append(line)
        used += len(line)
    return kept
