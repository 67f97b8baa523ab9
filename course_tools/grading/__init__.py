"""The grading side: what the instructor's grader runs, where student code cannot reach it.

- the judge, which runs the student's code in a sandboxed process of its own and checks the
  plain values that come back: :mod:`.judge`, :mod:`.session`, :mod:`.remote`, :mod:`.runner`,
  :mod:`.sandbox`, :mod:`.cgroup`;
- nbgrader's autograder with verdicts it can trust: the preprocessors of :mod:`.autograde`, the
  sandboxed kernel (:mod:`.kernel`, :mod:`.quiet_cells`), the faster metadata check and score
  saving (:mod:`.metadata_check`, :mod:`.save_grades`), offline feedback (:mod:`.feedback`), the
  unsafe links taken out of what the student wrote and displayed (:mod:`.links`);
- a class: the workers (:mod:`.grade`, :mod:`.gradebook_lock`), the manual scores a
  resubmission would inherit (:mod:`.manual_scores`), what the judge found (:mod:`.integrity`),
  what the class got wrong (:mod:`.report`) and which submissions look alike (:mod:`.likeness`).

The judge receives the exercises; only :mod:`.autograde` and :mod:`.report` look up their
declarations. Nothing on the student side imports this package.
"""

from ..common.deprecations import moved_names

__getattr__ = moved_names(__name__)
