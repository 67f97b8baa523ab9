WRONG = {
    "always-two": (
        '"two" for every turn',
        """
def count_logs(omega_theta):
    theta = np.linalg.norm(omega_theta) % (2 * np.pi)
    if theta < TOLERANCE or 2 * np.pi - theta < TOLERANCE:
        return "one"
    return "two"  # w theta and -w theta
""",
    ),
    "full-turn-two": (
        '"two" for a full turn',
        """
def count_logs(omega_theta):
    theta = np.linalg.norm(omega_theta)
    if theta > 1 and abs(np.sin(theta)) < TOLERANCE:
        return "two"
    return "one"
""",
    ),
    "always-one": (
        '"one" for a half turn',
        """
def count_logs(omega_theta):
    return "one"
""",
    ),
    "not-reduced": (
        "not reduced modulo 2π",
        """
def count_logs(omega_theta):
    if abs(np.linalg.norm(omega_theta) - np.pi) < TOLERANCE:
        return "two"
    return "one"
""",
    ),
    "exact-test": (
        "compared with a multiple of π by ==",
        """
def count_logs(omega_theta):
    theta = np.linalg.norm(omega_theta)
    if theta % (2 * np.pi) == np.pi:
        return "two"
    return "one"
""",
    ),
}

CORRECT = {
    "modulo": """
def count_logs(omega_theta):
    r = np.linalg.norm(omega_theta) % (2 * np.pi)
    return "two" if abs(r - np.pi) < TOLERANCE else "one"
""",
    "through-the-trace": """
def count_logs(omega_theta):
    R = exp_so3(omega_theta)
    return "two" if abs(np.trace(R) + 1) < 1e-9 else "one"
""",
    "cosine": """
import math

def count_logs(omega_theta):
    theta = math.sqrt(sum(float(x) ** 2 for x in omega_theta))
    return "two" if math.cos(theta) < -1 + 1e-10 else "one"
""",
}
