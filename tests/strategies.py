"""Hypothesis strategies shared by the library's property tests."""

import numpy as np
from hypothesis import strategies as st

import modernrobotics_lib as ml

finite = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
vectors3 = st.tuples(finite, finite, finite).map(np.array)
vectors6 = st.tuples(*[finite] * 6).map(np.array)
unit_axes = vectors3.filter(lambda v: np.linalg.norm(v) > 1e-3).map(lambda v: v / np.linalg.norm(v))
angles = st.floats(0, np.pi, allow_nan=False)
# Angles from 1e-12 to pi, dense at both ends where the formulas change branch.
edge_angles = st.one_of(angles, st.floats(1e-12, 1e-3), st.floats(0, 1e-3).map(lambda d: np.pi - d))
rotations = st.tuples(unit_axes, edge_angles).map(lambda a: ml.rotation_from_axis_angle(a[0], a[1]))
transforms = st.tuples(rotations, vectors3).map(lambda a: ml.rp_to_transform(*a))
