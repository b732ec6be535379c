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
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np

from p3p import _core
from p3p.camera import bearings_from_pixels, camera_model, intrinsics, is_camera_dict, pixel_rows, undistorted_normalized
from p3p.certify import certified_noise_radius
from p3p.geometry import int_argument

__all__ = ["AbsolutePose", "PoseStatistics", "estimate_absolute_pose", "refine_pose"]

_LOSSES = {"squared": 0, "huber": 1, "cauchy": 2, "truncated": 3}


@dataclass(frozen=True)
class PoseStatistics:
    """How :func:`estimate_absolute_pose` got its answer (``p3p::RansacResult``'s names):
    ``iterations`` minimal samples drawn, ``refinements`` Levenberg–Marquardt runs (local
    optimisations and the final refinement), ``inlier_ratio`` inliers over the rows given
    to the core, ``score`` the MSAC score, ``time`` the core's wall time in seconds,
    ``excluded`` rows left out (NaN/inf or not undistortable), ``not_undistorted`` those of
    them whose pixel the camera model could not invert."""

    iterations: int
    refinements: int
    inlier_ratio: float
    score: float
    time: float
    excluded: int
    not_undistorted: int


@dataclass(frozen=True)
class AbsolutePose:
    """The result of :func:`estimate_absolute_pose`.

    ``found`` is False when no model has ``min_inliers`` inliers ("no model"): then ``R``,
    ``t`` and the values derived from them are None and ``inliers`` is all False — never a
    made-up pose. ``R``, ``t``: cam_from_world (``λ x = R X + t``); ``quaternion`` of R,
    (w, x, y, z) with w ≥ 0; ``camera_centre`` ``-Rᵀ t`` in the world frame; ``rvec`` OpenCV's
    rotation vector (``cv2.Rodrigues(rvec)[0] == R``, ``tvec = t``). ``inliers`` (N,) bool:
    error below the threshold under the returned pose (False for excluded rows), and
    ``inlier_indices`` the same as row indices. ``excluded``: rows left out because an
    observation or point is NaN/inf or a pixel cannot be undistorted.
    ``sample``: the indices of the minimal sample the winning model came from (None when
    it is the initial pose's). ``score``: the MSAC score, ``Σ min(e², τ²)`` (pixels² or
    chord² for bearings).

    ``covariance`` (6×6, or None where it is not defined: no model, ``refine=False``, fewer
    than 4 inliers, a degenerate configuration): the covariance of ``(ω, δt)``, the left
    perturbation in the camera frame, ``R_true ≈ exp([ω]×) R``, ``t_true ≈ t + δt`` (rows
    ω_x ω_y ω_z δt_x δt_y δt_z; ω in radians, δt in world units), ``σ² (JᵀJ)⁻¹`` from the
    normal equations at the refined pose on its inliers, ``sigma`` (pixels, radians for
    bearings) given or estimated from the inliers' residuals (``include/p3p/covariance.hpp``).
    The camera centre's covariance follows from ``c = -Rᵀ t``. ``statistics``: a
    :class:`PoseStatistics`. ``sample_stability``: the stability radius of the winning
    minimal sample (:func:`p3p.certified_noise_radius`): every observation of the
    sample may move by this much and the sample keeps its number of poses — in pixels for
    pixel observations (certified for a pinhole camera, whose bearings move by at most a
    pixel step over the smaller focal length; to first order with distortion), in radians
    for bearings; 0.0 where the sample's own count is critical, None without a sample.
    A small value says the winning model came from a sample near a configuration where
    P3P's solutions merge or vanish (the danger cylinder).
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
    inlier_indices: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    quaternion: Optional[np.ndarray] = None
    camera_centre: Optional[np.ndarray] = None
    rvec: Optional[np.ndarray] = None
    covariance: Optional[np.ndarray] = None
    sigma: Optional[float] = None
    statistics: Optional[PoseStatistics] = None
    sample_stability: Optional[float] = None


def _observations(observations: Any, K: Any, dist: Any, camera: Any = None):
    """('image', uv, fx, fy, ok) for pixels with K, ('camera', pixels, bearings, model,
    params, ok) with a camera dict, ('bearings', unit rows, ok) with neither."""
    if camera is not None or is_camera_dict(K):
        if K is not None and camera is not None:
            raise ValueError("give K (and dist) or camera, not both")
        if dist is not None:
            raise ValueError("a camera dict carries its distortion: pass no dist")
        camera = K if camera is None else camera
        model, params = camera_model(camera)
        if model in ("SIMPLE_PINHOLE", "PINHOLE"):  # no distortion: the pixels' errors are those of the image path
            f = params[:1] * 2 if model == "SIMPLE_PINHOLE" else params[:2]
            c = params[1:3] if model == "SIMPLE_PINHOLE" else params[2:4]
            return _observations(observations, np.array([[f[0], 0, c[0]], [0, f[1], c[1]], [0, 0, 1.0]]), None)
        px = np.ascontiguousarray(pixel_rows(observations))
        rays, ok = _core.camera_bearings(px, model, params)
        return ("camera", px if ok.all() else np.where(ok[:, None], px, 0.0), rays, model, params, ok)
    arr = np.asarray(observations, dtype=float)
    if K is None:
        if dist is not None:
            raise ValueError("dist needs K (pixels); bearings take neither")
        if arr.ndim == 3 and arr.shape[1] == 1:
            arr = arr[:, 0, :]
        if arr.ndim != 2 or arr.shape[1] != 3:
            raise ValueError(
                f"without K or camera the observations are bearings of shape (N, 3), got {np.shape(observations)}; "
                "pass K or camera for pixels"
            )
        with np.errstate(all="ignore"):
            n = np.linalg.norm(arr, axis=1)
            ok = np.all(np.isfinite(arr), axis=1) & np.isfinite(n) & (n > 0)
            unit = np.where(ok[:, None], arr / np.where(ok, n, 1)[:, None], 0.0)
        return ("bearings", np.ascontiguousarray(unit), ok)
    uv, ok = undistorted_normalized(observations, K, dist)
    fx, fy, _, _ = intrinsics(K)
    return ("image", np.ascontiguousarray(np.where(ok[:, None], uv, 0.0)), fx, fy, ok)


def _not_undistorted(obs, observations) -> int:
    """Rows whose observation is finite but the camera model could not invert."""
    if obs[0] == "bearings" or obs[-1].all():
        return 0
    finite = np.all(np.isfinite(pixel_rows(observations)), axis=1)
    return int(np.count_nonzero(finite & ~obs[-1]))


def _points(points: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    X = np.asarray(points, dtype=float)
    if X.ndim == 3 and X.shape[1] == 1:
        X = X[:, 0, :]
    if X.ndim != 2 or X.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {np.shape(points)}")
    if X.shape[0] != n:
        raise ValueError(f"{n} observations but {X.shape[0]} world points; expected one per point")
    return X, np.all(np.isfinite(X), axis=1)


def _pose_argument(pose: Any) -> Optional[tuple[np.ndarray, np.ndarray]]:
    """(R, t) of an initial pose given as a p3p.Pose (anything with R and t) or a pair."""
    if pose is None:
        return None
    R, t = (pose.R, pose.t) if hasattr(pose, "R") and hasattr(pose, "t") else pose
    R0 = np.ascontiguousarray(np.asarray(R, dtype=float))
    t0 = np.ascontiguousarray(np.asarray(t, dtype=float).ravel())
    if R0.shape != (3, 3) or t0.shape != (3,) or not (np.all(np.isfinite(R0)) and np.all(np.isfinite(t0))):
        raise ValueError("the pose's R must be a finite (3, 3) matrix and t a finite 3-vector")
    if not np.allclose(R0.T @ R0, np.eye(3), atol=1e-6) or np.linalg.det(R0) <= 0:
        raise ValueError("the pose's R must be a rotation")
    return R0, t0


def estimate_absolute_pose(
    observations: Any,
    points: Any,
    *,
    threshold: float,
    K: Any = None,
    dist: Any = None,
    camera: Any = None,
    max_iterations: int = 10000,
    min_iterations: int = 50,
    success_probability: float = 0.9999,
    seed: int = 0,
    refine: bool = True,
    loss: str = "cauchy",
    min_inliers: Optional[int] = None,
    initial_pose: Any = None,
    sigma: Optional[float] = None,
) -> AbsolutePose:
    """The camera pose best supported by N ≥ 3 correspondences, with outliers.

    ``observations``: pixels (N,2) or OpenCV's (N,1,2) with ``K`` (3×3) and optionally
    ``dist`` (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]]), or with ``camera``, a COLMAP/PoseLib
    camera dict (:mod:`p3p.camera`: SIMPLE_PINHOLE … OPENCV_FISHEYE, FULL_OPENCV; a dict in
    ``K``'s place is taken as ``camera``); or unit-free bearings (N,3) with neither.
    ``threshold``: the inlier bound on the reprojection error: with ``camera`` in pixels of
    the image itself (distorted), with ``K`` in pixels of the undistorted image, in radians
    between bearings without either. ``points``: (N,3) world points. Rows with NaN/inf (or
    pixels the distortion model cannot invert) are excluded and counted in ``excluded``
    (``statistics.not_undistorted`` for the latter).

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

    ``initial_pose`` (a :class:`p3p.Pose` or ``(R, t)``, cam_from_world) **seeds the
    sampling**: it is scored and locally optimised before the first sample, as a sample's
    pose would be, so it is the answer unless a sample does better, and the stopping rule
    starts from its inlier ratio (``min_iterations`` still hold). With ``max_iterations=0``
    (and ``min_iterations=0``) nothing is sampled: the initial pose is **refined only**.
    ``sigma``: the noise level for ``covariance`` (pixels, radians for bearings); None
    estimates it from the final inliers' residuals.
    """
    obs = _observations(observations, K, dist, camera)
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
    initial = _pose_argument(initial_pose)
    max_iterations = int_argument("max_iterations", max_iterations, 0 if initial is not None else 1, 2**31 - 1)
    min_iterations = int_argument("min_iterations", min_iterations, 0, max_iterations)
    seed = int_argument("seed", seed, 0, 2**64 - 1)
    if sigma is not None and not (isinstance(sigma, (int, float, np.floating)) and math.isfinite(sigma) and sigma > 0):
        raise ValueError(f"sigma must be a positive finite number or None, got {sigma!r}")
    # None: the core's default_min_inliers of the rows it gets (include/p3p/ransac.hpp).
    min_inliers = 0 if min_inliers is None else int_argument("min_inliers", min_inliers, 3, 2**31 - 1)
    keep = np.flatnonzero(ok & ok_points)
    excluded = n - keep.size
    not_undistorted = _not_undistorted(obs, observations)
    mask = np.zeros(n, dtype=bool)
    if keep.size < 3:
        stats = PoseStatistics(0, 0, 0.0, 0.0, 0.0, excluded, not_undistorted)
        return AbsolutePose(False, None, None, mask, 0, 0, 0.0, None, excluded, statistics=stats)
    Xk = np.ascontiguousarray(X[keep])
    options = dict(threshold=float(threshold), max_iterations=max_iterations, min_iterations=min_iterations,
                   success_probability=float(success_probability), seed=seed, refine=bool(refine), loss=_LOSSES[loss],
                   min_inliers=min_inliers, sigma=0.0 if sigma is None else float(sigma))
    if obs[0] == "image":
        r = _core.ransac_image(np.ascontiguousarray(obs[1][keep]), obs[2], obs[3], Xk, options, initial)
    elif obs[0] == "camera":
        r = _core.ransac_camera(np.ascontiguousarray(obs[1][keep]), np.ascontiguousarray(obs[2][keep]), obs[3], obs[4], Xk,
                                options, initial)
    else:
        r = _core.ransac_bearings(np.ascontiguousarray(obs[1][keep]), Xk, options, initial)
    stats = PoseStatistics(int(r["iterations"]), int(r["refinements"]), float(r["inlier_ratio"]), float(r["score"]),
                           float(r["seconds"]), excluded, not_undistorted)
    if not r["found"]:
        return AbsolutePose(False, None, None, mask, 0, stats.iterations, 0.0, None, excluded, statistics=stats)
    mask[keep] = r["inliers"]
    sample = None if r["sample"][0] < 0 else tuple(int(keep[i]) for i in r["sample"])
    return AbsolutePose(True, r["R"], r["t"], mask, int(r["num_inliers"]), stats.iterations, stats.score, sample, excluded,
                        inlier_indices=keep[r["inlier_indices"]], quaternion=r["quaternion"],
                        camera_centre=r["camera_centre"], rvec=r["rvec"], covariance=r["covariance"],
                        sigma=float(r["sigma"]) if r["covariance"] is not None else None, statistics=stats,
                        sample_stability=None if sample is None else _sample_stability(observations, obs, X, sample, K, dist))


def _sample_stability(observations: Any, obs, X: np.ndarray, sample: tuple[int, int, int], K: Any, dist: Any) -> float:
    """The winning sample's certified noise radius, in the observations' unit (see
    AbsolutePose.sample_stability)."""
    rows = list(sample)
    if obs[0] == "bearings":
        return certified_noise_radius(obs[1][rows], X[rows])
    if obs[0] == "image" and dist is None:
        # A pixel step d moves a pinhole bearing by at most d / min(fx, fy) radians (the
        # inverse gnomonic map is 1-Lipschitz), so the radius in pixels is certified.
        b = np.column_stack([obs[1][rows], np.ones(3)])
        return certified_noise_radius(b, X[rows]) * min(obs[2], obs[3]) * (1 - 1e-12)
    # With distortion: the bearings' largest first-order move per pixel, by central differences.
    px = pixel_rows(observations)[rows]
    if obs[0] == "image":
        rays = lambda p: bearings_from_pixels(p, K, dist)  # noqa: E731
        b = rays(px)
    else:
        rays = lambda p: _core.camera_bearings(np.ascontiguousarray(p), obs[3], obs[4])[0]  # noqa: E731
        b = obs[2][rows]
    h = 1e-3
    gain = 0.0
    for k in range(2):
        step = np.zeros((3, 2))
        step[:, k] = h
        plus, minus = rays(px + step), rays(px - step)
        plus = plus / np.linalg.norm(plus, axis=1)[:, None]
        minus = minus / np.linalg.norm(minus, axis=1)[:, None]
        gain = max(gain, float(np.max(np.linalg.norm(plus - minus, axis=1))) / (2 * h))
    return certified_noise_radius(b, X[rows]) / gain if gain > 0 else 0.0


def refine_pose(
    R: Any,
    t: Any,
    observations: Any,
    points: Any,
    *,
    threshold: float,
    K: Any = None,
    dist: Any = None,
    camera: Any = None,
    loss: str = "cauchy",
    iterations: int = 25,
) -> tuple[np.ndarray, np.ndarray]:
    """A pose (R, t) refined by Levenberg–Marquardt on all correspondences with a robust
    ``loss`` of scale ``threshold`` (pixels with ``K`` or ``camera``, radians without), as the final step
    of :func:`estimate_absolute_pose`. Rows with NaN/inf are left out. Returns (R, t), R a
    rotation; the input pose when nothing lowers the cost."""
    R0, t0 = _pose_argument((R, t))
    if not (math.isfinite(threshold) and threshold > 0):
        raise ValueError(f"threshold must be a positive finite number, got {threshold!r}")
    if loss not in _LOSSES:
        raise ValueError(f"loss must be one of {sorted(_LOSSES)}, got {loss!r}")
    iterations = int_argument("iterations", iterations, 1, 2**31 - 1)
    obs = _observations(observations, K, dist, camera)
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
    elif obs[0] == "camera":
        R1, t1 = _core.refine_camera(np.ascontiguousarray(obs[1][keep]), obs[3], obs[4], Xc, R0, tc, float(threshold), _LOSSES[loss], iterations)
    else:
        R1, t1 = _core.refine_bearings(np.ascontiguousarray(obs[1][keep]), Xc, R0, tc, float(threshold), _LOSSES[loss], iterations)
    return R1, t1 - R1 @ centre
