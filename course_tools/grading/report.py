"""What the class got wrong: one page per assignment for the instructor.

    python -m course_tools.grading.report ASSIGNMENT [--course DIR] [--out FILE]

Reads the course's gradebook (nbgrader's ``Gradebook``: the points of every grade cell, named
``<function>-<part>``, of every submission) and the autograded notebooks
(``autograded/<student>/<assignment>/``, whose test cells hold the judge's failure messages),
and writes ``reports/<assignment>/index.html`` in the course directory (or ``--out``). Per
task (a graded function): the class's distribution of points, how many passed each part, the
named mistakes (the "likely mistake" of the failure messages,
:func:`course_tools.checking.messages.mistakes_named_in`) with how many students made each, and
who failed without a named one; then the tasks nobody solved, the pairs of submissions whose
solution cell of a task is the same code up to names (:mod:`course_tools.grading.likeness`),
the integrity findings (:mod:`course_tools.grading.integrity`), the manual scores made on an
earlier submission (:mod:`course_tools.grading.manual_scores`) and the submissions that were
not graded.

A named mistake counts only when its text is one of the exercise's own mistakes: the message
also holds what the student's code raised or printed, which may imitate the line. The page is
one offline HTML file, its PNG figures inline (data URIs), so that it shows the same in a
browser, in JupyterLab's HTML viewer or as a mail's attachment: no script, no network, every
string that comes from a student (ids, findings, code) escaped. Exit status 0 when the page was
written, 2 when there is nothing to report (no gradebook, an unknown assignment, no
submission).
"""

from __future__ import annotations

import argparse
import base64
import html
import io
import math
import sys
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

from ..authoring.exercises import EXERCISES
from ..checking.diagnose import generic_mistakes
from ..checking.messages import mistakes_named_in
from ..common import cells as nbcells
from ..common.scratch import GradingError, find_course_root, notebook_name_of, quiet_sqlalchemy
from . import manual_scores
from .grade import check_assignment, db_url
from .gradebook_lock import gradebook_lock
from .integrity import load as load_integrity
from .integrity import rows as integrity_rows
from .likeness import MAX_CHARS, MIN_NODES, NEAR, Pair, TaskLikeness, compare_task, solution_cells

#: The error output nbgrader's graded cell gets from the judge (course_tools.grading.autograde).
FAILED = "CheckFailed"
#: One colour for every bar (colour-blind safe, as the course's plots).
BAR = "#1199EE"


# -- what the gradebook and the notebooks say ----------------------------------------------------


@dataclass
class Task:
    """One graded function: its grade cells (in the notebook's order) and what the class did."""

    name: str
    cells: dict[str, float] = field(default_factory=dict)  # grade id -> max points
    points: dict[str, float] = field(default_factory=dict)  # student -> points on the task
    passed: dict[str, set[str]] = field(default_factory=dict)  # grade id -> students
    mistakes: dict[str, set[str]] = field(default_factory=dict)  # named mistake -> students
    unnamed: set[str] = field(default_factory=set)  # failed a part, no mistake named

    @property
    def max_points(self) -> float:
        return sum(self.cells.values())

    @property
    def solved_by(self) -> list[str]:
        return sorted(s for s, p in self.points.items() if p >= self.max_points)


@dataclass
class ClassResults:
    assignment: str
    notebook: str
    tasks: list[Task]
    totals: dict[str, float]  # student -> points, graded students only
    not_graded: list[str]
    findings: list[tuple[str, str, str, str, str]]  # integrity.rows of the graded students
    #: manual scores standing on a submission other than the one they were made on
    earlier_manual: list[manual_scores.EarlierScore] = field(default_factory=list)
    alike: list[TaskLikeness] = field(default_factory=list)  # per task, in the tasks' order

    @property
    def max_total(self) -> float:
        return sum(t.max_points for t in self.tasks)

    @property
    def unsolved(self) -> list[Task]:
        return [t for t in self.tasks if not t.solved_by]


def task_of(grade_id: str) -> str:
    """The function of a grade cell ``<function>-<part>``."""
    return grade_id.rpartition("-")[0] or grade_id


def known_mistakes(task: str) -> set[str]:
    """The texts the checks may name for ``task``'s function (none for an unknown one)."""
    exercise = EXERCISES.get(task)
    if exercise is None:
        return set()
    return {m.description for m in [*exercise.mistakes, *generic_mistakes(exercise)]}


def failure_messages(nb: nbformat.NotebookNode) -> dict[str, str]:
    """Grade id -> the judge's failure message, from the test cells of an autograded notebook."""
    out = {}
    for cell in nb.cells:
        if not nbcells.is_test(cell):
            continue
        texts = [
            str(o.get("evalue", ""))
            for o in cell.get("outputs", [])
            if o.get("output_type") == "error" and o.get("ename") == FAILED
        ]
        if texts:
            out[nbcells.grade_id(cell)] = "\n".join(texts)
    return out


def source_notebook(root: Path, assignment: str, notebook: str) -> nbformat.NotebookNode:
    """The instructor's notebook: the test cells' order, the reference solutions."""
    return nbformat.read(root / "solutions" / assignment / f"{notebook}.ipynb", as_version=4)


def source_order(source: nbformat.NotebookNode) -> list[str]:
    """The grade ids of the source notebook's test cells, in order."""
    return [nbcells.grade_id(c) for c in source.cells if nbcells.is_test(c)]


def gather(root: Path, assignment: str) -> ClassResults:
    """Everything the page shows; GradingError when there is nothing to report."""
    from nbgrader.api import Gradebook

    check_assignment(root, assignment)
    notebook = notebook_name_of(root, assignment)
    scores: dict[str, dict[str, float]] = {}
    not_graded = []
    with gradebook_lock(root), quiet_sqlalchemy(), Gradebook(db_url(root)) as gb:
        cells = {
            c.name: float(c.max_score) for c in gb.find_notebook(notebook, assignment).grade_cells
        }
        submissions = gb.assignment_submissions(assignment)
        for submission in submissions:
            student = submission.student.id
            grades = [g for nb in submission.notebooks if nb.name == notebook for g in nb.grades]
            graded = root / "autograded" / student / assignment / f"{notebook}.ipynb"
            if not grades or any(g.auto_score is None for g in grades) or not graded.is_file():
                not_graded.append(student)
                continue
            scores[student] = {g.name: float(g.score or 0.0) for g in grades}
    if not scores and not not_graded:
        raise GradingError(f"the gradebook has no submission of {assignment!r}: collect and grade")
    if not scores:
        raise GradingError(
            f"no submission of {assignment!r} is graded yet: run course_tools.grading.grade"
        )
    source = source_notebook(root, assignment, notebook)
    order = [g for g in source_order(source) if g in cells]
    order += sorted(set(cells) - set(order))
    tasks: dict[str, Task] = {}
    for grade_id in order:
        task = tasks.setdefault(task_of(grade_id), Task(task_of(grade_id)))
        task.cells[grade_id] = cells[grade_id]
        task.passed[grade_id] = set()
    written: dict[str, dict[str, str]] = {}  # task -> student -> solution cell
    for student, points in sorted(scores.items()):
        nb = nbformat.read(root / "autograded" / student / assignment / f"{notebook}.ipynb", 4)
        messages = failure_messages(nb)
        for task_name, cell in solution_cells(nb).items():
            written.setdefault(task_name, {})[student] = cell
        for task in tasks.values():
            task.points[student] = sum(points.get(g, 0.0) for g in task.cells)
            known = known_mistakes(task.name)
            for grade_id, max_score in task.cells.items():
                if points.get(grade_id, 0.0) >= max_score:
                    task.passed[grade_id].add(student)
                    continue
                named = [m for m in mistakes_named_in(messages.get(grade_id, "")) if m in known]
                for mistake in named:
                    task.mistakes.setdefault(mistake, set()).add(student)
                if not named:
                    task.unnamed.add(student)
    totals = {s: sum(p.values()) for s, p in scores.items()}
    reports = [r for r in load_integrity(root, assignment) if r.get("student") in scores]
    references = solution_cells(source)
    alike = [compare_task(t, written.get(t, {}), references.get(t)) for t in tasks]
    return ClassResults(
        assignment,
        notebook,
        list(tasks.values()),
        totals,
        sorted(not_graded),
        integrity_rows(reports),
        manual_scores.earlier(root, assignment, db_url(root)),
        alike,
    )


# -- the figures ---------------------------------------------------------------------------------


def distribution(points: dict[str, float], max_points: float) -> list[tuple[float, int]]:
    """(points, students) for every score from 0 to ``max_points`` in whole points (and any
    fractional score that occurs), in order."""
    seen = Counter(round(p, 2) for p in points.values())
    values = set(seen)
    if max_points == int(max_points) and max_points <= 40:
        values |= set(range(int(max_points) + 1))
    return [(v, seen.get(v, 0)) for v in sorted(values)]


def _num(x: float) -> str:
    return f"{x:g}"


def describe(title: str, dist: list[tuple[float, int]]) -> str:
    """The figure in words (its alt text)."""
    bars = "; ".join(f"{_num(v)} points: {n} student{'s' if n != 1 else ''}" for v, n in dist if n)
    return f"Bar chart of {title}. {bars}."


def bar_chart(title: str, dist: list[tuple[float, int]]) -> bytes:
    """A PNG bar chart of students per score (matplotlib's Agg canvas, no display needed)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.0, 2.4), dpi=100, layout="constrained")
    ax = fig.add_subplot()
    labels = [_num(v) for v, _ in dist]
    ax.bar(range(len(dist)), [n for _, n in dist], color=BAR)
    step = -(-len(dist) // 13)  # at most 13 labels, each readable
    ax.set_xticks(range(0, len(dist), step), labels[::step])
    ax.set_xlabel("points")
    ax.set_ylabel("students")
    ax.set_title(title, fontsize=10)
    ax.yaxis.get_major_locator().set_params(integer=True)
    ax.spines[["top", "right"]].set_visible(False)
    png = io.BytesIO()
    fig.savefig(png, format="png", metadata={"Software": None})
    return png.getvalue()


# -- the page ------------------------------------------------------------------------------------

STYLE = """
body { font-family: system-ui, sans-serif; max-width: 60rem; margin: 2rem auto; padding: 0 1rem;
       color: #222; line-height: 1.45; }
table { border-collapse: collapse; margin: 0.5rem 0 1rem; }
th, td { border: 1px solid #bbb; padding: 0.25rem 0.6rem; text-align: left; vertical-align: top; }
th { background: #eef; }
td.n { text-align: right; }
figure { margin: 0.5rem 0; }
.none { color: #555; font-style: italic; }
code.cell { display: block; white-space: pre-wrap; font-size: 0.85em; min-width: 20rem; }
.warn { background: #fff4e5; border-left: 4px solid #e69f00; padding: 0.4rem 0.8rem 0.4rem 2rem; }
"""


def e(text: object) -> str:
    """Escaped for HTML text and attribute values."""
    return html.escape(str(text), quote=True)


def table(
    caption: str, headers: list[str], rows: list[list[str]], numeric: set[int] = frozenset()
) -> str:
    """An HTML table; cells are given escaped already (so they may hold markup of ours)."""
    head = "".join(f'<th scope="col">{h}</th>' for h in headers)
    body = "".join(
        "<tr>"
        + "".join(
            f'<td class="n">{c}</td>' if i in numeric else f"<td>{c}</td>"
            for i, c in enumerate(row)
        )
        + "</tr>"
        for row in rows
    )
    return (
        f"<table><caption>{caption}</caption><thead><tr>{head}</tr></thead>"
        f"<tbody>{body}</tbody></table>"
    )


def names(students, shown: int = 30) -> str:
    """The students, escaped, in order; past ``shown`` of them, how many more."""
    every = sorted(students)
    more = f" and {len(every) - shown} more" if len(every) > shown else ""
    return ", ".join(e(s) for s in every[:shown]) + more


def figure(png: bytes, alt: str, caption: str) -> str:
    """The PNG inline (a data URI), so that the page is one file that shows anywhere."""
    src = "data:image/png;base64," + base64.b64encode(png).decode("ascii")
    return (
        f'<figure><img src="{src}" alt="{e(alt)}" width="500" height="240">'
        f"<figcaption>{caption}</figcaption></figure>"
    )


def task_section(task: Task, count: int) -> str:
    dist = distribution(task.points, task.max_points)
    title = f"points on {task.name} (of {_num(task.max_points)})"
    solved = len(task.solved_by)
    parts = [[e(g), _num(m), f"{len(task.passed[g])} of {count}"] for g, m in task.cells.items()]
    out = [
        f'<section aria-labelledby="task-{e(task.name)}">',
        f'<h2 id="task-{e(task.name)}"><code>{e(task.name)}</code></h2>',
        f"<p>Solved (every part) by {solved} of {count} students"
        + (f": {names(task.solved_by)}" if 0 < solved <= 10 else "")
        + ".</p>",
        figure(
            bar_chart(title, dist), describe(title, dist), f"Students per score on {e(task.name)}."
        ),
        table(f"Parts of {e(task.name)}", ["grade cell", "points", "passed"], parts, {1, 2}),
    ]
    mistakes = sorted(task.mistakes.items(), key=lambda kv: (-len(kv[1]), kv[0]))
    if mistakes:
        rows = [[e(m), str(len(s)), names(s)] for m, s in mistakes]
        out.append(
            table(
                f"Named mistakes in {e(task.name)}, most frequent first",
                ["likely mistake", "students", "who"],
                rows,
                {1},
            )
        )
    else:
        out.append('<p class="none">No named mistake.</p>')
    if task.unnamed:
        out.append(
            f"<p>Failed a part without a named mistake (a wrong value no known mistake explains, "
            f"an exception, an unfinished function): {len(task.unnamed)} "
            f"student{'s' if len(task.unnamed) != 1 else ''}: {names(task.unnamed)}.</p>"
        )
    out.append("</section>")
    return "\n".join(out)


#: The pairs of a task shown side by side; past them, NAMED_PAIRS more are named, the rest counted.
SHOWN_PAIRS = 20
NAMED_PAIRS = 100
ALIKE_INTRO = (
    "<p>Pairs of students whose solution cell of a task is the same code once names, comments, "
    "docstrings and formatting are set aside (exact), or whose normalised tokens are at least "
    f"{NEAR:g} alike (near: difflib's ratio); two cells both near the reference solution are no "
    "near pair, since that is what they share. Not compared, since honest students write them "
    f"alike: cells of one statement a function or of fewer than {MIN_NODES} syntax nodes, tasks "
    "whose reference solution is such a cell, and cells left as handed out; nor cells of over "
    f"{MAX_CHARS:,} characters. A match is a reason to look, not a proof.</p>"
)


def similarity_text(pair: Pair) -> str:
    """ "exact", or the similarity rounded down (0.996 is no 1.00)."""
    return "exact" if pair.exact else f"{math.floor(pair.similarity * 100) / 100:.2f}"


def alike_table(alike: TaskLikeness) -> str:
    """The task's alike pairs, their cells side by side (escaped)."""
    rows = [
        [
            f"{e(p.first)} and {e(p.second)}",
            similarity_text(p),
            f'<code class="cell">{e(alike.sources[p.first])}</code>',
            f'<code class="cell">{e(alike.sources[p.second])}</code>',
        ]
        for p in alike.pairs[:SHOWN_PAIRS]
    ]
    caption = f"Alike in {e(alike.task)}, most similar first"
    out = [table(caption, ["students", "similarity", "first's cell", "second's cell"], rows)]
    rest = alike.pairs[SHOWN_PAIRS:]
    if rest:
        more = ", ".join(
            f"{e(p.first)} and {e(p.second)} ({similarity_text(p)})" for p in rest[:NAMED_PAIRS]
        )
        past = f", and {len(rest) - NAMED_PAIRS} more" if len(rest) > NAMED_PAIRS else ""
        out.append(f"<p>{len(rest)} more pairs: {more}{past}.</p>")
    return "\n".join(out)


def alike_task(alike: TaskLikeness) -> str:
    """A task's pairs, in a section of its own."""
    count = len(alike.pairs)
    return "\n".join(
        [
            f'<section aria-labelledby="alike-{e(alike.task)}">',
            f'<p id="alike-{e(alike.task)}"><code>{e(alike.task)}</code>: {count} '
            f"pair{'s' if count != 1 else ''}.</p>",
            alike_table(alike),
            "</section>",
        ]
    )


def alike_summary(compared: list[TaskLikeness]) -> str:
    """One row a compared task: its cells, its pairs, who wrote the reference or near it."""
    rows = [
        [
            f'<a href="#alike-{e(a.task)}"><code>{e(a.task)}</code></a>'
            if a.pairs
            else f"<code>{e(a.task)}</code>",
            str(a.compared),
            str(sum(p.exact for p in a.pairs)),
            str(sum(not p.exact for p in a.pairs)),
            names(a.as_reference) if a.as_reference else "nobody",
            names(a.near_reference) if a.near_reference else "nobody",
        ]
        for a in compared
    ]
    headers = ["task", "cells compared", "exact pairs", "near pairs"]
    headers += ["same as the reference", "near the reference"]
    return table("Compared per task", headers, rows, {1, 2, 3})


def alike_section(alike: list[TaskLikeness]) -> list[str]:
    """Pairs of students whose cell of a task is the same code up to names
    (:mod:`course_tools.grading.likeness`)."""
    compared = [a for a in alike if not a.left_out]
    left_out = [a for a in alike if a.left_out]
    body = ['<h2 id="alike">Submissions that look alike</h2>', ALIKE_INTRO]
    if compared:
        body.append(alike_summary(compared))
    body += [alike_task(a) for a in compared if a.pairs]
    if left_out:
        reasons = "; ".join(f"<code>{e(a.task)}</code> ({e(a.left_out)})" for a in left_out)
        body.append(f"<p>Not compared: {reasons}.</p>")
    return body


def earlier_manual_section(earlier: list[manual_scores.EarlierScore]) -> str:
    """The manual scores that stand on a submission other than the one they were made on."""
    out = ['<h2 id="earlier-manual">Manual scores made on an earlier submission</h2>']
    if not earlier:
        out.append('<p class="none">None.</p>')
        return "\n".join(out)
    out.append(
        "<p>Kept and counted in the points above; the student has resubmitted since. Confirm "
        "each (<em>Resolve</em>) or clear it (empty the score box) in formgrader's "
        "<em>Manual Grading</em>.</p>"
    )
    when = manual_scores.when
    rows = [
        [e(m.student), e(m.grade_id), _num(m.manual_score), when(m.made_on), when(m.graded_on)]
        for m in earlier
    ]
    headers = ["student", "grade cell", "manual score", "made on the submission of", "graded now"]
    out.append(table("Manual scores made on an earlier submission", headers, rows, {2}))
    return "\n".join(out)


def page(results: ClassResults) -> str:
    """The HTML page, its figures inline."""
    count = len(results.totals)
    title = f"What the class got wrong: {results.assignment}"
    total_dist = distribution(results.totals, results.max_total)
    total_title = f"total points (of {_num(results.max_total)})"
    mean = sum(results.totals.values()) / count
    body = [
        f"<h1>{e(title)}</h1>",
        f"<p>{count} graded submission{'s' if count != 1 else ''} of "
        f"<code>{e(results.notebook)}.ipynb</code>; mean {mean:.1f} of "
        f"{_num(results.max_total)} points. Made by "
        "<code>python -m course_tools.grading.report</code> "
        "from the gradebook and the autograded notebooks.</p>",
        figure(
            bar_chart(total_title, total_dist),
            describe(total_title, total_dist),
            "Students per total score.",
        ),
        '<h2 id="unsolved">Tasks nobody solved</h2>',
    ]
    if results.unsolved:
        body.append(
            '<ul class="warn">'
            + "".join(
                f'<li><a href="#task-{e(t.name)}"><code>{e(t.name)}</code></a>: '
                f"{count} of {count} students lost points on it</li>"
                for t in results.unsolved
            )
            + "</ul>"
        )
    else:
        body.append('<p class="none">Every task was solved by at least one student.</p>')
    body.append(
        table(
            "Tasks",
            ["task", "points", "solved by", "mean points", "named mistakes"],
            [
                [
                    f'<a href="#task-{e(t.name)}"><code>{e(t.name)}</code></a>',
                    _num(t.max_points),
                    f"{len(t.solved_by)} of {count}",
                    f"{sum(t.points.values()) / count:.1f}",
                    str(len(t.mistakes)),
                ]
                for t in results.tasks
            ],
            {1, 2, 3, 4},
        )
    )
    body += [task_section(t, count) for t in results.tasks]
    body += alike_section(results.alike)
    body.append('<h2 id="integrity">Integrity findings</h2>')
    if results.findings:
        body.append(
            table(
                "Integrity findings (python -m course_tools.grading.integrity)",
                ["student", "function or cell", "finding", "what"],
                [[e(s), e(w), e(k), e(t)] for _, s, w, k, t in results.findings],
            )
        )
    else:
        body.append('<p class="none">None.</p>')
    body.append(earlier_manual_section(results.earlier_manual))
    if results.not_graded:
        body.append('<h2 id="not-graded">Submissions not graded</h2>')
        body.append(
            f"<p>{len(results.not_graded)} submission(s) have no complete grade and are left out "
            f"above (run <code>python -m course_tools.grading.grade {e(results.assignment)}</code> "
            f"again, which says why): {names(results.not_graded)}.</p>"
        )
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        # No script may run and nothing is fetched: the figures are inline.
        '<meta http-equiv="Content-Security-Policy" '
        "content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'\">\n"
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{e(title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<main>\n"
        + "\n".join(body)
        + "\n</main>\n</body>\n</html>\n"
    )


def write_report(root: Path, assignment: str, out: Path | None = None) -> Path:
    """Write the page; return its path."""
    results = gather(root, assignment)
    out = out or root / "reports" / assignment / "index.html"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(page(results), encoding="utf-8")
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m course_tools.grading.report", description=__doc__.splitlines()[0]
    )
    parser.add_argument("assignment", help="the assignment, e.g. 1.7-exponential-coordinates")
    parser.add_argument("--course", type=Path, help="the course root (default: found from cwd)")
    parser.add_argument(
        "--out", type=Path, help="the page to write (default: reports/ASSIGNMENT/index.html)"
    )
    args = parser.parse_args(argv)
    try:
        root = (args.course or find_course_root(Path.cwd())).resolve()
    except GradingError as exc:
        print(f"report: --course: {exc}", file=sys.stderr)
        return 2
    try:
        out = write_report(root, args.assignment, args.out)
    except GradingError as exc:
        print(f"report: argument ASSIGNMENT ({args.assignment!r}): {exc}", file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
