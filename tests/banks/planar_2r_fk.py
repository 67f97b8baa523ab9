WRONG = {
    "absolute-theta2": (
        "θ2 used as the absolute angle of link 2",
        """
def planar_2r_fk(theta, L1, L2):
    t1, t2 = theta
    return np.array([L1 * np.cos(t1) + L2 * np.cos(t2), L1 * np.sin(t1) + L2 * np.sin(t2)])
""",
    ),
    "cos-sin-swapped": (
        "cos and sin swapped",
        """
def planar_2r_fk(theta, L1, L2):
    t1, t2 = theta
    return np.array([L1 * np.sin(t1) + L2 * np.sin(t1 + t2), L1 * np.cos(t1) + L2 * np.cos(t1 + t2)])
""",
    ),
    "lengths-swapped": (
        "L1 and L2 swapped",
        """
def planar_2r_fk(theta, L1, L2):
    t1, t2 = theta
    return np.array([L2 * np.cos(t1) + L1 * np.cos(t1 + t2), L2 * np.sin(t1) + L1 * np.sin(t1 + t2)])
""",
    ),
    "degrees": (
        "θ converted from degrees",
        """
def planar_2r_fk(theta, L1, L2):
    t1, t2 = np.radians(theta)
    return np.array([L1 * np.cos(t1) + L2 * np.cos(t1 + t2), L1 * np.sin(t1) + L2 * np.sin(t1 + t2)])
""",
    ),
    "minus-theta2": (
        "θ1 - θ2 for the angle of link 2",
        """
def planar_2r_fk(theta, L1, L2):
    t1, t2 = theta
    return np.array([L1 * np.cos(t1) + L2 * np.cos(t1 - t2), L1 * np.sin(t1) + L2 * np.sin(t1 - t2)])
""",
    ),
    "only-first-link": (
        None,
        """
def planar_2r_fk(theta, L1, L2):
    return np.array([L1 * np.cos(theta[0]), L1 * np.sin(theta[0])]) * (1 + L2 / L1 * np.cos(theta[1]))
""",
    ),
}

CORRECT = {
    "complex": """
def planar_2r_fk(theta, L1, L2):
    t1, t2 = theta
    tip = L1 * np.exp(1j * t1) + L2 * np.exp(1j * (t1 + t2))
    return [tip.real, tip.imag]
""",
    "rotation-matrices": """
def planar_2r_fk(theta, L1, L2):
    def rot(a):
        return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])

    return rot(theta[0]) @ (np.array([L1, 0.0]) + rot(theta[1]) @ np.array([L2, 0.0]))
""",
    "math-tuple": """
import math


def planar_2r_fk(theta, L1, L2):
    a, b = float(theta[0]), float(theta[0] + theta[1])
    return (L1 * math.cos(a) + L2 * math.cos(b), L1 * math.sin(a) + L2 * math.sin(b))
""",
}
