"""Certified counts (p3p.certify, certify_batch, solve_certified) against the exact oracle."""

from __future__ import annotations

import zlib

import numpy as np
import pytest

import p3p
from p3p.scenes import DEGENERATE_LAYOUTS, degenerate_scene, random_scene

DELTAS = [0.0, 1e-9, 1e-3]


def _exact(b, X):
    try:
        return p3p.exact_pose_count(b, X)
    except ValueError:
        return None


CASES = [("random", 0.0)] + [(layout, delta) for layout in DEGENERATE_LAYOUTS for delta in DELTAS]


@pytest.mark.parametrize("layout, delta", CASES)
def test_a_certified_count_is_the_exact_count(layout, delta):
    rng = np.random.default_rng(zlib.crc32(f"{layout} {delta}".encode()))
    for _ in range(25):
        sc = random_scene(rng) if layout == "random" else degenerate_scene(rng, layout, delta)
        c = p3p.certify(sc.bearings, sc.points)
        if not c.critical:
            assert c.count == _exact(sc.bearings, sc.points), (layout, delta, sc)
        exact = p3p.certify(sc.bearings, sc.points, exact_fallback=True)
        assert exact.count == _exact(sc.bearings, sc.points)
        assert exact.exact == c.critical


def test_random_scenes_are_certified():
    rng = np.random.default_rng(1)
    B, X = [], []
    for fov in (60.0, 120.0):
        for _ in range(3000):
            sc = random_scene(rng, fov_deg=fov)
            B.append(sc.bearings)
            X.append(sc.points)
    out = p3p.certify_batch(np.array(B), np.array(X))
    assert (out.counts >= 0).mean() >= 0.999
    assert set(np.unique(out.reasons[out.counts < 0])) <= {int(r) for r in p3p.Critical}


@pytest.mark.parametrize("delta", [0.0, 1e-16, 1e-12, 1e-8])
def test_the_danger_cylinder_is_decided_in_double_double(delta):
    # Two solutions within ~1e-8 of each other: the proof in double-double decides nearly
    # all of these (its cubic root polished to double-double, certify_pencil), never wrongly.
    rng = np.random.default_rng(zlib.crc32(f"cylinder {delta}".encode()))
    scenes = [degenerate_scene(rng, "danger_cylinder", delta) for _ in range(200)]
    certs = [p3p.certify(sc.bearings, sc.points) for sc in scenes]
    assert sum(c.critical for c in certs) <= 4, delta  # at most 2%
    for sc, c in zip(scenes, certs):
        if not c.critical:
            assert c.count == _exact(sc.bearings, sc.points), sc


@pytest.mark.parametrize("d", [1e-3, 1e-5, 1e-7, 1e-9])
@pytest.mark.parametrize("pair", [(0, 1), (0, 2), (1, 2)])
def test_nearly_coincident_points_are_certified(d, pair):
    # |XY| = d of the scene: all four solutions near one line, Delta below its rounding,
    # the count proved by two real boxes and a non-real pair (complex_box.hpp); A next to
    # C by the relabelled instance (certify_in_double_double).
    rng = np.random.default_rng(zlib.crc32(f"coincident {d} {pair}".encode()))
    certified = 0
    i, j = pair
    for _ in range(100):
        sc = random_scene(rng)
        X = sc.points.copy()
        u = rng.normal(size=3)
        X[j] = X[i] + d * np.linalg.norm(X - X.mean(0), axis=1).max() * u / np.linalg.norm(u)
        cam = X @ sc.R.T + sc.t
        b = cam / np.linalg.norm(cam, axis=1, keepdims=True)
        c = p3p.certify(b, X)
        s = p3p.solve_certified(b, X)
        assert (s.certificate.count, s.certificate.critical) == (c.count, c.critical)
        exact = _exact(b, X)
        # (A next to C at 1e-5: 165 of 191 poses were missed; any pair at 1e-7: a quarter.)
        assert len(p3p.solve(b, X)) == exact, (b, X)
        if not c.critical:
            certified += 1
            assert c.count == exact == len(s.poses), (b, X)
    if d >= 1e-5:  # below, the proof in double-double is critical (never wrong)
        assert certified >= 98, certified


def test_batch_rows_equal_single_calls_and_fallback_fills_critical_rows():
    rng = np.random.default_rng(2)
    scenes = [degenerate_scene(rng, "danger_cylinder", d) for d in (0.0, 1e-9, 1e-3) for _ in range(6)]
    scenes += [random_scene(rng) for _ in range(12)]
    B = [s.bearings for s in scenes]
    X = [s.points for s in scenes]
    # Exact double roots (integer danger cylinder, camera over a point of x^2 + y^2 = 25):
    # critical at every precision.
    D = np.array([[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]])
    for h in (7.0, 3.0, 11.0):
        B.append(D - [3.0, -4, h])
        X.append(D)
    B, X = np.array(B), np.array(X)
    out = p3p.certify_batch(B, X)
    for i in range(len(B)):
        c = p3p.certify(B[i], X[i])
        assert out.counts[i] == (-1 if c.critical else c.count)
        assert out.certificate(i) == c and p3p.Critical(out.reasons[i]) is c.reason
    assert (out.counts[-3:] < 0).all()
    full = p3p.certify_batch(B, X, exact_fallback=True)
    assert (full.exact == (out.counts < 0)).all()
    assert [int(n) for n in full.counts] == [_exact(b, x) for b, x in zip(B, X)]
    one_thread = p3p.certify_batch(B, X, threads=1)
    assert (one_thread.counts == out.counts).all()


def test_batch_row_problems_are_statuses_and_float32_is_float64():
    X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])
    B = np.array([X, X, X])
    P = np.array([X, X, [[0.0, 0, 4], [1, 0, 5], [2, 0, 6]]])
    B[1, 0] = np.nan
    out = p3p.certify_batch(B, P)
    assert out.counts.tolist() == [2, -1, -1]
    assert out.status.tolist() == [p3p.Status.OK, p3p.Status.NON_FINITE_BEARING, p3p.Status.COLLINEAR_POINTS]
    assert out.reasons[1] == p3p.Critical.INVALID_INPUT
    f32 = p3p.certify_batch(X[None].astype(np.float32), X[None].astype(np.float32))
    assert f32.counts.tolist() == [2]


def test_invalid_input_raises_like_solve():
    X = np.array([[0.0, 0, 4], [1, 0, 5], [2, 0, 6]])
    with pytest.raises(ValueError, match="collinear"):
        p3p.certify(X, X)
    with pytest.raises(ValueError, match="shape"):
        p3p.certify(X[:2], X[:2])


def test_solve_certified_returns_poses_and_certificate():
    X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])
    res = p3p.solve_certified(X, X)
    assert isinstance(res, p3p.CertifiedSolve)
    assert res.certificate == p3p.Certificate(2, False, p3p.Critical.NONE, False, p3p.Status.OK)
    assert res.certificate.label == "certified" and res.certificate.reason.label == "certified"
    assert len(res.poses) == 2 and not any(P.boundary or P.near_double for P in res.poses)
    plain = p3p.solve(X, X)
    assert all(not P.boundary and not P.near_double for P in plain)


def _bearings_from(points, centre):
    return points - centre


def test_an_exact_double_root_is_critical_and_flagged():
    # Integer danger cylinder: camera over a point of the circumcircle x^2 + y^2 = 25.
    X = np.array([[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]])
    b = _bearings_from(X, np.array([3.0, -4, 7]))
    c = p3p.certify(b, X)
    assert c.critical and c.reason is p3p.Critical.NEAR_DOUBLE and c.label == "near_double"
    res = p3p.solve_certified(b, X)
    assert any(P.near_double for P in res.poses)
    decided = p3p.certify(b, X, exact_fallback=True)
    assert decided == p3p.Certificate(_exact(b, X), False, p3p.Critical.NEAR_DOUBLE, True, p3p.Status.OK)
    assert decided.label == "exact"


@pytest.mark.parametrize("row, reason", [(0, "depth_near_zero"), (2, "near_infinity")])
def test_a_camera_at_a_world_point_is_critical(row, reason):
    # The depth of A (x = 0) or of C (x, y -> infinity) is exactly 0 (integer data, exact
    # differences); the bearing of that point is then any direction.
    X = np.array([[1.0, 2, 0], [10, 1, 40], [-3, 10, 50]])
    b = _bearings_from(X, X[row])
    b[row] = [5.0, -2, 100]
    c = p3p.certify(b, X)
    assert c.critical and c.reason.label == reason
    assert p3p.certify(b, X, exact_fallback=True).count == _exact(b, X)
    # Either side of the boundary, the camera moved by a few rounding steps along the
    # bearing: certified counts are exact, the rest critical for that reason.
    for step in (-4, -1, 1, 4):
        centre = X[row] + step * np.spacing(100.0) * np.array([5.0, -2, 100]) / 100
        bb = _bearings_from(X, centre)
        bb[row] = b[row]
        cc = p3p.certify(bb, X)
        assert cc.label in ("certified", reason, "near_double")
        if not cc.critical:
            assert cc.count == _exact(bb, X)


def test_scale_does_not_change_the_certificate():
    X = np.array([[0.1, 0.2, 4.0], [1, 0.1, 4], [-0.3, 1, 5]])
    ref = p3p.certify(X, X)
    for s in (1e-250, 1e-20, 1e20, 1e250):
        assert p3p.certify(X / s, X * s) == ref
