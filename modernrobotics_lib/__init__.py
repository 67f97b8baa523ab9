"""modernrobotics_lib: the reference library of the course "Foundations of Robot Motion".

The primary API (PEP 8 names, frames in the names: ``R_sb``, ``T_ab``, ``V_s``, ``F_b``) is
re-exported here, one module per formula family. Names say what comes out and what goes in:
``rotation_from_axis_angle``, ``exp_coords_from_rotation``. The book's own names live in
:mod:`modernrobotics_lib.mr`; figures in :mod:`modernrobotics_lib.plotting` (matplotlib is
imported only when it is used).
"""

from . import _deprecations
from ._validation import TOLERANCE
from .angular_velocity import body_angular_velocity, spatial_angular_velocity
from .constraints import (
    four_bar_can_close,
    four_bar_configuration,
    four_bar_loop,
    four_bar_pfaffian,
    numerical_jacobian,
    rolling_coin_pfaffian,
    satisfies_pfaffian,
)
from .dof import (
    JOINT_FREEDOMS,
    PLANAR_JOINTS,
    grubler,
    grubler_from_joints,
    joint_constraints,
    rigid_body_dof,
)
from .log_ambiguity import exp_coords_close, mirrored_exp_coords
from .rotation_exp import (
    axis_angle_from_exp_coords,
    exp_coords_from_axis_angle,
    exp_coords_from_rotation,
    rotation_from_axis_angle,
    rotation_from_exp_coords,
)
from .se3 import (
    distance_to_se3,
    is_transform,
    project_to_se3,
    rp_to_transform,
    transform_inverse,
    transform_point,
    transform_to_rp,
    transform_vector,
)
from .so3 import (
    distance_to_so3,
    is_rotation,
    normalize,
    project_to_so3,
    rotation_inverse,
    skew,
    unskew,
)
from .topology import (
    chart_is_singular,
    sphere_chart,
    sphere_from_chart,
    torus_angles,
    torus_point,
    wrap_angle,
)
from .twists import (
    adjoint,
    body_twist,
    change_twist_frame,
    exp_coords_from_transform,
    screw_axis,
    screw_axis_angle_from_exp_coords,
    se3_to_twist,
    spatial_twist,
    transform_from_exp_coords,
    transform_from_screw_axis,
    twist_to_se3,
)
from .workspace import planar_2r_fk, planar_2r_ik, planar_2r_reachable, planar_2r_workspace
from .wrenches import change_wrench_frame, power, wrench_from_force

__version__ = "0.2.0"

__all__ = [
    "JOINT_FREEDOMS",
    "PLANAR_JOINTS",
    "TOLERANCE",
    "adjoint",
    "axis_angle_from_exp_coords",
    "body_angular_velocity",
    "body_twist",
    "change_twist_frame",
    "change_wrench_frame",
    "chart_is_singular",
    "distance_to_se3",
    "distance_to_so3",
    "exp_coords_close",
    "exp_coords_from_axis_angle",
    "exp_coords_from_rotation",
    "exp_coords_from_transform",
    "four_bar_can_close",
    "four_bar_configuration",
    "four_bar_loop",
    "four_bar_pfaffian",
    "grubler",
    "grubler_from_joints",
    "is_rotation",
    "is_transform",
    "joint_constraints",
    "mirrored_exp_coords",
    "normalize",
    "numerical_jacobian",
    "planar_2r_fk",
    "planar_2r_ik",
    "planar_2r_reachable",
    "planar_2r_workspace",
    "power",
    "project_to_se3",
    "project_to_so3",
    "rigid_body_dof",
    "rolling_coin_pfaffian",
    "rotation_from_axis_angle",
    "rotation_from_exp_coords",
    "rotation_inverse",
    "rp_to_transform",
    "satisfies_pfaffian",
    "screw_axis",
    "screw_axis_angle_from_exp_coords",
    "se3_to_twist",
    "skew",
    "spatial_angular_velocity",
    "spatial_twist",
    "sphere_chart",
    "sphere_from_chart",
    "torus_angles",
    "torus_point",
    "transform_from_exp_coords",
    "transform_from_screw_axis",
    "transform_inverse",
    "transform_point",
    "transform_to_rp",
    "transform_vector",
    "twist_to_se3",
    "unskew",
    "wrap_angle",
    "wrench_from_force",
]

__getattr__ = _deprecations.deprecated_names(__name__, globals())
