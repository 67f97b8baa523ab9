"""Build the course website: ``python site/build.py [OUTDIR]`` (``make site`` runs it).

Stages one Sphinx source folder in ``_build/site-src`` from the repository's own files:

* ``site/index.md`` and ``site/conf.py`` (the landing page and the configuration),
* ``course/*.ipynb`` (built from ``course/*.md``; executed by MyST-NB during the build),
* ``exercises/*/*.ipynb`` (the released exercises, shown read-only with a download link),
* ``docs/*.md`` and ``CHANGELOG.md`` (the guides and the release notes, Markdown pages whose
  relative links work on GitHub and, staged at the same relative paths, on the site too), with
  the figures they show, ``site/figures/*.png``,
* ``_mathjax/mathjax``: MathJax 2.7 from the ``jupyter-server-mathjax`` package,

then runs ``sphinx-build -b html`` into OUTDIR (default ``_build/site``). No network access is
needed or used.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
SITE = ROOT / "site"
STAGE = ROOT / "_build" / "site-src"
#: The Markdown pages of the repository staged as pages of the site, at their own paths.
PAGES = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "docs").glob("*.md")) + [
    "CHANGELOG.md"
]

READ_ONLY_NOTE = (
    "**A read-only view of this exercise.** To work on it, download the notebook "
    "{{download}}`{name} </_downloads_src/{path}>` (or copy `{path}` from the repository), "
    "open your copy in JupyterLab and run it there; {{doc}}`For students </docs/student-guide>` "
    "tells how to grade it yourself."
)


def mathjax_dir() -> Path:
    """The MathJax 2.7 tree shipped by jupyter-server-mathjax (a site dependency)."""
    import jupyter_server_mathjax

    static = Path(jupyter_server_mathjax.__file__).parent / "static"
    if not (static / "MathJax.js").is_file():
        raise SystemExit(f"MathJax.js not found in {static}; pip install jupyter-server-mathjax")
    return static


def stage(stage_dir: Path = STAGE) -> Path:
    if stage_dir.exists():
        shutil.rmtree(stage_dir)
    (stage_dir / "course").mkdir(parents=True)
    for name in ("conf.py", "index.md"):
        shutil.copy2(SITE / name, stage_dir / name)
    shutil.copytree(SITE / "_static", stage_dir / "_static")
    shutil.copytree(mathjax_dir(), stage_dir / "_mathjax" / "mathjax")
    for nb in sorted((ROOT / "course").glob("*.ipynb")):
        shutil.copy2(nb, stage_dir / "course" / nb.name)
    for page in PAGES:
        target = stage_dir / page
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / page, target)
    shutil.copytree(SITE / "figures", stage_dir / "site" / "figures")
    for nb in sorted((ROOT / "exercises").glob("*/*.ipynb")):
        rel = nb.relative_to(ROOT).as_posix()
        download = stage_dir / "_downloads_src" / rel
        download.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(nb, download)
        page = nbformat.read(nb, as_version=4)
        note = nbformat.v4.new_markdown_cell(READ_ONLY_NOTE.format(name=nb.name, path=rel))
        note.id = "read-only-note"
        page.cells.insert(1 if page.cells else 0, note)
        page.metadata["mystnb"] = {"execution_mode": "off"}  # released stubs raise: never run
        target = stage_dir / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(page, target)
    return stage_dir


def build(outdir: Path, stage_dir: Path = STAGE) -> float:
    """Stage the sources in ``stage_dir`` and build the HTML site into ``outdir``: seconds."""
    start = time.perf_counter()
    src = stage(stage_dir)
    # -E: a fresh environment, so that a changed library or figure re-runs every chapter
    cmd = [sys.executable, "-m", "sphinx", "-E", "-b", "html", "-q", str(src), str(outdir)]
    subprocess.run(cmd, check=True, cwd=src)
    return time.perf_counter() - start


def main(argv: list[str]) -> int:
    outdir = Path(argv[0]).resolve() if argv else ROOT / "_build" / "site"
    seconds = build(outdir)
    print(f"site built in {seconds:.0f} s: open {outdir / 'index.html'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
