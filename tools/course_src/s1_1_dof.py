"""Source of course/1.1-degrees-of-freedom.ipynb (build with tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.1 Degrees of freedom of a rigid body

        **Learning goals.** After this notebook you can

        * say what a configuration, the configuration space (C-space) and its dimension, the
          number of degrees of freedom (dof), are;
        * count the dof of a rigid body in the plane (3), in space (6) and in $n$ dimensions;
        * use the freedoms $f$ and constraints $c = m - f$ of the common joints;
        * count the dof of a mechanism with Grübler's formula, and say when that count is only a
          lower bound.

        Run the cells from top to bottom (Shift-Enter). Every number printed below is computed by
        the course library `modernrobotics_lib` and checked against the published value by an
        `assert` in the same cell.
    """),
    SETUP,
    code("""
        from modernrobotics_lib import dof
    """),
    md(r"""
        ## Configurations and the C-space

        A robot is a set of rigid **links** joined by **joints**. Its **configuration** says where
        every point of the robot is. The set of all configurations is the **configuration space**
        or **C-space**, and its dimension is the robot's number of **degrees of freedom**: the
        smallest number of real numbers that pins down a configuration.

        Counting rule: every body brings its own freedoms, and every independent constraint takes
        one away,

        $$
        \text{dof} = \sum \left(\text{freedoms of the bodies}\right)
                     - \#\left(\text{independent constraints}\right).
        $$

        ## A single rigid body

        Fix three points $A$, $B$, $C$ of a rigid body that do not lie on one line. In the plane,
        $A$ is free (2 numbers), $B$ keeps its distance to $A$ (1 more number, an angle), and then
        $C$ is fixed by its distances to $A$ and $B$: **3 dof**, two linear and one angular.
        In space, $A$ brings 3, $B$ on a sphere about $A$ brings 2, $C$ on a circle about the line
        $AB$ brings 1: **6 dof**, three linear ($x, y, z$) and three angular (for instance roll,
        pitch and yaw).

        In $n$ dimensions a rigid body has $n$ linear freedoms and one angular freedom per pair
        of axes, the planes it can turn in:

        $$
        \text{dof} = n + \frac{n(n-1)}{2}, \qquad \text{of which } \frac{n(n-1)}{2}
        \text{ are angular.}
        $$
    """),
    code("""
        for n in (2, 3, 4):
            print(f"rigid body in {n} dimensions: {dof.rigid_body_dof(n)} dof "
                  f"({n} linear, {dof.rigid_body_dof(n) - n} angular)")
        assert dof.rigid_body_dof(2) == 3 and dof.rigid_body_dof(3) == 6
    """),
    md(r"""
        Six numbers place a body in space: for example the position of a point of the body and
        three numbers for its orientation. The figure shows a body frame $\{b\}$ placed relative
        to the fixed frame $\{s\}$, and the text below it gives the same content in numbers: the
        origin of $\{b\}$ (three numbers) and the axis and angle of its rotation (three more,
        axis times angle).
    """),
    code("""
        position = [1.0, 2.0, 0.5]
        rotation = mr.exp_so3([0.0, 0.0, np.pi / 3])      # 60 deg about z: 3 numbers
        T_sb = mr.rp_to_transform(rotation, position)
        plotting.plot_frames({"s": np.eye(4), "b": T_sb}, title="six numbers place a rigid body")
    """),
    md(r"""
        ## Joints: freedoms and constraints

        A joint between two bodies leaves them $f$ relative freedoms; it takes away $c = m - f$,
        where $m = 3$ for planar bodies and $m = 6$ for spatial ones.

        | joint | freedoms $f$ | constraints $c$, planar ($m = 3$) | constraints $c$, spatial ($m = 6$) |
        |---|---|---|---|
        | revolute (R) | 1 | 2 | 5 |
        | prismatic (P) | 1 | 2 | 5 |
        | helical (H) | 1 | n/a | 5 |
        | cylindrical (C) | 2 | n/a | 4 |
        | universal (U) | 2 | n/a | 4 |
        | spherical (S) | 3 | n/a | 3 |

        A helical joint (a screw) couples a turn with a slide along the same axis, so it has one
        freedom. Only R and P joints make sense between planar bodies.

        > **Erratum for the course notes.** In the printed table of the notes the first row is
        > garbled (an OCR error: there is no "D" joint) and the revolute row reads "2) 5": the
        > revolute joint has $f = 1$, $c = 2$ in the plane and $c = 5$ in space, as above.

        The library holds the same table; the next cell prints it from there.
    """),
    code("""
        print("joint  f  c planar  c spatial")
        for joint, f in dof.JOINT_FREEDOMS.items():
            planar = dof.joint_constraints(joint, 3) if joint in dof.PLANAR_JOINTS else "n/a"
            print(f"  {joint}    {f}  {planar!s:>8}  {dof.joint_constraints(joint, 6):>9}")
        assert [dof.joint_constraints(j, 6) for j in "RPHCUS"] == [5, 5, 5, 4, 4, 3]
        assert dof.joint_constraints("R", 3) == dof.joint_constraints("P", 3) == 2
    """),
    md(r"""
        ## Grübler's formula

        Take a mechanism of $N$ links, **counting the ground as a link**, and $J$ joints, where
        joint $i$ has $f_i$ freedoms and every joint connects exactly two links. Without joints
        the $N - 1$ moving links would have $m(N-1)$ freedoms; each joint removes $c_i = m - f_i$:

        $$
        \text{dof} = m(N-1) - \sum_{i=1}^{J} c_i
                   = m(N-1) - \sum_{i=1}^{J} (m - f_i)
                   = m(N - 1 - J) + \sum_{i=1}^{J} f_i .
        $$

        The formula assumes that the joint constraints are **independent**. If some are
        redundant, the true dof is larger: in general Grübler's count is a lower bound.

        ## Worked examples

        The cell below counts the dof of the classic mechanisms with
        `dof.grubler_from_joints(m, N, joints)` and checks each against the published value.
    """),
    code("""
        mechanisms = [
            # name, m, N (ground included), joints, published dof
            ("four-bar linkage", 3, 4, "RRRR", 1),
            ("slider-crank (three R, one P)", 3, 4, "RRRP", 1),
            ("3-link planar serial chain", 3, 4, "RRR", 3),
            ("five-bar linkage", 3, 5, "RRRRR", 2),
            ("Stephenson six-bar", 3, 6, "R" * 7, 1),
            ("Watt six-bar", 3, 6, "R" * 7, 1),
            ("Delta robot", 6, 17, "R" * 9 + "S" * 12, 15),
            ("Stewart-Gough platform, 6 UPS legs", 6, 14, "UPS" * 6, 6),
            ("Stewart-Gough platform, 6 SPS legs", 6, 14, "SPS" * 6, 12),
        ]
        for name, m, N, joints, published in mechanisms:
            count = dof.grubler_from_joints(m, N, joints)
            print(f"{name:38s} m = {m}, N = {N:2d}, J = {len(joints):2d}: dof = {count}")
            assert count == published, (name, count, published)
    """),
    md(r"""
        How to read three of them:

        * **Delta robot**: two platforms joined by three legs; each leg is a parallelogram
          closed chain of 5 links with 3 R and 4 S joints, so $N = 2 + 3 \cdot 5 = 17$ and
          $J = 21$. Of its 15 dof only 3 move the end-effector, which translates without turning;
          the other 12 are internal motions of the legs (a rod between two spherical joints, for
          instance, can spin about its own axis) that leave the end-effector where it is.
        * **Stewart–Gough platform with UPS legs**: the moving platform has all 6 dof of a rigid
          body, driven by the 6 prismatic joints.
        * **with SPS legs**: 12 = 6 + 6: each leg can spin about its own axis between its two
          spherical joints without moving the platform, 6 **idle** freedoms.

        ### When the count is only a lower bound

        A parallelogram linkage joins a ground link and a coupler by three equal, parallel
        cranks: $N = 5$ links and $J = 6$ revolute joints. Grübler says $3(5 - 1 - 6) + 6 = 0$, a
        rigid structure. Yet it moves with 1 dof, because for these special lengths the third
        crank's
        constraints repeat constraints that are already there: they are not independent.
    """),
    code("""
        parallelogram = dof.grubler_from_joints(3, 5, "R" * 6)
        print(f"parallelogram linkage: Grübler gives {parallelogram}; the linkage moves with 1 dof")
        assert parallelogram == 0
    """),
    md(r"""
        ## Summary

        * dof = dimension of the C-space = freedoms of the bodies minus independent constraints.
        * A rigid body has 3 dof in the plane, 6 in space, $n + n(n-1)/2$ in $n$ dimensions.
        * Grübler: $\text{dof} = m(N-1-J) + \sum_i f_i$, ground counted in $N$; exact when the
          constraints are independent, a lower bound otherwise.
    """),
    check_yourself("1.1", "1.1-degrees-of-freedom", "degrees_of_freedom.ipynb",
                   "Write Grübler's formula yourself, with input checks, and count the dof of the "
                   "mechanisms above."),
]
