"""How often does a camera see 0, 1, 2, 3 or 4 P3P poses? Certified sweeps for the README.

    python bench/sweep_report.py --write-docs      # 10^8 samples at 60° and 120° (~2 min on 2 cores)
    python bench/sweep_report.py --n 1000000 --family-n 10000 --fov-n 100000

1. Random scenes (p3p.scale.sweep: bearings uniform on the cap, depths uniform in [1, 10]) at 60°
   and 120° field of view, --n samples each: the share of each count with its 95% Wilson
   interval, and the share the float certificate left critical (decided exactly).
2. Every degenerate layout of p3p.scenes at δ = 1e-6, --family-n samples each.
3. The count distribution against the field of view, 10° ... 170°, --fov-n samples each:
   docs/sweep_fov.png.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from report import add_docs_argument, publish, table

from p3p.plots import plot_count_distribution
from p3p.scenes import DEGENERATE_LAYOUTS
from p3p.scale.sweep import SweepSpec, run_sweep

ROOT = Path(__file__).resolve().parents[1]


def number(v: float) -> str:
    """Six decimals, or three significant digits below 1e-3 (the rare counts' bounds)."""
    return "0" if v == 0 else (f"{v:.6f}" if v >= 1e-3 else f"{v:.2e}")


def cells(r) -> list[str]:
    out = []
    for k in range(5):
        p, lo, hi = r.share(k)
        out.append(f"{number(p)} [{number(lo)}, {number(hi)}]")
    c, clo, chi = r.critical_share()
    out.append(f"{number(c)} [{number(clo)}, {number(chi)}]")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10**8, help="random samples per field of view (default 10^8)")
    ap.add_argument("--family-n", type=int, default=10**5, help="samples per degenerate layout (default 10^5)")
    ap.add_argument("--fov-n", type=int, default=10**6, help="samples per field of view of the plot (default 10^6)")
    add_docs_argument(ap)
    args = ap.parse_args()
    start = time.perf_counter()
    head = ["scenes", "n", *(f"P({k})" for k in range(5)), "critical (decided exactly)", "samples/s"]
    rows = []
    for fov in (60.0, 120.0):
        r = run_sweep(SweepSpec(n=args.n, fov=fov, chunk=10**6), progress=True)
        rows.append([f"random, {fov:.0f}°", f"{r.n:,}", *cells(r), f"{r.n / r.seconds:,.0f}"])
    for layout in DEGENERATE_LAYOUTS:
        r = run_sweep(SweepSpec(n=args.family_n, layout=layout, delta=1e-6, chunk=min(args.family_n, 10**4)), progress=True)
        rows.append([f"{layout}, δ = 1e-6", f"{r.n:,}", *cells(r), f"{r.n / r.seconds:,.0f}"])
    fovs = list(range(10, 171, 10))
    results = [run_sweep(SweepSpec(n=args.fov_n, fov=float(f), chunk=min(args.fov_n, 10**6)), progress=False) for f in fovs]
    plot = plot_count_distribution(results, ROOT / "docs" / "sweep_fov.png")
    fov_rows = [[f"{r.spec.fov:.0f}°", *(f"{r.share(k)[0]:.4f}" for k in range(5))] for r in results]
    body = [
        "Every sample classified by `p3p.certify_batch` with the exact fallback (`p3p.scale.sweep`): no count is "
        "guessed. Cells: share [95% Wilson interval].",
        "",
        table(head, rows),
        "",
        f"The count distribution against the field of view ({args.fov_n:,} scenes each; plot: "
        f"[{plot.name}]({plot.name})):",
        "",
        table(["field of view", *(f"P({k})" for k in range(5))], fov_rows),
        "",
        f"Wall time of this run: {time.perf_counter() - start:.0f} s.",
    ]
    publish("sweep_report", "How often 0, 1, 2, 3 or 4 poses", "\n".join(body), args.write_docs)


if __name__ == "__main__":
    main()
