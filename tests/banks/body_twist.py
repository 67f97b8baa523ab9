WRONG = {
    "spatial-twist": (
        "the spatial twist V_s",
        """
def body_twist(T_sb, T_sb_dot):
    M = T_sb_dot @ np.linalg.inv(T_sb)
    return np.array([M[2, 1], M[0, 2], M[1, 0], M[0, 3], M[1, 3], M[2, 3]])
""",
    ),
    "v-w-order": (
        "(v, ω) order",
        """
def body_twist(T_sb, T_sb_dot):
    M = np.linalg.inv(T_sb) @ T_sb_dot
    return np.array([M[0, 3], M[1, 3], M[2, 3], M[2, 1], M[0, 2], M[1, 0]])
""",
    ),
    "p-dot-not-rotated": (
        "v_b taken as ṗ",
        """
def body_twist(T_sb, T_sb_dot):
    R, R_dot = T_sb[:3, :3], T_sb_dot[:3, :3]
    W = R.T @ R_dot
    return np.concatenate([[W[2, 1], W[0, 2], W[1, 0]], T_sb_dot[:3, 3]])
""",
    ),
    "omega-sign": (
        "the sign of ω_b is flipped",
        """
def body_twist(T_sb, T_sb_dot):
    M = np.linalg.inv(T_sb) @ T_sb_dot
    return np.array([M[1, 2], M[2, 0], M[0, 1], M[0, 3], M[1, 3], M[2, 3]])
""",
    ),
    "no-inverse": (
        "T Ṫ without the inverse",
        """
def body_twist(T_sb, T_sb_dot):
    M = T_sb @ T_sb_dot
    return np.array([M[2, 1], M[0, 2], M[1, 0], M[0, 3], M[1, 3], M[2, 3]])
""",
    ),
    "mixed-halves": (
        "ω_b with the spatial v_s",
        """
def body_twist(T_sb, T_sb_dot):
    B = np.linalg.inv(T_sb) @ T_sb_dot
    S = T_sb_dot @ np.linalg.inv(T_sb)
    return np.array([B[2, 1], B[0, 2], B[1, 0], S[0, 3], S[1, 3], S[2, 3]])
""",
    ),
}

WRONG["rotated-spatial-v"] = (
    "v_b = R^T v_s",
    """
def body_twist(T_sb, T_sb_dot):
    R, p = T_sb[:3, :3], T_sb[:3, 3]
    W = T_sb_dot[:3, :3] @ R.T
    w_s = np.array([W[2, 1], W[0, 2], W[1, 0]])
    v_s = T_sb_dot[:3, 3] - np.cross(w_s, p)
    return np.concatenate([R.T @ w_s, R.T @ v_s])
""",
)

CORRECT = {
    "transpose-is-enough-for-the-top-rows": """
def body_twist(T_sb, T_sb_dot):
    # the top three rows of T^T T_dot equal those of T^-1 T_dot (the last row of T_dot is 0)
    M = T_sb.T @ T_sb_dot
    return [M[2, 1], M[0, 2], M[1, 0], M[0, 3], M[1, 3], M[2, 3]]
""",
    "from-the-spatial-twist": """
def body_twist(T_sb, T_sb_dot):
    R, p = T_sb[:3, :3], T_sb[:3, 3]
    W = T_sb_dot[:3, :3] @ R.T
    w_s = np.array([W[2, 1], W[0, 2], W[1, 0]])
    v_s = T_sb_dot[:3, 3] - np.cross(w_s, p)
    # V_b = [Ad_T_bs] V_s
    w_b = R.T @ w_s
    v_b = R.T @ (v_s - np.cross(p, w_s))
    return np.concatenate([w_b, v_b])
""",
    "solve": """
def body_twist(T_sb, T_sb_dot):
    M = np.linalg.solve(T_sb, T_sb_dot)
    return np.array([M[2, 1], M[0, 2], M[1, 0], *M[:3, 3]])
""",
}
