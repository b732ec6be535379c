"""Geometry at the boundary: validation, parameters, poses, and exact ground-truth poses."""

import numpy as np
import pytest
from flint import fmpq

import p3p
from p3p.exact import count_physical_solutions
from p3p.geometry import quaternion_from_rotation
from p3p.scenes import random_rational_scene, random_scene, rotation_from_quaternion


def _pose_error(P, R, t):
    rot = np.abs(P.R - R).max()
    trans = np.abs(P.t - t).max() / max(1.0, np.linalg.norm(t))
    return max(rot, trans)


def _sensitivity(sc, poses, rng, delta=1e-9):
    """Largest observed pose change per unit input change (finite differences on the inputs)."""
    worst = 0.0
    for _ in range(4):
        bearings = sc.bearings + delta * rng.normal(size=(3, 3))
        points = sc.points + delta * np.abs(sc.points).max() * rng.normal(size=(3, 3))
        moved = p3p.exact_poses(bearings, points)
        for P in poses:
            if moved:
                worst = max(worst, min(_pose_error(Q, P.R, P.t) for Q in moved) / delta)
    return worst


def test_round_trip_design_pose_is_among_exact_poses_on_3000_scenes():
    rng = np.random.default_rng(12)
    flat_misses = 0
    for i in range(3000):
        sc = random_scene(rng, fov_deg=60.0 if i % 2 else 120.0)
        poses = p3p.exact_poses(sc.bearings, sc.points)
        error = min(_pose_error(P, sc.R, sc.t) for P in poses)
        if error < 1e-12:
            continue
        # The float data is the design scene rounded to ~1e-16; near a double solution
        # (danger cylinder) that rounding alone moves the exact pose of the float data by
        # about sensitivity * 1e-16. Such scenes must still match to that level.
        flat_misses += 1
        kappa = _sensitivity(sc, poses, np.random.default_rng(i))
        assert error < 64 * np.finfo(float).eps * kappa, (i, error, kappa)
    assert flat_misses <= 3, flat_misses


def test_exact_poses_are_rounded_once_from_high_precision():
    rng = np.random.default_rng(13)
    for _ in range(100):
        sc = random_scene(rng)
        lo = p3p.exact_poses(sc.bearings, sc.points, bits=120)
        hi = p3p.exact_poses(sc.bearings, sc.points, bits=240)
        for P, Q in zip(lo, hi):
            assert np.all(np.abs(P.R - Q.R) <= np.spacing(np.abs(Q.R)) + 1e-300)
            assert np.all(np.abs(P.t - Q.t) <= np.spacing(np.abs(Q.t)) + 1e-300)


def test_exact_poses_are_proper_rotations_with_positive_depths():
    rng = np.random.default_rng(14)
    for _ in range(200):
        sc = random_scene(rng, fov_deg=120.0)
        for P in p3p.exact_poses(sc.bearings, sc.points):
            assert np.allclose(P.R @ P.R.T, np.eye(3), atol=1e-14)
            assert np.linalg.det(P.R) > 0
            cam = sc.points @ P.R.T + P.t
            depths = np.einsum("ij,ij->i", cam, sc.bearings)
            assert np.all(depths > 0)
            assert np.allclose(cam / np.linalg.norm(cam, axis=1, keepdims=True), sc.bearings, atol=1e-12)


def test_rational_scene_design_solution_is_in_an_oracle_box():
    rng = np.random.default_rng(15)
    for _ in range(300):
        rs = random_rational_scene(rng)
        res = count_physical_solutions(p3p.exact_params_from_correspondences(rs.bearings, rs.points))
        boxes = res.separate_boxes(80)
        hits = [b for b in boxes if b[0][0] <= rs.x <= b[0][1] and b[1][0] <= rs.y <= b[1][1]]
        assert len(hits) == 1


def test_poses_from_solutions_recovers_the_design_pose():
    rng = np.random.default_rng(16)
    for _ in range(200):
        sc = random_scene(rng)
        res = count_physical_solutions(p3p.params_from_correspondences(sc.bearings, sc.points)[:5])
        poses = p3p.poses_from_solutions(sc.bearings, sc.points, [s.approx() for s in res.solutions])
        assert min(_pose_error(P, sc.R, sc.t) for P in poses) < 1e-8


def test_float_params_match_definitions():
    rng = np.random.default_rng(17)
    sc = random_scene(rng)
    prm = p3p.params_from_correspondences(sc.bearings * 3.0, sc.points)  # unnormalised on purpose
    A, B, C = sc.points
    xa, xb, xc = sc.bearings
    expected = [
        np.sum((C - B) ** 2) / np.sum((B - A) ** 2),
        np.sum((C - A) ** 2) / np.sum((B - A) ** 2),
        2 * xb @ xc,
        2 * xa @ xc,
        2 * xa @ xb,
    ]
    assert np.allclose(prm[:5], expected, rtol=1e-14, atol=1e-14)
    p, q, r = expected[2:]
    assert prm.coplanarity == pytest.approx(p * p + q * q + r * r - p * q * r - 4, abs=1e-13)


def test_exact_params_need_rational_cosines():
    with pytest.raises(ValueError, match="not a rational square"):
        p3p.exact_params_from_correspondences([[1, 1, 1], [0, 0, 1], [0, 1, 1]], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    prm = p3p.exact_params_from_correspondences([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    assert prm.as_tuple() == (fmpq(2), fmpq(1), 0, 0, 0)


def test_bearings_from_pixels():
    K = np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]])
    b = p3p.bearings_from_pixels([[320, 240], [820, 240]], K)
    assert np.allclose(b, [[0, 0, 1], [np.sqrt(0.5), 0, np.sqrt(0.5)]])
    with pytest.raises(ValueError, match="shape"):
        p3p.bearings_from_pixels([[1, 2, 3]], K)
    with pytest.raises(ValueError, match="upper triangular"):
        p3p.bearings_from_pixels([[1, 2]], np.zeros((3, 3)))
    with pytest.raises(ValueError, match="upper triangular"):
        p3p.bearings_from_pixels([[1, 2]], K.T)  # a transposed K is no camera matrix
    with pytest.raises(ValueError, match="focal lengths"):
        p3p.bearings_from_pixels([[1, 2]], np.diag([-500.0, 500, 1]))
    # OpenCV's (N, 1, 2) shape; zero distortion coefficients change nothing.
    px = np.array([[[320.0, 240]], [[820, 240]]])
    assert np.allclose(p3p.bearings_from_pixels(px, K, dist=[0, 0, 0, 0]), b)


GOOD_B = [[0, 0, 1], [0.1, 0, 1], [0, 0.1, 1]]
GOOD_X = [[0, 0, 5], [1, 0, 5], [0, 1, 6]]


@pytest.mark.parametrize(
    "bearings, points, message",
    [
        ([[0, 0, 1], [0, 0, 1]], GOOD_X, r"bearings must have shape \(3, 3\)"),
        ([[0, 0, 0], [0.1, 0, 1], [0, 0.1, 1]], GOOD_X, "bearing A .* zero vector"),
        ([[0, 0, np.nan], [0.1, 0, 1], [0, 0.1, 1]], GOOD_X, "NaN or inf"),
        (GOOD_B, [[0, 0, 5], [0, 0, 5], [0, 1, 6]], "A and B coincide"),
        (GOOD_B, [[0, 0, 0], [1, 1, 1], [2, 2, 2]], "collinear"),
        (GOOD_B, [[0, 0, np.inf], [1, 0, 5], [0, 1, 6]], "NaN or inf"),
        (GOOD_B, "abc", "numeric array"),
    ],
)
def test_validation_names_the_problem(bearings, points, message):
    with pytest.raises(ValueError, match=message):
        p3p.params_from_correspondences(bearings, points)
    with pytest.raises(ValueError, match=message):
        p3p.exact_poses(bearings, points)


def test_pose_conventions():
    q = np.array([0.9, 0.1, -0.3, 0.2])
    R = rotation_from_quaternion(q)
    P = p3p.Pose(R, np.array([1.0, 2.0, 3.0]))
    assert np.allclose(P.quaternion, q / np.linalg.norm(q))
    assert np.allclose(P.R @ P.camera_center + P.t, 0)
    for _ in range(50):
        qq = np.random.default_rng(_).normal(size=4)
        qq /= np.linalg.norm(qq)
        qq *= np.sign(qq[0])
        assert np.allclose(quaternion_from_rotation(rotation_from_quaternion(qq)), qq)


def test_params_batch_binding_checks_shapes():
    from p3p import _core

    with pytest.raises((ValueError, TypeError)):
        _core.params_batch(np.zeros((2, 3, 3)), np.zeros((3, 3, 3)))
    with pytest.raises(TypeError):
        _core.params_batch(np.zeros((2, 2, 3)), np.zeros((2, 2, 3)))


def test_lemma_8_counterexample_and_the_exact_angle_comparisons():
    from p3p.papers import gao_geometric as geometric

    pt = ("4/13", "5/13", "81/50", "-3/25", "-71/100")  # docs/errata.md, Section 5
    assert geometric.lemma_8_holds(pt) == ["A"] and geometric.real_camera_angles(pt)
    assert p3p.count_physical_solutions(pt).count == 2
    # α = A exactly (p = 2 cos A on the equilateral triangle) is not "α > A".
    assert not geometric.exceeds_triangle_angle((1, 1, 1, 1, 1), "A")
    assert geometric.exceeds_triangle_angle((1, 1, "99/100", 1, 1), "A")
    assert not geometric.exceeds_triangle_angle((1, 1, "101/100", 1, 1), "A")


def _distorted_pixels(x, y, K, d):
    """OpenCV's forward model (k1 k2 p1 p2 k3), written out: the pixels of normalised (x, y)."""
    k1, k2, p1, p2, k3 = d
    r2 = x * x + y * y
    f = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd, yd = x * f + 2 * p1 * x * y + p2 * (r2 + 2 * x * x), y * f + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    return np.stack([K[0, 0] * xd + K[0, 2], K[1, 1] * yd + K[1, 2]], axis=1)


def test_undistortion_inverts_opencvs_model_or_says_it_cannot():
    K = np.array([[700.0, 0, 330], [0, 690, 250], [0, 0, 1]])
    d = [-0.2, 0.05, 0.001, -0.002, 0.01]
    rng = np.random.default_rng(4)
    x, y = rng.uniform(-0.6, 0.6, 500), rng.uniform(-0.5, 0.5, 500)
    px = _distorted_pixels(x, y, K, d)
    xy, ok = p3p.camera.undistorted_normalized(px, K, d)
    assert ok.all() and np.abs(xy - np.stack([x, y], axis=1)).max() < 1e-12
    b = p3p.bearings_from_pixels(px, K, d)
    ray = np.stack([x, y, np.ones_like(x)], axis=1)
    assert np.abs(b - ray / np.linalg.norm(ray, axis=1)[:, None]).max() < 1e-12
    # Strong barrel distortion far out: the model folds over, and the pixel is reported.
    far = _distorted_pixels(np.array([3.0]), np.array([0.0]), K, [-0.5, 0, 0, 0, 0])
    assert not p3p.camera.undistorted_normalized(far, K, [-0.5, 0, 0, 0])[1][0]
    with pytest.raises(ValueError, match="cannot be undistorted"):
        p3p.bearings_from_pixels(far, K, [-0.5, 0, 0, 0])
    with pytest.raises(ValueError, match="NaN"):
        p3p.bearings_from_pixels(px[:2], K, [np.nan, 0, 0, 0])


def test_solve_pixels_in_one_call_equals_bearings_then_solve():
    K = np.array([[800.0, 0, 320], [0, 800, 240], [0, 0, 1]])
    X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])
    for d in (None, [0.1, 0.01, 0.001, -0.002], np.array([0.1, 0.01, 0.001, -0.002, 0, 0, 0, 0])):
        px = _distorted_pixels(X[:, 0] / X[:, 2], X[:, 1] / X[:, 2], K, [0] * 5 if d is None else list(d[:4]) + [0])
        fast = p3p.solve_pixels(px, X, K, d)
        slow = p3p.solve(p3p.bearings_from_pixels(px.tolist(), K.tolist(), None if d is None else list(d)), X)
        assert len(fast) == len(slow) == 2
        for P, Q in zip(fast, slow):
            assert np.array_equal(P.R, Q.R) and np.array_equal(P.t, Q.t)
        assert any(np.allclose(P.R, np.eye(3), atol=1e-9) and np.allclose(P.t, 0, atol=1e-9) for P in fast)
    skewed = K.copy()
    skewed[0, 1] = 5.0  # skew: a pinhole matrix, without distortion
    assert len(p3p.solve_pixels(px, X, skewed)) >= 1
    with pytest.raises(ValueError, match="skew"):
        p3p.solve_pixels(px, X, skewed, [0.1, 0, 0, 0])
    with pytest.raises(ValueError, match="upper triangular"):
        p3p.solve_pixels(px, X, K.T)
    with pytest.raises(ValueError, match="4, 5 or 8"):
        p3p.solve_pixels(px, X, K, [0.1, 0.2])
