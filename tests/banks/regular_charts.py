WRONG = {
    "names-the-singular-chart": (
        "the singular chart named",
        """
def regular_charts(p):
    x, y, z = p
    if np.hypot(x, y) <= TOLERANCE:
        return "A only"
    if np.hypot(y, z) <= TOLERANCE:
        return "B only"
    return "both"
""",
    ),
    "zero-coordinate-is-a-pole": (
        "a zero coordinate taken as a pole",
        """
def regular_charts(p):
    x, y, z = p
    a = abs(x) > TOLERANCE and abs(y) > TOLERANCE
    b = abs(y) > TOLERANCE and abs(z) > TOLERANCE
    if a and b:
        return "both"
    return "A only" if a else "B only"
""",
    ),
    "b-poles-on-y": (
        "chart B's poles placed on the y-axis",
        """
def regular_charts(p):
    x, y, z = p
    a = np.hypot(x, y) > TOLERANCE
    b = np.hypot(x, z) > TOLERANCE
    return "both" if a and b else ("A only" if a else "B only")
""",
    ),
    "exact-test": (
        "an exact test",
        """
def regular_charts(p):
    x, y, z = p
    if x == 0 and y == 0:
        return "B only"
    if y == 0 and z == 0:
        return "A only"
    return "both"
""",
    ),
    "looser": (
        "a looser tolerance",
        """
def regular_charts(p):
    x, y, z = p
    if np.isclose(np.hypot(x, y), 0, atol=1e-5):
        return "B only"
    if np.isclose(np.hypot(y, z), 0, atol=1e-5):
        return "A only"
    return "both"
""",
    ),
    "poles-ignored": (
        "a pole taken as regular",
        """
def regular_charts(p):
    return "both"
""",
    ),
    "lower-case": (
        "exactly as spelled",
        """
def regular_charts(p):
    x, y, z = p
    if np.hypot(x, y) <= TOLERANCE:
        return "b only"
    if np.hypot(y, z) <= TOLERANCE:
        return "a only"
    return "both"
""",
    ),
}

CORRECT = {
    "by-z-and-x": """
def regular_charts(p):
    x, y, z = (float(c) for c in p)
    # |z| close to 1 is not the test: the distance from the axis is
    if x * x + y * y <= TOLERANCE**2:
        return "B only"
    if y * y + z * z <= TOLERANCE**2:
        return "A only"
    return "both"
""",
    "strict-boundary": """
def regular_charts(p):
    regular = [np.linalg.norm(p[:2]) > 1e-6, np.linalg.norm(p[1:]) > 1e-6]
    return {(True, True): "both", (True, False): "A only", (False, True): "B only"}[tuple(regular)]
""",
}
