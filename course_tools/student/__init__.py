"""The student side: what a student's JupyterLab runs.

- :mod:`.checks`: the function the test cells call, ``check("rodrigues", rodrigues, "example")``;
- :mod:`.workspace`: ``make lab``: the student's copy in ``my-work/`` and the two JupyterLab roles;
- :mod:`.lab_validate`: the Validate button and ``nbgrader validate``, saying what they ran;
- :mod:`.selfcheck`: the self-check of self-study: a notebook graded, hidden tests included, on
  the learner's own clone of the course (it needs the course directory and its grader).

It imports nothing of the grading side, the hub or the builders (``tests/test_module_borders.py``).
"""
