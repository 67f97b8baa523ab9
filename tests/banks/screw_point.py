WRONG = {
    "cross-order": (
        "v × ω instead of ω × v",
        """
def screw_point(V):
    w, v = V[:3], V[3:]
    return np.cross(v, w) / (w @ w)
""",
    ),
    "divided-once": (
        "ω × v divided by ‖ω‖ only",
        """
def screw_point(V):
    w, v = V[:3], V[3:]
    return np.cross(w, v) / np.linalg.norm(w)
""",
    ),
    "not-divided": (
        "ω × v not divided",
        """
def screw_point(V):
    return np.cross(V[:3], V[3:])
""",
    ),
    "v-first": (
        "(v, ω) order",
        """
def screw_point(V):
    v, w = V[:3], V[3:]
    return np.cross(w, v) / (w @ w)
""",
    ),
    "velocity-not-point": (
        None,
        """
def screw_point(V):
    w, v = V[:3], V[3:]
    # v minus its part along the axis: a velocity, not a point
    return v - (w @ v) / (w @ w) * w
""",
    ),
}

CORRECT = {
    "least-squares": """
def screw_point(V):
    # v = -w x q + h w, and w . q = 0: solve [w]q = -v_perp in the least-squares sense
    w, v = V[:3], V[3:]
    W = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    v_perp = v - (w @ v) / (w @ w) * w
    A = np.vstack([W, w])
    b = np.concatenate([-v_perp, [0.0]])
    return np.linalg.lstsq(A, b, rcond=None)[0]
""",
    "unit-axis-list": """
def screw_point(V):
    w, v = V[:3], V[3:]
    rate = np.linalg.norm(w)
    return list(np.cross(w / rate, v / rate))
""",
    "reuses-pitch": """
def screw_point(V):
    w, v = V[:3], V[3:]
    h = screw_pitch(V)
    # v - h w = -w x q = q x w; and w x (q x w) = |w|^2 q for q . w = 0
    return np.cross(w, v - h * w) / (w @ w)
""",
}
