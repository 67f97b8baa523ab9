_RIGHT = """
def planar_2r_ik(p, L1, L2):
    x, y = p
    c2 = np.clip((x * x + y * y - L1**2 - L2**2) / (2 * L1 * L2), -1.0, 1.0)
    rows = []
    for t2 in (np.arccos(c2), -np.arccos(c2)):
        t1 = np.arctan2(y, x) - np.arctan2(L2 * np.sin(t2), L1 + L2 * np.cos(t2))
        rows.append([t1, t2])
    return np.array(rows)
"""


def _changed(old, new):
    assert old in _RIGHT, old
    return _RIGHT.replace(old, new)


WRONG = {
    "rows-swapped": (
        "the rows in the wrong order",
        _changed("(np.arccos(c2), -np.arccos(c2))", "(-np.arccos(c2), np.arccos(c2))"),
    ),
    "theta1-sign": (
        "the sign in θ1",
        _changed("np.arctan2(y, x) - np.arctan2", "np.arctan2(y, x) + np.arctan2"),
    ),
    "atan": (
        "np.arctan(y / x)",
        _changed("np.arctan2(y, x) - ", "np.arctan(y / x) - "),
    ),
    "law-sign": (
        "the law of cosines with a wrong sign",
        _changed("x * x + y * y - L1**2 - L2**2", "x * x + y * y + L1**2 - L2**2"),
    ),
    "no-clip": (
        "NaN or inf",
        _changed(
            "np.clip((x * x + y * y - L1**2 - L2**2) / (2 * L1 * L2), -1.0, 1.0)",
            "(x * x + y * y - L1**2 - L2**2) / (2 * L1 * L2)",
        ),
    ),
    "clip-only-above": (
        "NaN or inf",
        _changed("-1.0, 1.0)", "None, 1.0)"),
    ),
    "same-theta1": (
        "the same θ1 for both solutions",
        """
def planar_2r_ik(p, L1, L2):
    x, y = p
    t2 = np.arccos(np.clip((x * x + y * y - L1**2 - L2**2) / (2 * L1 * L2), -1.0, 1.0))
    t1 = np.arctan2(y, x) - np.arctan2(L2 * np.sin(t2), L1 + L2 * np.cos(t2))
    return np.array([[t1, t2], [t1, -t2]])
""",
    ),
    "one-solution": (
        "Expected shape (2, 2)",
        """
def planar_2r_ik(p, L1, L2):
    x, y = p
    t2 = np.arccos(np.clip((x * x + y * y - L1**2 - L2**2) / (2 * L1 * L2), -1.0, 1.0))
    return np.array([np.arctan2(y, x) - np.arctan2(L2 * np.sin(t2), L1 + L2 * np.cos(t2)), t2])
""",
    ),
    "columns": (
        "the transpose of the expected matrix",
        _changed("return np.array(rows)", "return np.array(rows).T"),
    ),
    "clip-too-loose-check": (
        "raised ValueError",
        """
def planar_2r_ik(p, L1, L2):
    x, y = p
    c2 = (x * x + y * y - L1**2 - L2**2) / (2 * L1 * L2)
    if abs(c2) > 1 + 1e-9:
        raise ValueError("out of reach")
    c2 = min(max(c2, -1.0), 1.0)
    rows = []
    for t2 in (np.arccos(c2), -np.arccos(c2)):
        t1 = np.arctan2(y, x) - np.arctan2(L2 * np.sin(t2), L1 + L2 * np.cos(t2))
        rows.append([t1, t2])
    return np.array(rows)
""",
    ),
}

CORRECT = {
    "unwrapped-angles": _changed("rows.append([t1, t2])", "rows.append([t1 + 2 * np.pi, t2])"),
    "geometric": """
def planar_2r_ik(p, L1, L2):
    x, y = float(p[0]), float(p[1])
    r2 = x * x + y * y
    c2 = max(-1.0, min(1.0, (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2)))
    t2 = np.arccos(c2)
    # the angle between p and link 1, from the law of cosines in the other corner
    cb = max(-1.0, min(1.0, (r2 + L1 * L1 - L2 * L2) / (2 * L1 * np.sqrt(r2))))
    beta = np.arccos(cb)
    gamma = np.arctan2(y, x)
    return [[gamma - beta, t2], [gamma + beta, -t2]]
""",
    "checks-with-fk": """
def planar_2r_ik(p, L1, L2):
    x, y = p
    c2 = np.clip((x**2 + y**2 - L1**2 - L2**2) / (2 * L1 * L2), -1, 1)
    s2 = np.sqrt(1 - c2**2)
    out = []
    for s in (s2, -s2):
        t2 = np.arctan2(s, c2)
        t1 = np.arctan2(y, x) - np.arctan2(L2 * s, L1 + L2 * c2)
        out.append((t1, t2))
    return out
""",
}

WRONG["row-order"] = (
    "each row as (θ2, θ1)",
    _changed("rows.append([t1, t2])", "rows.append([t2, t1])"),
)
