"""The count certified under noise (p3p.certify(..., noise=)): cost, usefulness, tightness.

    python bench/noise_bench.py              # ~1 min on 2 cores
    python bench/noise_bench.py --json

1. Cost in C++ (bench/noise_bench.cpp, g++ -O3, one thread, random 60° scenes, median of
   the repetitions): p3p::certify and p3p::certify_under_noise at sigma = 1e-5 rad on the
   same scenes in the same run, and their ratio.
2. Usefulness: the share of random scenes (p3p.scenes' distribution) certified under noise
   at sigma = 1e-6 ... 1e-2 rad, at 60° and 120°; the danger cylinder's certificate at
   1e-9 and whether solve(noise=1e-9) returns its camera.
3. Tightness: p3p.stability_radius on random 60° scenes and on near-boundary scenes (the
   danger-cylinder camera moved off the cylinder by 1e-6 ... 1e-2 of its radius): the
   certified lower bound, the witnessed upper bound and their ratio.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import tempfile
from pathlib import Path

import numpy as np

import p3p
from p3p.scenes.synthetic import random_scene

ROOT = Path(__file__).resolve().parents[1]


def cpp_cost(n: int, reps: int, sigma: float) -> dict:
    exe = Path(tempfile.mkdtemp()) / "noise_bench"
    subprocess.run(["g++", "-O3", "-std=c++17", f"-I{ROOT / 'include'}", str(ROOT / "bench" / "noise_bench.cpp"), "-o",
                    str(exe)], check=True)
    out = json.loads(subprocess.run([str(exe), str(n), str(reps), str(sigma)], capture_output=True, text=True,
                                    check=True).stdout)
    out["ratio"] = out["noise_ns"] / out["certify_ns"]
    return out


def usefulness(n: int) -> dict:
    rng = np.random.default_rng(2)
    out = {}
    for fov in (60.0, 120.0):
        scenes = [random_scene(rng, fov) for _ in range(n)]
        B = np.array([s.bearings for s in scenes])
        X = np.array([s.points for s in scenes])
        out[f"{fov:g}"] = {f"{sigma:g}": float(np.mean(p3p.certify_batch(B, X, noise=sigma).counts >= 0))
                           for sigma in (1e-6, 1e-5, 1e-4, 1e-3, 1e-2)}
    return out


def danger_cylinder(offset: float = 0.0):
    D = np.array([[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]])
    c = np.array([3.0, -4, 7]) * np.array([1 + offset, 1 + offset, 1])
    b = D - c
    return b / np.linalg.norm(b, axis=1)[:, None], D, c


def cylinder_case() -> dict:
    b, D, c = danger_cylinder()
    cert = p3p.certify(b, D, noise=1e-9)
    poses = p3p.solve(b, D, noise=1e-9)
    return {"certificate_1e-9": cert.label, "camera_found": any(np.allclose(P.camera_center, c, atol=1e-5) for P in poses),
            "camera_found_without_noise": any(np.allclose(P.camera_center, c, atol=1e-5) for P in p3p.solve(b, D))}


def tightness(n: int) -> dict:
    rng = np.random.default_rng(3)
    rows = []
    for _ in range(n):
        s = random_scene(rng, 60.0)
        r = p3p.stability_radius(s.bearings, s.points)
        rows.append(("random 60°", r))
    for offset in (1e-6, 1e-4, 1e-2):
        b, D, _ = danger_cylinder(offset)
        rows.append((f"cylinder off by {offset:g}", p3p.stability_radius(b, D)))
    out = []
    for name, r in rows:
        ratio = r.upper / r.lower if r.lower > 0 and math.isfinite(r.upper) else math.inf
        out.append({"scene": name, "lower": r.lower, "upper": r.upper, "ratio": ratio})
    return {"rows": out, "median_ratio_random": float(np.median([o["ratio"] for o in out if o["scene"] == "random 60°"]))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000, help="scenes per field of view for the usefulness shares")
    ap.add_argument("--cpp-n", type=int, default=50000)
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--tight-n", type=int, default=20)
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    args = ap.parse_args()
    res = {"cost": cpp_cost(args.cpp_n, args.reps, 1e-5), "usefulness": usefulness(args.n), "cylinder": cylinder_case(),
           "tightness": tightness(args.tight_n)}
    if args.json:
        print(json.dumps(res))
        return
    c = res["cost"]
    print(f"cost per instance (C++, one thread, {c['n']} random 60° scenes, median of {c['reps']}): certify "
          f"{c['certify_ns']:.0f} ns, certify_under_noise(1e-5) {c['noise_ns']:.0f} ns, ratio {c['ratio']:.2f}")
    print("\ncertified share under noise (random scenes):")
    print("| fov | " + " | ".join(f"σ = {k}" for k in res["usefulness"]["60"]) + " |")
    print("|---" * (1 + len(res["usefulness"]["60"])) + "|")
    for fov, row in res["usefulness"].items():
        print(f"| {fov}° | " + " | ".join(f"{100 * v:.1f}%" for v in row.values()) + " |")
    print(f"\ndanger cylinder: {res['cylinder']}")
    t = res["tightness"]
    print(f"\nstability radius: median upper/lower on random 60° scenes {t['median_ratio_random']:.2f}")
    for row in t["rows"]:
        if row["scene"] != "random 60°":
            print(f"  {row['scene']}: lower {row['lower']:.3g}, upper {row['upper']:.3g}, ratio {row['ratio']:.3g}")


if __name__ == "__main__":
    main()
