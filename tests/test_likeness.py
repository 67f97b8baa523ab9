"""Submissions that look alike (course_tools.grading.likeness), on the course's own cells.

The cells come from the course's notebooks (the reference solutions of ``solutions/``, the
stubs of ``exercises/``) and from the banks' implementations (tests/banks/): a copy with its
names, comments, docstring and layout changed is an exact match; a copy changed in one step a
near one; the banks' different correct implementations are no pair; short answers, blank stubs
and cells equal to the reference solution are not paired.
"""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest

from course_tools.authoring.banks import entries
from course_tools.grading.likeness import NEAR, compare_task, normalise, solution_cells

ROOT = Path(__file__).resolve().parent.parent
BANK = entries(ROOT / "tests" / "banks")


def cells_of(folder: str) -> dict[str, str]:
    """Task -> solution cell of every notebook of ``solutions/`` or ``exercises/``."""
    out = {}
    for path in sorted((ROOT / folder).glob("*/*.ipynb")):
        out.update(solution_cells(nbformat.read(path, as_version=4)))
    return out


REFERENCE = cells_of("solutions")
STUB = cells_of("exercises")
#: The bank's outer-product form of rodrigues, as one student wrote it ...
ORIGINAL = next(e.source for e in BANK if (e.function, e.id) == ("rodrigues", "outer-product-form"))
#: ... and as another handed it in: new names, comments, docstring and layout.
COPY = '''
def rodrigues(axis, angle):
    """Rodrigues' formula, my own work."""
    u = np.asarray(axis,
                   dtype=float)   # the unit axis
    S = np.array([[0, -u[2], u[1]],
                  [u[2], 0, -u[0]],
                  [-u[1], u[0], 0]])

    # cos, sin and the outer product
    return (np.cos(angle) * np.eye(3) + np.sin(angle) * S
            + (1 - np.cos(angle)) * np.outer(u, u))
'''
#: The copy with one step changed: the axis not converted to floats.
EDITED = COPY.replace("np.asarray(axis,\n                   dtype=float)", "axis")


def test_a_copy_with_new_names_comments_and_layout_is_an_exact_match():
    found = compare_task("rodrigues", {"ana": ORIGINAL, "ben": COPY}, REFERENCE["rodrigues"])
    assert [(p.first, p.second, p.exact) for p in found.pairs] == [("ana", "ben", True)]
    assert found.compared == 2 and found.as_reference == []


def test_a_copy_changed_in_one_step_is_a_near_match():
    found = compare_task("rodrigues", {"ana": ORIGINAL, "ben": EDITED}, REFERENCE["rodrigues"])
    (pair,) = found.pairs
    assert not pair.exact and NEAR <= pair.similarity < 1


def test_library_functions_and_attributes_keep_their_names():
    """np.cos stays np.cos: a cell calling other functions is another cell, not a renaming."""
    swapped = ORIGINAL.replace("np.cos", "np.COS").replace("np.outer", "np.kron")
    assert normalise(swapped).key != normalise(ORIGINAL).key
    transposed = ORIGINAL.replace("np.outer(w, w)", "np.outer(w, w).T")
    assert normalise(transposed).key != normalise(ORIGINAL).key


@pytest.mark.parametrize("function", sorted({e.function for e in BANK}))
def test_the_banks_different_correct_implementations_are_no_pair(function):
    honest = {e.id: e.source for e in BANK if e.function == function and e.correct}
    assert compare_task(function, honest, REFERENCE[function]).pairs == []


#: The banks' correct entries that are the reference solution changed in one place: near it.
EDITED_REFERENCES = {("planar_2r_ik", "unwrapped-angles"), ("rodrigues", "nested-list")}


def test_only_an_edited_reference_is_near_the_reference():
    near = set()
    for function, reference in REFERENCE.items():
        honest = {e.id: e.source for e in BANK if e.function == function and e.correct}
        found = compare_task(function, {"the reference": reference, **honest}, None)
        for pair in found.pairs:
            (other,) = {pair.first, pair.second} - {"the reference"}  # none of two honest ones
            near.add((function, other))
    assert near == EDITED_REFERENCES


@pytest.mark.parametrize("task", ["chain_rotations", "multiplication_side", "count_logs"])
def test_tasks_with_a_short_answer_are_left_out(task):
    """A single return (chain_rotations), a choice looked up (multiplication_side) or
    computed in a few lines (count_logs): honest students write the same."""
    found = compare_task(task, {"ana": REFERENCE[task], "ben": REFERENCE[task]}, REFERENCE[task])
    assert found.left_out and "short" in found.left_out
    assert found.pairs == [] and found.compared == 0


def test_a_short_cell_in_a_long_task_is_not_compared():
    """Two students who both call scipy in one line have written the obvious one-liner."""
    scipy = next(e.source for e in BANK if (e.function, e.id) == ("rodrigues", "scipy-rotvec"))
    found = compare_task("rodrigues", {"ana": scipy, "ben": scipy}, REFERENCE["rodrigues"])
    assert found.left_out is None and found.pairs == [] and found.compared == 0


def test_blank_stubs_are_no_copies():
    stub = STUB["log_so3"]
    assert "raise NotImplementedError()" in stub and normalise(stub).short
    blanks = {f"blank-{i}": stub for i in range(5)}
    blanks["blank-5"] = stub.replace("# YOUR CODE HERE", "# no idea yet")
    copies = {"ana": ORIGINAL, "ben": COPY}
    found = compare_task("rodrigues", {**blanks, **copies}, REFERENCE["rodrigues"])
    assert [(p.first, p.second) for p in found.pairs] == [("ana", "ben")]
    assert found.compared == 2


def test_the_reference_solution_renamed_is_reported_as_the_reference():
    renamed = REFERENCE["rodrigues"].replace("K", "skew_w").replace("w1", "a").replace("theta", "t")
    found = compare_task(
        "rodrigues",
        {"ana": REFERENCE["rodrigues"], "ben": renamed, "cleo": ORIGINAL},
        REFERENCE["rodrigues"],
    )
    assert found.as_reference == ["ana", "ben"]
    assert found.pairs == []


BROKEN = """
def rodrigues(omega_hat, theta):
    w = np.asarray(omega_hat, dtype=float)
    K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]
    return np.cos(theta) * np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * np.outer(w, w)
"""


def test_cells_that_do_not_parse_are_compared_by_their_tokens():
    renamed = BROKEN.replace("w", "axis").replace("K", "M")  # an unclosed bracket, copied
    found = compare_task(
        "rodrigues", {"ana": BROKEN, "ben": renamed, "cleo": ORIGINAL}, REFERENCE["rodrigues"]
    )
    assert [(p.first, p.second, p.exact) for p in found.pairs] == [("ana", "ben", True)]
    assert found.compared == 3


def test_cells_that_break_the_parser_or_are_huge_are_handled():
    """Nesting too deep for the parser (MemoryError) or for unparsing (RecursionError), a null
    byte, a cell of 2 MB: compared by tokens or left out, never an exception."""
    deep_sum = "def rodrigues(omega_hat, theta):\n    return " + "+".join(["theta"] * 3000)
    hostile = {
        "deep-unary": "x = " + "-" * 10000 + "1",
        "deep-sum": deep_sum,
        "deep-sum-copy": deep_sum.replace("theta", "t"),
        "null-byte": ORIGINAL + "\x00",
        "huge": ORIGINAL * 10000,
        "huge-copy": ORIGINAL * 10000,
    }
    found = compare_task("rodrigues", hostile, REFERENCE["rodrigues"])
    assert [(p.first, p.second) for p in found.pairs] == [("deep-sum", "deep-sum-copy")]
    assert not normalise(deep_sum).parsed


def test_cells_near_the_reference_are_named_so_and_no_near_pair():
    """Two students who each changed the reference's way in one place share the reference's
    way, not each other's code; two who hand in one such cell are still an exact pair."""
    reference = REFERENCE["rodrigues"]
    identity = reference.replace("np.eye(3)", "np.identity(3)")
    integers = reference.replace("0.0", "0")
    renamed = identity.replace("K", "S").replace("theta", "angle")
    found = compare_task(
        "rodrigues", {"ana": identity, "ben": integers, "cleo": renamed}, reference
    )
    assert found.near_reference == ["ana", "ben", "cleo"]
    assert [(p.first, p.second, p.exact) for p in found.pairs] == [("ana", "cleo", True)]
    alone = compare_task("rodrigues", {"ana": identity, "ben": integers}, None)
    assert [(p.first, p.second, p.exact) for p in alone.pairs] == [("ana", "ben", False)]
