"""Gao et al. 2003, Section 3.4 and Section 4, what the statement-by-statement checks leave:
the system (15) and the components (16), (17) as printed, (16)'s complete statement,
Table 2 regenerated, Fig. 2's remarks on likelihood, and the residual claim judged on
CASSC's own solutions of random parameter sets.

Every polynomial is compared exactly (python-flint, in Q[x, y, t, p, q]); counts are the
oracle's. The printed texts are quoted as the OCR reads them; each difference is classed
as a misprint of the paper, damage by the text extraction, or ambiguous, with the
evidence that decides it (docs/errata.md).
"""

from __future__ import annotations

import random
from collections import Counter
from fractions import Fraction as F

import numpy as np
from flint import fmpq_mpoly_ctx

from p3p.exact import count_physical_solutions
from p3p.papers.claims import Claim
from p3p.papers.experiments.gao_section_3_4 import count_16, count_17, paper_count

SOURCE = "Gao et al. 2003, Section 3.4"
_R = fmpq_mpoly_ctx.get(("x", "y", "t", "p", "q"), "lex")


def _substitute_y(poly, y_of_x):
    """poly(x, y_of_x, t, p, q)."""
    x, y, t, p, q = _R.gens()
    out = 0 * poly
    for exps, c in zip(poly.monoms(), poly.coeffs()):
        out += c * x ** exps[0] * y_of_x ** exps[1] * t ** exps[2] * p ** exps[3] * q ** exps[4]
    return out


def _system_claims() -> list[Claim]:
    """(15) and (17) as printed against the P3P system at a = b = 1, r = q."""
    x, y, t, p, q = _R.gens()
    p1 = -x * x - p * y + q * x * y + 1  # (1−a)y² − ax² − py + arxy + 1 at a = 1, r = q
    p2 = -y * y - q * x + q * x * y + 1  # (1−b)x² − by² − qx + brxy + 1 at b = 1, r = q
    f_printed = -x * x - p * y + q * x * y + 1
    g_printed = -y * y - q * x + p * x * y + 1  # OCR: "g = −y² − qx + pxy + 1"
    f1 = x * x - q * x + p - 1  # (16)'s first member, with y = 1
    one = 0 * x + 1

    def has_16(*system) -> bool:  # (16) is a component iff each member vanishes on {f1 = 0, y = 1}
        return all(_substitute_y(h, one) in (0 * f1, f1, -f1) for h in system)

    ours15 = {"f as printed is p1": f_printed == p1, "g as printed − p2": str(g_printed - p2),
              "(16) a component of (15) as printed": has_16(f_printed, g_printed),
              "(16) a component of (15) with qxy": has_16(p1, p2),
              "as it must read": "g = −y² − qx + qxy + 1",
              "class": "ambiguous: one letter (p for q), which an extraction misreads as easily as a typesetter sets it; "
                       "the paper's own (16) and (17) are components only of the system with qxy"}
    claims = [Claim("gao2003.eq15", SOURCE, "(15): with a = b = 1, r = q the system is f = −x² − py + qxy + 1, "
                    "g = −y² − qx + pxy + 1", "f = −x² − py + qxy + 1, g = −y² − qx + pxy + 1", ours15,
                    g_printed == p2, "p3p reproduce --only gao2003.eq15")]
    g1 = (q * q - 1) * x * x - (q + q * p) * x + 1 + p
    printed_r1 = (q * q - 1) * t * t + (q * q - q * q * p - 2) * t + (q * q - 1)
    printed_r2 = ((q - 1) ** 2 * (q + 1) ** 2) * t * t - q * (1 + p) * (q * q * p - 2 * q * q + 3) * t + (q - 1) * (q + 1) * (1 + p)
    minus, plus = q * x - 1, q * x + 1
    ours17 = {
        "p1 on y = qx − 1 is g1": _substitute_y(p1, minus) == g1,
        "p1 on y = qx + 1 is ±g1": _substitute_y(p1, plus) in (g1, -g1),
        "printed R1 = resultant(g1, qx − 1 − t)": g1.resultant(minus - t, "x") == printed_r1,
        "printed R1 = resultant(g1, qx + 1 − t)": g1.resultant(plus - t, "x") == printed_r1,
        "printed R2 = resultant(g1, x(qx − 1) − t)": g1.resultant(x * minus - t, "x") == printed_r2,
        "printed R2 = resultant(g1, x(qx + 1) − t)": g1.resultant(x * plus - t, "x") == printed_r2,
        "as it must read": "g2 = y − qx + 1 (y = qx − 1), and g = qx − 1 in (18)",
        "class": "misprint of the paper: '+1' for '−1' twice (in g2 and in 'Let g = qx + 1'), while the paper's own R1 "
                 "and R2 are the resultants with y = qx − 1",
    }
    claims.append(Claim("gao2003.eq17.component", SOURCE, "(17)'s second member is g2 = y − qx − 1, and (18) takes "
                        "g = qx + 1 for the sign of y", "y = qx + 1", ours17, ours17["p1 on y = qx + 1 is ±g1"],
                        "p3p reproduce --only gao2003.eq17.component"))
    return claims


def one_positive_16(p: F, q: F) -> bool:
    """(16) has exactly one positive solution (derived: f1 = x² − qx + p − 1 has roots of
    product p − 1 and sum q): p < 1, or q > 0 with p = 1 (roots 0, q) or p = (4+q²)/4 (a
    double root q/2)."""
    return p < 1 or (q > 0 and (p == 1 or p == (4 + q * q) / 4))


def _eq16_claim(n: int, seed: int) -> Claim:
    rng = random.Random(seed)
    pts = [(F(0), F(-1)), (F(1, 2), F(0))]
    while len(pts) < n:
        d = rng.choice((8, 24, 60))
        q = F(rng.randint(-2 * d + 1, 2 * d - 1), d)
        p = rng.choice((F(1), (4 + q * q) / 4, F(rng.randint(-2 * d + 1, 2 * d - 1), d)))
        if -2 < p < 2 and q * q - 2 < p:
            pts.append((p, q))
    earlier = [pt for pt in pts if count_16(*pt) == 1 and not (pt[1] > 0 and (pt[0] == (4 + pt[1] ** 2) / 4 or pt[0] <= 1))]
    bad = [pt for pt in pts if one_positive_16(*pt) != (count_16(*pt) == 1)]
    ours = {"verdict": "sound and complete" if not bad else "wrong", "points": len(pts),
            "points_with_one": sum(count_16(*pt) == 1 for pt in pts),
            "missed by 'q > 0 and (p = (4+q²)/4 or p ≤ 1)'": len(earlier),
            "missed, e.g.": [{"p": str(p), "q": str(q)} for p, q in earlier[:2]]}
    if bad:
        ours["counterexample"] = {"p": str(bad[0][0]), "q": str(bad[0][1]), "count": count_16(*bad[0])}
    return Claim("gao2003.eq16.one.complete", SOURCE,
                 "(16) has one positive solution iff p < 1, or q > 0 and (p = 1 or p = (4+q²)/4) (our complete statement; "
                 "printed: q > 0 and ((1/2)p = (4+q²)/4 or p < 1))", "q > 0 and (p = (4+q²)/4 or p < 1)", ours, not bad,
                 "p3p reproduce --only gao2003.eq16.one.complete")


# Table 2 as printed: the component(s) supplying each region of Fig. 2.
TABLE_2 = {"1": "(16)", "2a": "(17)", "2b": "(17)", "2c": "(16)", "3": "(16) and (17)", "4": "(16) and (17)"}
# The regions as Section 3.4's statements delimit them (its alternatives, in printed order).
# Fig. 2's labels are not in the text, so the three regions of two solutions are compared
# with 2a, 2b, 2c as a set.
REGIONS = {
    "1": lambda p, q: paper_count(p, q) == 1,
    "2 (0 < q ≤ 1, 1 < p < L1)": lambda p, q: 0 < q <= 1 and 1 < p < (4 + q * q) / 4,
    "2 (1 < q < 2, L1 < p < 2)": lambda p, q: 1 < q < 2 and (4 + q * q) / 4 < p < 2,
    "2 (√2 < q < 2, 1 < p ≤ L3)": lambda p, q: q * q > 2 and 0 < q < 2 and 1 < p <= 3 - 4 / (q * q) and p > q * q - 2,
    "3": lambda p, q: paper_count(p, q) == 3,
    "4": lambda p, q: paper_count(p, q) == 4,
}


def table_2(n: int, seed: int) -> dict[str, Counter]:
    """Per region of REGIONS: how often each set of components supplies the solutions, on n
    random rational (q, p)."""
    rng = random.Random(seed)
    sources: dict[str, Counter] = {k: Counter() for k in REGIONS}
    for _ in range(n):
        p, q = F(rng.randint(-479, 479), 240), F(rng.randint(-479, 479), 240)
        for name, inside in REGIONS.items():
            if inside(p, q):
                a, b = count_16(p, q), count_17(p, q)
                sources[name][" and ".join(s for s, k in (("(16)", a), ("(17)", b)) if k) or "none"] += 1
    return sources


# A point inside each region of REGIONS (checked by region_labels), where its label is drawn.
_LABEL_AT = {"1": (F(-1, 2), F(0)), "2 (0 < q ≤ 1, 1 < p < L1)": (F(7, 10), F(21, 20)),
             "2 (1 < q < 2, L1 < p < 2)": (F(13, 10), F(19, 10)), "2 (√2 < q < 2, 1 < p ≤ L3)": (F(19, 10), F(7, 4)),
             "3": (F(6, 5), F(3, 4)), "4": (F(3, 2), F(3, 2))}


def region_labels() -> list[tuple[str, float, float, str]]:
    """(label, q, p, the components supplying its solutions there, exact) for each region of
    Fig. 2, at a point of the region (a ValueError if a point has left its region)."""
    out = []
    for name, (q, p) in _LABEL_AT.items():
        if not REGIONS[name](p, q):
            raise ValueError(f"the label point of region {name} is outside it")
        supply = " and ".join(s for s, k in (("(16)", count_16(p, q)), ("(17)", count_17(p, q))) if k)
        out.append((name.split(" ")[0], float(q), float(p), supply))
    return out


def _table_2_claim(n: int, seed: int) -> Claim:
    sources = table_2(n, seed)
    single = {k: (next(iter(v)) if len(v) == 1 else "mixed") for k, v in sources.items()}
    twos = sorted(v for k, v in single.items() if k.startswith("2"))
    agrees = (single["1"] == TABLE_2["1"] and single["3"] == TABLE_2["3"] and single["4"] == TABLE_2["4"]
              and twos == sorted(TABLE_2[k] for k in ("2a", "2b", "2c")))
    ours = {"regenerated": single, "points": {k: dict(v) for k, v in sources.items()}}
    return Claim("gao2003.table2", "Gao et al. 2003, Table 2",
                 "Table 2: the equation system(s) supplying the solutions of each region of Fig. 2 (the three regions of "
                 "two solutions compared as a set: the figure's labels are not in the text)", TABLE_2, ours, agrees,
                 "p3p reproduce --only gao2003.table2")


def likelihood_on_scenes(n: int, seed: int, fov_deg: float) -> dict:
    """Shares of 0 … 4 physical solutions (the oracle on each scene's exact parameters) on n random scenes."""
    from p3p.exact.margin import instance_point
    from p3p.scenes import random_scene

    rng = np.random.default_rng(seed)
    seen: Counter = Counter()
    for _ in range(n):
        sc = random_scene(rng, fov_deg=fov_deg)
        seen[count_physical_solutions(instance_point(sc.bearings, sc.points)[0]).count] += 1
    shares = {k: round(seen.get(k, 0) / n, 4) for k in range(5)}
    return {"fov_deg": fov_deg, "scenes": n, "shares": shares,
            "1 most likely, then 2, 3, 4": shares[1] > shares[2] > shares[3] > shares[4]}


def _residual_claim(n: int, seed: int) -> Claim:
    """CASSC as printed (float rules, S4 at M digits) on n random parameter sets drawn as the
    paper draws them, its solutions substituted into (ES) as the paper does."""
    from p3p.papers import cassc

    rng = np.random.default_rng(seed)
    worst, solved, tried = 0.0, 0, 0
    while solved < n and tried < 20 * n:
        tried += 1
        a, b, p, q, r = (float(v) for v in np.concatenate([rng.uniform(0.1, 10, 2), rng.uniform(-2, 2, 3)]))
        try:
            res = cassc.solve((a, b, p, q, r), stability="paper")
        except ValueError:  # outside the decomposition's parameter set
            continue
        solved += 1
        for x, y in res.solutions:
            e1 = (1 - a) * y * y - a * x * x - p * y + a * r * x * y + 1
            e2 = (1 - b) * x * x - b * y * y - q * x + b * r * x * y + 1
            worst = max(worst, abs(e1), abs(e2))
    return Claim("gao2003.residual.cassc", "Gao et al. 2003, Section 4",
                 "the maximal residual of CASSC's solutions substituted into (ES), over 100 random parameter sets, is "
                 "0.3e-10 (judged on CASSC itself, as the paper measured; gao2003.residual judges p3p.solve on random "
                 "scenes)", 3e-11, {"parameter_sets": solved, "max_ES_residual": float(f"{worst:.2e}")},
                 bool(worst <= 3e-11), "p3p reproduce --only gao2003.residual.cassc")


def run(n: int = 2000, scenes: int = 400, seed: int = 34) -> tuple[list[Claim], dict]:
    """The claims of this module: n points for (16) and Table 2, ``scenes`` random scenes per
    field of view for the likelihood remark, 100 parameter sets for the residual."""
    claims = _system_claims() + [_eq16_claim(n, seed), _table_2_claim(n, seed)]
    on_scenes = [likelihood_on_scenes(scenes, seed, fov) for fov in (60.0, 120.0)]
    claims.append(Claim("gao2003.fig2.likelihood.scenes", "Gao et al. 2003, Section 3.4 (Fig. 2)",
                        "the P3P problem most probably has one solution; two, three and four are less likely in that order "
                        "(judged on random scenes; gao2003.fig2.likelihood judges the slice)", "1 > 2 > 3 > 4", on_scenes,
                        all(s["1 most likely, then 2, 3, 4"] for s in on_scenes),
                        "p3p reproduce --only gao2003.fig2.likelihood.scenes"))
    claims.append(_residual_claim(100, seed))
    return claims, {c.id: c.ours for c in claims}
