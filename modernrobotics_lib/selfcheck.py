"""Deprecated: ``python -m modernrobotics_lib.selfcheck`` is now ``python -m
course_tools.selfcheck``; this alias goes away in the next release."""

import sys
import warnings

if __name__ == "__main__":
    warnings.warn(
        "python -m modernrobotics_lib.selfcheck is now python -m course_tools.selfcheck; "
        "this alias goes away in the next release",
        FutureWarning,
        stacklevel=1,
    )
    from course_tools.selfcheck import main

    sys.exit(main())
