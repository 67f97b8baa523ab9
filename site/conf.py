"""Sphinx configuration of the course website, built by ``make site`` (see site/build.py).

The site is built from the course notebooks (course/*.ipynb, generated from course/*.md), the
released exercises (exercises/*/*.ipynb) and the guides (docs/*.md, CHANGELOG.md), staged into one
source folder by site/build.py. It must
build and render with no internet access: MathJax 2.7 is served from the jupyter-server-mathjax
package, the ipywidgets HTML manager from site/_static/vendor/, and the theme's own assets ship
with it. Nothing is loaded from a CDN; tests/test_site.py checks the built pages for that.
"""

import os

project = "Foundations of Robot Motion"
author = "the course authors"
copyright = "the course authors, MIT licence"
extensions = ["myst_nb"]
root_doc = "index"
exclude_patterns = ["_build", "_downloads_src", "**/.ipynb_checkpoints", "jupyter_execute"]

# Notebooks: the chapters are executed at build time (outputs and figures come from the same
# sources as the notebooks); the exercises are shown read-only, as released, never executed.
nb_execution_mode = os.environ.get("SITE_EXECUTION_MODE", "force")
# (site/build.py marks each staged exercise with execution_mode "off".)
nb_execution_timeout = 180
nb_execution_raise_on_error = True
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
suppress_warnings = ["mystnb.unknown_mime_type", "myst.header"]

# Math from the local MathJax 2.7 (copied into _static/mathjax by site/build.py).
mathjax_path = "mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full"
mathjax2_config = {
    "tex2jax": {
        "inlineMath": [["\\(", "\\)"]],
        "displayMath": [["\\[", "\\]"]],
        "processEscapes": True,
        "ignoreClass": "document",
        "processClass": "math|output_area",
    },
    # jupyter-server-mathjax ships the STIX-Web fonts only (as the classic notebook uses them)
    "HTML-CSS": {
        "availableFonts": [],
        "preferredFont": None,
        "webFont": "STIX-Web",
        "imageFont": None,
    },
}

# Widgets: the HTML manager from site/_static/vendor (npm @jupyter-widgets/html-manager 1.0.15,
# BSD-3-Clause), not the CDN copies MyST-NB would add by default.
nb_ipywidgets_js = {"vendor/html-manager/embed.js": {}}

html_theme = "sphinx_book_theme"
html_title = project
html_static_path = ["_static", "_mathjax"]
html_theme_options = {
    "use_download_button": True,
    "use_fullscreen_button": False,
    "show_toc_level": 2,
    "navigation_with_keys": False,
}
html_last_updated_fmt = None
html_copy_source = True
