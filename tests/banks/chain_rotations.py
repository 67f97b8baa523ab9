WRONG = {
    "wrong-order": (
        "the product in the wrong order",
        """
def chain_rotations(R_ab, R_bc):
    return R_bc @ R_ab
""",
    ),
    "first-transposed": (
        "R_ab transposed",
        """
def chain_rotations(R_ab, R_bc):
    return R_ab.T @ R_bc
""",
    ),
    "second-transposed": (
        "R_bc transposed",
        """
def chain_rotations(R_ab, R_bc):
    return R_ab @ R_bc.T
""",
    ),
    "element-wise": (
        "an element-wise product",
        """
def chain_rotations(R_ab, R_bc):
    return R_ab * R_bc
""",
    ),
    "result-transposed": (
        "transpose of the expected matrix",
        """
def chain_rotations(R_ab, R_bc):
    return (R_ab @ R_bc).T
""",
    ),
}

CORRECT = {
    "dot": """
def chain_rotations(R_ab, R_bc):
    return np.dot(R_ab, R_bc)
""",
    "columns": """
def chain_rotations(R_ab, R_bc):
    # each axis of {c}, written in {b}, rewritten in {a}
    return np.column_stack([R_ab @ R_bc[:, k] for k in range(3)])
""",
    "nested-list-einsum": """
def chain_rotations(R_ab, R_bc):
    return np.einsum("ij,jk->ik", R_ab, R_bc).tolist()
""",
}
