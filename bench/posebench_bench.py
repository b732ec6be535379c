"""Absolute pose in PoseBench's form: camera-centre AUC at three thresholds, median rotation
and position errors and time per query, p3p against PoseLib and OpenCV on the same
synthetic queries made to imitate PoseBench's datasets.

    python bench/posebench_bench.py [--queries K] [--quick] [--json FILE] [--write-docs]

Datasets (each query: 200 correspondences, Gaussian pixel noise, then a share of 10, 30, 50,
70 or 90% of them replaced by uniform random pixels):
  indoor    7-Scenes-like: a Kinect-like PINHOLE 640×480, f = 525, depths 0.5–4 m, σ = 1 px;
  outdoor   Cambridge-like: SIMPLE_RADIAL 1920×1080, f = 1670, k = −0.02, depths 5–60 m, σ = 1.5 px;
  fisheye   OPENCV_FISHEYE 640×480, f = 190 (about 92° from the axis at the image's sides, 115° in
            its corners), depths 0.5–8 m, σ = 1 px;
  facade    the outdoor camera 12–35 m before a planar façade (a 1 m grid of window corners, yaw up
            to ±40°, pitch up to ±15°), σ = 1.5 px.
Every method gets the same pixels, points, camera, inlier threshold (4 px; 6 px outdoors and
on the façade) and budget (10 000 iterations at most, 100 at least, confidence 0.9999):
p3p.estimate_absolute_pose(camera=...), poselib.estimate_absolute_pose with the same camera
dict (its bundle loss scale the threshold), cv2.solvePnPRansac (SOLVEPNP_AP3P) with K and
the distortion (the fisheye's pixels undistorted first by cv2.fisheye.undistortPoints, the
threshold divided by the focal length). Camera-centre error |c − c_true| (m), rotation
error (°); AUC at τ is the mean over queries of max(0, 1 − e/τ) (the area under the recall
curve up to τ, PoseBench's measure), a failed query counting as an infinite error. Time per
query: the wall time of the Python call, each library's own layer included.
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
from p3p.camera import camera_bearings, camera_pixels  # noqa: E402
from p3p.scenes import rotation_from_quaternion  # noqa: E402

BUDGET = dict(max_iterations=10000, min_iterations=100, success_probability=0.9999)
OUTLIERS = (0.1, 0.3, 0.5, 0.7, 0.9)
N = 200

INDOOR = {"model": "PINHOLE", "width": 640, "height": 480, "params": [525.0, 525.0, 319.5, 239.5]}
OUTDOOR = {"model": "SIMPLE_RADIAL", "width": 1920, "height": 1080, "params": [1670.0, 960.0, 540.0, -0.02]}
FISHEYE = {"model": "OPENCV_FISHEYE", "width": 640, "height": 480, "params": [190.0, 190.0, 320.0, 240.0, 0.02, -0.01, 0.003, -0.0005]}

# name: (camera, depth range m, noise px, threshold px, AUC thresholds m)
DATASETS = {
    "indoor (7-Scenes-like)": (INDOOR, (0.5, 4.0), 1.0, 4.0, (0.02, 0.05, 0.10)),
    "outdoor (Cambridge-like)": (OUTDOOR, (5.0, 60.0), 1.5, 6.0, (0.10, 0.25, 0.50)),
    "fisheye": (FISHEYE, (0.5, 8.0), 1.0, 4.0, (0.02, 0.05, 0.10)),
    "facade": (OUTDOOR, None, 1.5, 6.0, (0.10, 0.25, 0.50)),
}


def corrupted(rng, px, cam, noise, outliers):
    obs = px + rng.normal(scale=noise, size=px.shape)
    bad = rng.permutation(len(px))[: int(round(outliers * len(px)))]
    obs[bad] = rng.uniform([0, 0], [cam["width"], cam["height"]], size=(bad.size, 2))
    return obs


def scattered_query(rng, cam, depths, noise, outliers):
    """Pixels uniform over the image, their rays at uniform depths, a random camera pose."""
    px = rng.uniform([0, 0], [cam["width"], cam["height"]], size=(2 * N, 2))
    rays, ok = camera_bearings(px, cam)
    rays, px = rays[ok][:N], px[ok][:N]
    c = rays * rng.uniform(*depths, size=(N, 1))
    R = rotation_from_quaternion(rng.normal(size=4))
    t = rng.uniform(-1, 1, size=3) * depths[1] / 4
    return dict(X=(c - t) @ R, px=corrupted(rng, px, cam, noise, outliers), R=R, t=t)


def facade_query(rng, cam, noise, outliers):
    """Window corners of a façade (world z = 0, a 1 m grid 40 × 25 m), seen from 12–35 m."""
    g = np.array([(x, y, 0.0) for x in np.arange(-20, 20.5) for y in np.arange(0, 25.5)])
    yaw, pitch = np.radians(rng.uniform(-40, 40)), np.radians(rng.uniform(-15, 15))
    dist = rng.uniform(12, 35)
    target = np.array([rng.uniform(-8, 8), rng.uniform(5, 20), 0.0])
    view = np.array([np.sin(yaw) * np.cos(pitch), np.sin(pitch), np.cos(yaw) * np.cos(pitch)])  # towards the façade
    centre = target - dist * view
    z = view / np.linalg.norm(view)
    x = np.cross([0.0, -1.0, 0.0], z)
    x /= np.linalg.norm(x)
    R = np.array([x, np.cross(z, x), z])  # rows: camera axes in the world
    t = -R @ centre
    c = g @ R.T + t
    px, ok = camera_pixels(c, cam)
    inside = ok & (px[:, 0] >= 0) & (px[:, 0] < cam["width"]) & (px[:, 1] >= 0) & (px[:, 1] < cam["height"])
    idx = rng.permutation(np.flatnonzero(inside))[:N]
    return dict(X=g[idx], px=corrupted(rng, px[idx], cam, noise, outliers), R=R, t=t)


def run_p3p(q, cam, thr):
    e = p3p.estimate_absolute_pose(q["px"], q["X"], camera=cam, threshold=thr, seed=0, **BUDGET)
    return (e.R, e.t, e.iterations) if e.found else (None, None, e.iterations)


def run_poselib(q, cam, thr):
    import poselib

    opt = {"max_reproj_error": thr, "max_iterations": BUDGET["max_iterations"], "min_iterations": BUDGET["min_iterations"],
           "success_prob": BUDGET["success_probability"], "seed": 0}
    pose, info = poselib.estimate_absolute_pose(q["px"], q["X"], cam, opt, {"loss_scale": thr})
    if info["num_inliers"] < 4:
        return None, None, info["iterations"]
    return pose.R, pose.t, info["iterations"]


def run_opencv(q, cam, thr):
    import cv2

    p = cam["params"]
    if cam["model"] == "OPENCV_FISHEYE":
        K = np.array([[p[0], 0, p[2]], [0, p[1], p[3]], [0, 0, 1.0]])
        uv = cv2.fisheye.undistortPoints(q["px"].reshape(-1, 1, 2), K, np.array(p[4:8])).reshape(-1, 2)
        K, dist, px, thr = np.eye(3), None, uv, thr / p[0]
    else:
        f = (p[0], p[0]) if cam["model"] in ("SIMPLE_PINHOLE", "SIMPLE_RADIAL") else (p[0], p[1])
        c = p[1:3] if cam["model"] in ("SIMPLE_PINHOLE", "SIMPLE_RADIAL") else p[2:4]
        K = np.array([[f[0], 0, c[0]], [0, f[1], c[1]], [0, 0, 1.0]])
        dist = np.array([p[3], 0, 0, 0]) if cam["model"] == "SIMPLE_RADIAL" else None
        px = q["px"]
    ok, rvec, tvec, inl = cv2.solvePnPRansac(q["X"], px, K, dist, iterationsCount=BUDGET["max_iterations"],
                                              reprojectionError=thr, confidence=BUDGET["success_probability"],
                                              flags=cv2.SOLVEPNP_AP3P)
    if not ok or inl is None:
        return None, None, -1
    return cv2.Rodrigues(rvec)[0], tvec.ravel(), -1


METHODS = {"p3p": run_p3p, "poselib": run_poselib, "opencv AP3P": run_opencv}


def errors(q, R, t):
    """(rotation error °, camera-centre error m); inf for no pose."""
    if R is None:
        return np.inf, np.inf
    rot = np.degrees(np.arccos(np.clip((np.trace(q["R"].T @ R) - 1) / 2, -1, 1)))
    return float(rot), float(np.linalg.norm(R.T @ t - q["R"].T @ q["t"]))


def auc(pos, tau):
    return float(np.mean(np.maximum(0.0, 1.0 - np.asarray(pos) / tau)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--queries", type=int, default=20, help="queries per dataset and outlier share (default 20)")
    ap.add_argument("--quick", action="store_true", help="2 queries per dataset and outlier share (a smoke test)")
    ap.add_argument("--json", type=Path, help="also write every query's errors and times here")
    add_docs_argument(ap)
    args = ap.parse_args()
    k = 2 if args.quick else args.queries
    methods = dict(METHODS)
    for name, module in (("poselib", "poselib"), ("opencv AP3P", "cv2")):
        try:
            __import__(module)
        except ImportError:
            print(f"{module} not installed: {name} left out", file=sys.stderr)
            del methods[name]
    rng = np.random.default_rng(2027)
    runs = {d: {o: {m: [] for m in methods} for o in OUTLIERS} for d in DATASETS}
    for d, (cam, depths, noise, thr, _) in DATASETS.items():
        for o in OUTLIERS:
            for _ in range(k):
                q = facade_query(rng, cam, noise, o) if depths is None else scattered_query(rng, cam, depths, noise, o)
                for m, run in methods.items():
                    start = time.perf_counter()
                    R, t, iterations = run(q, cam, thr)
                    ms = 1e3 * (time.perf_counter() - start)
                    rot, pos = errors(q, R, t)
                    runs[d][o][m].append(dict(rot=rot, pos=pos, ms=ms, iterations=iterations))
            print(f"\r{d:<26} done", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    if args.json:
        args.json.write_text(json.dumps(runs, indent=1, default=float))

    headers = ["dataset", "method", "AUC @ τ1 / τ2 / τ3 (%)", "median rot. (°)", "median pos. (cm)", "ms / query",
               "iterations"]
    rows = []
    for d, (_, _, _, _, taus) in DATASETS.items():
        for m in methods:
            r = [x for o in OUTLIERS for x in runs[d][o][m]]
            pos = [x["pos"] for x in r]
            its = [x["iterations"] for x in r if x["iterations"] >= 0]
            rows.append([
                f"{d} (τ = {' / '.join(f'{100 * tau:g}' for tau in taus)} cm)", m,
                " / ".join(f"{100 * auc(pos, tau):.1f}" for tau in taus),
                f"{np.median([x['rot'] for x in r]):.3f}", f"{100 * np.median(pos):.2f}",
                f"{np.mean([x['ms'] for x in r]):.2f}", f"{np.mean(its):.0f}" if its else "—",
            ])
    by_share = []
    for o in OUTLIERS:
        row = [f"{100 * o:g}%"]
        for m in methods:
            a = [auc([x["pos"] for x in runs[d][o][m]], DATASETS[d][4][1]) for d in DATASETS]
            ms = [x["ms"] for d in DATASETS for x in runs[d][o][m]]
            row.append(f"{100 * np.mean(a):.1f} / {np.mean(ms):.2f} ms")
        by_share.append(row)
    body = [
        f"{k} queries per dataset and outlier share ({len(OUTLIERS)} shares: {', '.join(f'{100 * o:g}%' for o in OUTLIERS)}), "
        f"{N} correspondences each; the same queries, camera, threshold and budget ({BUDGET['max_iterations']} "
        f"iterations at most, {BUDGET['min_iterations']} at least, confidence {BUDGET['success_probability']}) for "
        "every method. AUC of the camera-centre error at the three thresholds τ of each dataset; medians over all "
        "its queries (a failed query counts as an infinite error); time of the Python call.",
        "",
        table(headers, rows),
        "",
        "**By outlier share** (mean AUC @ τ2 over the datasets / ms per query)",
        "",
        table(["outliers"] + list(methods), by_share),
    ]
    publish("posebench_bench", "Absolute pose in PoseBench's form", "\n".join(body), args.write_docs)


if __name__ == "__main__":
    main()
