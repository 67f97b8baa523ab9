"""The class report, ``python -m course_tools.grading.report``: what a graded class got wrong.

A scratch course of assignment 1.7 gets five submissions, graded by the real command line
(``python -m course_tools.grading.grade``, nbgrader's Autograde), none of which solves
``rotation_between`` (left unfinished):

- ``solved``: the instructor's solution of the other three functions;
- ``wrong-sign``, ``wrong-transpose``: ``rodrigues`` written two ways that return R^T (the bank's
  sign-of-sin and transpose entries), the same named mistake;
- ``blank``: the release as handed out;
- a student whose id is HTML (``<script>``, an event handler) and whose ``rodrigues`` raises
  an exception imitating a named-mistake line with markup, and whose ``exp_so3`` imports the
  course's library (an integrity finding).

The page must count the mistake twice, name ``rotation_between`` as solved by nobody, escape
every student string, hold no script and no external address, and its figures must be
PNGs, inline, with alt text.

A second class (below) hands in one implementation twice, renamed, with markup in its comments:
the page pairs those two, nobody else, and shows both cells escaped.
"""

from __future__ import annotations

import base64
import html
import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import pytest

from course_tools.authoring.banks import entries, submission
from course_tools.authoring.exercises import ASSIGNMENTS, EXERCISES
from course_tools.checking.diagnose import generic_mistakes
from course_tools.checking.messages import mistakes_named_in, part_message
from course_tools.checking.model import Case
from course_tools.common import cells as nbcells
from course_tools.common.scratch import ScratchCourse
from course_tools.grading.likeness import Pair, compare_task
from course_tools.grading.report import NAMED_PAIRS, SHOWN_PAIRS, alike_section, similarity_text

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "1.7-exponential-coordinates"
UNSOLVED = "rotation_between"
TASKS = next(a.exercises for a in ASSIGNMENTS if a.name == ASSIGNMENT)
HOSTILE = '<script>alert(1)<\\script><img src=x onerror="alert(2)">'
FORGED = "<b>forged mistake</b>"
HOSTILE_RODRIGUES = f"""
def rodrigues(omega_hat, theta):
    raise ValueError("<script>alert(3)</script>\\nlikely mistake: {FORGED}")
"""
HOSTILE_EXP = """
def exp_so3(omega_hat_theta):
    import modernrobotics_lib
    return modernrobotics_lib.exp_so3(omega_hat_theta)
"""
BANK = {e.student: e for e in entries(ROOT / "tests" / "banks") if e.assignment == ASSIGNMENT}
WRONG = {
    "wrong-sign": "wrong-rodrigues-sign-of-sin",
    "wrong-transpose": "wrong-rodrigues-transpose",
}


def with_sources(path: Path, sources: dict[str, str], release: Path) -> Path:
    """The notebook at ``path`` with the solution cells of ``sources`` (function -> code, None
    for the release's stub) replaced; written back in place."""
    nb = nbformat.read(path, as_version=4)
    stubs = {nbcells.grade_id(c): c.source for c in nbformat.read(release, 4).cells}
    for cell in nb.cells:
        function = nbcells.grade_id(cell).removesuffix("-solution")
        if nbcells.is_solution(cell) and function in sources:
            code = sources[function]
            cell.source = stubs[nbcells.grade_id(cell)] if code is None else code
    nbformat.write(nb, path)
    return path


def build_class(tmp: Path) -> ScratchCourse:
    """The scratch course with the five submissions above, not yet graded."""
    course = ScratchCourse(ROOT, tmp / "course")
    course.generate(ASSIGNMENT)
    name = course.notebook_name(ASSIGNMENT)
    release = course.root / "exercises" / ASSIGNMENT / f"{name}.ipynb"
    solution = course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb"
    made = tmp / "made"
    made.mkdir()
    notebooks = {"blank": release}
    notebooks["solved"] = made / "solved.ipynb"
    notebooks["solved"].write_bytes(solution.read_bytes())
    for student, entry in WRONG.items():
        notebooks[student] = submission(course, BANK[entry], made)
    notebooks[HOSTILE] = made / "hostile.ipynb"
    notebooks[HOSTILE].write_bytes(solution.read_bytes())
    hostile = {"rodrigues": HOSTILE_RODRIGUES, "exp_so3": HOSTILE_EXP}
    for student, path in notebooks.items():
        if student != "blank":
            with_sources(path, {UNSOLVED: None, **(hostile if student == HOSTILE else {})}, release)
        course.submit(student, ASSIGNMENT, path)
    return course


def command(course: ScratchCourse, module: str, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"])
    argv = [sys.executable, "-m", module, *args, "--course", str(course.root)]
    return subprocess.run(
        argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300, check=False
    )


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course = build_class(tmp_path_factory.mktemp("report"))
    grading = command(course, "course_tools.grading.grade", ASSIGNMENT, "--jobs", "2")
    assert grading.returncode == 0, grading.stderr
    return course


@pytest.fixture(scope="module")
def report(graded):
    proc = command(graded, "course_tools.grading.report", ASSIGNMENT)
    assert proc.returncode == 0, proc.stderr
    path = graded.root / "reports" / ASSIGNMENT / "index.html"
    assert proc.stdout.strip() == str(path)
    return path


#: The elements the page is made of: anything else came from a student unescaped.
PAGE_TAGS = {
    "html", "head", "meta", "title", "style", "body", "main", "h1", "h2", "p", "code", "a",
    "figure", "img", "figcaption", "table", "caption", "thead", "tbody", "tr", "th", "td",
    "section", "ul", "li",
}  # fmt: skip


class Tags(HTMLParser):
    """The element names and attribute names of a page."""

    def __init__(self):
        super().__init__()
        self.names, self.attributes = set(), set()

    def handle_starttag(self, tag, attrs):
        self.names.add(tag)
        self.attributes.update(name for name, _ in attrs)


def section(page: str, task: str) -> str:
    start = page.index(f'<section aria-labelledby="task-{task}">')
    return page[start : page.index("</section>", start)]


def test_every_named_mistake_reads_back_from_its_message():
    """mistakes_named_in reads what part_message writes, for every exercise's mistakes, alone
    and several together, with one failing case and with several."""
    case = Case(args=())
    for exercise in EXERCISES.values():
        mistakes = [*exercise.mistakes, *generic_mistakes(exercise)]
        for failing in (1, 3):
            for m in mistakes:
                message, _ = part_message(exercise, "basic", 4, failing, (0, case, "x"), [m], 1)
                assert mistakes_named_in(message + "\n(your function also warned: x)") == [
                    m.description
                ]
            message, _ = part_message(exercise, "edge", 4, failing, (0, case, "x"), mistakes, 1)
            assert mistakes_named_in(message) == [m.description for m in mistakes]
    assert mistakes_named_in("rodrigues(omega_hat, theta) fails 1 of 4 basic cases") == []


@pytest.mark.slow
def test_the_page_counts_each_named_mistake(report):
    page = report.read_text(encoding="utf-8")
    rodrigues = section(page, "rodrigues")
    named = EXERCISES["rodrigues"].mistakes[0].description  # R^T: both wrong students
    row = re.search(
        r"<tr><td>" + re.escape(html.escape(named)) + r'</td><td class="n">(\d+)</td>'
        r"<td>([^<]*)</td></tr>",
        rodrigues,
    )
    assert row, rodrigues
    assert row.group(1) == "2"
    assert row.group(2) == "wrong-sign, wrong-transpose"
    assert "Solved (every part) by 1 of 5 students: solved." in rodrigues
    # exp_so3 does not call rodrigues: only the blank and the hostile (an import) lose it.
    exp = section(page, "exp_so3")
    assert "Solved (every part) by 3 of 5 students: solved, wrong-sign, wrong-transpose." in exp


@pytest.mark.slow
def test_the_page_names_the_task_nobody_solved(report):
    page = report.read_text(encoding="utf-8")
    unsolved = page[page.index('<h2 id="unsolved">') : page.index("<table><caption>Tasks")]
    assert f"<code>{UNSOLVED}</code>" in unsolved
    for task in ("rodrigues", "exp_so3", "log_so3"):
        assert f"<code>{task}</code>" not in unsolved
    assert "Solved (every part) by 0 of 5 students." in section(page, UNSOLVED)


@pytest.mark.slow
def test_student_strings_are_escaped_and_nothing_is_active_or_remote(report):
    page = report.read_text(encoding="utf-8")
    tags = Tags()
    tags.feed(page)
    assert tags.names <= PAGE_TAGS, tags.names - PAGE_TAGS
    assert not [a for a in tags.attributes if a.startswith("on")]
    assert "&lt;script&gt;alert(1)" in page  # the hostile id, shown as text
    assert "forged mistake" not in page  # the imitated line is no named mistake
    text = re.sub(r"data:image/png;base64,[A-Za-z0-9+/=]+", "", page)
    assert not re.search(r"(https?:)?//[a-z]", text, re.I), "an external address in the page"
    assert all(href.startswith("#") for href in re.findall(r'href="([^"]*)"', page))
    integrity = page[page.index('<h2 id="integrity">') :]
    assert "&lt;script&gt;alert(1)" in integrity and "modernrobotics_lib" in integrity


@pytest.mark.slow
def test_the_figures_are_inline_pngs_with_alt_text(report):
    page = report.read_text(encoding="utf-8")
    images = re.findall(r'<img src="data:image/png;base64,([^"]+)" alt="([^"]+)"', page)
    assert len(images) == 1 + len(TASKS)  # the total and one per task
    assert len(images) == page.count("<img ")
    for data, alt in images:
        assert base64.b64decode(data, validate=True)[:8] == b"\x89PNG\r\n\x1a\n"
        assert alt.startswith("Bar chart of ") and "students" in alt
    assert '<th scope="col">' in page
    assert list(report.parent.iterdir()) == [report]  # one file, nothing beside it


@pytest.mark.slow
def test_an_unknown_assignment_or_an_empty_gradebook_exits_2(graded, tmp_path):
    proc = command(graded, "course_tools.grading.report", "9.9-nothing")
    assert proc.returncode == 2
    assert "ASSIGNMENT" in proc.stderr and "9.9-nothing" in proc.stderr
    empty = ScratchCourse(ROOT, tmp_path / "empty")
    empty.generate(ASSIGNMENT)
    proc = command(empty, "course_tools.grading.report", ASSIGNMENT)
    assert proc.returncode == 2
    assert "no submission" in proc.stderr and ASSIGNMENT in proc.stderr


# -- submissions that look alike -----------------------------------------------------------------
# A second class of 1.7: two students hand in one implementation of log_so3 (the bank's
# atan2-and-symmetric-part), the second with new names, comments, docstring and layout and
# markup in them; a third writes another correct one; two hand in the release blank; every other
# cell is the reference solution, and count_logs (a choice in a few lines) is not compared.

COPIED = BANK["right-log_so3-atan2-and-symmetric-part"].source
HONEST = BANK["right-log_so3-instructions-with-isclose-at-the-boundary"].source
RENAMED = '''
import math


def log_so3(R):
    """</code><script>alert(4)</script>"""
    # <img src=x onerror="alert(5)"> the vector part
    v = np.array([R[2, 1] - R[1, 2],
                  R[0, 2] - R[2, 0],
                  R[1, 0] - R[0, 1]]) / 2
    sin_t = math.sqrt(v @ v)
    cos_t = (np.trace(R) - 1) / 2
    angle = math.atan2(sin_t, cos_t)
    if angle == 0:
        return np.zeros(3)
    if cos_t > -0.7:
        return v * (angle / sin_t)
    M = ((R + R.T) / 2 - cos_t * np.eye(3)) / (1 - cos_t)
    j = int(np.argmax(np.diag(M)))
    axis = M[:, j] / math.sqrt(M[j, j])
    return (axis if axis @ v >= 0 else -axis) * angle
'''
ALIKE_CLASS = {"copier-a": COPIED, "copier-b": RENAMED, "honest": HONEST}


@pytest.fixture(scope="module")
def alike_report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("alike")
    course = ScratchCourse(ROOT, tmp / "course")
    course.generate(ASSIGNMENT)
    name = course.notebook_name(ASSIGNMENT)
    release = course.root / "exercises" / ASSIGNMENT / f"{name}.ipynb"
    solution = course.root / "solutions" / ASSIGNMENT / f"{name}.ipynb"
    for student, log in ALIKE_CLASS.items():
        path = tmp / f"{student}.ipynb"
        path.write_bytes(solution.read_bytes())
        course.submit(student, ASSIGNMENT, with_sources(path, {"log_so3": log}, release))
    for student in ("blank-1", "blank-2"):
        course.submit(student, ASSIGNMENT, release)
    grading = command(course, "course_tools.grading.grade", ASSIGNMENT, "--jobs", "2")
    assert grading.returncode == 0, grading.stderr
    proc = command(course, "course_tools.grading.report", ASSIGNMENT)
    assert proc.returncode == 0, proc.stderr
    page = (course.root / "reports" / ASSIGNMENT / "index.html").read_text(encoding="utf-8")
    return page[page.index('<h2 id="alike">') : page.index('<h2 id="integrity">')]


@pytest.mark.slow
def test_the_page_pairs_the_copies_and_nobody_else(alike_report):
    pairs = re.findall(r'<tr><td>([^<]*)</td><td>([^<]*)</td><td><code class="cell">', alike_report)
    assert pairs == [("copier-a and copier-b", "exact")]
    assert '<section aria-labelledby="alike-log_so3">' in alike_report
    assert alike_report.count("<section") == 1
    assert "blank-" not in alike_report  # a stub is no copy
    per_task = re.findall(
        r'<tr><td>(?:<a [^>]*>)?<code>(\w+)</code>(?:</a>)?</td><td class="n">(\d+)</td>'
        r'<td class="n">(\d+)</td><td class="n">(\d+)</td><td>([^<]*)</td><td>([^<]*)</td></tr>',
        alike_report,
    )
    assert len(per_task) == len(TASKS) - 1  # every task but count_logs
    for task, compared, exact, near, as_reference, near_reference in per_task:
        assert compared == "3", task  # the blank two left out
        assert (exact, near) == (("1", "0") if task == "log_so3" else ("0", "0")), task
        written = "copier-a, copier-b, honest" if task != "log_so3" else "nobody"
        assert as_reference == written, task
        assert near_reference == "nobody", task
    not_compared = alike_report[alike_report.index("<p>Not compared: ") :]
    assert "<code>count_logs</code> (its reference solution is short: 49 nodes)" in not_compared


@pytest.mark.slow
def test_the_cells_side_by_side_are_escaped(alike_report):
    tags = Tags()
    tags.feed(alike_report)
    assert tags.names <= PAGE_TAGS, tags.names - PAGE_TAGS
    assert not [a for a in tags.attributes if a.startswith("on")]
    assert html.escape(RENAMED.strip("\n"), quote=True) in alike_report
    assert html.escape(COPIED, quote=True) in alike_report
    assert "&lt;/code&gt;&lt;script&gt;alert(4)" in alike_report


def test_the_section_shows_some_pairs_side_by_side_names_more_and_counts_the_rest():
    """30 students with one cell make 435 pairs: 20 side by side, 100 more named, the rest
    counted; student ids with markup are escaped there too."""
    cells = {f"<i>s{k:02}</i>": COPIED for k in range(30)}
    body = "\n".join(alike_section([compare_task("log_so3", cells, None)]))
    assert body.count('<code class="cell">') == 2 * SHOWN_PAIRS
    rest = 435 - SHOWN_PAIRS
    assert f"<p>{rest} more pairs: &lt;i&gt;s00&lt;/i&gt; and " in body
    assert f", and {rest - NAMED_PAIRS} more.</p>" in body
    assert "<i>" not in body
    tags = Tags()
    tags.feed(body)
    assert tags.names <= PAGE_TAGS


def test_a_near_similarity_is_rounded_down():
    assert similarity_text(Pair("a", "b", 0.996)) == "0.99"
    assert similarity_text(Pair("a", "b", 1.0)) == "exact"
