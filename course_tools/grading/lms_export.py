"""Grades for a learning management system: ``nbgrader export`` in the CSV forms Canvas and
Moodle import.

    nbgrader export --exporter=course_tools.grading.lms_export.CanvasExport  # grades-canvas.csv
    nbgrader export --exporter=course_tools.grading.lms_export.MoodleExport  # grades-moodle.csv

nbgrader's own export writes one row per student and assignment; a gradebook import wants one
row per student and one column per assignment. Both plugins write that table (with ``--to``,
``--assignment`` and ``--student`` as nbgrader's CSV export takes them), the score of each
assignment as nbgrader's export counts it (the points less a late penalty, never below 0; 0
where nothing was submitted):

* **Canvas** ("Import grades from a CSV file" in the Gradebook): the columns ``Student`` (last
  name, first name), ``ID``, ``SIS User ID``, ``SIS Login ID``, ``Section``, then one per
  assignment, titled by its name; a second row ``Points Possible`` gives each assignment's
  maximum. Canvas matches a row to its student by one of ID, SIS User ID or SIS Login ID: the
  nbgrader student id goes into the column ``CanvasExport.id_column`` names (``SIS Login ID``
  by default, for a class whose logins are its hub accounts); an assignment title Canvas does
  not know becomes a new assignment.
* **Moodle** ("Import" in the Grader report, "CSV file"): the columns ``Username``,
  ``First name``, ``Last name``, ``Email address``, then one per assignment; at the import,
  map ``Username`` to the user's username (or ``Email address`` to their email) and each
  assignment's column to its grade item.

Values are written with Python's ``csv`` module, so a name holding a comma or a quote stays in
its cell (nbgrader's CSV export joins fields with commas as they are).
"""

from __future__ import annotations

import csv
from collections.abc import Iterator

from nbgrader.api import Gradebook, MissingEntry
from nbgrader.plugins import ExportPlugin
from traitlets import Enum, Unicode


def scores(gradebook: Gradebook, assignments: list, students: list) -> Iterator[tuple]:
    """(student, {assignment name: score}) for each student of the gradebook, the score as
    nbgrader's CSV export counts it."""
    for student in students:
        row = {}
        for assignment in assignments:
            try:
                submission = gradebook.find_submission(assignment.name, student.id)
            except MissingEntry:
                row[assignment.name] = 0.0
            else:
                penalty = submission.late_submission_penalty or 0.0
                row[assignment.name] = max(0.0, submission.score - penalty)
        yield student, row


def number(x: float) -> str:
    """A score as a gradebook reads it: ``4``, ``2.5``."""
    return f"{x:g}"


class TableExport(ExportPlugin):
    """One row per student, one column per assignment (the LMS formats below)."""

    default_file = "grades.csv"

    def selected(self, gradebook: Gradebook) -> tuple[list, list]:
        wanted_a, wanted_s = set(map(str, self.assignment)), set(map(str, self.student))
        assignments = [a for a in gradebook.assignments if not wanted_a or a.name in wanted_a]
        students = [s for s in gradebook.students if not wanted_s or s.id in wanted_s]
        return assignments, students

    def export(self, gradebook: Gradebook) -> None:
        dest = self.to or self.default_file
        assignments, students = self.selected(gradebook)
        self.log.info("Exporting %d students' grades to %s", len(students), dest)
        with open(dest, "w", newline="", encoding="utf-8") as f:
            writer = csv.writer(f)
            writer.writerows(self.rows(gradebook, assignments, students))

    def rows(self, gradebook: Gradebook, assignments: list, students: list) -> Iterator[list]:
        raise NotImplementedError


class CanvasExport(TableExport):
    """The gradebook CSV that Canvas imports."""

    default_file = "grades-canvas.csv"
    id_column = Enum(
        ["SIS Login ID", "SIS User ID", "ID"],
        default_value="SIS Login ID",
        help="The Canvas column that holds the nbgrader student id.",
    ).tag(config=True)
    section = Unicode("", help="The Canvas section written on every row.").tag(config=True)

    identity = ("ID", "SIS User ID", "SIS Login ID", "Section")

    def rows(self, gradebook, assignments, students):
        names = [a.name for a in assignments]
        yield ["Student", *self.identity, *names]
        yield ["Points Possible", "", "", "", "", *(number(a.max_score) for a in assignments)]
        for student, row in scores(gradebook, assignments, students):
            ids = {"ID": "", "SIS User ID": "", "SIS Login ID": "", "Section": self.section}
            ids[self.id_column] = student.id
            name = ", ".join(n for n in (student.last_name, student.first_name) if n)
            yield [name or student.id, *(ids[c] for c in self.identity)] + [
                number(row[n]) for n in names
            ]


class MoodleExport(TableExport):
    """The grades CSV that Moodle's grade import reads."""

    default_file = "grades-moodle.csv"

    def rows(self, gradebook, assignments, students):
        names = [a.name for a in assignments]
        yield ["Username", "First name", "Last name", "Email address", *names]
        for student, row in scores(gradebook, assignments, students):
            person = [student.first_name or "", student.last_name or "", student.email or ""]
            yield [student.id, *person, *(number(row[n]) for n in names)]
