WRONG = {
    "minus-R-p": (
        "-R p instead of -R^T p",
        """
def transform_inverse(T):
    R, p = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R @ p
    return out
""",
    ),
    "minus-p": (
        "only negated",
        """
def transform_inverse(T):
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, 3]
    return out
""",
    ),
}

CORRECT = {
    "numpy-inv": """
def transform_inverse(T):
    return np.linalg.inv(T)
""",
}
