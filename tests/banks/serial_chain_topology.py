WRONG = {
    "swapped": (
        "revolute and prismatic swapped",
        """
def serial_chain_topology(joints):
    r, p = joints.count("P"), joints.count("R")
    parts = ([f"R^{p}"] if p else []) + (["S^1" if r == 1 else f"T^{r}"] if r else [])
    return " x ".join(parts)
""",
    ),
    "all-lines": (
        "the revolute joints counted as lines",
        """
def serial_chain_topology(joints):
    return f"R^{len(joints)}"
""",
    ),
    "t-one": (
        "exactly as spelled",
        """
def serial_chain_topology(joints):
    p, r = joints.count("P"), joints.count("R")
    parts = ([f"R^{p}"] if p else []) + ([f"T^{r}"] if r else [])
    return " x ".join(parts)
""",
    ),
    "joint-order": (
        None,
        """
def serial_chain_topology(joints):
    factors = []
    for j in joints:
        factor = "S^1" if j == "R" else "R^1"
        if factors and factors[-1][0] == factor[0]:
            n = int(factors[-1][2]) + 1
            factors[-1] = ("T^" if j == "R" else "R^") + str(n)
        else:
            factors.append(factor)
    return " x ".join(factors)
""",
    ),
    "unicode-times": (
        "exactly as spelled",
        """
def serial_chain_topology(joints):
    p, r = joints.count("P"), joints.count("R")
    parts = ([f"R^{p}"] if p else []) + (["S^1" if r == 1 else f"T^{r}"] if r else [])
    return " × ".join(parts)
""",
    ),
}

CORRECT = {
    "table": """
def serial_chain_topology(joints):
    p, r = joints.count("P"), joints.count("R")
    table = {
        (1, 0): "R^1", (2, 0): "R^2", (3, 0): "R^3",
        (0, 1): "S^1", (0, 2): "T^2", (0, 3): "T^3",
        (1, 1): "R^1 x S^1", (2, 1): "R^2 x S^1", (1, 2): "R^1 x T^2",
    }
    return table[(p, r)]
""",
    "sorted": """
def serial_chain_topology(joints):
    s = "".join(sorted(joints))
    p = s.count("P")
    r = len(s) - p
    if r == 0:
        return "R^%d" % p
    circle = "S^1" if r == 1 else "T^%d" % r
    return circle if p == 0 else "R^%d x %s" % (p, circle)
""",
}
