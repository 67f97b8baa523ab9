"""Submissions that look alike: solution cells that are the same code up to names.

Per task (a graded function) the student's solution cell, as graded (the autograded notebook's
code cell with nbgrader ``solution`` metadata and grade id ``<function>-solution``), is
normalised: parsed with :mod:`ast` (comments and formatting go), its docstrings and other bare
strings dropped, and every name the cell binds (the functions and classes it defines, their
parameters, assigned names, loop, ``with``, ``except`` and comprehension targets) renamed
``_0``, ``_1`` ... by order of first appearance. Attribute names,
imported names and the names the cell does not bind stay: ``np.cos``, ``expm``, ``abs``,
``TOLERANCE``. Two cells are

- an **exact** match when their normalised trees are equal;
- a **near** match when the :class:`difflib.SequenceMatcher` ratio of their normalised tokens
  (the normalised tree written back as code, the given ``def`` lines left out, tokenised) is
  at least :data:`NEAR`, 0.9. In the banks (tests/banks/) the different correct
  implementations of a function score at most 0.88 with one another (scene_exp_coords'
  two that share two of their three lines); an entry that is the reference solution changed
  in one place scores 0.92 to 0.98 with it.

Left out, since honest students write the same there: the tasks whose reference solution is
short, and every short cell: each of its functions a single statement (a ``return`` of one
expression), or fewer than :data:`MIN_NODES` nodes. That leaves out the choice tasks whose
answer is a string or a table of strings (multiplication_side, count_logs) but keeps those
that compute their choice at length (classify_4x4); it leaves out the release's stub too (a
docstring and ``raise NotImplementedError()``: 7 nodes), which is no copy. A cell equal to the
reference solution after normalising is reported as that, not paired with the other such
cells; a cell near it is named as near it, and two cells near it are no near pair: the
reference's way is what they share (equal, they are an exact pair).

A cell that does not parse is compared by its tokens (up to where tokenising stops, comments
dropped, every name but keywords, builtins and attributes renamed), with the other cells that
do not parse only: their tokens are not those of code written back from a tree. A cell longer
than :data:`MAX_CHARS` is not compared.
"""

from __future__ import annotations

import ast
import builtins
import difflib
import functools
import io
import itertools
import keyword
import tokenize
from dataclasses import dataclass, field

import nbformat

from ..common import cells as nbcells

#: The least similarity of a near match (SequenceMatcher ratio of the normalised tokens).
NEAR = 0.9
#: The fewest nodes (expression contexts not counted) of a cell that is compared: about three
#: lines. Under it are the references that transcribe a formula given in the text in two or three
#: lines, which honest students write alike (rp_to_transform 40, is_rotation 47, four_bar_loop
#: 48); from it up they hold a branch, a loop or several steps (linkage_dof 51, rodrigues 64,
#: log_so3 177).
MIN_NODES = 50
#: The fewest tokens of a cell that does not parse and is compared: about what MIN_NODES nodes
#: are written in (the references' cells have 1.5 tokens a node, the median; four_bar_loop's 48
#: nodes are 72 tokens, is_rotation's 47 are 67).
MIN_TOKENS = 70
#: The longest cell compared: about twenty times the longest reference solution (log_se3, 945
#: characters), so that no cell makes the quadratic ratio take minutes.
MAX_CHARS = 20_000
#: How a normalised name is written: ``_0``, ``_1`` ... (no student writes these).
CANONICAL = "_{}"
BUILTINS = frozenset(dir(builtins))


@dataclass(frozen=True)
class Normal:
    """A cell normalised: its key (equal keys are an exact match), its tokens, its size."""

    key: str
    tokens: tuple[str, ...]
    nodes: int
    parsed: bool
    short: bool


@dataclass(frozen=True)
class Pair:
    """Two students whose cells of one task look alike."""

    first: str
    second: str
    similarity: float

    @property
    def exact(self) -> bool:
        return self.similarity == 1.0


@dataclass
class TaskLikeness:
    """What one task's cells look like: the pairs, and who wrote the reference solution."""

    task: str
    left_out: str | None = None  # why the task is not compared
    sources: dict[str, str] = field(default_factory=dict)  # student -> cell, as written
    pairs: list[Pair] = field(default_factory=list)  # most similar first
    as_reference: list[str] = field(default_factory=list)
    near_reference: list[str] = field(default_factory=list)  # a near match of the reference
    compared: int = 0  # cells compared (not short)


# -- normalising ---------------------------------------------------------------------------------


def bound_names(tree: ast.AST) -> set[str]:
    """The names a cell binds itself, imports excepted (``np`` stays ``np``)."""
    names, imported = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, (ast.Store, ast.Del)):
            names.add(node.id)
        elif isinstance(node, ast.ExceptHandler) and node.name:
            names.add(node.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            imported.update((a.asname or a.name).split(".")[0] for a in node.names)
    return names - imported


def is_bare_string(stmt: ast.stmt) -> bool:
    """A docstring, or a string written as a comment."""
    return (
        isinstance(stmt, ast.Expr)
        and isinstance(stmt.value, ast.Constant)
        and isinstance(stmt.value.value, str)
    )


def drop_bare_strings(tree: ast.AST) -> None:
    """Drop the docstrings and other bare strings from every block of the tree."""
    for node in ast.walk(tree):
        for attr in ("body", "orelse", "finalbody"):
            block = getattr(node, attr, None)
            if isinstance(block, list) and block and isinstance(block[0], ast.stmt):
                kept = [s for s in block if not is_bare_string(s)]
                setattr(node, attr, kept or ([ast.Pass()] if attr == "body" else []))


#: The field that holds a name, per kind of node that may name one of the cell's own names (a
#: keyword argument: a call of the cell's own function by a parameter's name).
NAME_FIELD = {
    ast.FunctionDef: "name",
    ast.AsyncFunctionDef: "name",
    ast.ClassDef: "name",
    ast.arg: "arg",
    ast.Name: "id",
    ast.keyword: "arg",
    ast.ExceptHandler: "name",
}


def in_order(tree: ast.AST):
    """The nodes of a tree depth first, each node's fields in order: the order of the source
    (``x = y`` meets ``x`` first, ``f(a, k=b)`` meets ``f``, ``a``, ``b``), without recursion."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(list(ast.iter_child_nodes(node))))


def rename(tree: ast.AST) -> None:
    """Rename the cell's own names ``_0``, ``_1`` ... by first appearance, so that two trees
    equal up to names come out equal, and a statement added at the end renames nothing above
    it (a breadth-first order would: the near matches need this)."""
    own, canonical = bound_names(tree), {}

    def new(old):
        if old not in own:
            return old
        return canonical.setdefault(old, CANONICAL.format(len(canonical)))

    for node in in_order(tree):
        attr = NAME_FIELD.get(type(node))
        if attr and getattr(node, attr):
            setattr(node, attr, new(getattr(node, attr)))
        elif isinstance(node, (ast.Global, ast.Nonlocal)):
            node.names = [new(n) for n in node.names]


def size(tree: ast.AST) -> int:
    """The nodes of a tree, expression contexts (Load, Store) not counted."""
    return sum(not isinstance(n, ast.expr_context) for n in ast.walk(tree))


def functions(tree: ast.Module) -> list[ast.FunctionDef]:
    return [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


def is_one_statement(tree: ast.Module) -> bool:
    """Each function of the cell is one statement (a single ``return`` of one expression)."""
    defs = functions(tree)
    return bool(defs) and all(len(f.body) == 1 for f in defs)


def without_headers(tree: ast.Module) -> ast.Module:
    """The cell with its functions' bodies in place of the functions: the header (``def``,
    the name and the parameters) is the release's, the same in every cell, and would make
    short cells look alike."""
    body = []
    for stmt in tree.body:
        is_def = isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef))
        body += stmt.body if is_def else [stmt]
    return ast.Module(body=body, type_ignores=[])


def renamable(name: str, before: list[str]) -> bool:
    """A name token (after the tokens ``before``) that is no keyword, builtin or attribute."""
    attribute = bool(before) and before[-1] == "."
    return not (attribute or keyword.iskeyword(name) or name in BUILTINS)


def code_tokens(code: str, rename: bool = False) -> tuple[str, ...]:
    """The tokens of ``code``, layout (comments, blank lines) dropped, up to where it stops
    tokenising (an unclosed bracket or string); with ``rename``, every name but keywords,
    builtins and attributes renamed by first appearance."""
    out, names = [], {}
    skip = {tokenize.COMMENT, tokenize.NL, tokenize.ENCODING, tokenize.ENDMARKER}
    try:
        for tok in tokenize.generate_tokens(io.StringIO(code).readline):
            if tok.type in skip:
                continue
            text = tok.string if tok.string.strip() else tokenize.tok_name[tok.type]
            if rename and tok.type == tokenize.NAME and renamable(text, out):
                text = names.setdefault(text, CANONICAL.format(len(names)))
            out.append(text)
    except (tokenize.TokenError, SyntaxError):  # IndentationError is a SyntaxError
        pass
    return tuple(out)


@functools.lru_cache(maxsize=4096)  # many cells are the same text: the stub, the reference
def normalise(source: str) -> Normal:
    """The cell normalised (by its tokens when it does not parse, or nests too deep for the
    parser or for :func:`ast.unparse`: ``1+1+...`` 50,000 times)."""
    try:
        tree = ast.parse(source)
        drop_bare_strings(tree)
        rename(tree)
        tokens = code_tokens(ast.unparse(without_headers(tree)))
        key = ast.dump(tree)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return unparsed(source)
    nodes = size(tree)
    return Normal(key, tokens, nodes, True, nodes < MIN_NODES or is_one_statement(tree))


def unparsed(source: str) -> Normal:
    """A cell that does not parse, by its token stream (its size: its tokens)."""
    tokens = code_tokens(source, rename=True)
    return Normal("\n".join(tokens), tokens, len(tokens), False, len(tokens) < MIN_TOKENS)


def similarity(a: Normal, b: Normal) -> float:
    """1 for an exact match, else the ratio of the token sequences (0 for a parsed cell and an
    unparsed one: their tokens are not alike by construction)."""
    if a.key == b.key:
        return 1.0
    if a.parsed != b.parsed:
        return 0.0
    # autojunk off: it would take the commonest tokens ("(", ",") for junk past 200 tokens.
    matcher = difflib.SequenceMatcher(None, a.tokens, b.tokens, autojunk=False)
    if matcher.real_quick_ratio() < NEAR or matcher.quick_ratio() < NEAR:
        return 0.0  # the upper bounds are cheap; ratio() is quadratic
    return matcher.ratio()


# -- comparing a class ---------------------------------------------------------------------------


def solution_cells(nb: nbformat.NotebookNode) -> dict[str, str]:
    """Task -> the source of its solution cell (grade id ``<task>-solution``) in a notebook."""
    suffix = "-solution"
    return {
        nbcells.grade_id(c).removesuffix(suffix): c.source
        for c in nb.cells
        if c.cell_type == "code" and nbcells.is_solution(c) and nbcells.grade_id(c).endswith(suffix)
    }


def group(result: TaskLikeness, ref: Normal | None) -> dict[str, tuple[Normal, list[str]]]:
    """The compared cells of ``result.sources`` by normalised key: the normal form and the
    students (in order); the reference's students taken out into ``result.as_reference`` and
    those near it named in ``result.near_reference``."""
    groups: dict[str, tuple[Normal, list[str]]] = {}
    for student, source in sorted(result.sources.items()):
        if len(source) > MAX_CHARS:
            continue
        cell = normalise(source)
        if cell.short:  # the release's stub is short
            continue
        result.compared += 1
        if ref is not None and cell.key == ref.key:
            result.as_reference.append(student)
            continue
        if ref is not None and similarity(cell, ref) >= NEAR:
            result.near_reference.append(student)
        groups.setdefault(cell.key, (cell, []))[1].append(student)
    return groups


def compare_task(task: str, sources: dict[str, str], reference: str | None) -> TaskLikeness:
    """The task's pairs of alike cells (``sources``: student -> cell) and the students who
    wrote the reference solution or near it; nothing when the reference solution is short.
    Two cells that are both near the reference are no near pair: the reference's way is what
    they share (they are an exact pair when they are equal)."""
    result = TaskLikeness(task, sources=dict(sources))
    ref = normalise(reference) if reference is not None else None
    if ref is not None and ref.short:
        result.left_out = f"its reference solution is short: {ref.nodes} nodes"
        return result
    groups = list(group(result, ref).values())
    near_ref = set(result.near_reference)
    for _, students in groups:
        result.pairs += [Pair(a, b, 1.0) for a, b in itertools.combinations(students, 2)]
    for (na, sa), (nb, sb) in itertools.combinations(groups, 2):
        if sa[0] in near_ref and sb[0] in near_ref:
            continue
        ratio = similarity(na, nb)
        if ratio >= NEAR:
            result.pairs += [Pair(*sorted((a, b)), ratio) for a in sa for b in sb]
    result.pairs.sort(key=lambda p: (-p.similarity, p.first, p.second))
    return result
