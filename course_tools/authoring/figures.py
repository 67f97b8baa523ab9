"""A task's scene drawn into its notebook: the figure as a PNG attachment of the instructions
cell, so that the student's notebook, the autograded copy and the feedback page carry it.

The figure is drawn, by ``exercise.figure_of(seed)``, from the same numbers as the task's cases
(a student's own scene, or the shared release's without a seed). Its
pixels depend on matplotlib's version, so :func:`comparable` replaces them with their name when
``build_exercises --check`` decides whether a notebook is stale (a build rewrites them).
"""

from __future__ import annotations

import base64
import io
import json

from ..checking.model import Exercise

DPI = 80


def scene(exercise: Exercise, seed: int | None = None) -> tuple[str, dict]:
    """(the Markdown that shows the figure, the cell's attachments); ("", {}) without a figure."""
    if exercise.figure is None:
        return "", {}
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    drawn = exercise.figure_of(seed)
    figure = getattr(drawn, "figure", drawn)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=DPI, bbox_inches="tight", metadata={"Software": None})
    plt.close(figure)
    name = f"{exercise.name}-scene.png"
    # The figure's description in words is its alternative text (brackets would end it).
    alt = " ".join(getattr(drawn, "text", "").split()).translate(str.maketrans("[]", "()"))
    markdown = f"![{alt or 'the scene of the task'}](attachment:{name})"
    return markdown, {name: {"image/png": base64.b64encode(buffer.getvalue()).decode()}}


def comparable(notebook_text: str) -> str:
    """The notebook's JSON with every attachment's data replaced by its name."""
    nb = json.loads(notebook_text)
    for cell in nb["cells"]:
        for name, data in cell.get("attachments", {}).items():
            cell["attachments"][name] = {mime: name for mime in data}
    return json.dumps(nb, sort_keys=True)
