"""Deprecated: the exercises' checks moved to :mod:`course_tools.grading`; this goes away in the
next release.

Kept for the exercise notebooks released before the move, whose test cells say
``from modernrobotics_lib.grading import check_rodrigues``. The library itself never imports it.
"""

import warnings

warnings.warn(
    "modernrobotics_lib.grading moved to course_tools.grading (a test cell now reads "
    'check("rodrigues", rodrigues, "example")); this alias goes away in the next release',
    FutureWarning,
    stacklevel=2,
)


def __getattr__(attr: str):
    from course_tools.grading import check

    if not attr.startswith("check_"):
        raise AttributeError(f"module {__name__!r} has no attribute {attr!r}")
    name = attr.removeprefix("check_")

    def check_one(student, part="example"):
        check(name, student, part)

    check_one.__name__ = attr
    return check_one
