"""The visible checks from the release's data (course_tools/checking/example_data.py) reach the
verdict and the message the declarations reach, for every entry of every bank; the data holds
what a student may see and no more; the student's check runs with the student side alone."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from course_tools.authoring.bankcheck import load
from course_tools.authoring.banks import entries
from course_tools.authoring.build_exercises import example_file
from course_tools.authoring.exercises import ASSIGNMENT_OF, ASSIGNMENTS, EXERCISES
from course_tools.checking.example_data import FILE, decode, encode, example_data, released
from course_tools.checking.parts import check_part

ROOT = Path(__file__).resolve().parents[1]
BANKS = ROOT / "tests" / "banks"
WITH_EXAMPLE = [e for e in EXERCISES.values() if "example" in e.points]
ENTRIES = [e for e in entries(BANKS) if "example" in EXERCISES[e.function].points]


def through_json(exercise):
    return released(exercise.name, json.loads(json.dumps(example_data(exercise))))


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: f"{e.function}-{e.id}")
def test_the_released_example_judges_every_bank_entry_as_the_declaration_does(entry):
    declared = EXERCISES[entry.function]
    student = load(entry)
    want = check_part(declared, student, "example")
    got = check_part(through_json(declared), student, "example")
    assert got == want  # cases, failures, message, named mistake, diagnosis


@pytest.mark.parametrize("exercise", WITH_EXAMPLE, ids=lambda e: e.name)
def test_the_reference_passes_the_released_example(exercise):
    assert check_part(through_json(exercise), exercise.reference, "example").passed


def test_values_survive_the_round_trip_exactly():
    values = (
        np.array([[0.1, -np.inf], [np.nan, 1e-300]]),
        np.arange(3),
        np.float64(0.1) / 3,
        np.int64(7),
        (1, "a", None, True),
        [0.1 + 0.2, float("nan")],
        {"k": (2.5,)},
    )
    back = decode(json.loads(json.dumps(encode(values))))
    assert isinstance(back, tuple) and len(back) == len(values)
    for a, b in zip(values, back):
        if isinstance(a, np.ndarray):
            assert a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True)
        elif isinstance(a, list):
            assert a[0] == b[0] and np.isnan(b[1])
        else:
            assert type(a) is type(b) and a == b
    with pytest.raises(TypeError, match="value must be JSON-able data"):
        encode(object())


@pytest.mark.parametrize("assignment", ASSIGNMENTS, ids=lambda a: a.name)
def test_the_release_carries_the_data_and_no_hidden_case(assignment):
    released_file = ROOT / "exercises" / assignment.name / FILE
    assert released_file.read_text(encoding="utf-8") == example_file(assignment)
    text = released_file.read_text(encoding="utf-8")
    for exercise in assignment.exercises:
        assert exercise.solution_source() not in text
        for part in set(exercise.points) - {"example"}:
            for case in exercise.cases_of(part):
                if any(isinstance(a, np.ndarray) and a.size > 1 for a in case.args):
                    assert json.dumps(encode(tuple(case.args))) not in text, (exercise, part)


def test_the_students_check_needs_no_declaration_and_says_where_its_data_went(tmp_path):
    code = (
        "import sys, numpy as np\n"
        "from course_tools.student.checks import check\n"
        "def rodrigues(w, t):\n"
        "    w1, w2, w3 = w\n"
        "    K = np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0.0]])\n"
        "    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K\n"
        "check('rodrigues', rodrigues)\n"
        "print(sorted(m for m in sys.modules if m.startswith('course_tools.')))\n"
    )
    folder = ROOT / "exercises" / ASSIGNMENT_OF["rodrigues"].name
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=folder, capture_output=True, text=True, check=True
    )
    assert "rodrigues: all 1 example cases passed" in out.stdout
    loaded = out.stdout.splitlines()[-1]
    assert "authoring" not in loaded and "grading" not in loaded, loaded
    missing = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True
    )
    assert missing.returncode == 1
    assert f"{FILE} is missing from {tmp_path}" in missing.stderr


def test_the_students_check_refuses_a_hidden_part():
    from course_tools.student.checks import check

    with pytest.raises(ValueError, match="part must be 'example'.*checked by the grader"):
        check("rodrigues", lambda w, t: None, "edge")


def test_a_mistake_that_raised_on_the_example_raises_from_the_data_too():
    entry = json.loads(json.dumps(example_data(EXERCISES["rodrigues"])))
    key = next(iter(entry["expected"]))
    entry["mistakes"] = [{"description": "raised there", "values": {key: {"raises": True}}}]
    formula = released("rodrigues", entry).mistakes[0].formula
    with pytest.raises(ValueError, match="rodrigues has no value for these inputs"):
        formula(*decode(entry["cases"][0]["args"]))
