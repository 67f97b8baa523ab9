_RIGHT = """
def constraint_kind(constraint):
    kinds = {
        "four-bar loop": "holonomic",
        "rolling coin": "nonholonomic",
        "wheel on a rail": "holonomic",
        "skate": "nonholonomic",
        "gear pair": "holonomic",
        "joint limit": "inequality",
        "pendulum rod": "holonomic",
        "product rule": "holonomic",
        "floor": "inequality",
        "car": "nonholonomic",
        "two-variable Pfaffian": "holonomic",
        "three-variable Pfaffian": "nonholonomic",
    }
    return kinds[constraint]
"""


def _changed(*pairs):
    out = _RIGHT
    for old, new in pairs:
        old, new = f'"{old}": "', f'"{old}": "{new}",  # '
        assert old in out
        out = out.replace(old, new)
    return out


WRONG = {
    "rolling-is-nonholonomic": (
        "rolling without slipping taken as nonholonomic",
        _changed(("wheel on a rail", "nonholonomic"), ("gear pair", "nonholonomic")),
    ),
    "velocity-form-is-nonholonomic": (
        "a constraint written on velocities taken as nonholonomic",
        _changed(("product rule", "nonholonomic")),
    ),
    "all-equalities-holonomic": (
        "a velocity constraint that cannot be integrated taken as holonomic",
        _changed(("rolling coin", "holonomic"), ("skate", "holonomic"), ("car", "holonomic")),
    ),
    "no-integrating-factor": (
        "a velocity constraint that is no time derivative as it is written",
        _changed(("two-variable Pfaffian", "nonholonomic")),
    ),
    "every-pfaffian-integrates": (
        "a velocity constraint that cannot be integrated taken as holonomic",
        _changed(("three-variable Pfaffian", "holonomic")),
    ),
    "limits-are-holonomic": (
        "a bound taken as holonomic",
        _changed(("joint limit", "holonomic"), ("floor", "holonomic")),
    ),
    "limits-are-velocity-constraints": (
        "a bound on the configuration taken as a velocity constraint",
        _changed(("joint limit", "nonholonomic"), ("floor", "nonholonomic")),
    ),
    "integrable-velocity-as-inequality": (
        "an equation taken as an inequality",
        _changed(("wheel on a rail", "inequality"), ("product rule", "inequality")),
    ),
    "substring-test": (
        "rolling without slipping taken as nonholonomic",
        """
def constraint_kind(constraint):
    if "limit" in constraint or "floor" in constraint:
        return "inequality"
    if "Pfaffian" in constraint:
        return "holonomic" if constraint.startswith("two") else "nonholonomic"
    return "Holonomic" if "loop" in constraint or "rod" in constraint else "nonholonomic"
""",
    ),
}

CORRECT = {
    "grouped": """
def constraint_kind(constraint):
    integrable = ["four-bar loop", "wheel on a rail", "gear pair", "pendulum rod", "product rule"]
    integrable.append("two-variable Pfaffian")  # 1 / q2² is an integrating factor
    bounds = ["joint limit", "floor"]
    if constraint in integrable:
        return "holonomic"
    return "inequality" if constraint in bounds else "nonholonomic"
""",
}
