"""Pixels to camera rays: the pinhole camera matrix K and OpenCV's distortion model, or a
COLMAP/PoseLib camera dict.

The model (OpenCV's, coefficients k1 k2 p1 p2 [k3 [k4 k5 k6]]) maps undistorted normalised
coordinates (x, y) to distorted ones; pixels are ``(fx x_d + cx, fy y_d + cy)``. Its
inverse has no closed form and is found by fixed-point iteration, as OpenCV does, and
checked: a pixel the iteration does not invert (strong distortion far from the centre)
is reported, not guessed. The computation is the C++ core's (include/p3p/camera.hpp), which
also checks K (a pinhole matrix, the same everywhere: solve_pixels, problem files, absolute
pose); this module shapes the arguments.

A camera dict, as COLMAP and PoseLib write it, ``{"model": NAME, "width": W, "height": H,
"params": [...]}`` (width and height optional here), names one of COLMAP's models with its
parameters in COLMAP's order: SIMPLE_PINHOLE ``f cx cy``, PINHOLE ``fx fy cx cy``,
SIMPLE_RADIAL ``f cx cy k``, RADIAL ``f cx cy k1 k2``, OPENCV ``fx fy cx cy k1 k2 p1 p2``,
OPENCV_FISHEYE ``fx fy cx cy k1 k2 k3 k4``, FULL_OPENCV ``fx fy cx cy k1 k2 p1 p2 k3 k4 k5
k6``. Undistortion is Newton's method in C++ (``p3p::Camera::bearing``), accepted only where
it converged and the model is one-to-one between the centre and the result; the fisheye
gives bearings up to 180° from the axis.

>>> import p3p
>>> cam = {"model": "OPENCV_FISHEYE", "width": 640, "height": 480, "params": [300, 300, 320, 240, 0.1, -0.02, 0, 0]}
>>> b = p3p.bearings_from_pixels([[320, 240], [620, 240]], cam)
>>> b.round(6).tolist()[0], bool(abs(b[1] @ [1, 0, 0] - 0.8) < 0.2)
([0.0, 0.0, 1.0], True)
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from p3p import _core

__all__ = [
    "CAMERA_MODELS",
    "bearings_from_pixels",
    "camera_bearings",
    "is_camera_dict",
    "camera_model",
    "camera_pixels",
    "distortion_coefficients",
    "intrinsics",
    "undistorted_normalized",
    "pixel_rows",
]

# COLMAP's model names and their parameter counts (include/p3p/camera.hpp's CameraModelId).
CAMERA_MODELS = {"SIMPLE_PINHOLE": 3, "PINHOLE": 4, "SIMPLE_RADIAL": 4, "RADIAL": 5, "OPENCV": 8, "OPENCV_FISHEYE": 8,
                 "FULL_OPENCV": 12}


def is_camera_dict(camera: Any) -> bool:
    """Whether an argument in K's place is a camera dict rather than a camera matrix."""
    return isinstance(camera, Mapping)


def camera_model(camera: Any) -> tuple[str, list[float]]:
    """(model name, params) of a camera dict, checked: a known model, its number of finite
    parameters, positive width and height where given. ValueError naming what is wrong."""
    if not isinstance(camera, Mapping):
        raise ValueError(f"a camera must be a dict with 'model' and 'params', got {type(camera).__name__}")
    unknown = set(camera) - {"model", "width", "height", "params"}
    if unknown:
        raise ValueError(f"camera has unknown keys {sorted(unknown)}; expected model, width, height, params")
    if "model" not in camera or "params" not in camera:
        raise ValueError("camera needs 'model' and 'params'")
    model = camera["model"]
    if model not in CAMERA_MODELS:
        raise ValueError(f"camera model {model!r} is not one of {', '.join(CAMERA_MODELS)}")
    try:
        params = np.asarray(camera["params"], dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError("camera params must be numbers") from None
    if params.size != CAMERA_MODELS[model]:
        raise ValueError(f"camera model {model} takes {CAMERA_MODELS[model]} params, got {params.size}")
    if not np.all(np.isfinite(params)):
        raise ValueError("camera params contain NaN or inf")
    for side in ("width", "height"):
        if side in camera and not (isinstance(camera[side], (int, np.integer)) and camera[side] > 0):
            raise ValueError(f"camera {side} must be a positive integer, got {camera[side]!r}")
    return model, params.tolist()


def camera_bearings(pixels: Any, camera: Any) -> tuple[np.ndarray, np.ndarray]:
    """Unit bearings (N,3) of pixels (N,2) of a camera dict, and a mask (N,) of the pixels
    that could be undistorted (a masked-out row is zero). In C++ (``p3p::Camera::bearing``)."""
    model, params = camera_model(camera)
    return _core.camera_bearings(np.ascontiguousarray(pixel_rows(pixels)), model, params)


def camera_pixels(points_in_camera: Any, camera: Any) -> tuple[np.ndarray, np.ndarray]:
    """Pixels (N,2) of camera-frame points (N,3) under a camera dict, and a mask (N,) of the
    points the model images (in front of a non-fisheye camera, inside the region where the
    model is one-to-one). In C++ (``p3p::Camera::projected``)."""
    model, params = camera_model(camera)
    c = np.asarray(points_in_camera, dtype=float)
    if c.ndim != 2 or c.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {c.shape}")
    return _core.camera_pixels(np.ascontiguousarray(c), model, params)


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
    s = 0). ``K`` may be a camera dict instead (the module docstring; no ``dist`` then). In
    C++ (include/p3p/camera.hpp). ValueError for NaN/inf pixels, a K of another form, or a
    pixel the distortion model cannot invert (:func:`camera_bearings` masks them instead)."""
    px = np.ascontiguousarray(pixel_rows(pixels))
    if is_camera_dict(K):
        if dist is not None:
            raise ValueError("a camera dict carries its distortion: pass no dist")
        rays, ok = camera_bearings(px, K)
        if not ok.all():
            raise ValueError(f"pixel row {int(np.flatnonzero(~ok)[0])} is not finite or cannot be undistorted")
        return rays
    rays, first_bad = _core.bearings_from_pixels(px, _camera_matrix(K), distortion_coefficients(dist))
    if first_bad >= 0:
        raise ValueError(f"pixel row {first_bad} is not finite or cannot be undistorted")
    return rays
