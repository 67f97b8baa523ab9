"""Charts and embeddings of C-spaces (course notes 1.2; Modern Robotics 2.3).

Two C-spaces of dimension two with different topologies:

* the sphere S² (a spherical pendulum) with its latitude-longitude chart, an explicit
  representation that is singular at the poles, where the longitude is undefined; the implicit
  representation is the unit vector itself, x² + y² + z² = 1;
* the torus T² = S¹ × S¹ (a 2R arm), whose joint angles are each defined up to 2π
  (`wrap_angle`), embedded in R³ for plotting by `torus_point`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validation import (
    TOLERANCE,
    as_angles,
    as_array,
    as_nonnegative,
    as_positive,
    as_unit_vector,
    at_index,
)


def _pole_distance(point: np.ndarray) -> np.ndarray:
    """Distance of each unit vector from the z-axis through the poles: cos(latitude)."""
    return np.hypot(point[..., 0], point[..., 1])


def _broadcast(a: np.ndarray, name_a: str, b: np.ndarray, name_b: str) -> tuple[np.ndarray, ...]:
    try:
        return tuple(np.broadcast_arrays(a, b))
    except ValueError:
        raise ValueError(
            f"{name_a} and {name_b} must have shapes that broadcast together; got "
            f"shapes {a.shape} and {b.shape}"
        ) from None


def chart_is_singular(point: ArrayLike, tol: float = TOLERANCE) -> bool | NDArray[np.bool_]:
    r"""Whether points of the sphere lie where the latitude-longitude chart is singular.

    The chart is singular at the poles (0, 0, ±1): there every longitude gives the same point,
    so the longitude is undefined, and near them a small motion on the sphere changes the
    longitude by a lot. A point counts as a pole when its distance from the z-axis is at most
    ``tol``:

    .. math:: \cos(\text{latitude}) = \sqrt{x^2 + y^2} \le \text{tol}

    Parameters
    ----------
    point : array_like, shape (..., 3)
        Unit vectors (norm 1 within the library's ``TOLERANCE``).
    tol : float, optional
        Largest distance from the z-axis that counts as a pole.

    Returns
    -------
    bool or ndarray of bool, shape (...)
        True at the poles.

    Raises
    ------
    ValueError
        If ``point`` is not a (..., 3) array of unit vectors, or ``tol`` is negative.

    Examples
    --------
    >>> chart_is_singular([[0, 0, 1], [1, 0, 0], [0, 0, -1]]).tolist()
    [True, False, True]
    """
    tol = as_nonnegative(tol, "tol")
    point = as_unit_vector(point, "point")
    singular = _pole_distance(point) <= tol
    return bool(singular) if singular.ndim == 0 else singular


def sphere_chart(point: ArrayLike, tol: float = TOLERANCE) -> tuple[np.ndarray, np.ndarray]:
    r"""Latitude and longitude of points of the unit sphere S².

    .. math::

        \text{latitude} = \operatorname{atan2}\left(z, \sqrt{x^2 + y^2}\right) \in
        [-\pi/2, \pi/2], \qquad \text{longitude} = \operatorname{atan2}(y, x) \in (-\pi, \pi]

    The chart is undefined at the poles, so they are refused; mask them first with
    `chart_is_singular`.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        Unit vectors (norm 1 within the library's ``TOLERANCE``), none of them at a pole.
    tol : float, optional
        Largest distance from the z-axis that counts as a pole, as in `chart_is_singular`.

    Returns
    -------
    latitude, longitude : ndarray, shape (...)
        The chart coordinates, in radians.

    Raises
    ------
    ValueError
        If ``point`` is not a (..., 3) array of unit vectors, or one of them is at a pole; if
        ``tol`` is negative.

    See Also
    --------
    sphere_from_chart : the inverse map, defined everywhere.

    Examples
    --------
    >>> lat, lon = sphere_chart([0.0, 1.0, 0.0])
    >>> float(lat), float(lon / np.pi)
    (0.0, 0.5)
    """
    tol = as_nonnegative(tol, "tol")
    point = as_unit_vector(point, "point")
    rho = _pole_distance(point)
    if (rho <= tol).any():
        index = np.unravel_index(np.argmin(rho), rho.shape)
        raise ValueError(
            "point must not be at a pole of the latitude-longitude chart, where the longitude "
            f"is undefined; got {np.round(point[index], 6).tolist()}"
            f"{at_index(tuple(int(i) for i in index))}: mask the poles with chart_is_singular"
        )
    latitude = np.arctan2(point[..., 2], rho)
    longitude = np.arctan2(point[..., 1], point[..., 0])
    return latitude[()], np.where(longitude == -np.pi, np.pi, longitude)[()]


def sphere_from_chart(latitude: ArrayLike, longitude: ArrayLike) -> NDArray[np.float64]:
    r"""Point of the unit sphere S² with the given latitude and longitude.

    .. math::

        p = (\cos\text{lat}\cos\text{lon},\ \cos\text{lat}\sin\text{lon},\
        \sin\text{lat})

    Defined everywhere, but many-to-one at the poles: every longitude with latitude ±π/2 gives
    (0, 0, ±1), which is why the inverse `sphere_chart` is singular there.

    Parameters
    ----------
    latitude : array_like
        Latitudes in radians, [-π/2, π/2] for the chart; beyond, the formula goes on over the
        pole (useful for difference quotients there), and `sphere_chart` does not invert it.
    longitude : array_like
        Longitudes in radians, any real number; shape broadcastable with ``latitude``.

    Returns
    -------
    ndarray, shape (..., 3)
        Unit vectors, one per broadcast pair.

    Raises
    ------
    ValueError
        If an input is not real and finite, or the shapes do not broadcast.

    Examples
    --------
    >>> sphere_from_chart(np.pi / 2, [0.0, 1.0]).round(12).tolist()
    [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
    """
    latitude = as_angles(latitude, "latitude")
    longitude = as_angles(longitude, "longitude")
    latitude, longitude = _broadcast(latitude, "latitude", longitude, "longitude")
    cos_lat = np.cos(latitude)
    return np.stack(
        [cos_lat * np.cos(longitude), cos_lat * np.sin(longitude), np.sin(latitude)], axis=-1
    )


def wrap_angle(theta: ArrayLike) -> float | NDArray[np.float64]:
    r"""Wrap angles into (-π, π], one representative of each point of the circle S¹.

    .. math:: \operatorname{wrap}(\theta) = \pi - \big((\pi - \theta) \bmod 2\pi\big)

    Joint angles of a 2R arm that differ by multiples of 2π give the same configuration: its
    C-space is the torus T², and the wrapped angles are coordinates on it.

    Parameters
    ----------
    theta : array_like
        Angles in radians, any shape.

    Returns
    -------
    float or ndarray
        The wrapped angles, same shape; a float for a scalar input.

    Raises
    ------
    ValueError
        If ``theta`` is not real or not finite.

    Examples
    --------
    >>> float(wrap_angle(3 * np.pi / 2) / np.pi), float(wrap_angle(-np.pi) / np.pi)
    (-0.5, 1.0)
    """
    theta = as_angles(theta, "theta")
    wrapped = np.pi - np.mod(np.pi - theta, 2 * np.pi)
    # mod can round up to exactly 2 pi for a tiny negative argument: that is the point pi.
    wrapped = np.where(wrapped <= -np.pi, np.pi, wrapped)
    return wrapped[()]


def _as_radii(major_radius: ArrayLike, minor_radius: ArrayLike) -> tuple[float, float]:
    major = as_positive(major_radius, "major_radius")
    minor = as_positive(minor_radius, "minor_radius")
    if minor >= major:
        raise ValueError(
            "major_radius must be greater than minor_radius for the torus not to intersect "
            f"itself; got major_radius = {major}, minor_radius = {minor}"
        )
    return major, minor


def torus_point(
    theta1: ArrayLike, theta2: ArrayLike, major_radius: float = 2.0, minor_radius: float = 1.0
) -> NDArray[np.float64]:
    r"""Point of a torus in R³ with angles (θ1, θ2): an embedding of T² for plotting.

    θ1 turns about the z-axis (around the hole), θ2 around the tube; with the major radius a and
    the minor radius b:

    .. math::

        p = \big((a + b\cos\theta_2)\cos\theta_1,\ (a + b\cos\theta_2)\sin\theta_1,\
        b\sin\theta_2\big)

    Parameters
    ----------
    theta1, theta2 : array_like
        Angles in radians (the joint angles of a 2R arm); shapes broadcastable together.
    major_radius : float, optional
        Distance a from the z-axis to the centre of the tube; greater than ``minor_radius``.
    minor_radius : float, optional
        Radius b of the tube, positive.

    Returns
    -------
    ndarray, shape (..., 3)
        Points of the torus, one per broadcast pair.

    Raises
    ------
    ValueError
        If the angles are not finite or do not broadcast, a radius is not positive, or
        ``major_radius <= minor_radius``.

    See Also
    --------
    torus_angles : the inverse map.

    Examples
    --------
    >>> torus_point(0.0, [0.0, np.pi / 2]).round(12).tolist()
    [[3.0, 0.0, 0.0], [2.0, 0.0, 1.0]]
    """
    theta1 = as_angles(theta1, "theta1")
    theta2 = as_angles(theta2, "theta2")
    major, minor = _as_radii(major_radius, minor_radius)
    theta1, theta2 = _broadcast(theta1, "theta1", theta2, "theta2")
    rho = major + minor * np.cos(theta2)
    return np.stack([rho * np.cos(theta1), rho * np.sin(theta1), minor * np.sin(theta2)], axis=-1)


def torus_angles(
    point: ArrayLike,
    major_radius: float = 2.0,
    minor_radius: float = 1.0,
    tol: float = TOLERANCE,
) -> tuple[np.ndarray, np.ndarray]:
    r"""Angles (θ1, θ2) in (-π, π] of points of the torus embedded by `torus_point`.

    .. math::

        \theta_1 = \operatorname{atan2}(y, x), \qquad
        \theta_2 = \operatorname{atan2}\left(z, \sqrt{x^2 + y^2} - a\right)

    with the major radius a. Unlike the sphere's chart this one is singular nowhere, since every
    point of the torus is at least a - b > 0 (b the minor radius) from the z-axis; the angles
    only jump by 2π where they wrap.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        Points of the torus, within ``tol``.
    major_radius, minor_radius : float, optional
        The radii of the torus, as in `torus_point`.
    tol : float, optional
        Largest accepted distance of a point from the torus.

    Returns
    -------
    theta1, theta2 : ndarray, shape (...)
        The angles, in (-π, π].

    Raises
    ------
    ValueError
        If ``point`` is not a (..., 3) array of points on the torus, a radius is not positive,
        ``major_radius <= minor_radius``, or ``tol`` is negative.

    Examples
    --------
    >>> theta1, theta2 = torus_angles([0.0, 2.0, 1.0])
    >>> float(theta1 / np.pi), float(theta2 / np.pi)
    (0.5, 0.5)
    """
    point = as_array(point, "point", (3,))
    major, minor = _as_radii(major_radius, minor_radius)
    tol = as_nonnegative(tol, "tol")
    rho = np.hypot(point[..., 0], point[..., 1])
    off = np.abs(np.hypot(rho - major, point[..., 2]) - minor)
    if (off > tol).any():
        index = np.unravel_index(np.argmax(off), off.shape)
        raise ValueError(
            f"point must lie on the torus with major_radius = {major}, minor_radius = {minor}; got "
            f"{np.round(point[index], 6).tolist()}{at_index(tuple(int(i) for i in index))}, "
            f"{off[index]:.3g} away from it (tolerance {tol:.0e})"
        )
    theta1 = wrap_angle(np.arctan2(point[..., 1], point[..., 0]))
    theta2 = wrap_angle(np.arctan2(point[..., 2], rho - major))
    return theta1, theta2
