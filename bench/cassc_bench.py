"""CASSC and the certified stability margin: speed beside the exact oracle (bars: each ≤ 10× its median).

    python bench/cassc_bench.py [--n 500] [--json] [--write-docs]

Random main-component points (a, b in (0, 3], p, q, r in [−2, 2], denominators 100, drawn
before timing), each run through, in turn and in one process: the oracle
(``count_physical_solutions``), ``stability_margin``, ``cassc.solve`` certified and
``cassc.solve`` as printed; medians, and the certified run's per-step medians beside the
paper's Maple figures (S2 0.011 s, S4 0.013 s on a 2 GHz PC in 2003).
"""

from __future__ import annotations

import json
import time

import numpy as np

from report import main_branch_bench_arguments, publish, table

from p3p.papers import cassc
from p3p.exact.margin import stability_margin
from p3p.exact.oracle import count_physical_solutions


def main() -> None:
    args, pts = main_branch_bench_arguments(__doc__.split("\n")[0], 500)
    runs = {
        "oracle": lambda pt: count_physical_solutions(pt),
        "stability_margin": stability_margin,
        "cassc certified": lambda pt: cassc.solve(pt),
        "cassc paper": lambda pt: cassc.solve(pt, stability="paper"),
    }
    for f in runs.values():  # warm the caches (data files, parsers)
        f(pts[0])
    times = {k: [] for k in runs}
    steps = {}
    for pt in pts:
        for name, f in runs.items():
            t0 = time.perf_counter()
            out = f(pt)
            times[name].append(time.perf_counter() - t0)
            if name == "cassc certified":
                for s in out.steps:
                    steps.setdefault(s.name, []).append(s.seconds)
    med = {k: float(np.median(v) * 1e6) for k, v in times.items()}
    step_med = {k: float(np.median(v) * 1e6) for k, v in steps.items()}
    out = {"points": len(pts), "median_us": med, "over_oracle": {k: v / med["oracle"] for k, v in med.items()},
           "certified_steps_median_us": step_med}
    if args.json:
        print(json.dumps(out))
        return
    body = (
        f"{len(pts)} random main-component points, each run through every row in turn, one process:\n\n"
        + table(["", "median", "× oracle"], [[f"`{k}`", f"{v:.0f} µs", f"{v / med['oracle']:.2f}"] for k, v in med.items()])
        + "\n\nCertified CASSC per step (median), beside the paper's Maple V figures (2 GHz PC, 2003):\n\n"
        + table(["step", "ours", "paper"], [[k, f"{v:.0f} µs", {"S2": "11 ms", "S4": "13 ms"}.get(k, "≈ 0")] for k, v in step_med.items()])
    )
    publish("cassc_bench", "CASSC and the certified margin", body, args.write_docs)


if __name__ == "__main__":
    main()
