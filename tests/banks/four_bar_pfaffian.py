WRONG = {
    "head-sums": (
        "the sums run over i <= j",
        """
def four_bar_pfaffian(theta, lengths):
    phi = np.cumsum(theta)
    A = np.ones((3, 4))
    for j in range(4):
        A[0, j] = -np.sum(lengths[:j + 1] * np.sin(phi[:j + 1]))
        A[1, j] = np.sum(lengths[:j + 1] * np.cos(phi[:j + 1]))
    return A
""",
    ),
    "own-term-only": (
        "only link j's own term",
        """
def four_bar_pfaffian(theta, lengths):
    phi = np.cumsum(theta)
    return np.vstack([-lengths * np.sin(phi), lengths * np.cos(phi), np.ones(4)])
""",
    ),
    "first-row-sign": (
        "the sign of the first row",
        """
def four_bar_pfaffian(theta, lengths):
    phi = np.cumsum(theta)
    A = np.ones((3, 4))
    for j in range(4):
        A[0, j] = np.sum(lengths[j:] * np.sin(phi[j:]))
        A[1, j] = np.sum(lengths[j:] * np.cos(phi[j:]))
    return A
""",
    ),
    "third-row-zeros": (
        "the third row as zeros",
        """
def four_bar_pfaffian(theta, lengths):
    phi = np.cumsum(theta)
    A = np.zeros((3, 4))
    for j in range(4):
        A[0, j] = -np.sum(lengths[j:] * np.sin(phi[j:]))
        A[1, j] = np.sum(lengths[j:] * np.cos(phi[j:]))
    return A
""",
    ),
    "no-third-row": (
        "Expected shape (3, 4)",
        """
def four_bar_pfaffian(theta, lengths):
    phi = np.cumsum(theta)
    A = np.zeros((2, 4))
    for j in range(4):
        A[0, j] = -np.sum(lengths[j:] * np.sin(phi[j:]))
        A[1, j] = np.sum(lengths[j:] * np.cos(phi[j:]))
    return A
""",
    ),
    "transposed": (
        "Expected shape (3, 4)",
        """
def four_bar_pfaffian(theta, lengths):
    phi = np.cumsum(theta)
    A = np.ones((4, 3))
    for j in range(4):
        A[j, 0] = -np.sum(lengths[j:] * np.sin(phi[j:]))
        A[j, 1] = np.sum(lengths[j:] * np.cos(phi[j:]))
    return A
""",
    ),
    "no-cumsum": (
        "θ_i used as the absolute angle of link i",
        """
def four_bar_pfaffian(theta, lengths):
    A = np.ones((3, 4))
    for j in range(4):
        A[0, j] = -np.sum(lengths[j:] * np.sin(theta[j:]))
        A[1, j] = np.sum(lengths[j:] * np.cos(theta[j:]))
    return A
""",
    ),
    "coarse-difference": (
        None,
        """
def four_bar_pfaffian(theta, lengths):
    h = 1e-3
    A = np.zeros((3, 4))
    for j in range(4):
        step = np.zeros(4)
        step[j] = h
        A[:, j] = (four_bar_loop(theta + step, lengths) - four_bar_loop(theta, lengths)) / h
    return A
""",
    ),
}

CORRECT = {
    "numerical-jacobian": """
def four_bar_pfaffian(theta, lengths):
    def g(t):
        phi = np.cumsum(t)
        return np.array([lengths @ np.cos(phi), lengths @ np.sin(phi), phi[3] - 2 * np.pi])

    h = 1e-6
    return np.column_stack([(g(theta + h * e) - g(theta - h * e)) / (2 * h) for e in np.eye(4)])
""",
    "reuses-loop-central-difference": """
def four_bar_pfaffian(theta, lengths):
    theta = np.asarray(theta, dtype=float)
    h = 1e-5
    columns = []
    for j in range(4):
        e = np.zeros(4)
        e[j] = h
        columns.append((four_bar_loop(theta + e, lengths) - four_bar_loop(theta - e, lengths)) / (2 * h))
    return np.column_stack(columns)
""",
    "reversed-cumsum": """
def four_bar_pfaffian(theta, lengths):
    phi = np.cumsum(theta)
    tail_sin = np.cumsum((lengths * np.sin(phi))[::-1])[::-1]
    tail_cos = np.cumsum((lengths * np.cos(phi))[::-1])[::-1]
    return np.array([-tail_sin, tail_cos, np.ones(4)])
""",
}
