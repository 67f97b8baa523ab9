"""modernrobotics_lib: the reference library of the course "Foundations of Robot Motion".

The primary API (PEP 8 names, frames in the names: ``R_sb``, ``T_ab``, ``V_s``, ``F_b``) is
re-exported here, one module per formula family. The book's own names live in
:mod:`modernrobotics_lib.mr`; the autograder's checks in :mod:`modernrobotics_lib.grading`;
figures in :mod:`modernrobotics_lib.plotting` (matplotlib is imported only when it is used).
"""

from ._validation import TOLERANCE
from .angular_velocity import body_angular_velocity, spatial_angular_velocity
from .constraints import (
    four_bar_can_close,
    four_bar_configuration,
    four_bar_loop,
    four_bar_pfaffian,
    pfaffian_from_constraints,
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
from .rotation_exp import axis_angle, exp_coords, exp_so3, log_so3, rodrigues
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
    exp_se3,
    log_se3,
    screw_axis,
    screw_axis_angle,
    screw_exp,
    se3_to_twist,
    spatial_twist,
    twist_to_se3,
)
from .workspace import planar_2r_fk, planar_2r_ik, planar_2r_reachable, planar_2r_workspace
from .wrenches import change_wrench_frame, power, wrench_from_force

__version__ = "0.1.0"
