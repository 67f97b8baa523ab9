"""Which code cells show nothing when a kernel runs them, read from their source alone.

The grader's kernel runs a notebook for its feedback only (the judge's verdicts decide the points).
When every cell it would run only imports numpy or the standard library's maths, defines functions
and names constants, that run shows nothing: no output, no error, no warning. Then
:mod:`course_tools.grading.kernel` does not start a kernel at all (0.8 core-seconds of a notebook).

The reading is conservative: a cell is quiet only if it is made of the statements below, and
every expression its statements evaluate (a default value, an annotation, a constant) is one
that cannot fail; anything else, a magic, a call, a decorator, a name not bound before, an
attribute that may not exist or warns, a syntax warning, makes it loud, and the kernel runs.
Nothing of the student's source is run here: names are looked up, attributes read from
modules the grader has imported already, and the source compiled. A file beside the notebook
that a kernel would import (a ``numpy.py``) makes every cell loud.
"""

from __future__ import annotations

import ast
import builtins
import importlib
import sys
import types
import warnings
from collections.abc import Iterable
from pathlib import Path

#: The modules a quiet cell may import, as a kernel imports them without a word.
QUIET_MODULES = frozenset({"numpy", "math", "cmath", "typing", "itertools", "functools"})
#: Builtins whose subscript (``tuple[float, float]``) makes a generic alias of anything.
_GENERICS = frozenset({"list", "tuple", "dict", "set", "frozenset", "type"})
#: What a name is bound to when its value does not matter (a function of the cell's own).
_DEFINED = object()


class _Loud(Exception):
    """This statement may show something, or cannot be read as quiet."""


#: What a kernel may import or run, beside the notebook, in place of its own modules (with a
#: folder, which may be a package, and any file named like a module of QUIET_MODULES).
_IMPORTABLE = frozenset({".py", ".pyc", ".pyw", ".so", ".pyd", ".pth", ".zip", ".egg"})


def shows_nothing(sources: Iterable[str], folder: Path | None = None) -> bool:
    """Whether a kernel running these cells, in this order, shows nothing at all. ``folder``
    is the one the kernel works in: a file there that Python imports (``numpy.py``,
    ``ipykernel_launcher.py``, a package) may show anything, and no cell is quiet then."""
    if folder is not None and any(_importable(p) for p in folder.iterdir()):
        return False
    names: dict[str, object] = {}
    try:
        for source in sources:
            _read_cell(source, names)
    except _Loud:
        return False
    return True


def _importable(path: Path) -> bool:
    return (
        path.is_dir() or path.suffix in _IMPORTABLE or path.name.partition(".")[0] in QUIET_MODULES
    )


def _read_cell(source: str, names: dict[str, object]) -> None:
    try:
        with warnings.catch_warnings():  # a SyntaxWarning is printed by the kernel
            warnings.simplefilter("error")
            tree = ast.parse(source)
            compile(tree, "<cell>", "exec", dont_inherit=True)
    except (SyntaxError, Warning, ValueError, RecursionError, MemoryError) as e:
        raise _Loud from e  # a magic or a shell escape does not parse as Python either
    body = tree.body
    for index, statement in enumerate(body):
        last = index == len(body) - 1
        _read_statement(statement, names, last)


def _read_statement(node: ast.stmt, names: dict[str, object], last: bool) -> None:
    if isinstance(node, ast.Pass):
        return
    if isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant) and not last:
        return  # a docstring; as the last statement IPython would show its value
    if isinstance(node, ast.Import):
        for alias in node.names:  # ``import a.b`` binds ``a``; ``import a.b as c`` binds a.b
            module = _module(alias.name)
            if alias.asname:
                names[alias.asname] = module
            else:
                top = alias.name.partition(".")[0]
                names[top] = _module(top)
        return
    if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
        module = _module(node.module)
        for alias in node.names:
            if alias.name == "*":
                raise _Loud
            names[alias.asname or alias.name] = _attribute(module, alias.name)
        return
    if isinstance(node, ast.FunctionDef) and not node.decorator_list:
        _read_signature(node.args, node.returns, names)
        names[node.name] = _DEFINED
        return
    if isinstance(node, ast.Assign) and all(isinstance(t, ast.Name) for t in node.targets):
        value = _value(node.value, names)
        names.update({t.id: value for t in node.targets})
        return
    if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and node.simple:
        _annotation(node.annotation, names)
        if node.value is not None:  # ``x: float`` alone binds nothing
            names[node.target.id] = _value(node.value, names)
        return
    raise _Loud


def _read_signature(args: ast.arguments, returns, names) -> None:
    for default in [*args.defaults, *(d for d in args.kw_defaults if d is not None)]:
        _value(default, names)
    every = [*args.posonlyargs, *args.args, *args.kwonlyargs, args.vararg, args.kwarg]
    for arg in every:
        if arg is not None and arg.annotation is not None:
            _annotation(arg.annotation, names)
    if returns is not None:
        _annotation(returns, names)


def _module(name: str) -> types.ModuleType:
    """The module ``name`` if a kernel imports it quietly: one of :data:`QUIET_MODULES`, or a
    submodule of one that the grader has imported already (nothing new is imported here on a
    student's word but those modules themselves)."""
    if name.partition(".")[0] not in QUIET_MODULES:
        raise _Loud
    if name in sys.modules:
        return sys.modules[name]
    if "." in name:
        raise _Loud
    return importlib.import_module(name)


def _attribute(value, name: str):
    """``value.name`` of a module's object, if reading it neither fails nor warns."""
    if not isinstance(value, (types.ModuleType, type)):
        raise _Loud
    try:
        with warnings.catch_warnings():  # numpy's deprecated names warn when read
            warnings.simplefilter("error")
            return getattr(value, name)
    except Exception as e:  # an AttributeError, a deprecation, a lazy import that fails
        raise _Loud from e


def _value(node: ast.expr, names):
    """What a constant-like expression evaluates to: a literal, a signed number, a bound name,
    a module's attribute, or a tuple or list of those."""
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        number = _value(node.operand, names)
        if isinstance(number, (int, float, complex)) and not isinstance(number, bool):
            return -number if isinstance(node.op, ast.USub) else number
        raise _Loud
    if isinstance(node, (ast.Tuple, ast.List)):
        return tuple(_value(e, names) for e in node.elts)
    if isinstance(node, ast.Name):
        if node.id in names:
            return names[node.id]
        if hasattr(builtins, node.id):
            return getattr(builtins, node.id)
        raise _Loud  # a NameError in the kernel
    if isinstance(node, ast.Attribute):
        return _attribute(_value(node.value, names), node.attr)
    raise _Loud


def _annotation(node: ast.expr, names) -> None:
    """An annotation that evaluates without an error: a value as above, ``X | Y`` of types or
    None, or a builtin generic (``tuple[...]``) of annotations."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.BitOr):
        for side in (node.left, node.right):
            if not _is_type(side, names):
                raise _Loud
        return
    if isinstance(node, ast.Subscript):
        base = node.value
        if not (isinstance(base, ast.Name) and base.id in _GENERICS and base.id not in names):
            raise _Loud
        inner = node.slice.elts if isinstance(node.slice, ast.Tuple) else [node.slice]
        for item in inner:
            _annotation(item, names)
        return
    _value(node, names)


def _is_type(node: ast.expr, names) -> bool:
    """Whether ``node`` evaluates to a type, None or a builtin generic (what ``|`` takes)."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.BitOr):
        return _is_type(node.left, names) and _is_type(node.right, names)
    if isinstance(node, ast.Subscript):
        _annotation(node, names)
        return True
    value = _value(node, names)
    return value is None or isinstance(value, type)
