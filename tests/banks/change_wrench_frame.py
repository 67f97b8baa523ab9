_AD = """
def _ad(T):
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    P = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    return np.block([[R, np.zeros((3, 3))], [P @ R, R]])
"""

WRONG = {
    "ad-not-transposed": (
        "instead of its transpose",
        _AD
        + """
def change_wrench_frame(T_ab, F_a):
    return _ad(T_ab) @ F_a
""",
    ),
    "force-first": (
        "read as (f, m)",
        _AD
        + """
def change_wrench_frame(T_ab, F_a):
    f, m = F_a[:3], F_a[3:]
    F = _ad(T_ab).T @ np.concatenate([m, f])
    return np.concatenate([F[3:], F[:3]])
""",
    ),
    "inverse-transform": (
        "inverse transform T_ba",
        _AD
        + """
def change_wrench_frame(T_ab, F_a):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    T_ba = np.eye(4)
    T_ba[:3, :3] = R.T
    T_ba[:3, 3] = -R.T @ p
    return _ad(T_ba).T @ F_a
""",
    ),
    "block-r-p": (
        "R[p]",
        """
def change_wrench_frame(T_ab, F_a):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    P = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    Ad = np.block([[R, np.zeros((3, 3))], [R @ P, R]])
    return Ad.T @ F_a
""",
    ),
    "moment-sign": (
        "sign of the [p]R block",
        """
def change_wrench_frame(T_ab, F_a):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    m, f = F_a[:3], F_a[3:]
    return np.concatenate([R.T @ (m + np.cross(p, f)), R.T @ f])
""",
    ),
}

WRONG.update(
    {
        "moment-not-moved": (
            "the moment of the force about the new origin left out",
            """
def change_wrench_frame(T_ab, F_a):
    R = T_ab[:3, :3]
    return np.concatenate([R.T @ F_a[:3], R.T @ F_a[3:]])
""",
        ),
        "cross-order": (
            "sign of the [p]R block",
            """
def change_wrench_frame(T_ab, F_a):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    m, f = F_a[:3], F_a[3:]
    return np.concatenate([R.T @ (m - np.cross(f, p)), R.T @ f])
""",
        ),
        "rotation-not-transposed": (
            None,
            """
def change_wrench_frame(T_ab, F_a):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    m, f = F_a[:3], F_a[3:]
    return np.concatenate([R @ (m - np.cross(p, f)), R @ f])
""",
        ),
    }
)

CORRECT = {
    "cross-products": """
def change_wrench_frame(T_ab, F_a):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    m_a, f_a = F_a[:3], F_a[3:]
    return np.concatenate([R.T @ (m_a - np.cross(p, f_a)), R.T @ f_a])
""",
    "nested-list": _AD
    + """
def change_wrench_frame(T_ab, F_a):
    return [float(x) for x in _ad(T_ab).T @ F_a]
""",
    "reuses-adjoint": """
def change_wrench_frame(T_ab, F_a):
    return adjoint(T_ab).T @ F_a
""",
    "via-inverse-adjoint": _AD
    + """
def change_wrench_frame(T_ab, F_a):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    T_ba = np.eye(4)
    T_ba[:3, :3] = R.T
    T_ba[:3, 3] = -R.T @ p
    # [Ad_T_ab] = [Ad_T_ba]^-1, so F_b solves [Ad_T_ba]^T F_b = F_a
    return np.linalg.solve(_ad(T_ba).T, F_a)
""",
}
