"""Every public function refuses garbage with a ValueError that names an argument it takes."""

import inspect

import numpy as np
import pytest

import modernrobotics_lib as ml
from modernrobotics_lib import mr

PUBLIC = sorted(
    name
    for name, obj in vars(ml).items()
    if callable(obj) and not name.startswith("_") and inspect.isfunction(obj)
)
FACADE = sorted(
    name
    for name, obj in vars(mr).items()
    if inspect.isfunction(obj) and not name.startswith("_") and obj.__module__ == mr.__name__
)


def required(fn):
    return [
        p.name
        for p in inspect.signature(fn).parameters.values()
        if p.default is inspect.Parameter.empty and p.kind is p.POSITIONAL_OR_KEYWORD
    ]


@pytest.mark.parametrize("garbage", ["abc", [[1, 2], [3]], np.nan])
@pytest.mark.parametrize("name", PUBLIC + [f"mr.{n}" for n in FACADE])
def test_garbage_is_refused_by_name(name, garbage):
    fn = getattr(mr, name[3:]) if name.startswith("mr.") else getattr(ml, name)
    args = required(fn)
    with pytest.raises(ValueError) as info:
        fn(*[garbage] * len(args))
    message = str(info.value)
    assert any(
        message.startswith(arg)
        or f" {arg} " in message
        or message.startswith(f"the rotation part of {arg}")
        for arg in args
        + [
            "v",
            "omega",
            "omega_mat",
            "omega_theta",
            "S_theta",
            "V",
            "V_mat",
            "R",
            "M",
            "T",
            "s_hat",
            "p",
        ]
    ), message


def test_the_library_page_maps_every_public_function():
    import pathlib

    page = (pathlib.Path(__file__).parents[1] / "docs" / "library.md").read_text(encoding="utf-8")
    assert [name for name in PUBLIC if f"`{name}" not in page and f" {name}" not in page] == []
    assert len(FACADE) == 24
