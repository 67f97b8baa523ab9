WRONG = {
    "always-exact": (
        "the count taken as exact",
        """
def grubler_verdict(mechanism):
    return "exact"
""",
    ),
    "loops-are-bounds": (
        "a lower bound where every constraint removes a freedom",
        """
def grubler_verdict(mechanism):
    closed = {"four-bar", "parallelogram", "triangle", "five-bar", "slider-crank", "door",
              "four-bar in space", "Bennett", "parallel cranks", "Stewart-Gough UPS"}
    return "lower bound" if mechanism in closed and mechanism != "four-bar" else "exact"
""",
    ),
    "parallel-means-dependent": (
        "a lower bound where every constraint removes a freedom",
        """
def grubler_verdict(mechanism):
    if mechanism in ("parallelogram", "parallel cranks", "door", "four-bar in space", "Bennett"):
        return "lower bound"
    return "exact"
""",
    ),
    "only-the-planar-parallelogram": (
        "the count taken as exact",
        """
def grubler_verdict(mechanism):
    return "lower bound" if mechanism == "parallelogram" else "exact"
""",
    ),
    "misspelled": (
        "exactly as spelled",
        """
def grubler_verdict(mechanism):
    if mechanism in ("parallelogram", "door", "four-bar in space", "Bennett"):
        return "lower-bound"
    return "exact"
""",
    ),
}

CORRECT = {
    "by-counting": """
def grubler_verdict(mechanism):
    # (m, N, sum f, J, the dof it moves with)
    known = {
        "four-bar": (3, 4, 4, 4, 1), "parallelogram": (3, 5, 6, 6, 1),
        "triangle": (3, 3, 3, 3, 0), "five-bar": (3, 5, 5, 5, 2),
        "slider-crank": (3, 4, 4, 4, 1), "3R arm": (3, 4, 3, 3, 3),
        "door": (6, 2, 2, 2, 1), "four-bar in space": (6, 4, 4, 4, 1),
        "Bennett": (6, 4, 4, 4, 1), "parallel cranks": (3, 4, 4, 4, 1),
        "Stewart-Gough UPS": (6, 14, 36, 18, 6),
    }
    m, N, f, J, moves = known[mechanism]
    count = m * (N - 1 - J) + f
    return "exact" if count == moves else "lower bound"
""",
    "table": """
def grubler_verdict(mechanism):
    table = dict.fromkeys(["parallelogram", "door", "four-bar in space", "Bennett"], "lower bound")
    return table.get(mechanism, "exact")
""",
}
