"""The self-check command: nbgrader's own autograder on one notebook, in a scratch course."""

from __future__ import annotations

import hashlib
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from course_tools.common import cells

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
RELEASE = ROOT / "exercises" / "1.1-degrees-of-freedom" / "degrees_of_freedom.ipynb"
INSTRUCTOR_STATE = ("gradebook.db", "submitted", "autograded", "feedback")


def selfcheck(*args, cwd=ROOT):
    return subprocess.run(
        [sys.executable, "-m", "course_tools.student.selfcheck", *map(str, args)],
        cwd=cwd,
        capture_output=True,
        text=True,
        check=False,
    )


def with_solution(tmp_path: Path, body: str, name="degrees_of_freedom.ipynb") -> Path:
    nb = nbformat.read(RELEASE, 4)
    cells.find(nb, "grubler-solution").source = body
    path = tmp_path / name
    nbformat.write(nb, path)
    return path


def grubler_points(report: str) -> dict[str, int]:
    """The points of grubler's test cells in a self-check report."""
    return {
        part: int(float(score))
        for part, score in re.findall(r"grubler-(\w+) +([\d.]+) / [\d.]+", report)
    }


def state():
    out = {}
    for name in INSTRUCTOR_STATE:
        p = ROOT / name
        out[name] = (
            sorted(str(q) for q in p.rglob("*"))
            if p.is_dir()
            else (hashlib.sha256(p.read_bytes()).hexdigest() if p.exists() else None)
        )
    return out


def test_a_release_scores_zero_and_says_why():
    before = state()
    digest = hashlib.sha256(RELEASE.read_bytes()).hexdigest()
    proc = selfcheck(RELEASE)
    assert proc.returncode == 1, proc.stderr
    assert "1.1-degrees-of-freedom/degrees_of_freedom.ipynb: 0 / " in proc.stdout
    assert re.search(r"grubler-edge +0 / 2", proc.stdout) and "NotImplementedError" in proc.stdout
    assert "Not full marks yet" in proc.stdout
    assert hashlib.sha256(RELEASE.read_bytes()).hexdigest() == digest
    assert state() == before


def test_a_nearly_right_answer_gets_its_points_and_the_named_mistake(tmp_path):
    path = with_solution(
        tmp_path,
        "def grubler(m, N, joint_freedoms):\n"
        "    return max(0, m * (N - 1 - len(joint_freedoms)) + "
        "sum(joint_freedoms))\n",
        name="my_copy.ipynb",
    )
    proc = selfcheck(path, "--assignment", "1.1-degrees-of-freedom")
    assert proc.returncode == 1, proc.stderr
    assert grubler_points(proc.stdout) == {"example": 1, "basic": 1, "random": 0, "edge": 0}
    assert "clipped to 0" in proc.stdout


def test_a_right_answer_gets_all_its_points_from_anywhere(tmp_path):
    path = with_solution(
        tmp_path,
        "def grubler(m, N, joint_freedoms):\n"
        "    return m * (N - 1) - sum(m - f for f in joint_freedoms)\n",
    )
    proc = selfcheck(path, "--course", ROOT, cwd=tmp_path)
    assert proc.returncode in (0, 1), proc.stdout + proc.stderr  # 1: the other tasks are left
    assert grubler_points(proc.stdout) == {"example": 1, "basic": 1, "random": 2, "edge": 2}


@pytest.mark.parametrize(
    "args, says",
    [
        (["no_such.ipynb"], "no such notebook"),
        (["README.md"], "not a readable notebook"),
        ([RELEASE, "--assignment", "9.9-nothing"], "unknown assignment"),
    ],
)
def test_bad_input_gets_a_clear_error(args, says, tmp_path):
    proc = selfcheck(*[ROOT / a if a == "README.md" else a for a in args])
    assert proc.returncode == 2
    assert says in proc.stderr


def test_a_notebook_of_unknown_name_needs_the_assignment(tmp_path):
    path = with_solution(tmp_path, "pass\n", name="renamed.ipynb")
    proc = selfcheck(path)
    assert proc.returncode == 2 and "--assignment" in proc.stderr


def test_a_duplicated_graded_cell_is_graded_once(tmp_path):
    nb = nbformat.read(RELEASE, 4)
    index = nb.cells.index(cells.find(nb, "grubler-example"))
    copy = nbformat.from_dict(nb.cells[index])
    copy.id = "a-copy"
    nb.cells.insert(index + 1, copy)
    path = tmp_path / RELEASE.name
    nbformat.write(nb, path)
    proc = selfcheck(path)
    assert proc.returncode == 1, proc.stderr  # graded (the last copy counts), not refused
    assert proc.stdout.count("grubler-example ") == 1


# -- the cached, in-process self-check (issue 18) ---------------------------------------------

SOLVED_1_1 = ROOT / "solutions" / "1.1-degrees-of-freedom" / "degrees_of_freedom.ipynb"


def test_a_check_leaves_the_process_as_it_found_it_and_the_cache_without_submissions(tmp_path):
    import os

    from course_tools.common.cached_course import CachedCourse, course_key
    from course_tools.student.selfcheck import selfcheck as check

    cache, cwd = tmp_path / "cache", os.getcwd()
    execution = os.environ.get("NBGRADER_EXECUTION")
    result = check(SOLVED_1_1, course_root=ROOT, cache=cache)
    assert result.score == result.max_score > 0
    assert os.getcwd() == cwd and os.environ.get("NBGRADER_EXECUTION") == execution
    course = CachedCourse(ROOT, cache)
    assert course.root == cache / course_key(ROOT) and [p.name for p in cache.iterdir()] == [
        course.root.name
    ]
    assert (course.root / ".generated" / "1.1-degrees-of-freedom").exists()
    assert not (course.root / "submitted").exists() and not (course.root / "autograded").exists()
    # A second check of another notebook reuses the generated assignment.
    stamp = (course.root / "gradebook.db").stat().st_mtime_ns
    assert check(RELEASE, course_root=ROOT, cache=cache).score == 0
    assert (course.root / "gradebook.db").stat().st_mtime_ns == stamp


def test_the_cache_key_follows_the_solutions_and_the_configuration(tmp_path):
    import shutil

    from course_tools.common.cached_course import course_key

    copy = tmp_path / "course"
    shutil.copytree(ROOT / "solutions", copy / "solutions")
    shutil.copy2(ROOT / "nbgrader_config.py", copy / "nbgrader_config.py")
    key = course_key(copy)
    assert key == course_key(ROOT)
    (copy / "solutions" / ".ipynb_checkpoints").mkdir()
    (copy / "solutions" / ".ipynb_checkpoints" / "x.ipynb").write_text("{}")
    assert course_key(copy) == key  # JupyterLab's checkpoints are not the course
    source = next((copy / "solutions").glob("1.1-*/*.ipynb"))
    source.write_bytes(source.read_bytes() + b"\n")
    assert course_key(copy) != key
    source.write_bytes(source.read_bytes()[:-1])
    with open(copy / "nbgrader_config.py", "a") as f:
        f.write("\n# changed\n")
    assert course_key(copy) != key


def test_checks_started_together_on_an_empty_cache_both_grade(tmp_path):
    env = {**__import__("os").environ, "ROBOT_MOTION_SELFCHECK_CACHE": str(tmp_path / "c")}
    procs = [
        subprocess.Popen(
            [sys.executable, "-m", "course_tools.student.selfcheck", str(nb)],
            cwd=ROOT,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for nb in (SOLVED_1_1, RELEASE)
    ]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 1], outs
    assert "Full marks" in outs[0][0] and "Not full marks yet" in outs[1][0]
    assert len(list((tmp_path / "c").iterdir())) == 1  # one course built, no leftovers


def test_json_output_carries_the_points_and_the_messages():
    import json

    proc = selfcheck(RELEASE, "--json")
    assert proc.returncode == 1, proc.stderr
    data = json.loads(proc.stdout)
    assert data["assignment"] == "1.1-degrees-of-freedom" and data["student"] == "selfcheck"
    edge = next(c for c in data["cells"] if c["grade_id"] == "grubler-edge")
    assert edge["score"] == 0 and edge["max_score"] == 2
    assert "NotImplementedError" in edge["message"]


# -- the lazy stand-in for rfc3987_syntax -----------------------------------------------------

IRI_VALUES = [
    "https://example.org/ä/path?q=1#frag",
    "http://[::1]:8080/",
    "not an iri",
    "http://exa mple.org",
    "relative/path",
    "urn:isbn:0451450523",
]
IRI_PROBE = (
    "import json, sys\n"
    "from course_tools import fast_imports\n"
    "installed = fast_imports.install()\n"
    "import jsonschema\n"
    "checker = jsonschema.FormatChecker()\n"
    "imported = {'lark': 'lark' in sys.modules, 'lazy': fast_imports.is_lazy()}\n"
    "values = json.loads(sys.argv[1])\n"
    "answers = [[checker.conforms(v, f) for f in ('iri', 'iri-reference')] for v in values]\n"
    "print(json.dumps([installed, imported, answers, fast_imports.is_lazy()]))\n"
)


def _probe(eager: bool):
    import json
    import os

    env = {**os.environ, "COURSE_TOOLS_EAGER_IMPORTS": "1" if eager else "0"}
    proc = subprocess.run(
        [sys.executable, "-c", IRI_PROBE, json.dumps(IRI_VALUES)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(proc.stdout)


def test_the_stand_in_answers_iri_checks_as_the_real_module_does():
    installed, imported, answers, lazy_after = _probe(eager=False)
    real_installed, real_imported, real_answers, _ = _probe(eager=True)
    assert installed and not real_installed
    assert imported == {"lark": False, "lazy": True}  # jsonschema imported, grammars not built
    assert real_imported["lark"] is True
    assert answers == real_answers
    assert {a for pair in answers for a in pair} == {True, False}  # the values tell them apart
    assert lazy_after is False  # the first check loaded the real module


def test_importing_the_selfcheck_builds_no_grammar():
    code = (
        "import sys, course_tools.student.selfcheck, nbformat, nbgrader.converters\n"
        "from course_tools import fast_imports\n"
        "print('lark' in sys.modules, 'jsonschema' in sys.modules, fast_imports.is_lazy())\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True
    )
    assert proc.stdout.split() == ["False", "True", "True"]


def test_an_unusable_cache_folder_is_a_clear_error_not_fewer_points(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    proc = selfcheck(RELEASE, "--cache", blocker / "cache")
    assert proc.returncode == 2
    assert "cannot grade" in proc.stderr and "--cache DIR" in proc.stderr
