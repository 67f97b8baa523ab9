_RIGHT = """
def task_space(task):
    spaces = {
        "whiteboard": "R^2",
        "peg in hole": "R^3 x SO(3)",
        "laser": "S^2",
        "tabletop part": "R^2 x S^1",
        "spot welding": "R^3",
        "spray nozzle": "R^3 x S^2",
        "camera": "SO(3)",
        "2R pen": "R^2",
        "screwdriver": "R^3 x SO(3)",
        "stove knobs": "T^2",
    }
    return spaces[task]
"""


def _changed(*pairs):
    out = _RIGHT
    for task, new in pairs:
        old = f'"{task}": "'
        assert old in out
        out = out.replace(old, f'"{task}": "{new}",  # ')
    return out


WRONG = {
    "robot-cspace": ("the robot's C-space given", _changed(("2R pen", "T^2"))),
    "orientation-always": (
        "an orientation the task does not need",
        _changed(("spot welding", "R^3 x SO(3)"), ("spray nozzle", "R^3 x SO(3)")),
    ),
    "laser-with-position": (
        "a position the task does not need",
        _changed(("laser", "R^3 x S^2"), ("camera", "R^3 x SO(3)")),
    ),
    "roll-forgotten": (
        "the turn about an axis forgotten",
        _changed(("camera", "S^2"), ("screwdriver", "R^3 x S^2")),
    ),
    "orientation-forgotten": (
        "the orientation forgotten",
        _changed(("peg in hole", "R^3"), ("tabletop part", "R^2")),
    ),
    "knobs-as-a-plane": (
        "two angles taken for a point of a plane",
        _changed(("stove knobs", "R^2")),
    ),
    "knobs-as-a-sphere": (
        "two angles taken for a direction in space",
        _changed(("stove knobs", "S^2")),
    ),
    "spelled-with-times": (
        "exactly as spelled",
        _changed(("tabletop part", "R^2 × S^1")),
    ),
}

CORRECT = {
    "by-what-matters": """
def task_space(task):
    if task == "stove knobs":
        return "T^2"  # two free angles
    position = {"whiteboard": "R^2", "2R pen": "R^2", "tabletop part": "R^2"}
    if task in position:
        return position[task] + (" x S^1" if task == "tabletop part" else "")
    where = "" if task in ("laser", "camera") else "R^3"
    turn = {"laser": "S^2", "spray nozzle": "S^2", "spot welding": ""}.get(task, "SO(3)")
    return " x ".join(part for part in (where, turn) if part)
""",
}
