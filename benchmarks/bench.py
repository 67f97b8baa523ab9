"""Accuracy and speed of the library's exp and log, side by side with scipy and modern_robotics.

Run with ``make bench``. Prints a Markdown table (docs/benchmarks.md shows the latest one):

* accuracy: max abs element error of exp(log(R)) vs R and log(exp(w)) vs w over 2,000 random
  axes in each band of theta; at theta = pi exactly, either sign of the axis counts as right;
* speed: microseconds per item, batched over 10^5 items (ours and scipy), and per call for
  modern_robotics; ratios in the last columns.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings

import modern_robotics as mr_book
import numpy as np
from scipy.spatial.transform import RigidTransform, Rotation

import modernrobotics_lib as ml
from modernrobotics_lib import mr as ml_mr

AXES = 2000
BANDS = {
    "generic": lambda rng, n: rng.uniform(1e-3, np.pi - 1e-3, n),
    "tiny [1e-12, 1e-4]": lambda rng, n: 10 ** rng.uniform(-12, -4, n),
    "pi - [1e-12, 1e-3]": lambda rng, n: np.pi - 10 ** rng.uniform(-12, -3, n),
    "pi exactly": lambda rng, n: np.full(n, np.pi),
}


def random_exp_coords(rng: np.random.Generator, band: str, n: int) -> np.ndarray:
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    return axes * BANDS[band](rng, n)[:, None]


def err_up_to_sign(got: np.ndarray, want: np.ndarray, either_sign: bool) -> np.ndarray:
    """Max abs error of each item; with ``either_sign`` (theta = pi exactly, where both signs of
    the axis are right) against ``want`` or its mirror ``ml.mirrored_exp_coords``, the closer."""
    e = np.abs(got - want).max(axis=-1)
    if not either_sign:
        return e
    return np.minimum(e, np.abs(got - ml.mirrored_exp_coords(want)).max(axis=-1))


def accuracy_rows(rng: np.random.Generator) -> list[tuple[str, str, dict[str, float]]]:
    rows = []
    impls3 = {
        "ours": (ml.rotation_from_exp_coords, ml.exp_coords_from_rotation),
        "scipy": (
            lambda w: Rotation.from_rotvec(w).as_matrix(),
            lambda R: Rotation.from_matrix(R).as_rotvec(),
        ),
        "modern_robotics": (
            lambda w: np.array([mr_book.MatrixExp3(mr_book.VecToso3(x)) for x in w]),
            lambda R: np.array([mr_book.so3ToVec(mr_book.MatrixLog3(x)) for x in R]),
        ),
    }
    impls6 = {
        "ours": (ml.transform_from_exp_coords, ml.exp_coords_from_transform),
        "scipy": (
            lambda x: RigidTransform.from_exp_coords(x).as_matrix(),
            lambda T: RigidTransform.from_matrix(T).as_exp_coords(),
        ),
        "modern_robotics": (
            lambda x: np.array([mr_book.MatrixExp6(mr_book.VecTose3(y)) for y in x]),
            lambda T: np.array([mr_book.se3ToVec(mr_book.MatrixLog6(y)) for y in T]),
        ),
    }
    for band in BANDS:
        w = random_exp_coords(rng, band, AXES)
        x = np.concatenate([w, rng.normal(size=(AXES, 3))], axis=1)
        for group, impls, arg in (("SO(3)", impls3, w), ("SE(3)", impls6, x)):
            errors = {}
            for name, (exp, log) in impls.items():
                M = (
                    ml.rotation_from_exp_coords(arg)
                    if group == "SO(3)"
                    else ml.transform_from_exp_coords(arg)
                )
                with warnings.catch_warnings(), np.errstate(all="ignore"):
                    warnings.simplefilter("ignore")
                    e1 = np.abs(exp(log(M)) - M).max()
                    e2 = err_up_to_sign(log(exp(arg)), arg, band == "pi exactly").max()
                errors[name] = float(np.nanmax([e1, e2])) if np.isfinite([e1, e2]).all() else np.nan
            rows.append((group, band, errors))
    return rows


def per_item(fn, arg, n_items: int, repeat: int = 5) -> float:
    """Best-of-``repeat`` time per item in microseconds."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn(arg)
        best = min(best, time.perf_counter() - t0)
    return best / n_items * 1e6


def per_call(fn, args, repeat: int = 3) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for a in args:
            fn(a)
        best = min(best, time.perf_counter() - t0)
    return best / len(args) * 1e6


def speed_rows(
    rng: np.random.Generator, n: int, n_calls: int
) -> list[tuple[str, dict[str, float]]]:
    w = random_exp_coords(rng, "generic", n)
    x = np.concatenate([w, rng.normal(size=(n, 3))], axis=1)
    R, T = ml.rotation_from_exp_coords(w), ml.transform_from_exp_coords(x)
    so3m, se3m = ml.skew(w[:n_calls]), ml.twist_to_se3(x[:n_calls])
    cases = {
        "rotation exp": (
            ml.rotation_from_exp_coords,
            w,
            lambda a: Rotation.from_rotvec(a).as_matrix(),
            mr_book.MatrixExp3,
            so3m,
            ml_mr.MatrixExp3,
        ),
        "rotation log": (
            ml.exp_coords_from_rotation,
            R,
            lambda a: Rotation.from_matrix(a).as_rotvec(),
            mr_book.MatrixLog3,
            R[:n_calls],
            ml_mr.MatrixLog3,
        ),
        "transform exp": (
            ml.transform_from_exp_coords,
            x,
            lambda a: RigidTransform.from_exp_coords(a).as_matrix(),
            mr_book.MatrixExp6,
            se3m,
            ml_mr.MatrixExp6,
        ),
        "transform log": (
            ml.exp_coords_from_transform,
            T,
            lambda a: RigidTransform.from_matrix(a).as_exp_coords(),
            mr_book.MatrixLog6,
            T[:n_calls],
            ml_mr.MatrixLog6,
        ),
    }
    rows = []
    for name, (ours, data, scipy_fn, book_fn, book_args, facade_fn) in cases.items():
        rows.append(
            (
                name,
                {
                    "ours batched": per_item(ours, data, n),
                    "scipy batched": per_item(scipy_fn, data, n),
                    "mr per call": per_call(book_fn, book_args),
                    "ours per call": per_call(facade_fn, book_args),
                },
            )
        )
    return rows


def import_time() -> float:
    import subprocess

    code = (
        "import time; t = time.perf_counter(); import modernrobotics_lib; "
        "print(time.perf_counter() - t)"
    )
    times = [
        float(
            subprocess.run(
                [sys.executable, "-c", code], capture_output=True, text=True, check=True
            ).stdout
        )
        for _ in range(5)
    ]
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--items", type=int, default=100_000, help="batch size for the speed table")
    parser.add_argument("--calls", type=int, default=2_000, help="single calls timed per function")
    args = parser.parse_args()
    rng = np.random.default_rng(2024)

    print(
        "Accuracy: max abs element error of exp(log(M)) and log(exp(x)), "
        f"{AXES} random axes a band\n"
    )
    print("| group | theta band | ours | scipy | modern_robotics 1.1.1 |")
    print("|---|---|---|---|---|")
    for group, band, e in accuracy_rows(rng):
        print(
            f"| {group} | {band} | {e['ours']:.1e} | {e['scipy']:.1e} "
            f"| {e['modern_robotics']:.1e} |"
        )

    print(
        f"\nSpeed: microseconds per item ({args.items:,} items batched; "
        f"{args.calls:,} single calls)\n"
    )
    print(
        "| function | ours batched | scipy batched | ours / scipy | mr per call "
        "| mr / ours batched "
        "| ours per call (mr facade) | mr / ours per call |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name, t in speed_rows(rng, args.items, args.calls):
        print(
            f"| {name} | {t['ours batched']:.3f} | {t['scipy batched']:.3f} "
            f"| {t['ours batched'] / t['scipy batched']:.2f} | {t['mr per call']:.1f} "
            f"| {t['mr per call'] / t['ours batched']:.0f}x | {t['ours per call']:.1f} "
            f"| {t['mr per call'] / t['ours per call']:.2f}x |"
        )
    print(
        f"\nImport: `import modernrobotics_lib` takes {import_time():.3f} s "
        f"(best of 5 fresh interpreters); matplotlib is not imported."
    )


if __name__ == "__main__":
    main()
