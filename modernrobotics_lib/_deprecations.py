"""The library's deprecated names, in one table, and when they go.

Each old name keeps working, with a :class:`DeprecationWarning` naming its replacement, until
the release :data:`REMOVED_IN`: at the top level (``ml.rodrigues``) and in the module that
defines the new name (``constraints.pfaffian_from_constraints``). Each such module serves them
with ``__getattr__ = _deprecations.deprecated_names(__name__, globals())`` (PEP 562). A test
fails once ``__version__`` reaches :data:`REMOVED_IN`: then this table and those lines go.
"""

import warnings

#: The release in which the names below are removed.
REMOVED_IN = "0.3.0"

#: Old name -> new name: the names that the notebooks of release 0.0.x (commit 0be5e5d) called,
#: renamed in 0.1.0 by what goes in and what comes out.
RENAMED = {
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


def deprecated_names(module_name: str, namespace: dict):
    """A module ``__getattr__`` that serves the old names of the new ones in ``namespace``."""

    def __getattr__(name):
        new = RENAMED.get(name)
        if new is None or new not in namespace:
            raise AttributeError(f"module {module_name!r} has no attribute {name!r}")
        warnings.warn(
            f"{name} is deprecated, use {new}; {name} goes away in {REMOVED_IN}",
            DeprecationWarning,
            stacklevel=2,  # the caller's line, which does the attribute access
        )
        return namespace[new]

    return __getattr__
