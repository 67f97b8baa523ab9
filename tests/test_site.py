"""The course website (``make site``, site/build.py) builds offline and renders what it must.

One fresh build (about half a minute) into a temporary folder, then checks on its pages: every
chapter, exercise and guide (docs/*.md, CHANGELOG.md) has a page, the guides' links lead to the
site's own pages and files; a chapter's page carries typeset math (served by the local
MathJax) and its executed figures as image files; the exercises are read-only pages linking to
their notebook; the search index holds the course's words; and no page loads a script, a
stylesheet or a font from outside the site. When Playwright and Debian's chromium are there,
a real browser also opens a page from a local server and records every request it makes.
"""

import functools
import http.server
import importlib.util
import re
import shutil
import threading
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

for module in ("sphinx", "myst_nb", "sphinx_book_theme", "jupyter_server_mathjax"):
    if importlib.util.find_spec(module) is None:
        pytest.skip(
            f"site dependency {module} missing: pip install -e '.[site]'", allow_module_level=True
        )

_spec = importlib.util.spec_from_file_location("site_build", ROOT / "site" / "build.py")
site_build = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(site_build)

CHAPTERS = sorted(p.stem for p in (ROOT / "course").glob("*.ipynb"))
EXERCISES = sorted(
    p.relative_to(ROOT).with_suffix("") for p in (ROOT / "exercises").glob("*/*.ipynb")
)
EXTERNAL = re.compile(
    r"""<(?:script|link|img|iframe|source)\b[^>]*\b(?:src|href)\s*=\s*["'](?:https?:)?//""", re.I
)
CSS_EXTERNAL = re.compile(r"""(?:url\(\s*["']?|@import\s+["'])(?:https?:)?//""", re.I)


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    seconds = site_build.build(out / "html", out / "src")
    assert seconds < 120, f"the site took {seconds:.0f} s to build; the budget is 2 minutes"
    return out / "html"


def test_every_chapter_and_exercise_has_a_page(site):
    assert (site / "index.html").is_file() and (site / "search.html").is_file()
    for stem in CHAPTERS:
        assert (site / "course" / f"{stem}.html").is_file(), stem
    for rel in EXERCISES:
        assert (site / f"{rel}.html").is_file(), rel


def test_a_chapter_page_has_local_math_and_its_executed_figures(site):
    html = (site / "course" / "1.9-twists-and-wrenches.html").read_text(encoding="utf-8")
    assert 'src="../_static/mathjax/MathJax.js' in html
    assert (site / "_static" / "mathjax" / "MathJax.js").is_file()
    assert re.search(r'class="math[^"]*"[^>]*>\\\[', html) or "\\[" in html
    assert "\\mathrm{Ad}" in html  # the adjoint's formula is on the page, for MathJax
    images = re.findall(r'<img[^>]+src="(\.\./_images/[^"]+\.png)"', html)
    assert len(images) >= 1, "no executed figure on the page"
    for src in images:
        assert (site / "course" / src).resolve().is_file(), src
    assert "F_f = [ 0.    0.   -0.75  0.   -6.    0.  ]" in html  # an executed output


def test_exercises_are_read_only_pages_that_link_their_notebook(site):
    for rel in EXERCISES:
        html = (site / f"{rel}.html").read_text(encoding="utf-8")
        assert "read-only view" in html, rel
        links = re.findall(r'href="([^"]*_downloads/[^"]+\.ipynb)"', html)
        assert links, f"{rel}: no download link to the notebook"
        assert (site / rel.parent / links[0]).resolve().is_file(), links[0]


def test_the_guides_are_pages_whose_links_lead_to_the_site(site):
    for page in site_build.PAGES:
        html_page = site / Path(page).with_suffix(".html")
        assert html_page.is_file(), page
        html = html_page.read_text(encoding="utf-8")
        main = html[html.index("<main") : html.index("</main>")]
        assert "<h1" in main, f"{page}: no title"
        for target in re.findall(r'(?:href|src)="([^"#:]+)(?:#[^"]*)?"', main):
            assert (html_page.parent / target).resolve().is_file(), f"{page}: {target}"
    html = (site / "docs" / "student-guide.html").read_text(encoding="utf-8")
    assert 'href="../course/1.1-degrees-of-freedom.html"' in html  # a chapter, as a page
    assert 'href="exercises.html"' in html  # another guide
    assert re.search(r'<img[^>]+src="\.\./_images/mechanisms\.png"', html)  # a figure


def test_the_site_is_searchable(site):
    index = (site / "searchindex.js").read_text(encoding="utf-8")
    for word in ("rodrigu", "pfaffian", "wrench", "adjoint"):
        assert word in index.lower(), word


def test_no_page_loads_anything_from_outside_the_site(site):
    for page in site.rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        found = EXTERNAL.findall(text)
        assert not found, f"{page.relative_to(site)} loads from outside: {found[:3]}"
    for sheet in site.rglob("*.css"):
        found = CSS_EXTERNAL.findall(sheet.read_text(encoding="utf-8", errors="replace"))
        assert not found, f"{sheet.relative_to(site)} loads from outside: {found[:3]}"


def _browser_available():
    return importlib.util.find_spec("playwright") is not None and shutil.which("chromium")


@pytest.mark.skipif(not _browser_available(), reason="needs playwright and Debian's chromium")
def test_a_browser_renders_math_figures_and_widgets_without_external_requests(site):
    from playwright.sync_api import sync_playwright

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(site))
    )
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    outside = []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path=shutil.which("chromium"),
                headless=True,
                args=["--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu"],
            )
            page = browser.new_page()
            page.on(
                "request",
                lambda r: (
                    outside.append(r.url)
                    if not r.url.startswith((base, "data:", "about:"))
                    else None
                ),
            )
            page.goto(base + "course/1.5-rotation-matrices.html")
            page.wait_for_function(
                "window.MathJax && MathJax.Hub && MathJax.Hub.queue.pending === 0"
                " && document.querySelectorAll('.MathJax').length > 20",
                timeout=60000,
            )
            errors = page.locator(".MathJax_Error, merror").count()
            loaded = page.evaluate(
                "Array.from(document.images).filter(i => i.complete && i.naturalWidth > 0).length"
            )
            sliders = page.locator(".widget-hslider").count()
            browser.close()
    finally:
        server.shutdown()
    assert errors == 0, f"{errors} formulas failed to typeset"
    assert loaded >= 2, "the chapter's figures did not load"
    assert sliders >= 1, "the slider widget did not render"
    assert outside == [], f"requests outside the site: {outside[:5]}"
