"""Checks for the course's autograded exercises (nbgrader hidden tests).

A hidden test cell is one short call, e.g. ``check_rodrigues(rodrigues, "edge")``: it runs the
student's function on the cases of one part and returns None, or raises :class:`CheckFailed`
(an ``AssertionError``) whose message shows the input, the expected and the received value and
names the likely mistake. Parts, each graded in its own cell for partial credit:

``"example"``  the worked example of the instructions (the visible test)
``"basic"``    fixed textbook cases
``"random"``   seeded random cases
``"edge"``     the cases that matter: θ = 0, tiny θ, θ = π, pure translations, negative counts, ...

Checks are deterministic, never write to stderr (warnings of the student's code are captured and
shown in the failure message) and never modify the student's inputs. The core library never
imports this package.
"""

from __future__ import annotations

from collections.abc import Callable

from ._harness import CheckFailed, Exercise
from .configuration import (
    CHART_IS_SINGULAR,
    FOUR_BAR_PFAFFIAN,
    PLANAR_2R_REACHABLE,
    ROLLING_COIN_PFAFFIAN,
    SPHERE_CHART,
)
from .dof import GRUBLER
from .motions import (
    ADJOINT,
    CHANGE_WRENCH_FRAME,
    SCREW_AXIS,
    SE3_EXP,
    TRANSFORM_INVERSE,
)
from .rotations import IS_ROTATION, LOG_SO3, RODRIGUES, SKEW, SPATIAL_ANGULAR_VELOCITY

PARTS = ("example", "basic", "random", "edge")

#: Every checked exercise by the name of the function the student writes, with its section.
SECTIONS: dict[str, str] = {
    "grubler": "1.1", "sphere_chart": "1.2", "chart_is_singular": "1.2",
    "four_bar_pfaffian": "1.3", "rolling_coin_pfaffian": "1.3", "planar_2r_reachable": "1.4", "is_rotation": "1.5",
    "skew": "1.6", "spatial_angular_velocity": "1.6", "rodrigues": "1.7", "log_so3": "1.7",
    "transform_inverse": "1.8", "se3_exp": "1.9", "change_wrench_frame": "1.9", "adjoint": "1.9",
    "screw_axis": "1.9",
}
EXERCISES: dict[str, Exercise] = {e.name: e for e in (
    GRUBLER, SPHERE_CHART, CHART_IS_SINGULAR, FOUR_BAR_PFAFFIAN, ROLLING_COIN_PFAFFIAN, PLANAR_2R_REACHABLE,
    IS_ROTATION, SKEW, SPATIAL_ANGULAR_VELOCITY, RODRIGUES, LOG_SO3, TRANSFORM_INVERSE, SE3_EXP,
    CHANGE_WRENCH_FRAME, ADJOINT, SCREW_AXIS)}


def _check_function(exercise: Exercise) -> Callable[..., None]:
    def check(student: Callable, part: str = "example") -> None:
        exercise.check(student, part)

    check.__name__ = check.__qualname__ = f"check_{exercise.name}"
    check.__doc__ = (f"Check the student's ``{exercise.signature}`` (section "
                     f"{SECTIONS[exercise.name]}) on the cases of ``part``, one of {PARTS}; "
                     "return None or raise CheckFailed.")
    return check


check_grubler = _check_function(GRUBLER)
check_sphere_chart = _check_function(SPHERE_CHART)
check_chart_is_singular = _check_function(CHART_IS_SINGULAR)
check_four_bar_pfaffian = _check_function(FOUR_BAR_PFAFFIAN)
check_rolling_coin_pfaffian = _check_function(ROLLING_COIN_PFAFFIAN)
check_planar_2r_reachable = _check_function(PLANAR_2R_REACHABLE)
check_is_rotation = _check_function(IS_ROTATION)
check_skew = _check_function(SKEW)
check_spatial_angular_velocity = _check_function(SPATIAL_ANGULAR_VELOCITY)
check_rodrigues = _check_function(RODRIGUES)
check_log_so3 = _check_function(LOG_SO3)
check_transform_inverse = _check_function(TRANSFORM_INVERSE)
check_se3_exp = _check_function(SE3_EXP)
check_change_wrench_frame = _check_function(CHANGE_WRENCH_FRAME)
check_adjoint = _check_function(ADJOINT)
check_screw_axis = _check_function(SCREW_AXIS)

__all__ = [
    "EXERCISES",
    "PARTS",
    "SECTIONS",
    "CheckFailed",
    "check_adjoint",
    "check_change_wrench_frame",
    "check_chart_is_singular",
    "check_four_bar_pfaffian",
    "check_grubler",
    "check_is_rotation",
    "check_log_so3",
    "check_planar_2r_reachable",
    "check_rodrigues",
    "check_rolling_coin_pfaffian",
    "check_screw_axis",
    "check_se3_exp",
    "check_skew",
    "check_spatial_angular_velocity",
    "check_sphere_chart",
    "check_transform_inverse",
]
