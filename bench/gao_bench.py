"""Gao et al.'s route (p3p.exact.gao) against the oracle: agreement everywhere, speed on the main component.

    python bench/gao_bench.py [--n 2000] [--random 20000] [--strata 500] [--json] [--write-docs]

Speed (bar: ``classify(method="gao")`` median ≤ 1.5× the oracle's): random main-component
points (C₁; a, b in (0, 3], p, q, r in [−2, 2], denominators 100, drawn before timing),
each classified by ``p3p.classify`` with ``method="gao"``, ``"cgs"`` and ``"oracle"`` in
turn, side by side in one run. Agreement: the count and multiplicities of
``gao.gao_count`` against the oracle on ``--random`` random rational points and on
``--strata`` exact points of each lower-dimensional branch of the decomposition (every
set of ours but the main one, from the CGS samplers; the branch without rational points
is reported as such), plus points with a solution on an axis (x = 0 or y = 0) and the
degenerate families of the test suite.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from pathlib import Path

import numpy as np
from flint import fmpq

from report import add_docs_argument, main_branch_points, publish, table

import p3p
from p3p.exact import cgs, gao
from p3p.exact.oracle import count_physical_solutions
from p3p.exact.system import Params


def _agree(pt) -> bool | None:
    prm = Params.unchecked(*pt)
    if cgs.locate(prm) == cgs.OUTSIDE_S:
        return None
    got, res = gao.gao_count(prm), count_physical_solutions(prm)
    return got.count == res.count and got.multiplicities == sorted(res.multiplicities, reverse=True)


def _axis_point(rng: random.Random, axis: int):
    s = fmpq(rng.randint(1, 40), rng.randint(1, 20))
    o = [fmpq(rng.randint(1, 60), rng.randint(1, 20))] + [fmpq(rng.randint(-40, 40), rng.randint(1, 20)) for _ in range(2)]
    return (s * s, o[0], o[1], (1 - o[0]) / s + s, o[2]) if axis == 0 else (o[0], s * s, (1 - o[0]) / s + s, o[1], o[2])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=2000, help="timed main-component points")
    ap.add_argument("--random", type=int, default=20000, help="random points checked against the oracle")
    ap.add_argument("--strata", type=int, default=500, help="points per lower-dimensional branch")
    ap.add_argument("--json", action="store_true")
    add_docs_argument(ap)
    args = ap.parse_args()

    pts = [pt for pt in main_branch_points(2 * args.n) if gao.component_of(pt).component == 1][: args.n]
    times = {m: [] for m in ("gao", "cgs", "oracle")}
    counts_equal = 0
    for pt in pts:
        got = {}
        for m in times:
            t0 = time.perf_counter()
            got[m] = p3p.classify(pt, method=m).count
            times[m].append(time.perf_counter() - t0)
        counts_equal += got["gao"] == got["oracle"] == got["cgs"]
    med = {m: float(np.median(v) * 1e6) for m, v in times.items()}

    agreement: dict[str, list[int]] = {}
    prng = random.Random(11)
    ok = total = 0
    for _ in range(args.random):
        pt = tuple(fmpq(prng.randint(1, 300), prng.randint(1, 100)) for _ in range(2)) + tuple(
            fmpq(prng.randint(-200, 200), prng.randint(1, 100)) for _ in range(3))
        a = _agree(pt)
        if a is not None:
            ok, total = ok + a, total + 1
    agreement["random"] = [ok, total]
    for br in cgs.branches():
        if not br.E:
            continue
        ok = total = 0
        for _ in range(args.strata):
            pt = cgs.sample_branch(br, prng)
            if pt is None:
                break
            a = _agree(pt)
            ok, total = ok + bool(a), total + 1
        agreement[f"branch {br.index} (Zhou–Wang {br.zhou_wang})"] = [ok, total]
    for axis, name in ((0, "a solution with y = 0"), (1, "a solution with x = 0")):
        res = [_agree(_axis_point(prng, axis)) for _ in range(args.strata)]
        agreement[name] = [sum(bool(r) for r in res), sum(r is not None for r in res)]
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    import families

    nrng = np.random.default_rng(3)
    for fam in families.FAMILIES:
        res = [_agree(fam(nrng).as_tuple()) for _ in range(max(args.strata // 5, 1))]
        agreement[f"family {fam.__name__}"] = [sum(bool(r) for r in res), sum(r is not None for r in res)]

    out = {
        "points": len(pts),
        "gao_median_us": med["gao"],
        "cgs_median_us": med["cgs"],
        "oracle_median_us": med["oracle"],
        "gao_over_oracle": med["gao"] / med["oracle"],
        "counts_equal": counts_equal,
        "agreement": agreement,
        "disagreements": sum(t - o for o, t in agreement.values()),
    }
    if args.json:
        print(json.dumps(out))
        return
    body = (
        f"{len(pts)} random main-component points (C₁; a, b in (0, 3], p, q, r in [−2, 2], denominators 100), "
        "each classified by `p3p.classify` with every method in turn, in one run:\n\n"
        + table(["method", "median", "× oracle"],
                [[f"`{m}`", f"{med[m]:.0f} µs", f"{med[m] / med['oracle']:.2f}"] for m in ("gao", "cgs", "oracle")])
        + f"\n\nCounts equal across the three methods: {counts_equal}/{len(pts)}.\n\n"
        "Count and multiplicities of `gao.gao_count` against the oracle:\n\n"
        + table(["points", "agree / checked"], [[k, f"{o}/{t}"] for k, (o, t) in agreement.items()])
        + "\n\nBranch 2 (Zhou–Wang 2) has no rational point (3p² = q², q ≠ 0), so no sample."
    )
    publish("gao_bench", "Gao et al.'s route", body, args.write_docs)


if __name__ == "__main__":
    main()
