_SKEW = """
    w1, w2, w3 = omega_hat
    K = np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])
"""

WRONG = {
    "sign-of-sin": (
        "sign of the sin θ term",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    return np.eye(3) - np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
""",
    ),
    "elementwise-square": (
        "element-wise",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K**2
""",
    ),
    "degrees": (
        "degrees",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    theta = np.deg2rad(theta)
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
""",
    ),
    "cos-for-one-minus-cos": (
        "cos θ instead of (1 - cos θ)",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    return np.eye(3) + np.sin(theta) * K + np.cos(theta) * K @ K
""",
    ),
    "transpose": (
        "R^T",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    R = np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
    return R.T
""",
    ),
    "small-angle-shortcut": (
        "shortcut R = I",
        """
def rodrigues(omega_hat, theta):
    if abs(theta) < 1e-3:
        return np.eye(3)"""
        + _SKEW
        + """
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
""",
    ),
    "shortcut-below-1e-6": (
        "shortcut R = I",
        """
def rodrigues(omega_hat, theta):
    if abs(theta) < 1e-6:
        return np.eye(3)"""
        + _SKEW
        + """
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
""",
    ),
    "first-order-for-small": (
        "first-order formula",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    if abs(theta) < 0.1:
        return np.eye(3) + theta * K
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
""",
    ),
    "K-not-squared": (
        "[ω̂] instead of [ω̂]^2",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K
""",
    ),
    "identity-left-out": (
        "the identity I left out",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    return np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
""",
    ),
    "one-minus-cos-sign": (
        "sign of the (1 - cos θ) term",
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    return np.eye(3) + np.sin(theta) * K - (1 - np.cos(theta)) * K @ K
""",
    ),
    "angle-taken-modulo-pi": (
        None,
        """
def rodrigues(omega_hat, theta):"""
        + _SKEW
        + """
    theta = theta % np.pi
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
""",
    ),
}

CORRECT = {
    "scipy-expm": """
from scipy.linalg import expm

def rodrigues(omega_hat, theta):
    w1, w2, w3 = omega_hat
    return expm(np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]]) * theta)
""",
    "element-wise": """
import math

def rodrigues(omega_hat, theta):
    x, y, z = (float(a) for a in omega_hat)
    c, s = math.cos(theta), math.sin(theta)
    v = 1 - c
    return np.array([
        [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
        [x * y * v + z * s, c + y * y * v, y * z * v - x * s],
        [x * z * v - y * s, y * z * v + x * s, c + z * z * v],
    ])
""",
    "nested-list": """
def rodrigues(omega_hat, theta):
    w1, w2, w3 = omega_hat
    K = np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])
    return (np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K).tolist()
""",
    "scipy-rotvec": """
from scipy.spatial.transform import Rotation

def rodrigues(omega_hat, theta):
    return Rotation.from_rotvec(np.asarray(omega_hat) * theta).as_matrix()
""",
    "outer-product-form": """
def rodrigues(omega_hat, theta):
    # R = cos θ I + sin θ [ω̂] + (1 - cos θ) ω̂ ω̂^T
    w = np.asarray(omega_hat, dtype=float)
    K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    return np.cos(theta) * np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * np.outer(w, w)
""",
}
