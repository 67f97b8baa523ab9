"""The shared input checks: every message names the argument, the expectation and what came."""

import numpy as np
import pytest

from modernrobotics_lib import _validation as v


def test_lists_and_tuples_are_accepted_and_copied_to_float():
    a = v.as_array([(1, 2, 3)], "x", (3,))
    assert a.dtype == np.float64 and a.shape == (1, 3)


def test_batch_false_refuses_stacks():
    with pytest.raises(
        ValueError, match=r"x must have shape \(3,\); got an array of shape \(2, 3\)"
    ):
        v.as_array(np.zeros((2, 3)), "x", (3,), batch=False)


@pytest.mark.parametrize(
    "value, match",
    [
        (2.5, "n must be a whole number; got 2.5"),
        ("3", "n must be a whole number; got '3'"),
        (True, "n must be a whole number; got True"),
        (-1, "n must be at least 0; got -1"),
        (None, "n must be a whole number; got None"),
        (float("nan"), "n must be a whole number"),
    ],
)
def test_as_count_refuses(value, match):
    with pytest.raises(ValueError, match=match):
        v.as_count(value, "n")


@pytest.mark.parametrize("value", [3, 3.0, np.int64(3), np.float32(3)])
def test_as_count_takes_any_integral_number(value):
    assert v.as_count(value, "n") == 3 and type(v.as_count(value, "n")) is int


def test_scalar_checks():
    assert v.as_scalar(np.float32(1.5), "x") == 1.5
    with pytest.raises(ValueError, match="x must be finite; got inf"):
        v.as_scalar(np.inf, "x")
    with pytest.raises(ValueError, match="L1 must be positive; got -2.0"):
        v.as_positive(-2, "L1")


def test_rotation_check_reports_the_worst_item_of_a_batch():
    R = np.stack([np.eye(3)] * 3)
    R[2] *= 1.1
    with pytest.raises(
        ValueError,
        match=r"R must be a rotation matrix: R\^T R differs from I by 2\.1e-01 \(at index 2\)",
    ):
        v.as_rotation(R)
    assert v.as_rotation(np.eye(3) * (1 + 1e-4), tol=1e-3).shape == (3, 3)


def test_screw_axis_check():
    assert v.as_screw_axis([0, 0, 0, 0, 0, 1]).shape == (6,)
    with pytest.raises(ValueError, match=r"S must be a screw axis.*\(at index 1\)"):
        v.as_screw_axis([[0, 0, 1, 5, 5, 5], [0, 0, 0, 0, 0, 0]])


def test_a_ragged_list_is_explained():
    with pytest.raises(
        ValueError, match="x must be an array of real numbers of shape .*; got a ragged list"
    ):
        v.as_array([[1, 2, 3], [1, 2]], "x", (3,))


def test_a_bad_item_deep_in_a_large_batch_is_named_by_its_global_index():
    """Stacks larger than one block are checked block by block, then rechecked whole on failure."""
    import modernrobotics_lib as ml
    from modernrobotics_lib._kernels import BLOCK

    R = np.broadcast_to(np.eye(3), (2, BLOCK + 10, 3, 3)).copy()
    R[1, BLOCK + 3] *= 1.01
    with pytest.raises(
        ValueError, match=rf"differs from I by 2\.0e-02 \(at index \(1, {BLOCK + 3}\)\)"
    ):
        ml.exp_coords_from_rotation(R)
    T = np.broadcast_to(np.eye(4), (BLOCK * 2 + 1, 4, 4)).copy()
    T[BLOCK * 2, 3, 0] = 0.5
    with pytest.raises(
        ValueError,
        match=rf"last row must be \[0, 0, 0, 1\]; got \[0.5, 0.0, 0.0, 1.0\] "
        rf"\(at index {BLOCK * 2}\)",
    ):
        ml.exp_coords_from_transform(T)
