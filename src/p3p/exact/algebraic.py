"""Real roots of univariate polynomials over Q: isolation, refinement, exact signs.

Everything here is exact. Isolation is python-flint's ``complex_roots()`` (FLINT's
``arb_fmpz_poly_complex_roots``): it returns certified, pairwise disjoint enclosures of
all roots, and real roots with an imaginary part that is exactly zero. Each real ball
becomes a rational interval; the interval is then checked exactly (opposite non-zero
signs of ``h`` at its ends, strictly separated from its neighbours), and isolation is
repeated at twice the precision if a check fails, so nothing rests on the balls'
rounding alone. Polynomials of huge height (STURM_HEIGHT_BITS), where FLINT's iteration
can take minutes on clustered roots, are isolated by an exact Sturm chain and bisection.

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
>>> real_root_count(fmpq_poly([-1, 0, 0, 0, 1])), real_root_count(fmpq_poly([1, 0, 1]))
(2, 0)
"""

from __future__ import annotations

from flint import arb, arb_poly, ctx, fmpq, fmpq_poly

__all__ = ["RealRoot", "real_roots", "real_root_count", "sign", "sign_changes"]

#: Starting precision (bits) of the interval evaluations that decide signs; it grows
#: with the number of bits of the isolating interval so narrow intervals still pay off.
EVAL_PREC_BITS = 64

#: Target precision (bits) of the first isolation; doubled while a check fails. 40 bits
#: measured fastest for the whole oracle (narrower balls save bisections in sign_of).
#: A hand-written route (float Cardano/Ferrari guesses certified by exact signs, Sturm
#: bisection, ~150 lines) measured 1.1-1.2x faster for the whole oracle, side by side on
#: one machine (bench/oracle_bench.py: 141 vs 156 us median; bench/cgs_bench.py's points:
#: 190 vs 233 us): short of a gain worth its lines, so the library decides (up to the
#: height where it is the slow one: STURM_HEIGHT_BITS).
ISOLATION_PREC_BITS = 40

#: Above this coefficient height (bits of the largest numerator of the primitive integer
#: polynomial) real roots are isolated by an exact Sturm chain and bisection instead.
#: FLINT's iteration converges only linearly on clustered roots and makes up for it with
#: precision: a quartic within 2^-1300 of a square (a = 10^400, b = p = q = r = 1) took
#: 44 s in ``complex_roots()`` (131,072 bits at a = 10^300, 3.2 s) and takes milliseconds
#: here. Below the threshold FLINT is the faster route: exact instances of double data
#: have heights of 530-580 bits at every scale, and on them this route takes 1.9x longer
#: (790 vs 420 us per random scene), while FLINT's worst case up to 1024 bits is ~50 ms.
STURM_HEIGHT_BITS = 1024


def sign(v: fmpq) -> int:
    """Sign of an exact rational: -1, 0 or 1."""
    return (v > 0) - (v < 0)


def _exact_rational(v: arb) -> fmpq:
    """The value of an exact ball (zero radius, e.g. a midpoint or a radius) as a rational."""
    man, exp = v.man_exp()
    return fmpq(man) * fmpq(2) ** int(exp)


def _real_balls(h: fmpq_poly, bits: int) -> list[arb]:
    with ctx.workprec(bits):
        return [z.real for z, _ in h.complex_roots() if z.imag == 0]


def height_bits(h: fmpq_poly) -> int:
    """Bits of the largest coefficient of h's primitive integer multiple."""
    return max(abs(c).bit_length() for c in h.numer().coeffs())


def _sturm_chain(h: fmpq_poly) -> list[fmpq_poly]:
    """The signed remainder sequence of (h, h′)."""
    chain = [h, h.derivative()]
    while True:
        r = -(chain[-2] % chain[-1])
        if r.is_zero():
            return chain
        chain.append(r)


def sign_changes(s: list[int]) -> int:
    """Sign variations of a sequence of signs, zeros skipped."""
    nz = [v for v in s if v != 0]
    return sum(1 for a, b in zip(nz, nz[1:]) if a != b)


def _variations_at(chain: list[fmpq_poly], x: fmpq) -> int:
    return sign_changes([sign(p(x)) for p in chain])


def variations_between_infinities(seq: list[fmpq_poly]) -> int:
    """Sign variations of a polynomial sequence at −∞ minus those at +∞ (from the leading
    coefficients): for a Sturm chain of h, its number of distinct real roots."""
    lead = [sign(fmpq(p.coeffs()[-1])) for p in seq]
    at_minus = [v if p.degree() % 2 == 0 else -v for v, p in zip(lead, seq)]
    return sign_changes(at_minus) - sign_changes(lead)


def _sturm_isolate(h: fmpq_poly) -> list[tuple[fmpq, fmpq]]:
    """Isolating intervals of the real roots of a squarefree ``h`` (degree >= 2), sorted
    and strictly disjoint, as _isolate returns them: exact, by bisection of (−B, B] with
    B a power of two above Cauchy's bound, counting roots in (lo, hi] as V(lo) − V(hi)."""
    chain = _sturm_chain(h)
    if variations_between_infinities(chain) == 0:
        return []
    c = h.coeffs()
    bound = 1 + max(abs(fmpq(v) / fmpq(c[-1])) for v in c[:-1])
    B = fmpq(2) ** max(1, int(bound.p.bit_length() - bound.q.bit_length() + 1))
    found: list[tuple[fmpq, fmpq]] = []
    todo = [(-B, B, _variations_at(chain, -B), _variations_at(chain, B))]
    while todo:  # depth first, right half pushed first: intervals come out in order
        lo, hi, v_lo, v_hi = todo.pop()
        n = v_lo - v_hi
        if n == 0:
            continue
        if n == 1:
            if h(hi) == 0:
                found.append((hi, hi))
                continue
            if h(lo) != 0:
                found.append((lo, hi))
                continue
        mid = (lo + hi) / 2
        v_mid = _variations_at(chain, mid)
        todo.append((mid, hi, v_mid, v_hi))
        todo.append((lo, mid, v_lo, v_mid))
    # Neighbours (lo, m], (m, hi] share m (not a root): shrink the left one below m.
    for k in range(len(found) - 1):
        lo, hi = found[k]
        while hi >= found[k + 1][0]:
            mid = (lo + hi) / 2
            s_mid = sign(h(mid))
            if s_mid == 0:
                lo = hi = mid
            elif s_mid == sign(h(lo)):
                lo = mid
            else:
                hi = mid
        found[k] = (lo, hi)
    return found


def real_root_count(h: fmpq_poly) -> int:
    """Number of distinct real roots of a non-zero ``h`` over Q."""
    if h.is_zero():
        raise ValueError("the zero polynomial has infinitely many roots")
    if h.degree() <= 0:
        return 0
    if height_bits(h) > STURM_HEIGHT_BITS:
        return variations_between_infinities(_sturm_chain(h / h.gcd(h.derivative())))
    return len(_real_balls(h, ISOLATION_PREC_BITS))


def _checked_intervals(h: fmpq_poly, balls: list[arb]) -> list[tuple[fmpq, fmpq]] | None:
    """Rational intervals of the balls, or None unless each provably isolates one root of h."""
    out: list[tuple[fmpq, fmpq]] = []
    for ball in balls:
        mid, rad = _exact_rational(ball.mid()), _exact_rational(ball.rad())
        lo, hi = mid - rad, mid + rad
        if lo != hi:
            s_lo, s_hi = sign(h(lo)), sign(h(hi))
            if s_lo == 0 or s_hi == 0 or s_lo == s_hi:
                return None
        elif h(lo) != 0:
            return None
        if out and not out[-1][1] < lo:
            return None
        out.append((lo, hi))
    return out


def _isolate(h: fmpq_poly) -> list[tuple[fmpq, fmpq]]:
    """Isolating intervals of the real roots of a squarefree ``h``, sorted and disjoint."""
    d = h.degree()
    if d <= 0:
        return []
    if d == 1:
        c0, c1 = h.coeffs()
        root = -c0 / c1
        return [(root, root)]
    if height_bits(h) > STURM_HEIGHT_BITS:
        return _sturm_isolate(h)
    bits = ISOLATION_PREC_BITS
    while True:
        balls = sorted(_real_balls(h, bits), key=lambda b: b.mid())
        intervals = _checked_intervals(h, balls)
        if intervals is not None:
            return intervals
        bits *= 2


def _ball(lo: fmpq, hi: fmpq) -> arb:
    return arb((lo + hi) / 2, (hi - lo) / 2) if lo != hi else arb(lo)


def ball_of(root: "RealRoot") -> arb:
    """A ball (at the working precision, rounded outward) holding the root."""
    return _ball(root.lo, root.hi)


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
            return EVAL_PREC_BITS
        width = self.hi - self.lo
        bits = width.q.bit_length() - width.p.bit_length()
        return EVAL_PREC_BITS + max(bits, 0)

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
