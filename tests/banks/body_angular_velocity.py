WRONG = {
    "spatial-instead": (
        "the spatial angular velocity ω_s",
        """
def body_angular_velocity(R, R_dot):
    W = R_dot @ R.T
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
    ),
    "wrong-order": (
        "the sign of ω_b is flipped",
        """
def body_angular_velocity(R, R_dot):
    W = R_dot.T @ R
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
    ),
    "rotates-the-wrong-way": (
        "R ω_s instead of R^T ω_s",
        """
def body_angular_velocity(R, R_dot):
    W = R_dot @ R.T
    return R @ np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
    ),
    "no-transpose": (
        "R Ṙ instead of R^T Ṙ",
        """
def body_angular_velocity(R, R_dot):
    W = R @ R_dot
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
    ),
    "vee-sign": (
        "the sign of ω_b is flipped",
        """
def body_angular_velocity(R, R_dot):
    W = R.T @ R_dot
    return np.array([W[1, 2], W[2, 0], W[0, 1]])
""",
    ),
}

WRONG["vee-of-R-dot"] = (
    "ω read from Ṙ itself",
    """
def body_angular_velocity(R, R_dot):
    W = R_dot
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
)

CORRECT = {
    "reuses-spatial": """
def body_angular_velocity(R, R_dot):
    return R.T @ spatial_angular_velocity(R, R_dot)
""",
    "reuses-unskew": """
def body_angular_velocity(R, R_dot):
    return unskew(R.T @ R_dot)
""",
    "inverse-list": """
def body_angular_velocity(R, R_dot):
    W = np.linalg.inv(R) @ R_dot
    return [W[2][1], W[0][2], W[1][0]]
""",
}
