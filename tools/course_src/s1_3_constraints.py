"""Source of course/1.3-holonomic-constraints.ipynb (build with tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.3 Holonomic and nonholonomic constraints

        **Learning goals.** After this notebook you can

        * write the loop-closure equations $g(\theta) = 0$ of a closed chain and read off the
          dimension $n - k$ of its C-space;
        * differentiate them into a **Pfaffian constraint** $A(\theta)\dot\theta = 0$;
        * tell a holonomic constraint (on configurations) from a nonholonomic one (on velocities
          only, not integrable), with the rolling coin as the example.
    """),
    SETUP,
    code("""
        from modernrobotics_lib import constraints
    """),
    md(r"""
        ## Closed chains: configurations on a surface

        Describe a robot by $n$ coordinates $\theta = (\theta_1, \ldots, \theta_n)$ that are not
        all free: a closed chain must close. Write the closure as $k$ equations

        $$
        g(\theta) = \begin{bmatrix} g_1(\theta_1, \ldots, \theta_n) \\ \vdots \\
                    g_k(\theta_1, \ldots, \theta_n) \end{bmatrix} = 0 .
        $$

        If the $k$ equations are independent, the C-space is an $(n-k)$-dimensional surface in
        the $n$-dimensional space of the coordinates (an implicit representation, section 1.2).
        Constraints of this kind, on the configuration itself, are **holonomic**: they lower the
        dimension of the C-space.

        **The four-bar linkage.** Put joint 1 at the origin, let link $i$ have length $L_i$, let
        $\theta_i$ be the turn at joint $i$ and $\phi_i = \theta_1 + \cdots + \theta_i$ the
        direction of link $i$. Going once around the loop returns to the start point and to the
        start direction:

        $$
        g(\theta) = \begin{bmatrix}
          L_1\cos\phi_1 + L_2\cos\phi_2 + L_3\cos\phi_3 + L_4\cos\phi_4 \\
          L_1\sin\phi_1 + L_2\sin\phi_2 + L_3\sin\phi_3 + L_4\sin\phi_4 \\
          \theta_1 + \theta_2 + \theta_3 + \theta_4 - 2\pi
        \end{bmatrix} = 0 .
        $$

        Here $n = 4$ and $k = 3$: the C-space is a **curve**, as Grübler's count of 1 dof said
        (section 1.1). For every crank angle $\theta_1$ that can be assembled there are two
        closed configurations, the two branches in the figure.
    """),
    code("""
        lengths = (1.0, 2.0, 2.0, 2.5)      # crank, coupler, rocker, ground
        plotting.plot_four_bar_cspace(lengths, theta1=1.0)
    """),
    md(r"""
        With these lengths the shortest link, the crank, turns all the way round (the linkage is
        a *Grashof crank-rocker*: shortest plus longest $\le$ the sum of the other two), and the
        two branches are two separate closed curves. Make the crank the longest link instead and
        it can only rock between two limit angles, where the coupler and the rocker line up
        ($d = L_2 + L_3$ for the distance $d$ from joint 2 to joint 4). At a limit the two
        assemblies coincide, so the branches join there into a single closed curve.
    """),
    code("""
        long_crank = (3.0, 2.0, 2.0, 2.5)
        L1, L2, L3, L4 = long_crank
        # d^2 = L1^2 + L4^2 + 2 L1 L4 cos(theta1) reaches (L2 + L3)^2 at the limit angle
        limit = np.arccos(((L2 + L3) ** 2 - L1 ** 2 - L4 ** 2) / (2 * L1 * L4))
        inside = limit + 1e-9
        branch_1 = constraints.four_bar_configuration(inside, long_crank, branch=1)
        branch_2 = constraints.four_bar_configuration(inside, long_crank, branch=-1)
        print(f"the crank rocks between {limit:.4f} and {2 * np.pi - limit:.4f} rad")
        print("at the limit, branch 1: ", branch_1)
        print("              branch -1:", branch_2)
        np.testing.assert_allclose(branch_1, branch_2, atol=1e-3)
        try:
            constraints.four_bar_configuration(limit - 0.1, long_crank)
        except ValueError as err:
            print("beyond the limit:", str(err)[:60], "...")
        else:
            raise AssertionError("the linkage should not close beyond its limit angle")
    """),
    md(r"""
        The library closes the loop for a given crank angle with
        `constraints.four_bar_configuration`; `constraints.four_bar_loop` evaluates $g$.
    """),
    code("""
        theta = constraints.four_bar_configuration(1.0, lengths)
        g = constraints.four_bar_loop(theta, lengths)
        print("closed configuration theta =", theta)
        print("g(theta) =", g)
        np.testing.assert_allclose(g, 0.0, atol=1e-12)
    """),
    md(r"""
        ## Velocities: the Pfaffian form

        While the linkage moves, $g(\theta(t)) = 0$ at all times, so its time derivative is zero
        too. By the chain rule, row $i$ is
        $\frac{\partial g_i}{\partial\theta_1}\dot\theta_1 + \cdots +
         \frac{\partial g_i}{\partial\theta_n}\dot\theta_n = 0$, that is

        $$
        \underbrace{\begin{bmatrix}
          \dfrac{\partial g_1}{\partial \theta_1}(\theta) & \cdots &
          \dfrac{\partial g_1}{\partial \theta_n}(\theta) \\
          \vdots & \ddots & \vdots \\
          \dfrac{\partial g_k}{\partial \theta_1}(\theta) & \cdots &
          \dfrac{\partial g_k}{\partial \theta_n}(\theta)
        \end{bmatrix}}_{A(\theta) \;=\; \partial g / \partial \theta \;\in\; \mathbb{R}^{k \times n}}
        \begin{bmatrix} \dot\theta_1 \\ \vdots \\ \dot\theta_n \end{bmatrix} = 0 .
        $$

        A velocity constraint of the form $A(\theta)\dot\theta = 0$ is called a **Pfaffian
        constraint**. Every row of $A$ is a derivative $\partial g_i / \partial \theta_j$ of a
        constraint on the joint angles (not, as a misprint in the notes has it, of $g$ with
        respect to $g$).

        For the four-bar, $\theta_j$ turns every link $i \ge j$, so
        $A_{1j} = -\sum_{i \ge j} L_i \sin\phi_i$, $A_{2j} = \sum_{i \ge j} L_i\cos\phi_i$ and
        $A_{3j} = 1$. The closed form and a numerical derivative of $g$ agree; $A$ has rank 3, so
        the allowed velocities form a line: one dof.
    """),
    code("""
        A = constraints.four_bar_pfaffian(theta, lengths)
        A_numeric = constraints.pfaffian_from_constraints(
            lambda th: constraints.four_bar_loop(th, lengths), theta)
        print("A(theta) =\\n", A)
        print("largest difference to the numerical derivative:", np.abs(A - A_numeric).max())
        print("rank of A:", np.linalg.matrix_rank(A))
        np.testing.assert_allclose(A, A_numeric, atol=1e-6)
        assert np.linalg.matrix_rank(A) == 3
    """),
    md(r"""
        The allowed joint velocities are the null space of $A(\theta)$. Take one, check
        $A\dot\theta = 0$, and move a small step along it: the loop stays closed to first order
        (the error shrinks like the step squared).
    """),
    code("""
        theta_dot = np.linalg.svd(A)[2][-1]          # spans the null space of A
        print("allowed velocity direction:", theta_dot)
        print("A theta_dot = 0:", constraints.satisfies_pfaffian(A, theta_dot))
        for step in (1e-2, 1e-3):
            drift = np.abs(constraints.four_bar_loop(theta + step * theta_dot, lengths)).max()
            print(f"step {step:g}: |g| = {drift:.1e}")
        assert constraints.satisfies_pfaffian(A, theta_dot)
        assert not constraints.satisfies_pfaffian(A, [1.0, 0.0, 0.0, 0.0])
    """),
    md(r"""
        ## Nonholonomic constraints: the rolling coin

        Some Pfaffian constraints are **not** the derivative of any constraint on
        configurations: they are **nonholonomic**. They restrict the velocities at every
        configuration, yet every configuration stays reachable, so they do not lower the
        dimension of the C-space.

        A coin of radius $r$ rolls upright on a plane without slipping. Its configuration is
        $q = (x, y, \phi, \theta)$: the contact point $(x, y)$, the heading $\phi$ and the rolling
        angle $\theta$. Rolling without slipping means the contact point moves along the heading
        at the speed $r\dot\theta$:

        $$
        \begin{bmatrix} \dot x \\ \dot y \end{bmatrix}
        = r\dot\theta \begin{bmatrix} \cos\phi \\ \sin\phi \end{bmatrix}
        \quad\Longleftrightarrow\quad
        A(q)\dot q = \begin{bmatrix} 1 & 0 & 0 & -r\cos\phi \\ 0 & 1 & 0 & -r\sin\phi
        \end{bmatrix}
        \begin{bmatrix} \dot x \\ \dot y \\ \dot\phi \\ \dot\theta \end{bmatrix} = 0 .
        $$
    """),
    code("""
        r, q = 0.5, np.array([0.0, 0.0, np.pi / 3, 0.0])
        A_coin = constraints.rolling_coin_pfaffian(q, r)
        print("A(q) =\\n", A_coin)
        expected = [[1, 0, 0, -r * np.cos(np.pi / 3)], [0, 1, 0, -r * np.sin(np.pi / 3)]]
        np.testing.assert_allclose(A_coin, expected)
    """),
    md(r"""
        The figure rolls a coin while it turns at a constant rate; the text reports that the
        constraint holds along the whole motion.
    """),
    code("""
        plotting.plot_rolling_coin(r=1.0, rates=(0.5, 1.0), t_end=6.0)
    """),
    md(r"""
        **Why the coin's constraint is not holonomic.** Two constraints on four coordinates
        would, if they came from equations $h(q) = 0$, confine the coin to a two-dimensional
        surface. But the coin can reach every $q$: roll along a circle until the heading has made
        a full turn. The contact point and the heading are back where they started, and only the
        rolling angle has changed, by an amount we choose through the radius of the circle.
        Rolling straight changes $(x, y)$ and $\theta$, turning on the spot changes $\phi$: put
        together, these reach any configuration, so the C-space stays four-dimensional.
    """),
    code("""
        r = 1.0
        q_path = plotting.rolling_coin_path(r, rates=(1.0, 0.3), t_end=2 * np.pi)
        change = q_path[-1] - q_path[0]
        print("start q =", q_path[0])
        print("end   q =", q_path[-1])
        print(f"x, y back; heading turned by {change[2] / np.pi:.1f} pi; "
              f"rolling angle changed by {change[3] / np.pi:.2f} pi")
        np.testing.assert_allclose(change, [0.0, 0.0, 2 * np.pi, 0.6 * np.pi], atol=1e-12)
    """),
    md(r"""
        ## Summary

        * Holonomic constraints $g(\theta) = 0$ act on configurations: $k$ independent ones leave
          an $(n-k)$-dimensional C-space (the four-bar: $4 - 3 = 1$).
        * Differentiating gives the Pfaffian form $A(\theta)\dot\theta = 0$ with
          $A = \partial g / \partial \theta$.
        * A Pfaffian constraint that is not integrable, like rolling without slipping, is
          nonholonomic: it restricts velocities but not the reachable configurations.
    """),
    check_yourself("1.3", "1.3-constraints", "constraints.ipynb",
                   "Write the Pfaffian matrix A(q) of the rolling coin yourself."),
]
