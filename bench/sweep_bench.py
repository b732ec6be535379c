"""Sweep throughput: the local backend against certify_batch's raw rate, and Dask's scaling.

    python bench/sweep_bench.py            # 10^7 samples per measurement (~2 min on 2 cores)
    python bench/sweep_bench.py --n 2000000

1. Raw rate: p3p.certify_batch on pre-drawn random 60° scenes (the same scenes the sweep
   draws: p3p._core.random_scenes), all cores.
2. The local backend (p3p.scale.sweep.run_sweep, chunks of 10^6): scenes drawn and certified in
   C++, critical samples decided exactly, aggregated; its rate and its ratio to the raw rate.
3. Dask LocalCluster with 1 and 2 worker processes (one thread each, started once; the
   start time is reported apart) at chunk sizes 10^4, 10^5 and 10^6: samples per second,
   and the per-task overhead (wall time beyond the compute time of the same chunks run
   locally, per task).
Each measurement checks the aggregates against the local run's (they must be identical).
"""

from __future__ import annotations

import argparse
import json
import os
import time

from report import add_docs_argument, publish, table

import p3p
from p3p.scale.sweep import SweepSpec, run_sweep


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000_000, help="samples per measurement (default 10^7)")
    ap.add_argument("--json", action="store_true")
    add_docs_argument(ap)
    args = ap.parse_args()
    n = args.n
    start = time.perf_counter()
    B, X = p3p._core.random_scenes(0, 0, min(n, 2_000_000), 60.0, 1.0, 10.0)
    p3p.certify_batch(B[:10000], X[:10000])
    t0 = time.perf_counter()
    p3p.certify_batch(B, X)
    raw = len(B) / (time.perf_counter() - t0)
    del B, X
    spec = SweepSpec(n=n, fov=60, chunk=1_000_000)
    local = run_sweep(spec, progress=False)
    rows = [["certify_batch on pre-drawn scenes (raw)", "—", f"{raw / 1e6:.2f} M/s", "1.00", "—"],
            ["local backend (run_sweep)", f"{spec.chunk:,}", f"{local.n / local.seconds / 1e6:.2f} M/s",
             f"{local.n / local.seconds / raw:.2f}", "—"]]
    out = {"raw_per_s": raw, "local_per_s": local.n / local.seconds, "dask": []}
    from dask.distributed import Client, LocalCluster

    for workers in (1, 2):
        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        Client(cluster).close()
        startup = time.perf_counter() - t0
        try:
            for chunk in (10_000, 100_000, 1_000_000):
                s = SweepSpec(n=n, fov=60, chunk=chunk)
                reference = run_sweep(s, progress=False) if chunk != spec.chunk else local
                r = run_sweep(s, scheduler=cluster.scheduler_address, progress=False)
                assert r.aggregates() == reference.aggregates(), "Dask and local aggregates differ"
                # The same chunks' compute time on `workers` cores (the local run used all).
                compute = reference.seconds * (os.cpu_count() or 1) / workers
                overhead_ms = max(0.0, r.seconds - compute) / s.chunks * 1e3 * workers
                rows.append([f"Dask LocalCluster, {workers} worker{'s' if workers > 1 else ''} (started in {startup:.1f} s)",
                             f"{chunk:,}", f"{n / r.seconds / 1e6:.2f} M/s", f"{n / r.seconds / raw:.2f}", f"{overhead_ms:.1f} ms"])
                out["dask"].append({"workers": workers, "chunk": chunk, "per_s": n / r.seconds, "startup_s": startup,
                                    "overhead_ms_per_task": overhead_ms})
        finally:
            cluster.close()
    if args.json:
        print(json.dumps(out))
        return
    body = [
        f"{n:,} random 60° samples per row, {os.cpu_count()} cores, one run; every Dask result checked equal "
        "to the local aggregates. The cluster is started once per row group (its start time in the row); the "
        "overhead per task is the wall time beyond the local compute time of the same chunks, per task.",
        "",
        table(["backend", "chunk", "samples/s", "× raw certify_batch", "overhead per task"], rows),
        "",
        f"Wall time of this run: {time.perf_counter() - start:.0f} s.",
    ]
    publish("sweep_bench", "Sweep throughput", "\n".join(body), args.write_docs)


if __name__ == "__main__":
    main()
