WRONG = {
    "all-subtracted": (
        "the nonholonomic constraints subtracted too",
        """
def cspace_dimension(n, constraints):
    return n - len(constraints)
""",
    ),
    "substring": (
        "the nonholonomic constraints subtracted too",
        """
def cspace_dimension(n, constraints):
    return n - sum(1 for c in constraints if "holonomic" in c)
""",
    ),
    "the-other-kind": (
        "subtracted instead of the holonomic ones",
        """
def cspace_dimension(n, constraints):
    return n - constraints.count("nonholonomic")
""",
    ),
    "returns-k": (
        "the number of constraints returned",
        """
def cspace_dimension(n, constraints):
    return constraints.count("holonomic")
""",
    ),
    "list-only": (
        "raised AttributeError",
        """
def cspace_dimension(n, constraints):
    constraints.sort()
    return n - constraints.count("holonomic")
""",
    ),
    "startswith-h": (
        None,
        """
def cspace_dimension(n, constraints):
    return n - sum(c.startswith("h") for c in constraints) - (len(constraints) > n)
""",
    ),
}

CORRECT = {
    "count": """
def cspace_dimension(n, constraints):
    return n - list(constraints).count("holonomic")
""",
    "not-non": """
def cspace_dimension(n, constraints):
    return n - sum(not c.startswith("non") for c in constraints)
""",
    "numpy": """
def cspace_dimension(n, constraints):
    return np.int64(n) - np.sum(np.array(constraints, dtype=object) == "holonomic")
""",
}
