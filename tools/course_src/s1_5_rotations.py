"""Source of course/1.5-rotation-matrices.ipynb (build with tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.5 Rotation matrices

        **Learning goals.** After this notebook you can

        * state what makes a $3 \times 3$ matrix a rotation matrix, a member of $SO(3)$;
        * use the group properties: inverse = transpose, closure, associativity, but no
          commutativity;
        * use a rotation matrix in its three roles: to represent an orientation, to change the
          frame a vector is written in (with subscript cancellation), and to rotate a frame;
        * tell rotating about an axis of the fixed frame (premultiply) from rotating about an
          axis of the body frame (postmultiply).
    """),
    SETUP,
    md(r"""
        ## The special orthogonal group SO(3)

        Write the unit axes of a body frame $\{b\}$ in the coordinates of a fixed frame $\{s\}$
        and put them side by side as columns:

        $$
        R_{sb} = \begin{bmatrix} \hat x_b & \hat y_b & \hat z_b \end{bmatrix}
               = \begin{bmatrix} r_{11} & r_{12} & r_{13} \\ r_{21} & r_{22} & r_{23} \\
                                 r_{31} & r_{32} & r_{33} \end{bmatrix}.
        $$

        The columns are unit vectors and mutually orthogonal (6 independent conditions on 9
        numbers, leaving 3 dof for an orientation), which is $R^{\mathsf T} R = I$. A
        right-handed frame also has $\hat z_b = \hat x_b \times \hat y_b$, which is
        $\det R = +1$; $\det R = -1$ would be a mirror image. So

        $$
        SO(3) = \{\, R \in \mathbb{R}^{3 \times 3} : R^{\mathsf T} R = I,\ \det R = 1 \,\}.
        $$

        **Properties.** For $R, R_1, R_2, R_3 \in SO(3)$ and $x \in \mathbb{R}^3$:

        * inverse: $R^{-1} = R^{\mathsf T} \in SO(3)$;
        * closure: $R_1 R_2 \in SO(3)$;
        * associativity: $(R_1 R_2) R_3 = R_1 (R_2 R_3)$;
        * **not** commutative: in general $R_1 R_2 \ne R_2 R_1$;
        * lengths (and angles) are kept: $\|R x\| = \|x\|$.
    """),
    code("""
        R1 = mr.rodrigues([0, 0, 1], np.pi / 2)     # 90 deg about z
        R2 = mr.rodrigues([1, 0, 0], np.pi / 2)     # 90 deg about x
        x = np.array([1.0, 2.0, 3.0])
        print("R1 in SO(3):", mr.is_rotation(R1), "  det =", round(np.linalg.det(R1), 12))
        print("R1^-1 == R1^T:", np.allclose(mr.rotation_inverse(R1), R1.T))
        print("R1 R2 in SO(3):", mr.is_rotation(R1 @ R2))
        print("R1 R2 == R2 R1:", np.allclose(R1 @ R2, R2 @ R1))
        print("|x| =", np.linalg.norm(x), " |R1 x| =", np.linalg.norm(R1 @ x))
        assert mr.is_rotation(R1 @ R2) and not np.allclose(R1 @ R2, R2 @ R1)
        np.testing.assert_allclose(np.linalg.norm(R1 @ x), np.linalg.norm(x))
        assert not mr.is_rotation(np.diag([1.0, 1.0, -1.0]))   # a reflection
    """),
    md(r"""
        Measured or rounded matrices drift out of $SO(3)$. `mr.project_to_so3` returns the
        nearest rotation matrix, and `mr.distance_to_so3` says how far a matrix is from the group.
    """),
    code("""
        noisy = R1 + 0.02 * np.random.default_rng(0).standard_normal((3, 3))
        fixed = mr.project_to_so3(noisy)
        print(f"distance to SO(3): noisy {mr.distance_to_so3(noisy):.3f}, "
              f"projected {mr.distance_to_so3(fixed):.1e}")
        assert mr.is_rotation(fixed) and not mr.is_rotation(noisy)
    """),
    md(r"""
        ## Three uses of a rotation matrix

        **1. Representing an orientation.** $R_{sb}$ is the orientation of $\{b\}$ relative to
        $\{s\}$: its columns are $\{b\}$'s axes written in $\{s\}$. The orientation of $\{s\}$
        relative to $\{b\}$ is $R_{bs} = R_{sb}^{-1} = R_{sb}^{\mathsf T}$.

        **2. Changing the reference frame.** With the names of the frames in the subscripts, a
        product is valid when the inner subscripts match, and they cancel:

        $$
        R_{ab} R_{bc} = R_{ac}, \qquad R_{ab}\, p_b = p_a ,
        $$

        where $p_b$ is a vector written in $\{b\}$ and $p_a$ the same vector written in $\{a\}$.
        So $R_{sb}$ takes coordinates in $\{b\}$ to coordinates in $\{s\}$ ($R_{sb}\,p_b = p_s$);
        $R_{bs} = R_{sb}^{\mathsf T}$ goes the other way.

        **3. Rotating a vector or a frame.** $R = \operatorname{Rot}(\hat\omega, \theta)$ is the
        operation "rotate by $\theta$ about the unit axis $\hat\omega$" (its formula comes in
        section 1.7). Where the axis is read depends on the side we multiply on:

        $$
        R_{sb'} = R\, R_{sb}: \ \text{rotate about } \hat\omega \text{ read in the fixed frame } \{s\};
        \qquad
        R_{sb''} = R_{sb}\, R: \ \text{rotate about } \hat\omega \text{ read in the body frame } \{b\}.
        $$
    """),
    code("""
        R_sa = mr.rodrigues([0, 0, 1], np.pi / 2)
        R_sb = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]], dtype=float)
        R_ab = mr.rotation_inverse(R_sa) @ R_sb          # R_as R_sb = R_ab
        p_b = np.array([1.0, 0.0, 0.0])                  # the x-axis of {b}, written in {b}
        p_s = R_sb @ p_b                                 # ... and written in {s}
        print("R_ab =\\n", R_ab)
        print("p_s = R_sb p_b =", p_s)
        np.testing.assert_allclose(R_sa @ R_ab, R_sb)    # R_sa R_ab = R_sb
        np.testing.assert_allclose(p_s, R_sb[:, 0])      # the first column of R_sb
        np.testing.assert_allclose(R_sa @ (R_ab @ p_b), p_s)
    """),
    md(r"""
        ## Fixed-frame and body-frame rotations

        Rotate the frame $\{b\}$ above by $90^\circ$ about $\hat\omega = \hat z$. Premultiplying
        turns it about the $z$-axis of $\{s\}$; postmultiplying turns it about its own $z_b$-axis,
        which here points along $x_s$. The figure draws the frames apart so that they do not
        overlap: only their orientations matter.
    """),
    code("""
        R = mr.rodrigues([0, 0, 1], np.pi / 2)
        R_sb1 = R @ R_sb          # about z of {s}
        R_sb2 = R_sb @ R          # about z of {b}
        print("R_sb' = R R_sb =\\n", R_sb1)
        print("R_sb'' = R_sb R =\\n", R_sb2)
        np.testing.assert_allclose(R_sb1, [[-1, 0, 0], [0, 0, 1], [0, 1, 0]], atol=1e-12)
        np.testing.assert_allclose(R_sb2, [[0, 0, 1], [0, -1, 0], [1, 0, 0]], atol=1e-12)
    """),
    code("""
        frames = {"s": mr.rp_to_transform(np.eye(3), [0, 0, 0]),
                  "b": mr.rp_to_transform(R_sb, [0, 2.5, 0]),
                  "b'": mr.rp_to_transform(R_sb1, [2.5, 0, 0]),
                  "b''": mr.rp_to_transform(R_sb2, [2.5, 2.5, 0])}
        plotting.plot_frames(frames, title="{b'}: about z_s,  {b''}: about z_b",
                             styles={"s": ":", "b": "-", "b'": "--", "b''": "-."})
    """),
    md(r"""
        ## Rotate a frame yourself

        The slider turns a frame, starting aligned with $\{s\}$, about a fixed axis
        $\hat\omega$ by $\theta$. The static figure shows $\theta = 30^\circ$; with a live kernel,
        moving the slider redraws it below. The text gives the rotation matrix and the new axes in
        numbers. Try $\theta = \pm 180^\circ$: both give the same frame.
    """),
    code("""
        plotting.interactive_rotation(omega_hat=[0, 0, 1], theta=np.radians(30))
    """),
    md(r"""
        ## Summary

        * $SO(3)$: $R^{\mathsf T}R = I$, $\det R = 1$; $R^{-1} = R^{\mathsf T}$; products stay in
          $SO(3)$ but do not commute.
        * $R_{sb}$ holds $\{b\}$'s axes in $\{s\}$; subscripts cancel: $R_{ab}R_{bc} = R_{ac}$,
          $R_{ab}p_b = p_a$.
        * $R\,R_{sb}$ rotates about an axis of the fixed frame, $R_{sb}\,R$ about an axis of the
          body frame.
    """),
    check_yourself("1.5", "1.5-rotation-matrices", "rotation_matrices.ipynb",
                   "Write the test for membership in SO(3) yourself, tolerances included."),
]
