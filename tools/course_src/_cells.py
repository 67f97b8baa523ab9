"""Cell constructors for the course notebook sources (see tools/build_course.py)."""

import textwrap


def md(text: str) -> tuple[str, str]:
    """A markdown cell."""
    return ("md", textwrap.dedent(text))


def code(text: str) -> tuple[str, str]:
    """A code cell."""
    return ("code", textwrap.dedent(text))


#: The first code cell of every chapter.
SETUP = code("""
    import numpy as np
    import modernrobotics_lib as mr
    from modernrobotics_lib import plotting
    np.set_printoptions(precision=3, suppress=True)
""")


def check_yourself(section: str, assignment: str, notebook: str, what: str) -> tuple[str, str]:
    """The closing "check yourself" cell, pointing to an exercise notebook."""
    return md(f"""
        ## Check yourself

        {what}

        The exercise is [`exercises/{assignment}/{notebook}`](../exercises/{assignment}/{notebook})
        (section {section}). Copy it into a folder of your own first and work in the copy (README,
        "For students"); its visible test cells tell you at once whether your answer to the worked
        example is right. To grade your copy against the hidden tests as well, without an
        instructor, run from the repository root (README, "Self-check for self-study"):

        ```bash
        mkdir -p my-work && cp exercises/{assignment}/{notebook} my-work/
        .venv/bin/python -m modernrobotics_lib.selfcheck my-work/{notebook}
        ```
    """)
