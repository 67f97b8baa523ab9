"""Source of course/1.8-homogeneous-transformation-matrices.ipynb (tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.8 Homogeneous transformation matrices

        **Learning goals.** After this notebook you can

        * write a configuration (orientation and position) as a $4 \times 4$ matrix
          $T \in SE(3)$, and invert it;
        * use $T$ in its three roles: a configuration, a change of frame with subscript
          cancellation, and a displacement;
        * tell a displacement in the fixed frame ($T\,T_{sb}$) from one in the body frame
          ($T_{sb}\,T$).
    """),
    SETUP,
    md(r"""
        ## The special Euclidean group SE(3)

        A rigid body's configuration is its orientation $R \in SO(3)$ and the position
        $p \in \mathbb{R}^3$ of its frame's origin, packed into one matrix:

        $$
        T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}
          = \begin{bmatrix} r_{11} & r_{12} & r_{13} & p_1 \\ r_{21} & r_{22} & r_{23} & p_2 \\
                            r_{31} & r_{32} & r_{33} & p_3 \\ 0 & 0 & 0 & 1 \end{bmatrix},
        \qquad R \in SO(3),\ p \in \mathbb{R}^3 .
        $$

        These matrices form the **special Euclidean group** $SE(3)$. Acting on the
        homogeneous coordinates $(x, 1)$ of a point, $T$ rotates and then translates it:
        $T\begin{bmatrix} x \\ 1 \end{bmatrix} = \begin{bmatrix} Rx + p \\ 1 \end{bmatrix}$.

        **Properties.**

        * inverse: $T^{-1} = \begin{bmatrix} R^{\mathsf T} & -R^{\mathsf T}p \\ 0 & 1
          \end{bmatrix} \in SE(3)$;
        * closure: $T_1 T_2 \in SE(3)$; associativity: $(T_1T_2)T_3 = T_1(T_2T_3)$;
        * **not** commutative: in general $T_1 T_2 \ne T_2 T_1$;
        * distances and angles between points are kept.
    """),
    code("""
        R_sb = mr.rodrigues([1, 0, 0], np.pi / 2)            # 90 deg about x
        p_sb = np.array([1.0, 2.0, 0.0])                     # origin of {b} in {s}
        T_sb = mr.rp_to_transform(R_sb, p_sb)
        T_bs = mr.transform_inverse(T_sb)
        print("T_sb =\\n", T_sb)
        print("T_bs = T_sb^-1 =\\n", T_bs)
        np.testing.assert_allclose(T_bs[:3, :3], R_sb.T)
        np.testing.assert_allclose(T_bs[:3, 3], -R_sb.T @ p_sb)
        np.testing.assert_allclose(T_sb @ T_bs, np.eye(4), atol=1e-12)
    """),
    md(r"""
        ## Three uses of a transformation matrix

        **1. Representing a configuration.** $T_{sb}$ is the configuration of $\{b\}$ relative
        to $\{s\}$: $R_{sb}$ holds $\{b\}$'s axes in $\{s\}$, $p$ is $\{b\}$'s origin in $\{s\}$.
        The reverse is the inverse, $T_{bs} = T_{sb}^{-1}$.

        **2. Changing the reference frame.** Subscripts cancel as for rotations:

        $$ T_{ab} T_{bc} = T_{ac}, \qquad T_{ab}\, v_b = v_a , $$

        where $v_b$ is a point written in $\{b\}$, in homogeneous coordinates $(v_b, 1)$.
        (The library's `mr.transform_point` does the padding; `mr.transform_vector` moves a
        free vector, which the translation does not affect.)
    """),
    code("""
        T_sa = mr.rp_to_transform(mr.rodrigues([0, 0, 1], np.pi / 2), [1, 0, 0])
        T_ab = mr.transform_inverse(T_sa) @ T_sb           # T_as T_sb = T_ab
        v_b = np.array([0.0, 0.0, 1.0])                   # a point, written in {b}
        v_a = mr.transform_point(T_ab, v_b)
        v_s = mr.transform_point(T_sb, v_b)
        print("T_ab =\\n", T_ab)
        print("v_a =", v_a, " v_s =", v_s)
        np.testing.assert_allclose(T_sa @ T_ab, T_sb, atol=1e-12)          # T_sa T_ab = T_sb
        np.testing.assert_allclose(mr.transform_point(T_sa, v_a), v_s, atol=1e-12)
        np.testing.assert_allclose(v_s, [1, 1, 0], atol=1e-12)   # 1 along z_b = -y_s from p_sb
    """),
    md(r"""
        **3. Displacing a frame.** A displacement $T = (\operatorname{Rot}(\hat\omega,\theta), p)$
        is a rotation followed by a translation:
        $T = \operatorname{Trans}(p)\operatorname{Rot}(\hat\omega, \theta)$, where
        $\operatorname{Trans}(p) = \begin{bmatrix} I & p \\ 0 & 1\end{bmatrix}$ and
        $\operatorname{Rot}(\hat\omega,\theta) = \begin{bmatrix} R & 0 \\ 0 & 1\end{bmatrix}$.
        As for rotations, the side we multiply on decides in which frame $\hat\omega$ and $p$ are
        read:

        $$
        T_{sb'} = T\,T_{sb} = \operatorname{Trans}(p)\operatorname{Rot}(\hat\omega,\theta)\,T_{sb}
        \quad \text{(fixed frame)}, \qquad
        T_{sb''} = T_{sb}\,T = T_{sb}\operatorname{Trans}(p)\operatorname{Rot}(\hat\omega,\theta)
        \quad \text{(body frame)}.
        $$

        * **Fixed frame**, $T\,T_{sb}$: rotate $\{b\}$ by $\theta$ about the axis $\hat\omega$
          through the origin of $\{s\}$ (this also moves $\{b\}$'s origin), then translate it by
          $p$ written in $\{s\}$.
        * **Body frame**, $T_{sb}\,T$: translate $\{b\}$ by $p$ written in $\{b\}$, then rotate it
          by $\theta$ about $\hat\omega$ in the new body frame (its origin stays put).
    """),
    code("""
        Rot = mr.rp_to_transform(mr.rodrigues([0, 0, 1], np.pi / 2), [0, 0, 0])   # 90 deg about z
        Trans = mr.rp_to_transform(np.eye(3), [0, 0, 1])                           # p = (0, 0, 1)
        T = Trans @ Rot
        np.testing.assert_allclose(T, mr.rp_to_transform(Rot[:3, :3], [0, 0, 1]))  # (R, p)

        T_sb1 = T @ T_sb          # fixed frame
        T_sb2 = T_sb @ T          # body frame
        print("T_sb' = T T_sb =\\n", T_sb1)
        print("T_sb'' = T_sb T =\\n", T_sb2)
        np.testing.assert_allclose(T_sb1[:3, 3], [-2, 1, 1], atol=1e-12)  # Rot moved the origin
        np.testing.assert_allclose(T_sb2[:3, 3], [1, 1, 0], atol=1e-12)   # p along z_b = -y_s
        np.testing.assert_allclose(T_sb2[:3, :3], R_sb @ Rot[:3, :3], atol=1e-12)
    """),
    md(r"""
        The figure shows the four frames. $\{b'\}$ swung about the $z_s$-axis, from $(1, 2, 0)$ to
        $(-2, 1, 0)$, and rose by 1 along $z_s$; $\{b''\}$ moved 1 along its own $z_b$-axis (which
        points along $-y_s$) and turned about that same axis. The text lists every frame's origin
        and axes.
    """),
    code("""
        plotting.plot_frames({"s": np.eye(4), "b": T_sb, "b'": T_sb1, "b''": T_sb2},
                             title="fixed-frame {b'} and body-frame {b''} displacements",
                             length=0.6, styles={"s": ":", "b": "-", "b'": "--", "b''": "-."})
    """),
    md(r"""
        > **Erratum for the course notes.** The notes print the fixed-frame displacement with its
        > symbols scrambled; it reads $T_{sb'} = T\,T_{sb} =
        > \operatorname{Trans}(p)\operatorname{Rot}(\hat\omega, \theta)\,T_{sb}$, as above.

        ## Summary

        * $T = (R, p) \in SE(3)$, $T^{-1} = (R^{\mathsf T}, -R^{\mathsf T}p)$.
        * Subscripts cancel: $T_{ab}T_{bc} = T_{ac}$, $T_{ab}v_b = v_a$.
        * $T\,T_{sb}$: rotate about $\hat\omega$ in $\{s\}$, then translate by $p$ in $\{s\}$;
          $T_{sb}\,T$: translate by $p$ in $\{b\}$, then rotate about $\hat\omega$ in the new
          body frame.
    """),
    check_yourself("1.8", "1.8-homogeneous-transforms", "homogeneous_transforms.ipynb",
                   "Write the inverse of a transformation matrix yourself, without a general "
                   "matrix inverse."),
]
