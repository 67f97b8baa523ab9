WRONG = {
    "R-p": (
        "R[p] instead of [p]R",
        """
def adjoint(T):
    R, p = T[:3, :3], T[:3, 3]
    P = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    return np.block([[R, np.zeros((3, 3))], [R @ P, R]])
""",
    ),
    "upper-right": (
        "upper-right block",
        """
def adjoint(T):
    R, p = T[:3, :3], T[:3, 3]
    P = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    return np.block([[R, P @ R], [np.zeros((3, 3)), R]])
""",
    ),
}

CORRECT = {
    "columns": """
def adjoint(T):
    R, p = T[:3, :3], T[:3, 3]
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, 3:] = R
    for k in range(3):
        Ad[3:, k] = np.cross(p, R[:, k])
    return Ad
""",
}
