"""Markers that a test module cannot carry itself, and the browser the browser tests share."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

#: Debian's chromium (nothing downloads a browser), headless, as root in a container.
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
LAUNCH_ARGS = ["--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu"]

# Slow as a whole: the website is built once for the module (about half a minute, every chapter
# executed), and a browser opens it.
SLOW_MODULES = ("test_site.py",)


def pytest_collection_modifyitems(items):
    for item in items:
        if item.path.name in SLOW_MODULES and item.path.parent.name == "tests":
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="module")
def browser():
    """A headless Chromium for one test module; a missing browser fails, never skips."""
    if not Path(CHROMIUM).exists():
        pytest.fail(
            f"no Chromium at {CHROMIUM}: install Debian's package with "
            "`apt-get install -y chromium` (.ci/run does), or set CHROMIUM to its path"
        )
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.fail('playwright is missing: pip install -e ".[dev]"')
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=LAUNCH_ARGS)
        yield b
        b.close()
