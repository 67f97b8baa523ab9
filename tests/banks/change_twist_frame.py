_AD = """
def _ad(T):
    R, p = T[:3, :3], T[:3, 3]
    P = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    return np.block([[R, np.zeros((3, 3))], [P @ R, R]])
"""

WRONG = {
    "ad-transposed": (
        "[Ad_T_ab]^T instead of [Ad_T_ab]",
        _AD
        + """
def change_twist_frame(T_ab, V_b):
    return _ad(T_ab).T @ V_b
""",
    ),
    "inverse-transform": (
        "[Ad] of the inverse transform T_ba",
        _AD
        + """
def change_twist_frame(T_ab, V_b):
    return _ad(np.linalg.inv(T_ab)) @ V_b
""",
    ),
    "v-first": (
        "read as (v, ω)",
        """
def change_twist_frame(T_ab, V_b):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    v_b, w_b = V_b[:3], V_b[3:]
    w_a = R @ w_b
    return np.concatenate([np.cross(p, w_a) + R @ v_b, w_a])
""",
    ),
    "no-p-cross-omega": (
        "the p × ω_a term left out",
        """
def change_twist_frame(T_ab, V_b):
    R = T_ab[:3, :3]
    return np.concatenate([R @ V_b[:3], R @ V_b[3:]])
""",
    ),
    "cross-order": (
        "sign of the [p]R block flipped",
        """
def change_twist_frame(T_ab, V_b):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    w = R @ V_b[:3]
    return np.concatenate([w, np.cross(w, p) + R @ V_b[3:]])
""",
    ),
    "block-r-p": (
        "R[p] instead of [p]R",
        """
def change_twist_frame(T_ab, V_b):
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    P = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    return np.block([[R, np.zeros((3, 3))], [R @ P, R]]) @ V_b
""",
    ),
}

CORRECT = {
    "reuses-adjoint": """
def change_twist_frame(T_ab, V_b):
    return adjoint(T_ab) @ V_b
""",
    "as-a-matrix-conjugation": """
def change_twist_frame(T_ab, V_b):
    # [V_a] = T_ab [V_b] T_ab^-1
    w, v = V_b[:3], V_b[3:]
    M = np.zeros((4, 4))
    M[:3, :3] = [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]
    M[:3, 3] = v
    A = T_ab @ M @ np.linalg.inv(T_ab)
    return [A[2, 1], A[0, 2], A[1, 0], A[0, 3], A[1, 3], A[2, 3]]
""",
    "list-of-floats": _AD
    + """
def change_twist_frame(T_ab, V_b):
    return [float(x) for x in _ad(T_ab) @ V_b]
""",
}
