"""How a returned value is checked, shared by the student's checks, the judge and the
declarations; it holds no exercise and no answer.

- :mod:`.model`: the declaration model (Case, Mistake, Output, Exercise, the parts and seeds);
- :mod:`.calls`: calling a student's function quietly, on copies of its inputs;
- :mod:`.compare`: converting a result and comparing it with the expected one;
- :mod:`.diagnose`: naming the likely mistake behind a failing part;
- :mod:`.messages`: how values and failures are worded;
- :mod:`.comparators`: the comparators an exercise may declare (answers right in two forms);
- :mod:`.example_data`: the visible checks as the data a release carries;
- :mod:`.parts`: running one part, :func:`~.parts.check_part`, which returns a result.
"""

from .model import PARTS
from .parts import CheckFailed, PartResult, check_part

__all__ = ["PARTS", "CheckFailed", "PartResult", "check_part"]
