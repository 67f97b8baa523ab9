"""The course machinery's old spellings, in one table, and when they go.

Each keeps working, with a :class:`DeprecationWarning` naming its new home, until the release
:data:`REMOVED_IN`; a test fails once ``modernrobotics_lib.__version__`` (the version of the
distribution that ships both packages) reaches it. A package whose names moved serves them with
``__getattr__ = moved_names(__name__)`` (PEP 562); the new home is imported only when an old
spelling is used.
"""

from __future__ import annotations

import importlib
import warnings

#: The release in which the spellings below are removed.
REMOVED_IN = "0.3.0"

#: Module -> {name: the module it moved to}. ``from course_tools.grading import check`` is what
#: the test cells of the exercises released in 0.1.0 say; a student's copy keeps its cells.
MOVED = {
    "course_tools.grading": {"check": "course_tools.checks"},
}


def moved_names(module_name: str):
    """A module ``__getattr__`` that serves the names that moved out of ``module_name``."""
    table = MOVED[module_name]

    def __getattr__(name):
        if name not in table:
            raise AttributeError(f"module {module_name!r} has no attribute {name!r}")
        home = table[name]
        warnings.warn(
            f"{module_name}.{name} moved to {home}.{name} (from {home} import {name}); "
            f"the old spelling goes away in {REMOVED_IN}",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(importlib.import_module(home), name)

    return __getattr__
