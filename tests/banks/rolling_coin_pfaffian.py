WRONG = {
    "sign": (
        "the sign of the r cos φ",
        """
def rolling_coin_pfaffian(q, r):
    x, y, phi, theta = q
    return np.array([[1, 0, 0, r * np.cos(phi)], [0, 1, 0, r * np.sin(phi)]])
""",
    ),
    "theta-for-phi": (
        "rolling angle θ = q[3]",
        """
def rolling_coin_pfaffian(q, r):
    x, y, theta, phi = q
    return np.array([[1, 0, 0, -r * np.cos(phi)], [0, 1, 0, -r * np.sin(phi)]])
""",
    ),
    "transposed": (
        "shape (2, 4)",
        """
def rolling_coin_pfaffian(q, r):
    phi = q[2]
    return np.array([[1, 0, 0, -r * np.cos(phi)], [0, 1, 0, -r * np.sin(phi)]]).T
""",
    ),
}

CORRECT = {
    "list": """
import math

def rolling_coin_pfaffian(q, r):
    phi = float(q[2])
    return [[1, 0, 0, -r * math.cos(phi)], [0, 1, 0, -r * math.sin(phi)]]
""",
}
