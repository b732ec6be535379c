"""Geometry at the boundary: pixels to bearings, correspondences to parameters, solutions to poses.

Conventions (README, docs/conventions.md): rows 0, 1, 2 are A, B, C; a pose is
``cam_from_world``, ``lambda_i * x_i = R @ X_i + t`` with ``lambda_i > 0``; bearings
are normalised to unit length here (any non-zero length is accepted).

``exact_poses`` gives the ground truth of a float instance: the float bearings and
points are taken at their exact rational values, the two conics are formed from
them directly (never from rounded p, q, r), solved exactly, and each pose is
evaluated in interval arithmetic and rounded once, to about 1e-16.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
from flint import arb, ctx, fmpq, fmpz

from p3p import _core
from p3p.exact.conics import Conic, intersect_conics
from p3p.exact.oracle import physical_solutions_of
from p3p.exact.system import Params, to_rational

__all__ = [
    "Pose",
    "FloatParams",
    "bearings_from_pixels",
    "params_from_correspondences",
    "exact_params_from_correspondences",
    "poses_from_solutions",
    "exact_poses",
    "exact_pose_count",
    "check_bearings",
    "check_points",
]


class Pose(NamedTuple):
    """A camera pose ``cam_from_world``: ``X_cam = R @ X_world + t``.

    ``multiplicity`` is 2 for a tangent (double) solution, else 1. Immutable; unpacks as
    ``R, t, multiplicity`` (a named tuple: cheap to make, which matters per solve call).
    """

    R: np.ndarray
    t: np.ndarray
    multiplicity: int = 1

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
    return arr


def check_bearings(bearings: Any) -> np.ndarray:
    """Validated (3,3) float64 bearings, normalised to unit length (rows A, B, C)."""
    arr = _as_array(bearings, "bearings", (3, 3))
    norms = np.linalg.norm(arr, axis=1)
    for i, n in enumerate(norms):
        if n == 0:
            raise ValueError(f"bearing {'ABC'[i]} (row {i}) is the zero vector")
    return arr / norms[:, None]


def check_points(points: Any) -> np.ndarray:
    """Validated (3,3) float64 world points: distinct and not collinear (rows A, B, C)."""
    arr = _as_array(points, "points", (3, 3))
    for i, j in ((0, 1), (1, 2), (0, 2)):
        if np.array_equal(arr[i], arr[j]):
            raise ValueError(f"world points {'ABC'[i]} and {'ABC'[j]} coincide")
    normal = np.cross(arr[1] - arr[0], arr[2] - arr[0])
    scale = np.linalg.norm(arr[1] - arr[0]) * np.linalg.norm(arr[2] - arr[0])
    if np.linalg.norm(normal) <= 1e-14 * scale:
        raise ValueError("world points A, B, C are collinear")
    return arr


def bearings_from_pixels(pixels: Any, K: Any) -> np.ndarray:
    """Unit bearings ``K^-1 [u, v, 1]`` of pixels (shape (N,2)) for intrinsics K (3,3)."""
    px = np.asarray(pixels, dtype=np.float64)
    if px.ndim != 2 or px.shape[1] != 2:
        raise ValueError(f"pixels must have shape (N, 2), got {px.shape}")
    Km = _as_array(K, "K", (3, 3))
    if not np.all(np.isfinite(px)):
        raise ValueError("pixels contain NaN or inf")
    if abs(np.linalg.det(Km)) < 1e-300:
        raise ValueError("K is singular")
    rays = np.linalg.solve(Km, np.column_stack([px, np.ones(len(px))]).T).T
    return rays / np.linalg.norm(rays, axis=1, keepdims=True)


def params_from_correspondences(bearings: Any, points: Any) -> FloatParams:
    """Float parameters (a, b, p, q, r) and the coplanarity term, via the C++ core.

    Bearings are normalised first; points must be distinct and not collinear.
    """
    b = check_bearings(bearings)
    X = check_points(points)
    out = _core.params_batch(np.ascontiguousarray(b[None]), np.ascontiguousarray(X[None]))
    return FloatParams(*(float(v) for v in out[0]))


def _rational_rows(values: Any, name: str) -> list[list[fmpq]]:
    rows = [[to_rational(v, f"{name}[{i}][{j}]") for j, v in enumerate(row)] for i, row in enumerate(values)]
    if len(rows) != 3 or any(len(r) != 3 for r in rows):
        raise ValueError(f"{name} must be 3 rows of 3 numbers")
    return rows


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _sub(u, v):
    return [u[0] - v[0], u[1] - v[1], u[2] - v[2]]


def _exact_sqrt(v: fmpq) -> fmpq | None:
    """The rational square root of v if it has one, else None."""
    n, d = fmpz(v.p), fmpz(v.q)
    rn, rd = n.isqrt(), d.isqrt()
    return fmpq(rn, rd) if rn * rn == n and rd * rd == d else None


def exact_params_from_correspondences(bearings: Any, points: Any) -> Params:
    """Exact rational parameters of rational bearings and points.

    Bearings need not be unit, but ``2 x_i.x_j / (|x_i| |x_j|)`` must be rational:
    each product of squared norms ``|x_i|^2 |x_j|^2`` must be a rational square (true
    for exactly unit rational bearings). Otherwise p, q, r are irrational and a
    ValueError says so; :func:`exact_poses` solves such instances exactly anyway.
    """
    v = _rational_rows(bearings, "bearings")
    X = _rational_rows(points, "points")
    n = [_dot(vi, vi) for vi in v]
    if any(ni == 0 for ni in n):
        raise ValueError("a bearing is the zero vector")
    d_ab = _dot(_sub(X[1], X[0]), _sub(X[1], X[0]))
    if d_ab == 0:
        raise ValueError("world points A and B coincide")
    cos2 = []
    for i, j in ((1, 2), (0, 2), (0, 1)):
        root = _exact_sqrt(n[i] * n[j])
        if root is None:
            raise ValueError(
                f"|x_{'ABC'[i]}|^2 |x_{'ABC'[j]}|^2 = {n[i] * n[j]} is not a rational square: "
                "the cosine is irrational; use exact_poses for such input"
            )
        cos2.append(2 * _dot(v[i], v[j]) / root)
    a = _dot(_sub(X[2], X[1]), _sub(X[2], X[1])) / d_ab
    b = _dot(_sub(X[2], X[0]), _sub(X[2], X[0])) / d_ab
    return Params(a, b, *cos2)


def _frame(p0, p1, p2, sqrt):
    """Orthonormal frame (e1, e2, e3) of a triangle: e1 along p0->p1, e2 in the plane."""
    e1 = _sub(p1, p0)
    n1 = sqrt(_dot(e1, e1))
    e1 = [c / n1 for c in e1]
    w = _sub(p2, p0)
    proj = _dot(w, e1)
    e2 = [w[k] - proj * e1[k] for k in range(3)]
    n2 = sqrt(_dot(e2, e2))
    e2 = [c / n2 for c in e2]
    e3 = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
    return e1, e2, e3


def _pose_from_camera_points(cam_pts, world_pts, sqrt):
    """R, t with ``cam = R world + t`` for congruent triangles (R from the two frames)."""
    F = _frame(*cam_pts, sqrt)
    E = _frame(*world_pts, sqrt)
    R = [[sum(F[k][i] * E[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    t = [cam_pts[0][i] - sum(R[i][j] * world_pts[0][j] for j in range(3)) for i in range(3)]
    return R, t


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
        R, t = _pose_from_camera_points([list(c) for c in cam], [list(p) for p in X], np.sqrt)
        out.append(Pose(np.array(R, dtype=float), np.array(t, dtype=float), mult))
    return out


def raw_conics(v: list[list[fmpq]], X: list[list[fmpq]]) -> tuple[Conic, Conic]:
    """The P3P conics of unnormalised bearings ``v`` and points ``X``, exactly.

    With camera points ``mu_i v_i``, ``x = mu_A/mu_C`` and ``y = mu_B/mu_C``, the three
    distance equations ``|mu_i v_i - mu_j v_j|^2 = d_ij`` less the scale ``mu_C^2`` are
    ``F1 = d_AB |y v_B - v_C|^2 - d_BC |x v_A - y v_B|^2`` and
    ``F2 = d_AB |x v_A - v_C|^2 - d_AC |x v_A - y v_B|^2``. For unit bearings,
    ``F1 / d_AB`` and ``F2 / d_AB`` are p1 and p2.
    """
    nA, nB, nC = (_dot(vi, vi) for vi in v)
    mAB, mBC, mAC = _dot(v[0], v[1]), _dot(v[1], v[2]), _dot(v[0], v[2])
    d_ab = _dot(_sub(X[1], X[0]), _sub(X[1], X[0]))
    d_bc = _dot(_sub(X[2], X[1]), _sub(X[2], X[1]))
    d_ac = _dot(_sub(X[2], X[0]), _sub(X[2], X[0]))
    zero = fmpq(0)
    f1 = Conic(d_ab * nC, zero, -2 * d_ab * mBC, -d_bc * nA, 2 * d_bc * mAB, (d_ab - d_bc) * nB)
    f2 = Conic(d_ab * nC, -2 * d_ab * mAC, zero, (d_ab - d_ac) * nA, 2 * d_ac * mAB, -d_ac * nB)
    return f1, f2


def _exact_physical_solutions(bearings: Any, points: Any):
    check_bearings(bearings)
    check_points(points)
    v = _rational_rows(np.asarray(bearings, dtype=object).tolist(), "bearings")
    X = _rational_rows(np.asarray(points, dtype=object).tolist(), "points")
    inter = intersect_conics(*raw_conics(v, X))
    if inter.infinite:
        raise ValueError("the instance has infinitely many solutions (camera on a critical curve in the plane ABC)")
    solutions, _ = physical_solutions_of(inter)
    return v, X, solutions


def exact_pose_count(bearings: Any, points: Any) -> int:
    """The exact number of distinct poses of a float (or rational) instance, as given.

    Like :func:`exact_poses` without computing the poses: the data are taken at their
    exact rational values. Raises ValueError for infinitely many solutions.
    """
    return len(_exact_physical_solutions(bearings, points)[2])


def exact_poses(bearings: Any, points: Any, bits: int = 120) -> list[Pose]:
    """Ground-truth poses of a float (or rational) instance, each correct to ~1e-16.

    The inputs are taken at their exact rational values; the conics are formed from
    them directly; every physical solution is isolated exactly and its pose evaluated
    in interval arithmetic at ``bits`` bits before rounding to float64. Raises
    ValueError if the instance has infinitely many solutions.
    """
    v, X, solutions = _exact_physical_solutions(bearings, points)
    poses = []
    with ctx.workprec(bits + 40):
        va = [[arb(c) for c in row] for row in v]
        Xa = [[arb(c) for c in row] for row in X]
        d_ac = _dot(_sub(Xa[2], Xa[0]), _sub(Xa[2], Xa[0]))
        for sol in solutions:
            bx, by = sol.point.refine(bits)
            diff = [bx * va[0][k] - va[2][k] for k in range(3)]
            mu_c = (d_ac / _dot(diff, diff)).sqrt()
            cam = [[bx * mu_c * c for c in va[0]], [by * mu_c * c for c in va[1]], [mu_c * c for c in va[2]]]
            R, t = _pose_from_camera_points(cam, Xa, lambda z: z.sqrt())
            Rf = np.array([[float(c.mid()) for c in row] for row in R])
            tf = np.array([float(c.mid()) for c in t])
            poses.append(Pose(Rf, tf, sol.multiplicity))
    return poses
