"""The comparators an exercise may declare (``accept``, ``equivalent``) for answers that are
right in more than one form. They hold no answer: a student's environment has them, and the
released checks name them (:mod:`.example_data`)."""

from __future__ import annotations

import numpy as np

from modernrobotics_lib import exp_coords_close

from .model import ATOL, RTOL


def log_accept(case, expected, value) -> bool:
    """An exercise's ``accept`` for logarithms, ω̂θ or Sθ: θ in [0, π], and the expected value
    or, at θ = π, its mirror (both are logarithms of the same rotation or transform)."""
    if np.linalg.norm(value[:3]) > np.pi + ATOL:
        return False
    return bool(exp_coords_close(value, expected, atol=ATOL, rtol=RTOL))


def angles_equal(a, b) -> bool:
    """Equal entry by entry up to whole turns: the same configuration of a torus."""
    d = np.mod(np.asarray(a) - np.asarray(b) + np.pi, 2 * np.pi) - np.pi
    return bool(np.all(np.abs(d) <= ATOL + RTOL * np.abs(np.asarray(a))))
