"""Python front of the complete C++ solver (include/p3p/solve.hpp).

>>> import numpy as np, p3p
>>> points = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])     # R = I, t = 0: camera at the origin
>>> poses = p3p.solve(points, points)                          # bearings = the points' directions
>>> any(np.allclose(P.R, np.eye(3)) and np.allclose(P.t, 0) for P in poses)
True
"""

from __future__ import annotations

from typing import Any

import numpy as np

from p3p import _core
from p3p.geometry import Pose

__all__ = ["solve", "solve_batch"]


def solve(bearings: Any, points: Any) -> list[Pose]:
    """All poses (cam_from_world) of one instance: bearings (3,3) in the camera frame and
    world points (3,3), rows A, B, C. Bearings are normalised (any non-zero length is
    fine); zero, NaN or inf vectors and coincident or collinear points raise ValueError.
    A multiple (tangent) solution is returned once with ``multiplicity == 2`` (meaning
    "at least 2"; ``p3p.count_physical_solutions`` gives exact multiplicities)."""
    try:  # float64 arrays of shape (3, 3) go straight to the core, which validates them
        return list(map(Pose._make, _core.solve_one(bearings, points)))
    except TypeError:
        pass  # anything else (lists, other dtypes or shapes) is converted and checked here
    try:
        b = np.asarray(bearings, dtype=np.float64)
        X = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("bearings and points must be numeric arrays of shape (3, 3)") from None
    for name, arr in (("bearings", b), ("points", X)):
        if arr.shape != (3, 3):
            raise ValueError(f"{name} must have shape (3, 3), got {arr.shape}")
    return list(map(Pose._make, _core.solve_one(b, X)))


def solve_batch(bearings: Any, points: Any, threads: int | None = None):
    """All poses of N instances at once: arrays (N,3,3) of float32 or float64.

    Returns ``(counts, R, t, tangent)`` with shapes (N,), (N,4,3,3), (N,4,3), (N,4);
    slot ``k`` of instance ``i`` holds a pose iff ``k < counts[i]``; unused slots are zero.
    The GIL is released and the batch is split over ``threads`` threads (default: all
    cores). Inputs are checked for shape, dtype and finiteness; degenerate instances
    (zero bearings, collinear points) return count 0 rather than raising, so one bad row
    does not spoil a batch.
    """
    b = np.asarray(bearings)
    X = np.asarray(points)
    if b.dtype not in (np.float32, np.float64):
        b = b.astype(np.float64)
    if X.dtype != b.dtype:
        X = X.astype(b.dtype)
    for name, arr in (("bearings", b), ("points", X)):
        if arr.ndim != 3 or arr.shape[1:] != (3, 3):
            raise ValueError(f"{name} must have shape (N, 3, 3), got {arr.shape}")
    if b.shape[0] != X.shape[0]:
        raise ValueError(f"bearings has {b.shape[0]} instances but points has {X.shape[0]}")
    if not (np.all(np.isfinite(b)) and np.all(np.isfinite(X))):
        raise ValueError("bearings or points contain NaN or inf")
    if threads is not None and threads < 1:
        raise ValueError(f"threads must be >= 1, got {threads}")
    return _core.solve_batch(np.ascontiguousarray(b), np.ascontiguousarray(X), 0 if threads is None else int(threads))
