WRONG = {
    "theta-missing": (
        "ω̂ returned without θ",
        """
def log_so3(R):
    theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    if theta < 1e-9:
        return np.zeros(3)
    if abs(theta - np.pi) < 1e-9:
        B = (R + np.eye(3)) / 2
        k = int(np.argmax(np.diag(B)))
        return B[:, k] / np.sqrt(B[k, k])
    W = (R - R.T) / (2 * np.sin(theta))
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
    ),
    "no-special-cases": (
        "NaN",
        """
def log_so3(R):
    theta = np.arccos((np.trace(R) - 1) / 2)
    W = (R - R.T) / (2 * np.sin(theta))
    return np.array([W[2, 1], W[0, 2], W[1, 0]]) * theta
""",
    ),
    "sign": (
        "the sign of ω̂ is flipped",
        """
def log_so3(R):
    theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    if theta < 1e-9:
        return np.zeros(3)
    if abs(theta - np.pi) < 1e-9:
        B = (R + np.eye(3)) / 2
        k = int(np.argmax(np.diag(B)))
        return B[:, k] / np.sqrt(B[k, k]) * np.pi
    W = (R.T - R) / (2 * np.sin(theta))
    return np.array([W[2, 1], W[0, 2], W[1, 0]]) * theta
""",
    ),
}

CORRECT = {
    "scipy-rotvec": """
from scipy.spatial.transform import Rotation

def log_so3(R):
    return Rotation.from_matrix(R).as_rotvec()
""",
    "scipy-logm": """
from scipy.linalg import logm

def log_so3(R):
    c = np.clip((np.trace(R) - 1) / 2, -1, 1)
    if c < -1 + 1e-9:
        B = (R + np.eye(3)) / 2
        k = int(np.argmax(np.diag(B)))
        return B[:, k] / np.sqrt(B[k, k]) * np.pi
    W = np.real(logm(R))
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
}
