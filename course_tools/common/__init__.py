"""What every side of the course machinery shares, none of it an answer: nbgrader's cell
metadata read in one place (:mod:`.cells`), the scratch nbgrader courses a notebook is graded in
and their results (:mod:`.scratch`, :mod:`.cached_course`), whether the sandbox works here
(:mod:`.bwrap`), imports a self-check need not pay for (:mod:`.fast_imports`) and the old
spellings (:mod:`.deprecations`)."""
