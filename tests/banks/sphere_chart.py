WRONG = {
    "arctan-not-arctan2": (
        "np.arctan2(y, x)",
        """
def sphere_chart(p):
    x, y, z = p
    return np.arcsin(z), np.arctan(y / x)
""",
    ),
    "colatitude": (
        "colatitude",
        """
def sphere_chart(p):
    x, y, z = p
    return np.arccos(z), np.arctan2(y, x)
""",
    ),
    "degrees": (
        "degrees",
        """
def sphere_chart(p):
    x, y, z = p
    return np.degrees(np.arcsin(z)), np.degrees(np.arctan2(y, x))
""",
    ),
}

CORRECT = {
    "arcsin-list": """
def sphere_chart(p):
    x, y, z = (float(c) for c in p)
    return [float(np.arcsin(z)), float(np.arctan2(y, x))]
""",
}
