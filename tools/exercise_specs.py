"""The text and the solutions of the autograded exercises, one assignment per section 1.1-1.9.

tools/build_exercises.py turns each Assignment into solutions/<name>/<notebook>.ipynb. In a
solution, the lines between ``### BEGIN SOLUTION`` and ``### END SOLUTION`` are what nbgrader
replaces by a stub in the student's release; the checks live in modernrobotics_lib.grading.
"""

from __future__ import annotations

from dataclasses import dataclass, field

POINTS = {"example": 1, "basic": 1, "random": 2, "edge": 2}


@dataclass(frozen=True)
class Function:
    name: str
    params: str
    instructions: str
    solution: str
    edge_text: str
    points: dict = field(default_factory=lambda: dict(POINTS))

    @property
    def check(self) -> str:
        return f"check_{self.name}"

    @property
    def signature(self) -> str:
        return f"{self.name}({self.params})"


@dataclass(frozen=True)
class Assignment:
    name: str
    notebook: str
    intro: str
    functions: tuple[Function, ...]
    setup: str = "import numpy as np"


HOW = """
Write your code where it says `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line),
run the cell, then run the test cell below it. Use plain numpy; do not import
`modernrobotics_lib` in your solution (the grader compares your function with it). Do not
copy, delete or rename the test cells: they are graded. Save the notebook before you submit it.
"""

# -- 1.1 --------------------------------------------------------------------------------------

GRUBLER = Function(
    name="grubler",
    params="m, N, joint_freedoms",
    instructions=r"""
## Exercise: Grübler's formula

A mechanism has $N$ links **counting the ground** and $J$ joints, each joining exactly two
links. Joint $i$ allows $f_i$ freedoms, so it removes $c_i = m - f_i$ of the freedoms two
unconnected bodies would have, where $m = 3$ for a planar mechanism and $m = 6$ for a spatial
one. The $N - 1$ moving links have $m(N - 1)$ freedoms before the joints are added, so

$$\text{dof} = m(N - 1) - \sum_{i=1}^{J} (m - f_i) = m(N - 1 - J) + \sum_{i=1}^{J} f_i .$$

The formula assumes that the joint constraints are independent. A result of zero or less means a
structure; a negative count (an overconstrained structure) is returned as it is.

Write `grubler(m, N, joint_freedoms)`:

- `m` is 3 (planar) or 6 (spatial), `N` the number of links including the ground;
- `joint_freedoms` is a sequence (a list, a tuple or a numpy array) of the $f_i$; $J$ is its
  length and may be 0;
- return the dof as a number, e.g. `grubler(3, 4, [1, 1, 1, 1])` is 1 for a four-bar linkage.
""",
    solution='''
def grubler(m, N, joint_freedoms):
    """Degrees of freedom of a mechanism by Grübler's formula."""
    ### BEGIN SOLUTION
    J = len(joint_freedoms)
    return m * (N - 1 - J) + sum(joint_freedoms)
    ### END SOLUTION
''',
    edge_text="structures, overconstrained mechanisms (negative counts), no joints, planar "
              "against spatial, numpy inputs",
)

DOF = Assignment(
    name="1.1-degrees-of-freedom",
    notebook="degrees_of_freedom",
    intro=r"""
# 1.1 Degrees of freedom: Grübler's formula

The degrees of freedom (dof) of a robot are the dimension of its configuration space: the
number of real numbers needed to specify where every one of its points is. For a mechanism of
rigid links joined by joints the count follows from Grübler's formula.
""" + HOW,
    functions=(GRUBLER,),
)

# -- 1.7 --------------------------------------------------------------------------------------

RODRIGUES = Function(
    name="rodrigues",
    params="omega_hat, theta",
    instructions=r"""
## Exercise: Rodrigues' formula

The rotation by the angle $\theta$ (radians, right-hand rule) about the unit axis
$\hat\omega = (\hat\omega_1, \hat\omega_2, \hat\omega_3)$ is the matrix exponential

$$\text{Rot}(\hat\omega, \theta) = e^{[\hat\omega]\theta}
  = I + \sin\theta\,[\hat\omega] + (1 - \cos\theta)\,[\hat\omega]^2,
\qquad
[\hat\omega] = \begin{bmatrix} 0 & -\hat\omega_3 & \hat\omega_2 \\
                              \hat\omega_3 & 0 & -\hat\omega_1 \\
                              -\hat\omega_2 & \hat\omega_1 & 0 \end{bmatrix},$$

where $[\hat\omega]^2 = [\hat\omega][\hat\omega]$ is a matrix product (`K @ K` in numpy, not
`K * K` or `K**2`, which work element by element).

Write `rodrigues(omega_hat, theta)`: `omega_hat` is a numpy array of shape (3,) with norm 1,
`theta` a float in radians; return the 3×3 rotation matrix as a numpy array. The formula holds
for every θ, including 0 and π: no special case is needed.
""",
    solution='''
def rodrigues(omega_hat, theta):
    """The rotation matrix e^{[omega_hat] theta}."""
    ### BEGIN SOLUTION
    w1, w2, w3 = omega_hat
    K = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
    ### END SOLUTION
''',
    edge_text="θ = 0, tiny and small θ, θ = ±π, a full turn, large angles",
)

LOG_SO3 = Function(
    name="log_so3",
    params="R",
    instructions=r"""
## Exercise: the logarithm of a rotation

The inverse of Rodrigues' formula returns the exponential coordinates $\hat\omega\theta$ of a
rotation $R$, with $\theta \in [0, \pi]$. Since $\operatorname{tr} R = 1 + 2\cos\theta$:

- if $R = I$: $\theta = 0$ and $\hat\omega\theta = 0$ (the axis is undefined);
- if $\operatorname{tr} R = -1$: $\theta = \pi$ and $R = 2\hat\omega\hat\omega^{\mathsf T} - I$,
  so every column $k$ of $(R + I)/2 = \hat\omega\hat\omega^{\mathsf T}$ is $\hat\omega_k\hat\omega$:
  normalise a column that is not zero (the one with the largest diagonal entry is the most
  accurate). Both $\hat\omega$ and $-\hat\omega$ are right;
- otherwise $\theta = \arccos\frac{\operatorname{tr} R - 1}{2}$ and
  $[\hat\omega] = \frac{1}{2\sin\theta}(R - R^{\mathsf T})$.

Write `log_so3(R)`: `R` is a 3×3 rotation matrix (a numpy array); return $\hat\omega\theta$ as
a numpy array of shape (3,). Rounding can push $(\operatorname{tr} R - 1)/2$ slightly outside
$[-1, 1]$ (clip it), and make "$R = I$" or "$\operatorname{tr} R = -1$" hold only up to about
1e-12: compare with a tolerance.
""",
    solution='''
def log_so3(R):
    """The exponential coordinates omega_hat * theta of the rotation R, theta in [0, pi]."""
    ### BEGIN SOLUTION
    R = np.asarray(R, dtype=float)
    c = np.clip((np.trace(R) - 1) / 2, -1.0, 1.0)
    theta = np.arccos(c)
    if theta < 1e-12:
        return np.zeros(3)
    if np.pi - theta < 1e-6:
        # R + I = 2 w w^T: take its largest column
        B = (R + np.eye(3)) / 2
        k = int(np.argmax(np.diag(B)))
        w = B[:, k] / np.sqrt(B[k, k])
        return w * np.pi
    W = (R - R.T) / (2 * np.sin(theta))
    return np.array([W[2, 1], W[0, 2], W[1, 0]]) * theta
    ### END SOLUTION
''',
    edge_text="the identity, tiny θ, θ = π about coordinate and general axes (either sign of "
              "ω̂ is right), θ close to π, rotations by more than 2π",
)

EXP_COORDS = Assignment(
    name="1.7-exponential-coordinates",
    notebook="exponential_coordinates",
    intro=r"""
# 1.7 Exponential coordinates of rotation

Every orientation is reached from the identity by rotating about some unit axis $\hat\omega$ by
some angle $\theta$; the 3-vector $\hat\omega\theta$ holds the exponential coordinates of the
rotation. The matrix exponential turns them into a rotation matrix.
""" + HOW,
    functions=(RODRIGUES, LOG_SO3),
)

# -- 1.9 --------------------------------------------------------------------------------------

SE3_EXP = Function(
    name="se3_exp",
    params="S, theta",
    instructions=r"""
## Exercise: the exponential of a screw

A screw axis is ordered $\mathcal S = (\omega, v)$: angular part first (`S[:3]`), linear part
second (`S[3:]`). Either $\|\omega\| = 1$, or $\omega = 0$ and $\|v\| = 1$ (a pure translation).
Moving along it by $\theta$ (an angle in radians; a distance when $\omega = 0$) gives

$$e^{[\mathcal S]\theta} = \begin{bmatrix} e^{[\omega]\theta} & G(\theta)\,v \\ 0 & 1
\end{bmatrix}, \qquad
G(\theta) = I\theta + (1 - \cos\theta)[\omega] + (\theta - \sin\theta)[\omega]^2,$$

with $e^{[\omega]\theta}$ from Rodrigues' formula. For $\omega = 0$ this reduces to
$\begin{bmatrix} I & v\theta \\ 0 & 1 \end{bmatrix}$.

Write `se3_exp(S, theta)`: `S` is a numpy array of shape (6,), `theta` a float; return the 4×4
transformation matrix as a numpy array.
""",
    solution='''
def se3_exp(S, theta):
    """The transformation matrix e^{[S] theta} of a unit screw axis S = (omega, v)."""
    ### BEGIN SOLUTION
    S = np.asarray(S, dtype=float)
    w, v = S[:3], S[3:]
    K = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    R = np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)
    G = np.eye(3) * theta + (1 - np.cos(theta)) * K + (theta - np.sin(theta)) * (K @ K)
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = G @ v
    return T
    ### END SOLUTION
''',
    edge_text="θ = 0, tiny θ, θ = π and 2π, pure translations (ω = 0), negative θ",
)

CHANGE_WRENCH_FRAME = Function(
    name="change_wrench_frame",
    params="T_ab, F_a",
    instructions=r"""
## Exercise: a wrench in another frame

A wrench is ordered $\mathcal F = (m, f)$: moment first, force second. Twists change frame with
the adjoint, $\mathcal V_a = [\text{Ad}_{T_{ab}}]\mathcal V_b$; since the power
$\mathcal V^{\mathsf T}\mathcal F$ is the same in every frame, wrenches change frame with its
transpose:

$$\mathcal F_b = [\text{Ad}_{T_{ab}}]^{\mathsf T}\,\mathcal F_a, \qquad
[\text{Ad}_T] = \begin{bmatrix} R & 0 \\ [p]R & R \end{bmatrix}
\quad\text{for}\quad T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}.$$

Write `change_wrench_frame(T_ab, F_a)`: `T_ab` (a 4×4 numpy array) is the configuration of
frame {b} in frame {a}, `F_a` (shape (6,)) a wrench in {a}; return $\mathcal F_b$, shape (6,).
""",
    solution='''
def change_wrench_frame(T_ab, F_a):
    """The wrench F_b = [Ad_T_ab]^T F_a, wrenches ordered (m, f)."""
    ### BEGIN SOLUTION
    T_ab = np.asarray(T_ab, dtype=float)
    R, p = T_ab[:3, :3], T_ab[:3, 3]
    p_skew = np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, :3] = p_skew @ R
    Ad[3:, 3:] = R
    return Ad.T @ np.asarray(F_a, dtype=float)
    ### END SOLUTION
''',
    edge_text="the identity, zero wrenches, pure moments and pure forces, half turns",
)

ADJOINT = Function(
    name="adjoint",
    params="T",
    instructions=r"""
## Exercise: the adjoint of a transform

For $T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}$ the 6×6 adjoint changes the frame of a
twist ordered $(\omega, v)$:

$$[\text{Ad}_T] = \begin{bmatrix} R & 0 \\ [p]R & R \end{bmatrix}, \qquad
\mathcal V_a = [\text{Ad}_{T_{ab}}]\,\mathcal V_b .$$

Write `adjoint(T)`: `T` is a 4×4 numpy array in SE(3); return $[\text{Ad}_T]$, shape (6, 6).
""",
    solution='''
def adjoint(T):
    """The 6x6 adjoint [Ad_T] = [[R, 0], [[p] R, R]]."""
    ### BEGIN SOLUTION
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    p_skew = np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, :3] = p_skew @ R
    Ad[3:, 3:] = R
    return Ad
    ### END SOLUTION
''',
    edge_text="the identity and a half turn",
)

SCREW_AXIS = Function(
    name="screw_axis",
    params="q, s_hat, h",
    instructions=r"""
## Exercise: a screw axis from its geometry

A screw axis through the point $q$ with unit direction $\hat s$ and pitch $h$ (linear over
angular speed) is

$$\mathcal S = \begin{bmatrix} \omega \\ v \end{bmatrix}
= \begin{bmatrix} \hat s \\ -\hat s \times q + h\hat s \end{bmatrix}
\quad (h \text{ finite}), \qquad
\mathcal S = \begin{bmatrix} 0 \\ \hat s \end{bmatrix} \quad (h = \infty:
\text{a pure translation along } \hat s).$$

Write `screw_axis(q, s_hat, h)`: `q` and `s_hat` are numpy arrays of shape (3,), `h` a float,
possibly `np.inf`; return $\mathcal S$, shape (6,). (`np.cross(a, b)` is $a \times b$;
`np.isinf(h)` tests for an infinite pitch.)
""",
    solution='''
def screw_axis(q, s_hat, h):
    """The screw axis S = (s_hat, -s_hat x q + h s_hat), or (0, s_hat) for h = inf."""
    ### BEGIN SOLUTION
    q = np.asarray(q, dtype=float)
    s_hat = np.asarray(s_hat, dtype=float)
    if np.isinf(h):
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])
    ### END SOLUTION
''',
    edge_text="infinite pitch (pure translations), q on the axis, negative pitch",
)

TWISTS = Assignment(
    name="1.9-twists-and-wrenches",
    notebook="twists_and_wrenches",
    intro=r"""
# 1.9 Twists, screws and wrenches

Every rigid-body displacement is a motion along a screw axis, and every rigid-body velocity
(a twist) is a velocity about one. Conventions of the course: a twist is ordered
$\mathcal V = (\omega, v)$, a screw axis $\mathcal S = (\omega, v)$, a wrench
$\mathcal F = (m, f)$; $T_{ab}$ is the configuration of frame {b} in frame {a}.
""" + HOW,
    functions=(SE3_EXP, CHANGE_WRENCH_FRAME, ADJOINT, SCREW_AXIS),
)


# -- 1.2 --------------------------------------------------------------------------------------

SPHERE_CHART = Function(
    name="sphere_chart",
    params="p",
    instructions=r"""
## Exercise: the latitude-longitude chart of the sphere

The configuration space of a spherical pendulum is the sphere $S^2$: two dimensions, but no
single pair of coordinates covers it without a singularity. The latitude-longitude chart of a
point $p = (x, y, z)$ with $\|p\| = 1$ is

$$\text{latitude} = \operatorname{atan2}\!\left(z, \sqrt{x^2 + y^2}\right) \in
[-\tfrac{\pi}{2}, \tfrac{\pi}{2}], \qquad
\text{longitude} = \operatorname{atan2}(y, x) \in (-\pi, \pi],$$

in radians. Use `np.arctan2(y, x)`, which keeps the quadrant, not `np.arctan(y / x)`.

Write `sphere_chart(p)`: `p` is a unit vector (a numpy array of shape (3,)) away from the poles;
return `(latitude, longitude)` (a tuple or an array of two numbers).
""",
    solution='''
def sphere_chart(p):
    """(latitude, longitude) of the unit vector p, in radians."""
    ### BEGIN SOLUTION
    x, y, z = p
    return np.arctan2(z, np.hypot(x, y)), np.arctan2(y, x)
    ### END SOLUTION
''',
    edge_text="points with x = 0, longitude 180°, points close to the poles",
)

CHART_IS_SINGULAR = Function(
    name="chart_is_singular",
    params="p",
    instructions=r"""
## Exercise: where the chart fails

At the poles $(0, 0, \pm 1)$ every longitude gives the same point: the longitude is undefined
and the chart is singular. Computed points are rounded, so a pole is rarely exactly
$(0, 0, \pm 1)$: count a point as a pole when its distance from the z-axis is at most
$10^{-6}$, $\sqrt{x^2 + y^2} \le 10^{-6}$.

Write `chart_is_singular(p)`: `p` is a unit vector (shape (3,)); return `True` at the poles,
`False` elsewhere.
""",
    solution='''
def chart_is_singular(p):
    """Whether the latitude-longitude chart is singular at the unit vector p."""
    ### BEGIN SOLUTION
    return bool(np.hypot(p[0], p[1]) <= 1e-6)
    ### END SOLUTION
''',
    edge_text="rounded poles, points near the poles, points with x = 0 or y = 0",
)

CSPACE = Assignment(
    name="1.2-configuration-space",
    notebook="configuration_space",
    intro=r"""
# 1.2 Configuration space topology: a chart of the sphere

An explicit representation uses as many coordinates as the space has dimensions, but on a
curved space such as the sphere $S^2$ it has singularities; several charts (an atlas), or an
implicit representation in a bigger space, avoid them.
""" + HOW,
    functions=(SPHERE_CHART, CHART_IS_SINGULAR),
)

# -- 1.3 --------------------------------------------------------------------------------------

ROLLING_COIN = Function(
    name="rolling_coin_pfaffian",
    params="q, r",
    instructions=r"""
## Exercise: the rolling coin's Pfaffian constraint

A coin of radius $r$ rolls upright on a plane without slipping. Its configuration is
$q = (x, y, \phi, \theta)$: the contact point $(x, y)$, the heading $\phi$ and the rolling
angle $\theta$. Rolling means the contact point moves along the heading at speed $r\dot\theta$:
$\dot x = r\dot\theta\cos\phi$ and $\dot y = r\dot\theta\sin\phi$. Written as
$A(q)\,\dot q = 0$:

$$A(q) = \begin{bmatrix} 1 & 0 & 0 & -r\cos\phi \\ 0 & 1 & 0 & -r\sin\phi \end{bmatrix}.$$

These velocity constraints cannot be integrated into constraints on $q$ (they are
nonholonomic): the coin can reach every configuration.

Write `rolling_coin_pfaffian(q, r)`: `q` is a numpy array of shape (4,), `r > 0` a float; return
$A(q)$, shape (2, 4).
""",
    solution='''
def rolling_coin_pfaffian(q, r):
    """The Pfaffian constraint matrix A(q) of the rolling coin, q = (x, y, phi, theta)."""
    ### BEGIN SOLUTION
    phi = q[2]
    return np.array([[1.0, 0.0, 0.0, -r * np.cos(phi)],
                     [0.0, 1.0, 0.0, -r * np.sin(phi)]])
    ### END SOLUTION
''',
    edge_text="heading π, large rolling angles, tiny and big coins",
)

FOUR_BAR = Function(
    name="four_bar_pfaffian",
    params="theta, lengths",
    instructions=r"""
## Exercise: the four-bar's Pfaffian constraint

Place joint 1 of a planar four-bar linkage at the origin, with the ground link (link 4) along
the x-axis. Link $i$ has length $L_i$ and $\theta_i$ is the angle of joint $i$, link $i$
relative to link $i - 1$ (link 0 is link 4), so link $i$ points at the absolute angle
$\phi_i = \theta_1 + \dots + \theta_i$. The loop closes when

$$g(\theta) = \begin{bmatrix} \sum_{i=1}^{4} L_i\cos\phi_i \\ \sum_{i=1}^{4} L_i\sin\phi_i \\
\phi_4 - 2\pi \end{bmatrix} = 0 ,$$

three holonomic constraints on four angles: a one-dimensional C-space. Differentiating,
$A(\theta)\dot\theta = 0$ with $A = \partial g / \partial\theta$. Since $\theta_j$ turns link
$j$ and every link after it ($\partial\phi_i/\partial\theta_j = 1$ for $i \ge j$):

$$A_{1j} = -\sum_{i=j}^{4} L_i\sin\phi_i, \qquad A_{2j} = \sum_{i=j}^{4} L_i\cos\phi_i,
\qquad A_{3j} = 1 .$$

Write `four_bar_pfaffian(theta, lengths)`: `theta` $= (\theta_1, \dots, \theta_4)$ and
`lengths` $= (L_1, \dots, L_4)$ are numpy arrays of shape (4,); return $A(\theta)$, shape
(3, 4). ($A$ is defined for every $\theta$, closed or not; `np.cumsum` gives the $\phi_i$.)
""",
    solution='''
def four_bar_pfaffian(theta, lengths):
    """The Pfaffian matrix A(theta) = dg/dtheta of the four-bar's loop closure."""
    ### BEGIN SOLUTION
    phi = np.cumsum(theta)
    L = np.asarray(lengths, dtype=float)
    A = np.ones((3, 4))
    for j in range(4):
        A[0, j] = -np.sum(L[j:] * np.sin(phi[j:]))
        A[1, j] = np.sum(L[j:] * np.cos(phi[j:]))
    return A
    ### END SOLUTION
''',
    edge_text="θ = 0, a linkage folded flat, angles beyond 2π, very unequal links",
)

CONSTRAINTS = Assignment(
    name="1.3-constraints",
    notebook="constraints",
    intro=r"""
# 1.3 Configuration and velocity constraints

Holonomic constraints $g(\theta) = 0$ restrict the configuration and reduce the dimension of the
C-space; differentiating them gives velocity constraints $A(\theta)\dot\theta = 0$ in Pfaffian
form. Some Pfaffian constraints are not the derivative of any $g$: they are nonholonomic.
""" + HOW,
    functions=(FOUR_BAR, ROLLING_COIN),
)

# -- 1.4 --------------------------------------------------------------------------------------

REACHABLE = Function(
    name="planar_2r_reachable",
    params="p, L1, L2",
    instructions=r"""
## Exercise: is a point in the 2R arm's workspace?

A planar 2R arm with link lengths $L_1$ and $L_2$, its base at the origin, reaches exactly the
points whose distance from the base lies between the arm folded and the arm stretched out:

$$|L_1 - L_2| \le \|p\| \le L_1 + L_2 .$$

The boundary circles are reachable. Allow a slack of $10^{-6}$ on both, for rounding:
$|L_1 - L_2| - 10^{-6} \le \|p\| \le L_1 + L_2 + 10^{-6}$.

Write `planar_2r_reachable(p, L1, L2)`: `p` is a point (a numpy array of shape (2,)), `L1` and
`L2` positive floats; return `True` or `False`.
""",
    solution='''
def planar_2r_reachable(p, L1, L2):
    """Whether the planar 2R arm with links L1, L2 reaches the point p."""
    ### BEGIN SOLUTION
    r = np.hypot(p[0], p[1])
    return bool(abs(L1 - L2) - 1e-6 <= r <= L1 + L2 + 1e-6)
    ### END SOLUTION
''',
    edge_text="L1 < L2, the base, points on the boundary circles",
)

WORKSPACE = Assignment(
    name="1.4-workspace",
    notebook="workspace",
    intro=r"""
# 1.4 Task space and workspace

The workspace is the set of configurations the end-effector can reach; it is distinct from the
C-space (two joint angles for a 2R arm) and from the task space. For a planar 2R arm it is an
annulus.
""" + HOW,
    functions=(REACHABLE,),
)

# -- 1.5 --------------------------------------------------------------------------------------

IS_ROTATION = Function(
    name="is_rotation",
    params="R",
    instructions=r"""
## Exercise: is a matrix a rotation?

$SO(3)$ is the set of real 3×3 matrices with

$$R^{\mathsf T} R = I \qquad\text{and}\qquad \det R = 1 .$$

Both conditions are needed: a reflection such as $\operatorname{diag}(1, 1, -1)$ is orthogonal
with $\det R = -1$, and a shear can have $\det R = 1$ without being orthogonal. Computed
rotations are rounded, so test $R^{\mathsf T}R = I$ with a tolerance: every entry of
$R^{\mathsf T}R - I$ at most $10^{-6}$ in absolute value. For an orthogonal matrix
$\det R = \pm 1$, so $\det R > 0$ decides the sign.

Write `is_rotation(R)`: `R` is a 3×3 numpy array; return `True` or `False`.
""",
    solution='''
def is_rotation(R):
    """Whether R is in SO(3), within 1e-6 per entry of R^T R - I."""
    ### BEGIN SOLUTION
    R = np.asarray(R, dtype=float)
    orthogonal = np.abs(R.T @ R - np.eye(3)).max() <= 1e-6
    return bool(orthogonal and np.linalg.det(R) > 0)
    ### END SOLUTION
''',
    edge_text="rounded rotations, -I, the zero matrix, permutations",
)

ROTATIONS = Assignment(
    name="1.5-rotation-matrices",
    notebook="rotation_matrices",
    intro=r"""
# 1.5 Rotation matrices

A rotation matrix represents an orientation, changes the frame of a vector
($R_{ab}\,p_b = p_a$) and rotates vectors and frames. Its inverse is its transpose.
""" + HOW,
    functions=(IS_ROTATION,),
)

# -- 1.6 --------------------------------------------------------------------------------------

SKEW = Function(
    name="skew",
    params="omega",
    instructions=r"""
## Exercise: the skew-symmetric matrix of a vector

For $\omega = (\omega_1, \omega_2, \omega_3)$ the matrix $[\omega]$ turns the cross product into
a matrix product, $[\omega]\,x = \omega \times x$:

$$[\omega] = \begin{bmatrix} 0 & -\omega_3 & \omega_2 \\ \omega_3 & 0 & -\omega_1 \\
-\omega_2 & \omega_1 & 0 \end{bmatrix}, \qquad [\omega]^{\mathsf T} = -[\omega] .$$

Write `skew(omega)`: `omega` is a numpy array of shape (3,); return $[\omega]$, shape (3, 3).
""",
    solution='''
def skew(omega):
    """The skew-symmetric matrix [omega], with [omega] x = omega x x."""
    ### BEGIN SOLUTION
    w1, w2, w3 = omega
    return np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    ### END SOLUTION
''',
    edge_text="ω = 0, tiny and huge entries, negative entries",
)

SPATIAL_OMEGA = Function(
    name="spatial_angular_velocity",
    params="R, R_dot",
    instructions=r"""
## Exercise: angular velocity from $R$ and $\dot R$

A body frame {b} with orientation $R = R_{sb}$ turns with the angular velocity $\omega_s$,
expressed in the fixed frame {s}, when $\dot R = [\omega_s]R$; expressed in {b} it is
$\omega_b = R^{\mathsf T}\omega_s$. Since $R^{-1} = R^{\mathsf T}$:

$$[\omega_s] = \dot R R^{\mathsf T}, \qquad [\omega_b] = R^{\mathsf T}\dot R .$$

The vector is read from the skew-symmetric matrix $W = [\omega]$ as
$\omega = (W_{32}, W_{13}, W_{21})$, i.e. `(W[2, 1], W[0, 2], W[1, 0])`.

Write `spatial_angular_velocity(R, R_dot)`: `R` (a rotation) and `R_dot` are 3×3 numpy arrays;
return $\omega_s$, shape (3,).
""",
    solution='''
def spatial_angular_velocity(R, R_dot):
    """omega_s, from [omega_s] = R_dot R^T."""
    ### BEGIN SOLUTION
    W = np.asarray(R_dot) @ np.asarray(R).T
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
    ### END SOLUTION
''',
    edge_text="a frame at rest, R = I, fast spins, half turns",
)

ANGULAR_VELOCITY = Assignment(
    name="1.6-angular-velocity",
    notebook="angular_velocity",
    intro=r"""
# 1.6 Angular velocity

The angular velocity $\omega = \hat\omega\dot\theta$ of a rotating frame is a 3-vector: the axis
$\hat\omega$ times the rate of rotation. Skew-symmetric matrices connect it with the derivative
of the rotation matrix.
""" + HOW,
    functions=(SKEW, SPATIAL_OMEGA),
)

# -- 1.8 --------------------------------------------------------------------------------------

INVERSE = Function(
    name="transform_inverse",
    params="T",
    instructions=r"""
## Exercise: the inverse of a transform

A homogeneous transformation matrix $T = \begin{bmatrix} R & p \\ 0 & 1 \end{bmatrix}$, with
$R \in SO(3)$ and $p \in \mathbb R^3$, has the inverse

$$T^{-1} = \begin{bmatrix} R^{\mathsf T} & -R^{\mathsf T}p \\ 0 & 1 \end{bmatrix} \in SE(3),$$

so $T_{ba} = T_{ab}^{-1}$. Compute it with this formula (no general matrix inversion needed).

Write `transform_inverse(T)`: `T` is a 4×4 numpy array in SE(3); return $T^{-1}$, shape (4, 4).
""",
    solution='''
def transform_inverse(T):
    """The inverse [[R^T, -R^T p], [0, 1]] of the transform T = [[R, p], [0, 1]]."""
    ### BEGIN SOLUTION
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    T_inv = np.eye(4)
    T_inv[:3, :3] = R.T
    T_inv[:3, 3] = -R.T @ p
    return T_inv
    ### END SOLUTION
''',
    edge_text="the identity, a half turn, a far origin",
)

TRANSFORMS = Assignment(
    name="1.8-homogeneous-transforms",
    notebook="homogeneous_transforms",
    intro=r"""
# 1.8 Homogeneous transformation matrices

A transform $T \in SE(3)$ holds an orientation and a position. Frames cancel like subscripts:
$T_{ab}T_{bc} = T_{ac}$ and $T_{ab}\,p_b = p_a$ (for $p_b$ written as $(p_b, 1)$).
""" + HOW,
    functions=(INVERSE,),
)

ASSIGNMENTS: tuple[Assignment, ...] = (DOF, CSPACE, CONSTRAINTS, WORKSPACE, ROTATIONS,
                                       ANGULAR_VELOCITY, EXP_COORDS, TRANSFORMS, TWISTS)
