"""Exact intersection of two plane conics over Q, with multiplicities.

The method (our own; standard elimination theory):

1. Shear ``x = u - c*y`` for a rational ``c`` (tried in a fixed order starting at 0).
   A shear is invertible and linear, so it preserves intersection multiplicities.
2. Write both sheared conics as quadratics in ``y`` over ``Q[u]``:
   ``f = A1 y^2 + B1 y + C1``, ``g = A2 y^2 + B2 y + C2`` with ``A2`` a non-zero
   constant, so ``g`` has no point at infinity in the ``y`` direction.
3. The Sylvester resultant of two quadratics (formal degree 2 in y) is
   ``R = s10^2 - s11*(B1*C2 - B2*C1)`` with the first subresultant
   ``S1 = s11*y + s10``, ``s11 = A1*B2 - A2*B1``, ``s10 = A1*C2 - A2*C1``
   (``A2*f - A1*g = -S1``). Because ``A2`` is a non-zero constant, the order of ``R``
   at ``u0`` is the sum of the intersection multiplicities over the line
   ``u = u0`` (Fulton, *Algebraic Curves*, Sec. 3.3), and ``deg R`` is the number
   of affine intersections counted with multiplicity. ``R == 0`` iff f and g share
   a component.
4. Split ``R`` into squarefree parts ``h`` (exponent ``e``). Over a root of ``h``
   where ``s11 != 0`` the fibre holds exactly one point, ``y = -s10/s11``; where
   ``s11 = 0`` (then ``s10 = 0``) f and g are proportional on the fibre, which holds
   one point iff g's fibre quadratic has a double root (``y = -B2/(2*A2)``).
   Otherwise two intersections share the fibre and the next ``c`` is tried; only
   finitely many ``c`` fail (two points aligned with the fibre direction, a
   vanishing ``A2``, or a common tangent along it), so the loop ends.

Each squarefree part thus gives ``deg h`` points ``(x(u), y(u))``, rational
functions of the root ``u``, all of multiplicity ``e``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import count

from flint import arb, ctx, fmpq, fmpq_mpoly_ctx, fmpq_poly

from p3p.exact.algebraic import RealRoot, real_roots, sign

__all__ = ["Conic", "ConicIntersection", "AlgebraicPoints", "RealPoint", "intersect_conics", "line_meets_open_quadrant"]

_U = fmpq_poly([0, 1])
_MONOMIALS = ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2))
_MPOLY_CTX = fmpq_mpoly_ctx.get(("x", "y"), "lex")


@dataclass(frozen=True)
class Conic:
    """``c00 + c10 x + c01 y + c20 x^2 + c11 x y + c02 y^2`` over Q (degree <= 2)."""

    c00: fmpq
    c10: fmpq
    c01: fmpq
    c20: fmpq
    c11: fmpq
    c02: fmpq

    def __call__(self, x, y):
        return self.c00 + self.c10 * x + self.c01 * y + self.c20 * x * x + self.c11 * x * y + self.c02 * y * y

    def coefficients(self) -> tuple[fmpq, ...]:
        return (self.c00, self.c10, self.c01, self.c20, self.c11, self.c02)

    def sheared(self, c: fmpq) -> "Conic":
        """The same curve in coordinates ``(u, y)`` with ``x = u - c*y``."""
        return Conic(
            self.c00,
            self.c10,
            self.c01 - c * self.c10,
            self.c20,
            self.c11 - 2 * c * self.c20,
            self.c02 - c * self.c11 + c * c * self.c20,
        )

    def swapped(self) -> "Conic":
        """The same curve with the roles of x and y exchanged."""
        return Conic(self.c00, self.c01, self.c10, self.c02, self.c11, self.c20)

    def as_quadratic_in_y(self) -> tuple[fmpq_poly, fmpq_poly, fmpq_poly]:
        """``(A, B(x), C(x))`` with the conic equal to ``A y^2 + B y + C``."""
        return (
            fmpq_poly([self.c02]),
            fmpq_poly([self.c01, self.c11]),
            fmpq_poly([self.c00, self.c10, self.c20]),
        )

    def to_mpoly(self):
        return _MPOLY_CTX.from_dict({m: c for m, c in zip(_MONOMIALS, self.coefficients()) if c != 0})

    @classmethod
    def from_mpoly(cls, poly) -> "Conic":
        terms = dict(zip((tuple(m) for m in poly.monoms()), poly.coeffs()))
        if any(sum(m) > 2 for m in terms):
            raise ValueError(f"{poly} has degree > 2")
        return cls(*(fmpq(terms.get(m, 0)) for m in _MONOMIALS))


@dataclass
class RealPoint:
    """One real intersection point, given through a real root ``u`` of ``h``.

    ``x = x_num(u)/den(u)`` and ``y = y_num(u)/den(u)``, with ``den`` non-zero at the root.
    """

    root: RealRoot
    x_num: fmpq_poly
    y_num: fmpq_poly
    den: fmpq_poly
    multiplicity: int
    _den_separated: bool = field(default=False, repr=False)

    def _sign(self, num: fmpq_poly) -> int:
        return self.root.sign_of(num) * self.root.sign_of(self.den)

    def sign_x(self) -> int:
        return self._sign(self.x_num)

    def sign_y(self) -> int:
        return self._sign(self.y_num)

    def enclosure(self) -> tuple[arb, arb]:
        """Rigorous balls containing x and y."""
        if not self._den_separated:
            self.root.sign_of(self.den)  # refines until den's ball excludes 0 (den != 0 at the root)
            self._den_separated = True
        with ctx.workprec(self.root.precision()):
            den = self.root.enclosure(self.den)
            return self.root.enclosure(self.x_num) / den, self.root.enclosure(self.y_num) / den

    def refine(self, bits: int) -> tuple[arb, arb]:
        """Refine until both balls have radius below ``2**-bits``; return them."""
        limit = arb(fmpq(1, 2**bits))
        while True:
            bx, by = self.enclosure()
            if self.root.is_rational or (bx.rad() < limit and by.rad() < limit):
                return bx, by
            # Each bisection halves the radii (asymptotically): do as many as they need.
            excess = max(bx.rad() / limit, by.rad() / limit)
            for _ in range(max(1, int(float(excess.log().mid()) / 0.6931471805599453))):
                self.root.bisect()

    def approx(self) -> tuple[float, float]:
        bx, by = self.enclosure()
        return float(bx.mid()), float(by.mid())


@dataclass
class AlgebraicPoints:
    """The ``deg h`` conjugate intersection points ``(x_num/den, y_num/den)`` at ``h(u) = 0``.

    ``h`` is squarefree and ``den`` has no root in common with it.
    """

    h: fmpq_poly
    multiplicity: int
    x_num: fmpq_poly
    y_num: fmpq_poly
    den: fmpq_poly

    def real_points(self) -> list[RealPoint]:
        return [RealPoint(root, self.x_num, self.y_num, self.den, self.multiplicity) for root in real_roots(self.h)]


@dataclass
class ConicIntersection:
    """All common points of two conics.

    ``infinite`` is True when the conics share a line (``common_line``); then
    ``orbits`` holds the isolated points off that line and ``complex_count`` is None.
    Otherwise ``complex_count`` is the number of affine complex intersections
    counted with multiplicity.
    """

    complex_count: int | None
    orbits: list[AlgebraicPoints]
    infinite: bool = False
    common_line: Conic | None = None
    shear: fmpq = field(default_factory=lambda: fmpq(0))

    def real_points(self) -> list[RealPoint]:
        return [pt for orbit in self.orbits for pt in orbit.real_points()]

    def swapped(self) -> "ConicIntersection":
        """The same intersection with the coordinates x and y exchanged."""
        orbits = [AlgebraicPoints(o.h, o.multiplicity, o.y_num, o.x_num, o.den) for o in self.orbits]
        line = self.common_line.swapped() if self.common_line is not None else None
        return ConicIntersection(self.complex_count, orbits, self.infinite, line, self.shear)


def _shears():
    yield fmpq(0)
    for k in count(1):
        yield fmpq(k)
        yield fmpq(-k)
        yield fmpq(1, k + 1)
        yield fmpq(-1, k + 1)


def _fibre_points(f: Conic, g: Conic, c: fmpq):
    """Orbits in the shear ``c``, or None when ``c`` does not separate the fibres.

    Returns ``"common"`` when the conics share a component.
    """
    A1, B1, C1 = f.as_quadratic_in_y()
    A2, B2, C2 = g.as_quadratic_in_y()
    if A2.is_zero():
        if A1.is_zero():
            return None
        A1, B1, C1, A2, B2, C2 = A2, B2, C2, A1, B1, C1
    s11 = A1 * B2 - A2 * B1
    s10 = A1 * C2 - A2 * C1
    resultant = s10 * s10 - s11 * (B1 * C2 - B2 * C1)
    if resultant.is_zero():
        return "common"
    orbits = []
    _, factors = resultant.factor_squarefree()
    for h, e in factors:
        # Roots of h where s11 != 0: one point, y = -s10/s11.
        tangent_part = h.gcd(s11)
        if tangent_part.degree() < h.degree():
            part = h / tangent_part if tangent_part.degree() > 0 else h
            orbits.append(AlgebraicPoints(part, int(e), _U * s11 + c * s10, -s10, s11))
        if tangent_part.degree() > 0:
            # f and g are proportional on these fibres; one point iff g's fibre
            # quadratic has a double root there, at y = -B2/(2*A2).
            if not ((B2 * B2 - 4 * A2 * C2) % tangent_part).is_zero():
                return None  # two intersections in one fibre: try another shear
            den = 2 * A2
            orbits.append(AlgebraicPoints(tangent_part, int(e), _U * den + c * B2, -B2, den))
    return orbits


def _line_intersection(l1: Conic, l2: Conic) -> tuple[fmpq, fmpq] | None:
    """The common point of two lines ``c00 + c10 x + c01 y`` (None if parallel or degenerate)."""
    det = l1.c10 * l2.c01 - l1.c01 * l2.c10
    if det == 0:
        return None
    x = (-l1.c00 * l2.c01 + l1.c01 * l2.c00) / det
    y = (-l1.c10 * l2.c00 + l1.c00 * l2.c10) / det
    return x, y


def _common_component(f: Conic, g: Conic) -> ConicIntersection:
    F, G = f.to_mpoly(), g.to_mpoly()
    common = F.gcd(G)
    if common.total_degree() >= 2:
        raise ValueError("the two conics are proportional: their intersection is the whole curve")
    line = Conic.from_mpoly(common)
    point = _line_intersection(Conic.from_mpoly(F / common), Conic.from_mpoly(G / common))
    orbits = []
    if point is not None and line(*point) != 0:
        x0, y0 = point
        one = fmpq_poly([1])
        orbits.append(AlgebraicPoints(fmpq_poly([-x0, 1]), 1, fmpq_poly([x0]), fmpq_poly([y0]), one))
    return ConicIntersection(None, orbits, infinite=True, common_line=line)


def intersect_conics(f: Conic, g: Conic) -> ConicIntersection:
    """All common points of ``f = 0`` and ``g = 0`` (exact; see the module docstring)."""
    for c in _shears():
        orbits = _fibre_points(f.sheared(c), g.sheared(c), c)
        if orbits == "common":
            return _common_component(f, g)
        if orbits is not None:
            return ConicIntersection(sum(o.h.degree() * o.multiplicity for o in orbits), orbits, shear=c)
    raise AssertionError("unreachable: only finitely many shears fail")


def line_meets_open_quadrant(line: Conic) -> bool:
    """Whether ``c00 + c10 x + c01 y = 0`` has a point with ``x > 0`` and ``y > 0``."""
    alpha, beta, target = sign(line.c10), sign(line.c01), sign(-line.c00)
    reachable = {alpha, beta} - {0}
    if not reachable:
        return target == 0
    if len(reachable) == 2:
        return True
    return target in reachable
