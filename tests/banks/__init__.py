"""Banks of wrong and correct student implementations (see README.md)."""

from __future__ import annotations

import importlib
from dataclasses import dataclass

MODULES = ("grubler", "sphere_chart", "chart_is_singular", "rolling_coin_pfaffian",
           "planar_2r_reachable", "is_rotation", "skew", "spatial_angular_velocity", "rodrigues",
           "log_so3", "transform_inverse", "se3_exp", "change_wrench_frame", "adjoint", "screw_axis")


@dataclass(frozen=True)
class Entry:
    assignment: str
    function: str
    id: str
    source: str
    correct: bool
    keyword: str | None = None

    @property
    def student(self) -> str:
        """A student id for nbgrader: one per entry."""
        return f"{'right' if self.correct else 'wrong'}-{self.function}-{self.id}"


def entries() -> list[Entry]:
    out = []
    for name in MODULES:
        mod = importlib.import_module(f"{__name__}.{name}")
        for key, (keyword, source) in mod.WRONG.items():
            out.append(Entry(mod.ASSIGNMENT, mod.FUNCTION, key, source.strip() + "\n", False,
                             keyword))
        for key, source in mod.CORRECT.items():
            out.append(Entry(mod.ASSIGNMENT, mod.FUNCTION, key, source.strip() + "\n", True))
    return out
