"""Gao et al. 2003, Section 4: the CASSC algorithm's float rules against the exact truth.

``python -m p3p.papers cassc [--n N]``. Samples: N random parameter sets as the paper
draws them (floats, a, b ∈ (1/10, 10), p, q, r ∈ (−2, 2)), and N/10 exact points of every
lower-dimensional branch of the decomposition (the degenerate components, in the same
box). On each, ``p3p.papers.cassc.solve(..., stability="paper")`` (S1–S5 as printed) is compared
with the exact truth: the component (``p3p.exact.gao.component_of``), the count and the
physical solutions (the oracle's). Also Gao's three sets S1, S2, S3, stable or critical in
both modes, with the certified margin.
"""

from __future__ import annotations

import random

import numpy as np
from flint import fmpq

from p3p.papers import cassc
from p3p.exact import cgs, count_physical_solutions, gao
from p3p.exact.system import Params
from p3p.papers.claims import Claim
from p3p.papers.experiments.fig3 import S_SETS

SOURCE = "Gao et al. 2003, Section 4"


def _in_box(rng: random.Random, name: str) -> fmpq:
    if name in "ab":
        return fmpq(rng.randint(1, 100), 10)
    return fmpq(rng.randint(-19, 19), 10)


def _truth(prm: Params):
    res = count_physical_solutions(prm)
    return res.count, sorted((s.approx() for s in res.solutions), key=lambda s: -s[0])


def _same_solutions(selected, true) -> bool:
    if len(selected) != len(true):
        return False
    left = list(true)
    for x, y in selected:
        hit = next((t for t in left if abs(t[0] - x) <= 1e-6 * max(1, abs(x)) and abs(t[1] - y) <= 1e-6 * max(1, abs(y))), None)
        if hit is None:
            return False
        left.remove(hit)
    return True


def compare(pt) -> dict:
    """The paper's run and the truth at one point."""
    prm = Params.unchecked(*pt)
    paper = cassc.solve(prm, stability="paper")
    count, true = _truth(prm)
    comp = gao.component_of(prm)
    return {
        "point": [str(v) for v in pt], "approx": [float(v) for v in pt],
        "component": comp.component if comp else None, "paper_component": paper.component,
        "count": count, "paper_count": paper.count,
        "selection_right": _same_solutions(paper.solutions, true) if paper.count == count else False,
        "paper_stable": paper.stable,
    }


def _samples(n: int, seed: int) -> dict[str, list]:
    rng = np.random.default_rng(seed)
    out: dict[str, list] = {"random": []}
    while len(out["random"]) < n:
        v = np.concatenate([rng.uniform(0.1, 10, 2), rng.uniform(-2, 2, 3)])
        pt = Params.of(tuple(float(x) for x in v)).as_tuple()  # the float values, exactly
        if cgs.locate(Params.unchecked(*pt)) != cgs.OUTSIDE_S:
            out["random"].append(pt)
    prng = random.Random(seed)
    for br in cgs.branches():
        if not br.E:
            continue
        pts, misses, want = [], 0, max(1, n // 10)
        while len(pts) < want and misses < 5 + want:  # a branch without rational points gives up
            pt = cgs.sample_branch(br, prng, draw=_in_box)
            try:
                pts.append(Params.of(pt).as_tuple()) if pt is not None else None
            except ValueError:
                pt = None
            misses += pt is None
        out[f"branch {br.index} (Zhou–Wang {br.zhou_wang})"] = pts
    return out


def _stability_claims() -> list[Claim]:
    out = []
    for name, expected in (("S1", False), ("S2", False), ("S3", True)):
        v = S_SETS[name]
        paper, certified = cassc.solve(v, stability="paper"), cassc.solve(v)
        ours = {"paper_mode": {"stable": paper.stable, "min_phi": paper.margin, "digits": paper.digits,
                               "component": paper.component, "count": paper.count},
                "certified": {"stable": certified.stable, "margin": str(certified.margin), "digits": certified.digits,
                              "component": certified.component, "count": certified.count}}
        out.append(Claim(f"gao2003.{name}.{'stable' if expected else 'critical'}", SOURCE,
                         f"{name} = {v} is {'stable' if expected else 'critical'}",
                         "stable" if expected else "critical", ours,
                         paper.stable == expected and certified.stable == expected,
                         f"python -c \"from p3p.papers import cassc; print(cassc.solve({v}))\""))
    return out


def run(n: int = 2000, seed: int = 2003) -> tuple[list[Claim], dict]:
    rows = {kind: [compare(pt) for pt in pts] for kind, pts in _samples(n, seed).items()}
    detail, claims = {}, []
    totals = {"component": 0, "count": 0, "selection": 0, "points": 0}
    examples: dict[str, dict] = {}
    for kind, rs in rows.items():
        wc = [r for r in rs if r["paper_component"] != r["component"]]
        wn = [r for r in rs if r["paper_count"] != r["count"]]
        ws = [r for r in rs if r["paper_count"] == r["count"] and not r["selection_right"]]
        detail[kind] = {"points": len(rs), "wrong_component": len(wc), "wrong_count": len(wn), "wrong_selection": len(ws)}
        totals["points"] += len(rs)
        for key, bad in (("component", wc), ("count", wn), ("selection", ws)):
            totals[key] += len(bad)
            if bad and key not in examples:
                examples[key] = {"where": kind, **bad[0]}
    statements = {
        "component": "S1's float thresholds (10⁻⁴m, 10⁻²m) pick the component that provides the solutions",
        "count": "S2 on the component S1 picks gives the number of physical solutions",
        "selection": "S4 at M digits and S5's selection return the physical solutions (where the count is right)",
    }
    for key, text in statements.items():
        ours = {"wrong": totals[key], "points": totals["points"], "per_sample": {k: v[f"wrong_{key}"] for k, v in detail.items()}}
        if key in examples:
            ours["example"] = examples[key]
        claims.append(Claim(f"gao2003.cassc.{'S1' if key == 'component' else 'S2' if key == 'count' else 'S5'}", SOURCE, text,
                            "always", ours, totals[key] == 0, f"python -m p3p.papers cassc --n {n}"))
    claims += _stability_claims()
    return claims, detail
