"""Zhou & Wang 2016, Section 5, statement by statement, against the exact truth.

``python -m p3p.papers zw-criteria [--n N] [--only ID] [--json] [--seed S]``. The printed
statements are data (:mod:`p3p.papers.zw_printed_criteria`); each is judged on exact
rational points of its own region, drawn by construction (the branch's equations solved,
the statement's equalities imposed, solutions placed in chosen quadrants), the count being
the oracle's (``p3p.exact.count_physical_solutions``); the rows of Corollaries 5.2, 5.7
and 5.10, which are about any polynomials f and g, on pairs (f, g) built with every root
configuration, the truth being exact real-root counts.

Verdicts, each meaning one thing:

* an alternative: ``sound`` (wherever it holds, what it asserts is true: on every sampled
  point, and by the proof quoted where there is one), ``wrong`` (a counterexample, exact),
  ``empty`` (its conditions contradict each other or the branch: the proof is quoted, and no
  sampled point satisfies it);
* a list (``….complete``): ``complete`` (every sampled point with the asserted count meets
  an alternative) or ``incomplete`` (a point that none covers).
"""

from __future__ import annotations

import random
from collections import Counter
from functools import lru_cache

from flint import fmpq, fmpq_poly

from p3p.exact import cgs, count_physical_solutions
from p3p.exact.polytext import parse
from p3p.exact.sequences import card_signs, rsgdl, sign_changes, tarski_query
from p3p.exact.system import Params
from p3p.papers.claims import Claim
from p3p.papers.experiments.gao_criteria import prescribed, tangent_parameters
from p3p.papers.zw_printed_criteria import TRUNCATED, Statement, missing_patterns, statements

SOURCE = "Zhou & Wang 2016, Section 5"
_X = fmpq_poly([0, 1])
_ONE = fmpq_poly([1])


def _rat(rng: random.Random, lo, hi, den: int = 24) -> fmpq:
    return fmpq(rng.randint(int(lo * den), int(hi * den)), den)


def _box(rng, name):
    return _rat(rng, 1 / 24, 3) if name in "ab" else _rat(rng, -2, 2)


def _valid(pt, branch: int | None = None):
    try:
        prm = Params.of(tuple(pt))
    except (ValueError, ZeroDivisionError):
        return None
    loc = cgs.locate(prm)
    if branch is not None and (not isinstance(loc, cgs.Branch) or loc.zhou_wang != branch):
        return None
    return prm.as_tuple()


def _count(pt) -> int:
    return count_physical_solutions(Params.unchecked(*pt)).count


def _card(f: fmpq_poly, h: fmpq_poly | None = None) -> int:
    """Distinct real roots of f (where h > 0)."""
    if f.degree() < 1:
        return 0
    return tarski_query(f, _ONE) if h is None else card_signs(f, [(h, 1)])


def _signature(f: fmpq_poly, gt: fmpq_poly) -> dict:
    return {"card": _card(f), "jx": _card(f, _X), "jg": _card(f, gt), "jxg": _card(f, _X * gt)}


# ---------------------------------------------------------------- branch 11 (p = r = 0)

def f11(a, b, q) -> fmpq_poly:
    """−(b·p1 + (1−a)·p2) at p = r = 0."""
    return fmpq_poly([a - b - 1, (1 - a) * q, a + b - 1])


def g11(b, q) -> fmpq_poly:
    """g̃₁₁ = p2 + b y² at p = r = 0: y² = g̃₁₁/b on the solutions."""
    return fmpq_poly([1, -q, 1 - b])


def _q11(pt) -> dict | None:
    a, b, _, q, _ = pt
    f, g = f11(a, b, q), g11(b, q)
    Q = {"a": a, "b": b, "q": q, "f": f, "g": g, "count": _count(pt), "res_x": f(0), "coprime": f.gcd(g).degree() < 1}
    Q.update(_signature(f, g))
    return Q


def _cor51_point(rng, kind):
    a, b, q = _box(rng, "a"), _box(rng, "b"), _box(rng, "q")
    if kind == 1:  # a double root of f11: b = |a − 1|·√(4 − q²)/2 with q = 2(1 − t²)/(1 + t²)
        t = _rat(rng, -3, 3, 7)
        q = 2 * (1 - t * t) / (1 + t * t)
        b = abs(a - 1) * 2 * abs(t) / (1 + t * t)
    if kind == 2:  # where two solutions are physical: a > 1, 0 < b < a − 1, q > 0 (roots of f11 of one sign)
        u = _rat(rng, 1 / 24, 2)
        a, b, q = 1 + u, _rat(rng, 1 / 24, 1) * u, _rat(rng, 1 / 24, 2)
    return _valid((a, b, 0, q, 0), 11)


def _thm53_point(rng, kind):
    b, q = _box(rng, "b"), _box(rng, "q")
    return _valid((b + 1, b, 0, q, 0), 11)


def _thm54_point(rng, kind, sign):
    """q√a = sign·(a − b + 1): a = s², q = sign·(s² − b + 1)/s; kind 1: a − b + 1 = 0 (q = 0)."""
    if kind == 1:
        a = _box(rng, "a")
        return _valid((a, a + 1, 0, 0, 0), 11)
    s = _rat(rng, 1 / 12, 2, 12)
    b = _box(rng, "b")
    return _valid((s * s, b, 0, sign * (s * s - b + 1) / s, 0), 11)


def _q54(pt, sign) -> dict:
    Q = _q11(pt)
    a, b, q = Q["a"], Q["b"], Q["q"]
    Q["a-b+1"] = a - b + 1
    if a - b + 1 != 0:
        sqrt_a = sign * (a - b + 1) / q  # √a on this stratum
        Q["x2"] = sign * sqrt_a * (a - b - 1) / (a + b - 1)
        Q["g(x2)"] = (1 - b) * Q["x2"] ** 2 - q * Q["x2"] + 1
    else:
        Q["x2"] = Q["g(x2)"] = fmpq(0)
    return Q


# ---------------------------------------------------------------- branches 7 and 8 (y linear)

def branch_polys(pt, zw: int) -> tuple[fmpq_poly, fmpq_poly]:
    """(f, g̃) at a point of Zhou–Wang branch 7 or 8, from our basis {f(x), c·y + h₀(x)}: g̃ = −c·h₀."""
    br = cgs.locate_point(pt)
    assert isinstance(br, cgs.Branch) and br.zhou_wang == zw
    G = cgs.specialize(br, pt)
    f = next(cgs.coefficient_of_y(g, 0) for g in G if all(ey == 0 for ey, _ in g))
    lin = next(g for g in G if any(ey == 1 for ey, _ in g))
    c = cgs.coefficient_of_y(lin, 1)
    assert c.degree() == 0
    return f, -c * cgs.coefficient_of_y(lin, 0)


def _qlin(pt, zw) -> dict:
    f, gt = branch_polys(pt, zw)
    Q = {"f": f, "g": gt, "count": _count(pt), "hyp": f(0) != 0 and f.gcd(gt).degree() < 1}
    Q.update(_signature(f, gt))
    return Q


def _branch7_point(rng, kind):
    """a b r² = (a + b − 1)² with ab a square: b = a t², r = ±(a + b − 1)/(a|t|)."""
    if kind == 1:
        from p3p.papers.experiments.gao_criteria import tangent_on_a0_point  # a double root on a₀ = 0

        pt = tangent_on_a0_point(rng)
        return None if pt is None else _valid(pt, 7)
    a, t = _box(rng, "a"), _rat(rng, 1 / 6, 2, 6)
    b = a * t * t
    r = rng.choice((1, -1)) * (a + b - 1) / (a * t)
    p, q = _box(rng, "p"), _box(rng, "q")
    if kind == 2:  # a solution placed at (x1, y1), in the first quadrant mostly: p1, p2 are linear in p, q
        x1 = _rat(rng, 1 / 8, 3, 8) * (1 if rng.random() < 0.7 else -1)
        y1 = _rat(rng, 1 / 8, 3, 8) * (1 if rng.random() < 0.7 else -1)
        p = ((1 - a) * y1 * y1 - a * x1 * x1 + a * r * x1 * y1 + 1) / y1
        q = ((1 - b) * x1 * x1 - b * y1 * y1 + b * r * x1 * y1 + 1) / x1
    return _valid((a, b, p, q, r), 7)


def _quadrant_point(rng, signs=None):
    signs = signs or [(rng.choice((1, -1)), rng.choice((1, -1))) for _ in range(2)]
    s = [(sx * _rat(rng, 1 / 8, 3, 8), sy * _rat(rng, 1 / 8, 3, 8)) for sx, sy in signs]
    pt = prescribed(_box(rng, "r"), *s)
    return None if pt is None else _valid(pt)


def _tangent_point(rng, first_quadrant: bool):
    """A double solution at (x₀, y₀) (p3p.papers.experiments.gao_criteria.tangent_parameters),
    with (x₀, y₀) in the first quadrant when asked."""
    x0, y0, r, a = _rat(rng, -3, 3), _rat(rng, -3, 3), _box(rng, "r"), _box(rng, "a")
    if first_quadrant:
        x0, y0 = abs(x0), abs(y0)
    return tangent_parameters(x0, y0, r, a)


_QUADRANTS = ((1, 1), (1, -1), (-1, 1), (-1, -1))
_PAIRS = [(s, t) for i, s in enumerate(_QUADRANTS) for t in _QUADRANTS[i:]]


def _branch8_point(rng, kind):
    if kind == 0:
        pt = tuple(_box(rng, k) for k in "abpqr")
    elif kind == 1:
        pt = _tangent_point(rng, rng.random() < 0.5)
    elif kind == 2:
        pt = _quadrant_point(rng)
    else:  # two solutions in a chosen pair of quadrants: the sign patterns with few physical roots
        pt = _quadrant_point(rng, list(rng.choice(_PAIRS)))
    return None if pt is None else _valid(pt, 8)


# ---------------------------------------------------------------- branch 12

@lru_cache(maxsize=1)
def _b12_relations():
    rec = cgs.branches()[11].samples[0]
    return {v: parse(t, cgs.PARAMETER_RING) for v, t in rec["relations"].items()}


def _linear_in(poly, var: int, fixed: dict, unknown: int) -> tuple[fmpq_poly, fmpq_poly]:
    """A relation linear in parameter ``var``, at the values ``fixed`` ({index: value}), as
    (α, β) polynomials in the parameter ``unknown``: rel = α·var + β."""
    alpha, beta = [fmpq(0)] * 16, [fmpq(0)] * 16
    for exps, c in zip(poly.monoms(), poly.coeffs()):
        term = fmpq(c)
        for i, v in fixed.items():
            term *= v ** int(exps[i])
        assert exps[var] <= 1
        (alpha if exps[var] == 1 else beta)[int(exps[unknown])] += term
    return fmpq_poly(alpha), fmpq_poly(beta)


def _branch12_point(rng, kind):
    """A point of A12: (a, b) from the branch's relations, linear in a and in b; kind 1: also
    C = apqr − ap² − ar² + br² = 0, kind 2: also disc(g̃₁₂) = 0, solved for q or for r (rational roots)."""
    positive = lambda rng, name: abs(_box(rng, name))  # noqa: E731  (x1 = p/r > 0, p > 0)
    if kind in (0, 3):
        pt = cgs.sample_branch(cgs.branches()[11], rng, tries=20, draw=_box if kind == 0 else positive)
        return None if pt is None else _valid(pt, 12)
    draw = _box if rng.random() < 0.5 else positive
    vals = {2: draw(rng, "p"), 3: draw(rng, "q"), 4: draw(rng, "r")}
    unknown = rng.choice((3, 4))  # solve for q or for r
    del vals[unknown]
    if 0 in vals.values():
        return None
    rel = _b12_relations()
    aa, ab = _linear_in(rel["a"], 0, vals, unknown)
    ba, bb = _linear_in(rel["b"], 1, vals, unknown)
    T = fmpq_poly([0, 1])
    P = vals.get(2) * _ONE
    Qv = T if unknown == 3 else vals[3] * _ONE
    Rv = T if unknown == 4 else vals[4] * _ONE
    # C·αa·αb with a = −βa/αa, b = −βb/αb: C = a(pqr − p² − r²) + b r²
    Cn = -ab * ba * (P * Qv * Rv - P * P - Rv * Rv) - bb * aa * (Rv * Rv)
    target = Cn if kind == 1 else (-bb * aa * (P * P * Rv * Rv) - 4 * Cn)  # disc = b p² r² − 4C
    if target.is_zero():
        return None
    roots = [-fmpq(f.coeffs()[0]) / fmpq(f.coeffs()[1]) for f, _ in target.factor()[1] if f.degree() == 1]
    rng.shuffle(roots)
    for t in roots:
        if aa(t) == 0 or ba(t) == 0:
            continue
        v = dict(vals)
        v[unknown] = t
        pt = _valid((-ab(t) / aa(t), -bb(t) / ba(t), v[2], v[3], v[4]), 12)
        if pt is not None:
            return pt
    return None


def _q12(pt) -> dict:
    a, b, p, q, r = pt
    br = cgs.locate_point(pt)
    G = cgs.specialize(br, pt)
    f = next(cgs.coefficient_of_y(g, 0) for g in G if all(ey == 0 for ey, _ in g))
    x1 = p / r
    c = [fmpq(v) for v in f.coeffs()]
    x2 = c[0] / c[2] / x1  # Vieta
    N = fmpq_poly([-a + b + 1, a * q - q, 1 - a - b])
    den = b * (r * x2 - p)
    y3 = None if den == 0 else -N(x2) / den  # h12(x2, y) = 0
    A, B, C = b * r * r, -b * p * r * r, a * p * q * r - a * p * p - a * r * r + b * r * r  # g̃12(y) = r²·g12(p/r, y)
    gy = fmpq_poly([C, B, A])
    D = [fmpq(v) for v in _gdl(gy, _ONE)]
    F = [fmpq(v) for v in _gdl(gy, _X)]
    return {"x1": x1, "x2": x2, "y3": y3, "C": C, "p": p, "D1": D[1], "D2": D[2], "F1": F[1], "F2": F[2],
            "count": _count(pt), "f": f, "npos": card_signs(gy, [(_X, 1)])}


def _gdl(f, g):
    from p3p.exact.sequences import gdl

    return gdl(f, g)


# ---------------------------------------------------------------- Case 1

def _branch1_point(rng, kind):
    pt = cgs.sample_branch(cgs.branches()[0], rng, tries=20, draw=_box)
    return None if pt is None else _valid(pt, 1)


def _q1(pt) -> dict:
    br = cgs.locate_point(pt)
    G = cgs.specialize(br, pt)
    f = next(cgs.coefficient_of_y(g, 0) for g in G if all(ey == 0 for ey, _ in g))
    lin = next(g for g in G if any(ey == 1 for ey, _ in g))
    x = -fmpq(f.coeffs()[0]) / fmpq(f.coeffs()[1])
    y = -cgs.coefficient_of_y(lin, 0)(x) / cgs.coefficient_of_y(lin, 1)(x)
    return {"q": pt[3], "x": x, "y": y, "count": _count(pt)}


def _branch10_point(rng, kind):
    b = _rat(rng, 1 / 24, 23 / 24)
    return _valid((1 - b, b, 0, _box(rng, "q"), 0), 10)


def _q10(pt) -> dict:
    return {"b": pt[1], "q": pt[3], "count": _count(pt)}


def branch2_identities(samples: int = 5, seed: int = 2) -> bool:
    """On A2 (a = 3, b = 1, r² = 3, q = pr: no rational point), (x, y) = (1/q, 1/p) solves
    p1 = p2 = 0: p²q²·p1 = (1−a)q² − ap² + arpq and p²q²·p2 = (1−b)p² − bq² + brpq there, as
    polynomials in r with q = pr, vanish mod r² − 3 (checked at rational p); it is the only
    solution (Theorem 4.1: one complex solution)."""
    rng = random.Random(seed)
    R, mod = fmpq_poly([0, 1]), fmpq_poly([-3, 0, 1])
    a, b = fmpq(3), fmpq(1)
    for _ in range(samples):
        p = _rat(rng, 1 / 24, 1) * rng.choice((1, -1))
        q = R * p
        p1 = (1 - a) * q * q - a * p * p + a * R * p * q
        p2 = (1 - b) * p * p - b * q * q + b * R * p * q
        if not (p1 % mod).is_zero() or not (p2 % mod).is_zero():
            return False
    return True


# ---------------------------------------------------------------- polynomial pairs (Cor. 5.2, 5.7, 5.10)

def _poly_pair(rng, degree: int):
    """(f, g) with deg f = degree, every root configuration: random real roots with random
    multiplicities, irreducible quadratic factors (squared too), and g random (deg ≤ degree)."""
    parts: list[fmpq_poly] = []
    d = 0
    while d < degree:
        left = degree - d
        kind = rng.random()
        if left >= 2 and kind < 0.3:
            s, t = _rat(rng, -2, 2, 4), _rat(rng, 1 / 4, 3, 4)
            quad = fmpq_poly([s * s + t, -2 * s, 1])  # (x − s)² + t
            if left >= 4 and rng.random() < 0.3:
                parts.append(quad * quad)
                d += 4
            else:
                parts.append(quad)
                d += 2
        else:
            m = rng.choice([1, 1, 1, 2, 3, 4][: left + 2 if left < 4 else 6])
            m = min(m, left)
            parts.append(fmpq_poly([-_rat(rng, -3, 3, 4), 1]) ** m)
            d += m
    f = _rat(rng, 1 / 4, 3, 4) * rng.choice((1, -1)) * _prod(parts)
    g = fmpq_poly([_rat(rng, -3, 3, 4) for _ in range(rng.randint(1, degree + 1))])
    if rng.random() < 0.15:  # g of the form c·(x − root of f) + …, that makes some C_i vanish
        g = fmpq_poly([_rat(rng, -3, 3, 4), _rat(rng, -3, 3, 4)])
    return f, g


def _prod(ps):
    out = _ONE
    for p in ps:
        out = out * p
    return out


def _qpoly(fg) -> dict:
    f, g = fg
    s1, s2 = rsgdl(f, _ONE), rsgdl(f, g)
    return {"f": f, "g": g, "l1": sum(1 for s in s1 if s), "v1": sign_changes(s1), "l2": sum(1 for s in s2 if s),
            "v2": sign_changes(s2), "card": _card(f), "jg": _card(f, g), "coprime": f.gcd(g).degree() < 1}


# ---------------------------------------------------------------- the domains

# name: (strata [(share, draw(rng, kind) -> point)], quantities, hypothesis on the quantities, kind of point)
def _strata(draw, shares):
    return [(share, (lambda rng, k=k: draw(rng, k))) for k, share in enumerate(shares)]


DOMAINS = {
    "branch1": (_strata(_branch1_point, [1.0]), _q1, lambda Q: True),
    "branch10": (_strata(_branch10_point, [1.0]), _q10, lambda Q: True),
    "cor5.1": (_strata(_cor51_point, [0.5, 0.25, 0.25]), _q11, lambda Q: Q["res_x"] != 0 and Q["coprime"]),
    "thm5.3": (_strata(_thm53_point, [1.0]), _q11, lambda Q: True),
    "thm5.4.1": (_strata(lambda rng, k: _thm54_point(rng, k, 1), [0.9, 0.1]), lambda pt: _q54(pt, 1), lambda Q: True),
    "thm5.4.2": (_strata(lambda rng, k: _thm54_point(rng, k, -1), [0.9, 0.1]), lambda pt: _q54(pt, -1), lambda Q: True),
    "cor5.6": (_strata(_branch7_point, [0.3, 0.3, 0.4]), lambda pt: _qlin(pt, 7), lambda Q: Q["hyp"]),
    "cor5.9": (_strata(_branch8_point, [0.25, 0.25, 0.2, 0.3]), lambda pt: _qlin(pt, 8), lambda Q: Q["hyp"]),
    "thm5.12": (_strata(_branch12_point, [0.35, 0.15, 0.3, 0.2]), _q12, lambda Q: True),
    "sec5.5": (_strata(_branch12_point, [0.5, 0.0, 0.3, 0.2]), _q12, lambda Q: Q["C"] != 0),
}
for _deg in (2, 3, 4):
    DOMAINS[f"poly{_deg}"] = ([(1.0, lambda rng, d=_deg: _poly_pair(rng, d))], _qpoly, lambda Q: True)
    for _n in range(1, _deg + 1):
        DOMAINS[f"poly{_deg}.n{_n}"] = ([(1.0, lambda rng, d=_deg: _poly_pair(rng, d))], _qpoly,
                                        lambda Q, n=_n: Q["coprime"] and Q["card"] == n)


SCALE = {"cor5.9": 4, "cor5.6": 2}  # cheap domains whose cases need many points


def sample(domain: str, n: int, seed: int, budget: int = 60) -> list[tuple]:
    """Up to n points of ``domain`` (SCALE times more for some; each stratum its share, at
    least 3), as (point, quantities)."""
    strata, quantities, hyp = DOMAINS[domain]
    n *= SCALE.get(domain, 1)
    rng = random.Random(f"{domain}:{seed}")
    out = []
    for share, draw in strata:
        want = max(3, round(share * n))
        got = 0
        for _ in range(budget * want):
            if got >= want:
                break
            pt = draw(rng)
            if pt is None:
                continue
            Q = quantities(pt)
            if Q is None or not hyp(Q):
                continue
            out.append((pt, Q))
            got += 1
    return out


def _height(pt) -> int:
    if isinstance(pt[0], fmpq_poly):
        return sum(len(str(c)) for p in pt for c in p.coeffs())
    return sum(len(str(v)) for v in pt)


def _fmt_point(pt, Q) -> dict:
    if isinstance(pt[0], fmpq_poly):
        return {"f": str(pt[0]), "g": str(pt[1]), "l1": Q["l1"], "v1": Q["v1"], "l2": Q["l2"], "v2": Q["v2"],
                "Card(f)": Q["card"], "Card(f, g>0)": Q["jg"]}
    out = dict(zip("abpqr", (str(v) for v in pt)))
    out["count"] = Q["count"]
    if "npos" in Q:
        out["positive roots of g̃12"] = Q["npos"]
    return out


def _seen(Q, domain: str = "") -> str:
    if domain == "sec5.5":
        return str(Q["npos"])
    if "count" in Q:
        return str(Q["count"])
    return f"Card={Q['card']},Card(g>0)={Q['jg']}"


def _command(s_id: str, ce) -> str:
    if ce is not None and not isinstance(ce[0][0], fmpq_poly):
        return "p3p classify " + " ".join(str(v) for v in ce[0])
    return f"python -m p3p.papers zw-criteria --only {s_id}"


def judge(s: Statement, pts: list) -> dict:
    """The verdict of one alternative on the points of its domain."""
    hold = [(pt, Q) for pt, Q in pts if s.holds(Q)]
    bad = sorted(((pt, Q) for pt, Q in hold if not s.truth(Q)), key=lambda c: _height(c[0]))
    out = {"points": len(pts), "points_where_it_holds": len(hold),
           "counts_seen": dict(sorted(Counter(_seen(Q, s.domain) for _, Q in hold).items()))}
    if bad:
        out["verdict"] = "wrong"
        out["counterexample"] = _fmt_point(*bad[0])
        out["_ce"] = bad[0]
    elif s.empty:
        if hold:
            raise AssertionError(f"{s.id}: its region is empty by proof, yet it holds at {hold[0][0]}")
        out["verdict"] = "empty"
        out["empty"] = s.empty
    elif hold or s.proof:
        out["verdict"] = "sound"
        if s.proof:
            out["proof"] = s.proof
        if not hold:
            out["note"] = "its region is met at no sampled point: sound by the proof alone"
    else:
        out["verdict"] = "unexercised"
    return out


def judge_group(group: str, members: list[Statement], pts: list) -> dict:
    """Completeness of a list: every point with its asserted property meets some member."""
    truth = members[0].truth
    having = [(pt, Q) for pt, Q in pts if truth(Q)]
    gaps = sorted(((pt, Q) for pt, Q in having if not any(m.holds(Q) for m in members)), key=lambda c: _height(c[0]))
    out = {"points": len(pts), "points_where_it_holds": len(having),
           "counts_seen": dict(sorted(Counter(_seen(Q, members[0].domain) for _, Q in having).items())),
           "members": [m.id for m in members]}
    if gaps:
        out["verdict"] = "incomplete"
        out["counterexample"] = _fmt_point(*gaps[0])
        out["_ce"] = gaps[0]
    else:
        out["verdict"] = "complete"
        if not having:
            out["note"] = "no sampled point has the asserted property"
    domain = members[0].domain
    if domain in ("cor5.1", "cor5.6", "cor5.9") and not group.endswith(".corrected"):
        out["missing_patterns"] = [dict(zip(("Card", "Jx", "Jg", "Jxg"), m)) for m in missing_patterns(domain, group)]
    if group in TRUNCATED:
        out["note"] = TRUNCATED[group] + "; the list is judged without it"
    return out


def _groups(stmts: list[Statement]) -> dict[str, list[Statement]]:
    """Each printed list (its members as printed), and each corrected list (``….corrected``:
    the corrections in place of what they replace, or the whole-list correction alone)."""
    out: dict[str, list[Statement]] = {}
    printed = [s for s in stmts if not s.replaces]
    for s in printed:
        out.setdefault(s.group, []).append(s)
    for group in list(out):
        corr = [s for s in stmts if s.replaces and s.group in (group, group + ".corrected")]
        whole = [s for s in corr if s.replaces == group or s.group == group + ".corrected"]
        if whole and all(s.group == group + ".corrected" for s in whole) and len({s.group for s in whole}) == 1 and whole[0].id != group + ".corrected":
            out[group + ".corrected"] = whole
        elif any(s.id == group + ".corrected" for s in corr):
            out[group + ".corrected"] = [s for s in corr if s.id == group + ".corrected"]
        elif corr:
            rep = {s.replaces: s for s in corr}
            out[group + ".corrected"] = [rep.get(s.id, s) for s in out[group]]
    for s in stmts:  # a corrected row that replaces a row the text lacks
        if s.replaces and s.group not in out and s.group.endswith(".corrected"):
            out.setdefault(s.group, []).append(s)
    return out


def run(n: int = 300, seed: int = 2016, only: str | None = None) -> tuple[list[Claim], dict]:
    stmts = [s for s in statements() if only is None or s.id.startswith(only) or s.group.startswith(only)]
    domains = sorted({s.domain for s in stmts})
    pts = {d: (sample(d, n, seed) if d in DOMAINS else []) for d in domains}
    for d in domains:  # sample on until every statement of the domain is exercised (or proved)
        for extra in range(1, 13):
            idle = [s for s in stmts if s.domain == d and not s.empty and not s.proof
                    and not any(s.holds(Q) for _, Q in pts[d])]
            if d in ("cor5.6", "cor5.9"):  # and the sign patterns a printed list misses, until one is met
                groups = {s.group for s in stmts if s.domain == d and not s.replaces}
                seen = {(Q["card"], Q["jx"], Q["jg"], Q["jxg"]) for _, Q in pts[d]}
                idle += [g for g in groups if missing_patterns(d, g) and not seen & set(missing_patterns(d, g))]
            if not idle or d not in DOMAINS:
                break
            pts[d] += sample(d, n, seed + 1000 * extra)
    if "case1" in pts:
        pts["case1"] = sample("branch1", n // 2, seed) + sample("branch10", n // 2, seed)
    claims, detail = [], {}

    def add(cid, statement, paper, ours, command):
        ce = ours.pop("_ce", None)
        if ce is not None:
            command = _command(cid, ce)
        agrees = ours["verdict"] in ("sound", "empty", "complete")
        claims.append(Claim(cid, SOURCE, statement, paper, ours, agrees, command))
        detail[cid] = ours

    for s in stmts:
        if s.domain == "branch2":
            ok = branch2_identities()
            ours = {"verdict": "sound" if ok else "wrong", "points": 0, "points_where_it_holds": 0, "counts_seen": {},
                    "proof": "A2 has no rational point (r² = 3); over Q(√3), (1/q, 1/p) solves p1 = p2 = 0 on A2 "
                             "(exact identities mod r² − 3) and is its only solution (Theorem 4.1): the count is "
                             "[q > 0]·[p > 0]" + ("" if ok else ": THE IDENTITIES FAIL")}
            add(s.id, f"{s.asserts} iff {s.printed}", s.asserts, ours, f"python -m p3p.papers zw-criteria --only {s.id}")
            add(s.id + ".complete", f"{s.asserts} only if {s.printed}", s.asserts, dict(ours, verdict="complete" if ok else "incomplete"),
                f"python -m p3p.papers zw-criteria --only {s.id}")
            continue
        ours = judge(s, pts[s.domain])
        text = f"{s.asserts} where {s.printed}" + (f" (read: {s.reading})" if s.reading else "")
        add(s.id, text, s.asserts, ours, f"python -m p3p.papers zw-criteria --only {s.id}")
    for group, members in _groups(stmts).items():
        if members[0].domain == "branch2" or group.endswith(".atmost") or group.endswith(".x"):
            continue
        ours = judge_group(group, members, pts[members[0].domain])
        text = f"{members[0].asserts} only if one of {', '.join(m.id for m in members)} holds"
        add(group + ".complete", text, members[0].asserts, ours, f"python -m p3p.papers zw-criteria --only {group}")
    claims += quantity_claims(max(20, n // 3), seed, only) + gao_cross_claims(n, seed, only)
    order = {s.id: i for i, s in enumerate(stmts)}
    for group, members in _groups(stmts).items():  # a list's completeness after its last member
        order[group + ".complete"] = max(order[m.id] for m in members) + 0.5
    claims.sort(key=lambda c: order.get(c.id, len(order) + len(claims)))
    return claims, detail


# ---------------------------------------------------------------- Section 5.5: y3 = 1/p on A12

def _substitute_ab(f, an, ad, bn, bd):
    """Numerator of f(a = an/ad, b = bn/bd) times ad^deg_a · bd^deg_b (f in Q[a, b, p, q, r])."""
    R = cgs.PARAMETER_RING
    da, db = int(f.degrees()[0]), int(f.degrees()[1])
    out = R.from_dict({})
    for exps, c in zip(f.monoms(), f.coeffs()):
        i, j = int(exps[0]), int(exps[1])
        mono = R.from_dict({(0, 0) + tuple(exps[2:]): c})
        out += mono * an ** i * ad ** (da - i) * bn ** j * bd ** (db - j)
    return out


def y3_identity() -> dict:
    """On A12 the solution over x2 has y3 = 1/p, proved on the branch's parametrisation.

    A12 is the image of (p, q, r) ↦ (a, b, p, q, r) with a and b the roots of the branch's
    relations, each linear in a (in b). With x2 = X/Y (X = c₀r, Y = c₂p, f₁₂ = c₂x² + c₁x + c₀),
    h₁₂(x2, 1/p)·pY² = p[(1−a−b)X² + (a−1)qXY + (1−a+b)Y²] + b(rX − pY)Y, which vanishes
    identically after the substitution; so do E₁₂'s members (the map lands in V(E₁₂)).
    """
    R = cgs.PARAMETER_RING
    a, b, p, q, r = R.gens()
    rel = _b12_relations()
    aa, ba = rel["a"].derivative("a"), rel["b"].derivative("b")
    an, ad = -(rel["a"] - a * aa), aa
    bn, bd = -(rel["b"] - b * ba), ba
    fx = next(g for g in cgs.branches()[11].G if int(g.degrees()[0]) == 0)  # f12, in Q[a, b, p, q, r][y, x]
    parts: dict[int, dict] = {}
    for exps, c in zip(fx.monoms(), fx.coeffs()):
        parts.setdefault(int(exps[1]), {})[tuple(exps[2:])] = c
    coeff = {k: R.from_dict(v) for k, v in parts.items()}
    X, Y = coeff[0] * r, coeff[2] * p
    T = p * ((1 - a - b) * X * X + (a - 1) * q * X * Y + (1 - a + b) * Y * Y) + b * (r * X - p * Y) * Y
    on_branch = all(_substitute_ab(e, an, ad, bn, bd).is_zero() for e in cgs.branches()[11].E)
    return {"E12 vanishes on the parametrisation": on_branch, "h12(x2, 1/p) = 0": _substitute_ab(T, an, ad, bn, bd).is_zero()}


# ---------------------------------------------------------------- Section 5.5, 5.6 and Example 5.13: the printed quantities

def _printed_a12(pt):
    """a12,1, a12,2, a12,3 as printed (checked below to be proportional to our f12's coefficients)."""
    a, b, p, q, r = pt
    return ((p * q * r - a * r * r - b * r * r - r * r + 4 * a + 4 * b - 4) * r,
            a * q * r ** 3 - p * p * q * r + b * p * r * r - 3 * a * q * r - b * q * r - 2 * a * p - 2 * b * p + 3 * q * r + 2 * p,
            -a * r ** 3 + p * p * r + 4 * a * r - 4 * r)


def _printed_sec55(pt) -> dict:
    """Section 5.5's quantities from the printed formulas."""
    a, b, p, q, r = pt
    a1, _, a3 = _printed_a12(pt)
    C = a * p * q * r - a * p * p - a * r * r + b * r * r
    K = -4 * a * p * q * r + 4 * a * p * p + 4 * a * r * r - 4 * b * r * r + b * r * r * p * p
    den = b * p * a1 * (p * p * a1 - r * r * a3)
    y3 = None if den == 0 else ((1 - a - b) * r * r * a3 * a3 + p * q * (a - 1) * r * a1 * a3 + p * p * a1 * a1 * (-a + b + 1)) / den
    return {"x1": p / r, "x2": r * a3 / (p * a1), "y3": y3, "C": C, "D1": 2 * b * b * r ** 4, "D2": b ** 3 * r ** 6 * K,
            "F1": p * b * b * r ** 4, "F2": -b * b * r ** 4 * (-C) * K, "g12": fmpq_poly([C, -b * p * r * r, b * r * r])}


def _derived_sec55(pt) -> dict:
    Q = _q12(pt)
    a, b, p, q, r = pt
    br = cgs.locate_point(pt)
    G = cgs.specialize(br, pt)
    g = next(m for m in G if (2, 0) in m)  # b y² − b p y − a x² + a q x − a + b
    gy = fmpq_poly([sum(c * (p / r) ** ex for (ey, ex), c in g.items() if ey == d) * r * r for d in range(3)])
    f = Q["f"]
    c = [fmpq(v) for v in f.coeffs()] + [fmpq(0)] * 3
    pa = _printed_a12(pt)
    Q.update(g12=gy, f12_root_x1=f(p / r) == 0, proportional=all(c[2] * pa[k] == pa[0] * c[2 - k] for k in range(3)))
    return Q


SEC55 = [  # (id, printed text, the check at a point: derived D, printed P)
    ("zw2016.sec5.5.a12", "a12,1 = (pqr − ar² − br² − r² + 4a + 4b − 4)r, a12,2 = aqr³ − p²qr + bpr² − 3aqr − bqr − 2ap − 2bp + 3qr + 2p, "
     "a12,3 = −ar³ + p²r + 4ar − 4r (proportional to our f12's coefficients)", lambda D, P: D["proportional"]),
    ("zw2016.sec5.5.x1", "x1 = p/r is a root of f12", lambda D, P: D["f12_root_x1"]),
    ("zw2016.sec5.5.x2", "x2 = r·a12,3/(p·a12,1), the other root of f12", lambda D, P: D["x2"] == P["x2"]),
    ("zw2016.sec5.5.g12", "g̃12(y) = br²y² − bpr²y + apqr − ap² − ar² + br² (r²·g12(p/r, y))", lambda D, P: D["g12"] == P["g12"]),
    ("zw2016.sec5.5.D1", "D1 = 2b²r⁴ (GDL(g̃12, 1))", lambda D, P: D["D1"] == P["D1"]),
    ("zw2016.sec5.5.D2", "D2 = b³r⁶(−4apqr + 4ap² + 4ar² − 4br² + br²p²)", lambda D, P: D["D2"] == P["D2"]),
    ("zw2016.sec5.5.F1", "F1 = pb²r⁴ (GDL(g̃12, y))", lambda D, P: D["F1"] == P["F1"]),
    ("zw2016.sec5.5.F2", "F2 = −b²r⁴(−apqr + ap² + ar² − br²)(−4apqr + 4ap² + 4ar² − 4br² + br²p²)", lambda D, P: D["F2"] == P["F2"]),
    ("zw2016.sec5.5.y3", "(14): y3 = [(1−a−b)r²a12,3² + pq(a−1)r·a12,1·a12,3 + p²a12,1²(−a+b+1)] / [bp·a12,1(p²a12,1 − r²a12,3)], "
     "the zero of h12(x2, y)", lambda D, P: D["y3"] == P["y3"]),
]

# Example 5.13's quoted intermediate values (x1, apqr − ap² − ar² + br², [1, D1, D2], [1, F1, F2], x2, y3)
EX513 = {
    "P1": ((1, 1, 1, 1, 1), {"x1": "1", "C": "0", "x2": "0"}),
    "P2": ((1, "1/4", "1/2", "225/128", "1/2"), {"x1": "1", "C": "1/512", "D": ["1", "1/128", "1/524288"],
                                                 "F": ["1", "1/512", "1/16777216"], "x2": "0"}),
    "P3": (("3/2", "2/3", 1, "29/18", "7/6"), {"x1": "6/7", "C": "5/27", "D": ["1", "2401/1458", "117649/944784"],
                                               "F": ["1", "2401/2916", "12005/472392"], "x2": "1", "y3": "1"}),
}


def _branch13_point(rng):
    pt = cgs.sample_branch(cgs.branches()[12], rng, tries=20, draw=_box)
    return None if pt is None else _valid(pt, 13)


def _sec56_check(pt) -> tuple[bool, bool]:
    """f13 = (rx − p)(c1x² + c2x + c3), c1 = a13,1/r, c2 = (a13,2 r + p a13,1)/r², c3 = −a13,4/p (our
    f13's coefficients as a13,i; the identity is linear in f13), and g13(x2, y3) = 0 at each other
    root x2 with h13(x2, y3) = 0."""
    a, b, p, q, r = pt
    br = cgs.locate_point(pt)
    G = cgs.specialize(br, pt)
    f = next(cgs.coefficient_of_y(m, 0) for m in G if all(ey == 0 for ey, _ in m))
    c = [fmpq(v) for v in f.coeffs()] + [fmpq(0)] * 4
    a1, a2, a4 = c[3], c[2], c[0]
    cof = fmpq_poly([-a4 / p, (a2 * r + p * a1) / (r * r), a1 / r])
    factor_ok = fmpq_poly([-p, r]) * cof == f
    g = next(m for m in G if (2, 0) in m)
    h = next(m for m in G if (1, 1) in m)
    ok = True
    for fac, _ in cof.factor()[1]:
        if fac.degree() != 1:
            continue  # irrational roots: checked on the rational ones
        x2 = -fmpq(fac.coeffs()[0]) / fmpq(fac.coeffs()[1])
        hy = [sum(cc * x2 ** ex for (ey, ex), cc in h.items() if ey == d) for d in (0, 1)]
        if hy[1] == 0:
            continue
        y3 = -hy[0] / hy[1]
        ok &= sum(cc * x2 ** ex * y3 ** ey for (ey, ex), cc in g.items()) == 0
    return factor_ok, ok


def quantity_claims(n: int = 100, seed: int = 2016, only: str | None = None) -> list[Claim]:
    out = []
    want = lambda cid: only is None or cid.startswith(only) or only.startswith(cid)  # noqa: E731
    if any(want(cid) for cid, _, _ in SEC55) or want("zw2016.sec5.5.y3.inverse_p"):
        pts = [pt for pt, _ in sample("thm5.12", n, seed)]
        DP = [(pt, _derived_sec55(pt), _printed_sec55(pt)) for pt in pts]
        for cid, text, check in SEC55:
            if not want(cid):
                continue
            bad = [pt for pt, D, P in DP if not check(D, P)]
            ours = {"verdict": "wrong" if bad else "sound", "points": len(DP), "points_where_it_holds": len(DP) - len(bad)}
            if bad:
                ours["counterexample"] = dict(zip("abpqr", map(str, bad[0])))
            out.append(Claim(cid, SOURCE + ".5", text, "as printed", ours, not bad, f"python -m p3p.papers zw-criteria --only {cid}"))
        if want("zw2016.sec5.5.y3.inverse_p"):
            proof = y3_identity()
            bad = [pt for pt, D, _ in DP if D["y3"] is not None and D["y3"] * pt[2] != 1]
            ok = all(proof.values()) and not bad
            ours = {"verdict": "sound" if ok else "wrong", "points": len(DP), "proof": proof,
                    "points_where_it_holds": len(DP) - len(bad)}
            out.append(Claim("zw2016.sec5.5.y3.inverse_p", SOURCE + ".5",
                             "(our finding) y3 = 1/p on A12: the solution over x2 is (x2, 1/p)", None, ours, ok,
                             "python -m p3p.papers zw-criteria --only zw2016.sec5.5.y3"))
    if want("zw2016.sec5.6"):
        rng = random.Random(f"sec5.6:{seed}")
        pts = [pt for pt in (_branch13_point(rng) for _ in range(3 * n)) if pt is not None][:n]
        checks = [_sec56_check(pt) for pt in pts]
        for k, (cid, text) in enumerate((("zw2016.sec5.6.factor", "f13 = (rx − p)(c1x² + c2x + c3), c1 = a13,1/r, "
                                          "c2 = (a13,2 r + p a13,1)/r², c3 = −a13,4/p"),
                                         ("zw2016.sec5.6.g13", "g13(x2, y3) = 0 where h13(x2, y3) = 0, x2 a root of f̃13"))):
            bad = [pt for pt, c in zip(pts, checks) if not c[k]]
            ours = {"verdict": "wrong" if bad else "sound", "points": len(pts), "points_where_it_holds": len(pts) - len(bad)}
            if bad:
                ours["counterexample"] = dict(zip("abpqr", map(str, bad[0])))
            out.append(Claim(cid, SOURCE + ".6", text, "as printed", ours, not bad, f"python -m p3p.papers zw-criteria --only {cid}"))
    for name, (params, quoted) in EX513.items():
        pt = Params.of(params).as_tuple()
        Q = _q12(pt)
        gy = fmpq_poly([Q["C"], -pt[1] * pt[2] * pt[4] ** 2, pt[1] * pt[4] ** 2])  # g̃12 at the point
        ours_all = {"x1": str(Q["x1"]), "C": str(Q["C"]), "x2": str(Q["x2"]), "y3": str(Q["y3"]),
                    "D": [str(v) for v in _gdl(gy, _ONE)], "F": [str(v) for v in _gdl(gy, _X)]}
        for key, val in quoted.items():
            cid = f"zw2016.ex5.13.{name}.{key}"
            if not want(cid):
                continue
            out.append(Claim(cid, "Zhou & Wang 2016, Example 5.13", f"at {name} = {params}: {key} = {val} as quoted",
                             val, ours_all[key], ours_all[key] == val, "p3p classify " + " ".join(map(str, params))))
    return out


# ---------------------------------------------------------------- the same slice in Gao et al. 2003 (Theorem 3, p = r = 0)

def gao_cross_claims(n: int = 100, seed: int = 2016, only: str | None = None) -> list[Claim]:
    """Zhou & Wang's Theorems 5.3 and 5.4 beside Gao et al.'s Theorem 3, which treats the same
    slice p = r = 0: 5.3 (a = b + 1) against Gao's 2.3 (a − b − 1 = 0, q > 0, q²a < 4), 5.4
    (Res(f₁₁, g̃₁₁) = 0, Gao's Δ₂ = 0) against Gao's 2.6 and 2.7. Each claim: "both say one
    solution at the same points"; where they differ, the oracle's count says who is right."""
    from p3p.papers.gao_printed_criteria import printed_criteria, quantities

    gao = {s.id: s for s in printed_criteria()}
    out = []
    pairs = [
        ("zw2016.thm5.3.vs.gao2003.thm3.2.3", ["thm5.3"], lambda Q: Q["q"] > 0 and (Q["b"] + 1) * Q["q"] ** 2 < 4,
         ["gao2003.thm3.2.3"], "Theorem 5.3 (a = b + 1: q > 0, (b + 1)q² < 4) and Gao's Theorem 3, 2.3"),
        ("zw2016.thm5.4.vs.gao2003.thm3.2.6-7", ["thm5.4.1", "thm5.4.2"],
         lambda Q: Q["a-b+1"] != 0 and Q["x2"] > 0 and Q["g(x2)"] > 0, ["gao2003.thm3.2.6", "gao2003.thm3.2.7"],
         "Theorem 5.4 (Res(f11, g̃11) = 0, Gao's Δ2 = 0) and Gao's Theorem 3, 2.6 and 2.7"),
    ]
    for cid, domains, zw_says, gao_ids, text in pairs:
        if only is not None and not (cid.startswith(only) or only.startswith(cid)):
            continue
        pts = [pq for d in domains for pq in sample(d, n, seed)]
        differ = []
        for pt, Q in pts:
            g = any(gao[i].holds(quantities("thm3", pt)) for i in gao_ids)
            if g != zw_says(Q):
                differ.append((pt, Q, g))
        ours = {"verdict": "wrong" if differ else "sound", "points": len(pts), "points_where_it_holds": len(pts) - len(differ)}
        if differ:
            pt, Q, g = min(differ, key=lambda c: _height(c[0]))
            ours["counterexample"] = {**_fmt_point(pt, Q), "gao_says_one": g, "zw_says_one": not g}
            ours["right"] = "Zhou & Wang" if (Q["count"] == 1) != g else "Gao et al."
        out.append(Claim(cid, SOURCE + " and Gao et al. 2003, Theorem 3",
                         f"{text} say one solution at the same points", None, ours, not differ,
                         "p3p classify " + " ".join(map(str, min(differ, key=lambda c: _height(c[0]))[0])) if differ
                         else f"python -m p3p.papers zw-criteria --only {cid}"))
    return out
