"""Pixels to camera rays: the pinhole camera matrix K and OpenCV's distortion model.

The model (OpenCV's, coefficients k1 k2 p1 p2 [k3 [k4 k5 k6]]) maps undistorted normalised
coordinates (x, y) to distorted ones; pixels are ``(fx x_d + cx, fy y_d + cy)``. Its
inverse has no closed form and is found by fixed-point iteration, as OpenCV does, and
checked: a pixel the iteration does not invert (strong distortion far from the centre)
is reported, not guessed. The computation is the C++ core's (include/p3p/camera.hpp), which
also checks K (a pinhole matrix, the same everywhere: solve_pixels, problem files, absolute
pose); this module shapes the arguments.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from p3p import _core

__all__ = ["bearings_from_pixels", "distortion_coefficients", "intrinsics", "undistorted_normalized", "pixel_rows"]


def intrinsics(K: Any) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) of a pinhole camera matrix K, checked (no skew)."""
    K = _camera_matrix(K)
    if K[2, 0] != 0 or K[2, 1] != 0 or K[2, 2] != 1 or K[1, 0] != 0:
        raise ValueError("K must be upper triangular with K[2] = (0, 0, 1)")
    if not (K[0, 0] > 0 and K[1, 1] > 0):
        raise ValueError("K's focal lengths K[0,0], K[1,1] must be positive")
    if K[0, 1] != 0:
        raise ValueError("K with skew (K[0,1] != 0) is not supported with distortion or for absolute pose")
    return float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2])


def distortion_coefficients(dist: Any) -> np.ndarray:
    """OpenCV's coefficients k1 k2 p1 p2 [k3 [k4 k5 k6]] as the 8 the core takes (None: all 0).
    Their finiteness is the core's check (include/p3p/camera.hpp's callers in _camera.cpp)."""
    if dist is None:
        return _NO_DISTORTION
    v = np.asarray(dist, dtype=float).ravel()
    if v.size == 8:
        return v
    if v.size not in (0, 4, 5):
        raise ValueError(f"dist must hold 0, 4, 5 or 8 OpenCV coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6]]), got {v.size}")
    d = np.zeros(8)
    d[: v.size] = v
    return d


_NO_DISTORTION = np.zeros(8)
_NO_DISTORTION.flags.writeable = False


def undistorted_normalized(pixels: Any, K: Any, dist: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """Undistorted normalised image coordinates (N,2) of pixels under K and OpenCV's
    distortion model, and a mask of the pixels for which the inversion converged (to
    1e-12 in normalised units; the model is not invertible everywhere for strong
    distortion). In C++ (include/p3p/camera.hpp); a masked-out row is zero."""
    intrinsics(K)  # the checks and messages of the pinhole matrix
    return _core.undistorted_normalized(np.ascontiguousarray(pixel_rows(pixels)), _camera_matrix(K), distortion_coefficients(dist))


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
    """Unit bearings of pixels (N,2), or OpenCV's (N,1,2): ``K^-1 [u, v, 1]`` normalised for a
    pinhole camera matrix K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]] (fx, fy > 0); with ``dist``
    (OpenCV's k1 k2 p1 p2 [k3 [k4 k5 k6]]) the pixels are undistorted first (then no skew,
    s = 0). In C++ (include/p3p/camera.hpp). ValueError for NaN/inf pixels, a K of another
    form, or a pixel the distortion model cannot invert."""
    px = np.ascontiguousarray(pixel_rows(pixels))
    rays, first_bad = _core.bearings_from_pixels(px, _camera_matrix(K), distortion_coefficients(dist))
    if first_bad >= 0:
        raise ValueError(f"pixel row {first_bad} is not finite or cannot be undistorted")
    return rays
