"""Tests of modernrobotics_lib.topology: the sphere's chart and the 2R arm's torus (notes 1.2)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from modernrobotics_lib.constraints import numerical_jacobian
from modernrobotics_lib.topology import (
    chart_is_singular,
    sphere_chart,
    sphere_from_chart,
    torus_angles,
    torus_point,
    wrap_angle,
)

NORTH, SOUTH = [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]


def random_unit_vectors(rng, n):
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@pytest.mark.parametrize(
    "point, latitude, longitude",
    [
        ([1, 0, 0], 0.0, 0.0),
        ([0, 1, 0], 0.0, np.pi / 2),
        ([0, -1, 0], 0.0, -np.pi / 2),
        ([-1, 0, 0], 0.0, np.pi),
        ([-1, -0.0, 0], 0.0, np.pi),  # the seam: longitude -pi is reported as pi
        ([0.5, 0.5, np.sqrt(0.5)], np.pi / 4, np.pi / 4),
    ],
)
def test_sphere_chart_known_points(point, latitude, longitude):
    lat, lon = sphere_chart(point)
    assert lat == pytest.approx(latitude, abs=1e-15)
    assert lon == pytest.approx(longitude, abs=1e-15)


def test_sphere_chart_and_its_inverse_round_trip():
    rng = np.random.default_rng(12)
    p = random_unit_vectors(rng, 500)
    lat, lon = sphere_chart(p)
    assert lat.shape == lon.shape == (500,)
    assert (np.abs(lat) <= np.pi / 2).all() and (lon > -np.pi).all() and (lon <= np.pi).all()
    np.testing.assert_allclose(sphere_from_chart(lat, lon), p, atol=1e-14)
    lat2, lon2 = sphere_chart(sphere_from_chart(lat, lon).reshape(20, 25, 3))
    np.testing.assert_allclose(lat2, lat.reshape(20, 25), atol=1e-14)
    np.testing.assert_allclose(lon2, lon.reshape(20, 25), atol=1e-14)


def test_sphere_from_chart_broadcasts_and_gives_unit_vectors():
    lat = np.linspace(-np.pi / 2, np.pi / 2, 7)[:, None]
    lon = np.linspace(-np.pi, np.pi, 9)
    p = sphere_from_chart(lat, lon)
    assert p.shape == (7, 9, 3)
    np.testing.assert_allclose(np.linalg.norm(p, axis=-1), 1.0, atol=1e-15)


def test_every_longitude_gives_the_same_pole():
    lon = np.linspace(-np.pi, np.pi, 13)
    np.testing.assert_allclose(
        sphere_from_chart(np.pi / 2, lon), np.tile(NORTH, (13, 1)), atol=1e-15
    )
    np.testing.assert_allclose(
        sphere_from_chart(-np.pi / 2, lon), np.tile(SOUTH, (13, 1)), atol=1e-15
    )


def test_the_chart_map_loses_rank_exactly_at_the_poles():
    def embed(chart):
        return sphere_from_chart(chart[0], chart[1])

    for lat in np.linspace(-1.5, 1.5, 7):
        J = numerical_jacobian(embed, [lat, 0.3])
        assert np.linalg.matrix_rank(J, tol=1e-6) == 2
    for lat in (np.pi / 2, -np.pi / 2):
        J = numerical_jacobian(embed, [lat, 0.3])
        assert np.linalg.matrix_rank(J, tol=1e-6) == 1  # d p / d longitude = 0


def test_chart_is_singular_at_the_poles_only():
    assert chart_is_singular(NORTH) is True
    assert chart_is_singular(SOUTH) is True
    assert chart_is_singular([1, 0, 0]) is False
    near = [1e-3, 0, np.sqrt(1 - 1e-6)]
    assert not chart_is_singular(near)
    assert chart_is_singular(near, tol=1e-2)
    rng = np.random.default_rng(3)
    p = random_unit_vectors(rng, 100)
    p[[5, 50]] = NORTH, SOUTH
    singular = chart_is_singular(p)
    assert singular.shape == (100,) and np.flatnonzero(singular).tolist() == [5, 50]


def test_sphere_chart_refuses_the_poles():
    with pytest.raises(
        ValueError,
        match=r"^point must not be at a pole .* longitude is "
        r"undefined; got \[0.0, 0.0, -1.0\] \(at index 2\)",
    ):
        sphere_chart([[1, 0, 0], [0, 1, 0], SOUTH])
    with pytest.raises(ValueError, match=r"^point must not be at a pole"):
        sphere_chart([1e-3, 0, np.sqrt(1 - 1e-6)], tol=1e-2)
    # Masking the poles first is the documented way around.
    p = np.array([[1.0, 0, 0], NORTH, [0, 1.0, 0]])
    lat, lon = sphere_chart(p[~chart_is_singular(p)])
    np.testing.assert_allclose(lon, [0, np.pi / 2])


def test_sphere_chart_is_ill_conditioned_near_a_pole():
    # Two points 2e-5 apart on the sphere, on either side of the north pole: longitudes pi apart.
    eps = 1e-5
    _, lon_a = sphere_chart([eps, 0, np.sqrt(1 - eps**2)])
    _, lon_b = sphere_chart([-eps, 0, np.sqrt(1 - eps**2)])
    assert abs(lon_b - lon_a) == pytest.approx(np.pi)


def test_sphere_functions_do_not_modify_their_input():
    p = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
    lat, lon = np.array([0.1, 0.2]), np.array([0.3, 0.4])
    copies = p.copy(), lat.copy(), lon.copy()
    sphere_chart(p)
    chart_is_singular(p)
    sphere_from_chart(lat, lon)
    for a, b in zip((p, lat, lon), copies):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("func", [sphere_chart, chart_is_singular])
def test_sphere_chart_bad_point(func):
    with pytest.raises(ValueError, match=r"^point must be a unit vector \(norm 1\); got norm 2"):
        func([0, 2, 0])
    with pytest.raises(ValueError, match=r"^point must have shape \(\.\.\., 3\)"):
        func([1, 0])
    with pytest.raises(ValueError, match=r"^point must be finite"):
        func([np.nan, 0, 1])
    with pytest.raises(ValueError, match=r"^tol must be non-negative; got -1"):
        func([1, 0, 0], tol=-1)


def test_sphere_from_chart_bad_input():
    with pytest.raises(
        ValueError,
        match=r"^latitude and longitude must have shapes that "
        r"broadcast together; got shapes \(2,\) and \(3,\)",
    ):
        sphere_from_chart([0.0, 0.1], [0.0, 0.1, 0.2])
    with pytest.raises(ValueError, match=r"^longitude must be finite"):
        sphere_from_chart(0.0, np.inf)
    with pytest.raises(ValueError, match=r"^latitude must be a real number"):
        sphere_from_chart("north", 0.0)


def test_sphere_from_chart_goes_on_over_the_pole():
    np.testing.assert_allclose(
        sphere_from_chart(np.pi / 2 + 0.1, 0.0),
        sphere_from_chart(np.pi / 2 - 0.1, np.pi),
        atol=1e-15,
    )


@pytest.mark.parametrize(
    "theta, wrapped",
    [
        (0.0, 0.0),
        (np.pi, np.pi),
        (-np.pi, np.pi),
        (3 * np.pi, np.pi),
        (2 * np.pi, 0.0),
        (3 * np.pi / 2, -np.pi / 2),
        (-3 * np.pi / 2, np.pi / 2),
        (-1e-20, -1e-20),
    ],
)
def test_wrap_angle_known_values(theta, wrapped):
    result = wrap_angle(theta)
    assert isinstance(result, float)
    assert result == pytest.approx(wrapped, abs=1e-12)


@given(st.floats(-1e6, 1e6))
def test_wrap_angle_is_in_range_and_the_same_point_of_the_circle(theta):
    w = wrap_angle(theta)
    assert -np.pi < w <= np.pi
    assert np.cos(w) == pytest.approx(np.cos(theta), abs=1e-9)
    assert np.sin(w) == pytest.approx(np.sin(theta), abs=1e-9)


def test_wrap_angle_keeps_the_shape_and_the_input():
    theta = np.linspace(-10, 10, 24).reshape(2, 3, 4)
    copy = theta.copy()
    w = wrap_angle(theta)
    assert w.shape == (2, 3, 4)
    np.testing.assert_allclose(wrap_angle(w), w)
    np.testing.assert_array_equal(theta, copy)
    assert wrap_angle([7.0, -7.0]).tolist() == pytest.approx([7 - 2 * np.pi, 2 * np.pi - 7])


def test_wrap_angle_bad_input():
    with pytest.raises(ValueError, match=r"^theta must be finite"):
        wrap_angle([0.0, np.nan])
    with pytest.raises(ValueError, match=r"^theta must be a real number"):
        wrap_angle("pi")


def test_torus_point_lies_on_the_torus_and_is_periodic():
    rng = np.random.default_rng(7)
    theta1, theta2 = rng.uniform(-10, 10, size=(2, 200))
    major, minor = 3.0, 0.5
    p = torus_point(theta1, theta2, major, minor)
    assert p.shape == (200, 3)
    rho = np.hypot(p[:, 0], p[:, 1])
    np.testing.assert_allclose(np.hypot(rho - major, p[:, 2]), minor, atol=1e-14)
    np.testing.assert_allclose(
        torus_point(theta1 + 2 * np.pi, theta2 - 4 * np.pi, major, minor), p, atol=1e-12
    )


def test_torus_point_for_a_surface_plot():
    theta1, theta2 = np.meshgrid(np.linspace(-np.pi, np.pi, 30), np.linspace(-np.pi, np.pi, 21))
    p = torus_point(theta1, theta2)
    assert p.shape == (21, 30, 3)
    assert p[..., 2].max() == pytest.approx(1.0, abs=1e-2)
    assert np.hypot(p[..., 0], p[..., 1]).max() == pytest.approx(3.0)


def test_torus_angles_inverts_torus_point():
    rng = np.random.default_rng(8)
    theta = rng.uniform(-np.pi, np.pi, size=(2, 300))
    theta1, theta2 = torus_angles(
        torus_point(*theta, major_radius=2.5, minor_radius=1.5), major_radius=2.5, minor_radius=1.5
    )
    np.testing.assert_allclose(theta1, theta[0], atol=1e-12)
    np.testing.assert_allclose(theta2, theta[1], atol=1e-12)
    t1, t2 = torus_angles(torus_point(7.0, -7.0))
    assert (t1, t2) == pytest.approx((wrap_angle(7.0), wrap_angle(-7.0)))


def test_torus_functions_bad_input():
    with pytest.raises(
        ValueError,
        match=r"^major_radius must be greater than minor_radius .*; "
        r"got major_radius = 1.0, minor_radius = 1.0",
    ):
        torus_point(0.0, 0.0, major_radius=1, minor_radius=1)
    with pytest.raises(ValueError, match=r"^minor_radius must be positive"):
        torus_point(0.0, 0.0, minor_radius=0)
    with pytest.raises(ValueError, match=r"^major_radius must be positive"):
        torus_angles([3, 0, 0], major_radius=-2)
    with pytest.raises(ValueError, match=r"^theta1 and theta2 must have shapes that broadcast"):
        torus_point([0.0, 1.0], [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match=r"^theta2 must be finite"):
        torus_point(0.0, np.nan)
    with pytest.raises(
        ValueError,
        match=r"^point must lie on the torus with major_radius = 2.0, minor_radius = 1.0; "
        r"got \[0.0, 0.0, 0.0\] \(at index 1\)",
    ):
        torus_angles([[3, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match=r"^point must have shape \(\.\.\., 3\)"):
        torus_angles([3, 0])
    with pytest.raises(ValueError, match=r"^tol must be non-negative"):
        torus_angles([3, 0, 0], tol=-1e-9)
