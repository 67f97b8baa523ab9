"""Degrees of freedom of rigid bodies and mechanisms (course notes 1.1; Modern Robotics 2.1-2.2).

The degrees of freedom (dof) of a robot are the dimension of its C-space. A rigid body in
n-dimensional space has n linear and n(n - 1)/2 angular freedoms; a mechanism of N bodies
(ground included) joined by J joints has, by Grübler's formula, m(N - 1 - J) + sum f_i of them,
m = 3 for planar and m = 6 for spatial mechanisms, provided the joint constraints are independent.
"""

from __future__ import annotations

from collections.abc import Sequence
from types import MappingProxyType
from typing import Any

import numpy as np

from ._validation import as_count, received

#: Freedoms f of the common joints (a joint with f freedoms imposes c = m - f constraints).
#: Read-only: R revolute, P prismatic, H helical, C cylindrical, U universal, S spherical.
JOINT_FREEDOMS = MappingProxyType({"R": 1, "P": 1, "H": 1, "C": 2, "U": 2, "S": 3})

#: The joints that exist between planar rigid bodies (m = 3); the others are spatial only.
PLANAR_JOINTS = frozenset({"R", "P"})

_JOINT_NAMES = {
    "R": "revolute",
    "P": "prismatic",
    "H": "helical",
    "C": "cylindrical",
    "U": "universal",
    "S": "spherical",
}


def _as_m(m: Any) -> int:
    """m, the freedoms of one body: 3 (planar) or 6 (spatial)."""
    value = as_count(m, "m", minimum=1)
    if value not in (3, 6):
        raise ValueError(f"m must be 3 (planar) or 6 (spatial); got {value}")
    return value


def _as_joint(joint: Any, m: int, name: str) -> str:
    """One joint letter, upper-cased, checked to exist in a mechanism with this m."""
    if not isinstance(joint, str) or joint.upper() not in JOINT_FREEDOMS:
        raise ValueError(
            f"{name} must be one of the joint letters "
            f"{', '.join(JOINT_FREEDOMS)}; got {received(joint)}"
        )
    letter = joint.upper()
    if m == 3 and letter not in PLANAR_JOINTS:
        raise ValueError(
            f"{name} must be R or P in a planar mechanism (m = 3); got {joint!r}: a "
            f"{_JOINT_NAMES[letter]} joint exists only between spatial bodies (m = 6)"
        )
    return letter


def _is_sequence(x: Any) -> bool:
    """True for a flat list, tuple or 1-D array (ragged or nested sequences are not)."""
    try:
        return np.ndim(x) == 1
    except ValueError:
        return False


def rigid_body_dof(n: int) -> int:
    r"""Degrees of freedom of a rigid body in n-dimensional space.

    n linear freedoms (the position of a point of the body) plus n(n - 1)/2 angular ones (the
    rotations, one per pair of axes):

    .. math:: \text{dof} = n + \frac{n(n - 1)}{2}

    Parameters
    ----------
    n : int
        Dimension of the space, at least 1.

    Returns
    -------
    int
        The degrees of freedom: 1, 3, 6 for n = 1, 2, 3.

    Raises
    ------
    ValueError
        If ``n`` is not a whole number of at least 1.

    Examples
    --------
    >>> rigid_body_dof(2), rigid_body_dof(3)
    (3, 6)
    """
    n = as_count(n, "n", minimum=1)
    return n + n * (n - 1) // 2


def grubler(m: int, N: int, joint_freedoms: Sequence[int]) -> int:
    r"""Degrees of freedom of a mechanism by Grübler's formula.

    Each of the N - 1 moving bodies has m freedoms and each joint i removes m - f_i of them:

    .. math::

        \text{dof} = m(N - 1) - \sum_{i=1}^{J} (m - f_i) = m(N - 1 - J) + \sum_{i=1}^{J} f_i

    The formula assumes that the joint constraints are independent; otherwise it is only a lower
    bound (a parallelogram linkage counts 0 but moves with 1). A negative result is returned as
    is: it says that the mechanism is overconstrained (a statically indeterminate structure).

    Parameters
    ----------
    m : int
        Freedoms of one body: 3 for a planar mechanism, 6 for a spatial one.
    N : int
        Number of bodies (links), the ground included; at least 1.
    joint_freedoms : sequence of int
        The freedoms f_i of the J joints, each joining two bodies; each f_i is a whole number
        from 1 to m - 1 (a joint that lets nothing move, or everything, is not a joint).
        Empty for no joints.

    Returns
    -------
    int
        The degrees of freedom, possibly negative.

    Raises
    ------
    ValueError
        If ``m`` is not 3 or 6, ``N`` is not a whole number of at least 1, or ``joint_freedoms``
        is not a sequence of whole numbers from 1 to m - 1 (a string of joint letters belongs to
        `grubler_from_joints`).

    See Also
    --------
    grubler_from_joints : the same count from joint letters such as ``"RRRP"``.

    Examples
    --------
    A four-bar linkage (3 moving links and ground, 4 revolute joints):

    >>> grubler(3, 4, [1, 1, 1, 1])
    1

    A Stewart-Gough platform, six UPS legs: 14 bodies, 18 joints with f = 2, 1, 3 per leg:

    >>> grubler(6, 14, [2, 1, 3] * 6)
    6
    """
    m = _as_m(m)
    N = as_count(N, "N", minimum=1)
    if isinstance(joint_freedoms, str):
        raise ValueError(
            f"joint_freedoms must be a sequence of whole numbers (the freedoms f_i); "
            f"got the string {joint_freedoms!r}: use grubler_from_joints for joint "
            "letters"
        )
    if not _is_sequence(joint_freedoms):
        raise ValueError(
            f"joint_freedoms must be a one-dimensional sequence of whole numbers; "
            f"got {received(joint_freedoms)}"
        )
    freedoms = [
        as_count(f, f"joint_freedoms[{i}]", minimum=1) for i, f in enumerate(joint_freedoms)
    ]
    for i, f in enumerate(freedoms):
        if f >= m:
            raise ValueError(
                f"joint_freedoms[{i}] must be from 1 to m - 1 = {m - 1} for m = {m}; got {f}"
            )
    return m * (N - 1 - len(freedoms)) + sum(freedoms)


def grubler_from_joints(m: int, N: int, joints: str | Sequence[str]) -> int:
    r"""Degrees of freedom of a mechanism by Grübler's formula, from its joint letters.

    .. math:: \text{dof} = m(N - 1 - J) + \sum_{i=1}^{J} f_i

    with f_i read from `JOINT_FREEDOMS` (R, P, H: 1; C, U: 2; S: 3).

    Parameters
    ----------
    m : int
        3 for a planar mechanism (only R and P joints allowed), 6 for a spatial one.
    N : int
        Number of bodies (links), the ground included; at least 1.
    joints : str or sequence of str
        The J joints, one letter each, in any case: ``"RRRP"`` or ``["R", "r", "S"]``.

    Returns
    -------
    int
        The degrees of freedom, possibly negative (see `grubler`).

    Raises
    ------
    ValueError
        If ``m`` is not 3 or 6, ``N`` is not a whole number of at least 1, a joint is not one of
        R, P, H, C, U, S, or a planar mechanism has an H, C, U or S joint.

    Examples
    --------
    A slider-crank, and a Delta robot (17 bodies, 9 R and 12 S joints):

    >>> grubler_from_joints(3, 4, "RRRP")
    1
    >>> grubler_from_joints(6, 17, "R" * 9 + "S" * 12)
    15
    """
    m = _as_m(m)
    N = as_count(N, "N", minimum=1)
    if not isinstance(joints, str) and not _is_sequence(joints):
        raise ValueError(
            f"joints must be a string of joint letters or a sequence of them; "
            f"got {received(joints)}"
        )
    letters = [_as_joint(joint, m, f"joints[{i}]") for i, joint in enumerate(joints)]
    return grubler(m, N, [JOINT_FREEDOMS[letter] for letter in letters])


def joint_constraints(joint: str, m: int) -> int:
    """Number of constraints a joint places between the two bodies it joins.

    .. math:: c = m - f

    Parameters
    ----------
    joint : str
        One joint letter, R, P, H, C, U or S, in any case.
    m : int
        3 for planar bodies (only R and P joints exist), 6 for spatial ones.

    Returns
    -------
    int
        The number of constraints c.

    Raises
    ------
    ValueError
        If ``joint`` is not one of the letters, ``m`` is not 3 or 6, or the joint does not exist
        between planar bodies.

    Examples
    --------
    >>> joint_constraints("R", 3), joint_constraints("R", 6), joint_constraints("s", 6)
    (2, 5, 3)
    """
    m = _as_m(m)
    return m - JOINT_FREEDOMS[_as_joint(joint, m, "joint")]
