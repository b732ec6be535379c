"""Random rational P3P parameters: generic ones and every degenerate family of the papers.

Each generator takes a numpy Generator and returns a valid Params (a, b > 0,
|p|, |q|, |r| <= 2), retrying until the family's construction lands in range.
The constructions solve the defining conditions exactly (they are linear in the
parameters chosen last), so the family condition holds exactly, not nearly.
"""

from __future__ import annotations

import numpy as np
from flint import fmpq

from p3p.exact.system import Params


def rat(rng: np.random.Generator, lo: float, hi: float, den: int = 64) -> fmpq:
    return fmpq(int(rng.integers(int(np.ceil(lo * den)), int(np.floor(hi * den)) + 1)), den)


def _valid(a, b, p, q, r) -> Params | None:
    if a > 0 and b > 0 and all(abs(v) <= 2 for v in (p, q, r)):
        return Params(a, b, p, q, r)
    return None


def _retry(build):
    def gen(rng):
        while True:
            out = build(rng)
            if out is not None:
                return out

    gen.__name__ = build.__name__
    gen.__doc__ = build.__doc__
    return gen


@_retry
def generic(rng):
    """Uniform-ish rational points of the parameter box."""
    den = int(rng.choice([8, 64, 1000]))
    return _valid(rat(rng, 1 / den, 3, den), rat(rng, 1 / den, 3, den), *(rat(rng, -2, 2, den) for _ in range(3)))


@_retry
def a_is_1(rng):
    return _valid(fmpq(1), rat(rng, 0.01, 3), rat(rng, -2, 2), rat(rng, -2, 2), rat(rng, -2, 2))


@_retry
def b_is_1(rng):
    return _valid(rat(rng, 0.01, 3), fmpq(1), rat(rng, -2, 2), rat(rng, -2, 2), rat(rng, -2, 2))


@_retry
def a_plus_b_is_1(rng):
    """Right angle at C."""
    a = rat(rng, 0.01, 0.99)
    return _valid(a, 1 - a, rat(rng, -2, 2), rat(rng, -2, 2), rat(rng, -2, 2))


@_retry
def a_equals_b(rng):
    """Isosceles: |BC| = |AC|."""
    a = rat(rng, 0.1, 3)
    return _valid(a, a, rat(rng, -2, 2), rat(rng, -2, 2), rat(rng, -2, 2))


@_retry
def q_equals_r(rng):
    q = rat(rng, -2, 2)
    return _valid(rat(rng, 0.1, 3), rat(rng, 0.1, 3), rat(rng, -2, 2), q, q)


@_retry
def isosceles_symmetric(rng):
    """a = b = 1, q = r (Gao et al. Sec. 3.4): isosceles triangle, camera on its symmetry plane."""
    q = rat(rng, -2, 2)
    return _valid(fmpq(1), fmpq(1), rat(rng, -2, 2), q, q)


@_retry
def equilateral_axis(rng):
    """a = b = 1, p = q = r: equilateral triangle, camera on its axis."""
    t = rat(rng, -2, 2)
    return _valid(fmpq(1), fmpq(1), t, t, t)


@_retry
def orthogonal_rays(rng):
    """p = q = r = 0: mutually orthogonal viewing rays."""
    zero = fmpq(0)
    return _valid(rat(rng, 0.05, 3), rat(rng, 0.05, 3), zero, zero, zero)


@_retry
def p_r_zero(rng):
    """p = r = 0, contained in rx = p."""
    zero = fmpq(0)
    return _valid(rat(rng, 0.05, 3), rat(rng, 0.05, 3), zero, rat(rng, -2, 2), zero)


@_retry
def rx_equals_p(rng):
    """A solution with r x = p: the recovery y = -N(x)/(b(rx - p)) breaks there."""
    x0, y0, r = rat(rng, 0.1, 3), rat(rng, 0.1, 3), rat(rng, -2, 2)
    if r == 0:
        return None
    p = r * x0
    # p1(x0, y0) = y0^2 + 1 - p y0 + a (r x0 y0 - x0^2 - y0^2) = 0, linear in a
    k = r * x0 * y0 - x0 * x0 - y0 * y0
    if k == 0:
        return None
    a = -(y0 * y0 + 1 - p * y0) / k
    b = rat(rng, 0.05, 3)
    # p2(x0, y0) = x0^2 + 1 - q x0 + b (r x0 y0 - x0^2 - y0^2) = 0, linear in q
    q = (x0 * x0 + 1 + b * k) / x0
    return _valid(a, b, p, q, r)


def _solve2(m11, m12, m21, m22, c1, c2):
    det = m11 * m22 - m12 * m21
    if det == 0:
        return None
    return (c1 * m22 - m12 * c2) / det, (m11 * c2 - c1 * m21) / det


@_retry
def tangent(rng):
    """A double (tangent) solution at a random point: p1 = p2 = det J = 0 there."""
    x0, y0, r, a = rat(rng, 0.1, 3), rat(rng, 0.1, 3), rat(rng, -2, 2), rat(rng, 0.1, 3)
    k = r * x0 * y0 - x0 * x0 - y0 * y0
    p = (y0 * y0 + 1 + a * k) / y0
    p1x = -2 * a * x0 + a * r * y0
    p1y = 2 * (1 - a) * y0 - p + a * r * x0
    # p2 = x0^2 + 1 - q x0 + b k = 0;  det J = p1x * p2y - p1y * p2x = 0 with
    # p2x = 2 x0 - q + b (r y0 - 2 x0),  p2y = b (r x0 - 2 y0): linear in (b, q).
    sol = _solve2(k, -x0, p1x * (r * x0 - 2 * y0) - p1y * (r * y0 - 2 * x0), p1y, -(x0 * x0 + 1), p1y * 2 * x0)
    if sol is None:
        return None
    b, q = sol
    return _valid(a, b, p, q, r)


@_retry
def shared_x(rng):
    """Two solutions with the same x (a fibre of the y-resultant holds two points).

    On p2 at fixed x0 the two y-roots sum to r x0 (Vieta), so y2 = r x0 - y1.
    """
    x0, y1, r = rat(rng, 0.1, 3), rat(rng, 0.1, 3), rat(rng, -2, 2)
    y2 = r * x0 - y1
    if y1 == y2:
        return None
    k1, k2 = r * x0 * y1 - x0 * x0 - y1 * y1, r * x0 * y2 - x0 * x0 - y2 * y2
    # p1: a k_i - p y_i = -(y_i^2 + 1);  p2: b k1 - q x0 = -(x0^2 + 1) (k1 = k2)
    ap = _solve2(k1, -y1, k2, -y2, -(y1 * y1 + 1), -(y2 * y2 + 1))
    if ap is None:
        return None
    b = rat(rng, 0.05, 3)
    return _valid(ap[0], b, ap[1], (x0 * x0 + 1 + b * k1) / x0, r)


@_retry
def shared_y(rng):
    """Two solutions with the same y (a fibre of the x-resultant holds two points).

    On p1 at fixed y0 the two x-roots sum to r y0 (Vieta), so x2 = r y0 - x1.
    """
    y0, x1, r = rat(rng, 0.1, 3), rat(rng, 0.1, 3), rat(rng, -2, 2)
    x2 = r * y0 - x1
    if x1 == x2:
        return None
    k1, k2 = r * x1 * y0 - x1 * x1 - y0 * y0, r * x2 * y0 - x2 * x2 - y0 * y0
    a = rat(rng, 0.05, 3)
    p = (y0 * y0 + 1 + a * k1) / y0
    bq = _solve2(k1, -x1, k2, -x2, -(x1 * x1 + 1), -(x2 * x2 + 1))
    if bq is None:
        return None
    return _valid(a, bq[0], p, bq[1], r)


@_retry
def leading_coefficient_zero(rng):
    """a b r^2 = (a + b - 1)^2: the y-resultant drops to degree <= 3 in x."""
    a, m = rat(rng, 0.05, 3), rat(rng, 0.2, 2)
    b = a * m * m
    r = (a + b - 1) / (a * m)
    return _valid(a, b, rat(rng, -2, 2), rat(rng, -2, 2), r)


def _rational_cos_sin(rng):
    t = rat(rng, -3, 3, 16)
    return (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)


@_retry
def coplanar(rng):
    """p^2 + q^2 + r^2 - pqr - 4 = 0: the camera in the plane of A, B, C (r = 2cos(th +- ph))."""
    (c1, s1), (c2, s2) = _rational_cos_sin(rng), _rational_cos_sin(rng)
    sgn = 1 if rng.random() < 0.5 else -1
    return _valid(rat(rng, 0.05, 3), rat(rng, 0.05, 3), 2 * c1, 2 * c2, 2 * (c1 * c2 - sgn * s1 * s2))




def _circle_point(t: fmpq) -> tuple[fmpq, fmpq]:
    """Point at angle 2*alpha on the unit circle, alpha with rational cos and sin: chords are rational."""
    c, s = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
    return c * c - s * s, 2 * c * s


def _chord_cos2(P, U, V) -> fmpq:
    from p3p.exact.poses import rational_sqrt

    du, dv = (U[0] - P[0], U[1] - P[1]), (V[0] - P[0], V[1] - P[1])
    nn = rational_sqrt((du[0] ** 2 + du[1] ** 2) * (dv[0] ** 2 + dv[1] ** 2))
    return 2 * (du[0] * dv[0] + du[1] * dv[1]) / nn


@_retry
def circumcircle_in_plane(rng):
    """Camera on the circumcircle of ABC, in its plane: infinitely many solutions (inscribed angles)."""
    ts = {rat(rng, -4, 4, 7) for _ in range(4)}
    if len(ts) < 4:
        return None
    A, B, C, P = (_circle_point(t) for t in ts)
    d = lambda U, V: (U[0] - V[0]) ** 2 + (U[1] - V[1]) ** 2
    return _valid(d(B, C) / d(A, B), d(A, C) / d(A, B), _chord_cos2(P, B, C), _chord_cos2(P, A, C), _chord_cos2(P, A, B))


@_retry
def all_rays_equal(rng):
    """p = q = r = 2 (one bearing for all three points): p1, p2 are line pairs through (1, 1),
    which is a single solution of multiplicity 4 (infinite when b = (1 +- sqrt(a))^2)."""
    two = fmpq(2)
    return _valid(rat(rng, 0.05, 3), rat(rng, 0.05, 3), two, two, two)


FAMILIES = [
    a_is_1,
    b_is_1,
    a_plus_b_is_1,
    a_equals_b,
    q_equals_r,
    isosceles_symmetric,
    equilateral_axis,
    orthogonal_rays,
    p_r_zero,
    rx_equals_p,
    tangent,
    shared_x,
    shared_y,
    leading_coefficient_zero,
    coplanar,
    all_rays_equal,
]
