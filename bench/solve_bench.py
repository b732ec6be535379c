"""Speed and accuracy of p3p's solver, side by side with PoseLib and OpenCV.

    python bench/solve_bench.py            # everything (several minutes on 2 cores)
    python bench/solve_bench.py --quick    # smaller counts
    python bench/solve_bench.py --json     # one JSON object (C++ speed + accuracy summary)

1. C++: builds bench/solve_bench.cpp with g++ -O3 -std=c++17 (no -march=native), times
   10^5 random problems (60 degree field of view, depths uniform in [1, 10], random
   rotation, translation uniform in [-5, 5]^3), median of 10 repetitions, and counts
   instructions per solve with callgrind when valgrind is installed; the same for
   p3p::certify (count only), p3p::solve_certified (poses and certificate) and
   p3p::solve_batch (SIMD lanes; one thread, and solves per second on all threads).
2. Python: solve_batch throughput on N = 10^6 (fresh outputs, and into reused ones with
   out=); per-call p3p.solve, poselib.p3p and
   cv2.solveP3P on the same scenes (the latter two only if installed: the test extra,
   or ".[compare]" alone, installs them; they are comparison targets, never dependencies).
3. Accuracy against the exact oracle (ground truth = exact poses of the float data):
   random scenes (count of poses vs the exact count) and every degenerate layout of
   p3p.scenes at perturbations 0, 1e-12, 1e-9, 1e-6, 1e-3 (found, missed, spurious, NaN
   per solver; a true pose is found if a returned pose is within 1e-6 rad and 1e-6
   relative translation).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from report import add_docs_argument, publish, table

import p3p
from p3p.scenes.scoring import Score, score_poses
from p3p.scenes import DEGENERATE_LAYOUTS, degenerate_scene, random_scene

ROOT = Path(__file__).resolve().parents[1]
DELTAS = [0.0, 1e-12, 1e-9, 1e-6, 1e-3]

try:
    import poselib
except ImportError:  # comparison target only
    poselib = None
try:
    import cv2
except ImportError:  # comparison target only
    cv2 = None


def cpp_speed(problems: int, reps: int) -> dict:
    exe = Path(tempfile.mkdtemp()) / "solve_bench"
    subprocess.run(
        ["g++", "-O3", "-std=c++17", f"-I{ROOT / 'include'}", str(ROOT / "bench" / "solve_bench.cpp"), "-o", str(exe)],
        check=True,
    )
    def timed(mode: str) -> dict:
        return json.loads(subprocess.run([str(exe), str(problems), str(reps), mode], capture_output=True, text=True, check=True).stdout)

    def callgrind_total(mode: str, n: int, reps: int) -> int:
        cg = exe.parent / f"callgrind.{mode}.{reps}.out"
        subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}", str(exe), str(n), str(reps), mode],
            capture_output=True,
            check=True,
        )
        total = 0
        for line in cg.read_text().splitlines():
            if line.startswith("summary:") or line.startswith("totals:"):
                total = int(line.split()[1])
        return total

    def instructions(mode: str) -> float:
        # The whole program with one pass over the problems and with two: the difference is
        # one pass, everything it runs included. (A --toggle-collect on the solving function
        # misses what GCC moves into its `.cold` clone, here the complete solver on the
        # instances the lean path refuses, and the SIMD kernel's calls; on 2·10^4 random
        # scenes the toggle counted 1,443 instructions per solve where the difference
        # counts 1,514.) valgrind runs no AVX-512, so the batch counts the AVX2 lanes.
        n = 20_000
        return (callgrind_total(mode, n, 2) - callgrind_total(mode, n, 1)) / n

    # Each mode in its own process run on the same scenes, solve timed before and after the
    # others (the machine's drift shows as their difference): solve, certify (the count
    # alone), solve_certified (poses and certificate).
    out = timed("solve")
    out["certify_ns_per_solve"] = timed("certify")["ns_per_solve"]
    out["solve_certified_ns_per_solve"] = timed("solve_certified")["ns_per_solve"]
    # The SIMD batch on one thread (its lanes: 8 AVX-512F, 4 AVX2, 1 none), and on every
    # hardware thread (solves per second, wall time).
    batch = timed("batch")
    out["batch_ns_per_solve"] = batch["ns_per_solve"]
    out["batch_lanes"] = batch["lanes"]
    threaded = timed("batch_threads")
    out["batch_solves_per_s"] = 1e9 / threaded["ns_per_solve"]
    out["batch_threads"] = threaded["threads"]
    out["solve_again_ns_per_solve"] = timed("solve")["ns_per_solve"]
    if shutil.which("valgrind"):
        out["instructions_per_solve"] = instructions("solve")
        out["certify_instructions_per_solve"] = instructions("certify")
        out["solve_certified_instructions_per_solve"] = instructions("solve_certified")
        out["batch_instructions_per_solve"] = instructions("batch")  # AVX2 lanes (valgrind)
    return out


def vectorised_scenes(n: int, seed: int, fov_deg: float = 60.0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The random-scene distribution of p3p.scenes.random_scene, drawn in bulk: bearings,
    points and the design pose (R, t)."""
    rng = np.random.default_rng(seed)
    cos_max = np.cos(np.radians(fov_deg / 2))
    cz = rng.uniform(cos_max, 1, (n, 3))
    phi = rng.uniform(0, 2 * np.pi, (n, 3))
    sz = np.sqrt(1 - cz * cz)
    b = np.stack([sz * np.cos(phi), sz * np.sin(phi), cz], axis=-1)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    R = np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=1,
    )
    t = rng.uniform(-5, 5, (n, 3))
    cam = b * rng.uniform(1, 10, (n, 3))[..., None]
    X = np.einsum("nji,nkj->nki", R, cam - t[:, None, :])
    return np.ascontiguousarray(b), np.ascontiguousarray(X), R, t


def python_speed(n_batch: int, n_calls: int) -> dict:
    B, X, _, _ = vectorised_scenes(n_batch, 7)
    p3p.solve_batch(B[:1000], X[:1000])
    t0 = time.perf_counter()
    out = p3p.solve_batch(B, X)
    batch = time.perf_counter() - t0
    # The same batch into the outputs of the first (out=): no fresh pages to fault in.
    t0 = time.perf_counter()
    p3p.solve_batch(B, X, out=out)
    into = time.perf_counter() - t0
    row = {"solve_batch_n": n_batch, "solve_batch_per_s": n_batch / batch, "solve_batch_out_per_s": n_batch / into,
           "threads": os.cpu_count()}
    Bs, Xs = B[:n_calls], X[:n_calls]

    def per_call(fn):
        t0 = time.perf_counter()
        for i in range(n_calls):
            fn(Bs[i], Xs[i])
        return (time.perf_counter() - t0) / n_calls * 1e6

    row["p3p.solve_us"] = per_call(p3p.solve)
    # The certified answers beside it, in the same run: the poses with their certificate, and
    # the certified count alone.
    row["p3p.solve_certified_us"] = per_call(p3p.solve_certified)
    row["p3p.certify_us"] = per_call(p3p.certify)
    # Pixels in (the one-call equivalent of cv2.solveP3P): the same scenes seen by a pinhole
    # camera, and through OpenCV's distortion model (their pixels from the model written out).
    K = np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]])
    dist = [0.1, 0.01, 0.001, -0.002]
    x, y = Bs[..., 0] / Bs[..., 2], Bs[..., 1] / Bs[..., 2]
    r2 = x * x + y * y
    f = 1 + dist[0] * r2 + dist[1] * r2 * r2
    pin = np.ascontiguousarray(np.stack([800 * x + 320, 800 * y + 240], axis=-1))
    xd, yd = x * f + 2 * dist[2] * x * y + dist[3] * (r2 + 2 * x * x), y * f + dist[2] * (r2 + 2 * y * y) + 2 * dist[3] * x * y
    warped = np.ascontiguousarray(np.stack([800 * xd + 320, 800 * yd + 240], axis=-1))
    t0 = time.perf_counter()
    for i in range(n_calls):
        p3p.solve_pixels(pin[i], Xs[i], K)
    row["p3p.solve_pixels_us"] = (time.perf_counter() - t0) / n_calls * 1e6
    t0 = time.perf_counter()
    for i in range(n_calls):
        p3p.solve_pixels(warped[i], Xs[i], K, dist)
    row["p3p.solve_pixels_dist_us"] = (time.perf_counter() - t0) / n_calls * 1e6
    if poselib is not None:
        row["poselib.p3p_us"] = per_call(lambda b, x: poselib.p3p(b, x))
    if cv2 is not None:
        K = np.eye(3)

        def opencv(b, x):
            cv2.solveP3P(x, b[:, :2] / b[:, 2:], K, None, flags=cv2.SOLVEPNP_P3P)

        row["cv2.solveP3P_us"] = per_call(opencv)
    return row


def _solvers():
    out = {"p3p": lambda b, x: [(P.R, P.t) for P in p3p.solve(b, x)]}
    if poselib is not None:
        out["poselib"] = lambda b, x: [(P.R, P.t) for P in poselib.p3p(b, x)]
    if cv2 is not None:
        K = np.eye(3)

        def opencv(b, x):
            if np.any(b[:, 2] <= 0):
                return None  # not expressible as pixels
            _, rvecs, tvecs = cv2.solveP3P(x, b[:, :2] / b[:, 2:], K, None, flags=cv2.SOLVEPNP_P3P)
            return [(cv2.Rodrigues(r)[0], t.ravel()) for r, t in zip(rvecs, tvecs)]

        out["opencv"] = opencv
    return out


def _family_scores(args):
    layout, delta, n, seed = args
    rng = np.random.default_rng(seed)
    solvers = _solvers()
    scores = {name: Score() for name in solvers}
    for _ in range(n):
        sc = degenerate_scene(rng, layout, delta) if layout != "random" else random_scene(rng)
        truth = [(P.R, P.t) for P in p3p.exact_poses(sc.bearings, sc.points)]
        for name, solve in solvers.items():
            got = solve(sc.bearings, sc.points)
            if got is not None:
                scores[name].add(score_poses(got, truth))
    return layout, delta, {k: vars(v) | {"examples": []} for k, v in scores.items()}


def _random_counts(args):
    n, seed, fov = args
    B, X, R, t = vectorised_scenes(n, seed, fov)
    counts, Rs, ts, _, _ = p3p.solve_batch(B, X, threads=1)
    exact = np.array([p3p.exact_pose_count(B[i], X[i]) for i in range(n)])
    # The design pose is found if some returned slot matches it (1e-6 rad, 1e-6 relative).
    slot = np.arange(4)[None, :] < counts[:, None]
    rot = np.abs(Rs - R[:, None]).max(axis=(2, 3)) < 1e-6
    tra = np.linalg.norm(ts - t[:, None], axis=2) < 1e-6 * np.maximum(1.0, np.linalg.norm(t, axis=1))[:, None]
    found = np.any(slot & rot & tra, axis=1)
    return (int(n), int(np.sum(counts == exact)), int(np.sum(counts < exact)), int(np.sum(counts > exact)),
            int(exact.sum()), int(found.sum()))


def accuracy(per_family: int, random_n: int) -> tuple[list, dict]:
    jobs = [("random", 0.0, per_family, 1)] + [
        (layout, d, per_family, 100 * i + j) for i, layout in enumerate(sorted(DEGENERATE_LAYOUTS)) for j, d in enumerate(DELTAS)
    ]
    with ProcessPoolExecutor() as pool:
        rows = list(pool.map(_family_scores, jobs))
        chunks = [(10_000, 1000 + k, 60.0 if k % 2 else 120.0) for k in range(max(2, random_n // 10_000))]
        parts = list(pool.map(_random_counts, chunks))
    n = sum(p[0] for p in parts)
    summary = {
        "random_scenes": n,
        "count_equals_exact": sum(p[1] for p in parts),
        "fewer_than_exact": sum(p[2] for p in parts),
        "more_than_exact": sum(p[3] for p in parts),
        "true_poses": sum(p[4] for p in parts),
        "design_pose_found": sum(p[5] for p in parts),
    }
    return rows, summary


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller counts (for a smoke run)")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    add_docs_argument(ap)
    args = ap.parse_args()
    problems, per_family, random_n = (20_000, 100, 20_000) if args.quick else (100_000, 1000, 1_000_000)
    speed = cpp_speed(problems, 10)
    if args.json:
        print(json.dumps(speed))
        return
    start = time.perf_counter()
    py = python_speed(100_000 if args.quick else 1_000_000, 2_000 if args.quick else 10_000)
    rows, summary = accuracy(per_family, random_n)
    per_call = [f"{py[k]:.2f} µs (`{k[:-3]}`)" if k in py else "—" for k in ("p3p.solve_us", "poselib.p3p_us", "cv2.solveP3P_us")]
    body = [
        "Speed (C++: `bench/solve_bench.cpp`, g++ -O3 -std=c++17, no -march; "
        f"{problems} random 60° problems, median of 10 repetitions; instructions by callgrind on 2·10^4):",
        "",
        table(
            ["measure", "p3p", "PoseLib", "OpenCV"],
            [
                ["C++ ns per solve", f"{speed['ns_per_solve']:.1f}", "see the side-by-side section", "—"],
                ["C++ instructions per solve", f"{speed.get('instructions_per_solve', float('nan')):,.0f}", "see the side-by-side section", "—"],
                ["C++ certify (count only): ns, instructions",
                 f"{speed['certify_ns_per_solve']:.1f}, {speed.get('certify_instructions_per_solve', float('nan')):,.0f}", "—", "—"],
                ["C++ solve_certified (poses + certificate): ns, instructions",
                 f"{speed['solve_certified_ns_per_solve']:.1f}, {speed.get('solve_certified_instructions_per_solve', float('nan')):,.0f}", "—", "—"],
                [f"C++ solve_batch, one thread, {speed['batch_lanes']} lanes: ns; instructions (AVX2 lanes under callgrind)",
                 f"{speed['batch_ns_per_solve']:.1f}, {speed.get('batch_instructions_per_solve', float('nan')):,.0f}", "—", "—"],
                [f"C++ solve_batch, {speed['batch_threads']} threads",
                 f"{speed['batch_solves_per_s'] / 1e6:.2f} M solves/s", "—", "—"],
                ["Python, per call (same scenes, one run)", *per_call],
                ["Python, certified, per call (same run)",
                 f"{py['p3p.solve_certified_us']:.2f} µs (`p3p.solve_certified`, "
                 f"{py['p3p.solve_certified_us'] / py['p3p.solve_us']:.2f}× `p3p.solve`); "
                 f"{py['p3p.certify_us']:.2f} µs (`p3p.certify`, {py['p3p.certify_us'] / py['p3p.solve_us']:.2f}×)", "—", "—"],
                ["Python, pixels in, per call (same run)",
                 f"{py['p3p.solve_pixels_us']:.2f} µs (`p3p.solve_pixels`, K; {py['p3p.solve_pixels_us'] / py['p3p.solve_us']:.2f}× "
                 f"`p3p.solve`); {py['p3p.solve_pixels_dist_us']:.2f} µs (K and OpenCV's distortion, "
                 f"{py['p3p.solve_pixels_dist_us'] / py['p3p.solve_us']:.2f}×)", "—", "—"],
                [f"Python batch, N = {py['solve_batch_n']:,}, {py['threads']} cores",
                 f"{py['solve_batch_per_s'] / 1e6:.2f} M solves/s (`p3p.solve_batch`); "
                 f"{py['solve_batch_out_per_s'] / 1e6:.2f} M solves/s into reused outputs (`out=`)", "—", "—"],
            ],
        ),
        "",
        f"Random scenes (half 60°, half 120° field of view), {summary['random_scenes']:,} solved by `solve_batch`: "
        f"design pose found in {summary['design_pose_found']:,}; pose count equal to the exact count in "
        f"{summary['count_equals_exact']:,} (fewer {summary['fewer_than_exact']}, more {summary['more_than_exact']}); "
        f"{summary['true_poses']:,} true poses.",
        "",
        f"Accuracy against the exact poses of the float data, {per_family} scenes per row (the camera moved off "
        "the layout by δ, relative); a true pose is found if a returned pose is within 1e-6 rad and 1e-6 relative "
        "translation. Cells: found/true, missed, spurious, NaN.",
        "",
    ]
    names = list(rows[0][2])
    body.append(
        table(
            ["layout", "δ"] + names,
            [
                [layout, f"{delta:.0e}"]
                + [f"{c['found']}/{c['true_poses']}, {c['missed']}, {c['spurious']}, {c['nan']}" for c in scores.values()]
                for layout, delta, scores in rows
            ],
        )
    )
    body.append(f"\nWall time of this run: {time.perf_counter() - start:.0f} s.")
    publish("solve_bench_quick" if args.quick else "solve_bench", "Solver" + (" (quick run)" if args.quick else ""),
            "\n".join(body), args.write_docs)


if __name__ == "__main__":
    sys.exit(main())
