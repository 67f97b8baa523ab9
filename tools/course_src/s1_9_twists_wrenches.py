"""Source of course/1.9-twists-and-wrenches.ipynb (build with tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.9 Twists, screws and wrenches

        **Learning goals.** After this notebook you can

        * write a rigid body's velocity as a twist $\mathcal V = (\omega, v)$, in the body frame
          ($[\mathcal V_b] = T^{-1}\dot T$) and in the fixed frame ($[\mathcal V_s] = \dot T T^{-1}$);
        * change a twist's frame with the adjoint, $\mathcal V_a = [\mathrm{Ad}_{T_{ab}}]\mathcal V_b$;
        * describe a motion along a screw axis $\{q, \hat s, h\}$ by $\mathcal S$ and
          $e^{[\mathcal S]\theta}$;
        * write forces and moments as a wrench $\mathcal F = (m, f)$, change its frame with
          $[\mathrm{Ad}]^{\mathsf T}$, and use that power $\mathcal V^{\mathsf T}\mathcal F$ does
          not depend on the frame.
    """),
    SETUP,
    md(r"""
        ## Twists

        Every rigid-body velocity, an angular and a linear part together, is an instantaneous
        motion about some screw axis (Chasles–Mozzi). Collect the two parts in one 6-vector, the
        **twist** $\mathcal V = (\omega, v)$, and its $4 \times 4$ matrix form

        $$
        [\mathcal V] = \begin{bmatrix} [\omega] & v \\ 0 & 0 \end{bmatrix} \in se(3).
        $$

        For a moving frame $T = T_{sb}(t) = (R, p)$ the analogues of $R^{-1}\dot R = [\omega_b]$
        and $\dot R R^{-1} = [\omega_s]$ are

        $$
        T^{-1}\dot T = [\mathcal V_b] = \begin{bmatrix} [\omega_b] & v_b \\ 0 & 0 \end{bmatrix},
        \qquad
        \dot T\, T^{-1} = [\mathcal V_s] = \begin{bmatrix} [\omega_s] & v_s \\ 0 & 0 \end{bmatrix}.
        $$

        * **Body twist** $\mathcal V_b$: $\omega_b$ is the angular velocity in $\{b\}$, and
          $v_b = R^{\mathsf T}\dot p$ is the linear velocity of $\{b\}$'s origin, written in
          $\{b\}$.
        * **Spatial twist** $\mathcal V_s$: $\omega_s$ is the angular velocity in $\{s\}$, and
          $v_s = \dot p - \omega_s \times p$ is the velocity of the point of the (imagined,
          extended) body that is passing through the origin of $\{s\}$, written in $\{s\}$. It is
          **not** $\dot p$.

        > **Erratum for the course notes.** The notes print $[\mathcal V_s] = T T^{-1}$, which would
        > be the identity: the spatial twist is $[\mathcal V_s] = \dot T\,T^{-1}$.

        ## Changing the frame of a twist: the adjoint

        The $6 \times 6$ **adjoint representation** of $T = (R, p)$ is

        $$
        [\mathrm{Ad}_T] = \begin{bmatrix} R & 0 \\ [p]R & R \end{bmatrix} \in \mathbb{R}^{6 \times 6},
        \qquad \mathcal V_a = [\mathrm{Ad}_{T_{ab}}]\,\mathcal V_b ,
        $$

        with $[\mathrm{Ad}_T]^{-1} = [\mathrm{Ad}_{T^{-1}}]$ and
        $[\mathrm{Ad}_{T_1}][\mathrm{Ad}_{T_2}] = [\mathrm{Ad}_{T_1T_2}]$. In particular
        $\mathcal V_s = [\mathrm{Ad}_{T_{sb}}]\mathcal V_b$.
    """),
    md(r"""
        ## Worked example: the car

        A car drives on a circle, seen from above. Its body frame $\{b\}$ is at
        $T_{sb} = \begin{bmatrix} -1 & 0 & 0 & 4 \\ 0 & 1 & 0 & 0.4 \\ 0 & 0 & -1 & 0 \\
        0 & 0 & 0 & 1 \end{bmatrix}$, it turns at $\omega_s = (0, 0, 2)$ rad/s about the point
        $r_s = (2, -1, 0)$. The linear part of the spatial twist is the velocity of the body point
        at the origin of $\{s\}$: $v_s = \omega_s \times (0 - r_s) = r_s \times \omega_s$. The
        published answers are $\mathcal V_s = (0, 0, 2, -2, -4, 0)$ and
        $\mathcal V_b = (0, 0, -2, 2.8, 4, 0)$.
    """),
    code("""
        T_sb = np.array([[-1, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]], dtype=float)
        omega_s = np.array([0.0, 0.0, 2.0])
        r_s = np.array([2.0, -1.0, 0.0])
        V_s = np.concatenate([omega_s, np.cross(r_s, omega_s)])
        T_bs = mr.transform_inverse(T_sb)
        V_b = mr.change_twist_frame(T_bs, V_s)           # V_b = [Ad_T_bs] V_s
        print("V_s =", V_s)
        print("V_b =", V_b)
        np.testing.assert_allclose(V_s, [0, 0, 2, -2, -4, 0])
        np.testing.assert_allclose(V_b, [0, 0, -2, 2.8, 4, 0], atol=1e-12)
        np.testing.assert_allclose(mr.adjoint(T_sb) @ V_b, V_s, atol=1e-12)  # V_s = [Ad_T_sb] V_b
    """),
    md(r"""
        The same twists from the motion itself: the car's $\dot T = [\mathcal V_s]\,T$, and
        `mr.spatial_twist` / `mr.body_twist` recover $\mathcal V_s = \dot T T^{-1}$ and
        $\mathcal V_b = T^{-1}\dot T$. The adjoint identities hold too.
    """),
    code("""
        T_dot = mr.twist_to_se3(V_s) @ T_sb
        np.testing.assert_allclose(mr.spatial_twist(T_sb, T_dot), V_s, atol=1e-12)
        np.testing.assert_allclose(mr.body_twist(T_sb, T_dot), V_b, atol=1e-12)
        T_other = mr.exp_se3([0.1, -0.2, 0.3, 1.0, 0.0, -1.0])
        np.testing.assert_allclose(np.linalg.inv(mr.adjoint(T_sb)), mr.adjoint(T_bs), atol=1e-12)
        np.testing.assert_allclose(mr.adjoint(T_sb) @ mr.adjoint(T_other),
                                   mr.adjoint(T_sb @ T_other), atol=1e-12)
        print("T_dot T^-1 and T^-1 T_dot give V_s and V_b; the adjoint identities hold")
    """),
    md(r"""
        ## Screw axes

        A **screw axis** $\{q, \hat s, h\}$ is a line through the point $q$ with unit direction
        $\hat s$ and a **pitch** $h$, the ratio of linear to angular speed along it. Moving along
        it at rate $\dot\theta$ means turning about the line at $\dot\theta$ while sliding along it
        at $h\dot\theta$. The twist is $\mathcal V = \mathcal S\dot\theta$, with the unit screw
        axis

        $$
        \mathcal S = \begin{bmatrix} \mathcal S_\omega \\ \mathcal S_v \end{bmatrix}
        = \begin{bmatrix} \text{angular velocity when } \dot\theta = 1 \\
                          \text{linear velocity of the origin when } \dot\theta = 1 \end{bmatrix}
        = \begin{bmatrix} \hat s \\ -\hat s \times q + h\hat s \end{bmatrix}
        \quad (h \text{ finite}, \ \|\mathcal S_\omega\| = 1),
        $$

        and $\mathcal S = (0, \hat s)$ for an infinite pitch, a pure translation
        ($\mathcal S_\omega = 0$, $\|\mathcal S_v\| = 1$, $\dot\theta$ is then a linear speed).
        $\mathcal S$ written in $\{b\}$ gives body twists $\mathcal V_b = \mathcal S\dot\theta$, in
        $\{s\}$ spatial twists.

        The car's spatial twist is a pure rotation ($h = 0$) at $\dot\theta = 2$ about the
        vertical line through $r_s$: `mr.screw_axis_angle` splits $\mathcal V_s$ into
        $\mathcal S$ and $\dot\theta$, and $q = \hat s \times \mathcal S_v$ recovers the point.
    """),
    code("""
        S_car, theta_dot = mr.screw_axis_angle(V_s)
        s_hat, S_v = S_car[:3], S_car[3:]
        pitch = s_hat @ S_v
        q_car = np.cross(s_hat, S_v)          # the point of the axis closest to the origin
        print(f"S = {S_car}, theta_dot = {theta_dot}, pitch h = {pitch}, axis through q = {q_car}")
        np.testing.assert_allclose(S_car, [0, 0, 1, -1, -2, 0])
        np.testing.assert_allclose([theta_dot, pitch], [2, 0], atol=1e-12)
        np.testing.assert_allclose(q_car, r_s)
    """),
    md(r"""
        **The published screw.** The axis through $q = (3, 0, 0)$ along $\hat s = (0, 0, 1)$
        with pitch $h = 2$ is $\mathcal S = (0, 0, 1, 0, -3, 2)$.
    """),
    code("""
        S = mr.screw_axis([3, 0, 0], [0, 0, 1], 2)
        print("S =", S)
        np.testing.assert_allclose(S, [0, 0, 1, 0, -3, 2])
        np.testing.assert_allclose(mr.screw_axis([0, 0, 0], [1, 0, 0], np.inf), [0, 0, 0, 1, 0, 0])
    """),
    md(r"""
        ## Motion along a screw: $e^{[\mathcal S]\theta}$

        Following $\mathcal S$ for a distance $\theta$ from the identity gives the matrix
        exponential of $[\mathcal S]\theta \in se(3)$:

        $$
        e^{[\mathcal S]\theta} = \begin{bmatrix} I & \mathcal S_v\theta \\ 0 & 1 \end{bmatrix}
        \ \ (\mathcal S_\omega = 0,\ \|\mathcal S_v\| = 1), \qquad
        e^{[\mathcal S]\theta} = \begin{bmatrix} e^{[\mathcal S_\omega]\theta} &
          \big(I\theta + (1 - \cos\theta)[\mathcal S_\omega] + (\theta - \sin\theta)
          [\mathcal S_\omega]^2\big)\mathcal S_v \\ 0 & 1 \end{bmatrix}
        \ \ (\|\mathcal S_\omega\| = 1).
        $$

        Every $T \in SE(3)$ is reached this way; the inverse is the logarithm
        $\log: T \to [\mathcal S]\theta$. Where $\mathcal S$ is written decides the side:

        $$
        T_{sb'} = e^{[\mathcal S_s]\theta}\,T_{sb} \ \ (\mathcal S \text{ in } \{s\}), \qquad
        T_{sb'} = T_{sb}\,e^{[\mathcal S_b]\theta} \ \ (\mathcal S \text{ in } \{b\}),
        \qquad \mathcal S_b = [\mathrm{Ad}_{T_{bs}}]\mathcal S_s .
        $$

        Move a frame along the published screw: after a quarter turn its origin has swung
        about the axis $x = 3$, $y = 0$ and risen by $h\theta = \pi$.
    """),
    code("""
        theta = np.pi / 2
        T = mr.screw_exp(S, theta)
        print("e^[S] theta =\\n", T)
        np.testing.assert_allclose(T[:3, 3], [3, -3, np.pi], atol=1e-12)
        np.testing.assert_allclose(mr.log_se3(T), S * theta, atol=1e-12)            # log undoes exp
        S_b = mr.change_twist_frame(T_bs, S)                                      # S in {b}
        np.testing.assert_allclose(mr.screw_exp(S, theta) @ T_sb,
                                   T_sb @ mr.screw_exp(S_b, theta), atol=1e-12)   # same motion
    """),
    md(r"""
        **Move along the screw yourself.** The slider sets $\theta$ from $0$ to $2\pi$. The figure
        shows the screw axis (dashed), the start frame, the moved frame and the helix traced by
        the origin; the text gives $\mathcal S$ and the moved frame in numbers. The static figure
        is $\theta = \pi/2$.
    """),
    code("""
        plotting.interactive_screw(q=[3, 0, 0], s_hat=[0, 0, 1], h=2, theta=np.pi / 2)
    """),
    md(r"""
        ## Wrenches

        A force $f_a$ acting at the point $r_a$ (both written in $\{a\}$) creates the moment
        $m_a = r_a \times f_a$. Moment and force together form the **wrench**

        $$ \mathcal F_a = \begin{bmatrix} m_a \\ f_a \end{bmatrix} \in \mathbb{R}^6 . $$

        The power of a twist acting against a wrench, $\mathcal V^{\mathsf T}\mathcal F$, is a
        physical quantity and cannot depend on the frame: $\mathcal V_b^{\mathsf T}\mathcal F_b =
        \mathcal V_a^{\mathsf T}\mathcal F_a = ([\mathrm{Ad}_{T_{ab}}]\mathcal V_b)^{\mathsf T}
        \mathcal F_a$ for every $\mathcal V_b$, hence

        $$
        \mathcal F_b = [\mathrm{Ad}_{T_{ab}}]^{\mathsf T}\,\mathcal F_a , \qquad
        \mathcal F_a = [\mathrm{Ad}_{T_{ba}}]^{\mathsf T}\,\mathcal F_b .
        $$

        Note the subscripts: the transpose of the adjoint of $T_{ab}$ takes a wrench from $\{a\}$
        to $\{b\}$, the opposite direction to the twist rule.

        ## Worked example: a hand holding an apple

        A robot hand (0.5 kg, frame $\{h\}$ at its centre of mass) holds an apple (0.1 kg,
        frame $\{a\}$ at its centre of mass), $g = 10\ \mathrm{m/s^2}$. In their own frames
        gravity gives $\mathcal F_h = (0, 0, 0, 0, -5, 0)$ and $\mathcal F_a = (0, 0, 0, 0, 0, 1)$
        (the apple frame's $z$-axis points down). What wrench does a force-torque sensor at the
        wrist, frame $\{f\}$, feel? With the published $T_{hf}$ and $T_{af}$:
        $\mathcal F_f = [\mathrm{Ad}_{T_{hf}}]^{\mathsf T}\mathcal F_h +
        [\mathrm{Ad}_{T_{af}}]^{\mathsf T}\mathcal F_a = (0, 0, -0.75, 0, -6, 0)$.
    """),
    code("""
        F_h = np.array([0, 0, 0, 0, -5, 0], dtype=float)
        F_a = np.array([0, 0, 0, 0, 0, 1], dtype=float)
        T_hf = np.array([[1, 0, 0, -0.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)
        T_af = np.array([[1, 0, 0, -0.25], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]], dtype=float)
        F_f = mr.change_wrench_frame(T_hf, F_h) + mr.change_wrench_frame(T_af, F_a)
        print("F_f =", F_f)
        np.testing.assert_allclose(F_f, [0, 0, -0.75, 0, -6, 0], atol=1e-12)
        np.testing.assert_allclose(mr.adjoint(T_hf).T @ F_h + mr.adjoint(T_af).T @ F_a, F_f)
    """),
    md(r"""
        The course notes work the same example with symbols: a mass $\mathfrak m$ at distance $L$
        along $x$, $\mathcal F_a = (0, 0, 0, 0, -\mathfrak m g, 0)$ and $T_{af}$ a translation by
        $-L$ along $x$, which gives $\mathcal F_f = (0, 0, -\mathfrak m gL, 0, -\mathfrak m g, 0)$.
        With $\mathfrak m = 0.1$, $g = 10$, $L = 0.25$ and a force $f = (0, -\mathfrak m g, 0)$
        at the point $r = (L, 0, 0)$ of $\{f\}$ (`mr.wrench_from_force`), both ways agree.
    """),
    code("""
        m, g, L = 0.1, 10.0, 0.25
        F_a_sym = np.array([0, 0, 0, 0, -m * g, 0])
        T_af_sym = mr.rp_to_transform(np.eye(3), [-L, 0, 0])
        F_f_sym = mr.change_wrench_frame(T_af_sym, F_a_sym)
        print("F_f =", F_f_sym)
        np.testing.assert_allclose(F_f_sym, [0, 0, -m * g * L, 0, -m * g, 0], atol=1e-12)
        np.testing.assert_allclose(mr.wrench_from_force([0, -m * g, 0], [L, 0, 0]), F_f_sym,
                                   atol=1e-12)
    """),
    md(r"""
        **Power is frame-independent.** Take any twist of the hand, written in $\{f\}$; write it
        and the hand's wrench in $\{h\}$; the power is the same number.
    """),
    code("""
        V_f = np.random.default_rng(3).standard_normal(6)
        V_h = mr.change_twist_frame(T_hf, V_f)              # V_h = [Ad_T_hf] V_f
        P_h = mr.power(V_h, F_h)
        P_f = mr.power(V_f, mr.change_wrench_frame(T_hf, F_h))
        print(f"power in {{h}}: {P_h:.6f} W, in {{f}}: {P_f:.6f} W")
        np.testing.assert_allclose(P_h, P_f)
    """),
    md(r"""
        ## Summary

        * Twist $\mathcal V = (\omega, v)$: $[\mathcal V_b] = T^{-1}\dot T$,
          $[\mathcal V_s] = \dot T T^{-1}$, $\mathcal V_a = [\mathrm{Ad}_{T_{ab}}]\mathcal V_b$.
        * Screw axis $\mathcal S = (\hat s, -\hat s \times q + h\hat s)$ (or $(0, \hat s)$ for
          $h = \infty$), $\mathcal V = \mathcal S\dot\theta$; motion
          $T_{sb'} = e^{[\mathcal S_s]\theta}T_{sb} = T_{sb}e^{[\mathcal S_b]\theta}$.
        * Wrench $\mathcal F = (m, f)$, $m = r \times f$;
          $\mathcal F_b = [\mathrm{Ad}_{T_{ab}}]^{\mathsf T}\mathcal F_a$; power
          $\mathcal V^{\mathsf T}\mathcal F$ is the same in every frame.
    """),
    check_yourself("1.9", "1.9-twists-and-wrenches", "twists_and_wrenches.ipynb",
                   "Write the screw axis of {q, s_hat, h}, the adjoint, the exponential of a "
                   "screw motion and the change of frame of a wrench yourself, and reproduce "
                   "the apple example."),
]
