"""The count certified under noise (include/p3p/noise.hpp, p3p.certify(..., noise=)): sound
by the exact oracle on perturbations within the noise (random, at the corners of the
angles' box, along a direction that changes the count), on random scenes and on every
degenerate family; noise 0 is the plain certificate; the danger cylinder is critical and
solve(noise=) gives its camera back; the stability radius brackets the count's change."""

from __future__ import annotations

import math

import numpy as np
import pytest
from flint import fmpq

import p3p
from p3p.certify import stability_radius, stability_radius_pixels
from p3p.scenes.synthetic import random_scene

from families import FAMILIES


def turned(b: np.ndarray, directions: np.ndarray, angle: float) -> np.ndarray:
    """Each unit bearing turned by ``angle`` towards its direction (made tangent)."""
    u = b / np.linalg.norm(b, axis=1)[:, None]
    w = directions - np.sum(directions * u, axis=1)[:, None] * u
    return np.cos(angle) * u + np.sin(angle) * (w / np.linalg.norm(w, axis=1)[:, None])


def perturbations(b: np.ndarray, sigma: float, rng: np.random.Generator, n_random: int = 2):
    """Bearings each turned by an angle just below sigma: towards and away from the other
    two in all 8 sign patterns (the corners of the angles' box), and in random directions."""
    t = sigma * (1 - 1e-9)
    u = b / np.linalg.norm(b, axis=1)[:, None]
    others = np.array([u[(i + 1) % 3] + u[(i + 2) % 3] for i in range(3)])
    for signs in np.ndindex(2, 2, 2):
        yield turned(b, (2 * np.array(signs)[:, None] - 1) * others, t)
    for _ in range(n_random):
        yield turned(b, rng.normal(size=(3, 3)), t)


def check_sound(b, X, sigma, rng, n_random=2) -> int:
    """Asserts that every perturbation within sigma has the certified count; returns how
    many were compared (0 when the noise certificate is critical)."""
    cert = p3p.certify(b, X, noise=sigma)
    if cert.critical:
        return 0
    compared = 0
    for bp in perturbations(b, sigma, rng, n_random):
        assert p3p.exact_pose_count(bp, X) == cert.count, (sigma, b.tolist(), X.tolist(), bp.tolist())
        compared += 1
    assert p3p.exact_pose_count(b, X) == cert.count
    return compared


@pytest.mark.parametrize("sigma", [1e-5, 1e-4, 1e-3])
def test_sound_on_random_scenes(sigma):
    rng = np.random.default_rng(int(-math.log10(sigma)))
    compared = 0
    for _ in range(25):
        s = random_scene(rng, 60.0)
        compared += check_sound(s.bearings, s.points, sigma, rng)
    assert compared > 0


def instance_of(params, rng):
    """A float instance (bearings, points) with the exact parameters of `params` up to
    rounding: unit bearings from the Gram matrix of the angles, a triangle with sides 1,
    sqrt(a), sqrt(b); None where the parameters are not realisable."""
    a, b, p, q, r = (float(v) for v in (params.a, params.b, params.p, params.q, params.r))
    G = np.array([[1, r / 2, q / 2], [r / 2, 1, p / 2], [q / 2, p / 2, 1]])
    w, V = np.linalg.eigh(G)
    if w[0] < -1e-12:
        return None
    bearings = V * np.sqrt(np.clip(w, 0, None))  # rows u_i with u_i . u_j = G_ij
    ab, bc, ac = 1.0, math.sqrt(a), math.sqrt(b)
    x = (ab * ab + ac * ac - bc * bc) / (2 * ab)
    h2 = ac * ac - x * x
    if not h2 > 1e-12:
        return None
    X = np.array([[0.0, 0, 0], [ab, 0, 0], [x, math.sqrt(h2), 0]])
    R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    X = X @ R.T + rng.normal(size=3)
    try:
        p3p.certify(bearings, X)
    except ValueError:
        return None
    return bearings, X


@pytest.mark.parametrize("family", FAMILIES, ids=lambda f: f.__name__)
def test_sound_on_degenerate_families(family):
    rng = np.random.default_rng(7)
    for _ in range(3):
        inst = None
        for _attempt in range(20):
            inst = instance_of(family(rng), rng)
            if inst is not None:
                break
        if inst is None:
            continue
        b, X = inst
        for sigma in (1e-7, 1e-4):
            try:
                check_sound(b, X, sigma, rng, n_random=1)
            except p3p.InfiniteSolutions:
                pass


def danger_cylinder():
    D = np.array([[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]])
    c = np.array([3.0, -4, 7])
    b = D - c
    return b / np.linalg.norm(b, axis=1)[:, None], D, c


def test_danger_cylinder_is_critical_and_solve_gives_its_camera():
    b, D, c = danger_cylinder()
    assert p3p.certify(b, D).count == 2  # the normalised float instance: the pair is complex
    cert = p3p.certify(b, D, noise=1e-9)
    assert cert.critical and cert.reason == p3p.Critical.NEAR_DOUBLE
    plain = p3p.solve(b, D)
    assert not any(np.allclose(P.camera_center, c, atol=1e-5) for P in plain)
    poses = p3p.solve(b, D, noise=1e-9)
    extra = [P for P in poses if getattr(P, "within_noise", False)]
    assert extra and all(P.near_double for P in extra)
    assert any(np.allclose(P.camera_center, c, atol=1e-5) for P in extra)
    assert len(poses) == len(plain) + len(extra)


def test_solve_with_noise_on_a_certified_instance_adds_nothing():
    s = random_scene(np.random.default_rng(3), 60.0)
    assert p3p.certify(s.bearings, s.points, noise=1e-7).count is not None
    poses = p3p.solve(s.bearings, s.points, noise=1e-7)
    assert len(poses) == len(p3p.solve(s.bearings, s.points))
    assert not any(getattr(P, "within_noise", False) for P in poses)


def test_noise_zero_is_the_plain_certificate_and_batch_matches():
    rng = np.random.default_rng(5)
    scenes = [random_scene(rng, 60.0) for _ in range(200)]
    B = np.array([s.bearings for s in scenes])
    X = np.array([s.points for s in scenes])
    plain = p3p.certify_batch(B, X)
    zero = p3p.certify_batch(B, X, noise=0.0)
    assert np.array_equal(plain.counts, zero.counts) and np.array_equal(plain.reasons, zero.reasons)
    sig = np.full(len(B), 1e-4)
    sig[::2] = 1e-6
    batch = p3p.certify_batch(B, X, noise=sig, point_noise=1e-6)
    for i in range(0, len(B), 7):
        one = p3p.certify(B[i], X[i], noise=float(sig[i]), point_noise=1e-6)
        assert batch.certificate(i).count == one.count and batch.certificate(i).reason == one.reason
    assert np.mean(p3p.certify_batch(B, X, noise=1e-5).counts >= 0) >= 0.85
    assert p3p.certify(B[0], X[0], noise=0) == p3p.certify(B[0], X[0])


def test_point_noise_is_sound():
    rng = np.random.default_rng(9)
    for _ in range(10):
        s = random_scene(rng, 60.0)
        cert = p3p.certify(s.bearings, s.points, point_noise=1e-4)
        if cert.critical:
            continue
        for _k in range(3):
            X = s.points + rng.uniform(-1e-4, 1e-4, (3, 3)) * (1 - 1e-9)
            assert p3p.exact_pose_count(s.bearings, X) == cert.count


def test_arguments():
    X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])
    with pytest.raises(ValueError):
        p3p.certify(X, X, noise=-1e-3)
    with pytest.raises(ValueError):
        p3p.certify(X, X, noise=float("nan"))
    with pytest.raises(TypeError):
        p3p.certify(X, X, noise=True)
    with pytest.raises(ValueError):
        p3p.certify(X, X, noise=1e-3, exact_fallback=True)
    with pytest.raises(ValueError):
        p3p.certify(X, X * 0, noise=1e-3)  # coincident points: not an instance
    with pytest.raises(ValueError):
        p3p.certify_batch(X[None], X[None], noise=np.array([1e-3, 1e-3]))


def test_stability_radius_brackets_the_change():
    rng = np.random.default_rng(11)
    for _ in range(4):
        s = random_scene(rng, 60.0)
        r = stability_radius(s.bearings, s.points)
        assert 0 < r.lower <= r.upper
        assert p3p.certify(s.bearings, s.points, noise=r.lower).count == r.count
        if math.isfinite(r.upper):
            assert r.witness_count != r.count
            assert p3p.exact_pose_count(r.witness, s.points) == r.witness_count
            u = r.witness / np.linalg.norm(r.witness, axis=1)[:, None]
            angles = np.arccos(np.clip(np.sum(u * s.bearings, axis=1), -1, 1))
            assert np.max(angles) <= r.upper * (1 + 1e-6)
    b, D, _ = danger_cylinder()
    r = stability_radius(b, D)
    assert r.lower < 1e-9 and r.upper < 1e-6


def test_stability_radius_pixels():
    rng = np.random.default_rng(12)
    s = random_scene(rng, 60.0)
    K = np.array([[800.0, 0, 320], [0, 700, 240], [0, 0, 1]])
    cam = s.bearings / s.bearings[:, 2:3]
    uv = cam[:, :2] @ K[:2, :2].T + K[:2, 2]
    r_px = stability_radius_pixels(uv, s.points, K)
    r = stability_radius(p3p.bearings_from_pixels(uv, K), s.points)
    assert r_px.lower == pytest.approx(r.lower * 700, rel=1e-9)
    assert r_px.lower <= r_px.upper


def test_noise_sweep_matches_the_batch_certificate(tmp_path):
    from p3p import _core
    from p3p.scale.sweep import run_noise_sweep

    rows = run_noise_sweep([60.0], [1e-4], 3000, chunk=1000)
    B, X = _core.random_scenes(0, 0, 3000, 60.0, 1.0, 10.0)
    batch = p3p.certify_batch(B, X, noise=1e-4)
    assert rows[0]["ambiguous"] == int(np.sum(batch.counts < 0))
    assert rows[0]["counts"] == [int(np.sum(batch.counts == k)) for k in range(5)]
    assert rows[0]["interval"][0] <= rows[0]["share"] <= rows[0]["interval"][1]
    assert run_noise_sweep([60.0], [1e-4], 3000, chunk=700)[0]["counts"] == rows[0]["counts"]  # chunking changes nothing


def test_sweep_command_with_noise(capsys, tmp_path):
    from p3p.cli import main

    assert main(["sweep", "--n", "2000", "--fov", "60", "--noise", "0.5", "--focal", "800", "--json"]) == 0
    rows = __import__("json").loads(capsys.readouterr().out)
    assert rows[0]["sigma"] == pytest.approx(0.5 / 800) and rows[0]["n"] == 2000
    with pytest.raises(SystemExit):
        main(["sweep", "--n", "100", "--noise", "-1"])
    pytest.importorskip("matplotlib")
    from p3p.plots import plot_noise_sweep

    assert plot_noise_sweep(rows, tmp_path / "noise.png").stat().st_size > 0
