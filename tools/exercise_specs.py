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

EXP_COORDS = Assignment(
    name="1.7-exponential-coordinates",
    notebook="exponential_coordinates",
    intro=r"""
# 1.7 Exponential coordinates of rotation

Every orientation is reached from the identity by rotating about some unit axis $\hat\omega$ by
some angle $\theta$; the 3-vector $\hat\omega\theta$ holds the exponential coordinates of the
rotation. The matrix exponential turns them into a rotation matrix.
""" + HOW,
    functions=(RODRIGUES,),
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
    functions=(SE3_EXP, CHANGE_WRENCH_FRAME),
)

ASSIGNMENTS: tuple[Assignment, ...] = (DOF, EXP_COORDS, TWISTS)
