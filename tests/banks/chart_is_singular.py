WRONG = {
    "north-pole-only": (
        "only the north pole",
        """
def chart_is_singular(p):
    return bool(np.allclose(p, [0, 0, 1]))
""",
    ),
    "exact-test": (
        "an exact test",
        """
def chart_is_singular(p):
    return bool(p[0] == 0 and p[1] == 0)
""",
    ),
}

CORRECT = {
    "numpy-bool-from-z": """
def chart_is_singular(p):
    return np.abs(p[2]) >= np.sqrt(1 - 1e-12)
""",
}
