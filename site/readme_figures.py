"""Write the figures the docs show, site/figures/*.png, from modernrobotics_lib.plotting.

Run ``.venv/bin/python site/readme_figures.py`` after changing one of the drawn figures; they
are shown in docs/student-guide.md (on GitHub and on the course website).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from modernrobotics_lib import plotting

OUT = Path(__file__).resolve().parent / "figures"


def main() -> None:
    OUT.mkdir(exist_ok=True)
    figures = {
        "mechanisms.png": plotting.plot_mechanisms(),
        "four-bar-cspace.png": plotting.plot_four_bar_cspace((1.0, 2.0, 2.0, 2.5), theta1=1.0),
        "four-bar-cspace-long-crank.png": plotting.plot_four_bar_cspace(
            (3.0, 2.0, 2.0, 2.5), theta1=2.5
        ),
    }
    for name, result in figures.items():
        result.figure.savefig(OUT / name, dpi=72, bbox_inches="tight")
        print("wrote", OUT / name)


if __name__ == "__main__":
    main()
