"""The old names that released notebooks called keep working until their removal version, with a
warning.

Released notebooks: the course and exercise notebooks of commit 0be5e5d. They called
``mr.rodrigues``, ``mr.exp_so3``, ``mr.log_so3``, ``mr.axis_angle`` (1.5-1.8), ``mr.screw_exp``,
``mr.exp_se3``, ``mr.log_se3``, ``mr.screw_axis_angle`` (1.9) with
``import modernrobotics_lib as mr``, and ``constraints.pfaffian_from_constraints`` (1.3).
"""

import warnings

import numpy as np
import pytest

import modernrobotics_lib as ml
from modernrobotics_lib import constraints, rotation_exp, twists
from modernrobotics_lib._deprecations import REMOVED_IN, RENAMED

R = ml.rotation_from_axis_angle([0, 0.6, 0.8], 2.0)
T = ml.rp_to_transform(R, [1.0, -2.0, 0.5])
CALLS = {  # old name: (module that defined it, arguments)
    "rodrigues": (rotation_exp, ([0, 0.6, 0.8], 2.0)),
    "exp_so3": (rotation_exp, ([0.1, 0.2, 0.3],)),
    "log_so3": (rotation_exp, (R,)),
    "axis_angle": (rotation_exp, ([1.0, 2.0, 3.0],)),
    "screw_exp": (twists, ([0, 0, 1, 0, -3, 2], np.pi / 2)),
    "exp_se3": (twists, ([0.1, -0.2, 0.3, 1.0, 0.0, -1.0],)),
    "log_se3": (twists, (T,)),
    "screw_axis_angle": (twists, ([0, 0, 2, 1, 2, 3],)),
    "pfaffian_from_constraints": (constraints, (lambda q: q @ q - 1, [0.6, 0.8])),
}
NEW = {
    "rodrigues": "rotation_from_axis_angle",
    "exp_so3": "rotation_from_exp_coords",
    "log_so3": "exp_coords_from_rotation",
    "axis_angle": "axis_angle_from_exp_coords",
    "screw_exp": "transform_from_screw_axis",
    "exp_se3": "transform_from_exp_coords",
    "log_se3": "exp_coords_from_transform",
    "screw_axis_angle": "screw_axis_angle_from_exp_coords",
    "pfaffian_from_constraints": "numerical_jacobian",
}


@pytest.mark.parametrize("old", sorted(CALLS))
@pytest.mark.parametrize("where", ["package", "module"])
def test_old_name_warns_and_gives_the_same_result(old, where):
    module, args = CALLS[old]
    owner = ml if where == "package" else module
    with pytest.warns(DeprecationWarning) as record:
        fn = getattr(owner, old)
    message = str(record[0].message)
    assert message == f"{old} is deprecated, use {NEW[old]}; {old} goes away in {REMOVED_IN}"
    assert record[0].filename == __file__  # the warning points at the caller's line
    new = getattr(ml, NEW[old])
    assert fn is new
    got, want = fn(*args), new(*args)
    for g, w in zip(
        got if isinstance(got, tuple) else [got], want if isinstance(want, tuple) else [want]
    ):
        np.testing.assert_array_equal(g, w)


def test_from_import_of_an_old_name_warns():
    with pytest.warns(
        DeprecationWarning, match="rodrigues is deprecated, use rotation_from_axis_angle"
    ):
        from modernrobotics_lib import rodrigues
    assert rodrigues is ml.rotation_from_axis_angle


def test_new_names_do_not_warn_and_unknown_names_still_fail():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ml.rotation_from_axis_angle([0, 0, 1], 1.0)
        constraints.numerical_jacobian(lambda q: q, [1.0])
    with pytest.raises(AttributeError, match="has no attribute 'exp_coords'"):
        _ = ml.exp_coords  # renamed too, but no released notebook called it: no alias
    with pytest.raises(AttributeError, match="modernrobotics_lib.twists' has no attribute 'nope'"):
        _ = twists.nope


def test_dir_and_all_list_only_the_new_names():
    public = {name for name in dir(ml) if not name.startswith("_")}
    assert not public & set(NEW), "an old name is listed"
    assert set(NEW.values()) <= set(ml.__all__)
    assert not set(ml.__all__) & set(NEW)
    assert all(hasattr(ml, name) for name in ml.__all__)
    functions = {
        name
        for name in public
        if callable(getattr(ml, name)) and not isinstance(getattr(ml, name), type(ml))
    }
    assert functions == {name for name in ml.__all__ if callable(getattr(ml, name))}
    for module in (rotation_exp, twists, constraints):
        assert not set(dir(module)) & set(NEW)


def test_the_table_is_the_one_this_test_knows():
    assert RENAMED == NEW


def test_the_old_names_are_gone_by_their_removal_version():
    """Fails on the release that should have removed them: then delete the table and this."""
    version = tuple(int(n) for n in ml.__version__.split(".")[:3])
    removal = tuple(int(n) for n in REMOVED_IN.split("."))
    assert version < removal, (
        f"modernrobotics_lib {ml.__version__} still serves the names deprecated until "
        f"{REMOVED_IN}: remove modernrobotics_lib/_deprecations.py and its __getattr__ lines"
    )
