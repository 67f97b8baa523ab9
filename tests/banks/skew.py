WRONG = {
    "signs-flipped": (
        "the signs are flipped",
        """
def skew(omega):
    w1, w2, w3 = omega
    return np.array([[0, w3, -w2], [-w3, 0, w1], [w2, -w1, 0]])
""",
    ),
    "indices": (
        "ω1 and ω3 swapped",
        """
def skew(omega):
    w3, w2, w1 = omega
    return np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])
""",
    ),
}

CORRECT = {
    "cross-products": """
def skew(omega):
    return np.column_stack([np.cross(omega, e) for e in np.eye(3)])
""",
}
