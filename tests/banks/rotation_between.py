_LOG = """
def _log(R):
    c = np.clip((np.trace(R) - 1) / 2, -1, 1)
    theta = np.arccos(c)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    if theta == 0:
        return np.zeros(3)
    if c >= 0:
        return w * theta / np.sin(theta)
    B = ((R + R.T) / 2 - c * np.eye(3)) / (1 - c)
    k = int(np.argmax(np.diag(B)))
    u = B[:, k] / np.sqrt(B[k, k])
    return (u if u @ w >= 0 else -u) * theta
"""

WRONG = {
    "axis-in-s": (
        "the axis written in {s}",
        _LOG
        + """
def rotation_between(R_sa, R_sb):
    return _log(R_sb @ R_sa.T)
""",
    ),
    "b-to-a": (
        "the rotation from {b} to {a}",
        _LOG
        + """
def rotation_between(R_sa, R_sb):
    return _log(R_sb.T @ R_sa)
""",
    ),
    "subscripts-do-not-cancel": (
        "the subscripts do not cancel",
        _LOG
        + """
def rotation_between(R_sa, R_sb):
    return _log(R_sa @ R_sb.T)
""",
    ),
    "difference-of-logs": (
        "exponential coordinates subtracted",
        _LOG
        + """
def rotation_between(R_sa, R_sb):
    return _log(R_sb) - _log(R_sa)
""",
    ),
    "axis-only": (
        None,
        _LOG
        + """
def rotation_between(R_sa, R_sb):
    x = _log(R_sa.T @ R_sb)
    n = np.linalg.norm(x)
    return x / n if n > 0 else x
""",
    ),
}

CORRECT = {
    "reuses-log-so3": """
def rotation_between(R_sa, R_sb):
    return log_so3(R_sa.T @ R_sb)
""",
    "scipy": """
from scipy.spatial.transform import Rotation

def rotation_between(R_sa, R_sb):
    return Rotation.from_matrix(np.linalg.inv(R_sa) @ R_sb).as_rotvec()
""",
    "log-in-s-rotated-into-a": _LOG
    + """
def rotation_between(R_sa, R_sb):
    # the same rotation read in {s} is R_sb R_sa^T; its axis, rewritten in {a}
    return R_sa.T @ _log(R_sb @ R_sa.T)
""",
}
