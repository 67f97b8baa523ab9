"""Input checks shared by every public function of the library.

Each public function calls one of these at its door; the math below it trusts its input. A check
returns a clean float64 array (never the caller's object, which is never modified) or raises
``ValueError`` with a message that names the argument, says what was expected and what was
received, e.g. ``R must be a rotation matrix: R^T R differs from I by 3.2e-02 (tolerance 1e-06)``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ._kernels import (
    absolute_max,
    blocks,
    components,
    cross,
    dot,
    matrix_entries,
    sqrt,
)

#: Default tolerance of the membership checks (SO(3), SE(3), unit vectors, so(3), se(3)):
#: the largest absolute element error accepted, e.g. of R^T R - I.
TOLERANCE = 1e-6


#: Longest repr of a received value quoted in an error message: the message stays one line.
RECEIVED_CHARS = 60


def received(x: Any) -> str:
    """A short description of a received value, for error messages."""
    if isinstance(x, np.ndarray):
        return f"an array of shape {x.shape}"
    if isinstance(x, (list, tuple)):
        try:
            return f"a {type(x).__name__} of shape {np.shape(x)}"
        except ValueError:
            return f"a ragged {type(x).__name__}"
    text = repr(x)
    return text if len(text) <= RECEIVED_CHARS else text[: RECEIVED_CHARS - 3] + "..."


def at_index(index: tuple[int, ...]) -> str:
    """`` (at index i)`` for an item of a batch, for error messages; empty for a single item."""
    return f" (at index {index[0] if len(index) == 1 else index})" if index else ""


def as_array(x: Any, name: str, shape: tuple[int, ...], *, batch: bool = True) -> np.ndarray:
    """Return ``x`` as a finite float64 array whose trailing dimensions are ``shape``.

    With ``batch=True`` any leading dimensions are allowed: (..., *shape).
    """
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be an array of real numbers of shape {_shape_text(shape, batch)}; "
            f"got {received(x)}"
        ) from None
    tail = a.shape[a.ndim - len(shape) :] if a.ndim >= len(shape) else None
    if tail != shape or (not batch and a.ndim != len(shape)):
        raise ValueError(f"{name} must have shape {_shape_text(shape, batch)}; got {received(x)}")
    if not _all_finite(a):
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(a))[0])
        raise ValueError(f"{name} must be finite; got {a[bad]}{at_index(bad)}")
    return a


#: Arrays of up to this many entries (one 6x6 matrix, the largest single item of the library) are
#: checked for NaN and inf by summing them as Python floats, cheaper than an isfinite pass there.
SMALL_ITEM_ENTRIES = 36


def _all_finite(a: np.ndarray) -> bool:
    # A NaN or an infinity makes the sum non-finite (an overflowing sum falls through).
    if a.size <= SMALL_ITEM_ENTRIES and math.isfinite(sum(a.ravel().tolist())):
        return True
    return bool(np.isfinite(a).all())


def _shape_text(shape: tuple[int, ...], batch: bool) -> str:
    dims = ", ".join(str(d) for d in shape)
    return f"(..., {dims})" if batch else f"({dims},)" if len(shape) == 1 else f"({dims})"


def as_scalar(x: Any, name: str) -> float:
    """Return ``x`` as a finite float."""
    try:
        value = float(np.asarray(x, dtype=np.float64).item())
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number; got {received(x)}") from None
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite; got {value}")
    return value


def as_angles(x: Any, name: str) -> np.ndarray:
    """Return ``x`` as a finite float64 array of any shape (a scalar gives a 0-d array)."""
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be a real number or an array of them; got {received(x)}"
        ) from None
    if not np.isfinite(a).all():
        raise ValueError(f"{name} must be finite; got {a[~np.isfinite(a)].flat[0]}")
    return a


def as_pitch(x: Any, name: str) -> np.ndarray:
    """Return ``x`` as a float array of screw pitches: finite, or +-inf for a pure translation."""
    try:
        pitch = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        pitch = np.array(np.nan)
    if np.isnan(pitch).any():
        raise ValueError(
            f"{name} must be a real number (np.inf for a pure translation); got {received(x)}"
        )
    return pitch


def as_positive(x: Any, name: str) -> float:
    """Return ``x`` as a finite float > 0."""
    value = as_scalar(x, name)
    if value <= 0:
        raise ValueError(f"{name} must be positive; got {value}")
    return value


def as_nonnegative(x: Any, name: str) -> float:
    """Return ``x`` as a finite float >= 0 (e.g. a tolerance, where 0 means exact)."""
    value = as_scalar(x, name)
    if value < 0:
        raise ValueError(f"{name} must be non-negative; got {value}")
    return value


def as_count(x: Any, name: str, minimum: int = 0) -> int:
    """Return ``x`` as an int >= ``minimum``; integral floats and numpy integers are accepted."""
    if isinstance(x, (bool, np.bool_, str, bytes)):
        raise ValueError(f"{name} must be a whole number; got {x!r}")
    try:
        value = float(x)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a whole number; got {received(x)}") from None
    if not value.is_integer():
        raise ValueError(f"{name} must be a whole number; got {x!r}")
    if value < minimum:
        raise ValueError(f"{name} must be at least {minimum}; got {int(value)}")
    return int(value)


def _worst(err: np.ndarray) -> tuple[float, tuple[int, ...]]:
    """The largest error of a batch and the batch index where it occurs."""
    if err.ndim == 0:
        return float(err), ()
    index = np.unravel_index(np.argmax(err), err.shape)
    return float(err[index]), tuple(int(i) for i in index)


def in_so3(R: np.ndarray, tol: float) -> np.ndarray:
    """Per matrix of a float (..., 3, 3) stack: R^T R = I within ``tol`` and det R > 0."""
    return np.asarray(_in_so3(matrix_entries(R), tol))


def in_se3(T: np.ndarray, tol: float) -> np.ndarray:
    """Per matrix of a float (..., 4, 4) stack: last row (0, 0, 0, 1) and rotation part in SO(3)."""
    r = matrix_entries(T)
    return np.asarray((_last_row_error(r) <= tol) & _in_so3(rotation_block(r), tol))


def _in_so3(r: list, tol: float):
    return (_orthogonality_error(r) <= tol) & (_determinant3(r) > 0)


def rotation_block(r: list) -> list:
    """The entries of the 3x3 block of 4x4 matrices, from their 16 row-major entries."""
    return r[0:3] + r[4:7] + r[8:11]


def _last_row_error(r: list):
    """max |last row - (0, 0, 0, 1)| from the 16 row-major entries of 4x4 matrices."""
    return absolute_max([r[12], r[13], r[14], r[15] - 1.0])


def _orthogonality_error(r: list):
    """max |R^T R - I| from the row-major entries of 3x3 matrices: 6 column dot products."""
    a, b, c, d, e, f, g, h, i = r  # columns (a, d, g), (b, e, h), (c, f, i)
    return absolute_max(
        [
            a * a + d * d + g * g - 1.0,
            b * b + e * e + h * h - 1.0,
            c * c + f * f + i * i - 1.0,
            a * b + d * e + g * h,
            a * c + d * f + g * i,
            b * c + e * f + h * i,
        ]
    )


def determinant3(R: np.ndarray) -> np.ndarray:
    """det of each matrix of a (..., 3, 3) stack, as the triple product (r0 x r1) . r2."""
    return np.asarray(_determinant3(matrix_entries(R)))


def _determinant3(r: list):
    return dot(cross(r[0:3], r[3:6]), r[6:9])


def _any_above(values, limit: float) -> bool:
    return values > limit if isinstance(values, float) else bool((values > limit).any())


def check_rotation(r: list, name: str, tol: float) -> None:
    """Raise unless the 3x3 matrices with row-major entries ``r`` are in SO(3) within ``tol``."""
    errors = _orthogonality_error(r)
    if _any_above(errors, tol):
        err, index = _worst(np.asarray(errors))
        raise ValueError(
            f"{name} must be a rotation matrix: {name}^T {name} differs from I by {err:.1e}"
            f"{at_index(index)} (tolerance {tol:.0e})"
        )
    det = _determinant3(r)
    if _any_above(-det, 0.0):
        index = _worst(-np.asarray(det))[1]
        raise ValueError(
            f"{name} must be a rotation matrix: determinant -1{at_index(index)}, "
            "a reflection, not a rotation"
        )


def check_blockwise(check, a: np.ndarray, item_ndim: int) -> None:
    """Run ``check`` on the stack ``a`` block by block (fast: the blocks stay in cache); when a
    block fails, run it on the whole stack, so that the message names the worst item's index."""
    parts = blocks(a, item_ndim) if a.ndim > item_ndim else [a]
    if len(parts) == 1:
        check(a)
    elif not all(_passes(check, part) for part in parts):
        check(a)  # fails again, naming the worst item of the whole stack


def _passes(check, part: np.ndarray) -> bool:
    try:
        check(part)
    except ValueError:
        return False
    return True


def as_rotation(R: Any, name: str = "R", tol: float = TOLERANCE) -> np.ndarray:
    """Return ``R`` as a (..., 3, 3) float array of rotation matrices, or raise."""
    a = as_array(R, name, (3, 3))
    check_blockwise(lambda part: check_rotation(matrix_entries(part), name, tol), a, 2)
    return a


def as_transform(T: Any, name: str = "T", tol: float = TOLERANCE) -> np.ndarray:
    """Return ``T`` as a (..., 4, 4) float array of matrices in SE(3), or raise."""
    a = as_array(T, name, (4, 4))
    check_blockwise(lambda part: check_transform(part, name, tol), a, 2)
    return a


def check_transform(a: np.ndarray, name: str, tol: float) -> None:
    """Raise unless every matrix of the (..., 4, 4) float stack ``a`` is in SE(3) within ``tol``."""
    r = matrix_entries(a)
    errors = _last_row_error(r)
    if _any_above(errors, tol):
        index = _worst(np.asarray(errors))[1]
        row = np.round(a[index][3], 6).tolist()
        raise ValueError(
            f"{name} must be a transformation matrix: its last row must be [0, 0, 0, 1]; "
            f"got {row}{at_index(index)}"
        )
    check_rotation(rotation_block(r), f"the rotation part of {name}", tol)


def as_unit_vector(x: Any, name: str, size: int = 3, tol: float = TOLERANCE) -> np.ndarray:
    """Return ``x`` as a (..., size) float array of unit vectors, or raise."""
    a = as_array(x, name, (size,))
    c = components(a)
    norm = sqrt(sum(k * k for k in c))
    if _any_above(abs(norm - 1.0), tol):
        norm = np.asarray(norm)
        index = _worst(np.abs(norm - 1.0))[1]
        got = "the zero vector" if norm[index] == 0 else f"norm {norm[index]:.6g}"
        raise ValueError(f"{name} must be a unit vector (norm 1); got {got}{at_index(index)}")
    return a


def as_nonzero_vector(x: Any, name: str, size: int = 3) -> np.ndarray:
    """Return ``x`` as a (..., size) float array with no zero vector in it, or raise."""
    a = as_array(x, name, (size,))
    norm = (a * a).sum(axis=-1)
    if norm.min(initial=1.0) == 0:
        raise ValueError(
            f"{name} must be a nonzero vector; got the zero vector{at_index(_worst(norm == 0)[1])}"
        )
    return a


def as_screw_axis(S: Any, name: str = "S", tol: float = TOLERANCE) -> np.ndarray:
    """Return ``S`` as a (..., 6) float array of unit screw axes, or raise.

    A unit screw axis has ||omega|| = 1, or omega = 0 and ||v|| = 1 (pure translation).
    """
    a = as_array(S, name, (6,))
    c = components(a)
    w_norm, v_norm = sqrt(dot(c[0:3], c[0:3])), sqrt(dot(c[3:6], c[3:6]))
    ok = (abs(w_norm - 1) <= tol) | ((w_norm <= tol) & (abs(v_norm - 1) <= tol))
    if not (ok if isinstance(ok, bool) else ok.all()):
        w_norm, v_norm = np.asarray(w_norm), np.asarray(v_norm)
        index = _worst(~np.asarray(ok))[1]
        raise ValueError(
            f"{name} must be a screw axis with ||omega|| = 1, or omega = 0 and ||v|| = 1; "
            f"got ||omega|| = {w_norm[index]:.6g}, ||v|| = {v_norm[index]:.6g}{at_index(index)}"
        )
    return a


def as_so3_matrix(M: Any, name: str, tol: float = TOLERANCE) -> np.ndarray:
    """Return ``M`` as a (..., 3, 3) float array of skew-symmetric matrices, or raise."""
    a = as_array(M, name, (3, 3))
    check_skew(matrix_entries(a), name, tol)
    return a


def check_skew(r: list, name: str, tol: float) -> None:
    """Raise unless the 3x3 matrices with row-major entries ``r`` satisfy M + M^T = 0."""
    errors = absolute_max([2 * r[0], 2 * r[4], 2 * r[8], r[1] + r[3], r[2] + r[6], r[5] + r[7]])
    if _any_above(errors, tol):
        err, index = _worst(np.asarray(errors))
        raise ValueError(
            f"{name} must be skew-symmetric (in so(3)): {name} + {name}^T differs from 0 "
            f"by {err:.1e}{at_index(index)} (tolerance {tol:.0e})"
        )


def as_se3_matrix(M: Any, name: str, tol: float = TOLERANCE) -> np.ndarray:
    """Return ``M`` as a (..., 4, 4) float array of se(3) matrices [[w], v; 0, 0], or raise."""
    a = as_array(M, name, (4, 4))
    r = matrix_entries(a)
    errors = absolute_max(r[12:16])
    if _any_above(errors, tol):
        index = _worst(np.asarray(errors))[1]
        raise ValueError(
            f"{name} must be in se(3): its last row must be [0, 0, 0, 0]; "
            f"got {np.round(a[index][3], 6).tolist()}{at_index(index)}"
        )
    check_skew(rotation_block(r), f"the rotation part of {name}", tol)
    return a
