"""The traps of sections 1.5-1.9, each with its test: what the instructions promise is what the
checks do, the thresholds they state are visited just inside and just outside, and a student who
reuses an earlier function of the notebook is never punished for it."""

from __future__ import annotations

import numpy as np
import pytest

from course_tools.authoring.bankcheck import namespace_for
from course_tools.authoring.cases import rotation, unit
from course_tools.authoring.exercises import ASSIGNMENT_OF, ASSIGNMENTS, EXERCISES
from course_tools.authoring.instructions import instructions_text
from course_tools.grading.checks import CheckFailed, check

SECTIONS = ("1.5", "1.6", "1.7", "1.8", "1.9")
OURS = [e for a in ASSIGNMENTS if a.section in SECTIONS for e in a.exercises]


def failure(name, func, part) -> CheckFailed:
    with pytest.raises(CheckFailed) as info:
        check(name, func, part)
    return info.value


def angles_of(name, part="edge"):
    """The rotation angles of the cases of a part whose first argument is a rotation."""
    out = []
    for case in EXERCISES[name].cases_of(part):
        R = np.asarray(case.args[0], dtype=float)[:3, :3]
        out.append(float(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))))
    return out


def test_every_section_has_enough_tasks():
    count = {a.section: len(a.exercises) for a in ASSIGNMENTS if a.section in SECTIONS}
    assert all(n >= 4 for n in count.values()) and count["1.9"] >= 6, count


@pytest.mark.parametrize("exercise", OURS, ids=lambda e: e.name)
def test_instructions_say_what_is_accepted_and_that_inputs_stay(exercise):
    text = instructions_text(exercise)
    assert "**What is accepted.**" in text
    assert "Do not modify the inputs" in text
    assert "up to about 1e-12" not in text  # which quantity? (now stated per step)


def test_adjoint_comes_before_the_tasks_that_may_call_it():
    names = [e.name for e in ASSIGNMENT_OF["adjoint"].exercises]
    for user in ("change_twist_frame", "change_wrench_frame", "sensor_wrench"):
        assert names.index("adjoint") < names.index(user)
    assert names.index("change_wrench_frame") < names.index("sensor_wrench")


@pytest.mark.parametrize(
    "name, source",
    [
        (
            "change_wrench_frame",
            "def change_wrench_frame(T_ab, F_a):\n    return adjoint(T_ab).T @ F_a",
        ),
        (
            "change_twist_frame",
            "def change_twist_frame(T_ab, V_b):\n    return adjoint(T_ab) @ V_b",
        ),
        (
            "sensor_wrench",
            "def sensor_wrench(T_hf, F_h, T_af, F_a):\n"
            "    return change_wrench_frame(T_hf, F_h) + change_wrench_frame(T_af, F_a)",
        ),
        (
            "exp_so3",
            "def exp_so3(w):\n    t = np.linalg.norm(w)\n"
            "    return np.eye(3) if t == 0 else rodrigues(w / t, t)",
        ),
        (
            "rotation_between",
            "def rotation_between(R_sa, R_sb):\n    return log_so3(R_sa.T @ R_sb)",
        ),
        (
            "body_angular_velocity",
            "def body_angular_velocity(R, omega_s):\n    return unskew(R.T @ skew(omega_s) @ R)",
        ),
        (
            "transform_inverse",
            "def transform_inverse(T):\n"
            "    return rp_to_transform(T[:3, :3].T, -T[:3, :3].T @ T[:3, 3])",
        ),
        (
            "object_in_hand_frame",
            "def object_in_hand_frame(T_ac, T_ad, T_de):\n"
            "    return transform_inverse(T_ac) @ T_ad @ T_de",
        ),
        (
            "rotate_frame",
            "def rotate_frame(R_sb, R_rot, in_body_frame):\n"
            "    if in_body_frame:\n"
            "        return chain_rotations(R_sb, R_rot)\n"
            "    return chain_rotations(R_rot, R_sb)",
        ),
    ],
)
def test_reusing_an_earlier_function_of_the_notebook_scores_full(name, source):
    namespace = namespace_for(name)  # the setup cell and the solutions above, top to bottom
    exec(source, namespace)
    for part in EXERCISES[name].parts:
        assert check(name, namespace[name], part) is None


def test_is_rotation_accepts_a_numpy_bool_and_says_so():
    assert "np.bool_" in instructions_text(EXERCISES["is_rotation"])

    def numpy_bool(R):
        return np.all(np.abs(R.T @ R - np.eye(3)) <= 1e-6) & (np.linalg.det(R) > 0)

    for part in EXERCISES["is_rotation"].parts:
        assert check("is_rotation", numpy_bool, part) is None


def test_is_rotation_visits_each_side_of_its_tolerance_and_each_condition_alone():
    notes = " ".join(c.note for c in EXERCISES["is_rotation"].cases_of("robust"))
    assert "within 1e-6" in notes and "just outside" in notes
    basic = EXERCISES["is_rotation"].cases_of("basic")
    dets = [np.linalg.det(c.args[0]) for c in basic]
    grams = [np.abs(c.args[0].T @ c.args[0] - np.eye(3)).max() for c in basic]
    assert any(d < 0 and g < 1e-12 for d, g in zip(dets, grams))  # orthogonal, det -1
    assert any(abs(d - 1) < 1e-12 and g > 0.1 for d, g in zip(dets, grams))  # det 1, a shear


def test_a_nested_list_and_scipy_are_accepted():
    from scipy.linalg import expm

    def nested(omega_hat, theta):
        w1, w2, w3 = omega_hat
        return expm(np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]]) * theta).tolist()

    for part in EXERCISES["rodrigues"].parts:
        assert check("rodrigues", nested, part) is None


def test_modifying_an_input_fails_with_the_reason():
    def in_place(T):
        T[:3, :3] = T[:3, :3].T.copy()
        T[:3, 3] = -T[:3, :3] @ T[:3, 3]
        return T

    assert "modified its input" in str(failure("transform_inverse", in_place, "example"))


def test_log_so3_states_its_thresholds():
    text = instructions_text(EXERCISES["log_so3"])
    for said in ("np.clip(c, -1, 1)", "theta == 0", r"c \ge 0", "np.isclose"):
        assert said in text, said


def test_the_isclose_trap_of_log_so3_is_named_with_its_hint():
    def isclose_at_pi(R):
        theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
        if theta == 0:
            return np.zeros(3)
        if np.isclose(np.trace(R), -1):
            B = (R + np.eye(3)) / 2
            k = int(np.argmax(np.diag(B)))
            return B[:, k] / np.sqrt(B[k, k]) * np.pi
        W = (R - R.T) / (2 * np.sin(theta))
        return np.array([W[2, 1], W[0, 2], W[1, 0]]) * theta

    for part in ("example", "basic", "random"):
        assert check("log_so3", isclose_at_pi, part) is None
    error = failure("log_so3", isclose_at_pi, "edge")
    assert "np.isclose(np.trace(R), -1) with its default tolerance" in error.mistake
    assert "step 4" in str(error)


@pytest.mark.parametrize("name", ["rodrigues", "exp_so3", "log_so3", "se3_exp", "log_se3"])
def test_small_angles_between_1e_12_and_1e_6_are_visited(name):
    # in the edge part, or in the robust part where the task has one
    parts = [p for p in ("edge", "robust") if p in EXERCISES[name].parts]
    cases = [c for p in parts for c in EXERCISES[name].cases_of(p)]
    if name in ("rodrigues", "se3_exp"):
        thetas = [abs(c.args[1]) for c in cases]
    elif name == "exp_so3":
        thetas = [np.linalg.norm(c.args[0]) for c in cases]
    else:
        thetas = [t for p in parts for t in angles_of(name, p)]
    # a shortcut "R = I below 1e-6" (or below anything larger) fails there
    assert any(1e-12 < t < 1e-6 for t in thetas), thetas


@pytest.mark.parametrize("name", ["log_so3", "log_se3"])
def test_logs_visit_pi_about_mixed_axes_and_just_short_of_pi(name):
    thetas = angles_of(name)
    assert any(t == np.pi for t in thetas) or any(abs(t - np.pi) < 1e-7 for t in thetas)
    assert any(1e-6 < np.pi - t < 1e-2 for t in thetas)
    mixed = 0
    for case in EXERCISES[name].cases_of("edge"):
        R = np.asarray(case.args[0], dtype=float)[:3, :3]
        if abs(np.trace(R) + 1) < 1e-12:
            axis = np.sqrt(np.clip(np.diag((R + np.eye(3)) / 2), 0, None))
            signs = np.sign((R + np.eye(3))[np.argmax(axis)])
            mixed += len(set(signs[signs != 0])) > 1
    assert mixed >= 1


def test_screw_axis_says_what_an_infinite_pitch_means():
    text = instructions_text(EXERCISES["screw_axis"])
    assert "np.inf" in text and "−∞" in text and "never passed" in text
    assert all(
        c.args[2] != -np.inf
        for p in ("basic", "random", "edge")
        for c in EXERCISES["screw_axis"].cases_of(p)
    )


def test_the_log_so3_solution_is_accurate_where_the_naive_branches_are_not():
    # The taught log is accurate within half the comparison's tolerance (1e-7) on a dense band
    # near pi, where (R - R^T)/(2 sin theta) and (R + I)/2 both fail; its worst error, about
    # 3e-8 near pi - 3e-8, is the conditioning of arccos there.
    import modernrobotics_lib as ml

    log = EXERCISES["log_so3"].solution
    for delta in np.geomspace(1e-12, 1e-2, 41):
        R = rotation(unit([1, -2, 2]), np.pi - delta)
        assert ml.exp_coords_close(log(R), ml.exp_coords_from_rotation(R), atol=5e-8, rtol=0)
