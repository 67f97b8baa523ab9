"""Feedback HTML that reads offline: math rendered by a local MathJax, no instructor paths.

nbgrader's ``generate_feedback`` writes HTML that loads MathJax from a CDN (raw LaTeX on a
machine without internet) and keeps the tracebacks as the grading kernel printed them, with the
instructor's absolute paths (``/home/…/course/.venv/lib/python3.11/site-packages/numpy/…``).
:class:`OfflineFeedback`, listed in ``GenerateFeedback.preprocessors`` by ``nbgrader_config.py``,
copies the MathJax of the ``jupyter-server-mathjax`` package once into ``feedback/mathjax/``,
and shortens every absolute path in the outputs; the template ``templates/offline_feedback``
(nbgrader's own with another MathJax URL) points each page at that copy by a relative URL
(``feedback/<student>/<assignment>/*.html`` → ``../../mathjax/``).
"""

from __future__ import annotations

import os
import re
import shutil
import sys
from pathlib import Path

from nbconvert.exporters import HTMLExporter
from nbconvert.preprocessors import Preprocessor
from traitlets import Bool

MATHJAX_DIR = "mathjax"
# The feedback template: nbgrader's, whose page loads MathJax from ../../mathjax/ with the
# combined configuration that jupyter-server-mathjax ships (MathJax 2.7) and the Safe extension.
TEMPLATES = Path(__file__).parent / "templates"
TEMPLATE = "offline_feedback"
NBGRADER_TEMPLATES = str(
    Path(__import__("nbgrader").__file__).parent / "server_extensions" / "formgrader" / "templates"
)


def mathjax_source() -> Path:
    import jupyter_server_mathjax

    return Path(jupyter_server_mathjax.__file__).parent / "static"


def install_mathjax(feedback_root: Path) -> Path:
    """Copy MathJax into ``feedback_root/mathjax`` unless it is there already."""
    dest = Path(feedback_root) / MATHJAX_DIR
    if not (dest / "MathJax.js").exists():
        shutil.copytree(mathjax_source(), dest, dirs_exist_ok=True)
    return dest


def path_scrubber(course_root: Path):
    """A function that rewrites the absolute paths of this machine in a text."""
    prefixes = sorted(
        {str(Path(course_root).resolve()), str(Path(sys.prefix).resolve()), sys.prefix},
        key=len,
        reverse=True,
    )
    site = re.compile(r"(?:/[^\s/:'\"]+)+/(site-packages|dist-packages)/")
    home = os.path.expanduser("~")

    def scrub(text: str) -> str:
        text = site.sub(r"\1/", text)
        for prefix in prefixes:
            text = text.replace(prefix + os.sep, "").replace(prefix, ".")
        if home not in ("/", ""):
            text = text.replace(home, "~")
        return text

    return scrub


class OfflineFeedback(Preprocessor):
    """Local MathJax and no absolute paths in a feedback page (see the module's docstring)."""

    enabled = Bool(True).tag(config=True)  # nbconvert's preprocessors are off by default

    def preprocess(self, nb, resources):
        root = Path(self.config.CourseDirectory.get("root") or os.getcwd())
        feedback = self.config.CourseDirectory.get("feedback_directory") or "feedback"
        install_mathjax(root / feedback)
        scrub = path_scrubber(root)
        for cell in nb.cells:
            for out in cell.get("outputs", []):
                if out.output_type == "error":
                    out.traceback = [scrub(line) for line in out.traceback]
                    out.evalue = scrub(out.evalue)
                elif out.output_type == "stream":
                    out.text = scrub(out.text)
        return nb, resources


class OfflineFeedbackExporter(HTMLExporter):
    """The exporter of ``generate_feedback`` alone (``c.GenerateFeedback.exporter_class``): its
    template and template folders are set for this class in ``nbgrader_config.py``, so that
    formgrader's own pages, which export with nbconvert's ``HTMLExporter``, keep theirs."""
