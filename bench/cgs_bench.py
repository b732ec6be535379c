"""Speed of the exact CGS classification (bar: median <= 300 us per main-branch point).

    python bench/cgs_bench.py [--n 2000] [--json]

Random main-branch points (a, b in (0, 3], p, q, r in [-2, 2], small denominators, drawn
before timing); each is classified by ``p3p.exact.cgs.cgs_count`` (branch location,
specialisation, Proposition 3.7 with its sign lists) and, side by side in the same run,
by the exact oracle.
"""

from __future__ import annotations

import json
import time

import numpy as np

from report import main_branch_bench_arguments, publish, table

from p3p.exact import cgs
from p3p.exact.oracle import count_physical_solutions


def main() -> None:
    args, pts = main_branch_bench_arguments(__doc__.split("\n")[0], 2000)
    times_cgs, times_oracle, agree = [], [], 0
    for pt in pts:
        t0 = time.perf_counter()
        c = cgs.cgs_count(pt).count
        t1 = time.perf_counter()
        o = count_physical_solutions(pt).count
        t2 = time.perf_counter()
        times_cgs.append(t1 - t0)
        times_oracle.append(t2 - t1)
        agree += c == o
    out = {
        "points": len(pts),
        "cgs_median_us": float(np.median(times_cgs) * 1e6),
        "cgs_p99_us": float(np.percentile(times_cgs, 99) * 1e6),
        "oracle_median_us": float(np.median(times_oracle) * 1e6),
        "agree_with_oracle": agree,
    }
    if args.json:
        print(json.dumps(out))
        return
    body = (
        f"{len(pts)} random main-branch points (Zhou–Wang branch 8; a, b in (0, 3], p, q, r in [−2, 2], "
        "denominators 100), classified by `p3p.exact.cgs.cgs_count` (branch location, specialisation of the "
        "branch basis, Proposition 3.7 from four revised sign lists) and by the oracle on the same points in "
        "the same run.\n\n"
        + table(
            ["", "median", "p99"],
            [
                ["`cgs_count`", f"{out['cgs_median_us']:.0f} µs", f"{out['cgs_p99_us']:.0f} µs"],
                ["`count_physical_solutions`", f"{out['oracle_median_us']:.0f} µs", "—"],
            ],
        )
        + f"\n\nAgreement with the oracle: {agree}/{len(pts)}."
    )
    publish("cgs_bench", "CGS classification", body, args.write_docs)


if __name__ == "__main__":
    main()
