"""A certified stability margin: how far the parameters may move before the count can change.

``stability_margin(params)`` returns a rational ρ ≥ 0 such that every parameter point
(a′, b′, p′, q′, r′) with ``max |θ′ − θ| < ρ`` has the same number of physical solutions
as ``params``, and ρ = 0 exactly on the border, where the count changes arbitrarily close or
the structure of the system does:

* outside Zhou–Wang's main branch (their 8: a lower-dimensional branch, a leading
  coefficient a₀ = 0 sending a solution to infinity, b₀ = 0, a coplanar camera — whose
  circumcircle carries the infinite solution sets — or no complex solution);
* a multiple root of the eliminant f(x) (a double solution);
* a solution with x = 0 or y = 0.

Off the border the certificate is a proof over the whole parameter box Θ = θ ± ρ, by
interval arithmetic (python-flint's arb), no sampling. Two proofs are tried:

* the count (:class:`_CountCertificate`): with f(x; θ) = Res_y(p1, p2), whose leading
  coefficient is a₀, a physical solution is a root x > 0 of f at which y — unique, from
  b·p1 + (1 − a)·p2 = b(rx − p)·y + N(x) — is positive. On Θ: a₀ ≠ 0 (no root leaves to
  infinity; f is not identically 0, so the conics share no component); every positive
  real root of f(·; θ) sits in an interval where f changes sign at both ends, f′ ≠ 0 and
  the sign of y is fixed; and the rest of [0, R] (R a root bound over Θ) holds no root.
  Negative and non-real roots may do as they like: to become physical a root has to
  enter x > 0 at x = 0 or as a new real root there, both excluded. Every enclosure of f
  is in mean-value form in θ (f(x; θ₀) + Σ ∂f/∂θ_k(x; Θ)·(Θ_k − θ₀_k)).
* where that finds nothing, the four solutions (``certify_box``): the complex solutions
  of p1 = p2 = 0 are enclosed in four pairwise disjoint boxes of C², and the Krawczyk
  operator K(X) = c − Y·F(c; Θ) + (I − Y·J(X; Θ))·(X − c) of each box lies in its
  interior, so for every θ ∈ Θ each box holds exactly one solution (Krawczyk 1969;
  Neumaier 1990, Thm 5.1.8). Two conics meet in at most four points unless they share a
  component, which needs a coplanar camera; the coplanarity term is bounded away from 0
  on Θ, so these are all the solutions at every θ ∈ Θ. A box centred on the real plane
  holds a real solution (its conjugate lies in the same box, and the solution there is
  unique); a box off the real plane holds a non-real one. A real box with x > 0 and
  y > 0 stays there; any other real box keeps a negative coordinate negative.

Either way no solution along Θ becomes or stops being physical: the number of physical
solutions is the same at every point of Θ.

ρ is found by doubling from a first-order estimate (the solutions' sensitivities
J⁻¹·∂F/∂θ against their distances to each other and to the axes) and bisecting between
the largest certified and the smallest failed radius; it is a dyadic rational.
``stability_margin(bearings, points)`` does the same in the instance's own coordinates:
the three angles at the camera (radians) and the side ratios |BC|/|AB|, |AC|/|AB|
(relative change), the box of (a, b, p, q, r) they span enclosed by arb's cos.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from flint import acb, arb, arb_poly, ctx, fmpq

from p3p.exact import algebraic, cgs, gao
from p3p.exact.system import Params, to_rational

__all__ = ["Margin", "stability_margin", "parameter_margin", "instance_point", "certify_box", "MAIN_BRANCH"]

MAIN_BRANCH = 8  # Zhou–Wang's generic branch
_PREC = 128
_INFLATE = 2.0  # box radius over the first-order movement: room for the interval overestimate


@dataclass(frozen=True)
class Margin:
    """``rho``: the certified radius (max-norm; 0 on the border); ``reason``: why it is 0;
    ``count``: the exact count at the point; ``coordinates``: ``"parameters"`` (a, b, p, q, r)
    or ``"instance"`` (angles in radians, relative side ratios); ``checks``: boxes tried;
    ``solutions``: the solutions (x, y) as complex balls, all four, or the real ones only
    where the eliminant's height took the exact real-root route (algebraic.py): then only
    the count-only certificate is tried."""

    rho: fmpq
    reason: str | None
    count: int | None
    coordinates: str = "parameters"
    checks: int = 0
    solutions: list = field(default_factory=list, repr=False, compare=False)

    @property
    def critical(self) -> bool:
        return self.rho == 0


def _border(prm: Params):
    """(reason, None) on the border; else (None, (f, g, roots)) with the exact solutions."""
    located = cgs.locate(prm)
    if located == cgs.OUTSIDE_S:
        return "outside the parameter set S (a coplanar camera)", None
    if located == cgs.NO_SOLUTION:
        return "no complex solution (a lower-dimensional cell)", None
    if located.zhou_wang != MAIN_BRANCH:
        return f"on the lower-dimensional Zhou–Wang branch {located.zhou_wang} (Gao component {gao.component_of(prm).component})", None
    pt = prm.as_tuple()
    f, g, _ = gao.specialize(gao.sets()[8], pt)  # our set 9: Gao's TS₁ on the main branch
    if f.gcd(f.derivative()).degree() > 0:
        return "a multiple root of the eliminant (a double solution)", None
    if f(0) == 0:
        return "a solution with x = 0", None
    c, h0 = g[1], g[0]  # y = −h0(x)/c, c a non-zero constant on the main branch
    if f.gcd(h0).degree() > 0:
        return "a solution with y = 0", None
    y_of = lambda x: -_horner(h0, x) / acb(arb(c(0)))  # noqa: E731
    if algebraic.height_bits(f) > algebraic.STURM_HEIGHT_BITS:
        # Coefficients so large that FLINT's complex roots may take minutes (algebraic.py):
        # the real roots exactly, to _PREC bits, for the count-only certificate, which
        # follows nothing else; the complex ones only if that certificate fails, and only
        # where Mahler's bound keeps the roots from clustering (_CLUSTER_BITS).
        real = []
        for root in algebraic.real_roots(f):
            root.refine(fmpq(1, 2 ** _PREC) * max(fmpq(1), abs(root.lo), abs(root.hi)))
            real.append(acb(algebraic.ball_of(root)))
        roots = _Roots((x, y_of(x)) for x in real)
        if _separation_bits(f) <= _CLUSTER_BITS:
            roots.complete = lambda: _Roots((r, y_of(r)) for r, _ in f.complex_roots())
        else:
            roots.partial_height = algebraic.height_bits(f)
    else:
        roots = _Roots((r, y_of(r)) for r, _ in f.complex_roots())
    return None, (f, g, roots)


class _Roots(list):
    """The solutions (x, y) as complex balls: all of them, or the real ones only where
    ``complete`` (which computes them all) or ``partial_height`` (the eliminant's height in
    bits, where its roots may cluster too tightly for FLINT to compute them soon) is set."""

    complete = None
    partial_height: int | None = None


#: Roots of the eliminant possibly closer than 2^-_CLUSTER_BITS (Mahler's bound): FLINT's
#: complex roots, whose iteration converges linearly on clusters, are not asked for. At
#: a = 10^100, 10^200, 10^300, 10^400 (b = p = q = r = 1: two clusters) the bound is
#: 2^-673, 2^-1340, 2^-2002, 2^-2669 and they took 0.008 s, 0.2 s, 3.2 s, 44 s.
_CLUSTER_BITS = 700


def _bits(v: fmpq) -> int:
    """≈ log2 |v| for v ≠ 0."""
    return v.p.bit_length() - v.q.bit_length()


def _separation_bits(f) -> float:
    """−log2 of Mahler's lower bound on the distance between two roots of f, taken for
    the monic f/lc (scale-free): sqrt(3 |disc|) / (n^((n+2)/2) ‖f/lc‖₂^(n−1))."""
    g = f / f.coeffs()[-1]
    n = g.degree()
    disc = g.discriminant()
    norm_bits = max(_bits(abs(fmpq(c))) for c in g.coeffs() if c != 0) + 0.5 * math.log2(n + 1)
    return -(0.5 * (math.log2(3) + _bits(abs(fmpq(disc)))) - (n + 2) / 2 * math.log2(n) - (n - 1) * norm_bits)


def _no_box(roots) -> str:
    if roots.partial_height is not None:
        return (f"no box certified: the count-only certificate fails here, and the eliminant's roots (height "
                f"{roots.partial_height} bits) may lie within 2^-{_CLUSTER_BITS} of each other, where the four "
                f"solutions are not computed (FLINT's complex roots can take minutes there)")
    return "no box certified (numerically too close to the border)"


def _horner(poly, z: acb) -> acb:
    out = acb(0)
    for cf in reversed(poly.coeffs()):
        out = out * z + acb(arb(fmpq(cf)))
    return out


def _F(x, y, a, b, p, q, r):
    p1 = (1 - a) * y * y - a * x * x - p * y + a * r * x * y + 1
    p2 = (1 - b) * x * x - b * y * y - q * x + b * r * x * y + 1
    return p1, p2


def _J(x, y, a, b, p, q, r):
    return ((-2 * a * x + a * r * y, 2 * (1 - a) * y - p + a * r * x),
            (2 * (1 - b) * x - q + b * r * y, -2 * b * y + b * r * x))


def _dF_dtheta(x, y, a, b, p, q, r):
    """∂(p1, p2)/∂(a, b, p, q, r) at a point."""
    return ((-y * y - x * x + r * x * y, 0, -y, 0, a * x * y),
            (0, -x * x - y * y + r * x * y, 0, -x, b * x * y))


def _inverse(m):
    (a, b), (c, d) = m
    det = a * d - b * c
    return ((d / det, -b / det), (-c / det, a / det))


def _mid(z: acb) -> acb:
    return z.mid()


def _square(c: acb, r: arb) -> acb:
    """The box c ± r in real and imaginary part."""
    return acb(arb(c.real.mid(), r), arb(c.imag.mid(), r))


@dataclass(frozen=True)
class _Centre:
    """A solution's centre c (midpoints), Y = J(c; θ₀)⁻¹ and c − Y·F(c; θ₀): what every
    Krawczyk test of its boxes shares."""

    c: tuple
    Y: tuple
    newton: tuple
    real: bool


def _centre(x: acb, y: acb, theta_mid) -> _Centre:
    c = (_mid(x), _mid(y))
    Y = tuple(tuple(_mid(v) for v in row) for row in _inverse(_J(*c, *theta_mid)))
    F0 = _F(*c, *theta_mid)
    newton = tuple(c[i] - (Y[i][0] * F0[0] + Y[i][1] * F0[1]) for i in range(2))
    return _Centre(c, Y, newton, c[0].imag == 0 and c[1].imag == 0)


def _krawczyk(z: _Centre, X, theta, U) -> tuple:
    """K(X) over the parameter box ``theta`` (U = Θ − θ₀), coordinate by coordinate.

    F(c; Θ) is enclosed in mean-value form, F(c; θ₀) + Σ_k ∂F/∂θ_k(c; Θ)·(Θ_k − θ₀_k), with
    Y applied before the interval factor: evaluating the monomials of F over Θ directly
    loses the cancellation in ∂F/∂θ and would inflate K several times.
    """
    c, Y = z.c, z.Y
    dF = _dF_dtheta(*c, *theta)
    JX = _J(*X, *theta)
    d = (X[0] - c[0], X[1] - c[1])
    out = []
    for i in range(2):
        k = z.newton[i]
        for n in range(5):
            k -= (Y[i][0] * dF[0][n] + Y[i][1] * dF[1][n]) * U[n]
        for j in range(2):
            m = (1 if i == j else 0) - (Y[i][0] * JX[0][j] + Y[i][1] * JX[1][j])
            k += m * d[j]
        out.append(k)
    return tuple(out)


def _box_for(z: _Centre, rad: arb, theta, U):
    """The box of radius ``rad`` around z if Krawczyk's test passes there over Θ, else None.

    (Widening the box does not help: K grows with the box's square through the Jacobian's
    variation, so where the test fails at the first-order radius it fails wider too.)"""
    X = (_square(z.c[0], rad), _square(z.c[1], rad))
    K = _krawczyk(z, X, theta, U)
    if X[0].contains_interior(K[0]) and X[1].contains_interior(K[1]):
        return X, rad
    return None


def certify_box(theta: tuple, theta0: tuple, centres: list, radii: list) -> bool:
    """Whether the count is constant on the parameter box ``theta`` (five arb intervals)
    around ``theta0`` (the point the centres were computed at), each solution (a
    :class:`_Centre`) enclosed in a square of at least ``radii[i]`` around it."""
    a, b, p, q, r = theta
    cop = p * p + q * q + r * r - p * q * r - 4
    if cop.contains(0) or a.contains(0) or b.contains(0):
        return False
    U = [t - t0 for t, t0 in zip(theta, theta0)]
    boxes = []
    for z, rad in zip(centres, radii):
        found = _box_for(z, rad, theta, U)
        if found is None:
            return False
        X, rad = found
        cx, cy = z.c
        if z.real:
            # physical: must stay so (both away from 0); not physical: must stay so (a
            # negative coordinate away from 0; the other may do as it likes)
            x_neg, y_neg = cx.real < 0 and abs(cx.real) > rad, cy.real < 0 and abs(cy.real) > rad
            if not (x_neg or y_neg) and (abs(cx.real) <= rad or abs(cy.real) <= rad):
                return False
        elif abs(cx.imag) <= rad and abs(cy.imag) <= rad:  # could reach the real plane
            return False
        for Z in boxes:
            if X[0].overlaps(Z[0]) and X[1].overlaps(Z[1]):
                return False
        boxes.append(X)
    return True


def _sensitivities(roots, theta_mid, scale) -> list[float]:
    """Per solution: Σ_k |∂X/∂θ_k|·scale_k (max over x, y), a first-order speed (in ball
    arithmetic at the midpoints, so that parameters beyond double range do not overflow;
    a speed beyond it is inf, and its box then fails rather than guesses)."""
    out = []
    th = [acb(t) for t in theta_mid]
    for x, y in roots:
        xm, ym = _mid(x), _mid(y)
        (j11, j12), (j21, j22) = _J(xm, ym, *th)
        dF = _dF_dtheta(xm, ym, *th)
        det = j11 * j22 - j12 * j21
        # dX = −J⁻¹ dF (Cramer), column by column
        rows = [[abs((j22 * f1 - j12 * f2) / det) * sc for f1, f2, sc in zip(dF[0], dF[1], scale)],
                [abs((j11 * f2 - j21 * f1) / det) * sc for f1, f2, sc in zip(dF[0], dF[1], scale)]]
        speed = max(float(sum(row, arb(0)).mid()) for row in rows)
        out.append(speed if speed == speed else math.inf)
    return out


def _first_guess(roots, speed) -> float:
    """Half the first-order radius at which two boxes would touch or one reach an axis."""
    pts = [(complex(_mid(x)), complex(_mid(y))) for x, y in roots]
    best = np.inf
    for i, (x, y) in enumerate(pts):
        s = max(speed[i], 1e-300)
        if x.imag == 0 and y.imag == 0:
            negative = [abs(v.real) for v in (x, y) if v.real < 0]
            best = min(best, (max(negative) if negative else min(abs(x.real), abs(y.real))) / s)
        else:
            best = min(best, max(abs(x.imag), abs(y.imag)) / s)
        for j in range(i):
            sep = max(abs(x - pts[j][0]), abs(y - pts[j][1]))
            best = min(best, sep / (s + speed[j]))
    return 0.5 * best if np.isfinite(best) else 1.0


def _search(certify, guess: float, bisections: int = 2) -> tuple[fmpq, int]:
    """The largest dyadic radius certified, from ``guess``: halve until one passes, double
    while they pass, then bisect between the last pass and the first failure."""
    checks = 0
    k = int(np.floor(np.log2(max(guess, 2.0 ** -200))))
    good = bad = None
    for _ in range(80):
        rho = fmpq(2) ** k
        checks += 1
        if certify(rho):
            good = rho
            if bad is not None:
                break
            k += 1
        else:
            bad = rho
            if good is not None:
                break
            k -= 1
    if good is None:
        return fmpq(0), checks
    if bad is None:
        return good, checks
    for _ in range(bisections):
        mid = (good + bad) / 2
        checks += 1
        if certify(mid):
            good = mid
        else:
            bad = mid
    return good, checks


_UNIT = arb(0, 1)  # [−1, 1]


def _param_box(pt, rho) -> tuple:
    return tuple(arb(v) + _UNIT * arb(rho) for v in pt)


def stability_margin(*args: Any) -> Margin:
    """The certified margin of a parameter point, or of an instance (bearings, points).

    ``stability_margin(params)``: ρ in the max-norm of (a, b, p, q, r).
    ``stability_margin(bearings, points)``: ρ bounding the change of each angle at the
    camera (radians) and the relative change of the side ratios |BC|/|AB| and |AC|/|AB|.
    """
    if len(args) not in (1, 2):
        raise TypeError("stability_margin(params) or stability_margin(bearings, points)")
    with ctx.workprec(_PREC):
        if len(args) == 2:
            return _instance_margin(*args)
        return parameter_margin(Params.of(args[0]))


def _count(prm: Params) -> int | None:
    from p3p.exact.oracle import count_physical_solutions

    return count_physical_solutions(prm).count


def _by_urgency(roots, speed):
    """The solutions, the one nearest a failure first (so that a failing box fails fast)."""
    def slack(i):
        x, y = (complex(_mid(v)) for v in roots[i])
        negative = [abs(v.real) for v in (x, y) if v.real < 0]
        if x.imag == 0 and y.imag == 0:
            near = max(negative) if negative else min(abs(x.real), abs(y.real))
        else:
            near = max(abs(x.imag), abs(y.imag))
        return near / max(speed[i], 1e-300)

    order = sorted(range(len(roots)), key=slack)
    return [roots[i] for i in order], [speed[i] for i in order]


def _certified_radius(pt, roots, box_of, scale) -> tuple[fmpq, int, list]:
    """The largest radius ρ found (and the boxes tried) at which the count is certified on
    ``box_of(ρ)``, a parameter box around ``pt`` that moves each parameter by at most
    ``scale[k]·ρ`` to first order: the count-only certificate first (usually several times
    wider), the four tracked solutions where it finds nothing (where ``roots`` holds them
    all). Returns the solutions used too."""
    counting = _CountCertificate(pt, roots)
    widest = to_rational(max(scale))  # how fast the parameters move per unit of ρ, at most
    rho, checks = _search(lambda r: counting.certify(box_of(r), r * widest), counting.guess(roots) / max(scale))
    if rho > 0:
        return rho, checks, roots
    if roots.complete is not None:
        roots = roots.complete()
    if roots.partial_height is not None:
        return fmpq(0), checks, roots
    used = roots
    speed = _sensitivities(roots, pt, scale)
    guess = _first_guess(roots, speed)
    roots, speed = _by_urgency(roots, speed)
    mid = tuple(arb(v) for v in pt)
    centres = [_centre(x, y, mid) for x, y in roots]

    def certify(r: fmpq) -> bool:
        radii = [arb(_INFLATE * s * float(r) + 1e-30) for s in speed]
        return certify_box(box_of(r), mid, centres, radii)

    rho, more = _search(certify, guess)
    return rho, checks + more, used


def parameter_margin(prm: Params, count: int | None = None) -> Margin:
    """:func:`stability_margin` of a checked parameter point, at the caller's working
    precision; ``count``, when the caller knows it, saves recounting."""
    reason, found = _border(prm)
    if reason is not None:
        return Margin(fmpq(0), reason, _count(prm) if count is None else count)
    f, g, roots = found
    pt = prm.as_tuple()
    rho, checks, roots = _certified_radius(pt, roots, lambda r: _param_box(pt, r), [1.0] * 5)
    if count is None:
        count = gao.count_in_branch(pt, cgs.locate(prm)).count
    return Margin(rho, None if rho > 0 else _no_box(roots), count,
                  "parameters", checks, roots)


def _instance_box(angles, sides, rho: fmpq) -> tuple:
    """The (a, b, p, q, r) box spanned by angles ± ρ (radians) and side ratios × (1 ± ρ)."""
    al, be, ga = (v + _UNIT * arb(rho) for v in angles)
    s1, s2 = (s * (1 + _UNIT * arb(rho)) for s in sides)
    return (s1 * s1, s2 * s2, 2 * al.cos(), 2 * be.cos(), 2 * ga.cos())


def instance_point(bearings, points):
    """(pt, angles, sides): a rational parameter point of the instance, and arb enclosures
    of its angles α, β, γ (radians) and side ratios |BC|/|AB|, |AC|/|AB|.

    With rational cosines (exactly unit rational bearings) pt is the instance's own point;
    otherwise (float bearings) p, q, r are irrational and pt takes rationals inside their
    enclosures: the certified box is built around the enclosures, so it holds the
    instance's true point, and the count certified there is the instance's."""
    from p3p.exact.poses import instance_rows, params_of_instance

    v, X = instance_rows(bearings, points)
    dot = lambda u, w: u[0] * w[0] + u[1] * w[1] + u[2] * w[2]  # noqa: E731
    sub = lambda u, w: [u[0] - w[0], u[1] - w[1], u[2] - w[2]]  # noqa: E731
    d_ab = dot(sub(X[1], X[0]), sub(X[1], X[0]))
    a = dot(sub(X[2], X[1]), sub(X[2], X[1])) / d_ab
    b = dot(sub(X[2], X[0]), sub(X[2], X[0])) / d_ab
    n = [dot(vi, vi) for vi in v]
    cosines = [arb(dot(v[i], v[j])) / (arb(n[i]) * arb(n[j])).sqrt() for i, j in ((1, 2), (0, 2), (0, 1))]
    angles = tuple(c.acos() for c in cosines)
    try:
        pqr = params_of_instance(v, X).as_tuple()[2:]  # exact where the cosines are rational
    except ValueError:
        pqr = tuple(_to_fmpq(2 * c) for c in cosines)
    return (a, b) + pqr, angles, (arb(a).sqrt(), arb(b).sqrt())


def _to_fmpq(v: arb) -> fmpq:
    m, e = v.mid().man_exp()
    return fmpq(int(m)) * fmpq(2) ** int(e) if e >= 0 else fmpq(int(m), 2 ** int(-e))


def _instance_margin(bearings, points) -> Margin:
    pt, angles, sides = instance_point(bearings, points)
    prm = Params.unchecked(*pt)
    reason, found = _border(prm)
    if reason is not None:
        return Margin(fmpq(0), reason, _count(prm), "instance")
    f, g, roots = found
    # first order: dθ/dρ per coordinate (a = s², relative: 2a; p = 2cos α: 2 sin α)
    scale = [2 * float(pt[0]), 2 * float(pt[1])] + [2 * abs(float(a.sin())) for a in angles]
    rho, checks, roots = _certified_radius(pt, roots, lambda r: _instance_box(angles, sides, r), scale)
    count = gao.count_in_branch(pt, cgs.locate(prm)).count
    return Margin(rho, None if rho > 0 else _no_box(roots), count,
                  "instance", checks, roots)


# ---------------------------------------------------------------- the count-only certificate

def _pencil(th):
    """p1 = A2 y² + A1 y + A0 and p2 = B2 y² + B1 y + B0 with coefficients in x (arb_poly)."""
    a, b, p, q, r = th
    return (arb_poly([1 - a]), arb_poly([-p, a * r]), arb_poly([1, 0, -a]),
            arb_poly([-b]), arb_poly([0, b * r]), arb_poly([1, -q, 1 - b]))


def _resultant(A2, A1, A0, B2, B1, B0):
    """Res_y(p1, p2) = (A2B0 − A0B2)² − (A2B1 − A1B2)(A1B0 − A0B1): the eliminant f(x)."""
    P, Q, S = A2 * B0 - A0 * B2, A2 * B1 - A1 * B2, A1 * B0 - A0 * B1
    return P * P - Q * S, (P, Q, S)


def _resultant_partials(th):
    """∂f/∂θ_k (k = a, b, p, q, r) as arb_poly in x, over the box ``th``."""
    a, b, p, q, r = th
    A2, A1, A0, B2, B1, B0 = parts = _pencil(th)
    _, (P, Q, S) = _resultant(*parts)
    zero, one = arb_poly([0]), arb_poly([1])
    x, x2 = arb_poly([0, 1]), arb_poly([0, 0, 1])
    # (dA2, dA1, dA0, dB2, dB1, dB0) per parameter
    d = {
        "a": (-one, x * r, -x2, zero, zero, zero),
        "b": (zero, zero, zero, -one, x * r, -x2),
        "p": (zero, -one, zero, zero, zero, zero),
        "q": (zero, zero, zero, zero, zero, -x),
        "r": (zero, x * a, zero, zero, x * b, zero),
    }
    out = []
    for k in "abpqr":
        dA2, dA1, dA0, dB2, dB1, dB0 = d[k]
        dP = dA2 * B0 + A2 * dB0 - dA0 * B2 - A0 * dB2
        dQ = dA2 * B1 + A2 * dB1 - dA1 * B2 - A1 * dB2
        dS = dA1 * B0 + A1 * dB0 - dA0 * B1 - A0 * dB1
        out.append(2 * P * dP - (dQ * S + Q * dS))
    return out


def _sign_of_y(x: arb, th) -> arb:
    """A quantity with the sign of y at a root x (main branch): from b·p1 + (1−a)·p2 =
    b(rx − p)·y + N(x), y = −N(x)/(b(rx − p))."""
    a, b, p, q, r = th
    N = (1 - a - b) * x * x + (a - 1) * q * x + 1 - a + b
    return -N * b * (r * x - p)


class _CountCertificate:
    """Is the number of physical solutions constant on a parameter box? Only the positive
    real roots of the eliminant f are followed (each in an interval where f changes sign,
    f′ ≠ 0 and the sign of y is fixed, over the whole box), and every other part of
    [0, R] — R a root bound over the box — is shown free of roots of f. Negative and
    non-real roots may do as they like: to become physical a root must enter x > 0 through
    x = 0, or as a new real root there (a double root first), both excluded."""

    def __init__(self, pt, roots):
        self.theta0 = tuple(arb(v) for v in pt)
        self.f0, _ = _resultant(*_pencil(self.theta0))
        self.df0 = self.f0.derivative()
        grads = _resultant_partials(self.theta0)
        self.tracked, self.speed = [], []
        for x, _ in roots:
            xm = _mid(x)
            if xm.imag == 0 and xm.real > 0:
                xr = xm.real
                slope = abs(float(self.df0(xr)))
                self.tracked.append(xr)
                self.speed.append(sum(abs(float(g(xr))) for g in grads) / max(slope, 1e-300))
        self.evaluations = 0

    def guess(self, roots) -> float:
        """Half the first-order radius at which a positive real root would meet x = 0 or
        another root, or another root reach the positive half-axis. Only a starting
        point for the certified search: coefficients beyond float range (overflow to inf,
        NaN) leave it at 1, silently."""
        with np.errstate(all="ignore"):
            return self._guess(roots)

    def _guess(self, roots) -> float:
        f = np.array([float(c) for c in reversed(self.f0.coeffs())])
        grads = [np.array([float(c) for c in reversed(g.coeffs())]) for g in _resultant_partials(self.theta0)]
        df = np.polyder(f)
        zs = [complex(_mid(x)) for x, _ in roots]
        best = np.inf
        for i, z in enumerate(zs):
            s = sum(abs(np.polyval(g, z)) for g in grads) / max(abs(np.polyval(df, z)), 1e-300)
            if z.imag == 0 and z.real > 0:
                near = min([z.real] + [abs(z - w) / 2 for j, w in enumerate(zs) if j != i])
            else:
                near = abs(z.imag) if z.real > 0 else abs(z)
            best = min(best, near / max(s, 1e-300))
        return 0.5 * best if np.isfinite(best) else 1.0

    def _f_at(self, x: arb, grads, U) -> arb:
        """f(x; Θ) in mean-value form in θ."""
        out = self.f0(x)
        for g, u in zip(grads, U):
            out += g(x) * u
        return out

    def _free(self, u: arb, v: arb, grads, U, depth: int) -> bool:
        """f(·; Θ) has no root on [u, v] (centred form, bisected where needed)."""
        self.evaluations += 1
        if self.evaluations > 160:
            return False
        m = (u + v) / 2
        X = _hull(u, v)
        # f₀ in centred form over X, the θ-terms (of size ρ) directly
        enc = self.f0(m) + self.df0(X) * (X - m)
        for g, w in zip(grads, U):
            enc += g(X) * w
        if not enc.contains(0):
            return True
        if depth == 0:
            return False
        return self._free(u, m, grads, U, depth - 1) and self._free(m, v, grads, U, depth - 1)

    def certify(self, theta, rho: fmpq) -> bool:
        a, b, p, q, r = theta
        # f keeps degree 4 (a₀ ≠ 0: no root leaves to infinity, f is not identically 0, so
        # the conics share no component) and a, b stay positive. Nothing else about the
        # branch is needed: a root x = p/r (b₀ = 0), where y's formula fails, is caught
        # below wherever it is positive.
        if not (a > 0 and b > 0) or ((a + b - 1) ** 2 - a * b * r * r).contains(0):
            return False
        self.evaluations = 0
        U = [t - t0 for t, t0 in zip(theta, self.theta0)]
        grads = _resultant_partials(theta)
        dgrads = [g.derivative() for g in grads]

        def df(X: arb) -> arb:  # f′(X; Θ) in mean-value form in θ
            out = self.df0(X)
            for g, u in zip(dgrads, U):
                out += g(X) * u
            return out

        f_box, _ = _resultant(*_pencil(theta))
        cs = f_box.coeffs()
        lead = abs(cs[-1])
        if lead.contains(0) or len(cs) != 5:
            return False
        bound = 1 + max((abs(c) / lead).upper() for c in cs[:-1])
        if not bound.is_finite():
            return False
        intervals = []
        for xr, s in zip(self.tracked, self.speed):
            w = arb(_INFLATE * s * float(rho) + 1e-30)
            lo, hi = xr - w, xr + w
            if not lo > 0:
                return False
            flo, fhi = self._f_at(lo, grads, U), self._f_at(hi, grads, U)
            if flo.contains(0) or fhi.contains(0) or (flo > 0) == (fhi > 0):
                return False
            I = _hull(lo, hi)
            if df(I).contains(0) or _sign_of_y(I, theta).contains(0):
                return False
            intervals.append((lo, hi))
        intervals.sort(key=lambda iv: float(iv[0]))
        edges = [arb(0)] + [e for iv in intervals for e in iv] + [arb(bound)]
        for u, v in zip(edges[0::2], edges[1::2]):
            if not u < v:
                return False  # tracked intervals overlap or reach the bound
            if not self._free(u, v, grads, U, 10):
                return False
        return True


def _hull(u: arb, v: arb) -> arb:
    """The interval [u, v] (u < v) as an arb."""
    lo, hi = u.lower(), v.upper()
    return arb((lo + hi) / 2, ((hi - lo) / 2).upper())
