"""The float boundary: Pose, the validation of instances and batches, correspondences to
parameters, and the hand-over of float data to the exact side.

Conventions (README, docs/conventions.md): rows 0, 1, 2 are A, B, C; a pose is
``cam_from_world``, ``lambda_i * x_i = R @ X_i + t`` with ``lambda_i > 0``; bearings
are normalised to unit length here (any non-zero length is accepted).

The exact ground truth of a float instance (``exact_poses``, ``exact_pose_count``,
``exact_params_from_correspondences``) is computed by :mod:`p3p.exact.poses`; this module
only validates the arrays and hands over their exact rational values.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numbers

import numpy as np
from flint import fmpq

from p3p import _core
from p3p.exact import poses as exact
from p3p.exact.system import Params, rational_rows

__all__ = [
    "Pose",
    "FloatParams",
    "quaternion_from_rotation",
    "params_from_correspondences",
    "exact_params_from_correspondences",
    "poses_from_solutions",
    "exact_poses",
    "exact_pose_count",
    "check_bearings",
    "check_points",
    "check_instance",
    "instance_arrays",
    "batch_arguments",
    "int_argument",
]


class Pose(NamedTuple):
    """A camera pose ``cam_from_world``: ``X_cam = R @ X_world + t``.

    ``multiplicity`` is 2 for a tangent (double) solution, else 1. ``boundary``: a depth of
    the pose within its proved error bound of 0, or below 1e-12 of the largest (set by
    :func:`p3p.solve_certified`, and by :func:`p3p.solve` for a proved pose so close to a
    point); ``near_double``: no unique solution provable near it, another within its error
    (:func:`p3p.solve_certified` on a critical instance). Immutable (a named tuple: cheap to make,
    which matters per solve call).
    """

    R: np.ndarray
    t: np.ndarray
    multiplicity: int = 1
    boundary: bool = False
    near_double: bool = False

    @property
    def camera_center(self) -> np.ndarray:
        """The camera centre in the world frame, ``-R.T @ t``."""
        return -self.R.T @ self.t

    @property
    def quaternion(self) -> np.ndarray:
        """Unit quaternion of R, w first, with w >= 0."""
        return quaternion_from_rotation(self.R)


def quaternion_from_rotation(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix, w >= 0 (Shepperd's method)."""
    m = np.asarray(R, dtype=float)
    tr = np.trace(m)
    cands = np.array([tr, m[0, 0], m[1, 1], m[2, 2]])
    k = int(np.argmax(cands))
    if k == 0:
        w = np.sqrt(1.0 + tr) / 2
        q = np.array([w, (m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w), (m[1, 0] - m[0, 1]) / (4 * w)])
    else:
        i = k - 1
        j, l = (i + 1) % 3, (i + 2) % 3
        s = np.sqrt(1.0 + m[i, i] - m[j, j] - m[l, l]) * 2
        q = np.empty(4)
        q[0] = (m[l, j] - m[j, l]) / s
        q[1 + i] = s / 4
        q[1 + j] = (m[j, i] + m[i, j]) / s
        q[1 + l] = (m[l, i] + m[i, l]) / s
    q /= np.linalg.norm(q)
    return q if q[0] >= 0 else -q


class FloatParams(NamedTuple):
    """P3P parameters in floating point, and the coplanarity term p^2+q^2+r^2-pqr-4."""

    a: float
    b: float
    p: float
    q: float
    r: float
    coplanarity: float


def _as_array(values: Any, name: str, shape: tuple[int, ...]) -> np.ndarray:
    try:
        arr = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a numeric array of shape {shape}") from None
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or inf")
    return np.ascontiguousarray(arr)


def check_bearings(bearings: Any) -> np.ndarray:
    """Validated (3,3) float64 bearings, normalised to unit length (rows A, B, C).

    The decision is the C++ core's (``p3p::bearing_status``): finite and non-zero at any
    scale; the normalisation first rescales each row by a power of two, so bearings of
    1e-300 or 1e300 normalise exactly.
    """
    arr = _as_array(bearings, "bearings", (3, 3))
    problem = _core.bearing_problem(arr)
    if problem:
        raise ValueError(problem)
    # ldexp of the rows themselves: 2^-e alone overflows for subnormal rows (e < -1021).
    arr = np.ldexp(arr, -np.frexp(np.abs(arr).max(axis=1))[1][:, None])
    return arr / np.linalg.norm(arr, axis=1)[:, None]


def check_points(points: Any) -> np.ndarray:
    """Validated (3,3) float64 world points: finite, distinct, not collinear (rows A, B, C).

    The decision is the C++ core's (``p3p::point_status``), made on the translated and
    rescaled points, so the same at every scale and position.
    """
    arr = _as_array(points, "points", (3, 3))
    problem = _core.point_problem(arr)
    if problem:
        raise ValueError(problem)
    return arr


def params_from_correspondences(bearings: Any, points: Any) -> FloatParams:
    """Float parameters (a, b, p, q, r) and the coplanarity term, via the C++ core.

    Bearings are normalised first; points must be distinct and not collinear.
    """
    b, X = check_instance(bearings, points)
    out = _core.params_batch(np.ascontiguousarray(b[None]), np.ascontiguousarray(X[None]))
    return FloatParams(*(float(v) for v in out[0]))


def exact_params_from_correspondences(bearings: Any, points: Any) -> Params:
    """Exact rational parameters of rational bearings and points.

    Bearings need not be unit, but ``2 x_i.x_j / (|x_i| |x_j|)`` must be rational: each
    product of squared norms ``|x_i|^2 |x_j|^2`` must be a rational square (true for exactly
    unit rational bearings). Otherwise p, q, r are irrational and a ValueError says so;
    :func:`exact_poses` solves such instances exactly anyway.
    """
    return exact.params_of_instance(rational_rows(bearings, "bearings"), rational_rows(points, "points"))


def poses_from_solutions(bearings: Any, points: Any, solutions) -> list[Pose]:
    """Poses (cam_from_world) of solutions ``(x, y)`` or ``(x, y, multiplicity)``.

    ``x = |PA|/|PC|``, ``y = |PB|/|PC|`` for the normalised bearings; the depth of C
    follows from ``|AC|``. Solutions with ``x <= 0`` or ``y <= 0`` are rejected.
    """
    u = check_bearings(bearings)
    X = check_points(points)
    out = []
    for sol in solutions:
        x, y = float(sol[0]), float(sol[1])
        mult = int(sol[2]) if len(sol) > 2 else 1
        if not (x > 0 and y > 0):
            raise ValueError(f"solution (x={x}, y={y}) is not physical: x and y must be > 0")
        lam_c = np.linalg.norm(X[2] - X[0]) / np.linalg.norm(x * u[0] - u[2])
        cam = [x * lam_c * u[0], y * lam_c * u[1], lam_c * u[2]]
        R, t = exact.pose_from_camera_points([list(c) for c in cam], [list(p) for p in X], np.sqrt)
        out.append(Pose(np.array(R, dtype=float), np.array(t, dtype=float), mult))
    return out


def check_instance(bearings: Any, points: Any) -> tuple[np.ndarray, np.ndarray]:
    """Validated bearings (normalised) and points of one instance, by the core's
    ``p3p::input_status``: the checks of :func:`check_bearings` and :func:`check_points`,
    and three bearings on one line through the camera (no distinct points look so)."""
    given = _as_array(bearings, "bearings", (3, 3))
    b, X = check_bearings(given), check_points(points)
    # Judged on the bearings as given, as certify and solve judge them (normalised in
    # float, three nearly parallel bearings can round onto one line).
    status = _core.input_status(given, X)
    if status:
        raise ValueError(_core.STATUS_DESCRIPTIONS[status])
    return b, X


def _checked_rows(bearings: Any, points: Any) -> tuple[list[list[fmpq]], list[list[fmpq]]]:
    check_instance(bearings, points)
    return rational_rows(bearings, "bearings"), rational_rows(points, "points")


def exact_pose_count(bearings: Any, points: Any) -> int:
    """The exact number of distinct poses of a float (or rational) instance, as given.

    Like :func:`exact_poses` without computing the poses: the data are taken at their
    exact rational values. Raises :class:`p3p.exact.InfiniteSolutions` (a ValueError) for
    infinitely many solutions.
    """
    return exact.pose_count(*_checked_rows(bearings, points))


def exact_poses(bearings: Any, points: Any, bits: int = 120) -> list[Pose]:
    """Ground-truth poses of a float (or rational) instance, each correct to ~1e-16.

    The inputs are taken at their exact rational values; the conics are formed from
    them directly; every physical solution is isolated exactly and its pose evaluated
    in interval arithmetic at ``bits`` bits before rounding to float64. Raises
    :class:`p3p.exact.InfiniteSolutions` (a ValueError) for infinitely many solutions.
    """
    bits = int_argument("bits", bits, 64, 1 << 20)  # below ~64 bits the rounding to float64 is no longer the error
    return [Pose(np.array(R), np.array(t), m) for R, t, m in exact.poses(*_checked_rows(bearings, points), bits)]


def instance_arrays(bearings: Any, points: Any) -> tuple[np.ndarray, np.ndarray]:
    """bearings and points of one instance as float64 (3,3) arrays, or ValueError."""
    try:
        if np.iscomplexobj(bearings) or np.iscomplexobj(points):
            raise ValueError("bearings and points must be real, not complex")
        b = np.asarray(bearings, dtype=np.float64)
        X = np.asarray(points, dtype=np.float64)
    except TypeError:
        raise ValueError("bearings and points must be numeric arrays of shape (3, 3)") from None
    except ValueError as err:
        if "complex" in str(err):
            raise
        raise ValueError("bearings and points must be numeric arrays of shape (3, 3)") from None
    for name, arr in (("bearings", b), ("points", X)):
        if arr.shape != (3, 3):
            raise ValueError(f"{name} must have shape (3, 3), got {arr.shape}")
    return b, X


def _batch_array(values: Any, name: str) -> np.ndarray:
    arr = np.asarray(values)
    if arr.dtype not in (np.float32, np.float64):
        try:
            arr = arr.astype(np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be a numeric array of shape (N, 3, 3)") from None
    if arr.ndim != 3 or arr.shape[1:] != (3, 3):
        raise ValueError(f"{name} must have shape (N, 3, 3), got {arr.shape}")
    return arr


def batch_arguments(bearings: Any, points: Any, threads: int | None) -> tuple[np.ndarray, np.ndarray, int]:
    """The checked arguments of a batch call: C-contiguous (N,3,3) arrays of one dtype
    (float32 only if both are, else float64) and the thread count (0: all cores)."""
    b = _batch_array(bearings, "bearings")
    X = _batch_array(points, "points")
    if b.shape[0] != X.shape[0]:
        raise ValueError(f"bearings has {b.shape[0]} instances but points has {X.shape[0]}")
    if b.dtype != X.dtype:
        b, X = b.astype(np.float64), X.astype(np.float64)
    n_threads = 0 if threads is None else int_argument("threads", threads, 1, MAX_THREADS)
    return np.ascontiguousarray(b), np.ascontiguousarray(X), n_threads


MAX_THREADS = 4096  #: the most threads a batch call takes (the core's thread count is an int)


def int_argument(name: str, value: Any, low: int, high: int | None = None) -> int:
    """``value`` as an int in [low, high]: the one check of every count, size and seed
    argument (``threads``, ``chunk_size``, ``n``, ``seed``, ``max_iterations``, ...).
    TypeError when it is not an int (a bool is not), ValueError when out of range."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an int, got {type(value).__name__}")
    if value < low or (high is not None and value > high):
        bound = f">= {low}" if high is None else f"in [{low}, {high}]"
        raise ValueError(f"{name} must be {bound}, got {value}")
    return int(value)
