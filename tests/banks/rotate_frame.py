WRONG = {
    "swapped": (
        "pre- and post-multiplying swapped",
        """
def rotate_frame(R_sb, R_rot, in_body_frame):
    return R_rot @ R_sb if in_body_frame else R_sb @ R_rot
""",
    ),
    "always-pre": (
        "always pre-multiplied",
        """
def rotate_frame(R_sb, R_rot, in_body_frame):
    return R_rot @ R_sb
""",
    ),
    "always-post": (
        "always post-multiplied",
        """
def rotate_frame(R_sb, R_rot, in_body_frame):
    return R_sb @ R_rot
""",
    ),
    "rotation-transposed": (
        "R_rot transposed",
        """
def rotate_frame(R_sb, R_rot, in_body_frame):
    return R_sb @ R_rot.T if in_body_frame else R_rot.T @ R_sb
""",
    ),
    "flag-as-string": (
        "always pre-multiplied",
        """
def rotate_frame(R_sb, R_rot, in_body_frame):
    return R_sb @ R_rot if in_body_frame == "body" else R_rot @ R_sb
""",
    ),
}

CORRECT = {
    "body-axis-rewritten-in-s": """
def rotate_frame(R_sb, R_rot, in_body_frame):
    # a rotation about a body axis is the same rotation conjugated into {s}
    if in_body_frame:
        R_rot = R_sb @ R_rot @ R_sb.T
    return R_rot @ R_sb
""",
    "matmul-list": """
def rotate_frame(R_sb, R_rot, in_body_frame):
    pair = (R_sb, R_rot) if in_body_frame else (R_rot, R_sb)
    return np.matmul(*pair).tolist()
""",
    "chain-helper": """
def _chain(R_ab, R_bc):
    return R_ab @ R_bc

def rotate_frame(R_sb, R_rot, in_body_frame):
    if in_body_frame is True:
        return _chain(R_sb, R_rot)
    return _chain(R_rot, R_sb)
""",
}
