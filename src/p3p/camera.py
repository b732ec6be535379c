"""Pixels to camera rays: the pinhole camera matrix K and OpenCV's distortion model.

The model (OpenCV's, coefficients k1 k2 p1 p2 [k3 [k4 k5 k6]]) maps undistorted normalised
coordinates (x, y) to distorted ones; pixels are ``(fx x_d + cx, fy y_d + cy)``. Its
inverse has no closed form and is found by fixed-point iteration, as OpenCV does, and
checked: a pixel the iteration does not invert (strong distortion far from the centre)
is reported, not guessed.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["bearings_from_pixels", "intrinsics", "undistorted_normalized", "pixel_rows"]


def intrinsics(K: Any) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) of a pinhole camera matrix K, checked (no skew)."""
    K = _camera_matrix(K)
    if K[2, 0] != 0 or K[2, 1] != 0 or K[2, 2] != 1 or K[1, 0] != 0:
        raise ValueError("K must be upper triangular with K[2] = (0, 0, 1)")
    if not (K[0, 0] > 0 and K[1, 1] > 0):
        raise ValueError("K's focal lengths K[0,0], K[1,1] must be positive")
    if K[0, 1] != 0:
        raise ValueError("K with skew (K[0,1] != 0) is not supported")
    return float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2])


def _distortion(dist: Any) -> np.ndarray:
    d = np.zeros(8)
    if dist is None:
        return d
    v = np.asarray(dist, dtype=float).ravel()
    if v.size not in (0, 4, 5, 8) or not np.all(np.isfinite(v)):
        raise ValueError(f"dist must hold 4, 5 or 8 finite OpenCV coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6]]), got {v.size}")
    d[: v.size] = v
    return d


def _distorted(x: np.ndarray, y: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    k1, k2, p1, p2, k3, k4, k5, k6 = d
    r2 = x * x + y * y
    radial = (1 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1 + r2 * (k4 + r2 * (k5 + r2 * k6)))
    return (x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x), y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y)


def undistorted_normalized(pixels: Any, K: Any, dist: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """Undistorted normalised image coordinates (N,2) of pixels under K and OpenCV's
    distortion model, and a mask of the pixels for which the inversion converged (to
    1e-12 in normalised units; the model is not invertible everywhere for strong
    distortion)."""
    px = pixel_rows(pixels)
    fx, fy, cx, cy = intrinsics(K)
    d = _distortion(dist)
    xd, yd = (px[:, 0] - cx) / fx, (px[:, 1] - cy) / fy
    x, y = xd.copy(), yd.copy()
    if np.any(d):
        for _ in range(100):  # fixed point x <- (xd - tangential(x)) / radial(x), as OpenCV
            k1, k2, p1, p2, k3, k4, k5, k6 = d
            r2 = x * x + y * y
            radial = (1 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1 + r2 * (k4 + r2 * (k5 + r2 * k6)))
            with np.errstate(all="ignore"):
                x = (xd - (2 * p1 * x * y + p2 * (r2 + 2 * x * x))) / radial
                y = (yd - (p1 * (r2 + 2 * y * y) + 2 * p2 * x * y)) / radial
        with np.errstate(all="ignore"):
            ex, ey = _distorted(x, y, d)
            ok = np.isfinite(x) & np.isfinite(y) & (np.hypot(ex - xd, ey - yd) <= 1e-12 * (1 + np.hypot(xd, yd)))
    else:
        ok = np.isfinite(x) & np.isfinite(y)
    return np.stack([x, y], axis=1), ok


def pixel_rows(a: Any) -> np.ndarray:
    """Pixels as an (N,2) float array; OpenCV's (N,1,2) accepted."""
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 3 and arr.shape[1] == 1:  # OpenCV's (N, 1, 2)
        arr = arr[:, 0, :]
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"pixels must have shape (N, 2) or (N, 1, 2), got {np.shape(a)}")
    return arr


def _camera_matrix(K: Any) -> np.ndarray:
    """K as a finite (3, 3) float array (any invertible matrix when there is no distortion)."""
    try:
        Km = np.asarray(K, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("K must be a numeric (3, 3) camera matrix") from None
    if Km.shape != (3, 3):
        raise ValueError(f"K must have shape (3, 3), got {Km.shape}")
    if not np.all(np.isfinite(Km)):
        raise ValueError("K contains NaN or inf")
    return Km


def bearings_from_pixels(pixels: Any, K: Any, dist: Any = None) -> np.ndarray:
    """Unit bearings of pixels (N,2), or OpenCV's (N,1,2): ``K^-1 [u, v, 1]`` normalised for
    intrinsics K (3,3); with ``dist`` (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]]) the pixels are
    undistorted first (K then a pinhole matrix without skew). ValueError
    for NaN/inf pixels, a singular K, or a pixel the distortion model cannot invert."""
    px = pixel_rows(pixels)
    if dist is not None:
        uv, ok = undistorted_normalized(px, K, dist)
        if not ok.all():
            raise ValueError(f"pixel row {int(np.flatnonzero(~ok)[0])} is not finite or cannot be undistorted")
        rays = np.column_stack([uv, np.ones(len(uv))])
        return rays / np.linalg.norm(rays, axis=1, keepdims=True)
    Km = _camera_matrix(K)
    if not np.all(np.isfinite(px)):
        raise ValueError("pixels contain NaN or inf")
    if abs(np.linalg.det(Km)) < 1e-300:
        raise ValueError("K is singular")
    rays = np.linalg.solve(Km, np.column_stack([px, np.ones(len(px))]).T).T
    return rays / np.linalg.norm(rays, axis=1, keepdims=True)
