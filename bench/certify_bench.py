"""Certified counts against the exact oracle: never wrong, how often critical, how fast.

    python bench/certify_bench.py                 # 10^6 random scenes per field of view (~10 min on 2 cores)
    python bench/certify_bench.py --n 20000       # a smaller run
    python bench/certify_bench.py --json

1. Soundness: random 60° and 120° scenes (p3p.scenes' distribution, drawn in bulk), every
   degenerate layout of p3p.scenes at δ = 0, 1e-12, 1e-9, 1e-6, 1e-3, and the papers'
   examples realised as float scenes (Zhou & Wang's example points and Gao's slice
   a = b = 1, q = r on a grid): every certified count (p3p.certify_batch) is compared with
   p3p.exact_pose_count of the same float data. Reported: wrong certified counts (must be
   0), the critical share and its reasons, and with exact_fallback the count equal to the
   exact one on every instance.
2. Throughput: certify_batch (with and without the fallback) against solve_batch on the same
   random scenes, all cores.
3. Cost per instance in C++ (bench/solve_bench.cpp, g++ -O3, one thread, 10^5 random 60°
   scenes, median of 10 repetitions; instructions by callgrind on 2·10^4): p3p::solve,
   p3p::certify (the count alone) and p3p::solve_certified (poses and certificate).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction

import numpy as np

from report import add_docs_argument, publish, table
from solve_bench import cpp_speed, vectorised_scenes

import p3p
from p3p.papers.experiments.zhou_wang_examples import EXAMPLES
from p3p.scenes import DEGENERATE_LAYOUTS, degenerate_scene

DELTAS = [0.0, 1e-12, 1e-9, 1e-6, 1e-3]


def scene_of_params(a: float, b: float, p: float, q: float, r: float) -> tuple[np.ndarray, np.ndarray] | None:
    """A float scene with parameters (a, b, p, q, r) up to rounding: unit bearings with the
    cosines p/2, q/2, r/2 (rows of the Cholesky factor of their Gram matrix) and the
    triangle A = 0, B = (1, 0, 0), C with |BC|^2 = a, |AC|^2 = b. None where no real scene
    has them (Gram matrix not positive definite, or no such triangle)."""
    G = np.array([[1, r / 2, q / 2], [r / 2, 1, p / 2], [q / 2, p / 2, 1]], dtype=float)
    cx = (1 + b - a) / 2
    if b - cx * cx <= 0:
        return None
    try:
        L = np.linalg.cholesky(G)
    except np.linalg.LinAlgError:
        return None
    return L, np.array([[0.0, 0, 0], [1, 0, 0], [cx, np.sqrt(b - cx * cx), 0]])


def paper_scenes(grid: int) -> tuple[np.ndarray, np.ndarray, list[str]]:
    out_b, out_x, names = [], [], []
    for ex, point, params, *_ in EXAMPLES:
        sc = scene_of_params(*(float(Fraction(str(v))) for v in params))
        if sc is not None:
            out_b.append(sc[0]), out_x.append(sc[1]), names.append(f"zw2016 {ex} {point}")
    for p in np.linspace(-2, 2, grid + 2)[1:-1]:
        for q in np.linspace(-2, 2, grid + 2)[1:-1]:
            sc = scene_of_params(1.0, 1.0, p, q, q)
            if sc is not None:
                out_b.append(sc[0]), out_x.append(sc[1]), names.append("gao2003 a=b=1, q=r")
    return np.array(out_b), np.array(out_x), names


def _exact_chunk(rows):
    B, X = rows
    out = []
    for b, x in zip(B, X):
        try:
            out.append(p3p.exact_pose_count(b, x))
        except ValueError:
            out.append(-1)
    return out


def exact_counts(B: np.ndarray, X: np.ndarray, pool: ProcessPoolExecutor) -> np.ndarray:
    parts = np.array_split(np.arange(len(B)), max(1, len(B) // 2000))
    return np.array([n for chunk in pool.map(_exact_chunk, [(B[i], X[i]) for i in parts]) for n in chunk])


def check(B: np.ndarray, X: np.ndarray, pool: ProcessPoolExecutor) -> dict:
    cert = p3p.certify_batch(B, X)
    exact = exact_counts(B, X, pool)
    ok = cert.counts >= 0
    wrong = np.flatnonzero(ok & (cert.counts != exact))
    reasons: dict[str, int] = {}
    for code, n in zip(*np.unique(cert.reasons[~ok], return_counts=True)):
        reasons[p3p.Critical(int(code)).label] = int(n)
    return {
        "n": len(B),
        "wrong": int(len(wrong)),
        "wrong_examples": [(B[i].tolist(), X[i].tolist()) for i in wrong[:3]],
        "critical": int((~ok).sum()),
        "reasons": reasons,
        # exact_fallback replaces exactly the critical rows by the exact counts.
        "fallback_equals_exact": bool((np.where(ok, cert.counts, exact) == exact).all()),
    }


def throughput(n: int) -> dict:
    B, X, _, _ = vectorised_scenes(n, 99)
    p3p.solve_batch(B[:1000], X[:1000])
    t0 = time.perf_counter()
    p3p.solve_batch(B, X)
    t1 = time.perf_counter()
    plain = p3p.certify_batch(B, X)
    t2 = time.perf_counter()
    p3p.certify_batch(B, X, exact_fallback=True)
    t3 = time.perf_counter()
    return {
        "n": n,
        "threads": os.cpu_count(),
        "solve_batch_per_s": n / (t1 - t0),
        "certify_batch_per_s": n / (t2 - t1),
        "certify_batch_fallback_per_s": n / (t3 - t2),
        "critical_rows": int((plain.counts < 0).sum()),
    }


def cost_rows(c: dict) -> list[list[str]]:
    ns = (c["ns_per_solve"] + c["solve_again_ns_per_solve"]) / 2  # solve timed before and after
    rows = []
    for name, key in (("p3p::solve", ""), ("p3p::certify", "certify_"), ("p3p::solve_certified", "solve_certified_")):
        t = ns if not key else c[f"{key}ns_per_solve"]
        ins = c.get(f"{key}instructions_per_solve" if key else "instructions_per_solve")
        base = c.get("instructions_per_solve")
        rows.append([name, f"{t:.1f}", f"{t / ns:.2f}", f"{ins:,.0f}" if ins else "—", f"{ins / base:.2f}" if ins and base else "—"])
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="random scenes per field of view (default 10^6)")
    ap.add_argument("--per-family", type=int, default=1000, help="scenes per degenerate layout and δ")
    ap.add_argument("--grid", type=int, default=60, help="grid size of Gao's slice (grid x grid)")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    add_docs_argument(ap)
    args = ap.parse_args()
    start = time.perf_counter()
    rng = np.random.default_rng(2026)
    results: dict = {"random": {}, "families": [], "papers": None}
    with ProcessPoolExecutor() as pool:
        for fov in (60.0, 120.0):
            B, X, _, _ = vectorised_scenes(args.n, int(fov), fov_deg=fov)
            results["random"][f"{fov:.0f}"] = check(B, X, pool)
        for layout in DEGENERATE_LAYOUTS:
            for delta in DELTAS:
                scenes = [degenerate_scene(rng, layout, delta) for _ in range(args.per_family)]
                r = check(np.array([s.bearings for s in scenes]), np.array([s.points for s in scenes]), pool)
                results["families"].append({"layout": layout, "delta": delta, **r})
        B, X, _ = paper_scenes(args.grid)
        results["papers"] = check(B, X, pool)
    results["throughput"] = throughput(min(args.n, 1_000_000))
    results["cost"] = cpp_speed(100_000, 10)
    results["wall_s"] = time.perf_counter() - start
    if args.json:
        print(json.dumps(results))
        return
    wrong = sum(r["wrong"] for r in results["random"].values()) + sum(r["wrong"] for r in results["families"]) + results["papers"]["wrong"]

    def row(name, r):
        share = r["critical"] / r["n"]
        reasons = ", ".join(f"{k} {v}" for k, v in sorted(r["reasons"].items())) or "—"
        return [name, f"{r['n']:,}", str(r["wrong"]), f"{share:.2%}", reasons, "yes" if r["fallback_equals_exact"] else "NO"]

    headers = ["instances", "n", "wrong certified", "critical", "reasons", "with fallback = exact"]
    rows = [row(f"random {fov}°", r) for fov, r in results["random"].items()]
    rows += [row(f"{f['layout']}, δ = {f['delta']:.0e}", f) for f in results["families"]]
    rows.append(row("papers' examples as scenes (ZW 2016 points, Gao 2003 slice grid)", results["papers"]))
    t = results["throughput"]
    body = [
        f"Every certified count of `p3p.certify_batch` against `p3p.exact_pose_count` of the same float data "
        f"(wrong certified counts in total: **{wrong}**).",
        "",
        table(headers, rows),
        "",
        f"Throughput on {t['n']:,} random 60° scenes, {t['threads']} cores, one run: `solve_batch` "
        f"{t['solve_batch_per_s'] / 1e6:.2f} M/s, `certify_batch` {t['certify_batch_per_s'] / 1e6:.2f} M/s, "
        f"with `exact_fallback=True` {t['certify_batch_fallback_per_s'] / 1e6:.2f} M/s "
        f"({t['critical_rows']} critical rows decided exactly; "
        f"{t['certify_batch_fallback_per_s'] / t['solve_batch_per_s']:.2f}× `solve_batch`).",
        "",
        "Cost per instance in C++ (`bench/solve_bench.cpp`, g++ -O3, one thread, 10^5 random 60° scenes, "
        "median of 10 repetitions, each mode in its own process run; instructions by callgrind on 2·10^4):",
        "",
        table(["call", "ns", "× solve", "instructions", "× solve"], cost_rows(results["cost"])),
        "",
        f"Wall time of this run: {results['wall_s']:.0f} s.",
    ]
    publish("certify_bench", "Certified counts", "\n".join(body), args.write_docs)
    if wrong:
        sys.exit(1)


if __name__ == "__main__":
    main()
