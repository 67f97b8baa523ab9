"""Source of course/1.2-configuration-space-topology.ipynb (build with tools/build_course.py)."""

from _cells import SETUP, check_yourself, code, md

CELLS = [
    md(r"""
        # 1.2 Configuration-space topology

        **Learning goals.** After this notebook you can

        * say when two spaces have the same topology, and tell the circle $S^1$, the line
          $\mathbb{R}^1$, the sphere $S^2$ and the torus $T^2$ apart;
        * write the C-space of simple robots as products of these (a 2R arm: $T^2$);
        * tell an explicit (minimal-coordinate) representation from an implicit one, and explain
          why explicit coordinates have singularities and how an atlas of charts avoids them.
    """),
    SETUP,
    code("""
        from modernrobotics_lib import topology
    """),
    md(r"""
        ## Same dimension, different shape

        Two spaces are **topologically equivalent** when one can be deformed into the other
        continuously, without cutting or gluing. Dimension alone does not fix the shape: a circle
        $S^1$ and a line $\mathbb{R}^1$ are both one-dimensional, but a circle cannot be opened into
        a line without cutting it. The sphere $S^2$, the plane $\mathbb{R}^2$ and the torus $T^2$
        (the surface of a doughnut) are three different two-dimensional spaces.

        The topology is a property of the space, not of the numbers we use to describe it: a
        circle stays a circle whether we describe a point on it by an angle or by two
        coordinates $(x, y)$ with $x^2 + y^2 = 1$.

        ## C-spaces as products

        Many C-spaces are products of these pieces, one factor per joint or per freedom of a body:

        | system | C-space | dimension |
        |---|---|---|
        | rigid body in the plane | $\mathbb{R}^2 \times S^1$ | 3 |
        | PR arm (prismatic, then revolute joint) | $\mathbb{R}^1 \times S^1$ | 2 |
        | 2R arm | $S^1 \times S^1 = T^2$ (a torus, **not** the sphere $S^2$) | 2 |
        | spherical pendulum | $S^2$ | 2 |
        | mobile base (in the plane) carrying a 2R arm | $\mathbb{R}^2 \times S^1 \times T^2 = \mathbb{R}^2 \times T^3$ | 5 |
        | rigid body in space | $\mathbb{R}^3 \times SO(3)$ (rotations, section 1.5) | 6 |

        (A prismatic joint with limits gives a closed interval rather than $\mathbb{R}^1$; the
        table ignores joint limits.)

        ## The torus C-space of a 2R arm

        Each joint angle of a 2R arm lives on a circle: $\theta_i$ and $\theta_i + 2\pi$ are the
        same configuration. Draw the joint angles on the square $[0, 2\pi) \times [0, 2\pi)$;
        leaving the square through the edge $\theta_1 = 2\pi$ brings the arm back to
        $\theta_1 = 0$, so those two edges are the same points, and likewise the edges
        $\theta_2 = 0$ and $\theta_2 = 2\pi$. Gluing the first pair of edges rolls the square
        into a tube, gluing the second bends the tube into a torus.

        The path below turns joint 1 by more than a full turn while joint 2 turns a little: on the
        square it leaves through the right edge and comes back at the left; on the torus it is one
        smooth curve.
    """),
    code("""
        t = np.linspace(0.0, 1.0, 200)
        path = np.column_stack([0.5 + 7.5 * t, 1.0 + 2.0 * t])   # (theta1, theta2) in rad
        plotting.plot_torus_cspace(path=path, point=path[0])
    """),
    md(r"""
        The library's `topology.wrap_angle` picks one representative of each point of $S^1$,
        in $(-\pi, \pi]$: angles that differ by $2\pi$ wrap to the same number.
    """),
    code("""
        angles = np.array([0.5, 0.5 + 2 * np.pi, 0.5 - 4 * np.pi, 3 * np.pi / 2])
        wrapped = topology.wrap_angle(angles)
        print("angles (rad):", angles)
        print("wrapped     :", wrapped)
        np.testing.assert_allclose(wrapped, [0.5, 0.5, 0.5, -np.pi / 2])
    """),
    md(r"""
        ## Explicit and implicit representations

        An **explicit** representation uses exactly as many numbers as the space has dimensions,
        for instance latitude and longitude on the sphere $S^2$:

        $$
        p(\text{lat}, \text{lon}) = (\cos\text{lat}\cos\text{lon},\;
                                     \cos\text{lat}\sin\text{lon},\; \sin\text{lat}).
        $$

        It is economical, but no single chart of two numbers covers the whole sphere smoothly. At
        the poles every longitude gives the same point, so the longitude is undefined there, and
        near a pole two points a hair apart can have longitudes that differ by $\pi$. Such a
        **singularity** belongs to the coordinates, not to the sphere.
    """),
    code("""
        near_pole = np.pi / 2 - 1e-3                  # latitude just below the north pole
        p1 = topology.sphere_from_chart(near_pole, 0.0)
        p2 = topology.sphere_from_chart(near_pole, np.pi)
        distance = np.linalg.norm(p1 - p2)
        lon1, lon2 = topology.sphere_chart(p1)[1], topology.sphere_chart(p2)[1]
        print(f"the two points are {distance:.4f} apart on the sphere,")
        print(f"but their longitudes are {lon1:.3f} and {lon2:.3f} rad")
        print("north pole singular for this chart:", topology.chart_is_singular([0, 0, 1]))
        assert distance < 2.1e-3 and abs(lon2 - lon1) == np.pi
        assert topology.chart_is_singular([0, 0, 1])
    """),
    md(r"""
        Two ways out:

        1. **An atlas**: several charts, each used only away from its own singularities. A
           second latitude-longitude chart whose poles sit on the $\pm x$ axis (apply it to the
           point turned so that $x$ becomes $z$) covers the first chart's poles. Every point of the
           sphere is regular in at least one of the two charts.
        2. **An implicit representation**: describe the space as a surface inside a
           higher-dimensional space, by more coordinates and constraints among them. The sphere is
           the set of $(x, y, z) \in \mathbb{R}^3$ with $x^2 + y^2 + z^2 = 1$: three numbers and
           one constraint, and no singularity anywhere. Closed chains (section 1.3) and rotation
           matrices (nine numbers, six constraints, section 1.5) are described this way.
    """),
    code("""
        R_xz = np.array([[0, 0, -1], [0, 1, 0], [1, 0, 0]])   # turns the x-axis onto the z-axis
        for p in ([0, 0, 1], [0, 0, -1], [1, 0, 0], [0.6, 0, 0.8]):
            first = topology.chart_is_singular(p)
            second = topology.chart_is_singular(R_xz @ p)
            print(f"point {p}: singular in chart 1: {first!s:5}, in chart 2: {second}")
            assert not (first and second)
        # the implicit form: one constraint on three numbers
        print("implicit constraint x^2 + y^2 + z^2 - 1 at the pole:", np.sum(np.square([0, 0, 1])) - 1)
    """),
    md(r"""
        ## Summary

        * Topology is shape up to continuous deformation; it does not depend on the coordinates.
        * C-spaces are often products of $\mathbb{R}$, $S^1$ and $S^2$: a 2R arm has the torus
          $T^2 = S^1 \times S^1$, not the sphere.
        * Explicit coordinates are minimal but have singularities (the longitude at the poles);
          use an atlas of charts, or an implicit representation with constraints.
    """),
    check_yourself("1.2", "1.2-configuration-space", "configuration_space.ipynb",
                   "Write the latitude-longitude chart of the sphere yourself, and a test for the "
                   "points where it is singular."),
]
