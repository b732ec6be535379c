"""Python front of the complete C++ solver (include/p3p/solve.hpp).

>>> import numpy as np, p3p
>>> points = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])     # R = I, t = 0: camera at the origin
>>> poses = p3p.solve(points, points)                          # bearings = the points' directions
>>> any(np.allclose(P.R, np.eye(3)) and np.allclose(P.t, 0) for P in poses)
True
"""

from __future__ import annotations

import enum
import math
import numbers
from typing import Any, NamedTuple

import numpy as np

from p3p import _core
from p3p.camera import bearings_from_pixels
from p3p.geometry import Pose, batch_arguments, instance_arrays, int_argument

__all__ = ["BatchSolution", "NoisePose", "Status", "empty_batch_solution", "noise_argument", "solve", "solve_batch", "solve_batch_chunks",
           "solve_pixels", "solve_within_noise"]

_NO_DISTORTION = np.zeros(8)  # solve_pixels' dist=None, as the core's per-call path takes it
_NO_DISTORTION.flags.writeable = False

_core.set_pose_type(Pose)  # solve_one builds p3p.Pose results itself (the cheap path per call)


def solve(bearings: Any, points: Any, *, noise: float = 0.0, point_noise: float = 0.0) -> list[Pose]:
    """All poses (cam_from_world) of one instance: bearings (3,3) in the camera frame and
    world points (3,3), rows A, B, C. Bearings are normalised (any non-zero length is
    fine); zero, NaN or inf vectors and coincident or collinear points raise ValueError.
    A multiple (tangent) solution is returned once with ``multiplicity == 2`` (meaning
    "at least 2"; ``p3p.count_physical_solutions`` gives exact multiplicities).

    With ``noise`` (radians) or ``point_noise`` (world units), as in :func:`p3p.certify`:
    the poses of the instance, then those that may exist for another instance within the
    noise (:func:`solve_within_noise`, each a :class:`NoisePose`).

    :func:`p3p.solve_certified` gives the poses with the instance's certified count (or why
    it is critical) and each pose's flags."""
    if noise != 0 or point_noise != 0:
        return solve_within_noise(bearings, points, noise, point_noise)
    try:  # float64 arrays of shape (3, 3) go straight to the core, which validates them
        return _core.solve_one(bearings, points)
    except TypeError:
        pass  # anything else (lists, other dtypes or shapes) is converted and checked here
    return _core.solve_one(*instance_arrays(bearings, points))


def noise_argument(name: str, value: Any) -> float:
    """A noise level as a float >= 0 (TypeError for a non-number or a bool, ValueError for
    a negative, NaN or infinite one)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    v = float(value)
    if not (math.isfinite(v) and v >= 0):
        raise ValueError(f"{name} must be finite and >= 0, got {value}")
    return v


class NoisePose(Pose):
    """A pose that exists not for the instance as given but for some instance within the
    noise (:func:`solve_within_noise`): ``near_double`` for the real part of a complex pair
    that the noise can make real (on the instance where the pair is double, to first order
    in the pair's imaginary part), ``boundary`` for a solution whose depth of A or B the
    noise can bring from below 0 to above (clipped at 0). ``within_noise`` is True (a
    :class:`p3p.Pose` has no such attribute: ``getattr(pose, "within_noise", False)``)."""

    __slots__ = ()
    within_noise = True


_NEAR_REAL, _UNPROVED, _DEPTH_NEAR_ZERO = 4, 5, 2  # p3p::DiscKind codes (include/p3p/noise.hpp)


def solve_within_noise(bearings: Any, points: Any, noise: float, point_noise: float = 0.0) -> list[Pose]:
    """The poses of the instance (:func:`solve`), then a :class:`NoisePose` for each solution
    of the instance that the noise can make physical: a complex pair that the proof of
    :func:`p3p.certify` under this noise cannot keep off the real plane (its real part, if
    its depths then have one sign), and a real solution with a negative depth that the
    noise can bring to 0 (the depth clipped at 0). On a certified instance there are none.
    These are poses that *may* exist within the noise (the proof could not exclude them),
    not proved ones."""
    sigma, s = noise_argument("noise", noise), noise_argument("point_noise", point_noise)
    b, X = instance_arrays(bearings, points)
    poses = list(solve(b, X))
    count, _reason, status, discs = _core.noise_discs_one(b, X, sigma, s)
    if count >= 0 or status != 0:
        return poses
    units = b / np.linalg.norm(b, axis=1)[:, None]
    extra: list[Pose] = []
    for re, im, chart, _radius, kind in discs:
        depths = np.array(re)
        imag = max(abs(v) for i, v in enumerate(im) if i != chart)
        if kind == _NEAR_REAL or (kind == _UNPROVED and imag <= _NEAR_REAL_IMAG):
            if np.all(depths > 0):
                extra.append(_noise_pose(units, X, depths, near_double=True))
        elif kind == _DEPTH_NEAR_ZERO and np.any(depths < 0) and np.all(depths > -_NEAR_REAL_IMAG):
            extra.append(_noise_pose(units, X, np.maximum(depths, 0.0), boundary=True))
    for P in extra:  # a candidate of a near pair may be a pose of the instance, or the other's twin
        if not any(_same_pose(P, Q, X) for Q in poses):
            poses.append(P)
    return poses


def _same_pose(P: Pose, Q: Pose, X: np.ndarray) -> bool:
    """Two poses equal to 1e-6 of the points' size (rotation and camera centre)."""
    size = float(np.max(np.linalg.norm(X - X.mean(axis=0), axis=1)))
    return bool(np.max(np.abs(P.R - Q.R)) <= 1e-6 and np.linalg.norm(P.camera_center - Q.camera_center) <= 1e-6 * size)


_NEAR_REAL_IMAG = 1e-2  # an unproved complex candidate this close to the real plane (chart units) is reported


def _noise_pose(units: np.ndarray, X: np.ndarray, depths: np.ndarray, **flags) -> NoisePose:
    """The rigid motion best taking the world points to the camera points depth_i * unit_i
    (scaled to the world triangle's size; Kabsch's least squares rotation)."""
    cam = depths[:, None] * units
    dc = [np.linalg.norm(cam[i] - cam[j]) for i, j in ((0, 1), (1, 2), (0, 2))]
    dw = [np.linalg.norm(X[i] - X[j]) for i, j in ((0, 1), (1, 2), (0, 2))]
    cam = cam * (np.dot(dc, dw) / np.dot(dc, dc))
    mc, mw = cam.mean(axis=0), X.mean(axis=0)
    U, _, Vt = np.linalg.svd((cam - mc).T @ (X - mw))
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    R = U @ D @ Vt
    return NoisePose(R, mc - R @ mw, 1, **flags)


def solve_pixels(pixels: Any, points: Any, K: Any, dist: Any = None) -> list[Pose]:
    """All poses of one instance given as three pixels (3,2) or OpenCV's (3,1,2), the
    camera matrix K (3,3) and optionally OpenCV's distortion coefficients: the one-call
    equivalent of ``cv2.solveP3P``. Argument order: p3p takes the observations first,
    ``solve_pixels(pixels, points, K, dist)``; OpenCV takes the world points first,
    ``cv2.solveP3P(objectPoints, imagePoints, K, dist, flags)``."""
    # float64 arrays (and dist as 4, 5 or 8 numbers) go to the core as they are, in one call;
    # anything else (lists, another dtype or shape) is converted and checked here.
    try:
        return _core.solve_pixels_one(pixels, K, _NO_DISTORTION if dist is None else dist, points)
    except TypeError:
        pass
    b = bearings_from_pixels(pixels, K, dist)
    if b.shape != (3, 3):
        raise ValueError(f"pixels must hold 3 points, got {b.shape[0]}")
    return solve(b, points)


Status = enum.IntEnum("Status", {name.upper(): code for name, code in _core.status_codes().items()}, module=__name__)
Status.__doc__ = """Why an instance has the poses it has: the codes and names of ``p3p::Status``
(include/p3p/input.hpp), as in :class:`BatchSolution` and :class:`p3p.Certificate`."""
Status.description = property(lambda self: _core.STATUS_DESCRIPTIONS[self.value], doc="One line on what the code means.")
Status.__repr__ = lambda self: f"Status.{self.name}"


class BatchSolution(NamedTuple):
    """The poses of N instances: slot ``k`` of row ``i`` holds a pose iff ``k < counts[i]``.

    ``counts`` (N,) int32, ``R`` (N,4,3,3), ``t`` (N,4,3), ``tangent`` (N,4) bool (a double
    solution, returned once), ``status`` (N,) uint8 :class:`Status` codes; unused slots
    are zero.
    """

    counts: np.ndarray
    R: np.ndarray
    t: np.ndarray
    tangent: np.ndarray
    status: np.ndarray


def solve_batch(bearings: Any, points: Any, *, threads: int | None = None, out: BatchSolution | None = None) -> BatchSolution:
    """All poses of N instances at once: arrays (N,3,3) of float32 or float64.

    Returns a :class:`BatchSolution` ``(counts, R, t, tangent, status)``. Each row is
    solved and checked on its own: a NaN, a zero bearing or coincident points in one row
    give that row a :class:`Status` and count 0, and never change another row's result.
    Both arrays float32 give float32 poses (solved in double, rounded once); any other
    mix is solved in float64 (never a silent downcast). The GIL is released and the batch
    is split over ``threads`` threads (default: all cores). Float64 rows run through the
    C++ ``p3p::solve_batch`` (the lean path in SIMD lanes: 8 with AVX-512F, 4 with AVX2,
    ``p3p._core.batch_lanes_available()``), whose rows have :func:`solve`'s counts, statuses
    and tangent flags and its poses to rounding (within 1e-9, possibly in another order:
    the lanes and the scalar path contract their own products into fused multiply-adds,
    include/p3p/dispatch.hpp). A row's result does not depend on the batch around it.

    ``out``: a :class:`BatchSolution` to overwrite and return, e.g. an earlier result for
    the same N and dtype (:func:`empty_batch_solution` makes one). A loop over batches of
    one size then allocates nothing: fresh output pages cost about as much as the solving
    at large N (docs/benchmarks.md). Its arrays must be C-contiguous and writeable, of
    the shapes and dtypes a result has; ValueError names the first that is not.
    """
    b, X, n_threads = batch_arguments(bearings, points, threads)
    if out is None:
        return BatchSolution(*_core.solve_batch(b, X, n_threads))
    _check_out(out, b.shape[0], b.dtype, (b, X))
    _core.solve_batch_into(b, X, n_threads, *out)
    return out


def empty_batch_solution(n: int, dtype: Any = np.float64) -> BatchSolution:
    """Uninitialised outputs for ``solve_batch(..., out=...)`` of N instances of ``dtype``
    (float64 or float32: the dtype the poses come in)."""
    dtype = np.dtype(dtype)
    if dtype not in (np.float32, np.float64):
        raise ValueError(f"dtype must be float32 or float64, got {dtype}")
    n = int_argument("n", n, 0)
    return BatchSolution(np.empty(n, np.int32), np.empty((n, 4, 3, 3), dtype), np.empty((n, 4, 3), dtype),
                         np.empty((n, 4), np.bool_), np.empty(n, np.uint8))


def _check_out(out: Any, n: int, dtype: np.dtype, inputs: tuple) -> None:
    if not isinstance(out, BatchSolution):
        raise TypeError(f"out must be a BatchSolution (from solve_batch or empty_batch_solution), got {type(out).__name__}")
    want = {"counts": ((n,), np.int32), "R": ((n, 4, 3, 3), dtype), "t": ((n, 4, 3), dtype),
            "tangent": ((n, 4), np.bool_), "status": ((n,), np.uint8)}
    for name, (shape, kind) in want.items():
        a = getattr(out, name)
        if not isinstance(a, np.ndarray) or a.shape != shape or a.dtype != kind:
            got = f"{a.shape} {a.dtype}" if isinstance(a, np.ndarray) else type(a).__name__
            raise ValueError(f"out.{name} must be a {shape} {np.dtype(kind)} array for these inputs, got {got}")
        if not (a.flags.c_contiguous and a.flags.writeable):
            raise ValueError(f"out.{name} must be C-contiguous and writeable")
        if any(np.may_share_memory(a, x) for x in inputs):
            raise ValueError(f"out.{name} shares memory with the inputs")


def solve_batch_chunks(bearings: Any, points: Any, *, chunk_size: int = 1_000_000, threads: int | None = None,
                       reuse_outputs: bool = False):
    """:func:`solve_batch` over consecutive chunks of (N,3,3) arrays, one chunk in memory at
    a time: yields ``(start, BatchSolution)`` for rows ``start ... start + len - 1``.

    For inputs larger than memory, e.g. ``np.load(path, mmap_mode="r")``: each chunk is
    read, solved and released before the next, so memory stays at a few chunks whatever N
    is (bench/stream_bench.py measures it). Rows keep their results bit for bit: chunking
    changes nothing (every row is solved on its own).

    ``reuse_outputs=True`` solves every full chunk into the arrays of the first
    (``solve_batch(..., out=...)``): no fresh pages per chunk (docs/benchmarks.md measures the
    gain), but each yielded result is overwritten by the next, so copy what is to be kept
    before advancing.
    """
    chunk_size = int_argument("chunk_size", chunk_size, 1)
    n = len(bearings)
    if len(points) != n:
        raise ValueError(f"bearings has {n} instances but points has {len(points)}")
    out = None
    for start in range(0, n, chunk_size):
        stop = min(n, start + chunk_size)
        b, X = np.asarray(bearings[start:stop]), np.asarray(points[start:stop])
        if reuse_outputs and out is not None and len(out.counts) == stop - start:
            yield start, solve_batch(b, X, threads=threads, out=out)
        else:
            out = solve_batch(b, X, threads=threads)
            yield start, out
