WRONG = {
    "arctan-not-arctan2": (
        "np.arctan2(y, x)",
        """
def sphere_chart(p):
    x, y, z = p
    return np.arcsin(z), np.arctan(y / x)
""",
    ),
    "colatitude": (
        "colatitude",
        """
def sphere_chart(p):
    x, y, z = p
    return np.arccos(z), np.arctan2(y, x)
""",
    ),
    "degrees": (
        "degrees",
        """
def sphere_chart(p):
    x, y, z = p
    return np.degrees(np.arcsin(z)), np.degrees(np.arctan2(y, x))
""",
    ),
    "swapped": (
        "latitude and longitude swapped",
        """
def sphere_chart(p):
    x, y, z = p
    return np.arctan2(y, x), np.arctan2(z, np.hypot(x, y))
""",
    ),
    "arctan2-arguments": (
        "the arguments of arctan2 are (y, x)",
        """
def sphere_chart(p):
    x, y, z = p
    return np.arctan2(z, np.hypot(x, y)), np.arctan2(x, y)
""",
    ),
    "longitude-in-0-2pi": (
        "the longitude in [0, 2π)",
        """
def sphere_chart(p):
    x, y, z = p
    return np.arctan2(z, np.hypot(x, y)), np.mod(np.arctan2(y, x), 2 * np.pi)
""",
    ),
    "returns-nothing": (
        "forget the `return`",
        """
def sphere_chart(p):
    x, y, z = p
    lat, lon = np.arctan2(z, np.hypot(x, y)), np.arctan2(y, x)
""",
    ),
}

CORRECT = {
    "arcsin-list": """
def sphere_chart(p):
    x, y, z = (float(c) for c in p)
    return [float(np.arcsin(z)), float(np.arctan2(y, x))]
""",
    "math-tuple": """
import math


def sphere_chart(p):
    x, y, z = (float(c) for c in p)
    return math.atan2(z, math.sqrt(x * x + y * y)), math.atan2(y, x)
""",
    "array": """
def sphere_chart(p):
    p = np.asarray(p, dtype=float)
    return np.array([np.arcsin(np.clip(p[2], -1, 1)), np.arctan2(p[1], p[0])])
""",
}
