WRONG = {
    "north-pole-only": (
        "only the north pole",
        """
def chart_is_singular(p):
    return bool(np.hypot(p[0], p[1]) <= TOLERANCE and p[2] > 0)
""",
    ),
    "exact-test": (
        "an exact test",
        """
def chart_is_singular(p):
    return bool(p[0] == 0 and p[1] == 0)
""",
    ),
    "axes-as-poles": (
        "x = 0 or y = 0 taken as singular",
        """
def chart_is_singular(p):
    return bool(abs(p[0]) <= TOLERANCE or abs(p[1]) <= TOLERANCE)
""",
    ),
    "strict": (
        "a strict inequality",
        """
def chart_is_singular(p):
    return bool(np.hypot(p[0], p[1]) < TOLERANCE)
""",
    ),
    "looser-isclose": (
        "a looser tolerance",
        """
def chart_is_singular(p):
    return bool(np.hypot(p[0], p[1]) <= 1e-5)
""",
    ),
    "stricter": (
        "a stricter tolerance",
        """
def chart_is_singular(p):
    return bool(np.hypot(p[0], p[1]) <= 1e-7)
""",
    ),
    "z-near-one": (
        "|z| compared with 1 - tolerance",
        """
def chart_is_singular(p):
    return bool(abs(p[2]) >= 1 - TOLERANCE)
""",
    ),
    "isclose-default": (
        "a looser tolerance",
        """
def chart_is_singular(p):
    return bool(np.isclose(abs(p[2]), 1.0))
""",
    ),
    "returns-int": (
        "Expected True or False",
        """
def chart_is_singular(p):
    return int(np.hypot(p[0], p[1]) <= TOLERANCE)
""",
    ),
}

CORRECT = {
    "numpy-bool-from-z": """
def chart_is_singular(p):
    return np.abs(p[2]) >= np.sqrt(1 - TOLERANCE**2)
""",
    "squared": """
def chart_is_singular(p):
    x, y, z = p
    return x * x + y * y <= TOLERANCE * TOLERANCE
""",
    "norm-of-slice": """
def chart_is_singular(p):
    return bool(np.linalg.norm(np.asarray(p)[:2]) <= 1e-6)
""",
}
