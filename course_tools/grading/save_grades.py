"""nbgrader's ``SaveAutoGrades`` with a notebook's scores written in one transaction
(:class:`SaveAutoGradesAtOnce`, in its place in ``nbgrader_config.py``).

nbgrader commits after each grade and each comment it writes: for a 1.7 notebook about 45
SQLite commits, each with its fsyncs (0.37 s of the notebook's grading here), all spent holding
the gradebook lock that a class's workers share (:mod:`.gradebook_lock`). Here nbgrader's own
per-cell code runs unchanged, its commits only flush into the transaction, and the transaction
is committed once, after the last cell: the notebook's scores are saved together or not at all,
so a grader killed halfway leaves the notebook ungraded (and a rerun grades it), never half
scored.
"""

from __future__ import annotations

from nbgrader.api import Gradebook
from nbgrader.preprocessors import NbGraderPreprocessor, SaveAutoGrades


class SaveAutoGradesAtOnce(SaveAutoGrades):
    """nbgrader's ``SaveAutoGrades``, committing once per notebook."""

    def preprocess(self, nb, resources):
        info = resources["nbgrader"]
        self.notebook_id, self.assignment_id = info["notebook"], info["assignment"]
        self.student_id, self.db_url = info["student"], info["db_url"]
        self.gradebook = Gradebook(self.db_url)
        with self.gradebook:
            session = self.gradebook.db
            session.commit = session.flush  # nbgrader's per-cell commits (this session only)
            try:
                nb, resources = NbGraderPreprocessor.preprocess(self, nb, resources)
            finally:
                del session.commit
            session.commit()
        return nb, resources
