WRONG = {
    "body-velocity": (
        "the body angular velocity",
        """
def spatial_angular_velocity(R, R_dot):
    W = R.T @ R_dot
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
""",
    ),
    "vee-sign": (
        "the sign of ω_s is flipped",
        """
def spatial_angular_velocity(R, R_dot):
    W = R_dot @ R.T
    return np.array([W[1, 2], W[2, 0], W[0, 1]])
""",
    ),
}

CORRECT = {
    "inverse-and-average": """
def spatial_angular_velocity(R, R_dot):
    W = R_dot @ np.linalg.inv(R)
    W = (W - W.T) / 2
    return [W[2][1], W[0][2], W[1][0]]
""",
}
