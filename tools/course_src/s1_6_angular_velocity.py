"""Source of course/1.6-angular-velocities.ipynb (build with tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.6 Angular velocities

        **Learning goals.** After this notebook you can

        * write an angular velocity as $\omega = \hat\omega\dot\theta$;
        * derive $\dot R = [\omega_s] R$ and use the skew-symmetric matrix $[\omega] \in so(3)$;
        * compute the angular velocity of a moving frame in the fixed frame,
          $[\omega_s] = \dot R R^{-1}$, and in the body frame, $[\omega_b] = R^{-1}\dot R$, and
          convert between them with $\omega_b = R^{\mathsf T}\omega_s$.
    """),
    SETUP,
    md(r"""
        ## Angular velocity

        At any instant a rotating body turns about some axis through a point, with unit
        direction $\hat\omega$, at some rate $\dot\theta$. The **angular velocity** is the
        3-vector

        $$ \omega = \hat\omega\,\dot\theta . $$

        Let $R(t) = R_{sb}(t) = [\,r_1\ r_2\ r_3\,]$ be the orientation of the body frame, its
        columns the body axes in $\{s\}$, and let $\omega_s$ be the angular velocity written in
        $\{s\}$. The tip of each unit axis $r_i$ moves with velocity $\omega_s \times r_i$, so

        $$
        \dot R = \begin{bmatrix} \omega_s \times r_1 & \omega_s \times r_2 &
                                 \omega_s \times r_3 \end{bmatrix} = [\omega_s]\, R .
        $$

        ## Skew-symmetric matrices

        The cross product with a fixed vector $x$ is linear, so it is a matrix, $[x]$:

        $$
        x = \begin{bmatrix} x_1 \\ x_2 \\ x_3 \end{bmatrix}, \qquad
        [x] = \begin{bmatrix} 0 & -x_3 & x_2 \\ x_3 & 0 & -x_1 \\ -x_2 & x_1 & 0 \end{bmatrix},
        \qquad x \times y = [x]\, y, \qquad [x] = -[x]^{\mathsf T}.
        $$

        The $3 \times 3$ real skew-symmetric matrices form the set $so(3)$. Useful identities,
        for $\omega, x \in \mathbb{R}^3$ and $R \in SO(3)$:
        $[\omega]x = -[x]\omega$, $\ [\omega][x] = ([x][\omega])^{\mathsf T}$,
        $\ R[\omega]R^{\mathsf T} = [R\omega]$.
    """),
    code("""
        rng = np.random.default_rng(1)
        w, x = rng.standard_normal(3), rng.standard_normal(3)
        R = mr.exp_so3(rng.standard_normal(3))
        print("[w] =\\n", mr.skew(w))
        np.testing.assert_allclose(mr.skew(w) @ x, np.cross(w, x))          # [w] x = w x x
        np.testing.assert_allclose(mr.skew(w), -mr.skew(w).T)                # skew-symmetric
        np.testing.assert_allclose(mr.skew(w) @ x, -mr.skew(x) @ w)
        np.testing.assert_allclose(R @ mr.skew(w) @ R.T, mr.skew(R @ w), atol=1e-12)
        np.testing.assert_allclose(mr.unskew(mr.skew(w)), w)
        print("all four identities hold")
    """),
    md(r"""
        ## Spatial and body angular velocity

        From $\dot R = [\omega_s] R$, multiplying by $R^{-1} = R^{\mathsf T}$ on the right gives
        the angular velocity in the fixed frame. The same angular velocity written in the body
        frame is $\omega_b = R_{bs}\,\omega_s = R_{sb}^{\mathsf T}\,\omega_s$ (subscript
        cancellation), and with $R^{\mathsf T}[\omega_s]R = [R^{\mathsf T}\omega_s]$:

        $$
        [\omega_s] = \dot R R^{-1} = \dot R R^{\mathsf T}, \qquad
        [\omega_b] = R^{-1}\dot R = R^{\mathsf T}\dot R, \qquad
        \omega_b = R^{\mathsf T}\omega_s, \quad \omega_s = R\,\omega_b .
        $$

        $\omega_s$ and $\omega_b$ are one physical angular velocity, written in two frames:
        $\omega_s$ does not depend on where the body frame is attached, and $\omega_b$ does not
        depend on the choice of the fixed frame.

        > **Erratum for the course notes.** The summary table of the notes prints
        > $R^{-1}\dot R = [\omega_h]$; the subscript is $b$: $R^{-1}\dot R = [\omega_b]$.

        **Worked example.** A frame spins about the fixed $z_s$-axis at 2 rad/s from a starting
        orientation $R_0$: $R(t) = \operatorname{Rot}(\hat z, 2t)\,R_0$. Then $\omega_s = (0, 0, 2)$.
        In the body frame the same angular velocity reads $\omega_b = R^{\mathsf T}\omega_s$:
        other numbers for the same spin, because the body's axes are tilted by $R_0$. The
        library's `mr.spatial_angular_velocity(R, R_dot)` and `mr.body_angular_velocity(R, R_dot)`
        take $R$ and $\dot R$; here $\dot R$ comes from a central difference.
    """),
    code("""
        R0 = mr.exp_so3([0.6, 0.3, 0.0])                 # a tilted starting orientation
        def R_of(t):
            return mr.rodrigues([0, 0, 1], 2 * t) @ R0

        t, h = 0.4, 1e-6
        R = R_of(t)
        R_dot = (R_of(t + h) - R_of(t - h)) / (2 * h)
        omega_s = mr.spatial_angular_velocity(R, R_dot)
        omega_b = mr.body_angular_velocity(R, R_dot)
        print("omega_s =", omega_s)
        print("omega_b =", omega_b)
        np.testing.assert_allclose(omega_s, [0, 0, 2], atol=1e-6)
        np.testing.assert_allclose(omega_b, R.T @ omega_s, atol=1e-6)      # omega_b = R^T omega_s
        np.testing.assert_allclose(R_dot, mr.skew(omega_s) @ R, atol=1e-6)  # R_dot = [omega_s] R
    """),
    md(r"""
        The figure shows the frame at $t = 0$ and after it has turned $0.8$ rad about the fixed
        axis $\hat\omega_s = \hat z$: the rotation is applied on the left, $R(t) =
        \operatorname{Rot}(\hat z, 2t) R_0$, so the axis is read in $\{s\}$.
    """),
    code("""
        plotting.plot_rotation([0, 0, 1], 0.8, R_start=R0)
    """),
    md(r"""
        **A spinning, precessing body.** Now let the body spin about its own $x_b$-axis at
        3 rad/s while the whole turns about $z_s$ at 2 rad/s, like a tilted spinning top:
        $R(t) = \operatorname{Rot}(\hat z, 2t)\, R_0 \operatorname{Rot}(\hat x, 3t)$. The two
        rates add, each written in the same frame: in $\{s\}$,
        $\omega_s = (0, 0, 2) + \operatorname{Rot}(\hat z, 2t) R_0\, (3, 0, 0)$, which turns
        with time, as does $\omega_b = R^{\mathsf T}\omega_s$.
    """),
    code("""
        def R_top(t):
            return mr.rodrigues([0, 0, 1], 2 * t) @ R0 @ mr.rodrigues([1, 0, 0], 3 * t)

        for t in (0.0, 0.5):
            R = R_top(t)
            R_dot = (R_top(t + h) - R_top(t - h)) / (2 * h)
            w_s = mr.spatial_angular_velocity(R, R_dot)
            w_b = mr.body_angular_velocity(R, R_dot)
            print(f"t = {t}: omega_s = {w_s.round(4)}, omega_b = {w_b.round(4)}")
            expected_s = np.array([0, 0, 2]) + mr.rodrigues([0, 0, 1], 2 * t) @ R0 @ [3, 0, 0]
            np.testing.assert_allclose(w_s, expected_s, atol=1e-6)
            np.testing.assert_allclose(w_b, R.T @ w_s, atol=1e-6)
    """),
    md(r"""
        ## Summary

        * $\omega = \hat\omega\dot\theta$; $\dot R = [\omega_s]R$, with $[\,\cdot\,]$ the
          skew-symmetric (cross-product) matrix in $so(3)$.
        * $[\omega_s] = \dot R R^{\mathsf T}$ (fixed frame), $[\omega_b] = R^{\mathsf T}\dot R$
          (body frame), $\omega_b = R^{\mathsf T}\omega_s$.
    """),
    check_yourself("1.6", "1.6-angular-velocity", "angular_velocity.ipynb",
                   "Write the skew-symmetric matrix [omega] and the spatial angular velocity "
                   "omega_s from R and R_dot yourself."),
]
