_AD = """
def _ad(T):
    R, p = T[:3, :3], T[:3, 3]
    P = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    return np.block([[R, np.zeros((3, 3))], [P @ R, R]])
"""

WRONG = {
    "ad-not-transposed": (
        "[Ad] instead of its transpose",
        _AD
        + """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    return _ad(T_hf) @ F_h + _ad(T_af) @ F_a
""",
    ),
    "inverse-transforms": (
        "the inverse transforms T_fh, T_fa used",
        _AD
        + """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    return _ad(np.linalg.inv(T_hf)).T @ F_h + _ad(np.linalg.inv(T_af)).T @ F_a
""",
    ),
    "added-as-they-are": (
        "the wrenches added as they are",
        """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    return F_h + F_a
""",
    ),
    "apple-only": (
        "only the apple's wrench",
        _AD
        + """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    return _ad(T_af).T @ F_a
""",
    ),
    "hand-only": (
        "only the hand's wrench",
        _AD
        + """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    return _ad(T_hf).T @ F_h
""",
    ),
    "force-first": (
        "a wrench read as (f, m)",
        _AD
        + """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    def fm(F):
        return np.concatenate([F[3:], F[:3]])

    return fm(_ad(T_hf).T @ fm(F_h) + _ad(T_af).T @ fm(F_a))
""",
    ),
    "frames-swapped": (
        None,
        _AD
        + """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    return _ad(T_af).T @ F_h + _ad(T_hf).T @ F_a
""",
    ),
}

CORRECT = {
    "reuses-change-wrench-frame": """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    return change_wrench_frame(T_hf, F_h) + change_wrench_frame(T_af, F_a)
""",
    "stacked": _AD
    + """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    A = np.hstack([_ad(T_hf).T, _ad(T_af).T])
    return A @ np.concatenate([F_h, F_a])
""",
    "cross-products-list": """
def sensor_wrench(T_hf, F_h, T_af, F_a):
    total = np.zeros(6)
    for T, F in ((T_hf, F_h), (T_af, F_a)):
        R, p = T[:3, :3], T[:3, 3]
        total[:3] += R.T @ (F[:3] - np.cross(p, F[3:]))
        total[3:] += R.T @ F[3:]
    return total.tolist()
""",
}
