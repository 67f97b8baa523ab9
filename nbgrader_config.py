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
# nbconvert checks the notebook against its schema once, after the last preprocessor, not after
# each of them (16 in an autograde; 0.03 s of a 1.7 notebook's 2.9 s here).
c.Exporter.optimistic_validation = True

# What a student sees in place of the solution.
c.ClearSolutions.code_stub = {"python": "# YOUR CODE HERE\nraise NotImplementedError()"}

# Verdicts student code cannot reach (course_tools/grading/autograde.py): graded cells are
# judged outside the kernel, in a sandboxed process, and the kernel itself runs sandboxed
# (course_tools/grading/kernel.py); what the student's code and text show is sanitised.
# Both lists replace nbgrader's defaults, so every default kept is listed.
from nbconvert.preprocessors import ClearMetadataPreprocessor  # noqa: E402
from nbgrader.preprocessors import (  # noqa: E402
    AssignLatePenalties,
    ClearOutput,
    DeduplicateIds,
    IgnorePattern,
    LimitOutput,
    OverwriteCells,
    OverwriteKernelspec,
)

from course_tools.grading.autograde import (  # noqa: E402
    ApplyVerdicts,
    JudgeSubmission,
    LeaveOutStudentFiles,
    RepairCells,
    SanitizeStudentContent,
)
from course_tools.grading.kernel import SandboxedExecute, StartKernel  # noqa: E402
from course_tools.grading.metadata_check import CheckCellMetadata  # noqa: E402  (nbgrader's, faster)
from course_tools.grading.save_grades import SaveAutoGradesAtOnce  # noqa: E402  (nbgrader's, one commit)

c.Autograde.sanitize_preprocessors = [
    LeaveOutStudentFiles,  # only notebooks and the release's files stay in autograded/
    RepairCells,
    ClearOutput,
    DeduplicateIds,
    OverwriteKernelspec,
    OverwriteCells,
    CheckCellMetadata,
]
c.Autograde.autograde_preprocessors = [
    StartKernel,  # the kernel boots while the judge works
    JudgeSubmission,
    SandboxedExecute,
    SanitizeStudentContent,
    IgnorePattern,
    ClearMetadataPreprocessor,
    LimitOutput,
    ApplyVerdicts,
    SaveAutoGradesAtOnce,
    AssignLatePenalties,
    CheckCellMetadata,
]
# What one notebook may cost (docs/judge.md, "Budgets"): past a limit, that function (or the
# rest of the notebook) scores 0 with the reason, and the class goes on. The defaults:
# c.JudgeSubmission.notebook_seconds = 60    # judging the whole notebook
# c.JudgeSubmission.function_seconds = 15    # one function, across all its cases
# c.JudgeSubmission.call_seconds = 3         # one call of a student's function
# c.JudgeSubmission.cell_seconds = 10        # one cell of the student's code, in the judge
# c.JudgeSubmission.reply_bytes = 1048576    # one returned value
# c.JudgeSubmission.max_findings = 100       # findings kept for the integrity report
# c.JudgeSubmission.restarts = 3             # fresh processes after a hang or an exit
# c.SandboxedExecute.notebook_seconds = 120  # the kernel's run of the whole notebook
# c.SandboxedExecute.cell_output_bytes = 65536          # output one cell keeps
# c.SandboxedExecute.notebook_output_bytes = 2097152    # output the notebook keeps

# Per-student graded cases: the instructor's secret, outside the repository. The environment
# variable COURSE_GRADING_SECRET wins over this file; with neither, the public cases are used.
c.JudgeSubmission.secret_file = "~/.config/robot-motion-course/grading-secret"
# With the secret, each student of the gradebook gets a release of their own (their scene and
# worked examples; the judge draws their cases from the same seed): release_assignment writes
# them beside the shared one, and the students' fetch takes theirs (course_tools/hub/exchange.py).
c.ExchangeFactory.release_assignment = "course_tools.hub.exchange.PersonalRelease"
c.ExchangeFactory.fetch_assignment = "course_tools.student.fetch.PersonalFetch"
# Collect takes of a submission its notebooks and the release's files only (a student's
# ipykernel_launcher.py or numpy.py would run in any kernel started in submitted/), and skips an
# inbound entry whose name or timestamp.txt holds no time; both are named in the log.
c.ExchangeFactory.collect = "course_tools.hub.exchange.CourseCollect"

# Feedback that reads offline: MathJax copied once into feedback/mathjax/ and loaded by a
# relative URL, absolute paths of this machine shortened (course_tools/grading/feedback.py).
from course_tools.grading import feedback as offline_feedback  # noqa: E402

c.GenerateFeedback.preprocessors = [
    "nbgrader.preprocessors.GetGrades",
    "nbconvert.preprocessors.CSSHTMLHeaderPreprocessor",
    "course_tools.grading.feedback.OfflineFeedback",
]
# nbgrader's feedback page with the local MathJax (template in course_tools/grading/templates/), for
# generate_feedback's exporter only: formgrader's pages keep their own templates.
c.GenerateFeedback.exporter_class = offline_feedback.OfflineFeedbackExporter
c.OfflineFeedbackExporter.template_name = offline_feedback.TEMPLATE
c.OfflineFeedbackExporter.extra_template_basedirs = [
    offline_feedback.NBGRADER_TEMPLATES,
    str(offline_feedback.TEMPLATES),
]

# `nbgrader validate` runs only the visible tests: it says so and how to self-check, instead of
# "Success! Your notebook passes all the tests." (the Validate button runs the self-check).
from course_tools.student.lab_validate import install_honest_cli  # noqa: E402

install_honest_cli()

# Log lines escape what a student named or wrote (file and folder names, inbound entries): no
# line break forges a line, no escape sequence reaches the terminal
# (course_tools/common/log_lines.py).
from course_tools.common.log_lines import install as escape_log_lines  # noqa: E402

escape_log_lines()
