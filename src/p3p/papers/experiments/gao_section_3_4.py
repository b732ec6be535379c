"""Gao et al. 2003, Section 3.4 (a = b = 1, r = q), statement by statement: the two
component statements about (16) and (17) and the four region statements, each checked
against exact counts on its own sample — random rational (q, p) and rational points of
the equality strata (p = 1, p = (4+q²)/4, p = 3 − 4/q², q = 1).

Verdicts: ``correct`` (the count it states holds at every sampled point where its
hypothesis holds), ``wrong`` (a sampled point where it holds has another count; a
rational counterexample is given) or ``incomplete`` (a sampled point has the statement's
count but no statement of its group covers it).

Component counts are exact: for (16), the distinct positive roots x of
f₁ = x² − qx + p − 1 (y = 1); for (17), those of g₁ = (q² − 1)x² − (q + qp)x + 1 + p
with y = qx − 1 > 0 (the paper prints y − qx − 1; substituting y = qx − 1 into the
system (15) leaves exactly g₁, so that is the component); roots in Q(√D) are compared
exactly.
"""

from __future__ import annotations

import random
from fractions import Fraction as F
from typing import Callable, Optional

from p3p.exact import count_physical_solutions
from p3p.papers.claims import Claim, verdict

SOURCE = "Gao et al. 2003, Section 3.4"


def lt_sqrt(q: F, n: int) -> bool:
    """q < √n."""
    return q < 0 or q * q < n


def gt_sqrt(q: F, n: int) -> bool:
    """q > √n."""
    return q > 0 and q * q > n


def ge_sqrt(q: F, n: int) -> bool:
    """q ≥ √n."""
    return q > 0 and q * q >= n


def gt_neg_sqrt(q: F, n: int) -> bool:
    """q > −√n."""
    return q > 0 or q * q < n


def paper_count(p: F, q: F) -> Optional[int]:
    """The count Section 3.4 assigns to (p, q) with a = b = 1, r = q; None outside the
    paper's reality conditions."""
    if not (-2 < p < 2 and -2 < q < 2 and q * q - 2 < p):
        return None
    L1 = (4 + q * q) / 4
    L3 = 3 - 4 / (q * q) if q != 0 else None
    four = 1 < q < 2 and 1 < p < L1 and L3 is not None and p > L3
    three = (1 < q and lt_sqrt(q, 2) and L3 is not None and L3 < p <= 1) or (1 < q < 2 and p == L1)
    two = ((0 < q <= 1) and 1 < p < L1) or (1 < q < 2 and L1 < p < 2) or (
        gt_sqrt(q, 2) and q < 2 and L3 is not None and 1 < p <= L3 and p > q * q - 2
    )
    one = (
        ((gt_neg_sqrt(q, 3) and q < 1) or (ge_sqrt(q, 2) and lt_sqrt(q, 3))) and q * q - 2 < p < 1
        or (1 < q and lt_sqrt(q, 2) and L3 is not None and q * q - 2 < p <= L3)
        or ((0 < q <= 1) or (ge_sqrt(q, 2) and lt_sqrt(q, 3))) and p == 1
        or (0 < q <= 1 and p == L1)
    )
    held = [n for n, c in ((4, four), (3, three), (2, two), (1, one)) if c]
    if len(held) > 1:
        return -len(held)  # the statements overlap here (never seen on the grids used)
    return held[0] if held else 0


def _sign(u: F, v: F, D: F) -> int:
    """The sign of u + v·√D (D >= 0)."""
    if v == 0 or D == 0:
        return (u > 0) - (u < 0)
    su, sv = (u > 0) - (u < 0), (v > 0) - (v < 0)
    if su == 0 or su == sv:
        return sv
    c = u * u - v * v * D  # u and v of opposite signs: compare |u| and |v|√D
    return su if c > 0 else (0 if c == 0 else sv)


def positive_roots(a: F, b: F, c: F, keep: Callable[[F, F, F], bool] = lambda u, v, D: True) -> int:
    """Distinct roots x = u + v√D > 0 of a x² + b x + c (a ≠ 0 or b ≠ 0) with keep(u, v, D)."""
    if a == 0:
        if b == 0:
            return 0
        x = -c / b
        return int(x > 0 and keep(x, F(0), F(0)))
    D = b * b - 4 * a * c
    if D < 0:
        return 0
    u, v = -b / (2 * a), 1 / (2 * a)
    roots = [(u, F(0), F(0))] if D == 0 else [(u, v, D), (u, -v, D)]
    return sum(1 for (uu, vv, DD) in roots if _sign(uu, vv, DD) > 0 and keep(uu, vv, DD))


def count_16(p: F, q: F) -> int:
    return positive_roots(F(1), -q, p - 1)


def count_17(p: F, q: F) -> int:
    # y = q x − 1 > 0 at x = u + v√D: q u − 1 + q v √D > 0
    return positive_roots(q * q - 1, -(q + q * p), 1 + p, lambda u, v, D: _sign(q * u - 1, q * v, D) > 0)


# The statements as printed (Section 3.4). "(1/2)p = (4+q²)/4" in the OCR of the first
# one is read p = (4+q²)/4, the only reading consistent with its neighbour.
def eq16_one(p, q):
    return q > 0 and (p == (4 + q * q) / 4 or p < 1)


def eq16_two(p, q):
    return q > 0 and 1 < p < (4 + q * q) / 4


def eq17_two(p, q):
    return q > 1 and p > 3 - 4 / (q * q)


def _reality(p, q) -> bool:
    return -2 < p < 2 and -2 < q < 2 and q * q - 2 < p


def _samples(n: int, seed: int) -> list[tuple[F, F]]:
    """(p, q): random rationals with denominators up to 64, and points of the strata."""
    rng = random.Random(seed)
    pts = []
    while len(pts) < n:
        d = rng.choice([8, 16, 32, 64, 60, 48])
        q = F(rng.randint(-2 * d + 1, 2 * d - 1), d)
        kind = rng.randrange(6)
        if kind == 0:
            p = F(1)
        elif kind == 1:
            p = (4 + q * q) / 4
        elif kind == 2 and q != 0:
            p = 3 - 4 / (q * q)
        elif kind == 3:
            q, p = F(1), F(rng.randint(-2 * d + 1, 2 * d - 1), d)
        else:
            p = F(rng.randint(-2 * d + 1, 2 * d - 1), d)
        if _reality(p, q):
            pts.append((p, q))
    return pts


def _exact(p: F, q: F) -> int:
    c = count_physical_solutions((1, 1, p, q, q)).count
    return -1 if c is None else c


def run(n: int = 2000, seed: int = 34) -> tuple[list[Claim], dict]:
    pts = _samples(n, seed)
    exact = [((p, q), _exact(p, q)) for p, q in pts]
    c16 = [((p, q), count_16(p, q)) for p, q in pts]
    c17 = [((p, q), count_17(p, q)) for p, q in pts]
    claims, detail = [], {}

    def add(cid, statement, stated, holds, counts, covered, paper_text):
        found, ce = verdict(holds, counts, stated, covered)
        ours = {"verdict": found, "points_where_it_holds": sum(holds), "counts_seen": sorted({c for h, (_, c) in zip(holds, counts) if h})}
        if ce is not None:
            (p, q), c = ce
            ours["counterexample"] = {"p": str(p), "q": str(q), "count": c}
        claims.append(Claim(cid, SOURCE, statement, paper_text, ours, found == "correct",
                            f"p3p reproduce --only {cid}" if ce is None else f"p3p classify 1 1 {ce[0][0]} {ce[0][1]} {ce[0][1]}"))
        detail[cid] = ours

    h1 = [eq16_one(p, q) for p, q in pts]
    h2 = [eq16_two(p, q) for p, q in pts]
    cov16 = [a or b for a, b in zip(h1, h2)]
    add("gao2003.eq16.one", "(16) has one positive solution iff q > 0 and (p = (4+q²)/4 or p < 1)", 1, h1, c16, cov16, "1")
    add("gao2003.eq16.two", "(16) has two positive solutions iff q > 0 and (4+q²)/4 > p > 1", 2, h2, c16, cov16, "2")
    both = [detail["gao2003.eq16.one"], detail["gao2003.eq16.two"]]
    worst = next((d for v in ("wrong", "incomplete") for d in both if d["verdict"] == v), both[0])
    claims.append(Claim("gao2003.eq16", SOURCE, "(16): both statements together (one and two positive solutions)", "1 or 2",
                        worst, worst["verdict"] == "correct", "p3p reproduce --only gao2003.eq16"))
    h17 = [eq17_two(p, q) for p, q in pts]
    add("gao2003.eq17", "(17) has two positive solutions iff q > 1 and p > 3 − 4/q², otherwise none", 2, h17, c17, h17, "2")
    none17 = [not h for h in h17]
    otherwise = "correct" if all(c == 0 for h, (_, c) in zip(none17, c17) if h) else "wrong"
    if otherwise == "wrong":
        (p, q), c = next(x for h, x in zip(none17, c17) if h and x[1] != 0)
        claims[-1] = Claim("gao2003.eq17", SOURCE, claims[-1].statement, "2, otherwise 0",
                           {**claims[-1].ours, "verdict": "wrong", "otherwise_counterexample": {"p": str(p), "q": str(q), "count": c}},
                           False, f"p3p classify 1 1 {p} {q} {q}")
    pc = [paper_count(p, q) for p, q in pts]
    covered = [x not in (0, None) for x in pc]
    for name, k in (("four", 4), ("three", 3), ("two", 2), ("one", 1)):
        holds = [x == k for x in pc]
        add(f"gao2003.sec3.4.{name}", f"point P has {k} solution{'s' if k > 1 else ''} iff the region statement {name} of Section 3.4 holds",
            k, holds, exact, covered, str(k))
    return claims, detail
