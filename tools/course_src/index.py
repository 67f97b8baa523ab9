"""Source of course/index.ipynb, the start page (build with tools/build_course.py)."""

from _cells import code, md

CELLS = [
    md(r"""
        # Foundations of Robot Motion

        A short course on how rigid bodies and robots move: degrees of freedom, configuration
        spaces and constraints, then rotations, rigid-body motions, twists, screws and wrenches.
        Each chapter is a notebook that explains the ideas, derives the formulas, computes worked
        examples with the course library `modernrobotics_lib` (checked against published answers),
        draws figures and, where it helps, lets you move things with sliders.

        ## Map of the course

        | section | notebook | you learn | exercise |
        |---|---|---|---|
        | 1.1 | [Degrees of freedom of a rigid body](1.1-degrees-of-freedom.ipynb) | C-space, dof, joints, Grübler's formula | [1.1](../exercises/1.1-degrees-of-freedom/degrees_of_freedom.ipynb) |
        | 1.2 | [Configuration-space topology](1.2-configuration-space-topology.ipynb) | $S^1$, $S^2$, $T^2$; charts, atlases, implicit representations | [1.2](../exercises/1.2-configuration-space/configuration_space.ipynb) |
        | 1.3 | [Holonomic constraints](1.3-holonomic-constraints.ipynb) | loop closure, Pfaffian constraints, the rolling coin | [1.3](../exercises/1.3-constraints/constraints.ipynb) |
        | 1.4 | [Task space and workspace](1.4-task-space-and-workspace.ipynb) | the 2R arm's annulus, two elbows per point | [1.4](../exercises/1.4-workspace/workspace.ipynb) |
        | 1.5 | [Rotation matrices](1.5-rotation-matrices.ipynb) | $SO(3)$, subscript cancellation, fixed vs body rotations | [1.5](../exercises/1.5-rotation-matrices/rotation_matrices.ipynb) |
        | 1.6 | [Angular velocities](1.6-angular-velocities.ipynb) | $[\omega]$, $\omega_s$ and $\omega_b$ | [1.6](../exercises/1.6-angular-velocity/angular_velocity.ipynb) |
        | 1.7 | [Exponential coordinates of rotation](1.7-exponential-coordinates-of-rotation.ipynb) | Rodrigues' formula, the matrix logarithm | [1.7](../exercises/1.7-exponential-coordinates/exponential_coordinates.ipynb) |
        | 1.8 | [Homogeneous transformation matrices](1.8-homogeneous-transformation-matrices.ipynb) | $SE(3)$, changing frames, displacing frames | [1.8](../exercises/1.8-homogeneous-transforms/homogeneous_transforms.ipynb) |
        | 1.9 | [Twists and wrenches](1.9-twists-and-wrenches.ipynb) | twists, the adjoint, screw axes, wrenches, power | [1.9](../exercises/1.9-twists-and-wrenches/twists_and_wrenches.ipynb) |

        Sections 1.1–1.4 are about configurations of whole robots; 1.5–1.9 about the motion of one
        rigid body, each building on the one before. Work through them in order.

        ## How to work through a chapter

        1. Open the chapter and run it from the top: **Run > Run All Cells**, or Shift-Enter
           cell by cell. A chapter runs in a few seconds.
        2. Read the explanation, then the code cell under it. Code cells are short calls into the
           library; every worked example prints its numbers and `assert`s them against the
           published value, so a cell that runs without an error has reproduced the book.
        3. Every figure is also described in text below it: frames by their origin, axes and
           axis-angle, a workspace by its radii. Axes of frames are labelled $x$, $y$, $z$ (with the
           frame's name); the colours (red-pink, dark green, blue) only repeat what the labels say.
        4. Where there are sliders, the figure first shows the starting values; move a slider
           and the figure redraws below it. In a viewer without a running kernel you see the
           starting figure.
        5. Finish with the chapter's **Check yourself** part: it links the matching exercise in
           `exercises/`, which is autograded.
        6. Change things: edit a number in a cell and run it again. To start over, use
           **Kernel > Restart Kernel and Clear Outputs**.

        ## Notation

        * Frames are named in braces, $\{s\}$ the fixed (space) frame and $\{b\}$ the body frame.
          Matrices carry the frames in their names: $R_{sb}$ and $T_{sb}$ give $\{b\}$ relative to
          $\{s\}$; vectors carry the frame they are written in: $p_b$, $\omega_s$, $\mathcal V_b$,
          $\mathcal F_a$. Inner subscripts cancel: $T_{ab}T_{bc} = T_{ac}$, $T_{ab}p_b = p_a$. The
          code uses the same names (`R_sb`, `T_ab`, `V_s`, `F_b`).
        * Twists are $\mathcal V = (\omega, v)$, screw axes $\mathcal S = (\omega, v)$, wrenches
          $\mathcal F = (m, f)$: angular part first.
        * Angles are in radians unless a name says `deg`.

        ## Check your set-up

        The cell below imports the course library; it should print its version without an error.
    """),
    code("""
        import modernrobotics_lib as mr
        print("modernrobotics_lib", mr.__version__)
    """),
]
