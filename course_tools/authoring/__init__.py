"""Authoring: what the course's authors run, and what grading alone may read.

- :mod:`.exercises`: the declarations, one module per assignment: each task's reference
  solution, cases, mistakes, points and instructions;
- :mod:`.build_exercises`, :mod:`.instructions`, :mod:`.figures`: the instructor's notebooks in
  ``solutions/`` written from the declarations, with their text and scene figures;
- :mod:`.build_course`: the reading notebooks ``course/*.ipynb`` from their MyST text sources;
- :mod:`.banks`, :mod:`.bankcheck`: the banks of student implementations, wrong and right, and
  running them against the checks.
"""
