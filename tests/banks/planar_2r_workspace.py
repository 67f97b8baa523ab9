WRONG = {
    "abs-forgotten": (
        "the abs forgotten",
        """
def planar_2r_workspace(L1, L2):
    return L1 - L2, L1 + L2
""",
    ),
    "no-hole": (
        "no hole",
        """
def planar_2r_workspace(L1, L2):
    return 0.0, L1 + L2
""",
    ),
    "order": (
        "the radii in the wrong order",
        """
def planar_2r_workspace(L1, L2):
    return L1 + L2, abs(L1 - L2)
""",
    ),
    "min-link": (
        "r_min = min(L1, L2)",
        """
def planar_2r_workspace(L1, L2):
    return min(L1, L2), L1 + L2
""",
    ),
    "squared": (
        "squared radii",
        """
def planar_2r_workspace(L1, L2):
    return (L1 - L2) ** 2, (L1 + L2) ** 2
""",
    ),
    "max-minus-min-of-wrong": (
        None,
        """
def planar_2r_workspace(L1, L2):
    return max(L1, L2) - min(L1, L2) / 2, L1 + L2
""",
    ),
}

CORRECT = {
    "max-min": """
def planar_2r_workspace(L1, L2):
    return [max(L1, L2) - min(L1, L2), L1 + L2]
""",
    "law-of-cosines": """
def planar_2r_workspace(L1, L2):
    folded = np.sqrt(L1**2 + L2**2 + 2 * L1 * L2 * np.cos(np.pi))
    stretched = np.sqrt(L1**2 + L2**2 + 2 * L1 * L2)
    return np.array([folded, stretched])
""",
    "sorted-fk": """
def planar_2r_workspace(L1, L2):
    r = [np.hypot(*planar_2r_fk(np.array([0.0, t]), L1, L2)) for t in (np.pi, 0.0)]
    return tuple(r)
""",
}
