"""Element-wise building blocks for the formulas: one code path for one item and for a stack.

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
    flat = a.reshape((-1,) + a.shape[a.ndim - item_ndim:])
    return [flat[start:start + BLOCK] for start in range(0, len(flat), BLOCK)]


def blockwise(fn, a: np.ndarray, item_ndim: int, out_item: tuple[int, ...]) -> np.ndarray:
    """``fn`` of the stack ``a``, computed block by block: a (*batch, *out_item) array."""
    batch = a.shape[:a.ndim - item_ndim]
    if math.prod(batch) <= BLOCK:
        return fn(a)
    out = np.empty((math.prod(batch),) + out_item)
    for start, block in zip(range(0, len(out), BLOCK), blocks(a, item_ndim), strict=True):
        out[start:start + BLOCK] = fn(block)  # written at once, while the block is still in cache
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


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b for (..., 3) arrays that broadcast (np.cross is slow on small arrays)."""
    batch = np.broadcast_shapes(a.shape[:-1], b.shape[:-1])
    return stack([cross(components(a), components(b))], batch)


def matvec(M: np.ndarray, v: np.ndarray) -> np.ndarray:
    """M v for (..., n, n) matrices and (..., n) vectors that broadcast."""
    return (M @ v[..., None])[..., 0]
