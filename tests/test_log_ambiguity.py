"""Tests of modernrobotics_lib.log_ambiguity: the other way round, and comparing up to it."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import edge_angles, unit_axes, vectors3

import modernrobotics_lib as ml

# theta in (0, 2 pi): every rotation by such an angle has a mirror by 2 pi - theta (angles whose
# square underflows, below 1e-154, count as 0: ||omega_hat theta|| comes out 0)
turning_angles = st.one_of(edge_angles, st.floats(np.pi, 2 * np.pi - 1e-3)).filter(
    lambda t: t > 1e-150
)


@given(unit_axes, turning_angles)
def test_the_mirror_is_the_same_rotation(axis, theta):
    w = axis * theta
    m = ml.mirrored_exp_coords(w)
    np.testing.assert_allclose(np.linalg.norm(m), 2 * np.pi - theta, atol=1e-14)
    np.testing.assert_allclose(m / np.linalg.norm(m), -axis, atol=1e-14)
    np.testing.assert_allclose(
        ml.rotation_from_exp_coords(m), ml.rotation_from_exp_coords(w), atol=1e-14
    )


@given(unit_axes, vectors3, turning_angles)
def test_the_mirror_is_the_same_transform(axis, v, theta):
    x = np.concatenate([axis, v]) * theta
    m = ml.mirrored_exp_coords(x)
    np.testing.assert_allclose(m[:3], ml.mirrored_exp_coords(x[:3]), atol=0)
    T = ml.transform_from_exp_coords(x)
    scale = max(1.0, np.abs(m).max())
    np.testing.assert_allclose(ml.transform_from_exp_coords(m), T, atol=1e-13 * scale)


def test_seeded_batches_match_single_calls_and_mirror_twice_is_identity():
    rng = np.random.default_rng(11)
    axes = rng.normal(size=(200, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    x = np.concatenate([axes, rng.normal(size=(200, 3))], axis=1) * rng.uniform(0.1, 3.1, (200, 1))
    m = ml.mirrored_exp_coords(x)
    np.testing.assert_allclose(ml.mirrored_exp_coords(m), x, atol=1e-12)
    for i in (0, 57, 199):
        np.testing.assert_array_equal(m[i], ml.mirrored_exp_coords(x[i]))
    np.testing.assert_allclose(
        ml.transform_from_exp_coords(m), ml.transform_from_exp_coords(x), atol=1e-12
    )


@given(unit_axes, vectors3)
def test_at_pi_the_mirror_is_the_other_sign(axis, v):
    np.testing.assert_allclose(ml.mirrored_exp_coords(axis * np.pi), -axis * np.pi, atol=1e-15)
    x = np.concatenate([axis * np.pi, v])
    m = ml.mirrored_exp_coords(x)
    np.testing.assert_allclose(m[:3], -axis * np.pi, atol=1e-15)
    # and it is the other logarithm: G(pi) v' = p with the axis reversed
    assert ml.exp_coords_close(
        ml.exp_coords_from_transform(ml.transform_from_exp_coords(x)), x, atol=1e-13, rtol=0
    )


def test_near_pi_the_mirror_is_close_to_the_other_sign_and_far_elsewhere():
    axis = np.array([1.0, 2, 2]) / 3
    for delta in (1e-12, 1e-6, 1e-3):
        w = axis * (np.pi - delta)
        assert np.abs(ml.mirrored_exp_coords(w) + w).max() <= 2 * delta * (1 + 1e-9)
    assert np.linalg.norm(ml.mirrored_exp_coords(axis * 1.0)) == pytest.approx(2 * np.pi - 1)


def test_zero_rotations_and_pure_translations_are_their_own_mirror():
    for x in ([0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 1.5, 0, -2]):
        np.testing.assert_array_equal(ml.mirrored_exp_coords(x), x)


def test_close_accepts_either_sign_at_pi_only():
    axis = np.array([0.0, 0.6, 0.8])
    assert ml.exp_coords_close(-axis * np.pi, axis * np.pi)
    assert not ml.exp_coords_close(-axis * 3.0, axis * 3.0)
    assert ml.exp_coords_close(axis * 3.0, axis * 3.0 + 1e-13)
    x = np.r_[axis * np.pi, 1.0, 2.0, 3.0]
    assert ml.exp_coords_close(ml.mirrored_exp_coords(x), x)
    assert not ml.exp_coords_close(np.r_[-axis * np.pi, 1.0, 2.0, 3.0], x)  # v must match too
    got = ml.exp_coords_close([-axis * np.pi, axis * 3.0, -axis * 3.0], axis * [[np.pi], [3], [3]])
    assert got.tolist() == [True, True, False]
    assert not ml.exp_coords_close(axis * 3.0, axis * 3.0 + 1e-6)
    assert ml.exp_coords_close(axis * 3.0, axis * 3.0 + 1e-6, atol=1e-5)


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda: ml.mirrored_exp_coords([1, 2]),
            r"x must be exponential coordinates of shape \(\.\.\., 3\) or \(\.\.\., 6\); "
            r"got a list of shape \(2,\)",
        ),
        (lambda: ml.mirrored_exp_coords("abc"), "x must be exponential coordinates"),
        (
            lambda: ml.mirrored_exp_coords([[1, 2, 3], [4]]),
            "x must be exponential coordinates.*ragged",
        ),
        (lambda: ml.mirrored_exp_coords([0, 0, np.nan]), "x must be finite"),
        (
            lambda: ml.mirrored_exp_coords([0, 0, 7.0]),
            r"theta = \|\|omega_hat theta\|\| below 2 pi; got theta = 7",
        ),
        (
            lambda: ml.exp_coords_close([0, 0, 1], [0, 0, 1, 0, 0, 0]),
            "a and b must both be rotation",
        ),
        (
            lambda: ml.exp_coords_close(np.zeros((2, 3)), np.zeros((3, 3))),
            "a and b must have batch shapes",
        ),
        (lambda: ml.exp_coords_close([0, 0, 1], [0, 0, 1], atol=-1), "atol must be non-negative"),
        (lambda: ml.exp_coords_close(None, [0, 0, 1]), "a must be exponential coordinates"),
    ],
)
def test_bad_input_is_named_and_explained(call, match):
    with pytest.raises(ValueError, match=match):
        call()
