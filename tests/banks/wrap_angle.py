WRONG = {
    "half-open-wrong-side": (
        "the range [-π, π) instead of (-π, π]",
        """
def wrap_angle(theta):
    return (theta + np.pi) % (2 * np.pi) - np.pi
""",
    ),
    "arctan2": (
        "-π left as -π",
        """
def wrap_angle(theta):
    return float(np.arctan2(np.sin(theta), np.cos(theta)))
""",
    ),
    "math-remainder": (
        "-π left as -π",
        """
import math


def wrap_angle(theta):
    return math.remainder(theta, 2 * math.pi)
""",
    ),
    "mod-only": (
        "the range [0, 2π)",
        """
def wrap_angle(theta):
    return np.mod(theta, 2 * np.pi)
""",
    ),
    "one-turn": (
        "only one turn added or removed",
        """
def wrap_angle(theta):
    if theta > np.pi:
        return theta - 2 * np.pi
    if theta <= -np.pi:
        return theta + 2 * np.pi
    return theta
""",
    ),
    "modulo-pi": (
        "wrapped modulo π",
        """
def wrap_angle(theta):
    return np.pi / 2 - np.mod(np.pi / 2 - theta, np.pi)
""",
    ),
    "degrees": (
        "degrees",
        """
def wrap_angle(theta):
    return 180 - (180 - theta) % 360
""",
    ),
    "loop-with-strict-bounds": (
        "the range [-π, π) instead of (-π, π]",
        """
def wrap_angle(theta):
    while theta >= np.pi:
        theta -= 2 * np.pi
    while theta < -np.pi:
        theta += 2 * np.pi
    return theta
""",
    ),
    "round-turns": (
        "-π left as -π",
        """
def wrap_angle(theta):
    return theta - 2 * np.pi * np.round(theta / (2 * np.pi))
""",
    ),
}

CORRECT = {
    "loops": """
def wrap_angle(theta):
    while theta > np.pi:
        theta -= 2 * np.pi
    while theta <= -np.pi:
        theta += 2 * np.pi
    return theta
""",
    "mirrored-mod": """
def wrap_angle(theta):
    return -((np.pi - theta) % (2 * np.pi)) + np.pi
""",
    "arctan2-fixed": """
import math


def wrap_angle(theta):
    a = math.atan2(math.sin(theta), math.cos(theta))
    return math.pi if a <= -math.pi + 1e-12 else a
""",
}
