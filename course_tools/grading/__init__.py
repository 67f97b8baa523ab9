"""The grading core: what a check is and how it reaches a verdict, one job per module.

- :mod:`.model`: the declaration model (Case, Mistake, Output, Exercise, the parts and seeds);
- :mod:`.calls`: calling a student's function quietly, on copies of its inputs;
- :mod:`.compare`: converting a result and comparing it with the expected one;
- :mod:`.diagnose`: naming the likely mistake behind a failing part;
- :mod:`.messages`: how values and failures are worded;
- :mod:`.parts`: running one part, :func:`~.parts.check_part`, which returns a result;
- :mod:`.judge`, :mod:`.session`, :mod:`.remote`, :mod:`.runner`, :mod:`.sandbox`: the judge,
  which runs the student's code in a sandboxed process of its own and checks the plain values
  that come back.

Nothing here knows the course's exercises: the judge and the checks receive them. The test
cells' ``check("name", name, "part")`` is :func:`course_tools.checks.check`, which looks them up.
"""

from ..deprecations import moved_names
from .model import PARTS
from .parts import CheckFailed, PartResult, check_part

__all__ = ["PARTS", "CheckFailed", "PartResult", "check_part"]

__getattr__ = moved_names(__name__)
