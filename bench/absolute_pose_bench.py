"""Absolute pose with outliers, side by side: p3p.estimate_absolute_pose,
poselib.estimate_absolute_pose and cv2.solvePnPRansac (P3P, AP3P, ITERATIVE), on the same
synthetic problems with the same inlier threshold and iteration budget.

    python bench/absolute_pose_bench.py [--problems K] [--quick] [--json FILE] [--write-docs]

The same comparison in PoseBench's form (camera-centre AUC, COLMAP camera dicts, a fisheye) is
bench/posebench_bench.py.

Problems: a 640×480 pinhole camera (field of view 60° or 120° across the width), N world
points at depths 4–8 seen inside the image, a random camera pose; pixel noise σ, then a
share of the observations replaced by uniform random pixels. Plus structured scenes where
minimal samples are degenerate or near critical: a façade (points on a planar grid with
right angles and equal spacing), a ring (points on a circle, the camera on the cylinder
through it: every triple has the camera on its danger cylinder) and a symmetric layout
(mirror-symmetric point pairs about the plane through the camera's axis).
Success: rotation error < 1° and translation error < 1% of the mean scene depth.
Reported per method: success rate, median rotation (°) and translation (% depth) errors
over all problems, inlier recall (true inliers marked inliers), mean iterations and
milliseconds per problem.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import add_docs_argument, publish, table  # noqa: E402

import p3p  # noqa: E402
from p3p.scenes import rotation_from_quaternion  # noqa: E402

WIDTH, HEIGHT = 640, 480
BUDGET = dict(max_iterations=10000, min_iterations=100, success_probability=0.9999)


def camera_matrix(fov_deg: float) -> np.ndarray:
    f = (WIDTH / 2) / np.tan(np.radians(fov_deg) / 2)
    return np.array([[f, 0, WIDTH / 2], [0, f, HEIGHT / 2], [0, 0, 1.0]])


def random_rotation(rng) -> np.ndarray:
    return rotation_from_quaternion(rng.normal(size=4))


def project(K, R, t, X):
    c = X @ R.T + t
    return (c[:, :2] / c[:, 2:]) * [K[0, 0], K[1, 1]] + [K[0, 2], K[1, 2]]


def corrupt(rng, px, noise, outliers):
    """Noisy pixels with a share of outliers; the mask of the true inliers."""
    n = px.shape[0]
    obs = px + rng.normal(scale=noise, size=px.shape) if noise > 0 else px.copy()
    bad = rng.permutation(n)[: int(round(outliers * n))]
    obs[bad] = rng.uniform([0, 0], [WIDTH, HEIGHT], size=(bad.size, 2))
    truth = np.ones(n, dtype=bool)
    truth[bad] = False
    return obs, truth


def random_problem(rng, n, fov, noise, outliers):
    K = camera_matrix(fov)
    uv = rng.uniform([0, 0], [WIDTH, HEIGHT], size=(n, 2))
    depth = rng.uniform(4, 8, size=n)
    cam = np.column_stack([(uv[:, 0] - K[0, 2]) / K[0, 0], (uv[:, 1] - K[1, 2]) / K[1, 1], np.ones(n)]) * depth[:, None]
    R = random_rotation(rng)
    t = rng.uniform(-2, 2, size=3)
    X = (cam - t) @ R  # world points: R X + t = cam
    obs, truth = corrupt(rng, project(K, R, t, X), noise, outliers)
    return dict(K=K, R=R, t=t, X=X, px=obs, truth=truth, depth=float(depth.mean()))


def structured_problem(rng, kind, n, noise, outliers):
    K = camera_matrix(60.0)
    if kind == "facade":
        side = int(np.ceil(np.sqrt(n)))
        g = np.array([(i, j) for i in range(side) for j in range(side)][:n], float) / (side - 1) * 4 - 2
        X = np.column_stack([g, np.zeros(n)])  # plane z = 0, unit spacing, right angles
        C = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), -6.0])  # camera centre
    elif kind == "ring":
        ang = rng.uniform(-np.pi / 2, np.pi / 2, size=n)
        X = np.column_stack([2 * np.cos(ang), 2 * np.sin(ang), np.zeros(n)])
        C = np.array([-2.0, 0.0, rng.uniform(4, 6)])  # on the cylinder through the ring
    else:  # symmetric: mirror pairs about the plane y = 0 through the camera
        half = rng.uniform([-2, 0.2, -1], [2, 2, 1], size=(n - n // 2, 3))
        X = np.vstack([half, half[: n // 2] * [1, -1, 1]])
        C = np.array([0.0, 0.0, -7.0])
    target = X.mean(axis=0)
    z = target - C
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 1, 0], z) if abs(z[1]) < 0.9 else np.cross([1.0, 0, 0], z)
    x /= np.linalg.norm(x)
    R = np.vstack([x, np.cross(z, x), z])
    t = -R @ C
    depth = (X @ R.T + t)[:, 2]
    obs, truth = corrupt(rng, project(K, R, t, X), noise, outliers)
    return dict(K=K, R=R, t=t, X=X, px=obs, truth=truth, depth=float(depth.mean()))


def run_p3p(pb, thr):
    e = p3p.estimate_absolute_pose(pb["px"], pb["X"], K=pb["K"], threshold=thr, seed=0, **BUDGET)
    return (e.R, e.t, e.inliers, e.iterations) if e.found else (None, None, np.zeros(len(pb["X"]), bool), e.iterations)


def run_poselib(pb, thr):
    import poselib

    K = pb["K"]
    cam = {"model": "PINHOLE", "width": WIDTH, "height": HEIGHT, "params": [K[0, 0], K[1, 1], K[0, 2], K[1, 2]]}
    opt = {"max_reproj_error": thr, "max_iterations": BUDGET["max_iterations"], "min_iterations": BUDGET["min_iterations"],
           "success_prob": BUDGET["success_probability"], "seed": 0}
    pose, info = poselib.estimate_absolute_pose(pb["px"], pb["X"], cam, opt, {"loss_scale": thr})
    return pose.R, pose.t, np.asarray(info["inliers"], bool), info["iterations"]


def run_cv2(flag):
    def run(pb, thr):
        import cv2

        ok, rvec, tvec, inl = cv2.solvePnPRansac(
            pb["X"], pb["px"], pb["K"], None, iterationsCount=BUDGET["max_iterations"], reprojectionError=thr,
            confidence=BUDGET["success_probability"], flags=flag,
        )
        mask = np.zeros(len(pb["X"]), bool)
        if not ok or inl is None:
            return None, None, mask, -1
        mask[inl.ravel()] = True
        return cv2.Rodrigues(rvec)[0], tvec.ravel(), mask, -1

    return run


def methods():
    import cv2

    return {
        "p3p": run_p3p,
        "poselib": run_poselib,
        "cv2 P3P": run_cv2(cv2.SOLVEPNP_P3P),
        "cv2 AP3P": run_cv2(cv2.SOLVEPNP_AP3P),
        "cv2 ITERATIVE": run_cv2(cv2.SOLVEPNP_ITERATIVE),
    }


def evaluate(pb, result, seconds):
    R, t, mask, iters = result
    truth = pb["truth"]
    recall = float((mask & truth).sum() / max(1, truth.sum()))
    if R is None:
        return dict(success=False, rot=np.inf, trans=np.inf, recall=recall, iterations=iters, ms=1e3 * seconds)
    c = np.clip((np.trace(np.asarray(R).T @ pb["R"]) - 1) / 2, -1, 1)
    rot = float(np.degrees(np.arccos(c)))
    trans = float(100 * np.linalg.norm(np.asarray(t) - pb["t"]) / pb["depth"])
    return dict(success=rot < 1 and trans < 1, rot=rot, trans=trans, recall=recall, iterations=iters, ms=1e3 * seconds)


def threshold_for(noise):
    return max(2.0, 3 * noise)


def run_config(rng, make, noise, k, names):
    runs = {m: [] for m in names}
    fns = methods()
    for _ in range(k):
        pb = make(rng)
        thr = threshold_for(noise)
        for m in names:  # interleaved, same problem
            t0 = time.perf_counter()
            res = fns[m](pb, thr)
            runs[m].append(evaluate(pb, res, time.perf_counter() - t0))
    return runs


def summary(runs):
    ok = [r["success"] for r in runs]
    return dict(
        success=float(np.mean(ok)),
        rot=float(np.median([r["rot"] for r in runs])),
        trans=float(np.median([r["trans"] for r in runs])),
        recall=float(np.mean([r["recall"] for r in runs])),
        iterations=float(np.mean([r["iterations"] for r in runs])) if runs[0]["iterations"] >= 0 else None,
        ms=float(np.mean([r["ms"] for r in runs])),
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", type=int, default=8, help="problems per configuration (default 8)")
    ap.add_argument("--quick", action="store_true", help="N in {20, 100} only, 3 problems per configuration")
    ap.add_argument("--json", type=Path, help="also write every per-configuration summary here")
    add_docs_argument(ap)
    args = ap.parse_args()
    k = 3 if args.quick else args.problems
    names = list(methods())
    rng = np.random.default_rng(2026)
    configs = []
    for n in ((20, 100) if args.quick else (20, 100, 1000)):
        for outliers in (0.0, 0.25, 0.5, 0.75):
            for noise in (0.0, 0.5, 2.0):
                for fov in (60.0, 120.0):
                    configs.append((f"random N={n} out={outliers:g} σ={noise:g} fov={fov:g}", "random", noise,
                                    lambda r, n=n, fov=fov, noise=noise, o=outliers: random_problem(r, n, fov, noise, o)))
    for kind in ("facade", "ring", "symmetric"):
        for outliers in (0.0, 0.25, 0.5):
            configs.append((f"{kind} N=100 out={outliers:g} σ=0.5", kind, 0.5,
                            lambda r, kind=kind, o=outliers: structured_problem(r, kind, 100, 0.5, o)))
    results = {}
    total = len(configs)
    for i, (label, family, noise, make) in enumerate(configs, 1):
        runs = run_config(rng, make, noise, k, names)
        results[label] = dict(family=family, **{m: summary(runs[m]) for m in names})
        print(f"\r[{i}/{total}] {label:<45}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))

    def pooled(labels):
        rows = []
        for m in names:
            s = [results[lab][m] for lab in labels]
            its = [x["iterations"] for x in s if x["iterations"] is not None]
            rows.append([
                m, f"{100 * np.mean([x['success'] for x in s]):.1f}%", f"{np.median([x['rot'] for x in s]):.3g}",
                f"{np.median([x['trans'] for x in s]):.3g}", f"{100 * np.mean([x['recall'] for x in s]):.1f}%",
                f"{np.mean(its):.0f}" if its else "—", f"{np.mean([x['ms'] for x in s]):.2f}",
            ])
        return rows

    headers = ["method", "success", "median rot. err (°)", "median transl. err (% depth)", "inlier recall", "iterations", "ms / problem"]
    body = [
        f"{k} problems per configuration, threshold max(2, 3σ) px, budget {BUDGET['max_iterations']} iterations "
        f"(min {BUDGET['min_iterations']}), confidence {BUDGET['success_probability']}; the same problems for every "
        "method, run one after another. Medians are of the per-configuration medians; p3p's time includes the "
        "Python layer (validation, undistortion).",
        "",
    ]
    fams = {"random": "All random configurations", "facade": "Façade grid (right angles, equal spacing, collinear triples)",
            "ring": "Ring (camera on every triple's danger cylinder)", "symmetric": "Mirror-symmetric layout"}
    for fam, title in fams.items():
        labels = [lab for lab in results if results[lab]["family"] == fam]
        body += [f"**{title}** ({len(labels)} configurations)", "", table(headers, pooled(labels)), ""]
    by_n = []
    for n in ((20, 100) if args.quick else (20, 100, 1000)):
        labels = [lab for lab in results if lab.startswith(f"random N={n} ")]
        row = [str(n)]
        for m in names:
            row.append(f"{100 * np.mean([results[lab][m]['success'] for lab in labels]):.1f}% / {np.mean([results[lab][m]['ms'] for lab in labels]):.2f} ms")
        by_n.append(row)
    body += ["**Random scenes by N** (success / ms per problem)", "", table(["N"] + names, by_n), ""]
    publish("absolute_pose_bench", "Absolute pose with outliers (RANSAC)", "\n".join(body), args.write_docs)


if __name__ == "__main__":
    main()
