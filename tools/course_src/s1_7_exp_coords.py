"""Source of course/1.7-exponential-coordinates-of-rotation.ipynb (tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.7 Exponential coordinates of rotation

        **Learning goals.** After this notebook you can

        * describe an orientation by three exponential coordinates $\hat\omega\theta$;
        * derive Rodrigues' formula $e^{[\hat\omega]\theta} = I + \sin\theta\,[\hat\omega] +
          (1 - \cos\theta)[\hat\omega]^2$ from a linear differential equation;
        * compute the matrix logarithm of a rotation, including its special cases $\theta = 0$
          and $\theta = \pi$.
    """),
    SETUP,
    md(r"""
        ## An orientation as one rotation

        Any orientation can be reached from the identity by a single rotation about some unit
        axis $\hat\omega$ by some angle $\theta$. The three numbers $\hat\omega\theta \in
        \mathbb{R}^3$, the axis scaled by the angle, are the **exponential coordinates** of the
        orientation: an alternative to the nine entries of a rotation matrix. The name comes from
        the linear differential equation behind them.

        ## From a differential equation to Rodrigues' formula

        Rotate a point $p$ about the axis $\hat\omega$ through the origin at 1 rad/s. Its
        velocity is $\dot p = \hat\omega \times p = [\hat\omega] p$, a linear equation
        $\dot x = A x$, whose solution is the matrix exponential:

        $$
        p(t) = e^{[\hat\omega] t} p(0), \qquad
        e^{A} = I + A + \frac{A^2}{2!} + \frac{A^3}{3!} + \cdots
        $$

        At 1 rad/s the time $t$ equals the angle turned, so $p(\theta) = e^{[\hat\omega]\theta}
        p(0)$: the matrix $e^{[\hat\omega]\theta}$ is the rotation
        $\operatorname{Rot}(\hat\omega, \theta)$. Since $\hat\omega$ is a unit vector,
        $[\hat\omega]^3 = -[\hat\omega]$, so every power reduces to $[\hat\omega]$ or
        $[\hat\omega]^2$, and the series regroups into the series of $\sin\theta$ and
        $1 - \cos\theta$:

        $$
        \operatorname{Rot}(\hat\omega, \theta) = e^{[\hat\omega]\theta}
        = I + \sin\theta\,[\hat\omega] + (1 - \cos\theta)\,[\hat\omega]^2 \in SO(3)
        \qquad \text{(Rodrigues' formula).}
        $$

        Written out, with $c_\theta = \cos\theta$ and $s_\theta = \sin\theta$:

        $$
        \operatorname{Rot}(\hat\omega, \theta) = \begin{bmatrix}
          c_\theta + \hat\omega_1^2(1 - c_\theta) &
          \hat\omega_1\hat\omega_2(1 - c_\theta) - \hat\omega_3 s_\theta &
          \hat\omega_1\hat\omega_3(1 - c_\theta) + \hat\omega_2 s_\theta \\
          \hat\omega_1\hat\omega_2(1 - c_\theta) + \hat\omega_3 s_\theta &
          c_\theta + \hat\omega_2^2(1 - c_\theta) &
          \hat\omega_2\hat\omega_3(1 - c_\theta) - \hat\omega_1 s_\theta \\
          \hat\omega_1\hat\omega_3(1 - c_\theta) - \hat\omega_2 s_\theta &
          \hat\omega_2\hat\omega_3(1 - c_\theta) + \hat\omega_1 s_\theta &
          c_\theta + \hat\omega_3^2(1 - c_\theta)
        \end{bmatrix},
        $$

        and its trace is $\operatorname{tr} R = r_{11} + r_{22} + r_{33} = 1 + 2\cos\theta$.
    """),
    md(r"""
        ## Worked example: Rodrigues' formula

        Rotate by $\theta = 30^\circ$ about $\hat\omega = (0, 0.866, 0.5) = (0, \sqrt 3/2, 1/2)$.
        The published answer is
        $R \approx \begin{bmatrix} 0.866 & -0.250 & 0.433 \\ 0.250 & 0.967 & 0.058 \\
        -0.433 & 0.058 & 0.899 \end{bmatrix}$.
    """),
    code("""
        omega_hat = np.array([0.0, np.sqrt(3) / 2, 0.5])
        theta = np.radians(30)
        R = mr.rodrigues(omega_hat, theta)
        print("Rot(omega_hat, 30 deg) =\\n", R)
        published = [[0.866, -0.250, 0.433], [0.250, 0.967, 0.058], [-0.433, 0.058, 0.899]]
        np.testing.assert_allclose(R, published, atol=1e-3)
        # the published, rounded axis has norm 0.99998: loosen the unit-vector check for it
        np.testing.assert_allclose(mr.rodrigues([0, 0.866, 0.5], theta, tol=1e-4), published,
                                   atol=1e-3)
        print(f"tr R = {np.trace(R):.4f} = 1 + 2 cos(theta) = {1 + 2 * np.cos(theta):.4f}")
        np.testing.assert_allclose(np.trace(R), 1 + 2 * np.cos(theta))
    """),
    md(r"""
        The series and the closed form agree: summing the first 20 terms of
        $e^{[\hat\omega]\theta}$ gives the same matrix.
    """),
    code("""
        A = mr.skew(omega_hat) * theta
        series, term = np.eye(3), np.eye(3)
        for k in range(1, 20):
            term = term @ A / k
            series = series + term
        print("largest difference, series vs Rodrigues:", np.abs(series - R).max())
        np.testing.assert_allclose(series, R, atol=1e-14)
    """),
    md(r"""
        ## The matrix logarithm

        The inverse map takes $R \in SO(3)$ back to exponential coordinates $\hat\omega\theta$
        with $\theta \in [0, \pi]$ ($[\hat\omega]\theta \in so(3)$):

        $$
        \exp: [\hat\omega]\theta \in so(3) \to R \in SO(3), \qquad
        \log: R \in SO(3) \to [\hat\omega]\theta \in so(3).
        $$

        * If $R = I$: $\theta = 0$ and the axis is undefined.
        * If $\operatorname{tr} R = -1$: $\theta = \pi$, and $\hat\omega$ is any of
          $\frac{1}{\sqrt{2(1 + r_{33})}}(r_{13}, r_{23}, 1 + r_{33})$,
          $\frac{1}{\sqrt{2(1 + r_{22})}}(r_{12}, 1 + r_{22}, r_{32})$,
          $\frac{1}{\sqrt{2(1 + r_{11})}}(1 + r_{11}, r_{21}, r_{31})$ that is defined.
          Then $-\hat\omega$ is a valid answer too: a half turn about $\hat\omega$ and about
          $-\hat\omega$ is the same rotation.
        * Otherwise $\theta = \arccos\big(\tfrac12(\operatorname{tr} R - 1)\big) \in (0, \pi)$ and
          $[\hat\omega] = \dfrac{R - R^{\mathsf T}}{2\sin\theta}$.

        `mr.log_so3(R)` returns the 3-vector $\hat\omega\theta$ (not the matrix, and not
        $\hat\omega$ alone); `mr.axis_angle` splits it.
    """),
    code("""
        omega_theta = mr.log_so3(R)
        axis, angle = mr.axis_angle(omega_theta)
        print("log R =", omega_theta, " -> axis", axis, ", angle", np.degrees(angle).round(6), "deg")
        np.testing.assert_allclose(axis, omega_hat, atol=1e-12)
        np.testing.assert_allclose(angle, theta)
        np.testing.assert_allclose(mr.exp_so3(omega_theta), R, atol=1e-12)
    """),
    md(r"""
        At $\theta = \pi$ the logarithm has two answers. Whichever the library returns, it
        exponentiates back to the same rotation, and so does its negative.
    """),
    code("""
        axis = np.array([1.0, 2.0, 2.0]) / 3.0
        R_half = mr.rodrigues(axis, np.pi)
        w = mr.log_so3(R_half)
        print("tr R =", np.trace(R_half).round(12), "; log R =", w)
        np.testing.assert_allclose(np.linalg.norm(w), np.pi)
        np.testing.assert_allclose(np.abs(w), np.pi * axis, atol=1e-9)     # +axis or -axis
        np.testing.assert_allclose(mr.exp_so3(w), R_half, atol=1e-12)
        np.testing.assert_allclose(mr.exp_so3(-w), R_half, atol=1e-12)
    """),
    md(r"""
        ## Rotate about the example axis

        The slider turns a frame about $\hat\omega = (0, \sqrt3/2, 1/2)$; the starting figure
        is the worked example, $\theta = 30^\circ$. The text gives $\operatorname{Rot}(\hat\omega,
        \theta)$ and the new axes in numbers.

        Remember where the axis is read (section 1.5): $R_{sb'} = \operatorname{Rot}(\hat\omega,
        \theta)\,R_{sb}$ rotates $\{b\}$ about $\hat\omega$ in the fixed frame,
        $R_{sb''} = R_{sb}\operatorname{Rot}(\hat\omega, \theta)$ about $\hat\omega$ in the body
        frame.
    """),
    code("""
        plotting.interactive_rotation(omega_hat=omega_hat, theta=theta)
    """),
    md(r"""
        ## Summary

        * Exponential coordinates $\hat\omega\theta$: three numbers, the axis times the angle.
        * Rodrigues: $e^{[\hat\omega]\theta} = I + \sin\theta[\hat\omega] + (1 - \cos\theta)
          [\hat\omega]^2$; $\operatorname{tr} R = 1 + 2\cos\theta$.
        * The logarithm: $\theta = \arccos((\operatorname{tr}R - 1)/2)$,
          $[\hat\omega] = (R - R^{\mathsf T})/(2\sin\theta)$; at $\theta = 0$ no axis, at
          $\theta = \pi$ two.
    """),
    check_yourself("1.7", "1.7-exponential-coordinates", "exponential_coordinates.ipynb",
                   "Write Rodrigues' formula and the matrix logarithm yourself, the cases "
                   "theta = 0 and theta = pi included, and reproduce the worked example."),
]
