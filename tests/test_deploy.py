"""deploy/: what of the Kubernetes deployment can be checked without a cluster.

Every YAML file parses; the Helm values' mounts name volumes the values define, whose claims
are the PersistentVolumeClaims of deploy/volumes.yaml, and the hub's extra configuration is
Python that mounts the course's claim; the Dockerfile builds on a Jupyter Docker Stacks image,
copies files the repository has and installs the project's ``course`` extra as the Makefile
installs it; the autograde Job runs a real command line of the project, with options its
``--help`` lists, on the course's claim, one shard per completion index.
"""

from __future__ import annotations

import ast
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from course_tools.hub.classroom import STUDENT_SIDE

yaml = pytest.importorskip("yaml")  # PyYAML, which jupyter_events (JupyterLab) depends on

ROOT = Path(__file__).resolve().parent.parent
DEPLOY = ROOT / "deploy"


def load(name: str) -> list:
    return list(yaml.safe_load_all((DEPLOY / name).read_text(encoding="utf-8")))


@pytest.fixture(scope="module")
def values() -> dict:
    return load("z2jh-values.yaml")[0]


@pytest.fixture(scope="module")
def claims() -> set[str]:
    docs = load("volumes.yaml")
    assert all(d["kind"] == "PersistentVolumeClaim" for d in docs)
    assert all(d["spec"]["accessModes"] == ["ReadWriteMany"] for d in docs)
    return {d["metadata"]["name"] for d in docs}


@pytest.fixture(scope="module")
def job() -> dict:
    (doc,) = load("autograde-job.yaml")
    return doc


@pytest.mark.parametrize("path", sorted(DEPLOY.glob("*.yaml")), ids=lambda p: p.name)
def test_every_yaml_file_parses(path):
    docs = list(yaml.safe_load_all(path.read_text(encoding="utf-8")))
    assert docs and all(isinstance(d, dict) for d in docs)


def test_the_values_mount_the_exchange_from_its_claim_in_every_pod(values, claims):
    storage = values["singleuser"]["storage"]
    volumes = {v["name"]: v for v in storage["extraVolumes"]}
    mounts = {m["name"]: m["mountPath"] for m in storage["extraVolumeMounts"]}
    assert set(mounts) <= set(volumes), "a mount names no volume of the values"
    for volume in volumes.values():
        assert volume["persistentVolumeClaim"]["claimName"] in claims
    env = values["singleuser"]["extraEnv"]
    assert mounts["nbgrader-exchange"] == env["ROBOT_MOTION_EXCHANGE"]
    # The students' nbgrader configuration reads the exchange's place from that variable.
    student = (ROOT / "hub/jupyter_config/student/nbgrader_config.py").read_text()
    assert "ROBOT_MOTION_EXCHANGE" in student and "ROBOT_MOTION_COURSE_ID" in student
    config_dir = env["JUPYTER_CONFIG_PATH"].removeprefix("/opt/robot-motion/")
    assert (ROOT / config_dir / "jupyter_server_config.json").is_file()


def test_the_instructors_hook_mounts_the_course_claim(values, claims):
    code = values["hub"]["extraConfig"]["robot-motion-instructors"]
    tree = ast.parse(code)  # Python, as the hub runs it
    names = {
        t.id: n.value.value
        for n in tree.body
        if isinstance(n, ast.Assign) and isinstance(n.value, ast.Constant)
        for t in n.targets
        if isinstance(t, ast.Name)
    }
    assert names["COURSE_CLAIM"] in claims
    assert "c.KubeSpawner.pre_spawn_hook = robot_motion_instructors" in code
    groups = values["hub"]["config"]["JupyterHub"]["load_groups"]
    assert '"instructors"' in code and "instructors" in groups
    for path in re.findall(r"/opt/robot-motion/([\w/]+)", code):
        assert (ROOT / path).is_dir(), path


def test_the_dockerfile_installs_the_projects_course_extra(values):
    text = (DEPLOY / "Dockerfile").read_text(encoding="utf-8")
    lines = re.sub(r"\\\n", " ", text).splitlines()
    instructions = [line.split(None, 1) for line in lines if line and not line.startswith("#")]
    base = next(rest for op, rest in instructions if op == "FROM")
    assert base.startswith("quay.io/jupyter/") and "python-3.11" in base
    copied = [rest.split()[:-1] for op, rest in instructions if op == "COPY"]
    for sources in copied:
        for source in sources:
            if not source.startswith("--"):
                assert (ROOT / source).exists(), f"the Dockerfile copies {source}, which is missing"
    assert ["nbgrader_config.py"] in [[s] for c in copied for s in c]
    runs = " ".join(rest for op, rest in instructions if op == "RUN")
    extra = re.search(r'pip install [^"]*"\.\[(\w+)\]"', runs)
    assert extra, runs
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert extra.group(1) == "course" and "course" in project["optional-dependencies"]
    assert '-e ".[' in (ROOT / "Makefile").read_text()  # the Makefile's install is editable too
    assert values["singleuser"]["image"]["name"] in next(
        line for line in lines if "docker build" in line
    )


def test_the_students_image_holds_the_student_side_alone(values, job):
    """The students' target copies the library and course_tools' student side, exactly what a
    hub student's Python holds; the grader and the declarations come in the instructors'."""
    text = (DEPLOY / "Dockerfile").read_text(encoding="utf-8")
    student, _, instructor = text.partition("FROM student AS instructor")
    copied = [line.split()[1] for line in student.splitlines() if line.startswith("COPY ")]
    course = {c.rstrip("/") for c in copied if c.startswith(("course_tools", "modernrobotics_lib"))}
    assert course == set(STUDENT_SIDE)
    assert "COPY course_tools/ course_tools/" in instructor
    assert "COPY nbgrader_config.py" in instructor and "nbgrader_config.py" not in student
    hook = values["hub"]["extraConfig"]["robot-motion-instructors"]
    assert "spawner.image = INSTRUCTOR_IMAGE" in hook and "robot-motion-instructor:" in hook
    container = job["spec"]["template"]["spec"]["containers"][0]
    assert container["image"].startswith("robot-motion-instructor:")


def test_the_job_runs_a_real_command_of_the_project_per_shard(job, claims):
    spec = job["spec"]
    assert spec["completionMode"] == "Indexed"
    (container,) = spec["template"]["spec"]["containers"]
    env = {e["name"]: e for e in container["env"]}
    assert int(env["SHARDS"]["value"]) == spec["completions"]
    index = env["SHARD"]["valueFrom"]["fieldRef"]["fieldPath"]
    assert index == "metadata.annotations['batch.kubernetes.io/job-completion-index']"
    command, args = container["command"], container["args"]
    assert command[:2] == ["python", "-m"]
    used = set(re.findall(r"\$\((\w+)\)", " ".join(args)))
    assert used <= set(env), f"the arguments use variables the container lacks: {used - set(env)}"
    helped = subprocess.run(
        [sys.executable, *command[1:], "--help"], capture_output=True, text=True, check=False
    )
    assert helped.returncode == 0, helped.stderr
    for option in [a for a in args if a.startswith("--")]:
        assert option in helped.stdout, f"{option} is no option of {' '.join(command)}"
    assert args[args.index("--jobs") + 1] == "1"
    assert args[args.index("--shard") + 1] == "$(SHARD)/$(SHARDS)"
    volumes = {v["name"]: v for v in spec["template"]["spec"]["volumes"]}
    for mount in container["volumeMounts"]:
        assert mount["name"] in volumes
        assert volumes[mount["name"]]["persistentVolumeClaim"]["claimName"] in claims
    course = args[args.index("--course") + 1]
    assert course in {m["mountPath"] for m in container["volumeMounts"]}


def test_the_readme_names_every_file_of_the_folder():
    readme = (DEPLOY / "README.md").read_text(encoding="utf-8")
    for path in DEPLOY.iterdir():
        if path.name != "README.md":
            assert f"`{path.name}`" in readme, path.name
