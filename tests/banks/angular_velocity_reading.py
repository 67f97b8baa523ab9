WRONG = {
    "swapped": (
        "the space and body frames swapped",
        """
def angular_velocity_reading(statement):
    return {"a": "omega_b", "b": "omega_s", "c": "omega_s", "d": "omega_b", "e": "omega_s",
            "f": "neither", "g": "neither", "h": "omega_b", "i": "neither"}[statement]
""",
    ),
    "everything-is-an-angular-velocity": (
        "something that is not an angular velocity taken for ω_s",
        """
def angular_velocity_reading(statement):
    return {"a": "omega_s", "b": "omega_b", "c": "omega_b", "d": "omega_s", "e": "omega_b",
            "f": "omega_s", "g": "omega_s", "h": "omega_s", "i": "omega_s"}[statement]
""",
    ),
    "changed-frame-is-neither": (
        "a vector changed to the other frame taken for neither",
        """
def angular_velocity_reading(statement):
    return {"a": "omega_s", "b": "omega_b", "c": "omega_b", "d": "neither", "e": "neither",
            "f": "neither", "g": "neither", "h": "neither", "i": "neither"}[statement]
""",
    ),
    "gyro-in-space": (
        "the space and body frames swapped",
        """
def angular_velocity_reading(statement):
    return {"a": "omega_s", "b": "omega_b", "c": "omega_s", "d": "omega_b", "e": "omega_b",
            "f": "neither", "g": "neither", "h": "omega_s", "i": "neither"}[statement]
""",
    ),
    "spelled-differently": (
        "exactly as spelled",
        """
def angular_velocity_reading(statement):
    return {"a": "ω_s", "b": "ω_b", "c": "ω_b", "d": "ω_s", "e": "ω_b",
            "f": "neither", "g": "neither", "h": "ω_s", "i": "neither"}[statement]
""",
    ),
}

CORRECT = {
    "grouped": """
def angular_velocity_reading(statement):
    if statement in "adh":
        return "omega_s"
    if statement in "bce":
        return "omega_b"
    return "neither"
""",
    "table": """
ANSWERS = dict(zip("abcdefghi", ["omega_s", "omega_b", "omega_b", "omega_s", "omega_b",
                                  "neither", "neither", "omega_s", "neither"]))

def angular_velocity_reading(statement):
    return ANSWERS[statement]
""",
}
