WRONG = {
    "cross-sign": (
        "the sign of ŝ × q",
        """
def screw_axis(q, s_hat, h):
    if np.isinf(h):
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, np.cross(s_hat, q) + h * s_hat])
""",
    ),
    "no-infinite-pitch": (
        "NaN",
        """
def screw_axis(q, s_hat, h):
    return np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])
""",
    ),
    "pitch-left-out": (
        "pitch term h ŝ left out",
        """
def screw_axis(q, s_hat, h):
    if np.isinf(h):
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, np.cross(q, s_hat)])
""",
    ),
}

CORRECT = {
    "q-cross-s-list": """
def screw_axis(q, s_hat, h):
    if h == float("inf"):
        return [0.0, 0.0, 0.0] + list(s_hat)
    v = np.cross(q, s_hat) + h * np.asarray(s_hat)
    return list(s_hat) + list(v)
""",
}
