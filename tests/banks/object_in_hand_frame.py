_INV = """
def _inv(T):
    R, p = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ p
    return out
"""

WRONG = {
    "inverses-in-wrong-order": (
        "the inverses in the wrong order",
        _INV
        + """
def object_in_hand_frame(T_db, T_de, T_bc):
    return _inv(T_db) @ _inv(T_bc) @ T_de
""",
    ),
    "camera-measurement-not-inverted": (
        "T_db used where T_bd",
        _INV
        + """
def object_in_hand_frame(T_db, T_de, T_bc):
    return _inv(T_bc) @ T_db @ T_de
""",
    ),
    "arm-not-inverted": (
        "T_bc used where T_cb",
        _INV
        + """
def object_in_hand_frame(T_db, T_de, T_bc):
    return T_bc @ _inv(T_db) @ T_de
""",
    ),
    "returns-T-ec": (
        "T_ec, the hand in the object's frame",
        _INV
        + """
def object_in_hand_frame(T_db, T_de, T_bc):
    return _inv(T_de) @ T_db @ T_bc
""",
    ),
    "transpose-as-inverse": (
        "a 4×4 transpose used as an inverse",
        """
def object_in_hand_frame(T_db, T_de, T_bc):
    return T_bc.T @ T_db.T @ T_de
""",
    ),
    "no-chain": (
        None,
        _INV
        + """
def object_in_hand_frame(T_db, T_de, T_bc):
    return _inv(T_db) @ T_de
""",
    ),
}

CORRECT = {
    "numpy-inv": """
def object_in_hand_frame(T_db, T_de, T_bc):
    return np.linalg.solve(T_db @ T_bc, T_de)
""",
    "reuses-transform-inverse": """
def object_in_hand_frame(T_db, T_de, T_bc):
    T_cb = transform_inverse(T_bc)
    T_bd = transform_inverse(T_db)
    return T_cb @ T_bd @ T_de
""",
    "via-a-fixed-frame": _INV
    + """
def object_in_hand_frame(T_db, T_de, T_bc):
    # any fixed frame {a} cancels: T_ab T_bc T_ce = T_ad T_de
    T_ad = np.eye(4)
    T_ad[:3, 3] = [400.0, 50.0, 300.0]
    T_ab = T_ad @ T_db
    return _inv(T_ab @ T_bc) @ T_ad @ T_de
""",
}
