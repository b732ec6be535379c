"""Exact ground truth of an instance given as rational bearings and points.

A float instance *is* a rational one (every float is a rational), so this module decides
exactly the instance a user gave: the two P3P conics are formed from the rational
bearings and points directly (never from rounded p, q, r), intersected exactly
(:mod:`p3p.exact.conics`), and each physical solution's pose is evaluated in interval
arithmetic (arb) and rounded once. Inputs are 3 rows of 3 rationals (``fmpq``); the float
boundary (:mod:`p3p.geometry`) validates user arrays and converts them.

>>> from flint import fmpq
>>> rows = lambda m: [[fmpq(v) for v in row] for row in m]
>>> X = rows([[0, 0, 4], [1, 0, 5], [0, 1, 6]])      # camera at the origin, R = I, t = 0
>>> pose_count(X, X)
2
>>> [[round(v, 12) for v in row] for row in poses(X, X)[0][0]][0]
[1.0, 0.0, 0.0]
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

from flint import arb, ctx, fmpq, fmpz

from p3p.exact.conics import Conic, intersect_conics
from p3p.exact.oracle import PhysicalSolution, physical_solutions_of
from p3p.exact.system import InfiniteSolutions, Params, rational_rows

__all__ = [
    "Rows",
    "rational_sqrt",
    "conics_of_instance",
    "physical_solutions_of_instance",
    "pose_count",
    "poses",
    "params_of_instance",
    "pose_from_camera_points",
]

#: Three rows (A, B, C) of three exact coordinates.
Rows = Sequence[Sequence[fmpq]]


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _sub(u, v):
    return [u[0] - v[0], u[1] - v[1], u[2] - v[2]]


def rational_sqrt(v: fmpq) -> fmpq | None:
    """The rational square root of ``v >= 0`` if it has one, else None.

    >>> rational_sqrt(fmpq(9, 4)), rational_sqrt(fmpq(2))
    (3/2, None)
    """
    n, d = fmpz(v.p), fmpz(v.q)
    rn, rd = n.isqrt(), d.isqrt()
    return fmpq(rn, rd) if rn * rn == n and rd * rd == d else None


def conics_of_instance(v: Rows, X: Rows) -> tuple[Conic, Conic]:
    """The P3P conics of (unnormalised) bearings ``v`` and points ``X``, exactly.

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


def physical_solutions_of_instance(v: Rows, X: Rows) -> list[PhysicalSolution]:
    """The distinct physical solutions ``(x, y)`` of the instance, with multiplicities.

    Raises :class:`~p3p.exact.system.InfiniteSolutions` (a ValueError) if there are
    infinitely many (a camera on a critical curve in the plane ABC).
    """
    inter = intersect_conics(*conics_of_instance(v, X))
    if inter.infinite:
        raise InfiniteSolutions("the instance has infinitely many solutions (camera on a critical curve in the plane ABC)")
    solutions, _ = physical_solutions_of(inter)
    return solutions


def pose_count(v: Rows, X: Rows) -> int:
    """The exact number of distinct poses of the instance."""
    return len(physical_solutions_of_instance(v, X))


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


def pose_from_camera_points(cam_pts, world_pts, sqrt: Callable):
    """R, t with ``cam = R world + t`` for congruent triangles (R from the two frames).

    Generic in the number type: ``sqrt`` is its square root (arb's, numpy's).
    """
    F = _frame(*cam_pts, sqrt)
    E = _frame(*world_pts, sqrt)
    R = [[sum(F[k][i] * E[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    t = [cam_pts[0][i] - sum(R[i][j] * world_pts[0][j] for j in range(3)) for i in range(3)]
    return R, t


def poses(v: Rows, X: Rows, bits: int = 120) -> list[tuple[list[list[float]], list[float], int]]:
    """``(R, t, multiplicity)`` of every physical solution, R and t rounded once to floats.

    Each solution is isolated exactly and its pose evaluated in arb at ``bits + 40`` bits
    from a box of width ``2**-bits``, so the floats are correct to about 1e-16.
    """
    out = []
    solutions = physical_solutions_of_instance(v, X)
    with ctx.workprec(bits + 40):
        va = [[arb(c) for c in row] for row in v]
        Xa = [[arb(c) for c in row] for row in X]
        d_ac = _dot(_sub(Xa[2], Xa[0]), _sub(Xa[2], Xa[0]))
        for sol in solutions:
            bx, by = sol.point.refine(bits)
            diff = [bx * va[0][k] - va[2][k] for k in range(3)]
            mu_c = (d_ac / _dot(diff, diff)).sqrt()
            cam = [[bx * mu_c * c for c in va[0]], [by * mu_c * c for c in va[1]], [mu_c * c for c in va[2]]]
            R, t = pose_from_camera_points(cam, Xa, lambda z: z.sqrt())
            out.append(([[float(c.mid()) for c in row] for row in R], [float(c.mid()) for c in t], sol.multiplicity))
    return out


def instance_rows(bearings: Any, points: Any) -> tuple[Rows, Rows]:
    """The exact rational rows of an instance (floats at their exact binary value), checked
    exactly: no zero bearing, no two points equal, the points not on one line. ValueError
    otherwise, naming what is wrong."""
    v, X = rational_rows(bearings, "bearings"), rational_rows(points, "points")
    for i, vi in enumerate(v):
        if _dot(vi, vi) == 0:
            raise ValueError(f"bearing {'ABC'[i]} is the zero vector")
    u, w = _sub(X[1], X[0]), _sub(X[2], X[0])
    for i, j in ((0, 1), (0, 2), (1, 2)):
        if X[i] == X[j]:
            raise ValueError(f"world points {'ABC'[i]} and {'ABC'[j]} coincide")
    cross = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    if all(c == 0 for c in cross):
        raise ValueError("the world points are collinear")
    return v, X


def params_of_instance(v: Rows, X: Rows) -> Params:
    """Exact parameters (a, b, p, q, r) of rational bearings ``v`` and points ``X``.

    Bearings need not be unit, but ``2 v_i.v_j / (|v_i| |v_j|)`` must be rational: each
    product of squared norms ``|v_i|^2 |v_j|^2`` must be a rational square (true for exactly
    unit rational bearings). Otherwise p, q, r are irrational and a ValueError says so;
    :func:`poses` and :func:`pose_count` solve such instances exactly anyway.
    """
    n = [_dot(vi, vi) for vi in v]
    if any(ni == 0 for ni in n):
        raise ValueError("a bearing is the zero vector")
    d_ab = _dot(_sub(X[1], X[0]), _sub(X[1], X[0]))
    if d_ab == 0:
        raise ValueError("world points A and B coincide")
    cosines = []
    for i, j in ((1, 2), (0, 2), (0, 1)):
        root = rational_sqrt(n[i] * n[j])
        if root is None:
            raise ValueError(
                f"|x_{'ABC'[i]}|^2 |x_{'ABC'[j]}|^2 = {n[i] * n[j]} is not a rational square: "
                "the cosine is irrational; use exact_poses for such input"
            )
        cosines.append(2 * _dot(v[i], v[j]) / root)
    a = _dot(_sub(X[2], X[1]), _sub(X[2], X[1])) / d_ab
    b = _dot(_sub(X[2], X[0]), _sub(X[2], X[0])) / d_ab
    return Params.of(a, b, *cosines)
