WRONG = {
    "no-cumsum": (
        "θ_i used as the absolute angle",
        """
def four_bar_loop(theta, lengths):
    L = np.asarray(lengths, dtype=float)
    return np.array([L @ np.cos(theta), L @ np.sin(theta), theta[3] - 2 * np.pi])
""",
    ),
    "cos-sin-swapped": (
        "cos and sin swapped",
        """
def four_bar_loop(theta, lengths):
    phi = np.cumsum(theta)
    return np.array([np.sum(lengths * np.sin(phi)), np.sum(lengths * np.cos(phi)), phi[3] - 2 * np.pi])
""",
    ),
    "no-full-turn": (
        "the third row without the full turn",
        """
def four_bar_loop(theta, lengths):
    phi = np.cumsum(theta)
    return np.array([lengths @ np.cos(phi), lengths @ np.sin(phi), phi[3]])
""",
    ),
    "half-turn": (
        "the third row as φ_4 - π",
        """
def four_bar_loop(theta, lengths):
    phi = np.cumsum(theta)
    return np.array([lengths @ np.cos(phi), lengths @ np.sin(phi), phi[3] - np.pi])
""",
    ),
    "two-rows": (
        "Expected shape (3,)",
        """
def four_bar_loop(theta, lengths):
    phi = np.cumsum(theta)
    return np.array([lengths @ np.cos(phi), lengths @ np.sin(phi)])
""",
    ),
    "wrapped-third-row": (
        "the third row without the full turn",
        """
def four_bar_loop(theta, lengths):
    phi = np.cumsum(theta)
    turn = np.mod(phi[3], 2 * np.pi)
    return np.array([lengths @ np.cos(phi), lengths @ np.sin(phi), turn])
""",
    ),
    "in-place-cumsum": (
        "modified its input theta",
        """
def four_bar_loop(theta, lengths):
    np.cumsum(theta, out=theta)
    return np.array([lengths @ np.cos(theta), lengths @ np.sin(theta), theta[3] - 2 * np.pi])
""",
    ),
}

CORRECT = {
    "loop": """
import math


def four_bar_loop(theta, lengths):
    x = y = phi = 0.0
    for t, L in zip(theta, lengths):
        phi += t
        x += L * math.cos(phi)
        y += L * math.sin(phi)
    return [x, y, phi - 2 * math.pi]
""",
    "complex": """
def four_bar_loop(theta, lengths):
    phi = np.cumsum(theta)
    tip = np.sum(np.asarray(lengths) * np.exp(1j * phi))
    return np.array([tip.real, tip.imag, phi[-1] - 2 * np.pi])
""",
}
