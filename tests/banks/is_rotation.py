WRONG = {
    "no-determinant": (
        "det R not checked",
        """
def is_rotation(R):
    return bool(np.allclose(R.T @ R, np.eye(3), atol=1e-6))
""",
    ),
    "determinant-only": (
        "R^T R = I not checked",
        """
def is_rotation(R):
    return bool(np.isclose(np.linalg.det(R), 1.0))
""",
    ),
    "exact": (
        "an exact comparison",
        """
def is_rotation(R):
    return bool((R.T @ R == np.eye(3)).all() and np.linalg.det(R) > 0)
""",
    ),
}

CORRECT = {
    "allclose-numpy-bool": """
def is_rotation(R):
    return np.allclose(R @ R.T, np.eye(3), rtol=0, atol=1e-7) and np.linalg.det(R) > 0.5
""",
}
