"""Imports a self-check need not pay for: a lazy stand-in for ``rfc3987_syntax``.

Why. ``jsonschema._format`` (imported by nbformat, nbgrader, jupyter-events …) does
``from rfc3987_syntax import is_valid_syntax`` at import time when the GPL ``rfc3987`` is not
installed, and ``rfc3987-syntax`` 1.1.0 compiles its Lark grammars when imported: about 1.5 s
of every process on this kind of machine (python-jsonschema/jsonschema issues 1392 and 1428).
The alternatives are closed to us: ``rfc3987`` is GPLv3+, and the MIT fork ``rfc3987-syntax2``
(which loads lazily) is not what jsonschema imports (its pull request 1521 was closed).

What. :func:`install` puts a stand-in module under the name ``rfc3987_syntax`` in
``sys.modules`` before anything imports jsonschema. Its ``is_valid_syntax`` imports the real
module on first use and forwards to it, so an "iri" / "iri-reference" format check gives the
real answer; nothing on the self-check's path makes one (nbformat validates without a format
checker), so the grammars are never compiled there.

When to drop it. When the installed jsonschema no longer imports ``rfc3987_syntax`` at import
time, or ``rfc3987_syntax`` no longer compiles its grammars when imported (check with
``python -X importtime -c "import jsonschema" 2>&1 | grep -E "rfc3987|lark"``).

``COURSE_TOOLS_EAGER_IMPORTS=1`` in the environment switches the stand-in off (the benchmark
measures the import time with and without it).
"""

from __future__ import annotations

import importlib
import os
import sys
import threading
import types

NAME = "rfc3987_syntax"
_lock = threading.Lock()


class _LazyModule(types.ModuleType):
    """``rfc3987_syntax`` until first used; then the real module, imported on demand."""

    __lazy_stand_in__ = True

    def __init__(self) -> None:
        super().__init__(
            NAME, "Lazy stand-in for rfc3987_syntax (course_tools.common.fast_imports)."
        )
        self._real: types.ModuleType | None = None

    def _load(self) -> types.ModuleType:
        with _lock:
            if self._real is None:
                if sys.modules.get(NAME) is self:
                    del sys.modules[NAME]  # so that the import below finds the real one
                try:
                    self._real = importlib.import_module(NAME)
                except BaseException:
                    sys.modules.setdefault(NAME, self)
                    raise
            return self._real

    def is_valid_syntax(self, term: str, value: str) -> bool:  # the name jsonschema imports
        return self._load().is_valid_syntax(term, value)

    def __getattr__(self, name: str):  # anything else: the real module's
        if name.startswith("__"):
            raise AttributeError(name)
        return getattr(self._load(), name)


def is_lazy(module: types.ModuleType | None = None) -> bool:
    """Whether ``rfc3987_syntax`` (or ``module``) is still the stand-in, its grammars unbuilt."""
    module = sys.modules.get(NAME) if module is None else module
    return bool(getattr(type(module), "__lazy_stand_in__", False)) and module._real is None


def install() -> bool:
    """Put the stand-in in place if it can still matter; return whether it is in place."""
    if os.environ.get("COURSE_TOOLS_EAGER_IMPORTS") == "1":
        return False
    if NAME in sys.modules or "jsonschema" in sys.modules:
        return is_lazy()  # too late (or done already): jsonschema holds what it imported
    module = _LazyModule()
    # ``from rfc3987_syntax import is_valid_syntax`` reads a plain function off the module.
    module.is_valid_syntax = module.is_valid_syntax
    sys.modules[NAME] = module
    return True
