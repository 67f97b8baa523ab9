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

WRONG.update(
    {
        "v-w-order": (
            "(v, ω) order",
            """
def screw_axis(q, s_hat, h):
    if np.isinf(h):
        return np.concatenate([s_hat, np.zeros(3)])
    return np.concatenate([-np.cross(s_hat, q) + h * s_hat, s_hat])
""",
        ),
        "pitch-subtracted": (
            "the pitch term subtracted",
            """
def screw_axis(q, s_hat, h):
    if np.isinf(h):
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, -np.cross(s_hat, q) - h * s_hat])
""",
        ),
        "large-pitch-as-translation": (
            None,
            """
def screw_axis(q, s_hat, h):
    if abs(h) > 100:
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])
""",
        ),
        "cross-with-q-only": (
            None,
            """
def screw_axis(q, s_hat, h):
    if np.isinf(h):
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, -np.cross(s_hat, q) + h * np.asarray(q)])
""",
        ),
    }
)

CORRECT = {
    "q-cross-s-list": """
def screw_axis(q, s_hat, h):
    if h == float("inf"):
        return [0.0, 0.0, 0.0] + list(s_hat)
    v = np.cross(q, s_hat) + h * np.asarray(s_hat)
    return list(s_hat) + list(v)
""",
    "explicit-inf-test": """
import math

def screw_axis(q, s_hat, h):
    s = np.array(s_hat, dtype=float)
    if h == math.inf:
        return np.concatenate([np.zeros(3), s])
    return np.concatenate([s, np.cross(q, s) + h * s])
""",
    "moment-form": """
def screw_axis(q, s_hat, h):
    # v is the velocity of the point at the origin: ω × (0 - q) + h ω
    if np.isinf(h):
        return np.concatenate([np.zeros(3), s_hat])
    w = np.asarray(s_hat, dtype=float)
    return np.concatenate([w, np.cross(w, -np.asarray(q, dtype=float)) + h * w])
""",
}
