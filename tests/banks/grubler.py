WRONG = {
    "ground-forgotten": (
        "the ground link forgotten",
        """
def grubler(m, N, joint_freedoms):
    return m * (N - len(joint_freedoms)) + sum(joint_freedoms)
""",
    ),
    "always-spatial": (
        "m = 6 for a planar mechanism",
        """
def grubler(m, N, joint_freedoms):
    J = len(joint_freedoms)
    return 6 * (N - 1 - J) + sum(joint_freedoms)
""",
    ),
    "clipped-at-zero": (
        "clipped to 0",
        """
def grubler(m, N, joint_freedoms):
    dof = m * (N - 1 - len(joint_freedoms)) + sum(joint_freedoms)
    return max(dof, 0)
""",
    ),
    "absolute-value": (
        "the absolute value of a negative count",
        """
def grubler(m, N, joint_freedoms):
    return abs(m * (N - 1 - len(joint_freedoms)) + sum(joint_freedoms))
""",
    ),
    "freedoms-as-constraints": (
        "used as constraints",
        """
def grubler(m, N, joint_freedoms):
    return m * (N - 1) - sum(joint_freedoms)
""",
    ),
    "freedoms-subtracted": (
        "the freedoms subtracted",
        """
def grubler(m, N, joint_freedoms):
    return m * (N - 1 - len(joint_freedoms)) - sum(joint_freedoms)
""",
    ),
    "sum-left-out": (
        "sum f_i left out",
        """
def grubler(m, N, joint_freedoms):
    return m * (N - 1 - len(joint_freedoms))
""",
    ),
    "distinct-freedoms": (
        None,
        """
def grubler(m, N, joint_freedoms):
    J = len(set(int(f) for f in joint_freedoms))
    return m * (N - 1 - J) + sum(joint_freedoms)
""",
    ),
    "returns-nothing": (
        "forget the `return`",
        """
def grubler(m, N, joint_freedoms):
    dof = m * (N - 1 - len(joint_freedoms)) + sum(joint_freedoms)
""",
    ),
    "list-only": (
        "raised TypeError",
        """
def grubler(m, N, joint_freedoms):
    if not isinstance(joint_freedoms, list):
        raise TypeError("joint_freedoms must be a list")
    return m * (N - 1 - len(joint_freedoms)) + sum(joint_freedoms)
""",
    ),
}

CORRECT = {
    "via-constraints": """
def grubler(m, N, joint_freedoms):
    constraints = [m - f for f in joint_freedoms]
    return m * (N - 1) - sum(constraints)
""",
    "numpy-scalar": """
def grubler(m, N, joint_freedoms):
    f = np.asarray(joint_freedoms, dtype=np.int64)
    return np.int64(m) * (N - 1 - f.size) + f.sum()
""",
    "float": """
def grubler(m, N, joint_freedoms):
    total = 0.0
    for f in joint_freedoms:
        total += f - m
    return float(m * (N - 1) + total)
""",
}
