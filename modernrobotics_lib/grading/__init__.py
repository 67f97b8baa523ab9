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

from typing import Callable

from ._harness import CheckFailed, Exercise
from .dof import GRUBLER
from .motions import CHANGE_WRENCH_FRAME, SE3_EXP
from .rotations import RODRIGUES

#: Every checked exercise, by the name of the function the student writes.
EXERCISES: dict[str, Exercise] = {
    e.name: e for e in (GRUBLER, RODRIGUES, SE3_EXP, CHANGE_WRENCH_FRAME)
}

PARTS = ("example", "basic", "random", "edge")


def check_grubler(grubler: Callable, part: str = "example") -> None:
    """Check ``grubler(m, N, joint_freedoms)`` (section 1.1) on the cases of ``part``."""
    GRUBLER.check(grubler, part)


def check_rodrigues(rodrigues: Callable, part: str = "example") -> None:
    """Check ``rodrigues(omega_hat, theta)`` (section 1.7) on the cases of ``part``."""
    RODRIGUES.check(rodrigues, part)


def check_se3_exp(se3_exp: Callable, part: str = "example") -> None:
    """Check ``se3_exp(S, theta)`` (section 1.9) on the cases of ``part``."""
    SE3_EXP.check(se3_exp, part)


def check_change_wrench_frame(change_wrench_frame: Callable, part: str = "example") -> None:
    """Check ``change_wrench_frame(T_ab, F_a)`` (section 1.9) on the cases of ``part``."""
    CHANGE_WRENCH_FRAME.check(change_wrench_frame, part)


__all__ = ["CheckFailed", "EXERCISES", "PARTS", "check_change_wrench_frame", "check_grubler",
           "check_rodrigues", "check_se3_exp"]
