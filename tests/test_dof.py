"""Tests of modernrobotics_lib.dof: rigid-body freedoms and Grübler's formula (notes 1.1)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from modernrobotics_lib.dof import (
    JOINT_FREEDOMS,
    PLANAR_JOINTS,
    grubler,
    grubler_from_joints,
    joint_constraints,
    rigid_body_dof,
)

# The joint table of Modern Robotics, Table 2.2: joint, f, c planar (None: n/a), c spatial.
JOINT_TABLE = [
    ("R", 1, 2, 5),
    ("P", 1, 2, 5),
    ("H", 1, None, 5),
    ("C", 2, None, 4),
    ("U", 2, None, 4),
    ("S", 3, None, 3),
]

# The mechanisms of Modern Robotics, Section 2.2.1, Examples 2.3-2.7: name, m, N, joints, dof.
MECHANISMS = [
    ("four-bar linkage", 3, 4, "RRRR", 1),
    ("slider-crank", 3, 4, "RRRP", 1),
    ("five-bar linkage", 3, 5, "RRRRR", 2),
    ("Stephenson six-bar", 3, 6, "R" * 7, 1),
    ("Watt six-bar", 3, 6, "R" * 7, 1),
    ("parallelogram linkage (formula; truly 1)", 3, 5, "R" * 6, 0),
    ("Delta robot", 6, 17, "R" * 9 + "S" * 12, 15),
    ("Stewart-Gough platform, 6 UPS legs", 6, 14, "UPS" * 6, 6),
    ("Stewart-Gough platform, 6 SPS legs", 6, 14, "SPS" * 6, 12),
]


@pytest.mark.parametrize("joint, f, c_planar, c_spatial", JOINT_TABLE)
def test_joint_table(joint, f, c_planar, c_spatial):
    assert JOINT_FREEDOMS[joint] == f
    assert joint_constraints(joint, 6) == c_spatial
    assert joint_constraints(joint.lower(), 6) == c_spatial
    if c_planar is None:
        assert joint not in PLANAR_JOINTS
        with pytest.raises(ValueError, match=r"^joint must be R or P in a planar mechanism"):
            joint_constraints(joint, 3)
    else:
        assert joint in PLANAR_JOINTS
        assert joint_constraints(joint, 3) == c_planar


def test_joint_freedoms_is_read_only():
    assert JOINT_FREEDOMS == {"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3}
    with pytest.raises(TypeError):
        JOINT_FREEDOMS["R"] = 2


@pytest.mark.parametrize("n, dof", [(1, 1), (2, 3), (3, 6), (4, 10)])
def test_rigid_body_dof(n, dof):
    assert rigid_body_dof(n) == dof
    assert isinstance(rigid_body_dof(n), int)


def test_rigid_body_dof_accepts_numpy_and_integral_floats():
    assert rigid_body_dof(np.int64(3)) == rigid_body_dof(3.0) == 6


@pytest.mark.parametrize("n", [0, -1, 2.5, "three", None, True])
def test_rigid_body_dof_rejects_bad_n(n):
    with pytest.raises(ValueError, match=r"^n must be"):
        rigid_body_dof(n)


@pytest.mark.parametrize("name, m, N, joints, dof", MECHANISMS)
def test_published_mechanisms(name, m, N, joints, dof):
    assert grubler_from_joints(m, N, joints) == dof, name
    assert grubler_from_joints(m, N, list(joints.lower())) == dof, name
    assert grubler(m, N, [JOINT_FREEDOMS[j] for j in joints]) == dof, name


@pytest.mark.parametrize("k", range(1, 9))
def test_planar_serial_chain_of_k_links_has_k_dof(k):
    assert grubler_from_joints(3, k + 1, "R" * k) == k
    assert grubler(3, k + 1, (1,) * k) == k


def test_spatial_serial_chain_of_six_revolute_joints():
    assert grubler_from_joints(6, 7, "RRRRRR") == 6


def test_overconstrained_mechanism_gives_a_negative_count():
    # A link pinned to the ground at two points; a four-bar with a fifth revolute joint.
    assert grubler(3, 2, [1, 1]) == -1
    assert grubler_from_joints(3, 4, "RRRRR") == -1


def test_no_joints_leaves_the_free_bodies():
    assert grubler(3, 3, []) == 6
    assert grubler(6, 1, ()) == 0
    assert grubler_from_joints(6, 2, "") == 6


def test_grubler_accepts_arrays_and_does_not_modify_them():
    freedoms = np.array([1, 1, 1, 1])
    joints = ["r", "R", "r", "P"]
    assert grubler(3, 4, freedoms) == 1
    assert grubler_from_joints(3, 4, joints) == 1
    assert grubler_from_joints(3, 4, np.array(joints)) == 1
    assert freedoms.tolist() == [1, 1, 1, 1] and joints == ["r", "R", "r", "P"]


@given(
    m=st.sampled_from([3, 6]),
    N=st.integers(1, 30),
    joints=st.lists(st.sampled_from(sorted(JOINT_FREEDOMS)), max_size=40),
)
def test_grubler_is_body_freedoms_minus_joint_constraints(m, N, joints):
    if m == 3:
        joints = [j for j in joints if j in PLANAR_JOINTS]
    constraints = sum(joint_constraints(j, m) for j in joints)
    assert grubler_from_joints(m, N, joints) == m * (N - 1) - constraints


@pytest.mark.parametrize("m", [2, 4, 0, 3.5, "planar", None])
def test_bad_m(m):
    with pytest.raises(ValueError, match=r"^m must be"):
        grubler(m, 4, [1, 1, 1, 1])
    with pytest.raises(ValueError, match=r"^m must be"):
        grubler_from_joints(m, 4, "RRRR")
    with pytest.raises(ValueError, match=r"^m must be"):
        joint_constraints("R", m)


@pytest.mark.parametrize("N", [0, -3, 1.5, "four"])
def test_bad_N(N):
    with pytest.raises(ValueError, match=r"^N must be"):
        grubler(3, N, [1])
    with pytest.raises(ValueError, match=r"^N must be"):
        grubler_from_joints(3, N, "R")


def test_bad_joint_freedoms():
    with pytest.raises(ValueError, match=r"^joint_freedoms must be .*grubler_from_joints"):
        grubler(3, 4, "RRRR")
    with pytest.raises(ValueError, match=r"^joint_freedoms must be a one-dimensional"):
        grubler(3, 4, 1)
    with pytest.raises(ValueError, match=r"^joint_freedoms must be a one-dimensional"):
        grubler(3, 4, [1, [1, 1]])
    with pytest.raises(ValueError, match=r"^joint_freedoms\[2\] must be at least 1; got 0"):
        grubler(3, 4, [1, 1, 0, 1])
    with pytest.raises(ValueError, match=r"^joint_freedoms\[1\] must be a whole number"):
        grubler(3, 4, [1, 1.5])
    # A spherical joint's 3 freedoms in a planar mechanism: f must be below m.
    with pytest.raises(
        ValueError,
        match=r"^joint_freedoms\[0\] must be from 1 to m - 1 = 2 "
        r"for m = 3; got 3",
    ):
        grubler(3, 4, [3, 1, 1, 1])
    with pytest.raises(ValueError, match=r"^joint_freedoms\[0\] must be from 1 to m - 1 = 5"):
        grubler(6, 2, [6])


def test_bad_joints():
    with pytest.raises(
        ValueError,
        match=r"^joints\[2\] must be one of the joint letters "
        r"R, P, H, C, U, S; got 'X'",
    ):
        grubler_from_joints(3, 4, "RRXR")
    with pytest.raises(ValueError, match=r"^joints\[1\] must be one of"):
        grubler_from_joints(6, 4, ["R", "RR"])
    with pytest.raises(ValueError, match=r"^joints\[0\] must be one of"):
        grubler_from_joints(6, 4, [1, 1])
    with pytest.raises(ValueError, match=r"^joints must be a string of joint letters"):
        grubler_from_joints(6, 4, 4)
    with pytest.raises(
        ValueError,
        match=r"^joints\[3\] must be R or P in a planar mechanism "
        r"\(m = 3\); got 's': a spherical joint",
    ):
        grubler_from_joints(3, 4, "RRRs")


@pytest.mark.parametrize("joint", ["Q", "RR", "", 1, None])
def test_bad_joint(joint):
    with pytest.raises(ValueError, match=r"^joint must be one of the joint letters"):
        joint_constraints(joint, 6)
