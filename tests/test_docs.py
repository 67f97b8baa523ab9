"""The README stays short and leads to every page; the pages' links work on GitHub and on the site.

README.md is at most 250 lines and links every page of docs/ and CHANGELOG.md. Every relative
link of README.md, CHANGELOG.md and docs/*.md resolves to a file of the repository (as GitHub
reads it), and a link to a heading (``page.md#heading``) to a heading of that page. The pages of
docs/ and CHANGELOG.md are pages of the course website: site/build.py stages them at their own
paths and site/index.md lists them in a toctree, so their links must lead to what the site has
too (other pages, the course and exercise notebooks, the figures), never to a file only the
repository has. The source files a page names (``course_tools/grading/judge.py``) exist.
"""

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
CHANGELOG = ROOT / "CHANGELOG.md"
DOCS = sorted((ROOT / "docs").glob("*.md"))
PAGES = DOCS + [CHANGELOG]  # the Markdown pages that are also pages of the site

_spec = importlib.util.spec_from_file_location("site_build", ROOT / "site" / "build.py")
site_build = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(site_build)

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^(`{3,}|~{3,}).*?^\1\s*$", re.M | re.S)


def rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


def links(path: Path) -> list[str]:
    """The targets of the Markdown links and images of a page, outside code blocks and spans."""
    text = FENCE.sub("", path.read_text(encoding="utf-8"))
    text = re.sub(r"(`+)(?:(?!\1).)+?\1", "", text, flags=re.S)
    return LINK.findall(text)


def local(target: str) -> bool:
    return not re.match(r"[a-z][a-z0-9+.-]*:", target, re.I) and not target.startswith("/")


def slug(heading: str) -> str:
    """A heading's anchor, as GitHub and MyST (``myst_heading_anchors``) make it."""
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path: Path) -> set[str]:
    text = FENCE.sub("", path.read_text(encoding="utf-8"))
    return {slug(h) for h in re.findall(r"^#{1,6}\s+(.+?)\s*#*\s*$", text, re.M)}


def test_the_readme_is_short():
    lines = README.read_text(encoding="utf-8").splitlines()
    assert len(lines) <= 250, f"README.md has {len(lines)} lines; move the rest into docs/"


def test_the_readme_links_every_page():
    linked = {(ROOT / t.split("#")[0]).resolve() for t in links(README) if local(t)}
    missing = [rel(p) for p in PAGES if p.resolve() not in linked]
    assert not missing, f"README.md links no {missing}"


def test_every_page_is_staged_and_in_the_sites_table_of_contents():
    assert sorted(site_build.PAGES) == sorted(rel(p) for p in PAGES)
    index = (ROOT / "site" / "index.md").read_text(encoding="utf-8")
    toctrees = "\n".join(re.findall(r"^```\{toctree\}\n(.*?)^```", index, re.M | re.S))
    entries = {line.strip() for line in toctrees.splitlines() if line.strip()[:1] not in ":"}
    missing = [rel(p) for p in PAGES if rel(p.with_suffix("")) not in entries]
    assert not missing, f"site/index.md lists no {missing} in a toctree"


@pytest.mark.parametrize("page", [README] + PAGES, ids=rel)
def test_relative_links_resolve_in_the_repository(page):
    broken = []
    for target in filter(local, links(page)):
        path, _, anchor = target.partition("#")
        file = (page.parent / path).resolve() if path else page
        if not file.exists():
            broken.append(f"{target}: no such file")
        elif anchor and file.suffix == ".md" and anchor not in anchors(file):
            broken.append(f"{target}: no such heading in {rel(file)}")
    assert not broken, f"{rel(page)}: " + "; ".join(broken)


def on_the_site(path: Path) -> bool:
    """Whether the site has this file: a staged page, a notebook, a figure."""
    name = rel(path)
    return (
        name in site_build.PAGES
        or re.fullmatch(r"course/[^/]+\.ipynb", name) is not None
        or re.fullmatch(r"exercises/[^/]+/[^/]+\.ipynb", name) is not None
        or re.fullmatch(r"site/figures/[^/]+\.png", name) is not None
    )


@pytest.mark.parametrize("page", PAGES, ids=rel)
def test_a_pages_links_lead_to_what_the_site_has_too(page):
    outside = [
        target
        for target in filter(local, links(page))
        if target.partition("#")[0]
        and not on_the_site((page.parent / target.partition("#")[0]).resolve())
    ]
    assert not outside, f"{rel(page)} links what only the repository has: {outside}"


#: Files the pages name that are not meant to exist: the authoring guide's example exercise.
EXAMPLES = {"tests/banks/rotation_inverse.py"}
SOURCE = re.compile(
    r"`((?:course_tools|modernrobotics_lib|benchmarks|site|tests|jupyter_config)/[\w./-]+\.\w+)`"
)


@pytest.mark.parametrize("page", [README] + PAGES, ids=rel)
def test_the_files_a_page_names_exist(page):
    named = set(SOURCE.findall(page.read_text(encoding="utf-8"))) - EXAMPLES
    missing = [name for name in sorted(named) if not (ROOT / name).exists()]
    assert not missing, f"{rel(page)} names files the repository does not have: {missing}"
