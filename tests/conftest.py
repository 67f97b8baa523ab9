"""Markers that a test module cannot carry itself."""

from __future__ import annotations

import pytest

# Slow as a whole: the website is built once for the module (about half a minute, every chapter
# executed), and a browser opens it.
SLOW_MODULES = ("test_site.py",)


def pytest_collection_modifyitems(items):
    for item in items:
        if item.path.name in SLOW_MODULES and item.path.parent.name == "tests":
            item.add_marker(pytest.mark.slow)
