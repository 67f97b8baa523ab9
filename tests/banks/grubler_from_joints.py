WRONG = {
    "constraints-table": (
        "the constraints c used instead of the freedoms f",
        """
def grubler_from_joints(m, N, joints):
    c = {"R": 5, "P": 5, "H": 5, "C": 4, "U": 4, "S": 3} if m == 6 else {"R": 2, "P": 2}
    return m * (N - 1 - len(joints)) + sum(c[j] for j in joints)
""",
    ),
    "spherical-two": (
        "spherical joint S counted with f = 2",
        """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 2}
    return m * (N - 1 - len(joints)) + sum(f[j] for j in joints)
""",
    ),
    "universal-one": (
        "universal joint U counted with f = 1",
        """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 1, "S": 3}
    return m * (N - 1 - len(joints)) + sum(f[j] for j in joints)
""",
    ),
    "cylindrical-one": (
        "cylindrical joint C counted with f = 1",
        """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 1, "C": 1, "U": 2, "S": 3}
    return m * (N - 1 - len(joints)) + sum(f[j] for j in joints)
""",
    ),
    "helical-two": (
        "helical joint H counted with f = 2",
        """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 2, "C": 2, "U": 2, "S": 3}
    return m * (N - 1 - len(joints)) + sum(f[j] for j in joints)
""",
    ),
    "only-revolute-counted": (
        "prismatic joint P counted with f = 0",
        """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    return m * (N - 1 - len(joints)) + sum(f.get(j, 0) for j in joints)
""",
    ),
    "ground-forgotten": (
        "the ground link forgotten",
        """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    return m * (N - len(joints)) + sum(f[j] for j in joints)
""",
    ),
    "string-only": (
        "raised AttributeError",
        """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    return m * (N - 1 - len(joints)) + sum(f[j] for j in joints.upper())
""",
    ),
    "reduce-without-start": (
        "raised TypeError",
        """
import functools
import operator


def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    total = functools.reduce(operator.add, [f[j] for j in joints])
    return m * (N - 1 - len(joints)) + total
""",
    ),
}

CORRECT = {
    "reuses-grubler": """
def grubler_from_joints(m, N, joints):
    table = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    return grubler(m, N, [table[j] for j in joints])
""",
    "via-constraints": """
def grubler_from_joints(m, N, joints):
    f = {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    return m * (N - 1) - sum(m - f[j] for j in joints)
""",
    "counting-letters": """
def grubler_from_joints(m, N, joints):
    joints = list(joints)
    ones = sum(joints.count(j) for j in "RPH")
    twos = sum(joints.count(j) for j in "CU")
    threes = joints.count("S")
    return m * (N - 1 - len(joints)) + ones + 2 * twos + 3 * threes
""",
}
