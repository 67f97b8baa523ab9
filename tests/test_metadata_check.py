"""course_tools.grading.metadata_check says what nbgrader's own metadata check says, on every
notebook of the course and on the broken metadata a student's editor or a merge can leave
behind."""

import copy
import pathlib

import nbformat
import pytest
from nbgrader import nbgraderformat
from nbgrader.nbgraderformat.v3 import MetadataValidatorV3

from course_tools.common import cells as nbcells
from course_tools.grading.metadata_check import CheckCellMetadata, MetadataValidator

ROOT = pathlib.Path(__file__).parents[1]
NOTEBOOKS = sorted((ROOT / "solutions").glob("*/*.ipynb")) + sorted(
    (ROOT / "exercises").glob("*/*.ipynb")
)


def outcome(validator, nb):
    """(exception class, message) of validating ``nb``, or None when it is valid."""
    try:
        validator.validate_nb(copy.deepcopy(nb))
    except Exception as exc:  # the class is what is compared
        return type(exc), str(exc)
    return None


def test_it_is_nbgraders_current_validator():
    """An nbgrader with a new metadata schema must be noticed here, not silently half-checked."""
    assert nbgraderformat.MetadataValidator is MetadataValidatorV3
    assert issubclass(MetadataValidator, MetadataValidatorV3)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: f"{p.parent.parent.name}/{p.stem}")
def test_the_course_notebooks_pass_both(path):
    nb = nbformat.read(path, as_version=4)
    assert outcome(nbgraderformat.MetadataValidator(), nb) is None
    assert outcome(MetadataValidator(), nb) is None


def _first(nb, predicate):
    return next(c for c in nb.cells if predicate(c))


def _set(key, value, which=nbcells.is_test):
    def change(nb):
        _first(nb, which).metadata["nbgrader"][key] = value

    return change


def _drop(key, which=nbcells.is_test):
    def change(nb):
        del _first(nb, which).metadata["nbgrader"][key]

    return change


def _duplicate_grade_id(nb):
    tests = [c for c in nb.cells if nbcells.is_test(c)]
    tests[1].metadata["nbgrader"]["grade_id"] = nbcells.grade_id(tests[0])


def _markdown_grade_without_solution(nb):
    cell = _first(nb, lambda c: c.cell_type == "markdown" and not nbcells.nbgrader_meta(c))
    cell.metadata["nbgrader"] = {
        "grade": True, "solution": False, "locked": False, "points": 1,
        "grade_id": "essay", "schema_version": 3,
    }  # fmt: skip


def _empty(nb):
    _first(nb, nbcells.is_test).metadata["nbgrader"] = {}


BROKEN = {
    "empty nbgrader metadata": _empty,
    "points as text": _set("points", "two"),
    "no points": _drop("points"),
    "empty grade id": _set("grade_id", ""),
    "no grade id": _drop("grade_id"),
    "grade flag as text": _set("grade", "yes"),
    "an unknown key": _set("graded_by", "me"),
    "schema 2": _set("schema_version", 2),
    "schema 4": _set("schema_version", 4),
    "no schema version": _drop("schema_version"),
    "duplicate grade id": _duplicate_grade_id,
    "markdown graded, not a solution": _markdown_grade_without_solution,
}


@pytest.mark.parametrize("change", BROKEN.values(), ids=BROKEN.keys())
def test_broken_metadata_is_refused_alike(change):
    nb = nbformat.read(NOTEBOOKS[0], as_version=4)
    change(nb)
    expected = outcome(nbgraderformat.MetadataValidator(), nb)
    assert expected is not None, "the broken notebook must be refused by nbgrader"
    assert outcome(MetadataValidator(), nb) == expected


def test_the_preprocessor_refuses_with_nbgraders_message():
    nb = nbformat.read(NOTEBOOKS[0], as_version=4)
    _set("points", "two")(nb)
    with pytest.raises(nbgraderformat.ValidationError, match="nbgrader metadata may be corrupted"):
        CheckCellMetadata().preprocess(nb, {})


def test_a_schema_version_nbgrader_does_not_know_fails_the_notebook_not_the_class():
    """nbgrader's autograde stops the grading of every student at a schema mismatch; any other
    refusal is that notebook's failure."""
    for change in (_set("schema_version", 4), _set("schema_version", 2)):
        nb = nbformat.read(NOTEBOOKS[0], as_version=4)
        change(nb)
        with pytest.raises(nbgraderformat.ValidationError, match="may be corrupted"):
            CheckCellMetadata().preprocess(nb, {})


def test_the_course_grades_with_it():
    from traitlets.config.loader import PyFileConfigLoader

    config = PyFileConfigLoader("nbgrader_config.py", path=str(ROOT)).load_config()
    for step in ("sanitize_preprocessors", "autograde_preprocessors"):
        listed = config.Autograde[step]
        assert CheckCellMetadata in listed, step
        assert not any(p.__module__.startswith("nbgrader") and p.__name__ == "CheckCellMetadata"
                       for p in listed), step  # fmt: skip
