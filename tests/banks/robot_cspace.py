_RIGHT = """
def robot_cspace(robot):
    return {
        "spherical pendulum": "S^2",
        "2R arm": "T^2",
        "planar rigid body": "R^2 x S^1",
        "rigid body in space": "R^3 x SO(3)",
        "mobile 2R": "R^2 x T^3",
        "U-joint pendulum": "T^2",
        "satellite": "SO(3)",
        "limited 2R arm": "[a, b] x [c, d]",
        "knob": "S^1",
        "track cart": "R^1",
        "xyz gantry": "R^3",
        "3R arm": "T^3",
        "2R on an xy table": "R^2 x T^2",
        "3R on a gantry": "R^3 x T^3",
    }[robot]
"""


def _changed(*pairs):
    out = _RIGHT
    for old, new in pairs:
        assert old in out
        out = out.replace(old, new)
    return out


WRONG = {
    "two-angles-sphere": (
        "two angles taken for the sphere",
        _changed(('"2R arm": "T^2"', '"2R arm": "S^2"'), ('pendulum": "T^2"', 'pendulum": "S^2"')),
    ),
    "pendulum-torus": (
        "the sphere taken for a torus",
        _changed(('"spherical pendulum": "S^2"', '"spherical pendulum": "T^2"')),
    ),
    "rpy-torus": (
        "three angles taken for the torus",
        _changed(('"R^3 x SO(3)"', '"R^3 x T^3"'), ('"satellite": "SO(3)"', '"satellite": "T^3"')),
    ),
    "satellite-direction": (
        "an orientation taken for a direction",
        _changed(('"satellite": "SO(3)"', '"satellite": "S^2"')),
    ),
    "heading-as-line": (
        "an angle taken as a line",
        _changed(('"R^2 x S^1"', '"R^3"'), ('"knob": "S^1"', '"knob": "R^1"')),
    ),
    "base-heading-forgotten": (
        "the base's heading forgotten",
        _changed(('"R^2 x T^3"', '"R^2 x T^2"')),
    ),
    "three-joints-as-orientation": (
        "three free joint angles taken for the orientations of a body",
        _changed(('"3R arm": "T^3"', '"3R arm": "SO(3)"')),
    ),
    "sliding-base-heading": (
        "a heading given to a base that only slides",
        _changed(('"2R on an xy table": "R^2 x T^2"', '"2R on an xy table": "R^2 x T^3"')),
    ),
    "limits-forgotten": (
        "the joint limits forgotten",
        _changed(('"[a, b] x [c, d]"', '"T^2"')),
    ),
    "unlisted-spelling": (
        "exactly as spelled",
        _changed(('"R^3 x SO(3)"', '"R^3 x SO3"')),
    ),
}

CORRECT = {
    "by-parts": """
def robot_cspace(robot):
    if robot in ("2R arm", "U-joint pendulum"):
        return "T^2"
    if robot == "mobile 2R":
        return " x ".join(["R^2", "T^3"])
    sliding = {"track cart": 1, "xyz gantry": 3, "2R on an xy table": 2, "3R on a gantry": 3}
    turning = {"3R arm": 3, "2R on an xy table": 2, "3R on a gantry": 3}
    if robot in sliding or robot in turning:
        parts = [f"R^{sliding[robot]}"] if robot in sliding else []
        return " x ".join(parts + ([f"T^{turning[robot]}"] if robot in turning else []))
    if robot == "limited 2R arm":
        return "[a, b] x [c, d]"
    simple = {"spherical pendulum": "S^2", "knob": "S^1", "satellite": "SO(3)"}
    if robot in simple:
        return simple[robot]
    return "R^2 x S^1" if robot.startswith("planar") else "R^3 x SO(3)"
""",
}
