"""The visible checks as data: what a release carries so that a student's worked-example check
runs without the declarations.

A class's students get no reference solution, no hidden case and no case generator. What their test
cell ``check("rodrigues", rodrigues, "example")`` needs is written at release time into
``example_checks.json`` beside the notebook (:data:`FILE`): for each exercise, the worked example's
inputs and expected outputs, and for each declared mistake the example can show its description and
the value it gives on those inputs, plus the output's type, the tolerances and the comparator by
name. :func:`example_data` writes an exercise's entry (the builder calls it); :func:`released` turns
an entry back into an :class:`~.model.Exercise` whose reference and mistakes are tables of those
values, so that :func:`~.parts.check_part` reaches the same verdict and words the same message as it
does with the declaration (``tests/test_example_data.py`` checks every bank entry both ways).

Values are JSON with tags for what JSON lacks (arrays, tuples, non-finite floats); floats are
written exactly (``repr``). A comparator (``accept``, ``equivalent``) is named, never pickled: it
must be a public function of :mod:`course_tools.checking` or of ``modernrobotics_lib``, which a
student's environment has and which hold no answer.
"""

from __future__ import annotations

import copy
import importlib
import inspect
import json
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from .calls import quiet_value
from .compare import comparator
from .model import Case, Exercise, Mistake, Output

#: The file beside a released notebook.
FILE = "example_checks.json"
#: Its format's version: a student's kernel refuses a file it cannot read.
FORMAT = 1
#: Where a comparator named in the data may live.
COMPARATOR_HOMES = ("course_tools.checking.", "modernrobotics_lib.")


def encode(value: Any) -> Any:
    """``value`` as JSON data (tagged where JSON has no type for it)."""
    if isinstance(value, np.generic):
        return {"scalar": encode(value.item()), "dtype": value.dtype.str}
    if value is None or isinstance(value, (bool, str, int)):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else {"float": repr(value)}
    if isinstance(value, np.ndarray):
        return {"array": [encode(x) for x in value.ravel().tolist()], "dtype": value.dtype.str,
                "shape": list(value.shape)}  # fmt: skip
    if isinstance(value, tuple):
        return {"tuple": [encode(x) for x in value]}
    if isinstance(value, list):
        return [encode(x) for x in value]
    if isinstance(value, dict) and all(isinstance(k, str) for k in value):
        return {"dict": {k: encode(v) for k, v in value.items()}}
    raise TypeError(f"value must be JSON-able data, an array or a tuple; got {type(value)!r}")


def decode(data: Any) -> Any:
    """The value :func:`encode` wrote."""
    if isinstance(data, list):
        return [decode(x) for x in data]
    if not isinstance(data, dict):
        return data
    if "float" in data:
        return float(data["float"])
    if "array" in data:
        flat = [decode(x) for x in data["array"]]
        return np.array(flat, dtype=np.dtype(data["dtype"])).reshape(data["shape"])
    if "scalar" in data:
        return np.dtype(data["dtype"]).type(decode(data["scalar"]))
    if "tuple" in data:
        return tuple(decode(x) for x in data["tuple"])
    return {k: decode(v) for k, v in data["dict"].items()}


def _key(args: tuple) -> str:
    return json.dumps(encode(tuple(args)), sort_keys=True)


class Table:
    """A function given as its values on the worked example's inputs; raises where the
    function it stands for raised (or for inputs it was not given)."""

    def __init__(self, name: str, values: dict[str, Any]):
        self.__name__, self._values = name, values

    def __call__(self, *args):
        value = self._values.get(_key(args), _RAISES)
        if value == _RAISES:  # no tagged value is this dict: encode() wraps dicts
            raise ValueError(f"{self.__name__} has no value for these inputs")
        return decode(value)


_RAISES = {"raises": True}


def _named(function: Callable | None) -> str | None:
    if function is None:
        return None
    name = f"{function.__module__}.{function.__qualname__}"
    if not name.startswith(COMPARATOR_HOMES) or "<" in name or "._" in name:
        raise ValueError(
            f"a comparator of a released check must be a public function of "
            f"{' or '.join(h.rstrip('.') for h in COMPARATOR_HOMES)}; got {name}"
        )
    return name


def _resolve(name: str | None) -> Callable | None:
    if name is None:
        return None
    if not name.startswith(COMPARATOR_HOMES):
        raise ValueError(f"comparator must live in {COMPARATOR_HOMES}; got {name!r}")
    module, _, attribute = name.rpartition(".")
    return getattr(importlib.import_module(module), attribute)


def example_data(exercise: Exercise, seed: int | None = None) -> dict:
    """An exercise's entry of :data:`FILE`: its worked example (drawn from ``seed``, a
    student's; None: the shared release's) with the expected values and what each declared
    mistake gives there."""
    cases = exercise.cases_of("example", seed)
    inputs = [{"args": encode(tuple(c.args)), "note": c.note} for c in cases]
    keys = [_key(c.args) for c in cases]
    expected = {k: exercise.reference(*copy.deepcopy(c.args)) for k, c in zip(keys, cases)}
    same = comparator(exercise)

    def shows(table: dict[str, Any]) -> bool:
        """Whether the example can show the mistake: it differs from the answer somewhere (a
        mistake it cannot show is never named there, so the data leaves it out)."""
        return any(v != _RAISES and not same(decode(v), expected[k]) for k, v in table.items())

    def values(mistake: Mistake) -> dict[str, Any]:
        table = {}
        for key, case in zip(keys, cases):
            given = (expected[key],) if mistake.of_expected else case.args
            value = quiet_value(mistake.formula, copy.deepcopy(given))
            table[key] = _RAISES if value is None else encode(value)
        return table

    out = exercise.output
    return {
        "params": list(exercise.params),
        "output": {
            "kind": out.kind,
            "shape": list(out.shape),
            "group": out.group,
            "options": list(out.options),
        },
        "atol": exercise.atol,
        "rtol": exercise.rtol,
        "accept": _named(exercise.accept),
        "equivalent": _named(exercise.equivalent),
        "points": exercise.points["example"],
        "cases": inputs,
        "expected": {k: encode(v) for k, v in expected.items()},
        "mistakes": [
            {"description": m.description, "values": table}
            for m in exercise.mistakes
            if shows(table := values(m))
        ],
    }


def _signature_of(name: str, params: list[str]) -> Callable:
    def solution(*args):
        raise NotImplementedError  # never called: it carries the name and the signature

    solution.__name__ = name
    kind = inspect.Parameter.POSITIONAL_OR_KEYWORD
    solution.__signature__ = inspect.Signature([inspect.Parameter(p, kind) for p in params])
    return solution


def released(name: str, entry: dict) -> Exercise:
    """The exercise ``name`` of a release's :data:`FILE`, as far as its worked example goes."""
    cases = [Case(decode(c["args"]), c["note"]) for c in entry["cases"]]
    out = entry["output"]
    return Exercise(
        solution=_signature_of(name, entry["params"]),
        instructions="",
        reference=Table(name, entry["expected"]),
        output=Output(out["kind"], tuple(out["shape"]), out["group"], tuple(out["options"])),
        cases={"example": lambda rng: cases},
        edge_text="",
        mistakes=[Mistake(m["description"], Table(name, m["values"])) for m in entry["mistakes"]],
        accept=_resolve(entry["accept"]),
        equivalent=_resolve(entry["equivalent"]),
        points={"example": entry["points"]},
        atol=entry["atol"],
        rtol=entry["rtol"],
    )


def assignment_data(exercises: list[Exercise], seed: int | None = None) -> dict:
    """The whole :data:`FILE` of an assignment: the entries of its exercises that have a
    worked example, drawn from ``seed`` (the assignment's worked examples share it)."""
    return {
        "format": FORMAT,
        # Every test cell of the notebook, by grade id: Validate finds one a student deleted.
        "tests": [f"{e.name}-{part}" for e in exercises for part in e.parts],
        "exercises": {e.name: example_data(e, seed) for e in exercises if "example" in e.points},
    }
