"""Numbers of their own: each student of a class gets their own scene and worked examples (and
textbook cases), drawn from the instructor's secret and their id; the judge draws the same.

Fast tests of the draw, the copy of a release and the judge; then nbgrader's real command line:
``release_assignment`` writes every student of the gradebook a copy of their own and ``fetch``
takes the fetching student's.
"""

from __future__ import annotations

import copy
import getpass
import json
import os
import re
import subprocess
from pathlib import Path

import nbformat
import pytest

from course_tools.authoring.exercises import ASSIGNMENTS, EXERCISES
from course_tools.authoring.personal import (
    assignment_named,
    example_seed,
    personal_notebook,
    personalise,
)
from course_tools.checking.example_data import FILE, decode, example_data
from course_tools.checking.model import PERSONAL_PARTS, graded_seed
from course_tools.checking.parts import check_part
from course_tools.common.exchange_layout import PERSONAL
from course_tools.common.scratch import ScratchCourse
from course_tools.common.secret import SECRET_ENV
from course_tools.grading import judge

ROOT = Path(__file__).resolve().parent.parent
SECRET = "the instructor's secret"
SCENE = "1.5-rotation-matrices"
SCENE_TASKS = ("camera_orientation", "gripper_orientation", "gripper_in_camera",
               "direction_in_camera")  # fmt: skip
CLASS = [f"student{i:02d}" for i in range(24)]


def seeds(assignment: str):
    return {s: example_seed(SECRET, s, assignment) for s in CLASS}


def personal_tasks() -> list[str]:
    """The tasks whose worked example differs between the students of :data:`CLASS`."""
    found = []
    for a in ASSIGNMENTS:
        for e in a.exercises:
            if "example" in e.points:
                drawn = {repr(e.cases_of("example", s)) for s in seeds(a.name).values()}
                if len(drawn) > 1:
                    found.append(e.name)
    return found


def test_the_scene_and_other_tasks_give_students_their_own_examples():
    tasks = personal_tasks()
    assert set(SCENE_TASKS) <= set(tasks)
    assert len(tasks) >= 10, tasks


@pytest.mark.parametrize("name", personal_tasks())
def test_every_students_example_shows_each_mistake_the_shared_one_shows(name):
    """A drawn example is as good a test as the book's: each declared mistake the shared
    example tells from the answer, every student's example tells too."""
    exercise = EXERCISES[name]
    assignment = next(a for a in ASSIGNMENTS if exercise in a.exercises)
    shared = {m["description"] for m in example_data(exercise)["mistakes"]}
    for student, seed in seeds(assignment.name).items():
        shown = {m["description"] for m in example_data(exercise, seed)["mistakes"]}
        assert shared <= shown, (student, shared - shown)


def drawn_basic_tasks() -> list[str]:
    """The tasks whose textbook cases differ between the students of :data:`CLASS`."""
    found = []
    for a in ASSIGNMENTS:
        for e in a.exercises:
            if "basic" in e.points:
                seeds_of = [graded_seed(SECRET, s, a.name, e.name, "basic") for s in CLASS]
                if len({repr(e.cases_of("basic", seed)) for seed in seeds_of}) > 1:
                    found.append(e.name)
    return found


def test_several_tasks_draw_their_textbook_cases_per_student():
    assert len(drawn_basic_tasks()) >= 6, drawn_basic_tasks()


@pytest.mark.parametrize("name", drawn_basic_tasks())
def test_every_students_textbook_cases_catch_each_mistake_the_shared_ones_catch(name):
    exercise = EXERCISES[name]
    assignment = next(a for a in ASSIGNMENTS if exercise in a.exercises)
    mistakes = [m for m in exercise.mistakes if not m.of_expected]
    caught = {
        m.description for m in mistakes if not check_part(exercise, m.formula, "basic").passed
    }
    assert caught
    for student in CLASS:
        seed = graded_seed(SECRET, student, assignment.name, name, "basic")
        missed = {
            m.description
            for m in mistakes
            if m.description in caught and check_part(exercise, m.formula, "basic", seed).passed
        }
        assert not missed, (student, missed)


def test_a_scenes_tasks_share_one_scene_and_the_shared_release_keeps_the_books():
    for student, seed in seeds(SCENE).items():
        notes = {
            EXERCISES[t].cases_of("example", seed)[0].note.split("; ")[-1] for t in SCENE_TASKS
        }
        assert len(notes) == 1, (student, notes)
    (shared,) = {EXERCISES[t].cases_of("example")[0].note.split("; ")[-1] for t in SCENE_TASKS}
    assert "pan 60°, tilt 30°, the gripper's yaw 45°" in shared


def test_seeds_are_the_students_own_and_reproducible():
    a, b = example_seed(SECRET, "alice", SCENE), example_seed(SECRET, "bob", SCENE)
    assert a != b and a == example_seed(SECRET, "alice", SCENE)
    assert a != example_seed("another secret", "alice", SCENE)
    assert graded_seed(SECRET, "alice", SCENE, "rodrigues", "basic") != graded_seed(
        SECRET, "alice", SCENE, "exp_so3", "basic"
    )
    assert set(PERSONAL_PARTS) <= set(judge.SECRET_PARTS)


@pytest.fixture(scope="module")
def two_releases(tmp_path_factory):
    """The 1.5 release (nbgrader's) and alice's and bob's copies of it."""
    course = ScratchCourse(ROOT, tmp_path_factory.mktemp("course"))
    course.generate(SCENE)
    release = course.root / "exercises" / SCENE
    out = {"release": release}
    for student in ("alice", "bob"):
        out[student] = tmp_path_factory.mktemp(student) / SCENE
        assert personalise(release, out[student], SECRET, student)
    return out


def cells_by_id(folder: Path) -> dict:
    nb = nbformat.read(folder / f"{assignment_named(SCENE).notebook}.ipynb", as_version=4)
    return {c.id: c for c in nb.cells}


def test_two_students_see_different_scenes_and_every_other_cell_is_the_releases(two_releases):
    release, alice, bob = (cells_by_id(two_releases[k]) for k in ("release", "alice", "bob"))
    assert list(alice) == list(release) == list(bob)
    changed = {i for i in release if alice[i] != release[i] or bob[i] != release[i]}
    assert changed == {"camera_orientation-instructions"}
    texts = [c["camera_orientation-instructions"].source for c in (release, alice, bob)]
    assert len(set(texts)) == 3
    figures = [
        json.dumps(c["camera_orientation-instructions"].attachments) for c in (release, alice, bob)
    ]
    assert len(set(figures)) == 3  # each figure is drawn from its own scene


def test_each_copy_carries_its_students_worked_examples(two_releases):
    data = {
        k: json.loads((two_releases[k] / FILE).read_text())["exercises"]
        for k in ("release", "alice", "bob")
    }
    for task in SCENE_TASKS:
        inputs = [json.dumps(data[k][task]["cases"]) for k in ("release", "alice", "bob")]
        assert len(set(inputs)) == 3, task
    alice_seed = example_seed(SECRET, "alice", SCENE)
    assert data["alice"]["camera_orientation"] == example_data(
        EXERCISES["camera_orientation"], alice_seed
    )


def constants_notebook(folder: Path):
    """A notebook whose every function returns the answer of the worked example in ``folder``'s
    data: a student's answers, copied without the code that finds them."""
    solutions = nbformat.read(
        ROOT / "solutions" / SCENE / f"{assignment_named(SCENE).notebook}.ipynb", as_version=4
    )
    nb = copy.deepcopy(solutions)
    data = json.loads((folder / FILE).read_text())["exercises"]
    for cell in nb.cells:
        name = cell.get("id", "").removesuffix("-solution")
        if cell.get("id", "").endswith("-solution") and name in data:
            (value,) = [decode(v) for v in data[name]["expected"].values()]
            literal = f"np.array({value.tolist()!r})" if hasattr(value, "tolist") else repr(value)
            cell.source = f"def {name}(*args):\n    return {literal}\n"
    return solutions, nb


def points(nb, student: str) -> dict[str, bool]:
    verdicts = judge.judge(nb, student, SCENE, exercises=EXERCISES, secret=SECRET).verdicts
    return {grade_id: v.passed for grade_id, v in verdicts.items()}


def test_own_work_scores_full_and_a_classmates_answers_do_not(two_releases):
    solutions, alices_answers = constants_notebook(two_releases["alice"])
    for student in ("alice", "bob"):
        assert all(points(solutions, student).values()), student
    as_alice, as_bob = points(alices_answers, "alice"), points(alices_answers, "bob")
    examples = [f"{t}-example" for t in SCENE_TASKS]
    assert all(as_alice[g] for g in examples)
    assert not any(as_bob[g] for g in examples)
    assert sum(as_bob.values()) < sum(as_alice.values())


# -- nbgrader's own commands -----------------------------------------------------------------


@pytest.mark.slow
def test_release_writes_each_students_copy_and_fetch_takes_ones_own(tmp_path, monkeypatch):
    me = getpass.getuser()
    monkeypatch.setenv(SECRET_ENV, SECRET)
    course = ScratchCourse(ROOT, tmp_path / "course")
    exchange, home = tmp_path / "exchange", tmp_path / "home"
    home.mkdir()
    common = [f"--Exchange.root={exchange}", "--CourseDirectory.course_id=robot-motion"]
    course.generate(SCENE)
    for student in (me, "bob"):
        course.nbgrader("db", "student", "add", student)
    released = course.nbgrader("release_assignment", SCENE, *common)
    assert "Released 2 students' own copies" in released.stderr
    folder = exchange / "robot-motion" / PERSONAL / SCENE
    assert sorted(os.listdir(folder)) == sorted([me, "bob"])
    argv, env = course.nbgrader_command("fetch_assignment", SCENE, *common)
    fetched = subprocess.run(argv, cwd=home, env=env, capture_output=True, text=True)
    assert fetched.returncode == 0, fetched.stderr
    assert "Your own copy" in fetched.stderr
    assert cells_by_id(home / SCENE) == cells_by_id(folder / me)
    assert cells_by_id(home / SCENE) != cells_by_id(folder / "bob")
    assert (home / SCENE / FILE).read_text() == (folder / me / FILE).read_text()


def listed_tasks(student: str) -> dict[str, str]:
    """The tasks ``student``'s 1.4 notebook lists for task_space, with their answers."""
    exercise = EXERCISES["task_space"]
    tasks = {}
    for part in exercise.parts:
        seed = graded_seed(SECRET, student, "1.4-workspace", "task_space", part)
        for case in exercise.cases_of(part, seed):
            tasks[case.args[0]] = exercise.reference(*case.args)
    return tasks


def test_a_choice_tasks_items_are_drawn_per_student_and_listed_in_their_text():
    lists = {s: listed_tasks(s) for s in CLASS}
    assert len({tuple(sorted(t)) for t in lists.values()}) > len(CLASS) // 2
    nb = personal_notebook(
        assignment_named("1.4-workspace"),
        nbformat.read(ROOT / "exercises/1.4-workspace/workspace.ipynb", as_version=4),
        SECRET,
        "student00",
    )
    (text,) = [c.source for c in nb.cells if c.id == "task_space-instructions"]
    listed = set(re.findall(r'^- `"([^"]+)"`', text, re.M))
    assert listed == set(lists["student00"])


def test_a_classmates_table_of_choices_loses_where_their_items_differ():
    """A function that answers alice's listed tasks from a table (her answers) scores full as
    alice and loses, as bob, the parts where bob's tasks differ."""
    exercise = EXERCISES["task_space"]
    table = listed_tasks("alice")

    def copied(task):
        return table[task]

    def score(student):
        return sum(
            exercise.points[part]
            for part in exercise.parts
            if check_part(
                exercise,
                copied,
                part,
                graded_seed(SECRET, student, "1.4-workspace", "task_space", part),
            ).passed
        )

    assert score("alice") == exercise.max_score
    assert set(listed_tasks("bob")) != set(table)
    assert score("bob") < exercise.max_score
