WRONG = {
    "pairs-twice": (
        "counted twice",
        """
def rigid_body_dof(n):
    return n + n * (n - 1)
""",
    ),
    "angles-as-axes": (
        "as many angles as axes",
        """
def rigid_body_dof(n):
    return 2 * n
""",
    ),
    "only-angles": (
        "only the angular freedoms",
        """
def rigid_body_dof(n):
    return n * (n - 1) // 2
""",
    ),
    "only-linear": (
        "only the linear freedoms",
        """
def rigid_body_dof(n):
    return n
""",
    ),
    "matrix-entries": (
        "n^2 freedoms",
        """
def rigid_body_dof(n):
    return n ** 2
""",
    ),
    "hard-coded-3d": (
        None,
        """
def rigid_body_dof(n):
    return 6 if n == 3 else 3
""",
    ),
    "returns-nothing": (
        "forget the `return`",
        """
def rigid_body_dof(n):
    dof = n + n * (n - 1) // 2
""",
    ),
}

CORRECT = {
    "triangular": """
def rigid_body_dof(n):
    return n * (n + 1) // 2
""",
    "float-division": """
def rigid_body_dof(n):
    return n + n * (n - 1) / 2
""",
    "comb": """
import math


def rigid_body_dof(n):
    return n + math.comb(int(n), 2)
""",
}

WRONG["half-of-all"] = (
    "A count is a whole number",
    """
def rigid_body_dof(n):
    return (n + n * (n - 1)) / 2
""",
)
