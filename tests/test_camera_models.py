"""COLMAP/PoseLib camera dicts: projection against PoseLib's, undistortion round trips
(the fisheye beyond 90°), pixels beyond a fold excluded and counted, the dict's checks, and
absolute pose with each model. The fisheye-with-outliers comparison with PoseLib is here
too; the timed comparison is bench/posebench_bench.py."""

import numpy as np
import pytest

import p3p
from p3p.camera import CAMERA_MODELS, camera_bearings, camera_pixels
from p3p.scenes import rotation_from_quaternion

CAMERAS = {
    "SIMPLE_PINHOLE": [500, 320, 240],
    "PINHOLE": [500, 510, 320, 240],
    "SIMPLE_RADIAL": [500, 320, 240, -0.1],
    "RADIAL": [500, 320, 240, -0.1, 0.02],
    "OPENCV": [500, 510, 320, 240, -0.1, 0.02, 0.001, -0.002],
    "OPENCV_FISHEYE": [190, 195, 320, 240, 0.02, -0.01, 0.003, -0.0005],
    "FULL_OPENCV": [500, 510, 320, 240, -0.1, 0.02, 0.001, -0.002, 0.001, 0.01, 0.002, 0.0005],
}


def camera(model):
    return {"model": model, "width": 640, "height": 480, "params": CAMERAS[model]}


def camera_points(rng, model, n):
    if model == "OPENCV_FISHEYE":  # every direction up to 100° from the axis
        th = rng.uniform(0, np.radians(100), n)
        ph = rng.uniform(0, 2 * np.pi, n)
        d = np.column_stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
    else:
        d = np.column_stack([rng.uniform(-0.55, 0.55, (n, 2)), np.ones(n)])
    return d * rng.uniform(1, 8, (n, 1))


def test_every_model_is_listed():
    assert set(CAMERAS) == set(CAMERA_MODELS)


@pytest.mark.parametrize("model", sorted(CAMERAS))
def test_projection_agrees_with_poselib(model):
    poselib = pytest.importorskip("poselib")
    rng = np.random.default_rng(1)
    c = camera_points(rng, model, 300)
    c = c[c[:, 2] > 0.05 * np.linalg.norm(c, axis=1)]  # PoseLib projects x/z
    px, ok = camera_pixels(c, camera(model))
    assert ok.all()
    ref = poselib.Camera(model, CAMERAS[model], 640, 480).project(c[:, :2] / c[:, 2:])
    assert np.abs(px - ref).max() < 1e-9


@pytest.mark.parametrize("model", sorted(CAMERAS))
def test_bearings_of_projected_points_are_their_rays(model):
    rng = np.random.default_rng(2)
    c = camera_points(rng, model, 500)
    px, ok = camera_pixels(c, camera(model))
    assert ok.all()
    b, okb = camera_bearings(px, camera(model))
    assert okb.all()
    assert np.abs(b - c / np.linalg.norm(c, axis=1, keepdims=True)).max() < 1e-10
    assert np.abs(p3p.bearings_from_pixels(px, camera(model)) - b).max() == 0


def test_a_pixel_beyond_the_fold_is_excluded_and_counted():
    # Barrel distortion k = -0.4: x_d = x (1 - 0.4 x^2) turns back at |x| = 0.913, x_d = 0.608;
    # a pixel further out than that has no undistorted point in the one-to-one region.
    cam = {"model": "SIMPLE_RADIAL", "width": 1000, "height": 1000, "params": [400, 500, 500, -0.4]}
    far = [[500 + 400 * 0.7, 500]]  # x_d = 0.7
    b, ok = camera_bearings(far, cam)
    assert not ok[0] and not b.any()
    with pytest.raises(ValueError, match="row 0 .* cannot be undistorted"):
        p3p.bearings_from_pixels(far, cam)
    rng = np.random.default_rng(3)
    R, t = rotation_from_quaternion(rng.normal(size=4)), np.array([0.1, 0.2, 0.3])
    c = np.column_stack([rng.uniform(-0.6, 0.6, (40, 2)), np.ones(40)]) * rng.uniform(2, 6, (40, 1))
    px, _ = camera_pixels(c, cam)
    px[[4, 9]] = [[500 + 400 * 0.7, 500], [500, 500 - 400 * 0.65]]
    est = p3p.estimate_absolute_pose(px, (c - t) @ R, camera=cam, threshold=1.0)
    assert est.found and est.excluded == 2 and est.statistics.not_undistorted == 2
    assert est.num_inliers == 38 and not est.inliers[[4, 9]].any()
    assert np.abs(est.R - R).max() < 1e-9


def test_the_dict_is_checked():
    px = np.zeros((3, 2))
    for bad, message in [
        ({"model": "KANNALA", "params": [1, 2, 3]}, "not one of"),
        ({"model": "PINHOLE", "params": [1, 2, 3]}, "takes 4 params, got 3"),
        ({"model": "PINHOLE", "params": [1, 2, 3, np.nan]}, "NaN"),
        ({"model": "PINHOLE", "params": [0, 1, 3, 4]}, "positive"),
        ({"model": "PINHOLE", "params": [1, 1, 3, 4], "focal": 2}, "unknown keys"),
        ({"model": "PINHOLE", "params": [1, 1, 3, 4], "width": -3}, "width"),
        ({"params": [1, 1, 3, 4]}, "needs 'model'"),
    ]:
        with pytest.raises(ValueError, match=message):
            camera_bearings(px, bad)
    with pytest.raises(ValueError, match="no dist"):
        p3p.bearings_from_pixels(px, camera("OPENCV"), [0.1, 0, 0, 0])
    with pytest.raises(ValueError, match="not both"):
        p3p.estimate_absolute_pose(px, np.eye(3), K=np.eye(3), camera=camera("OPENCV"), threshold=1.0)


@pytest.mark.parametrize("model", ["OPENCV_FISHEYE", "FULL_OPENCV"])
def test_solve_pixels_takes_a_camera_dict(model):
    rng = np.random.default_rng(4)
    c = camera_points(rng, model, 3)
    R, t = rotation_from_quaternion(rng.normal(size=4)), rng.uniform(-1, 1, 3)
    px, _ = camera_pixels(c, camera(model))
    poses = p3p.solve_pixels(px, (c - t) @ R, camera(model))
    assert any(np.abs(P.R - R).max() < 1e-8 and np.abs(P.t - t).max() < 1e-8 for P in poses)


def scene(rng, cam, n=100, noise=1.0, outliers=0.4):
    """Pixels spread over the image (their rays at depths 2–10), a random pose, Gaussian
    noise, then a share of the pixels replaced by uniform ones."""
    px = rng.uniform([0, 0], [cam["width"], cam["height"]], size=(3 * n, 2))
    b, ok = camera_bearings(px, cam)
    b, px = b[ok][:n], px[ok][:n]
    c = b * rng.uniform(2, 10, (n, 1))
    R, t = rotation_from_quaternion(rng.normal(size=4)), rng.uniform(-1, 1, 3)
    obs = px + rng.normal(scale=noise, size=px.shape) if noise else px.copy()
    bad = rng.permutation(n)[: int(outliers * n)]
    obs[bad] = rng.uniform([0, 0], [cam["width"], cam["height"]], size=(bad.size, 2))
    return obs, (c - t) @ R, R, t, np.linalg.norm(c, axis=1).mean()


@pytest.mark.parametrize("model", sorted(CAMERAS))
def test_noiseless_pose_with_each_model(model):
    obs, X, R, t, _ = scene(np.random.default_rng(5), camera(model), noise=0.0, outliers=0.3)
    est = p3p.estimate_absolute_pose(obs, X, camera=camera(model), threshold=1.0, seed=1)
    assert est.found and est.num_inliers == 70
    assert np.abs(est.R - R).max() < 1e-9 and np.abs(est.t - t).max() < 1e-8
    R1, t1 = p3p.refine_pose(est.R @ rotation_from_quaternion([1, 0.01, 0, 0]), est.t + 0.01, obs[est.inliers],
                             X[est.inliers], camera=camera(model), threshold=1.0)
    assert np.abs(R1 - R).max() < 1e-9 and np.abs(t1 - t).max() < 1e-8


def success(R, t, Re, te, depth):
    rot = np.degrees(np.arccos(np.clip((np.trace(R.T @ Re) - 1) / 2, -1, 1)))
    return rot < 1.0 and np.linalg.norm(te - t) < 0.01 * depth


def test_fisheye_with_40_percent_outliers_at_least_as_often_as_poselib():
    poselib = pytest.importorskip("poselib")
    cam = camera("OPENCV_FISHEYE")
    rng = np.random.default_rng(6)
    ours = theirs = 0
    trials = 40
    for k in range(trials):
        obs, X, R, t, depth = scene(rng, cam, n=100, noise=1.0, outliers=0.4)
        est = p3p.estimate_absolute_pose(obs, X, camera=cam, threshold=4.0, seed=k, min_iterations=100)
        ours += est.found and success(R, t, est.R, est.t, depth)
        pose, _ = poselib.estimate_absolute_pose(obs, X, cam, {"max_reproj_error": 4.0, "min_iterations": 100}, {})
        theirs += success(R, t, pose.R, pose.t, depth)
    assert ours >= 0.9 * trials and ours >= theirs


def test_p3p_solve_takes_a_camera_file(tmp_path, capsys):
    import json

    from p3p.cli import main

    cam = camera("OPENCV_FISHEYE")
    rng = np.random.default_rng(7)
    rows = []
    truths = []
    for _ in range(3):
        c = camera_points(rng, "OPENCV_FISHEYE", 3)
        R, t = rotation_from_quaternion(rng.normal(size=4)), rng.uniform(-1, 1, 3)
        px, _ = camera_pixels(c, cam)
        rows.append({"pixels": px.tolist(), "points": ((c - t) @ R).tolist()})
        truths.append((R, t))
    (tmp_path / "camera.json").write_text(json.dumps(cam))
    (tmp_path / "problems.json").write_text(json.dumps(rows))
    assert main(["solve", str(tmp_path / "problems.json"), "--camera", str(tmp_path / "camera.json"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for record, (R, t) in zip(out, truths):
        assert any(np.abs(np.array(p["t"]) - t).max() < 1e-8 for p in record["poses"])
    (tmp_path / "bad.json").write_text(json.dumps({"model": "FISHEYE9", "params": []}))
    assert main(["solve", str(tmp_path / "problems.json"), "--camera", str(tmp_path / "bad.json")]) == 2
    assert "not one of" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["solve", str(tmp_path / "problems.json"), "--camera", str(tmp_path / "camera.json"), "--K", "1", "1", "0", "0"])


def test_the_posebench_benchmark_runs(tmp_path):
    # A smoke test of bench/posebench_bench.py --quick: every method answers every query and
    # the table has a row per dataset and method (its numbers are docs/benchmarks.md's).
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    pytest.importorskip("poselib")
    pytest.importorskip("cv2")
    root = Path(__file__).resolve().parents[1]
    # (The p3p this interpreter imports, installed or on PYTHONPATH, as the other tests.)
    out = subprocess.run([sys.executable, str(root / "bench" / "posebench_bench.py"), "--quick", "--json", str(tmp_path / "r.json")],
                         capture_output=True, text=True, env=dict(os.environ), timeout=300)
    assert out.returncode == 0, out.stderr
    rows = [line.split(" | ")[1] for line in out.stdout.splitlines() if line.startswith("| ") and " cm) | " in line]
    assert sorted(rows) == sorted(["p3p", "poselib", "opencv AP3P"] * 4)
    runs = json.loads((tmp_path / "r.json").read_text())
    assert len(runs) == 4 and all(len(q) == 2 for d in runs.values() for o in d.values() for q in o.values())
