"""Submissions that look alike: solution cells that are the same code up to names.

Per task (a graded function) the student's solution cell, as graded (the autograded notebook's
code cell with nbgrader ``solution`` metadata and grade id ``<function>-solution``), is
normalised: parsed with :mod:`ast` (comments and formatting go), its docstrings and other bare
strings dropped, and every name the cell binds (the functions and classes it defines, their
parameters, assigned names, loop, ``with``, ``except`` and comprehension targets) renamed
``_0``, ``_1`` ... in the order the tree meets them. Attribute names, imported names and the
names the cell does not bind stay: ``np.cos``, ``expm``, ``abs``, ``TOLERANCE``. Two cells are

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
reference solution after normalising is reported as that, not paired with the other such cells.

A cell that does not parse is compared by its tokens (up to where tokenising stops, comments
dropped, every name but keywords, builtins and attributes renamed), with the other cells that
do not parse only: their tokens are not those of code written back from a tree.
"""

from __future__ import annotations

import ast
import builtins
import difflib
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


class Renamer(ast.NodeTransformer):
    """Renames the cell's own names by first appearance (fields in source order) and drops bare
    strings from every block."""

    def __init__(self, own: set[str]):
        self.own, self.names = own, {}

    def name(self, old: str) -> str:
        if old not in self.own:
            return old
        return self.names.setdefault(old, CANONICAL.format(len(self.names)))

    def generic_visit(self, node):
        for attr in ("body", "orelse", "finalbody"):
            block = getattr(node, attr, None)
            if isinstance(block, list) and block and isinstance(block[0], ast.stmt):
                kept = [s for s in block if not is_bare_string(s)]
                setattr(node, attr, kept or ([ast.Pass()] if attr == "body" else []))
        return super().generic_visit(node)

    def visit_FunctionDef(self, node):
        node.name = self.name(node.name)
        return self.generic_visit(node)

    visit_AsyncFunctionDef = visit_ClassDef = visit_FunctionDef

    def visit_arg(self, node):
        node.arg = self.name(node.arg)
        return self.generic_visit(node)

    def visit_Name(self, node):
        node.id = self.name(node.id)
        return node

    def visit_keyword(self, node):
        if node.arg is not None:  # a call of the cell's own function by a parameter's name
            node.arg = self.name(node.arg)
        return self.generic_visit(node)

    def visit_ExceptHandler(self, node):
        if node.name:
            node.name = self.name(node.name)
        return self.generic_visit(node)

    def visit_Global(self, node):
        node.names = [self.name(n) for n in node.names]
        return node

    visit_Nonlocal = visit_Global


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


def normalise(source: str) -> Normal:
    """The cell normalised (by its tokens when it does not parse)."""
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError):
        return unparsed(source)
    Renamer(bound_names(tree)).visit(tree)
    nodes = size(tree)
    short = nodes < MIN_NODES or is_one_statement(tree)
    tokens = code_tokens(ast.unparse(without_headers(tree)))
    return Normal(ast.dump(tree), tokens, nodes, True, short)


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


def compare_task(task: str, sources: dict[str, str], reference: str | None) -> TaskLikeness:
    """The task's pairs of alike cells (``sources``: student -> cell) and the students who
    wrote the reference solution; nothing when the reference solution is short."""
    result = TaskLikeness(task, sources=dict(sources))
    ref = normalise(reference) if reference is not None else None
    if ref is not None and ref.short:
        result.left_out = f"its reference solution is short: {ref.nodes} nodes"
        return result
    groups: dict[str, list[str]] = {}  # normalised key -> its students
    normal: dict[str, Normal] = {}
    for student, source in sorted(sources.items()):
        cell = normalise(source)
        if cell.short:  # the release's stub among them
            continue
        result.compared += 1
        if ref is not None and cell.key == ref.key:
            result.as_reference.append(student)
            continue
        groups.setdefault(cell.key, []).append(student)
        normal[cell.key] = cell
    for students in groups.values():
        result.pairs += [Pair(a, b, 1.0) for a, b in itertools.combinations(students, 2)]
    for ka, kb in itertools.combinations(groups, 2):
        ratio = similarity(normal[ka], normal[kb])
        if ratio >= NEAR:
            result.pairs += [Pair(*sorted((a, b)), ratio) for a in groups[ka] for b in groups[kb]]
    result.pairs.sort(key=lambda p: (-p.similarity, p.first, p.second))
    return result
