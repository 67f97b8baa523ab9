"""The library's shared numeric kernels: element-wise building blocks and the formulas on them.

Everything here trusts its input (the public functions check it at their door, through
``_validation``), and every name here is meant to be imported by the other modules: public names
in a private module. One code path serves one item and a stack.

The formulas are written on components (x, y, z of a vector, r_ij of a matrix). For a stack
the components are arrays of the batch shape, so numpy runs each operation once over the whole
batch; for a single item they are Python floats, whose arithmetic costs far less than that of
tiny arrays. This is what makes both a batch of 10^5 and a single call fast. The functions below
take either kind and keep it.
"""

from __future__ import annotations

import math

import numpy as np


def _scalar(x) -> bool:
    return isinstance(x, (float, int))


def sqrt(x):
    return math.sqrt(x) if _scalar(x) else np.sqrt(x)


def sin(x):
    return math.sin(x) if _scalar(x) else np.sin(x)


def cos(x):
    return math.cos(x) if _scalar(x) else np.cos(x)


def arctan2(y, x):
    return math.atan2(y, x) if _scalar(y) else np.arctan2(y, x)


def absolute_max(values: list):
    """The largest |v| over a list of scalars, or element-wise over a list of arrays."""
    if _scalar(values[0]):
        return max(map(abs, values))
    return np.maximum.reduce([np.abs(v) for v in values])


#: Items per block in :func:`blockwise`: a block's temporaries stay in the CPU cache, which makes
#: a batch of 10^5 about 2.5x faster than one pass over the whole batch.
BLOCK = 8192


def blocks(a: np.ndarray, item_ndim: int) -> list[np.ndarray]:
    """The stack ``a`` of items with ``item_ndim`` dimensions, flattened, in blocks of BLOCK."""
    flat = a.reshape((-1,) + a.shape[a.ndim - item_ndim :])
    return [flat[start : start + BLOCK] for start in range(0, len(flat), BLOCK)]


def blockwise(fn, a: np.ndarray, item_ndim: int, out_item: tuple[int, ...]) -> np.ndarray:
    """``fn`` of the stack ``a``, computed block by block: a (*batch, *out_item) array."""
    batch = a.shape[: a.ndim - item_ndim]
    if math.prod(batch) <= BLOCK:
        return fn(a)
    out = np.empty((math.prod(batch),) + out_item)
    for start, block in zip(range(0, len(out), BLOCK), blocks(a, item_ndim), strict=True):
        out[start : start + BLOCK] = fn(block)  # written at once, while the block is still in cache
    return out.reshape(batch + out_item)


def components(a: np.ndarray) -> np.ndarray:
    """The entries of the last axis of ``a`` as a sequence: scalars for one item, arrays else."""
    # Contiguous components: the element-wise arithmetic runs about 1.5x faster on them.
    return a.tolist() if a.ndim == 1 else np.ascontiguousarray(np.moveaxis(a, -1, 0))


def matrix_entries(M: np.ndarray) -> list:
    """The entries of (..., n, n) matrices, row by row, as scalars or arrays of the batch shape."""
    if M.ndim == 2:
        return M.ravel().tolist()
    n = M.shape[-1]
    return [M[..., i, j] for i in range(n) for j in range(n)]


def assemble(entries: list, batch: tuple[int, ...], shape: tuple[int, ...]) -> np.ndarray:
    """A C-contiguous (*batch, *shape) array from its entries in row-major order."""
    if not batch:
        out = np.array(entries, dtype=np.float64)
        return out if len(shape) == 1 else out.reshape(shape)
    out = np.empty(batch + (len(entries),))
    for k, entry in enumerate(entries):
        out[..., k] = entry
    return out.reshape(batch + shape)


def where(condition, if_true, if_false):
    """np.where that stays a scalar for scalar input."""
    if isinstance(condition, (bool, np.bool_)):
        return if_true if condition else if_false
    return np.where(condition, if_true, if_false)


def sinc(x):
    """sin(x) / x, exactly 1 at x = 0 and accurate as x -> 0 (x >= 0)."""
    if _scalar(x):
        return math.sin(x) / x if x else 1.0
    safe = np.where(x == 0, 1.0, x)
    return np.where(x == 0, 1.0, np.sin(safe) / safe)


def safe_ratio(num, den, limit):
    """num / den, and ``limit`` where den is 0."""
    if _scalar(den):
        return num / den if den else limit
    return np.where(den == 0, limit, num / np.where(den == 0, 1.0, den))


def cross(a, b) -> tuple:
    """a x b on component triples."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    """a . b on component triples."""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def stack(vectors: list, batch: tuple[int, ...]) -> np.ndarray:
    """A (*batch, n) array from component sequences, concatenated in order."""
    return assemble([c for v in vectors for c in v], batch, (sum(len(v) for v in vectors),))


def skew3(w: np.ndarray) -> np.ndarray:
    """[w] for a checked (..., 3) float array: the (..., 3, 3) skew-symmetric matrices."""
    x, y, z = components(w)
    return assemble([0.0, -z, y, z, 0.0, -x, -y, x, 0.0], w.shape[:-1], (3, 3))


def unskew3(m: np.ndarray) -> np.ndarray:
    """The vector of the skew part of checked (..., 3, 3) matrices: vee((m - m^T) / 2)."""
    return stack([skew_part(matrix_entries(m))], m.shape[:-2])


def skew_part(r: list) -> tuple:
    """vee((R - R^T) / 2) from the row-major entries r of 3x3 matrices."""
    return (0.5 * (r[7] - r[5]), 0.5 * (r[2] - r[6]), 0.5 * (r[3] - r[1]))


def invert_transform(T: np.ndarray) -> np.ndarray:
    """[[R^T, -R^T p], [0, 1]] for a checked (..., 4, 4) stack of transforms."""
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out = np.zeros(T.shape)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -matvec(Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def rotation_entries(w) -> list:
    """The row-major entries of e^{[w]} for exponential coordinates given as components."""
    x, y, z = w
    t2 = x * x + y * y + z * z
    half = 0.5 * sqrt(t2)
    sinc_half = sinc(half)  # sin(theta/2) / (theta/2)
    a = sinc_half * cos(half)  # sin(theta) / theta
    b = 0.5 * sinc_half * sinc_half  # (1 - cos(theta)) / theta^2, without cancellation
    c = 1.0 - b * t2  # cos(theta)
    bx, by, bz = b * x, b * y, b * z
    bxy, bxz, byz = bx * y, bx * z, by * z
    ax, ay, az = a * x, a * y, a * z
    return [c + bx * x, bxy - az, bxz + ay,
            bxy + az, c + by * y, byz - ax,
            bxz - ay, byz + ax, c + bz * z]  # fmt: skip


#: The rotation log takes the axis from the symmetric part of R where cos(theta) is below this,
#: i.e. for theta > pi/2: there sin(theta) = ||vee(R - R^T)|| / 2 shrinks to 0 at pi and the axis
#: w / sin(theta) would lose all its digits, while (1 - cos(theta)) omega omega^T is >= 1 there.
LOG_SYMMETRIC_PART_BELOW_COS = 0.0


def log_entries(r: list) -> tuple:
    """omega_hat * theta, as components, from the row-major entries r of rotation matrices."""
    sin_axis = skew_part(r)  # sin(theta) * omega_hat
    s = sqrt(dot(sin_axis, sin_axis))
    c = 0.5 * (r[0] + r[4] + r[8] - 1.0)
    theta = arctan2(s, c)
    ratio = safe_ratio(theta, s, 1.0)  # theta / sin(theta)
    near_pi = c < LOG_SYMMETRIC_PART_BELOW_COS
    if not (near_pi if isinstance(near_pi, bool) else near_pi.any()):
        return tuple(ratio * k for k in sin_axis)
    axis = _axis_near_pi(r, sin_axis, c)
    return tuple(where(near_pi, theta * u, ratio * k) for u, k in zip(axis, sin_axis))


def _axis_near_pi(r: list, sin_axis: tuple, c) -> tuple:
    """The unit axis of rotations with theta > pi/2, from their symmetric part.

    (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) omega_hat omega_hat^T: its column with the
    largest diagonal entry is the best conditioned; the sign is that of sin(theta) omega_hat.
    """
    d0, d1, d2 = r[0] - c, r[4] - c, r[8] - c
    b01, b02, b12 = 0.5 * (r[1] + r[3]), 0.5 * (r[2] + r[6]), 0.5 * (r[5] + r[7])
    use0 = (d0 >= d1) & (d0 >= d2)
    use1 = (d1 > d0) & (d1 >= d2)
    col = tuple(
        where(use0, e0, where(use1, e1, e2))
        for e0, e1, e2 in ((d0, b01, b02), (b01, d1, b12), (b02, b12, d2))
    )
    norm = sqrt(dot(col, col))
    norm = where(norm > 0, norm, 1.0)  # 0 only where the branch is unused
    sign = where(dot(col, sin_axis) < 0, -1.0, 1.0) / norm
    return tuple(sign * k for k in col)


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b for (..., 3) arrays that broadcast (np.cross is slow on small arrays)."""
    batch = np.broadcast_shapes(a.shape[:-1], b.shape[:-1])
    return stack([cross(components(a), components(b))], batch)


def matvec(M: np.ndarray, v: np.ndarray) -> np.ndarray:
    """M v for (..., n, n) matrices and (..., n) vectors that broadcast."""
    return (M @ v[..., None])[..., 0]
