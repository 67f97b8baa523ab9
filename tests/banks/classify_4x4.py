WRONG = {
    "last-row-only": (
        "only the last row checked",
        """
def classify_4x4(M):
    if np.allclose(M[3], [0, 0, 0, 1]):
        return "SE(3)"
    if np.allclose(M[3], 0) and np.allclose(M[:3, :3], -M[:3, :3].T):
        return "se(3)"
    return "none"
""",
    ),
    "no-determinant": (
        "a reflection taken for a rotation",
        """
def classify_4x4(M):
    A = M[:3, :3]
    if np.allclose(M[3], [0, 0, 0, 1], atol=TOLERANCE):
        if np.allclose(A.T @ A, np.eye(3), atol=TOLERANCE):
            return "SE(3)"
        return "not orthogonal"
    if np.allclose(M[3], 0, atol=TOLERANCE) and np.allclose(A, -A.T, atol=TOLERANCE):
        return "se(3)"
    return "none"
""",
    ),
    "determinant-only": (
        "det R = +1 taken as enough",
        """
def classify_4x4(M):
    A = M[:3, :3]
    if np.allclose(M[3], [0, 0, 0, 1], atol=TOLERANCE):
        d = np.linalg.det(A)
        if abs(d - 1) <= TOLERANCE:
            return "SE(3)"
        if abs(d + 1) <= TOLERANCE and np.allclose(A.T @ A, np.eye(3), atol=TOLERANCE):
            return "mirror"
        return "not orthogonal"
    if np.allclose(M[3], 0, atol=TOLERANCE) and np.allclose(A, -A.T, atol=TOLERANCE):
        return "se(3)"
    return "none"
""",
    ),
    "block-only": (
        "the last row not checked",
        """
def classify_4x4(M):
    A = M[:3, :3]
    if np.allclose(A.T @ A, np.eye(3), atol=TOLERANCE):
        return "SE(3)" if np.linalg.det(A) > 0 else "mirror"
    if np.allclose(M[3], 0, atol=TOLERANCE) and np.allclose(A, -A.T, atol=TOLERANCE):
        return "se(3)"
    if np.allclose(M[3], [0, 0, 0, 1], atol=TOLERANCE):
        return "not orthogonal"
    return "none"
""",
    ),
    "no-twists": (
        "a twist's matrix [V] not recognised",
        """
def classify_4x4(M):
    A = M[:3, :3]
    if not np.allclose(M[3], [0, 0, 0, 1], atol=TOLERANCE):
        return "none"
    if not np.allclose(A.T @ A, np.eye(3), atol=TOLERANCE):
        return "not orthogonal"
    return "SE(3)" if np.linalg.det(A) > 0 else "mirror"
""",
    ),
    "zero-row-is-a-twist": (
        "a zero last row taken as enough for se(3)",
        """
def classify_4x4(M):
    A = M[:3, :3]
    if np.allclose(M[3], [0, 0, 0, 1], atol=TOLERANCE):
        if not np.allclose(A.T @ A, np.eye(3), atol=TOLERANCE):
            return "not orthogonal"
        return "SE(3)" if np.linalg.det(A) > 0 else "mirror"
    if np.allclose(M[3], 0, atol=TOLERANCE):
        return "se(3)"
    return "none"
""",
    ),
    "exact-comparisons": (
        None,
        """
def classify_4x4(M):
    A = M[:3, :3]
    if list(M[3]) == [0, 0, 0, 1]:
        if not (A.T @ A == np.eye(3)).all():
            return "not orthogonal"
        return "SE(3)" if np.linalg.det(A) > 0 else "mirror"
    if not M[3].any() and (A == -A.T).all():
        return "se(3)"
    return "none"
""",
    ),
    "misspelled": (
        "exactly",
        """
def classify_4x4(M):
    A = M[:3, :3]
    if np.allclose(M[3], [0, 0, 0, 1], atol=TOLERANCE):
        if not np.allclose(A.T @ A, np.eye(3), atol=TOLERANCE):
            return "not orthogonal"
        return "SE3" if np.linalg.det(A) > 0 else "mirror"
    if np.allclose(M[3], 0, atol=TOLERANCE) and np.allclose(A, -A.T, atol=TOLERANCE):
        return "se3"
    return "none"
""",
    ),
}

CORRECT = {
    "isclose-loops": """
def classify_4x4(M):
    M = np.asarray(M, dtype=float)
    A = M[:3, :3]
    near = lambda X, Y: bool(np.all(np.abs(np.asarray(X) - Y) <= TOLERANCE))
    if near(M[3], [0, 0, 0, 1]):
        if near(A.T @ A, np.eye(3)):
            return "mirror" if np.linalg.det(A) < 0 else "SE(3)"
        return "not orthogonal"
    return "se(3)" if near(M[3], 0) and near(A + A.T, 0) else "none"
""",
    "norms": """
def classify_4x4(M):
    A, last = M[:3, :3], M[3]
    if np.linalg.norm(last - np.array([0, 0, 0, 1])) < TOLERANCE:
        if np.linalg.norm(A @ A.T - np.eye(3)) > TOLERANCE:
            return "not orthogonal"
        if np.linalg.det(A) < 0:
            return "mirror"
        return "SE(3)"
    if np.linalg.norm(last) < TOLERANCE and np.linalg.norm(A + A.T) < TOLERANCE:
        return "se(3)"
    return "none"
""",
    "columns-and-handedness": """
def classify_4x4(M):
    x, y, z = M[:3, 0], M[:3, 1], M[:3, 2]
    if np.allclose(M[3], [0, 0, 0, 1], rtol=0, atol=TOLERANCE):
        G = np.array([[u @ v for v in (x, y, z)] for u in (x, y, z)])
        if not np.allclose(G, np.eye(3), rtol=0, atol=TOLERANCE):
            return "not orthogonal"
        return "SE(3)" if np.cross(x, y) @ z > 0 else "mirror"
    W = M[:3, :3]
    if np.allclose(M[3], 0, atol=TOLERANCE) and np.allclose(W.T, -W, atol=TOLERANCE):
        return "se(3)"
    return "none"
""",
}
