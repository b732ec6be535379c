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

import random
from collections import Counter

from flint import fmpq, fmpq_poly, nmod_poly

from p3p.exact import cgs, count_physical_solutions
from p3p.papers.gao_printed_criteria import HYPOTHESES, in_hypothesis, printed_criteria, quantities
from p3p.exact.system import Params
from p3p.papers.claims import Claim, verdict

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
    return _valid((a, b, 0, q, 0))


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


# Per theorem: (share of the sample, how a point is drawn).
STRATA = {
    "thm3": [(1 / 7, lambda rng, k=k: _thm3_point(rng, k)) for k in range(7)],
    "thm4": [(0.3, tangent_on_a0_point), (0.7, _branch_7_point)],
    "thm5": [(1.0, _random_point)],
    "eq13": [(0.2, axis_point), (0.8, _random_point)],
    "thm6": [(1.0, tangent_point)],
}


def sample(theorem: str, n: int, seed: int) -> list[tuple]:
    """n exact points where ``theorem``'s hypothesis holds, each stratum its share."""
    rng = random.Random(seed)
    out: list[tuple] = []
    strata = STRATA[theorem]
    for i, (share, draw) in enumerate(strata):
        want = n if i == len(strata) - 1 else len(out) + max(1, round(share * n))
        for _ in range(2000 * (want - len(out))):
            if len(out) >= min(want, n):
                break
            pt = draw(rng)
            if pt is not None and in_hypothesis(theorem, pt):
                out.append(pt)
    return out


def _truth(theorem: str, pt, Q) -> int:
    if theorem == "eq13":
        return Q["V"]
    return count_physical_solutions(Params.unchecked(*pt)).count


def group_members(statement_id: str) -> list:
    """The statements a statement's completeness is judged with: its printed group, with our
    corrections in place of the statements they replace when it is itself a correction."""
    statements = [s for s in printed_criteria() if s.holds is not None]
    me = next(s for s in statements if s.id == statement_id)
    replaced = {s.replaces: s for s in statements if s.replaces and s.group == me.group}
    members = [s for s in statements if s.group == me.group and not s.replaces]
    return [replaced.get(s.id, s) for s in members] if me.replaces else members


def judge_point(statement_id: str, pt) -> dict:
    """At one point: whether the statement and its group hold, its hypothesis, the count."""
    me = next(s for s in printed_criteria() if s.id == statement_id)
    theorem = statement_id.split(".")[1]
    Q = quantities(theorem, pt)
    return {"hypothesis": in_hypothesis(theorem, pt), "holds": bool(me.holds(Q)),
            "covered": any(s.holds(Q) for s in group_members(statement_id)),
            "count": _truth(theorem, pt, Q), "stated": me.count}


def _fmt(pt) -> dict:
    return dict(zip("abpqr", (str(v) for v in pt)))


def run(n: int = 2000, seed: int = 2003, theorems: tuple[str, ...] | None = None) -> tuple[list[Claim], dict]:
    """Every printed statement of the theorems (all, or ``theorems``: e.g. ``("thm4",)``),
    judged on n points of each theorem's hypothesis. A theorem's points depend on ``seed`` and
    its place among all theorems only, so a run of some gives their claims as a run of all."""
    statements = [s for s in printed_criteria() if s.holds is not None]
    by_theorem: dict[str, list] = {}
    for s in statements:
        by_theorem.setdefault(s.id.split(".")[1], []).append(s)
    claims, detail = [], {}
    for k, (theorem, group) in enumerate(by_theorem.items()):
        if theorems is not None and theorem not in theorems:
            continue
        pts = sample(theorem, n, seed + k)
        Qs = [quantities(theorem, pt) for pt in pts]
        counts = [(pt, _truth(theorem, pt, Q)) for pt, Q in zip(pts, Qs)]
        holds = {s.id: [bool(s.holds(Q)) for Q in Qs] for s in group}
        for s in group:
            members = [m.id for m in group_members(s.id)]  # a correction: within the corrected group
            covered = [any(holds[m][i] for m in members) for i in range(len(pts))]
            found, ce = verdict(holds[s.id], counts, s.count, covered)
            seen = Counter(c for h, (_, c) in zip(holds[s.id], counts) if h)
            ours = {
                "verdict": found,
                "hypothesis": HYPOTHESES[theorem][0],
                "points": len(pts),
                "points_where_it_holds": sum(holds[s.id]),
                "counts_seen": {str(c): m for c, m in sorted(seen.items())},
            }
            if not ours["points_where_it_holds"]:
                ours["note"] = "it holds at no sampled point"
            if ce is not None:
                ours["counterexample"] = {**_fmt(ce[0]), "count": ce[1]}
            command = (f"p3p classify {' '.join(str(v) for v in ce[0])}" if ce is not None
                       else f"python -m p3p.papers gao-criteria --only {s.id}")
            claims.append(Claim(s.id, SOURCE, f"{s.count} {'real roots' if theorem == 'eq13' else 'physical solutions'} "
                                f"iff {s.printed}" + (f" (read: {s.reading})" if s.reading else ""),
                                s.count, ours, found == "correct", command))
            detail[s.id] = ours
    return claims, detail
