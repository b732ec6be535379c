"""Memory of a batch far larger than memory: p3p.solve_batch_chunks over memory-mapped .npy.

    python bench/stream_bench.py [--n 100000000] [--chunk 1000000] [--dir DIR] [--write-docs]

Writes N random scenes (60° field of view, float32: 36 bytes per array per row) to two
.npy files chunk by chunk, then streams them through ``p3p.solve_batch_chunks`` twice,
with fresh outputs per chunk and with ``reuse_outputs=True``, keeping only the running
count of poses and of statuses. Reports wall time, throughput and memory: the process's
peak anonymous memory (what the solve itself holds: a few chunks), sampled after every
chunk from /proc/self/status, and its peak resident set (VmHWM), which also counts the
file's pages the kernel keeps mapped as page cache.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
from numpy.lib.format import open_memmap

from report import add_docs_argument, publish, table
from solve_bench import vectorised_scenes

import p3p


def memory_kib() -> dict[str, int]:
    """RssAnon, VmRSS and VmHWM of this process, in KiB (Linux)."""
    out = {}
    for line in Path("/proc/self/status").read_text().splitlines():
        key, _, value = line.partition(":")
        if key in ("RssAnon", "VmRSS", "VmHWM"):
            out[key] = int(value.split()[0])
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000_000)
    ap.add_argument("--chunk", type=int, default=1_000_000)
    ap.add_argument("--dir", type=Path, default=None, help="where the .npy files go (default: a temporary directory)")
    add_docs_argument(ap)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(dir=args.dir) as tmp:
        paths = Path(tmp) / "bearings.npy", Path(tmp) / "points.npy"
        start = time.perf_counter()
        B = open_memmap(paths[0], mode="w+", dtype=np.float32, shape=(args.n, 3, 3))
        X = open_memmap(paths[1], mode="w+", dtype=np.float32, shape=(args.n, 3, 3))
        for k, s in enumerate(range(0, args.n, args.chunk)):
            e = min(args.n, s + args.chunk)
            b, x, _, _ = vectorised_scenes(e - s, 1000 + k)
            B[s:e], X[s:e] = b, x
        B.flush(), X.flush()
        del B, X
        written = time.perf_counter() - start
        Bm, Xm = np.load(paths[0], mmap_mode="r"), np.load(paths[1], mmap_mode="r")
        before = memory_kib()
        runs = {}
        for reuse in (False, True):
            peak_anon = memory_kib()["RssAnon"]
            poses, statuses = 0, np.zeros(p3p.Status.UNRESOLVED + 1, dtype=np.int64)
            start = time.perf_counter()
            for _, part in p3p.solve_batch_chunks(Bm, Xm, chunk_size=args.chunk, reuse_outputs=reuse):
                poses += int(part.counts.sum())
                statuses += np.bincount(part.status, minlength=len(statuses))
                peak_anon = max(peak_anon, memory_kib()["RssAnon"])
            runs[reuse] = (time.perf_counter() - start, peak_anon, poses, statuses)
        after = memory_kib()
        if runs[False][2] != runs[True][2] or not np.array_equal(runs[False][3], runs[True][3]):
            raise SystemExit("reuse_outputs changed the results")
        solved, peak_anon, poses, statuses = runs[False]
        solved_reuse, peak_reuse = runs[True][:2]
    gib = 1024 * 1024
    file_gib = 2 * args.n * 36 / 2**30
    body = (
        f"{args.n:,} random 60° scenes as float32, two memory-mapped .npy files of {file_gib:.1f} GiB together "
        f"(written in {written:.0f} s), streamed through `p3p.solve_batch_chunks` in chunks of {args.chunk:,} "
        "rows on all cores.\n\n"
        + table(
            ["measure", "value"],
            [
                ["wall time of the solve", f"{solved:.0f} s ({args.n / solved / 1e6:.2f} M solves/s)"],
                ["the same with `reuse_outputs=True` (the same results)",
                 f"{solved_reuse:.0f} s ({args.n / solved_reuse / 1e6:.2f} M solves/s)"],
                ["poses found", f"{poses:,} ({poses / args.n:.4f} per scene)"],
                ["rows by status", ", ".join(f"{p3p.Status(i).name} {c:,}" for i, c in enumerate(statuses) if c)],
                ["anonymous memory before / peak (fresh outputs; reused)",
                 f"{before['RssAnon'] / gib:.2f} / {peak_anon / gib:.2f}; {peak_reuse / gib:.2f} GiB"],
                ["peak resident set (VmHWM, with the mapped file's pages)", f"{after['VmHWM'] / gib:.2f} GiB"],
            ],
        )
        + "\n\nThe anonymous memory is a few chunks' worth whatever N is; the rest of the resident set is the "
        "kernel's page cache of the mapped input, released as memory is needed."
    )
    publish("stream_bench", "A batch larger than memory", body, args.write_docs)


if __name__ == "__main__":
    main()
