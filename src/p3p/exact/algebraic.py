"""Real roots of univariate polynomials over Q: isolation, refinement, exact signs.

Everything here is exact. Floating point is used only to *guess* where roots are;
every guess is then certified by exact sign changes of the polynomial at rational
endpoints together with an exact Sturm count of its real roots. A guess that
cannot be certified falls back to exact Sturm bisection, so no float ever decides
anything.

A :class:`RealRoot` is the unique root of a squarefree ``h`` in a rational interval
``[lo, hi]``; its :meth:`RealRoot.sign_of` decides the sign of another polynomial at
the root exactly: zero is decided by an exact gcd with ``h``, any other sign by
interval evaluation (arb) refined until the enclosure excludes 0.

>>> from flint import fmpq_poly
>>> [round(r.approx(), 9) for r in real_roots(fmpq_poly([-2, 0, 1]))]   # x^2 - 2
[-1.414213562, 1.414213562]
>>> r = real_roots(fmpq_poly([-2, 0, 1]))[1]
>>> r.sign_of(fmpq_poly([-1, 1])), r.sign_of(fmpq_poly([-3, 0, 1])), r.sign_of(fmpq_poly([-2, 0, 1]))
(1, -1, 0)
"""

from __future__ import annotations

import cmath
import math

import numpy as np
from flint import arb, arb_poly, ctx, fmpq, fmpq_poly

__all__ = ["RealRoot", "real_roots", "real_root_count", "sturm_count", "sign"]

#: Starting precision (bits) of the interval evaluations that decide signs; it grows
#: with the number of bits of the isolating interval so narrow intervals still pay off.
_EVAL_PREC_BITS = 64


def sign(v: fmpq) -> int:
    """Sign of an exact rational: -1, 0 or 1."""
    return (v > 0) - (v < 0)


def _sturm_chain(h: fmpq_poly) -> list[fmpq_poly]:
    chain = [h, h.derivative()]
    while not chain[-1].is_zero() and chain[-1].degree() > 0:
        rem = -(chain[-2] % chain[-1])
        if rem.is_zero():
            break
        chain.append(rem)
    return chain


def _variations(signs: list[int]) -> int:
    nz = [s for s in signs if s != 0]
    return sum(1 for s, t in zip(nz, nz[1:]) if s != t)


def _variations_at(chain: list[fmpq_poly], t: fmpq) -> int:
    return _variations([sign(f(t)) for f in chain])


def sturm_count(h: fmpq_poly) -> int:
    """Number of distinct real roots of ``h`` (any non-zero polynomial over Q).

    >>> from flint import fmpq_poly
    >>> sturm_count(fmpq_poly([-1, 0, 0, 0, 1])), sturm_count(fmpq_poly([1, 0, 1]))
    (2, 0)
    """
    if h.is_zero():
        raise ValueError("the zero polynomial has infinitely many roots")
    if h.degree() == 0:
        return 0
    h = h / h.gcd(h.derivative())
    chain = _sturm_chain(h)
    at_plus = [sign(f.leading_coefficient()) for f in chain]
    at_minus = [s * (-1) ** f.degree() for s, f in zip(at_plus, chain)]
    return _variations(at_minus) - _variations(at_plus)


def _cauchy_bound(h: fmpq_poly) -> fmpq:
    cs = h.coeffs()
    lead = abs(cs[-1])
    return 1 + max(abs(c) for c in cs[:-1]) / lead


def _dyadic(x: float) -> fmpq:
    n, d = float(x).as_integer_ratio()
    return fmpq(n, d)


def _isolate_by_bisection(h: fmpq_poly) -> list[tuple[fmpq, fmpq]]:
    """Exact Sturm bisection: disjoint intervals, one root each (lo == hi for a rational root)."""
    chain = _sturm_chain(h)
    bound = _cauchy_bound(h)
    out: list[tuple[fmpq, fmpq]] = []
    stack = [(-bound, bound, _variations_at(chain, -bound), _variations_at(chain, bound))]
    while stack:
        lo, hi, vlo, vhi = stack.pop()
        n = vlo - vhi  # roots in (lo, hi]
        if n == 0:
            continue
        if n == 1 and h(hi) != 0:
            out.append((lo, hi))
            continue
        mid = (lo + hi) / 2
        if h(mid) == 0:
            out.append((mid, mid))
            eps = (hi - lo) / 2**20
            while _variations_at(chain, mid - eps) - _variations_at(chain, mid + eps) != 1 or h(mid - eps) == 0 or h(mid + eps) == 0:
                eps /= 2
            vm_lo, vm_hi = _variations_at(chain, mid - eps), _variations_at(chain, mid + eps)
            stack.append((lo, mid - eps, vlo, vm_lo))
            stack.append((mid + eps, hi, vm_hi, vhi))
            continue
        vmid = _variations_at(chain, mid)
        stack.append((lo, mid, vlo, vmid))
        stack.append((mid, hi, vmid, vhi))
    return sorted(out)


def _newton_polish(cs: list[float], z: complex, steps: int = 2) -> complex:
    for _ in range(steps):
        value, slope = 0j, 0j
        for c in cs:
            slope = slope * z + value
            value = value * z + c
        if slope == 0:
            break
        z -= value / slope
    return z


def _quadratic_roots(a: complex, b: complex, c: complex) -> list[complex]:
    s = cmath.sqrt(b * b - 4 * a * c)
    q = -(b + s) / 2 if (b.conjugate() * s).real >= 0 else -(b - s) / 2
    if q == 0:
        return [0j, 0j]
    return [q / a, c / q]


def _cubic_roots(cs: list[float]) -> list[complex]:
    a, b, c, d = cs
    b, c, d = b / a, c / a, d / a
    p = c - b * b / 3
    q = 2 * b**3 / 27 - b * c / 3 + d
    s = cmath.sqrt(q * q / 4 + p**3 / 27)
    w = -q / 2 + s if abs(-q / 2 + s) >= abs(-q / 2 - s) else -q / 2 - s
    if w == 0:
        return [complex(-b / 3)] * 3
    u = w ** (1 / 3)
    omega = complex(-0.5, 3**0.5 / 2)
    roots = []
    for k in range(3):
        uk = u * omega**k
        roots.append(uk - p / (3 * uk) - b / 3)
    return roots


def _quartic_roots(cs: list[float]) -> list[complex]:
    a0, b, c, d, e = cs
    b, c, d, e = b / a0, c / a0, d / a0, e / a0
    # Depressed quartic y^4 + P y^2 + Q y + R with x = y - b/4, written as
    # (y^2 + m)^2 = (2m - P) y^2 - Q y + (m^2 - R); m makes the right side a square.
    P = c - 3 * b * b / 8
    Q = d - b * c / 2 + b**3 / 8
    R = e - b * d / 4 + b * b * c / 16 - 3 * b**4 / 256
    ms = _cubic_roots([8.0, -4 * P, -8 * R, 4 * P * R - Q * Q])
    m = max(ms, key=lambda v: abs(2 * v - P))
    s = cmath.sqrt(2 * m - P)
    if s == 0:
        ys = [cmath.sqrt(z) for z in _quadratic_roots(1, P, R)]
        ys += [-y for y in ys]
    else:
        ys = _quadratic_roots(1, -s, m + Q / (2 * s)) + _quadratic_roots(1, s, m - Q / (2 * s))
    return [y - b / 4 for y in ys]


def _float_guesses(h: fmpq_poly) -> list[complex] | None:
    """Approximate complex roots of ``h`` (degree 2..4 in closed form, else an eigenproblem)."""
    cs = [float(c) for c in reversed(h.coeffs())]
    if not all(math.isfinite(c) for c in cs) or cs[0] == 0:
        return None
    try:
        if len(cs) == 3:
            roots = _quadratic_roots(*cs)
        elif len(cs) == 4:
            roots = _cubic_roots(cs)
        elif len(cs) == 5:
            roots = _quartic_roots(cs)
        else:
            n = len(cs) - 1
            companion = np.zeros((n, n))
            companion[0, :] = [-c / cs[0] for c in cs[1:]]
            companion[np.arange(1, n), np.arange(n - 1)] = 1.0
            roots = list(np.linalg.eigvals(companion))
    except (ZeroDivisionError, OverflowError, ValueError):
        return None
    return [_newton_polish(cs, complex(z)) for z in roots]


def real_root_count(h: fmpq_poly) -> int | None:
    """Distinct real roots of a squarefree ``h`` of degree <= 4 from its discriminant.

    Returns None where the discriminant alone cannot tell (degree 4, disc > 0: 0 or 4).
    """
    d = h.degree()
    if d <= 0:
        return 0
    if d == 1:
        return 1
    if d > 4:
        return None
    disc = sign(h.discriminant())
    if d == 2:
        return 2 if disc > 0 else 0
    if d == 3:
        return 3 if disc > 0 else 1
    return 2 if disc < 0 else None


def _isolate(h: fmpq_poly) -> list[tuple[fmpq, fmpq]]:
    """Isolating intervals of the real roots of a squarefree ``h``, sorted."""
    d = h.degree()
    if d <= 0:
        return []
    if d == 1:
        c0, c1 = h.coeffs()
        root = -c0 / c1
        return [(root, root)]
    guesses = _float_guesses(h)
    n_real = real_root_count(h)
    if n_real is None:
        # Degree 4 with positive discriminant (0 or 4 real roots) or degree > 4: if the
        # guesses certify all d roots real we are done, else an exact Sturm count decides.
        all_real = _certified(h, guesses, d) if guesses is not None else None
        if all_real is not None:
            return all_real
        n_real = sturm_count(h)
    if n_real == 0:
        return []
    if guesses is not None:
        intervals = _certified(h, guesses, n_real)
        if intervals is not None:
            return intervals
    return _isolate_by_bisection(h)


def _certified(h: fmpq_poly, guesses: list[complex], n_real: int) -> list[tuple[fmpq, fmpq]] | None:
    """``n_real`` disjoint intervals with exact sign changes of ``h`` around the guesses.

    When ``h`` is squarefree with exactly ``n_real`` real roots, such intervals hold one
    root each. None when the guesses are not good enough.
    """
    if not all(math.isfinite(z.real) and math.isfinite(z.imag) for z in guesses):
        return None
    reals = sorted(z.real for z in sorted(guesses, key=lambda z: abs(z.imag))[:n_real])
    intervals = []
    for g in reals:
        width = _dyadic(max(abs(g), 1.0) * 2.0**-36)
        centre = _dyadic(g)
        lo, hi = centre - width, centre + width
        if intervals and lo <= intervals[-1][1]:
            return None
        if sign(h(lo)) * sign(h(hi)) >= 0:
            return None
        intervals.append((lo, hi))
    return intervals


def _ball(lo: fmpq, hi: fmpq) -> arb:
    return arb((lo + hi) / 2, (hi - lo) / 2) if lo != hi else arb(lo)


class RealRoot:
    """The unique real root of the squarefree polynomial ``h`` in ``[lo, hi]``.

    ``lo == hi`` means the root is that rational. Otherwise ``h(lo)`` and ``h(hi)``
    are non-zero with opposite signs and no other root lies in the interval.
    """

    __slots__ = ("h", "lo", "hi", "_sign_lo")

    def __init__(self, h: fmpq_poly, lo: fmpq, hi: fmpq):
        self.h, self.lo, self.hi = h, lo, hi
        self._sign_lo = sign(h(lo)) if lo != hi else 0

    @property
    def is_rational(self) -> bool:
        return self.lo == self.hi

    def bisect(self) -> None:
        """Halve the isolating interval (exactly)."""
        if self.is_rational:
            return
        mid = (self.lo + self.hi) / 2
        s = sign(self.h(mid))
        if s == 0:  # only possible for a linear h, which is handled as rational
            self.lo = self.hi = mid
        elif s == self._sign_lo:
            self.lo = mid
        else:
            self.hi = mid

    def refine(self, width: fmpq) -> None:
        """Bisect until ``hi - lo <= width``."""
        while self.hi - self.lo > width:
            self.bisect()

    def precision(self) -> int:
        """Bits of working precision that match the current interval width."""
        if self.is_rational:
            return _EVAL_PREC_BITS
        width = self.hi - self.lo
        bits = width.q.bit_length() - width.p.bit_length()
        return _EVAL_PREC_BITS + max(bits, 0)

    def enclosure(self, poly: fmpq_poly) -> arb:
        """A rigorous ball containing ``poly`` evaluated at the root."""
        with ctx.workprec(self.precision()):
            if self.is_rational:
                return arb(poly(self.lo))
            return arb_poly(poly.coeffs())(_ball(self.lo, self.hi))

    def is_root_of(self, poly: fmpq_poly) -> bool:
        """Whether the root is a zero of ``poly`` (exact: via ``gcd(poly, h)``)."""
        if self.is_rational:
            return poly(self.lo) == 0
        g = (poly % self.h).gcd(self.h)
        if g.degree() <= 0:
            return False
        # g | h and h has only this root in [lo, hi] (h squarefree): the root is a zero of g
        # iff g changes sign on the interval.
        return sign(g(self.lo)) * sign(g(self.hi)) < 0

    def sign_of(self, poly: fmpq_poly) -> int:
        """Exact sign of ``poly`` at the root."""
        if self.is_rational:
            return sign(poly(self.lo))
        if self.is_root_of(poly):
            return 0
        reduced = poly % self.h
        while True:  # reduced is non-zero at the root, so the enclosure eventually excludes 0
            value = self.enclosure(reduced)
            if value > 0:
                return 1
            if value < 0:
                return -1
            self.bisect()

    def approx(self) -> float:
        """The midpoint of the isolating interval as a float (display only; decisions never use it)."""
        return float(arb.mid(self.enclosure(fmpq_poly([0, 1]))))

    def __repr__(self) -> str:
        return f"RealRoot({self.h}, ~{self.approx():.15g})"


def real_roots(h: fmpq_poly) -> list[RealRoot]:
    """The real roots of a squarefree ``h`` over Q, in increasing order."""
    return [RealRoot(h, lo, hi) for lo, hi in _isolate(h)]
