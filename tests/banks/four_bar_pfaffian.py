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
}
