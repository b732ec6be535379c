"""Speed of the exact oracle: count_physical_solutions on random rational points.

    python bench/oracle_bench.py [--n 10000] [--json]

Prints median and 99th percentile per call for p3p's oracle and, side by side on the
same points, a straightforward baseline (mpoly resultant + arb complex_roots + a
sign check per real root, y recovered from the linear subresultant) so the ratio is
measured in one run. Points: a, b uniform in (0, 3], p, q, r in [-2, 2], denominators
8, 64 or 1000.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from flint import fmpq, fmpq_mpoly_ctx

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from families import generic  # noqa: E402
from report import add_docs_argument, publish, table  # noqa: E402

from p3p.exact import count_physical_solutions  # noqa: E402

CTX = fmpq_mpoly_ctx.get(("x", "y"), "lex")


def baseline_count(params) -> int:
    """Resultant in y, all complex roots by arb, y from the subresultant (generic case only)."""
    a, b, p, q, r = params.as_tuple()
    x, y = CTX.gens()
    p1 = (1 - a) * y**2 - a * x**2 - p * y + a * r * x * y + 1
    p2 = (1 - b) * x**2 - b * y**2 - q * x + b * r * x * y + 1
    res = p1.resultant(p2, "y")
    from flint import fmpq_poly

    coeffs = [fmpq(0)] * (res.degrees()[0] + 1)
    for (i, _), c in zip(res.monoms(), res.coeffs()):
        coeffs[i] = c
    count = 0
    for root, _ in fmpq_poly(coeffs).complex_roots():
        if root.imag != 0:
            continue
        xr = root.real
        yr = -((1 - a) * ((1 - b) * xr**2 - q * xr + 1) + b * (1 - a * xr**2)) / (b * (r * xr - p))
        if xr > 0 and yr > 0:
            count += 1
    return count


def bit_size_table(rng) -> str:
    """Cost against the size of the input's rationals: random points moved by a rational
    with a d-digit denominator, so every value has about d-digit numerator and denominator."""
    rows = []
    for digits, n in ((10, 200), (100, 100), (1000, 20), (10000, 5)):
        pts = []
        for _ in range(n):
            base = generic(rng).as_tuple()
            den = 10**digits + int(rng.integers(1, 10**6))
            pts.append(tuple(v + fmpq(int(rng.integers(1, 1000)), den) * (1 if v < 1 else -1) for v in base))
        times = timed(count_physical_solutions, pts)
        rows.append([f"{digits:,}", n, f"{np.median(times) / 1e3:.2f} ms"])
    return (
        "Cost against the size of the rationals (random points moved by a rational with a d-digit "
        "denominator; floats never enter, so any size is exact):\n\n" + table(["digits", "points", "median"], rows)
    )


def timed(fn, points) -> np.ndarray:
    out = np.empty(len(points))
    for i, prm in enumerate(points):
        t0 = time.perf_counter()
        fn(prm)
        out[i] = time.perf_counter() - t0
    return out * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--json", action="store_true")
    add_docs_argument(ap)
    args = ap.parse_args()
    rng = np.random.default_rng(1)
    points = [generic(rng) for _ in range(args.n)]
    for prm in points[:200]:  # warm caches and check the baseline agrees where it applies
        count_physical_solutions(prm)
    ours = timed(count_physical_solutions, points)
    base = timed(baseline_count, points)
    agree = sum(count_physical_solutions(p).count == baseline_count(p) for p in points[:1000])
    row = {
        "n": args.n,
        "oracle_median_us": float(np.median(ours)),
        "oracle_p99_us": float(np.percentile(ours, 99)),
        "baseline_median_us": float(np.median(base)),
        "baseline_p99_us": float(np.percentile(base, 99)),
        "speedup_median": float(np.median(base) / np.median(ours)),
        "baseline_agrees_on_first_1000": int(agree),
    }
    if args.json:
        print(json.dumps(row))
        return
    body = (
        f"`count_physical_solutions` on {args.n} random rational points, side by side with a straightforward "
        "resultant + arb baseline on the same points in the same run.\n\n"
        + table(
            ["", "median", "p99"],
            [
                ["p3p oracle", f"{row['oracle_median_us']:.0f} µs", f"{row['oracle_p99_us']:.0f} µs"],
                ["resultant + arb baseline", f"{row['baseline_median_us']:.0f} µs", f"{row['baseline_p99_us']:.0f} µs"],
            ],
        )
        + f"\n\nThe baseline agrees on {agree}/{min(args.n, 1000)} generic points (it does not handle the degenerate ones)."
    )
    body += "\n\n" + bit_size_table(rng)
    publish("oracle_bench", "Oracle", body, args.write_docs)


if __name__ == "__main__":
    main()
