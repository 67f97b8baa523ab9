WRONG = {
    "abs-forgotten": (
        "the abs forgotten",
        """
def planar_2r_reachable(p, L1, L2):
    r = np.linalg.norm(p)
    return bool(L1 - L2 - 1e-6 <= r <= L1 + L2 + 1e-6)
""",
    ),
    "hole-forgotten": (
        "the hole forgotten",
        """
def planar_2r_reachable(p, L1, L2):
    return bool(np.linalg.norm(p) <= L1 + L2 + 1e-6)
""",
    ),
    "strict": (
        "strict inequalities",
        """
def planar_2r_reachable(p, L1, L2):
    r = np.linalg.norm(p)
    return bool(abs(L1 - L2) < r < L1 + L2)
""",
    ),
}

CORRECT = {
    "squared-numpy-bool": """
def planar_2r_reachable(p, L1, L2):
    r2 = p[0] ** 2 + p[1] ** 2
    lo, hi = max(abs(L1 - L2) - 1e-6, 0.0), L1 + L2 + 1e-6
    return (lo * lo <= r2) & (r2 <= hi * hi)
""",
}
