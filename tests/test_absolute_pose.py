"""p3p.estimate_absolute_pose / p3p.refine_pose: pose recovery with outliers, determinism,
bad input. The side-by-side comparison with PoseLib and OpenCV is bench/absolute_pose_bench.py."""

import numpy as np
import pytest

import p3p
from p3p.scenes import rotation_from_quaternion

K = np.array([[500.0, 0, 320], [0, 520, 240], [0, 0, 1]])


def rotation(rng) -> np.ndarray:
    return rotation_from_quaternion(rng.normal(size=4))


def problem(seed, n=80, outliers=0.3, noise=0.0):
    rng = np.random.default_rng(seed)
    uv = rng.uniform([0, 0], [640, 480], size=(n, 2))
    depth = rng.uniform(3, 9, size=n)
    cam = np.column_stack([(uv[:, 0] - 320) / 500, (uv[:, 1] - 240) / 520, np.ones(n)]) * depth[:, None]
    R, t = rotation(rng), rng.uniform(-3, 3, size=3)
    X = (cam - t) @ R
    px = (cam[:, :2] / cam[:, 2:]) * [500, 520] + [320, 240]
    px += rng.normal(scale=noise, size=px.shape) if noise else 0
    bad = rng.permutation(n)[: int(outliers * n)]
    px[bad] = rng.uniform([0, 0], [640, 480], size=(bad.size, 2))
    truth = np.ones(n, bool)
    truth[bad] = False
    return px, X, R, t, truth


def rotation_error_deg(A, B):
    return np.degrees(np.arccos(np.clip((np.trace(A.T @ B) - 1) / 2, -1, 1)))


def assert_rotation(R):
    assert np.allclose(R.T @ R, np.eye(3), atol=1e-12) and np.linalg.det(R) > 0


@pytest.mark.parametrize("seed", range(5))
def test_noiseless_problems_with_outliers_give_the_pose_and_the_inliers(seed):
    px, X, R, t, truth = problem(seed, outliers=0.4)
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=1.0, seed=seed)
    assert est.found
    assert_rotation(est.R)
    assert np.abs(est.R - R).max() < 1e-9 and np.abs(est.t - t).max() < 1e-8
    assert np.array_equal(est.inliers, truth) and est.num_inliers == truth.sum()
    assert set(est.sample) <= set(np.flatnonzero(truth))


@pytest.mark.parametrize("seed", range(5))
def test_noisy_problems_with_outliers_give_the_pose(seed):
    px, X, R, t, truth = problem(100 + seed, n=200, outliers=0.5, noise=0.5)
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, seed=0)
    assert est.found
    assert rotation_error_deg(est.R, R) < 0.3
    assert np.linalg.norm(est.t - t) < 0.02 * np.linalg.norm(X.mean(axis=0) @ R.T + t)
    assert (est.inliers & truth).sum() >= 0.97 * truth.sum()
    assert (est.inliers & ~truth).sum() <= 3  # outliers within 2 px of their true place by chance


def test_bearings_all_around_the_camera():
    # An omnidirectional camera: bearings in every direction, threshold as an angle.
    rng = np.random.default_rng(7)
    n = 120
    d = rng.normal(size=(n, 3))
    cam = d / np.linalg.norm(d, axis=1, keepdims=True) * rng.uniform(2, 10, size=(n, 1))
    R, t = rotation(rng), rng.uniform(-1, 1, size=3)
    X = (cam - t) @ R
    b = cam * rng.uniform(0.1, 10, size=(n, 1))  # bearings of any length
    b[:40] = rng.normal(size=(40, 3))
    est = p3p.estimate_absolute_pose(b, X, threshold=1e-3, seed=3)
    assert est.found and est.num_inliers == 80
    assert np.abs(est.R - R).max() < 1e-9
    assert not est.inliers[:40].any() and est.inliers[40:].all()


def test_a_fixed_seed_gives_the_same_result():
    px, X, *_ = problem(11, n=150, outliers=0.6, noise=1.0)
    a = p3p.estimate_absolute_pose(px, X, K=K, threshold=3.0, seed=42)
    b = p3p.estimate_absolute_pose(px, X, K=K, threshold=3.0, seed=42)
    assert a.iterations == b.iterations and a.sample == b.sample and a.score == b.score
    assert np.array_equal(a.R, b.R) and np.array_equal(a.t, b.t) and np.array_equal(a.inliers, b.inliers)


def test_all_outliers_give_no_model():
    rng = np.random.default_rng(5)
    px = rng.uniform([0, 0], [640, 480], size=(60, 2))
    X = rng.uniform(-2, 2, size=(60, 3)) + [0, 0, 8]
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, seed=0)
    assert not est.found and est.R is None and est.t is None and not est.inliers.any()
    assert est.iterations == 10000  # the whole budget was searched


def test_bad_input_is_named():
    px, X, *_ = problem(3, n=30)
    with pytest.raises(ValueError, match="at least 3"):
        p3p.estimate_absolute_pose(px[:2], X[:2], K=K, threshold=2.0)
    with pytest.raises(ValueError, match="one per point"):
        p3p.estimate_absolute_pose(px, X[:-1], K=K, threshold=2.0)
    with pytest.raises(ValueError, match="threshold"):
        p3p.estimate_absolute_pose(px, X, K=K, threshold=0.0)
    with pytest.raises(ValueError, match="bearings of shape"):
        p3p.estimate_absolute_pose(px, X, threshold=2.0)  # pixels without K
    with pytest.raises(ValueError, match="loss"):
        p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, loss="l1")
    with pytest.raises(TypeError, match="max_iterations"):
        p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, max_iterations=10.5)
    with pytest.raises(ValueError, match="K"):
        p3p.estimate_absolute_pose(px, X, K=np.eye(2), threshold=2.0)


def test_non_finite_rows_are_excluded_and_change_nothing_else():
    px, X, R, t, truth = problem(21, n=60, outliers=0.25)
    clean = p3p.estimate_absolute_pose(px, X, K=K, threshold=1.0, seed=9)
    px2, X2 = np.insert(px, [5, 17], np.nan, axis=0), np.insert(X, [5, 17], 0.0, axis=0)
    X2[30] = [np.inf, 0, 0]
    px2 = np.delete(px2, 30, axis=0)
    px2 = np.insert(px2, 30, [1.0, 2.0], axis=0)  # a finite pixel whose point is inf
    dirty = p3p.estimate_absolute_pose(px2, X2, K=K, threshold=1.0, seed=9)
    assert dirty.excluded == 3 and not dirty.inliers[[5, 18, 30]].any()
    keep = np.ones(len(X2), bool)
    keep[[5, 18, 30]] = False
    assert np.isfinite(X2[keep]).all()
    ref = p3p.estimate_absolute_pose(px2[keep], X2[keep], K=K, threshold=1.0, seed=9)
    assert np.array_equal(dirty.R, ref.R) and np.array_equal(dirty.inliers[keep], ref.inliers)
    assert clean.found and dirty.found


def test_opencv_shapes_and_distortion():
    cv2 = pytest.importorskip("cv2")
    rng = np.random.default_rng(404)
    _, X, R, t, _ = problem(4, n=100, outliers=0.0)
    dist = np.array([-0.25, 0.08, 0.001, -0.0005, -0.01])
    px, _ = cv2.projectPoints(X, cv2.Rodrigues(R)[0], t, K, dist)  # (N, 1, 2)
    px[:20] = rng.uniform([0, 0], [640, 480], size=(20, 1, 2))
    est = p3p.estimate_absolute_pose(px, X, K=K, dist=dist, threshold=1.0, seed=0)
    assert est.found and est.num_inliers == 80
    assert rotation_error_deg(est.R, R) < 1e-6


def test_any_scale_of_the_world_gives_the_same_rotation():
    px, X, R, t, _ = problem(8, n=50, outliers=0.2, noise=0.3)
    base = p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, seed=1)
    for s in (1e-6, 1e6):
        est = p3p.estimate_absolute_pose(px, X * s, K=K, threshold=2.0, seed=1)
        assert np.abs(est.R - base.R).max() < 1e-7 and np.array_equal(est.inliers, base.inliers)
        assert np.allclose(est.t, base.t * s, rtol=1e-6, atol=1e-9 * s)


def test_a_facade_with_collinear_triples():
    # A planar grid: many minimal samples are collinear (rejected by their status).
    g = np.array([(i, j) for i in range(8) for j in range(8)], float)
    X = np.column_stack([g, np.zeros(64)]) - [3.5, 3.5, 0]
    R, t = np.eye(3), np.array([0.2, -0.1, 9.0])
    cam = X @ R.T + t
    px = (cam[:, :2] / cam[:, 2:]) * [500, 520] + [320, 240]
    px[::5] += 40.0
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=1.0, seed=0)
    truth = np.ones(64, bool)
    truth[::5] = False
    assert est.found and np.array_equal(est.inliers, truth)
    assert np.abs(est.R - R).max() < 1e-9


def test_refine_pose_moves_a_perturbed_pose_to_the_truth():
    px, X, R, t, truth = problem(13, n=60, outliers=0.0)
    w = np.array([0.02, -0.01, 0.015])
    th = np.linalg.norm(w)
    Kx = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]) / th
    dR = np.eye(3) + np.sin(th) * Kx + (1 - np.cos(th)) * Kx @ Kx
    R1, t1 = p3p.refine_pose(dR @ R, t + 0.05, px, X, K=K, threshold=2.0)
    assert_rotation(R1)
    assert np.abs(R1 - R).max() < 1e-8 and np.abs(t1 - t).max() < 1e-7
    # With outliers the Cauchy loss keeps them from pulling the pose far.
    px[:12] += np.random.default_rng(1).uniform(-80, 80, size=(12, 2))
    R2, t2 = p3p.refine_pose(dR @ R, t + 0.05, px, X, K=K, threshold=2.0)
    assert rotation_error_deg(R2, R) < 1e-2
    R3, _ = p3p.refine_pose(dR @ R, t + 0.05, px, X, K=K, threshold=2.0, loss="squared")
    assert rotation_error_deg(R3, R) > 10 * rotation_error_deg(R2, R)
    with pytest.raises(ValueError, match="rotation"):
        p3p.refine_pose(2 * R, t, px, X, K=K, threshold=2.0)


def test_solve_pixels_agrees_with_opencv_solvep3p():
    cv2 = pytest.importorskip("cv2")
    _, X, R, t, _ = problem(31, n=3, outliers=0.0)
    dist = np.array([0.05, -0.01, 0.0, 0.0])
    px, _ = cv2.projectPoints(X, cv2.Rodrigues(R)[0], t, K, dist)  # (3, 1, 2)
    poses = p3p.solve_pixels(px, X, K, dist)
    assert any(np.abs(P.R - R).max() < 1e-8 and np.abs(P.t - t).max() < 1e-7 for P in poses)
    n, rvecs, tvecs = cv2.solveP3P(X, px, K, dist, flags=cv2.SOLVEPNP_P3P)
    for rv, tv in zip(rvecs, tvecs):  # every OpenCV pose is one of ours
        Rc = cv2.Rodrigues(rv)[0]
        assert any(np.abs(P.R - Rc).max() < 1e-6 for P in poses)
    with pytest.raises(ValueError, match="3 points"):
        p3p.solve_pixels(np.zeros((4, 2)), X, K)


def rotation_vector(R):
    """The log of a rotation (independent of the core's: the axis from the antisymmetric part)."""
    th = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return v / 2 if th < 1e-12 else v * th / (2 * np.sin(th))


def mahalanobis2(est, R, t):
    """(w, dt) of the true pose, R = exp([w]x) R_est, t = t_est + dt, in est.covariance's metric."""
    v = np.concatenate([rotation_vector(R @ est.R.T), t - est.t])
    return v @ np.linalg.solve(est.covariance, v)


def test_the_covariance_is_calibrated_at_one_pixel():
    # chi^2 with 6 degrees of freedom has mean 6; 60 draws put the mean within 6 +- 1.1 at
    # one standard error of ~0.45 (with sigma estimated a little above 6).
    d2 = []
    for k in range(60):
        px, X, R, t, _ = problem(300 + k, n=100, outliers=0.2, noise=1.0)
        X = X + [40.0, -25.0, 10.0]  # the world origin far from the points: dt's frame matters
        t = t - R @ [40.0, -25.0, 10.0]
        est = p3p.estimate_absolute_pose(px, X, K=K, threshold=4.0, seed=k)
        assert est.covariance.shape == (6, 6) and np.allclose(est.covariance, est.covariance.T, rtol=1e-9, atol=0)
        assert np.all(np.linalg.eigvalsh(est.covariance) > 0) and 0.8 < est.sigma < 1.2
        d2.append(mahalanobis2(est, R, t))
    assert 3.6 <= np.mean(d2) <= 9.6


def test_the_covariance_of_bearings_is_calibrated_in_radians():
    rng = np.random.default_rng(17)
    d2 = []
    for k in range(60):
        d = rng.normal(size=(80, 3))
        cam = d / np.linalg.norm(d, axis=1, keepdims=True) * rng.uniform(2, 10, size=(80, 1))
        R, t = rotation(rng), rng.uniform(-1, 1, size=3)
        X = (cam - t) @ R
        b = cam / np.linalg.norm(cam, axis=1, keepdims=True)
        e = rng.normal(size=b.shape)
        b = b + 1e-3 * (e - np.sum(e * b, axis=1, keepdims=True) * b)  # 1 mrad per axis of the tangent plane
        est = p3p.estimate_absolute_pose(b, X, threshold=5e-3, seed=k, sigma=1e-3)
        assert est.sigma == 1e-3
        d2.append(mahalanobis2(est, R, t))
    assert 3.6 <= np.mean(d2) <= 9.6


def test_sigma_scales_the_covariance_and_no_refinement_has_none():
    px, X, *_ = problem(41, n=100, outliers=0.2, noise=1.0)
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=4.0)
    given = p3p.estimate_absolute_pose(px, X, K=K, threshold=4.0, sigma=2.0)
    assert np.allclose(given.covariance, est.covariance * (2.0 / est.sigma) ** 2, rtol=1e-9)
    assert p3p.estimate_absolute_pose(px, X, K=K, threshold=4.0, refine=False).covariance is None
    with pytest.raises(ValueError, match="sigma"):
        p3p.estimate_absolute_pose(px, X, K=K, threshold=4.0, sigma=-1.0)


def test_the_results_users_reach_for():
    cv2 = pytest.importorskip("cv2")
    px, X, R, t, truth = problem(42, n=80, outliers=0.3)
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=1.0, seed=2)
    assert np.array_equal(est.inlier_indices, np.flatnonzero(est.inliers))
    assert np.allclose(est.quaternion, p3p.Pose(est.R, est.t).quaternion, atol=1e-14)
    assert est.quaternion[0] >= 0 and abs(np.linalg.norm(est.quaternion) - 1) < 1e-15
    assert np.allclose(est.camera_centre, -est.R.T @ est.t, atol=1e-14)
    assert np.abs(cv2.Rodrigues(est.rvec)[0] - est.R).max() < 1e-12
    ok, rvec, tvec = cv2.solvePnP(X[truth], px[truth], K, None, flags=cv2.SOLVEPNP_ITERATIVE)
    assert np.abs(rvec.ravel() - est.rvec).max() < 1e-6
    s = est.statistics
    assert s.iterations == est.iterations >= 50 and s.refinements >= 2 and s.time > 0
    assert s.inlier_ratio == est.num_inliers / 80 and s.score == est.score and s.excluded == 0


def test_rvec_near_a_half_turn():
    cv2 = pytest.importorskip("cv2")
    px, X, R, t, _ = problem(43, n=40, outliers=0.0)
    flip = rotation_from_quaternion([1e-9, 1, 2, 2])  # a rotation by pi - 2e-9
    R, t = flip, np.array([0.0, 0.0, 0.0])
    cam = np.column_stack([rng_uv(40), np.ones(40)]) * np.linspace(3, 6, 40)[:, None]
    X = (cam - t) @ R
    est = p3p.estimate_absolute_pose(cam[:, :2] / cam[:, 2:] * [500, 520] + [320, 240], X, K=K, threshold=1.0)
    assert np.abs(cv2.Rodrigues(est.rvec)[0] - est.R).max() < 1e-9 and np.linalg.norm(est.rvec) <= np.pi


def rng_uv(n):
    return np.random.default_rng(n).uniform(-0.5, 0.5, (n, 2))


def test_an_initial_pose_refined_only():
    px, X, R, t, truth = problem(44, n=100, outliers=0.3, noise=0.5)
    start = p3p.Pose(rotation_from_quaternion([1, 0.001, -0.001, 0.0005]) @ R, t + 0.005)  # a tracker's last pose
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, initial_pose=start, max_iterations=0, min_iterations=0)
    assert est.found and est.iterations == 0 and est.sample is None
    full = p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, seed=0)
    assert np.abs(est.R - full.R).max() < 1e-9 and np.array_equal(est.inliers, full.inliers)
    with pytest.raises(ValueError, match=r"max_iterations must be in \[1,"):
        p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, max_iterations=0)


def test_an_initial_pose_seeds_the_sampling():
    px, X, R, t, truth = problem(45, n=100, outliers=0.3)
    good = p3p.estimate_absolute_pose(px, X, K=K, threshold=1.0, initial_pose=(R, t), min_iterations=0)
    # the stopping rule starts from the initial pose's 70% of inliers: 3 log(1e-4) / log(1 - 0.7^3)
    assert good.found and good.sample is None and good.iterations == 66
    assert np.array_equal(good.inliers, truth)
    wrong = (rotation_from_quaternion([0, 1, 0, 0]) @ R, t + 5)
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=1.0, initial_pose=wrong, seed=3)
    assert est.found and est.sample is not None and np.abs(est.R - R).max() < 1e-9


def test_the_winning_sample_reports_its_certified_stability_radius():
    rng = np.random.default_rng(5)
    X = rng.uniform(-1, 1, (60, 3)) + [0, 0, 6]
    K = np.array([[500.0, 0, 320], [0, 400, 240], [0, 0, 1]])
    px = (X / X[:, 2:]) @ K.T
    px = px[:, :2] + rng.normal(0, 0.3, (60, 2))
    est = p3p.estimate_absolute_pose(px, X, K=K, threshold=2.0, seed=3)
    assert est.found and est.sample is not None and est.sample_stability > 0
    rows = list(est.sample)
    b = p3p.bearings_from_pixels(px[rows], K)
    count = p3p.certify(b, X[rows]).count
    # Pixels to radians by the smaller focal length: certified at that noise, not far beyond.
    assert p3p.certify(b, X[rows], noise=est.sample_stability / 400).count == count
    assert est.sample_stability == pytest.approx(p3p.certified_noise_radius(b, X[rows]) * 400, rel=1e-6)
    bearings = X / np.linalg.norm(X, axis=1)[:, None]
    est_b = p3p.estimate_absolute_pose(bearings, X, threshold=1e-3, seed=3)
    rows = list(est_b.sample)
    assert est_b.sample_stability == pytest.approx(p3p.certified_noise_radius(bearings[rows], X[rows]))
