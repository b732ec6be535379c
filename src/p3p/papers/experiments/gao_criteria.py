"""Gao et al. 2003, Theorems 3–6 and condition (13): every printed statement against the oracle.

``python -m p3p.papers gao-criteria [--n N] [--json]``. For each theorem, N exact
rational points where its hypothesis holds (p3p.papers.gao_printed_criteria.HYPOTHESES), drawn at
random and on the equality strata its statements name:

* Theorem 3 (p = r = 0): random a, b, q; and a = 1, a − b + 1 = 0, a − b − 1 = 0, q = 0,
  D₁₃ = 0 (b = |a − 1|·√(4 − q²)/2 with a rational square root), Δ₂ = 0 (a = s²,
  q = (s² − b + 1)/s);
* Theorem 4 (C₂, a₀ = 0): points of the component, and D₈ = 0 (a double solution);
* Theorem 5 (C₁, D₄ ≠ 0, no root shared with x or b₁: Section 3.3's standing assumption):
  random points; (13) (real roots of f₁): random points and points with a solution on an
  axis;
* Theorem 6 (C₁, D₄ = 0): a double solution (tangency; two solutions sharing x never lie
  on C₁, where y is a function of x).

Every statement gets: how often it holds, the exact counts seen where it holds, and a
verdict (p3p.papers.claims.verdict) with a rational counterexample. The count is the
oracle's number of physical solutions (for (13): the number of distinct real roots of f₁).
"""

from __future__ import annotations

import math
import random
from collections import Counter

from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly, nmod_poly

from p3p.exact import cgs, count_physical_solutions
from p3p.papers.gao_printed_criteria import HYPOTHESES, in_hypothesis, printed_criteria, quantities, thm3_1_2_identities
from p3p.exact.system import Params
from p3p.papers.claims import Claim

SOURCE = "Gao et al. 2003, Section 3"


def _rat(rng: random.Random, lo: int, hi: int, den: int = 24) -> fmpq:
    return fmpq(rng.randint(lo * den, hi * den), den)


def _valid(pt) -> tuple | None:
    try:
        prm = Params.of(pt)
    except ValueError:
        return None
    if cgs.locate(prm) == cgs.OUTSIDE_S:
        return None
    return prm.as_tuple()


def _thm3_point(rng: random.Random, kind: int):
    a, b, q = _rat(rng, 0, 3), _rat(rng, 0, 3), _rat(rng, -2, 2)
    if kind == 1:
        a = fmpq(1)
    elif kind == 2:
        b = a + 1
    elif kind == 3:
        a = b + 1
    elif kind == 4:
        q = fmpq(0)
    elif kind == 5:  # D13 = q²(a−1)² − 4((a−1)² − b²) = 0 with 4 − q² a square
        t = _rat(rng, -3, 3, 7)
        q = 2 * (1 - t * t) / (1 + t * t)
        b = abs(a - 1) * (4 * abs(t) / (1 + t * t)) / 2
    elif kind == 6:  # Δ2 = q²a − (a − b + 1)² = 0
        s = _rat(rng, 0, 2, 12)
        if s == 0:
            return None
        a = s * s
        q = (a - b + 1) / s
    elif kind == 7:  # a sign cell of (D13, Δ1, Δ2, Δ3) in q², drawn by construction
        a, b = _rat(rng, 0, 4), _rat(rng, 0, 3)
        q = _q_in_a_cell(rng, a, b)
        if q is None:
            return None
    return _valid((a, b, 0, q, 0))


def _q_in_a_cell(rng: random.Random, a: fmpq, b: fmpq) -> fmpq | None:
    """At fixed (a, b), D13, Δ1, Δ2, Δ3 are linear in u = q²: their roots cut (0, 4) into
    cells of constant signs; a rational q > 0 (or < 0) with q² inside a cell chosen at
    random (every cell alike, however thin), or None where the cell holds no such q."""
    q0, q1 = quantities("thm3", (a, b, 0, fmpq(0), 0)), quantities("thm3", (a, b, 0, fmpq(1), 0))
    cuts = {fmpq(0), fmpq(4)}
    for name in ("D13", "d1", "d2", "d3"):
        slope = q1[name] - q0[name]
        if slope != 0 and 0 < -q0[name] / slope < 4:
            cuts.add(-q0[name] / slope)
    cuts = sorted(cuts)
    k = rng.randrange(len(cuts) - 1)
    lo, hi = cuts[k], cuts[k + 1]
    for den in (24, 240, 2400, 24000):  # the first rational of denominator den with q² in (lo, hi)
        q = fmpq(math.isqrt(int(lo * den * den)) + 1, den)
        if lo < q * q < hi:
            return q * rng.choice((1, -1))
    return None


def tangent_point(rng: random.Random):
    """A double solution at (x₀, y₀): p1 = p2 = det J = 0 there (p, then b and q, solved)."""
    x0, y0, r, a = _rat(rng, -3, 3), _rat(rng, -3, 3), _rat(rng, -2, 2), _rat(rng, 0, 3)
    pt = tangent_parameters(x0, y0, r, a)
    return None if pt is None else _valid(pt)


def tangent_parameters(x0: fmpq, y0: fmpq, r: fmpq, a: fmpq) -> tuple | None:
    """(a, b, p, q, r) with a double solution of p1 = p2 = 0 at (x₀, y₀), given r and a: p
    from p1 = 0, then b and q from p2 = 0 and det J = 0 (linear in them); None where that
    system is singular or x₀ y₀ = 0. Not checked against the parameters' range."""
    if x0 == 0 or y0 == 0:
        return None
    k = r * x0 * y0 - x0 * x0 - y0 * y0
    p = (y0 * y0 + 1 + a * k) / y0
    p1x, p1y = -2 * a * x0 + a * r * y0, 2 * (1 - a) * y0 - p + a * r * x0
    # p2: k b − x₀ q = −(x₀² + 1);  det J = p1x·b(r x₀ − 2y₀) − p1y·(2x₀ − q + b(r y₀ − 2x₀)) = 0
    m11, m12, c1 = k, -x0, -(x0 * x0 + 1)
    m21, m22, c2 = p1x * (r * x0 - 2 * y0) - p1y * (r * y0 - 2 * x0), p1y, p1y * 2 * x0
    det = m11 * m22 - m12 * m21
    if det == 0:
        return None
    return a, (c1 * m22 - m12 * c2) / det, p, (m11 * c2 - c1 * m21) / det, r


def tangent_on_a0_point(rng: random.Random):
    """A double solution on a₀ = (a + b − 1)² − a b r² = 0 (a double root of TS₂'s cubic).

    As :func:`tangent_point` with r left free: p, b and q are rational functions of r, and
    a₀ = 0 becomes a polynomial in r, of which a rational root is taken (when it has one).
    """
    x0, y0, a = _rat(rng, -3, 3, 12), _rat(rng, -3, 3, 12), _rat(rng, 0, 3, 12)
    if x0 == 0 or y0 == 0 or a == 0:
        return None
    R = fmpq_poly([0, 1])
    k = R * (x0 * y0) - (x0 * x0 + y0 * y0)
    p = (k * a + (y0 * y0 + 1)) * (1 / y0)
    p1x, p1y = fmpq_poly([-2 * a * x0, a * y0]), fmpq_poly([2 * (1 - a) * y0]) - p + R * (a * x0)
    m11, m12, c1 = k, -x0, -(x0 * x0 + 1)
    m21, m22, c2 = p1x * (R * x0 - 2 * y0) - p1y * (R * y0 - 2 * x0), p1y, p1y * (2 * x0)
    det = m11 * m22 - m21 * m12
    bn = m22 * c1 - c2 * m12
    a0 = (det * a + bn - det) ** 2 - bn * det * R * R * a  # det² · a₀(r)
    if a0.is_zero() or not _may_have_a_rational_root(a0):
        return None
    roots = [-fmpq(f.coeffs()[0]) / fmpq(f.coeffs()[1]) for f, _ in a0.factor()[1] if f.degree() == 1]
    rng.shuffle(roots)
    for r in roots:
        d = det(r)
        if d != 0:
            pt = _valid((a, bn(r) / d, p(r), (m11(r) * c2(r) - c1 * m21(r)) / d, r))
            if pt is not None:
                return pt
    return None


# Primes for the root test below: a rational root of f is a root of f mod p for every p that
# does not divide f's leading coefficient; most of the drawn a₀(r) have none mod one of these.
_ROOT_TEST_PRIMES = (10007, 10009, 10037)


def _may_have_a_rational_root(f: fmpq_poly) -> bool:
    """False only if ``f`` has no rational root: one of the primes sees no root of f mod p
    (gcd(f, x^p − x) = 1 over F_p). A cheap test before factoring over Q, which most of the
    drawn polynomials fail."""
    num = f.numer()
    lead = int(num.coeffs()[-1])
    for prime in _ROOT_TEST_PRIMES:
        if lead % prime == 0:
            continue
        g = nmod_poly(num, prime)
        x = nmod_poly([0, 1], prime)
        if g.gcd(x.pow_mod(prime, g) - x).degree() < 1:
            return False
    return True


def axis_point(rng: random.Random):
    s = fmpq(rng.randint(1, 40), rng.randint(1, 20))
    o = [_rat(rng, 0, 3), _rat(rng, -2, 2), _rat(rng, -2, 2)]
    if rng.random() < 0.5:  # y = 0 solution at x = 1/s
        return _valid((s * s, o[0], o[1], (1 - o[0]) / s + s, o[2]))
    return _valid((o[0], s * s, (1 - o[0]) / s + s, o[1], o[2]))  # x = 0 at y = 1/s


def _random_point(rng: random.Random):
    return _valid((_rat(rng, 0, 3), _rat(rng, 0, 3), _rat(rng, -2, 2), _rat(rng, -2, 2), _rat(rng, -2, 2)))


def _in_box(rng: random.Random, name: str) -> fmpq:
    """A free parameter of a branch sampler, inside the reality box."""
    return _rat(rng, 0, 3) if name in "ab" else _rat(rng, -2, 2)


def _branch_7_point(rng: random.Random):
    pt = cgs.sample_branch(cgs.branches()[6], rng, draw=_in_box)  # Zhou–Wang 7: a₀ = 0
    return None if pt is None else _valid(pt)


def _a0_quadrant_point(rng: random.Random):
    """A point of a₀ = (a + b − 1)² − a b r² = 0 (b = a t², r = ±(a + b − 1)/(a t)) with a
    solution placed in a quadrant chosen at random (p1, p2 are linear in p, q)."""
    a, t = _rat(rng, 0, 3), _rat(rng, 0, 2, 6)
    if a == 0 or t == 0:
        return None
    b = a * t * t
    r = rng.choice((1, -1)) * (a + b - 1) / (a * t)
    x1, y1 = (rng.choice((1, -1)) * fmpq(rng.randint(1, 24), 8) for _ in range(2))
    p = ((1 - a) * y1 * y1 - a * x1 * x1 + a * r * x1 * y1 + 1) / y1
    q = ((1 - b) * x1 * x1 - b * y1 * y1 + b * r * x1 * y1 + 1) / x1
    return _valid((a, b, p, q, r))


def prescribed(r, s1, s2):
    """The parameters with solutions s1 = (x1, y1), s2 = (x2, y2) at this r: p1 is linear in
    (a, p) and p2 in (b, q): a(rxy − x² − y²) − p y = −(y² + 1), b(rxy − x² − y²) − q x = −(x² + 1)."""
    (x1, y1), (x2, y2) = s1, s2
    k1, k2 = r * x1 * y1 - x1 * x1 - y1 * y1, r * x2 * y2 - x2 * x2 - y2 * y2
    d_ap = -k1 * y2 + k2 * y1  # det [[k1, −y1], [k2, −y2]]
    d_bq = -k1 * x2 + k2 * x1
    if d_ap == 0 or d_bq == 0:
        return None
    c1, c2 = -(y1 * y1 + 1), -(y2 * y2 + 1)
    a, p = (c1 * -y2 + y1 * c2) / d_ap, (k1 * c2 - k2 * c1) / d_ap
    e1, e2 = -(x1 * x1 + 1), -(x2 * x2 + 1)
    b, q = (e1 * -x2 + x1 * e2) / d_bq, (k1 * e2 - k2 * e1) / d_bq
    return a, b, p, q, r


def two_solutions_point(rng: random.Random):
    """Solutions placed at two points in quadrants chosen at random (at a random r, p1 is
    linear in (a, p) and p2 in (b, q): :func:`prescribed`); the
    other two solutions fall where they fall, so every sign pattern of Theorem 5 is met."""
    s = [(rng.choice((1, -1)) * fmpq(rng.randint(1, 24), 8), rng.choice((1, -1)) * fmpq(rng.randint(1, 24), 8))
         for _ in range(2)]
    pt = prescribed(_rat(rng, -2, 2), *s)
    return None if pt is None else _valid(pt)


_AR = fmpq_mpoly_ctx.get(("y", "e", "a", "r"), "lex")


def _tangent_family(x0: fmpq, y0: fmpq) -> list:
    """On the double-solution family of :func:`tangent_parameters` at (x₀, y₀), with a and r
    free: f₁(x₀ + e) = e²·(T₂ + T₃e + T₄e²) up to a factor; [T₂, T₃, T₄] as polynomials in (a, r)."""
    y, e, a, r = _AR.gens()
    k = r * x0 * y0 - x0 * x0 - y0 * y0
    p = (y0 * y0 + 1 + a * k) / y0
    p1x, p1y = -2 * a * x0 + a * r * y0, 2 * (1 - a) * y0 - p + a * r * x0
    m21 = p1x * (r * x0 - 2 * y0) - p1y * (r * y0 - 2 * x0)
    det = k * p1y + x0 * m21
    bn, qn = -(x0 * x0 + 1) * p1y + x0 * 2 * x0 * p1y, k * 2 * x0 * p1y + (x0 * x0 + 1) * m21  # b·det, q·det
    x = e + x0
    p1 = (1 - a) * y * y - a * x * x - p * y + a * r * x * y + 1
    p2 = (det - bn) * x * x - bn * y * y - qn * x + bn * r * x * y + det  # det·p2
    res = p1.resultant(p2, "y").to_dict()
    return [_AR.from_dict({(0, 0, m[2], m[3]): c for m, c in res.items() if m[1] == j} or {(0, 0, 0, 0): 0})
            for j in (2, 3, 4)]


def _in_r(poly) -> dict[int, fmpq_poly]:
    """A polynomial in (a, r) as {degree in a: its coefficient, a polynomial in r}."""
    out: dict[int, fmpq_poly] = {}
    for m, c in poly.to_dict().items():
        out[m[2]] = out.get(m[2], fmpq_poly([0])) + fmpq_poly([0] * m[3] + [c])
    return out


def triple_point(rng: random.Random):
    """A triple solution at (x₀, y₀): a factor of T₂ (:func:`_tangent_family`) linear in a,
    α(r)·a + β(r), gives a = −β(r)/α(r) at a random r."""
    x0, y0 = _rat(rng, -3, 3, 6), _rat(rng, -3, 3, 6)
    if x0 == 0 or y0 == 0:
        return None
    t2 = _tangent_family(x0, y0)[0]
    linear = [] if t2.is_zero() else [f for f, _ in t2.factor()[1] if f.degrees()[2] == 1]
    if not linear:
        return None
    c = _in_r(rng.choice(linear))
    rv = _rat(rng, -2, 2)
    if c[1](rv) == 0:
        return None
    pt = tangent_parameters(x0, y0, rv, -c.get(0, fmpq_poly([0]))(rv) / c[1](rv))
    return None if pt is None else _valid(pt)


def quadruple_point(rng: random.Random):
    """A quadruple solution at (x₀, y₀): on a triple family a = −β(r)/α(r) (:func:`triple_point`),
    T₃ becomes a polynomial in r, and its rational roots in (−2, 2) (its linear factors) give
    f₁ = c(x − x₀)⁴."""
    x0, y0 = _rat(rng, -3, 3, 6), _rat(rng, -3, 3, 6)
    if x0 == 0 or y0 == 0:
        return None
    t2, t3, _ = _tangent_family(x0, y0)
    linear = [] if t2.is_zero() else [f for f, _ in t2.factor()[1] if f.degrees()[2] == 1]
    rng.shuffle(linear)
    for factor in linear:
        c = _in_r(factor)
        alpha, beta = c[1], c.get(0, fmpq_poly([0]))
        by_a = _in_r(t3)
        top = max(by_a)
        t3_on_family = sum((v * (-beta) ** k * alpha ** (top - k) for k, v in by_a.items()), fmpq_poly([0]))
        if t3_on_family.is_zero():
            continue
        for g, _ in t3_on_family.factor()[1]:
            if g.degree() != 1:
                continue
            rv = -fmpq(g.coeffs()[0]) / fmpq(g.coeffs()[1])
            if -2 < rv < 2 and alpha(rv) != 0:
                pt = tangent_parameters(x0, y0, rv, -beta(rv) / alpha(rv))
                if pt is not None and _valid(pt) is not None:
                    return _valid(pt)
    return None


def _rational_sqrt(v: fmpq) -> fmpq | None:
    if v < 0:
        return None
    n, d = int(v.p), int(v.q)
    sn, sd = math.isqrt(n), math.isqrt(d)
    return fmpq(sn, sd) if sn * sn == n and sd * sd == d else None


def bitangent_point(rng: random.Random):
    """Two double solutions, one at (x₀, y₀): the second double root of f₁ is a root of
    T₃² − 4T₂T₄ (:func:`_tangent_family`), whose factors quadratic in a have a discriminant
    (in a) of the form c·s(r)²·w(r), w of degree ≤ 2; a rational point of the conic
    z² = c·w(r) (one found among small r, the others by the lines through it) gives r, and a
    is then rational."""
    x0, y0 = _rat(rng, -3, 3, 6), _rat(rng, -3, 3, 6)
    if x0 == 0 or y0 == 0:
        return None
    t2, t3, t4 = _tangent_family(x0, y0)
    d = t3 * t3 - 4 * t2 * t4
    if d.is_zero():
        return None
    for factor, _ in d.factor()[1]:
        if factor.degrees()[2] != 2 or factor.degrees()[3] == 0:
            continue
        c = _in_r(factor)
        a2, a1, a0 = c[2], c.get(1, fmpq_poly([0])), c.get(0, fmpq_poly([0]))
        disc = a1 * a1 - 4 * a2 * a0
        content, parts = disc.factor()
        w = fmpq_poly([content])
        for g, m in parts:
            w = w * g if m % 2 else w
        if w.degree() > 2:
            continue
        start = next(((fmpq(k, den), z) for den in (1, 2, 3, 4, 6, 8, 12) for k in range(-2 * den, 2 * den + 1)
                      for z in [_rational_sqrt(w(fmpq(k, den)))] if z), None)
        if start is None:
            continue
        r0, z0 = start
        w2 = fmpq(w.coeffs()[2]) if w.degree() == 2 else fmpq(0)
        slope = _rat(rng, -6, 6, 6)
        if slope * slope == w2:
            continue
        rv = r0 + (w.derivative()(r0) - 2 * z0 * slope) / (slope * slope - w2)  # the line z = z₀ + slope·(r − r₀)
        root = _rational_sqrt(disc(rv))
        if root is None or a2(rv) == 0:
            continue
        pt = tangent_parameters(x0, y0, rv, (-a1(rv) + rng.choice((1, -1)) * root) / (2 * a2(rv)))
        if pt is not None:
            return _valid(pt)
    return None


# Per theorem: (share of the sample, how a point is drawn).
STRATA = {
    "thm3": [(1 / 8, lambda rng, k=k: _thm3_point(rng, k)) for k in range(8)],  # kind 7: every sign cell
    "thm4": [(0.15, tangent_on_a0_point), (0.45, _branch_7_point), (0.4, _a0_quadrant_point)],
    "thm5": [(0.5, _random_point), (0.5, two_solutions_point)],
    "eq13": [(0.2, axis_point), (0.8, _random_point)],
    "thm6": [(0.7, tangent_point), (0.1, triple_point), (0.15, bitangent_point), (0.05, quadruple_point)],
}


def sample(theorem: str, n: int, seed: int) -> list[tuple]:
    """n exact points where ``theorem``'s hypothesis holds, each stratum its share (at least 3).

    Each stratum draws from its own random stream (seeded by the theorem, the stratum and
    ``seed``), so the points of a smaller n are among those of a larger one: a statement
    found wrong at one size stays wrong at every larger size."""
    out: list[tuple] = []
    for i, (share, draw) in enumerate(STRATA[theorem]):
        rng = random.Random(f"{theorem}:{i}:{seed}")
        want, got = max(3, round(share * n)), 0
        for _ in range(2000 * want):
            if got >= want:
                break
            pt = draw(rng)
            if pt is not None and in_hypothesis(theorem, pt):
                out.append(pt)
                got += 1
    return out


def _truth(theorem: str, pt, Q) -> int:
    if theorem == "eq13":
        return Q["V"]
    return count_physical_solutions(Params.unchecked(*pt)).count


def part_members(part: str) -> list:
    """The alternatives of a part's list (``gao2003.thm3.part2``; ``….corrected``: with our
    corrections in place of the statements they replace)."""
    corrected = part.endswith(".corrected")
    head = part[: -len(".corrected")] if corrected else part
    group = head[: -len(".complete")] if head.endswith(".complete") else head.replace(".part", ".")
    statements = [s for s in printed_criteria() if s.holds is not None and s.group == group]
    fixes = {s.replaces: s for s in statements if s.replaces} if corrected else {}
    members = [fixes.get(s.id, s) for s in statements if not s.replaces]
    if not members:
        raise ValueError(f"no part {part!r}")
    return members


def judge_point(claim_id: str, pt) -> dict:
    """At one point: the hypothesis, the exact count, whether the statement holds (a part:
    whether one of its alternatives does) and the count it states."""
    theorem = claim_id.split(".")[1]
    Q = quantities(theorem, pt)
    if ".part" in claim_id or ".complete" in claim_id:
        members = part_members(claim_id)
        holds, stated = any(m.holds(Q) for m in members), members[0].count
    else:
        me = next(s for s in printed_criteria() if s.id == claim_id)
        holds, stated = bool(me.holds(Q)), me.count
    return {"hypothesis": in_hypothesis(theorem, pt), "holds": holds, "count": _truth(theorem, pt, Q), "stated": stated}


def _fmt(pt) -> dict:
    return dict(zip("abpqr", (str(v) for v in pt)))


def _judge_alone(s, holds: list[bool], counts: list) -> dict:
    """An alternative by itself: ``wrong`` (it holds where the count differs: the smallest such
    point), ``empty`` (its conditions exclude each other: the proof, and no point meets it) or
    ``sound`` (the count is the stated one wherever it holds; exercised at least once)."""
    where = [c for h, c in zip(holds, counts) if h]
    bad = sorted((c for c in where if c[1] != s.count), key=lambda c: sum(len(str(v)) for v in c[0]))
    out = {"points": len(counts), "points_where_it_holds": len(where),
           "counts_seen": {str(k): m for k, m in sorted(Counter(c for _, c in where).items())}}
    if bad:
        out.update(verdict="wrong", counterexample={**_fmt(bad[0][0]), "count": bad[0][1]}, _ce=bad[0])
    elif s.empty:
        if where:
            raise AssertionError(f"{s.id}: empty by proof, yet it holds at {where[0][0]}")
        if s.id == "gao2003.thm3.1.2" and not thm3_1_2_identities():
            raise AssertionError("the identities of Theorem 3's item 1.2 fail")
        out.update(verdict="empty", proof=s.empty)
    elif where:
        out["verdict"] = "sound"
    elif s.id in NOT_REACHED:
        out.update(verdict="sound", proof=NOT_REACHED[s.id],
                   note="its region is not reached by the samplers: sound by the proof alone")
    else:  # not a verdict: the samplers must be widened until it is exercised
        out.update(verdict="unexercised", note="its region was not reached at 32 times the sample size")
    return out


def _judge_part(members: list, holds: dict, counts: list) -> dict:
    """A part's list: ``complete`` (every point with the part's count meets an alternative) or
    ``incomplete`` (the smallest point with that count that none covers)."""
    stated = members[0].count
    having = [i for i, c in enumerate(counts) if c[1] == stated]
    gaps = sorted((counts[i] for i in having if not any(holds[m.id][i] for m in members)),
                  key=lambda c: sum(len(str(v)) for v in c[0]))
    out = {"points": len(counts), "points_where_it_holds": len(having), "members": [m.id for m in members]}
    if gaps:
        out.update(verdict="incomplete", counterexample={**_fmt(gaps[0][0]), "count": gaps[0][1]}, _ce=gaps[0],
                   uncovered=len(gaps))
    else:
        out["verdict"] = "complete"
    return out


# The statements no sampler reaches, and why each is sound all the same: on the component
# (a root of f₁ or f₂ gives one solution, y from b₁ or g) a real root is physical iff x > 0 and
# b₁ > 0 (g > 0) there, and formula (7) counts those roots from the printed (j_x, j_b, j_xb).
NOT_REACHED = {
    "gao2003.thm4.3.3": "a triple root α of f₂ is one solution, physical iff α > 0 and g(α) > 0: the count is 1",
}


def _exercised(theorem: str, group: list, n: int, seed: int):
    """The points of ``theorem`` (with their quantities, counts and where each statement
    holds): n of them, and more, doubling up to 32n, until every statement that is not empty
    by proof (or listed in NOT_REACHED) holds somewhere. The strata's streams make each
    sample contain the smaller ones, so the verdicts do not depend on n once each region is met."""
    known: dict = {}
    size = n
    while True:
        pts = sample(theorem, size, seed)
        for pt in pts:
            if pt not in known:
                Q = quantities(theorem, pt)
                known[pt] = (Q, _truth(theorem, pt, Q))
        Qs = [known[pt][0] for pt in pts]
        holds = {s.id: [bool(s.holds(Q)) for Q in Qs] for s in group}
        idle = [s.id for s in group if not s.empty and s.id not in NOT_REACHED and not any(holds[s.id])]
        if not idle or size >= 32 * n:
            return pts, Qs, [(pt, known[pt][1]) for pt in pts], holds
        size *= 2


def part_id(group: str) -> str:
    """The claim id of a part's completeness: gao2003.thm3.2 → gao2003.thm3.part2 (eq13: gao2003.eq13.complete)."""
    head, _, part = group.rpartition(".")
    return group + ".complete" if not part.isdigit() or head == "gao2003" else f"{head}.part{part}"


def run(n: int = 2000, seed: int = 2003, theorems: tuple[str, ...] | None = None) -> tuple[list[Claim], dict]:
    """Every printed statement of the theorems (all, or ``theorems``: e.g. ``("thm4",)``),
    judged by itself on n points of each theorem's hypothesis (``sound``, ``wrong`` or
    ``empty``), and each part's list judged for completeness (``gao2003.thm3.part2``:
    ``complete`` or ``incomplete``), printed and corrected (``….part2.corrected``). A
    theorem's points depend on ``seed`` and its place among all theorems only, so a run of
    some gives their claims as a run of all."""
    statements = [s for s in printed_criteria() if s.holds is not None]
    by_theorem: dict[str, list] = {}
    for s in statements:
        by_theorem.setdefault(s.id.split(".")[1], []).append(s)
    claims, detail = [], {}

    def add(cid, statement, paper, ours, default_command):
        ce = ours.pop("_ce", None)
        command = f"p3p classify {' '.join(str(v) for v in ce[0])}" if ce is not None else default_command
        agrees = ours["verdict"] in ("sound", "empty", "complete")
        claims.append(Claim(cid, SOURCE, statement, paper, ours, agrees, command))
        detail[cid] = ours

    for k, (theorem, group) in enumerate(by_theorem.items()):
        if theorems is not None and theorem not in theorems:
            continue
        pts, Qs, counts, holds = _exercised(theorem, group, n, seed + k)
        noun = "real roots" if theorem == "eq13" else "physical solutions"
        for s in group:
            ours = dict(_judge_alone(s, holds[s.id], counts), hypothesis=HYPOTHESES[theorem][0])
            add(s.id, f"{s.count} {noun} wherever {s.printed} holds" + (f" (read: {s.reading})" if s.reading else ""),
                s.count, ours, f"python -m p3p.papers gao-criteria --only {s.id}")
        parts = {}
        for s in group:
            parts.setdefault(s.group, None)
        for g in parts:
            lists = [part_id(g)] + ([part_id(g) + ".corrected"] if any(s.group == g and s.replaces for s in group) else [])
            for cid in lists:
                members = part_members(cid)
                ours = dict(_judge_part(members, holds, counts), hypothesis=HYPOTHESES[theorem][0])
                add(cid, f"{members[0].count} {noun} only if one of {', '.join(m.id for m in members)} holds",
                    members[0].count, ours, f"python -m p3p.papers gao-criteria --only {cid}")
    return claims, detail
