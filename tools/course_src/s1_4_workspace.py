"""Source of course/1.4-task-space-and-workspace.ipynb (build with tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.4 Task space and workspace

        **Learning goals.** After this notebook you can

        * define the task space and the workspace of a robot, and tell both from its C-space;
        * find the workspace of a planar 2R arm, an annulus, and test points against it;
        * see that one point of the workspace can be reached from several configurations.
    """),
    SETUP,
    code("""
        from modernrobotics_lib import workspace
    """),
    md(r"""
        ## Three different spaces

        * The **C-space** holds the robot's configurations (sections 1.1–1.3).
        * The **task space** is the space in which the task is naturally described. For a robot
          that writes on a whiteboard it is the plane $\mathbb{R}^2$ of pen positions; for a
          robot that must place objects in any position and orientation it is
          $\mathbb{R}^3 \times SO(3)$. The task space is chosen from the task, not from the robot.
        * The **workspace** is the set of configurations the end-effector can reach, a property
          of the robot (its link lengths, joint types and joint limits), whatever the task.

        Both the task space and the workspace differ from the C-space: they describe the
        end-effector, not the whole robot. Two robots with different C-spaces can have the same
        workspace, and the map from configurations to end-effector positions is usually many to
        one.

        ## The planar 2R arm

        Joint 1 sits at the origin; $\theta_1$ is measured from the $x$-axis and $\theta_2$ is
        the turn of link 2 relative to link 1. The tip is at

        $$
        p(\theta) = \begin{bmatrix} L_1\cos\theta_1 + L_2\cos(\theta_1 + \theta_2) \\
                                    L_1\sin\theta_1 + L_2\sin(\theta_1 + \theta_2) \end{bmatrix}.
        $$

        Its C-space is the torus $T^2$, its natural task space is the plane $\mathbb{R}^2$ of tip
        positions, and its workspace (without joint limits) is the **annulus**

        $$
        |L_1 - L_2| \;\le\; \|p\| \;\le\; L_1 + L_2 ,
        $$

        the arm folded ($\theta_2 = \pi$) giving the inner circle and stretched
        ($\theta_2 = 0$) the outer one. When $L_1 = L_2$ the hole closes and the workspace is a
        disc.
    """),
    code("""
        L1, L2 = 1.0, 0.6
        r_min, r_max = workspace.planar_2r_workspace(L1, L2)
        print(f"workspace of the 2R arm with L1 = {L1}, L2 = {L2}: {r_min:.1f} <= |p| <= {r_max:.1f}")
        assert (r_min, r_max) == (abs(L1 - L2), L1 + L2)
        plotting.plot_2r_workspace(L1, L2, theta=[0.8, 1.2])
    """),
    md(r"""
        Points inside the annulus are reached, points in the hole or beyond the outer circle
        are not.
    """),
    code("""
        points = np.array([[1.6, 0.0], [0.0, 1.0], [0.2, 0.1], [1.2, 1.2]])
        reachable = workspace.planar_2r_reachable(points, L1, L2)
        for p, ok in zip(points, reachable):
            print(f"p = {p}, |p| = {np.linalg.norm(p):.3f}: {'reachable' if ok else 'not reachable'}")
        assert reachable.tolist() == [True, True, False, False]
    """),
    md(r"""
        ## One point, two configurations

        A point strictly inside the annulus is reached with the elbow bent one way
        ($\theta_2 > 0$) or the other ($\theta_2 < 0$): two points of the C-space map to one
        point of the workspace. On the boundary the two coincide.
    """),
    code("""
        p = np.array([0.9, 0.7])
        theta_pos, theta_neg = workspace.planar_2r_ik(p, L1, L2)
        for name, th in (("elbow theta2 > 0", theta_pos), ("elbow theta2 < 0", theta_neg)):
            tip = workspace.planar_2r_fk(th, L1, L2)
            print(f"{name}: theta = {np.degrees(th).round(1)} deg, tip = {tip}")
            np.testing.assert_allclose(tip, p, atol=1e-12)
        assert not np.allclose(theta_pos, theta_neg)
    """),
    md(r"""
        ## Drag the arm

        Move the sliders to drag the two joints. Left: the arm in its workspace; right: the same
        configuration as a point of the C-space square (whose edges are glued into a torus,
        section 1.2). The figure first shows the starting configuration; with a live kernel the
        sliders redraw it below. The text under each figure gives the tip position in numbers.
    """),
    code("""
        plotting.interactive_2r(L1, L2, theta=(0.8, 1.2))
    """),
    md(r"""
        ## Summary

        * C-space: all configurations; task space: where the task lives; workspace: what the
          end-effector can reach.
        * The 2R arm: C-space $T^2$, task space $\mathbb{R}^2$, workspace the annulus
          $|L_1 - L_2| \le \|p\| \le L_1 + L_2$.
        * The map from C-space to workspace is many-to-one: two elbow solutions per inner point.
    """),
    check_yourself("1.4", "1.4-workspace", "workspace.ipynb",
                   "Decide yourself which points a 2R arm can reach."),
]
