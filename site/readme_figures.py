"""Write the figures the docs show, site/figures/*.png, from modernrobotics_lib.plotting.

Run ``.venv/bin/python site/readme_figures.py`` after changing one of the drawn figures; they
are shown in docs/student-guide.md (on GitHub and on the course website), and the two students'
copies of the 1.5 scene in docs/instructor-guide.md ("Numbers of their own").
"""

import base64
import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from modernrobotics_lib import plotting

OUT = Path(__file__).resolve().parent / "figures"
#: A made-up secret: the figure shows what two students' copies look like, not a class's.
SECRET = "an example secret"


def two_students():
    """alice's and bob's copies of the 1.5 scene task side by side: its sentence and figure."""
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt

    from course_tools.authoring.exercises import EXERCISES
    from course_tools.authoring.figures import scene
    from course_tools.authoring.personal import example_seed

    exercise = EXERCISES["camera_orientation"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.6))
    for ax, student in zip(axes, ("alice", "bob")):
        seed = example_seed(SECRET, student, "1.5-rotation-matrices")
        _, attachments = scene(exercise, seed)
        (png,) = [a["image/png"] for a in attachments.values()]
        ax.imshow(mpimg.imread(io.BytesIO(base64.b64decode(png)), format="png"))
        ax.set_axis_off()
        note = exercise.cases_of("example", seed)[0].note.replace("the scene of the figure: ", "")
        ax.set_title(f"{student}'s notebook: {note}", fontsize=11)
    fig.tight_layout()
    return fig


def main() -> None:
    OUT.mkdir(exist_ok=True)
    figures = {
        "mechanisms.png": plotting.plot_mechanisms(),
        "four-bar-cspace.png": plotting.plot_four_bar_cspace((1.0, 2.0, 2.0, 2.5), theta1=1.0),
        "four-bar-cspace-long-crank.png": plotting.plot_four_bar_cspace(
            (3.0, 2.0, 2.0, 2.5), theta1=2.5
        ),
    }
    figures["two-students.png"] = two_students()
    for name, result in figures.items():
        getattr(result, "figure", result).savefig(OUT / name, dpi=72, bbox_inches="tight")
        print("wrote", OUT / name)


if __name__ == "__main__":
    main()
