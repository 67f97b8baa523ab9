"""The instruction text of an exercise, as the notebook builder writes it
(:mod:`course_tools.authoring.build_exercises`): the declared instructions with the stated tolerance
and what is accepted (types, shapes, the comparison's tolerance, inputs left alone, the tools
needed) filled in, all derived from the declaration."""

from __future__ import annotations

from collections.abc import Callable

from ..checking.model import KINDS, Exercise


def accepted_text(exercise: Exercise) -> str:
    """What the checks accept, as the instructions state it: the types and shape of the result,
    how it is compared, that inputs stay unmodified, and what may be used."""
    what = _returned_text(exercise)
    if exercise.compared is not None:
        what += " " + exercise.compared
    return (
        f"**What is accepted.** {what}\n\n**What you may use.** numpy and Python's `math` "
        "are all you need. scipy is allowed too (the checks judge only the values you "
        "return), but nothing here needs it. Do not modify the inputs: the checks give your "
        "function copies and fail it if it changes one in place (`x = np.array(x, "
        "dtype=float)` makes a copy you may change)."
    )


def _returned_text(exercise: Exercise) -> str:
    out = exercise.output
    tol = tolerance_text(exercise.atol, exercise.rtol)
    if out.kind == "count":
        return (
            "Return a whole number: an `int`, a numpy integer, or a float with an integral "
            "value (`3`, `np.int64(3)` and `3.0` are all accepted; `True` is not a number "
            "here)."
        )
    if out.kind == "number":
        return (
            "Return a real number: an `int`, a `float` or a numpy scalar (a 0-d array is "
            f"also accepted). It must match the expected value to within {tol}."
        )
    if out.kind == "bool":
        return (
            "Return `True` or `False`: a Python `bool` or a numpy bool (`np.bool_`, what a "
            "numpy comparison gives) are both accepted; `0`, `1` or a string are not."
        )
    if out.kind == "choice":
        listed = ", ".join(f'`"{o}"`' for o in out.options)
        return f"Return exactly one of the strings {listed} (spelled as shown)."
    shape = ", ".join(map(str, out.shape)) + ("," if len(out.shape) == 1 else "")
    also = (
        f"a list or tuple of {out.shape[0]} numbers"
        if len(out.shape) == 1
        else "a list or tuple of that shape (nested: one inner list per row)"
    )
    return (
        f"Return a numpy array of shape ({shape}); {also} is accepted too. Each entry "
        f"must match the expected one to within {tol}."
    )


def shared(part: str) -> None:
    """The seed of every part in the shared release: none."""
    return None


def instructions_text(
    exercise: Exercise, figure: str = "", seed_of: Callable[[str], int | None] = shared
) -> str:
    """The instructions, with the task's kind under its heading, the stated tolerance, the
    figure (Markdown, from :mod:`course_tools.authoring.figures`), the worked example's note and
    the items a choice task lists (each part's cases drawn from ``seed_of(part)``: a student's
    seeds, or the shared release's), what is accepted and what the robustness part asks filled
    in."""
    heading, _, body = exercise.instructions.strip("\n").partition("\n")
    text = f"{heading}\n\n*{KINDS[exercise.kind]}*\n{body}"
    text = text.replace("{{figure}}", figure)
    if "{{example}}" in text:
        notes = "; ".join(c.note for c in exercise.cases_of("example", seed_of("example")))
        text = text.replace("{{example}}", notes)
    if exercise.listed is not None:
        drawn = {part: exercise.cases_of(part, seed_of(part)) for part in exercise.parts}
        text = text.replace("{{items}}", exercise.listed(drawn))
    if "{{accepted}}" in text:
        text = text.replace("{{accepted}}", accepted_text(exercise))
    if "robust" in exercise.points:
        text += "\n\n" + robust_text(exercise)
    if exercise.tolerance is not None:
        text = text.replace("{{tolerance}}", latex_number(exercise.tolerance))
        text += (
            "\n\nThe setup cell at the top of the notebook defines this tolerance as "
            "`TOLERANCE`: use the name."
        )
    return text


def robust_text(exercise: Exercise) -> str:
    """The announcement of the robustness part: what it tests and what it weighs."""
    n, total = exercise.points["robust"], exercise.max_score
    return (
        f"**Numerical robustness ({n} point{'s' if n != 1 else ''} of {total}).** One hidden "
        f"part goes beyond the book's algorithm: {exercise.robust_text}. An answer that follows "
        "the book's algorithm as the reading presents it can lose this point only."
    )


def tolerance_text(atol: float, rtol: float) -> str:
    """|received - expected| <= atol + rtol |expected|, as the instructions state it."""
    a, r = latex_number(atol)[1:-1], latex_number(rtol)[1:-1]
    return rf"${a} + {r}\,|\text{{expected}}|$ (absolute difference)"


def latex_number(x: float) -> str:
    """``1e-06`` as ``$10^{-6}$``, other numbers as they are, in inline math."""
    mantissa, _, exponent = f"{x:.0e}".partition("e")
    if float(mantissa) == 1 and float(f"1e{exponent}") == x:
        return f"$10^{{{int(exponent)}}}$"
    return f"${x:g}$"
