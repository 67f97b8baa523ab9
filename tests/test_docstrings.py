"""Every example in the library's docstrings runs and prints what it says."""

import doctest
import importlib
import pkgutil

import numpy as np
import pytest

import modernrobotics_lib

MODULES = sorted(
    m.name for m in pkgutil.walk_packages(modernrobotics_lib.__path__, "modernrobotics_lib.")
)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(
        module, extraglobs={"np": np}, optionflags=doctest.NORMALIZE_WHITESPACE
    )
    assert result.failed == 0, (
        f"{result.failed} of {result.attempted} docstring examples failed in {name}"
    )
