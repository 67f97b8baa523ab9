"""The course machinery's old spellings, in two tables, and when they go.

Each keeps working, with a :class:`DeprecationWarning` naming its new home, until the release
:data:`REMOVED_IN`; a test fails once ``modernrobotics_lib.__version__`` (the version of the
distribution that ships both packages) reaches it.

- :data:`MOVED`: names that left a package, served by its ``__getattr__ = moved_names(__name__)``
  (PEP 562); the new home is imported only when an old spelling is used.
- :data:`MOVED_MODULES`: modules of 0.2.0 that now live in a subpackage by audience (0.3.0's
  split): ``from course_tools.checks import check``, the test cells of the exercises released in
  0.2.0, and ``python -m course_tools.selfcheck`` still work; :func:`install_module_aliases` (called
  by ``course_tools/__init__.py``) serves them.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import importlib.util
import sys
import warnings

#: The release in which the spellings below are removed.
REMOVED_IN = "0.3.0"

#: Module -> {name: the module it moved to}. ``from course_tools.grading import check`` is what
#: the test cells of the exercises released in 0.1.0 say; a student's copy keeps its cells.
MOVED = {
    "course_tools.grading": {
        "check": "course_tools.grading.checks",
        "PARTS": "course_tools.checking",
        "CheckFailed": "course_tools.checking",
        "PartResult": "course_tools.checking",
        "check_part": "course_tools.checking",
    },
}

#: Old module (or package: its submodules move with it) -> its new home.
MOVED_MODULES = {
    "course_tools.cells": "course_tools.common.cells",
    "course_tools.deprecations": "course_tools.common.deprecations",
    "course_tools.scratch": "course_tools.common.scratch",
    "course_tools.cached_course": "course_tools.common.cached_course",
    "course_tools.fast_imports": "course_tools.common.fast_imports",
    "course_tools.grading.model": "course_tools.checking.model",
    "course_tools.grading.calls": "course_tools.checking.calls",
    "course_tools.grading.compare": "course_tools.checking.compare",
    "course_tools.grading.diagnose": "course_tools.checking.diagnose",
    "course_tools.grading.messages": "course_tools.checking.messages",
    "course_tools.grading.parts": "course_tools.checking.parts",
    "course_tools.grading.cases": "course_tools.authoring.cases",
    "course_tools.checks": "course_tools.grading.checks",
    "course_tools.selfcheck": "course_tools.student.selfcheck",
    "course_tools.workspace": "course_tools.student.workspace",
    "course_tools.lab_validate": "course_tools.student.lab_validate",
    "course_tools.autograde": "course_tools.grading.autograde",
    "course_tools.kernel": "course_tools.grading.kernel",
    "course_tools.quiet_cells": "course_tools.grading.quiet_cells",
    "course_tools.save_grades": "course_tools.grading.save_grades",
    "course_tools.metadata_check": "course_tools.grading.metadata_check",
    "course_tools.feedback": "course_tools.grading.feedback",
    "course_tools.grade": "course_tools.grading.grade",
    "course_tools.gradebook_lock": "course_tools.grading.gradebook_lock",
    "course_tools.integrity": "course_tools.grading.integrity",
    "course_tools.report": "course_tools.grading.report",
    "course_tools.exercises": "course_tools.authoring.exercises",
    "course_tools.build_exercises": "course_tools.authoring.build_exercises",
    "course_tools.build_course": "course_tools.authoring.build_course",
    "course_tools.instructions": "course_tools.authoring.instructions",
    "course_tools.figures": "course_tools.authoring.figures",
    "course_tools.banks": "course_tools.authoring.banks",
    "course_tools.bankcheck": "course_tools.authoring.bankcheck",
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


def new_home(old: str) -> str | None:
    """The module an old module name moved to, or None."""
    for moved, home in MOVED_MODULES.items():
        if old == moved or old.startswith(moved + "."):
            return home + old[len(moved) :]
    return None


def _moved_message(old: str, home: str) -> str:
    return f"{old} moved to {home}; the old spelling goes away in {REMOVED_IN}"


class _MovedModuleLoader(importlib.abc.Loader):
    """Loads an old module name as the module object of its new home (one module, two names), and
    runs the new home for ``python -m OLD``."""

    def __init__(self, old: str, home: str):
        self.old, self.home = old, home

    def create_module(self, spec):
        # stacklevel 2: the import statement (warnings skips importlib's own frames)
        warnings.warn(_moved_message(self.old, self.home), DeprecationWarning, stacklevel=2)
        module = importlib.import_module(self.home)
        self._spec = module.__spec__
        return module

    def exec_module(self, module):
        """The new home ran when it was imported; importlib gave it the old name's spec, which
        is put back (relative imports and pickling read it)."""
        module.__spec__ = self._spec

    def get_code(self, fullname):  # what runpy runs for `python -m OLD`
        source = (
            "import runpy, warnings\n"
            f"warnings.warn({_moved_message(self.old, self.home)!r}, DeprecationWarning)\n"
            f"runpy.run_module({self.home!r}, run_name='__main__', alter_sys=True)\n"
        )
        return compile(source, f"<moved to {self.home}>", "exec")

    def is_package(self, fullname):
        return False


class _MovedModuleFinder(importlib.abc.MetaPathFinder):
    """Last on ``sys.meta_path``: reached only by names no real module has."""

    def find_spec(self, fullname, path=None, target=None):
        home = new_home(fullname)
        if home is None or importlib.util.find_spec(home) is None:
            return None
        return importlib.machinery.ModuleSpec(fullname, _MovedModuleLoader(fullname, home))


def install_module_aliases() -> None:
    if not any(isinstance(f, _MovedModuleFinder) for f in sys.meta_path):
        sys.meta_path.append(_MovedModuleFinder())
