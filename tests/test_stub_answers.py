"""No released stub carries its answer.

nbgrader strips what lies between ``### BEGIN SOLUTION`` and ``### END SOLUTION``; the rest of
the solution function, its signature and its docstring, is the student's stub in
``exercises/``. A docstring must therefore say what goes in and what comes out (shapes, frames,
units), never how to compute it. Two checks, for every task:

1. The answer's sub-expressions. From the solution body between the markers (the declaration's
   ``solution_source()``), every sub-expression that carries a piece of the answer: a binary
   operation (``@``, ``*``, ``+``, ``-``, ``/``, ``**``, ...), a comparison, a unary minus of
   something other than a number, a call (``np.cross(p, f)``, ``rot_z(pan)``), a transpose
   ``x.T`` and an entry ``key: value`` of a dict literal (a choice's answer table). Each is
   written three ways: as code (``ast.unparse``), and as maths, with numpy's conversions
   (``np.asarray(x, dtype=float)``, ``float(x)``) dropped, ``x.T`` as ``x^T``, a product as two
   factors side by side (or with ``.`` for ``@``), ``np.cross(a, b)`` as ``a x b``,
   ``np.linalg.norm(x)`` as ``|x|``, ``np.eye(n)`` as ``I`` and ``np.`` dropped (so
   ``np.asarray(R_sc, dtype=float).T @ np.asarray(R_sb, dtype=float)`` is also
   ``R_sc^T R_sb``). Spaces do not count: both sides are compared as sequences of tokens (names,
   numbers, single symbols). A writing of one token only (a bare name, such as a parameter)
   says nothing and is not checked. None may occur in the stub.
2. Formula patterns in the docstring's maths (:data:`FORMULA`): ``@``, numpy calls and ``.T``, a
   transpose or inverse (``^T``, ``^-1``), two matrices or a matrix and a vector side by side
   (``R_ab R_bc``, ``[p] R``, ``R^T p``), a cross or dot product (``z_b x x_b``,
   ``omega . v``), arithmetic (``+``, ``*``, ``/``, a binary ``-``, ``-R``, a norm ``|v|``), an
   equation (``=``), a function's notation (``Rot(z_s, pan)``, ``e^{...}``; not the groups
   ``SO(3)``, ``SE(3)``), a block matrix (``[[R, p], [0, 1]]``) and the name of a library
   function or of another task (``log_so3``).

A parameter's name alone (``R_sc (3x3)``) is fine: what may not appear is an expression that
combines names.
"""

from __future__ import annotations

import ast
import re
import textwrap
from pathlib import Path

import nbformat
import pytest

import modernrobotics_lib as ml
from course_tools.authoring.exercises import ASSIGNMENT_OF, EXERCISES

ROOT = Path(__file__).resolve().parent.parent

# -- 1. the answer's sub-expressions -------------------------------------------------------------

#: Conversions that carry no answer: ``np.asarray(x, dtype=float)`` is written ``x``.
CONVERSIONS = {"np.asarray", "np.array", "np.float64", "float", "int", "bool"}
PRECEDENCE = {ast.Add: 1, ast.Sub: 1, ast.Mult: 2, ast.MatMult: 2, ast.Div: 2, ast.Pow: 4}
SYMBOL = {ast.Add: "+", ast.Sub: "-", ast.Div: "/", ast.Pow: "^", ast.Mod: "%", ast.FloorDiv: "//"}


def maths(node: ast.AST, matmul: str = "") -> str:
    """``node`` written as maths: ``R.T @ p`` is ``R^T p`` (``R^T . p`` with ``matmul="."``)."""

    def sub(child: ast.AST, parent: int, right: bool = False) -> str:
        text = maths(child, matmul)
        if isinstance(child, ast.BinOp):
            level = PRECEDENCE.get(type(child.op), 3)
            if level < parent or (right and level == parent):
                return f"({text})"
        return text

    if isinstance(node, ast.Attribute):
        if node.attr == "T":
            return sub(node.value, 5) + "^T"
        if isinstance(node.value, ast.Name) and node.value.id in ("np", "math"):
            return node.attr
    if isinstance(node, ast.BinOp):
        level = PRECEDENCE.get(type(node.op), 3)
        left, right = sub(node.left, level), sub(node.right, level, right=True)
        if isinstance(node.op, ast.Mult | ast.MatMult):
            op = matmul if isinstance(node.op, ast.MatMult) else ""
            return f"{left} {op} {right}"
        return f"{left} {SYMBOL.get(type(node.op), '?')} {right}"
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        return "-" + sub(node.operand, 3)
    if isinstance(node, ast.Call):
        name = ast.unparse(node.func)
        args = [maths(a, matmul) for a in node.args]
        if name in CONVERSIONS and len(node.args) == 1:
            return args[0]
        if name == "np.cross" and len(args) == 2:
            return f"{sub(node.args[0], 3)} x {sub(node.args[1], 3)}"
        if name == "np.linalg.norm" and len(args) == 1:
            return f"|{args[0]}|"
        if name == "np.eye":
            return "I"
        return f"{name.removeprefix('np.linalg.').removeprefix('np.')}({', '.join(args)})"
    return ast.unparse(node)


def tokens(text: str) -> tuple[str, ...]:
    """``text`` as names, numbers and single symbols: spaces do not count."""
    return tuple(re.findall(r"\w+|[^\w\s]", normalised(text)))


def normalised(text: str) -> str:
    """Maths written one way: ``R^{T}``, ``Rᵀ`` and ``R^\\top`` are ``R^T``, ``×`` is ``x``;
    strings are quoted with ``'``."""
    pairs = (("ᵀ", "^T"), ("⁻¹", "^-1"), ("×", " x "), ("·", " . "), ("−", "-"), ('"', "'"))
    for old, new in pairs:
        text = text.replace(old, new)
    text = re.sub(r"\^\s*\\(?:top|mathsf\s*\{?\s*T\s*\}?)", "^T", text)
    return re.sub(r"\^\s*\{([^{}]*)\}", r"^\1", text)


def answer_pieces(body: str) -> dict[tuple[str, ...], str]:
    """The answer-carrying sub-expressions of the solution ``body``, as token sequences (each
    of its writings), with the code they come from."""
    pieces: dict[tuple[str, ...], str] = {}

    def add(node: ast.AST, *writings: str) -> None:
        code = ast.unparse(node)
        for text in (code, *writings):
            if len(tokens(text)) >= 2:
                pieces.setdefault(tokens(text), code)

    for node in ast.walk(ast.parse(textwrap.dedent(body))):
        if isinstance(node, ast.Dict):
            for key, value in zip(node.keys, node.values):
                if key is not None:
                    entry = f"{maths(key)}: {maths(value)}"
                    add(ast.Dict([key], [value]), entry, entry.replace("'", ""))
        elif (
            isinstance(node, ast.BinOp | ast.Compare | ast.Call)
            or (isinstance(node, ast.Attribute) and node.attr == "T")
            or (
                isinstance(node, ast.UnaryOp)
                and isinstance(node.op, ast.USub)
                and not isinstance(node.operand, ast.Constant)
            )
        ):
            add(node, maths(node), maths(node, matmul="."))
    return pieces


def occurs(needle: tuple[str, ...], haystack: tuple[str, ...]) -> bool:
    n = len(needle)
    return any(haystack[i : i + n] == needle for i in range(len(haystack) - n + 1))


def solution_body(source: str) -> str:
    """What nbgrader strips: the lines between the markers."""
    return source.split("### BEGIN SOLUTION", 1)[1].split("### END SOLUTION", 1)[0]


def pieces_in(stub: str, body: str) -> list[str]:
    text = tokens(stub)
    found = {code for piece, code in answer_pieces(body).items() if occurs(piece, text)}
    return sorted(found)


# -- 2. formula patterns in the docstring --------------------------------------------------------

GREEK = (
    r"(?:alpha|beta|gamma|delta|epsilon|eta|theta|kappa|lambda|mu|xi|rho|sigma|tau|phi|psi|omega)"
)
#: A matrix: [omega], [Ad_T] or a capital with a subscript (R, R_sb, T_ab), with a superscript.
MATRIX = r"(?:\[[^\[\]\n]+\]|\b[A-Z](?:_\w+)?\b)(?:\^[\w-]+)?"
#: A vector or a scalar in maths: a name with a subscript (p_s, theta_dot), a Greek letter, or
#: a lower-case letter other than "a" (and not the "s" of "the scene's").
VECTOR = rf"(?:\b[a-z]\w*_\w+\b|\b{GREEK}\b|(?<!')\b[b-z]\b)(?:\^[\w-]+)?"
OPERAND = rf"(?:{MATRIX}|{VECTOR})"

#: What a docstring may not hold, each with what it is.
FORMULA = {
    "a product written as code (@)": r"@",
    "a numpy or math call": r"\b(?:np|numpy|scipy|math)\.\w+",
    "a transpose written as code (.T)": r"\w\.T\b",
    "a transpose or an inverse": r"\^\s*(?:T\b|-\s*1\b)",
    "a product of two matrices, or a matrix and a vector": (
        rf"{MATRIX}[ \t]*(?:{MATRIX}|{VECTOR})|{VECTOR}[ \t]*{MATRIX}"
    ),
    "a cross or a dot product": rf"{OPERAND}\s+(?:x|\.)\s+{OPERAND}",
    "arithmetic": (
        rf"{OPERAND}\s*[+*/]\s*{OPERAND}|\S\s+-\s+\S|(?<![\w-])-\s*{MATRIX}|\|[^|\n]+\|"
    ),
    # Not the order of a vector's parts: theta = (theta1, theta2), V = (omega, v).
    "an equation": r"(?<![<>!=])=(?!\s*\([\w\s,]*\)(?![\w(])|=)",
    # Not the groups SO(3), SE(3), nor the output as a function of the inputs (see below).
    "a function's notation": r"\b(?!(?:SO|SE|so|se)\()[A-Za-z]\w*\(|\be\s*\^",
    "a block matrix": r"\[\s*\[",
}

#: Functions a docstring may not name: the library's and the tasks' (with an underscore, so as
#: not to catch words such as "skew" or "adjoint").
FUNCTIONS = {n for n in dir(ml) if "_" in n.strip("_") and callable(getattr(ml, n))} | {
    n for n in EXERCISES if "_" in n
}


def formulas_in(docstring: str, own_name: str, params: tuple[str, ...] = ()) -> list[str]:
    """What in ``docstring`` is a formula, for the task ``own_name`` of parameters ``params``."""
    # The output named as a function of the inputs, A(theta) or g(theta), names no operation.
    output = rf"\b[A-Za-z]\(\s*(?:{'|'.join(map(re.escape, params)) or '(?!)'})\s*\)"
    text = re.sub(output, "it", normalised(docstring))
    found = [
        f"{what}: {match.group(0)!r}"
        for what, pattern in FORMULA.items()
        for match in [re.search(pattern, text)]
        if match
    ]
    named = sorted(n for n in FUNCTIONS - {own_name} if re.search(rf"\b{n}\b", text))
    found += [f"a library function or another task: {n!r}" for n in named]
    return found


# -- the released stubs ---------------------------------------------------------------------------


def released_stub(name: str) -> str:
    assignment = ASSIGNMENT_OF[name]
    path = ROOT / "exercises" / assignment.name / f"{assignment.notebook}.ipynb"
    cells = [
        c for c in nbformat.read(path, as_version=4).cells if c.get("id") == f"{name}-solution"
    ]
    assert len(cells) == 1, f"{path.name} must hold one cell {name}-solution"
    return cells[0].source


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_the_stub_is_the_signature_and_the_docstring(name):
    stub = released_stub(name)
    (function,) = ast.parse(stub).body
    assert isinstance(function, ast.FunctionDef) and function.name == name
    docstring, *rest = function.body
    assert isinstance(docstring, ast.Expr) and isinstance(docstring.value, ast.Constant)
    assert [ast.unparse(s) for s in rest] == ["raise NotImplementedError()"]
    assert "# YOUR CODE HERE" in stub


@pytest.mark.parametrize("name", sorted(EXERCISES))
def test_the_stub_carries_no_answer(name):
    exercise = EXERCISES[name]
    stub = released_stub(name)
    docstring = ast.get_docstring(ast.parse(stub).body[0]) or ""
    found = [
        f"the solution's {code!r}"
        for code in pieces_in(stub, solution_body(exercise.solution_source()))
    ] + formulas_in(docstring, name, exercise.params)
    assert not found, (
        f"the stub of {name} gives away the answer (its docstring must state inputs and outputs "
        f"only: shapes, frames, units):\n  {docstring!r}\n  " + "\n  ".join(found)
    )


# -- the rules themselves -------------------------------------------------------------------------

#: Docstrings the review found giving the answer away (and two more ways of doing it).
LEAKS = [
    "R_sc of the camera on its pan-tilt head: Rot(z_s, pan) R_rest Rot(x_c, -tilt).",
    "R_cb, the gripper's orientation as the camera sees it: R_sc^T R_sb.",
    "R_sb of the wheel: Rot(z_s, psi) Rot(y_b, phi).",
    "R_dot of the wheel: psi_dot [z] R + phi_dot R [y].",
    "omega_s, from [omega_s] = R_dot R^T.",
    "omega_b = R^T omega_s: the same angular velocity written in {b}.",
    "The inverse [[R^T, -R^T p], [0, 1]] of the transform T = [[R, p], [0, 1]].",
    "T_ac, the gripper {c} in the room {a}: T_ad T_db T_bc.",
    "T_ce, the object {e} in the gripper's frame {c}: T_ac^-1 T_ad T_de.",
    "The 6x6 adjoint [Ad_T] = [[R, 0], [[p] R, R]].",
    "The wrench F_b = [Ad_T_ab]^T F_a, wrenches ordered (m, f).",
    "The wrench F_f measured at the sensor: [Ad_T_hf]^T F_h + [Ad_T_af]^T F_a.",
    "R_sb of the gripper: z_b straight down, x_b horizontal at yaw from x_s, z_b x x_b.",
    "The pitch of the screw of V: omega . v over |omega|^2.",
    "Whether the velocity theta_dot satisfies A theta_dot.",
    "The rotation matrix e^{[omega_hat] theta}.",
    "The coordinates in {b}, R_sbᵀ p_s, of a vector given in {s}.",
]


@pytest.mark.parametrize("docstring", LEAKS, ids=[d[:40] for d in LEAKS])
def test_the_rules_catch_the_answers_the_review_found(docstring):
    assert formulas_in(docstring, "task")


@pytest.mark.parametrize(
    "stub, body",
    [
        ('def f(R_sc, R_sb):\n    """R_sc^T R_sb"""', "return np.asarray(R_sc).T @ R_sb"),
        ('def f(R, p):\n    """R.T @ p"""', "return R.T @ p"),
        ('def f(p, q):\n    """p x q"""', "return np.cross(p, q)"),
        ('def f(s):\n    """"a": "pre"."""', 'return {"a": "pre", "b": "post"}[s]'),
        ('def f(pan, tilt):\n    """-tilt"""', "return rot_x(-tilt)"),
    ],
)
def test_the_answers_sub_expressions_are_found_in_any_writing(stub, body):
    assert pieces_in(stub, body)


@pytest.mark.parametrize(
    "docstring",
    [
        "R_sc, the camera's orientation in the room (3x3), for pan and tilt in radians.",
        "T_ab (4x4), the configuration of {b} in {a}; x_b (3), written in {b}.",
        "Whether R (3x3) is in SO(3), to within TOLERANCE.",
        "The angle of (-pi, pi] that is theta (radians) up to whole turns.",
        "The C-space's topology, a string written as in the instructions.",
        "V_b (6), the body twist ordered (omega, v), of T_sb and T_sb_dot (4x4).",
        "g(theta), the loop-closure constraints (3) at the joint angles theta (4), in radians.",
        "The tip of the arm at theta = (theta1, theta2), radians; F = (m, f), a wrench (6).",
    ],
)
def test_inputs_and_outputs_are_not_formulas(docstring):
    assert not formulas_in(docstring, "task", ("R", "theta", "F"))
