"""nbgrader configuration of the course; run nbgrader's commands from the repository root.

Layout (nbgrader's CourseDirectory):
  solutions/<assignment>/*.ipynb   instructor (source) notebooks, built by tools/build_exercises.py
  exercises/<assignment>/*.ipynb   student notebooks, written by `nbgrader generate_assignment`
  submitted/, autograded/, feedback/, gradebook.db   grading state, kept out of git
"""

import os

c = get_config()  # noqa: F821 (provided by nbgrader when it loads this file)

# The course directory is the one holding this file (__file__ is set by traitlets).
c.CourseDirectory.root = os.path.dirname(os.path.abspath(__file__))
c.CourseDirectory.source_directory = "solutions"
c.CourseDirectory.release_directory = "exercises"
c.CourseDirectory.submitted_directory = "submitted"
c.CourseDirectory.autograded_directory = "autograded"
c.CourseDirectory.feedback_directory = "feedback"

# Every graded notebook runs on the kernel named python3 (the course venv's kernel).
c.ExecutePreprocessor.kernel_name = "python3"
# Per-cell execution timeout in seconds: an endless loop costs a few times this, not forever.
c.ExecutePreprocessor.timeout = 30

# What a student sees in place of the solution.
c.ClearSolutions.code_stub = {"python": "# YOUR CODE HERE\nraise NotImplementedError()"}
