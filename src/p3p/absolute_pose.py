"""Absolute pose from many 2D–3D correspondences with outliers: LO-RANSAC around the
complete P3P solver (``include/p3p/ransac.hpp``), and robust refinement of a pose.

>>> import numpy as np, p3p
>>> rng = np.random.default_rng(0)
>>> X = rng.uniform(-1, 1, (60, 3)) + [0, 0, 6]          # world points, camera at the origin
>>> K = np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]])
>>> px = (X / X[:, 2:]) @ K.T
>>> px = px[:, :2]
>>> px[:15] = rng.uniform(0, 640, (15, 2))              # a quarter of outliers
>>> est = p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, seed=1)
>>> est.found, est.num_inliers, bool(np.allclose(est.R, np.eye(3), atol=1e-9))
(True, 45, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional

import numpy as np

from p3p import _core
from p3p.camera import intrinsics, undistorted_normalized
from p3p.geometry import int_argument

__all__ = ["AbsolutePose", "estimate_absolute_pose", "refine_pose"]

_LOSSES = {"squared": 0, "huber": 1, "cauchy": 2, "truncated": 3}


@dataclass(frozen=True)
class AbsolutePose:
    """The result of :func:`estimate_absolute_pose`.

    ``found`` is False when no model has ``min_inliers`` inliers ("no model"): then ``R``
    and ``t`` are None and ``inliers`` is all False — never a made-up pose. ``R``, ``t``:
    cam_from_world (``λ x = R X + t``). ``inliers`` (N,) bool: error below the threshold
    under the returned pose (False for excluded rows). ``excluded``: rows left out because
    an observation or point is NaN/inf (or a pixel that cannot be undistorted).
    ``sample``: the indices of the minimal sample the winning model came from.
    ``score``: the MSAC score, ``Σ min(e², τ²)`` (pixels² or chord² for bearings).
    """

    found: bool
    R: Optional[np.ndarray]
    t: Optional[np.ndarray]
    inliers: np.ndarray
    num_inliers: int
    iterations: int
    score: float
    sample: Optional[tuple[int, int, int]]
    excluded: int


def _observations(observations: Any, K: Any, dist: Any):
    """('image', uv, fx, fy, ok) for pixels with K, ('bearings', unit rows, ok) without."""
    arr = np.asarray(observations, dtype=float)
    if K is None:
        if dist is not None:
            raise ValueError("dist needs K (pixels); bearings take neither")
        if arr.ndim == 3 and arr.shape[1] == 1:
            arr = arr[:, 0, :]
        if arr.ndim != 2 or arr.shape[1] != 3:
            raise ValueError(
                f"without K the observations are bearings of shape (N, 3), got {np.shape(observations)}; pass K for pixels"
            )
        with np.errstate(all="ignore"):
            n = np.linalg.norm(arr, axis=1)
            ok = np.all(np.isfinite(arr), axis=1) & np.isfinite(n) & (n > 0)
            unit = np.where(ok[:, None], arr / np.where(ok, n, 1)[:, None], 0.0)
        return ("bearings", np.ascontiguousarray(unit), ok)
    uv, ok = undistorted_normalized(observations, K, dist)
    fx, fy, _, _ = intrinsics(K)
    return ("image", np.ascontiguousarray(np.where(ok[:, None], uv, 0.0)), fx, fy, ok)


def _points(points: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    X = np.asarray(points, dtype=float)
    if X.ndim == 3 and X.shape[1] == 1:
        X = X[:, 0, :]
    if X.ndim != 2 or X.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {np.shape(points)}")
    if X.shape[0] != n:
        raise ValueError(f"{n} observations but {X.shape[0]} world points; expected one per point")
    return X, np.all(np.isfinite(X), axis=1)


def estimate_absolute_pose(
    observations: Any,
    points: Any,
    *,
    threshold: float,
    K: Any = None,
    dist: Any = None,
    max_iterations: int = 10000,
    min_iterations: int = 50,
    success_probability: float = 0.9999,
    seed: int = 0,
    refine: bool = True,
    loss: str = "cauchy",
    min_inliers: Optional[int] = None,
) -> AbsolutePose:
    """The camera pose best supported by N ≥ 3 correspondences, with outliers.

    ``observations``: pixels (N,2) or OpenCV's (N,1,2) with ``K`` (3×3) and optionally
    ``dist`` (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]]); or unit-free bearings (N,3) without
    ``K``. ``threshold``: the inlier bound on the reprojection error, in pixels of the
    undistorted image with ``K``, in radians between bearings without. ``points``: (N,3)
    world points. Rows with NaN/inf (or pixels the distortion model cannot invert) are
    excluded and counted in ``excluded``.

    LO-RANSAC (``include/p3p/ransac.hpp``): minimal samples solved completely by
    ``p3p::solve_checked`` (every pose of a sample scored; degenerate samples rejected by
    their status), MSAC scoring, local optimisation of each new best model, the adaptive
    stopping rule for ``success_probability`` within [``min_iterations``,
    ``max_iterations``], then (``refine``) Levenberg–Marquardt on the inliers with the
    ``loss`` ("cauchy", "huber", "truncated" or "squared", scale ``threshold``). Deterministic for a
    given ``seed``; the GIL is released. ``min_inliers``: fewer inliers than that is "no
    model" (default: the C++ ``p3p::default_min_inliers`` of the N rows not excluded, 5
    below N = 50, else ``max(6, ⌈N/20⌉)``: two or three points beyond the sample agreeing by
    chance with a wrong pose is rare at these sizes, so all-outlier data gives "no model";
    lower it to accept smaller consensus).
    """
    obs = _observations(observations, K, dist)
    ok = obs[-1]
    n = ok.shape[0]
    X, ok_points = _points(points, n)
    if n < 3:
        raise ValueError(f"need at least 3 correspondences, got {n}")
    if not (isinstance(threshold, (int, float, np.floating)) and math.isfinite(threshold) and threshold > 0):
        raise ValueError(f"threshold must be a positive finite number, got {threshold!r}")
    if loss not in _LOSSES:
        raise ValueError(f"loss must be one of {sorted(_LOSSES)}, got {loss!r}")
    if not (0 < success_probability < 1):
        raise ValueError(f"success_probability must lie in (0, 1), got {success_probability}")
    max_iterations = int_argument("max_iterations", max_iterations, 1, 2**31 - 1)
    min_iterations = int_argument("min_iterations", min_iterations, 0, max_iterations)
    seed = int_argument("seed", seed, 0, 2**64 - 1)
    # None: the core's default_min_inliers of the rows it gets (include/p3p/ransac.hpp).
    min_inliers = 0 if min_inliers is None else int_argument("min_inliers", min_inliers, 3, 2**31 - 1)
    keep = np.flatnonzero(ok & ok_points)
    excluded = n - keep.size
    mask = np.zeros(n, dtype=bool)
    if keep.size < 3:
        return AbsolutePose(False, None, None, mask, 0, 0, 0.0, None, excluded)
    Xk = np.ascontiguousarray(X[keep])
    args = (float(threshold), max_iterations, min_iterations, float(success_probability), seed, bool(refine), _LOSSES[loss], min_inliers)
    if obs[0] == "image":
        found, R, t, inl, m, iters, score, sample = _core.ransac_image(np.ascontiguousarray(obs[1][keep]), obs[2], obs[3], Xk, *args)
    else:
        found, R, t, inl, m, iters, score, sample = _core.ransac_bearings(np.ascontiguousarray(obs[1][keep]), Xk, *args)
    if not found:
        return AbsolutePose(False, None, None, mask, 0, int(iters), 0.0, None, excluded)
    mask[keep] = inl
    return AbsolutePose(True, R, t, mask, int(m), int(iters), float(score), tuple(int(keep[i]) for i in sample), excluded)


def refine_pose(
    R: Any,
    t: Any,
    observations: Any,
    points: Any,
    *,
    threshold: float,
    K: Any = None,
    dist: Any = None,
    loss: str = "cauchy",
    iterations: int = 25,
) -> tuple[np.ndarray, np.ndarray]:
    """A pose (R, t) refined by Levenberg–Marquardt on all correspondences with a robust
    ``loss`` of scale ``threshold`` (pixels with ``K``, radians without), as the final step
    of :func:`estimate_absolute_pose`. Rows with NaN/inf are left out. Returns (R, t), R a
    rotation; the input pose when nothing lowers the cost."""
    R0 = np.ascontiguousarray(np.asarray(R, dtype=float))
    t0 = np.ascontiguousarray(np.asarray(t, dtype=float).ravel())
    if R0.shape != (3, 3) or t0.shape != (3,) or not (np.all(np.isfinite(R0)) and np.all(np.isfinite(t0))):
        raise ValueError("R must be a finite (3, 3) matrix and t a finite 3-vector")
    if not np.allclose(R0.T @ R0, np.eye(3), atol=1e-6) or np.linalg.det(R0) <= 0:
        raise ValueError("R must be a rotation")
    if not (math.isfinite(threshold) and threshold > 0):
        raise ValueError(f"threshold must be a positive finite number, got {threshold!r}")
    if loss not in _LOSSES:
        raise ValueError(f"loss must be one of {sorted(_LOSSES)}, got {loss!r}")
    iterations = int_argument("iterations", iterations, 1, 2**31 - 1)
    obs = _observations(observations, K, dist)
    X, ok_points = _points(points, obs[-1].shape[0])
    keep = np.flatnonzero(obs[-1] & ok_points)
    if keep.size < 3:
        raise ValueError(f"need at least 3 finite correspondences, got {keep.size}")
    # Centre the points (the LM steps are better conditioned) and map the pose back.
    centre = X[keep].mean(axis=0)
    Xc = np.ascontiguousarray(X[keep] - centre)
    tc = np.ascontiguousarray(t0 + R0 @ centre)
    if obs[0] == "image":
        R1, t1 = _core.refine_image(np.ascontiguousarray(obs[1][keep]), obs[2], obs[3], Xc, R0, tc, float(threshold), _LOSSES[loss], iterations)
    else:
        R1, t1 = _core.refine_bearings(np.ascontiguousarray(obs[1][keep]), Xc, R0, tc, float(threshold), _LOSSES[loss], iterations)
    return R1, t1 - R1 @ centre
