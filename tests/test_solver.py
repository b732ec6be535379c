"""The complete solver (include/p3p/solve.hpp) measured against the exact oracle."""

import itertools

import numpy as np
import pytest

import p3p
from p3p.scenes.scoring import Score, poses_match, score_poses
from p3p.scenes import DEGENERATE_LAYOUTS, degenerate_scene, random_scene

DELTAS = [0.0, 1e-12, 1e-9, 1e-6, 1e-3]


def _scenes(n, seed):
    rng = np.random.default_rng(seed)
    return [random_scene(rng, fov_deg=60.0 if i % 2 else 120.0) for i in range(n)]


def _returned(counts, R, t, i):
    return [(R[i, k], t[i, k]) for k in range(int(counts[i]))]


def _satisfies_instance(bearings, points, R, t, tol=1e-9):
    cam = points @ R.T + t
    depth = np.linalg.norm(cam, axis=1)
    u = bearings / np.linalg.norm(bearings, axis=1, keepdims=True)
    return bool(np.all(np.einsum("ij,ij->i", cam, u) > 0) and np.all(np.linalg.norm(cam / depth[:, None] - u, axis=1) < tol))


def test_10000_random_scenes_count_equals_exact_count_and_every_pose_is_true():
    # 10^6 such scenes are checked by bench/solve_bench.py (docs/benchmarks.md).
    scenes = _scenes(10_000, 31)
    B = np.stack([s.bearings for s in scenes])
    X = np.stack([s.points for s in scenes])
    counts, R, t, tangent, status = p3p.solve_batch(B, X)
    assert np.all(status == np.where(counts > 0, p3p.Status.OK, p3p.Status.NO_SOLUTION))
    design_found = 0
    for i, sc in enumerate(scenes):
        got = _returned(counts, R, t, i)
        # Every returned pose solves the float instance, and they are distinct ...
        for Ri, ti in got:
            assert _satisfies_instance(sc.bearings, sc.points, Ri, ti), i
        for a in range(len(got)):
            for b in range(a + 1, len(got)):
                assert np.abs(got[a][0] - got[b][0]).max() + np.abs(got[a][1] - got[b][1]).max() > 1e-9, i
        # ... and there are exactly as many as the exact count: none missed, none spurious.
        assert counts[i] == p3p.exact_pose_count(sc.bearings, sc.points), i
        design_found += score_poses(got, [], (sc.R, sc.t)).design_found
    assert design_found == len(scenes)
    assert not np.any(R[np.arange(4)[None, :] >= counts[:, None]]), "unused slots must be zero"


def test_random_scenes_match_exact_poses_to_1e_9():
    for sc in _scenes(2000, 32):
        truth = [(P.R, P.t) for P in p3p.exact_poses(sc.bearings, sc.points)]
        got = [(P.R, P.t) for P in p3p.solve(sc.bearings, sc.points)]
        s = score_poses(got, truth, rot_tol=1e-9, trans_tol=1e-9)
        assert (s.missed, s.spurious, s.nan) == (0, 0, 0)


@pytest.mark.parametrize("delta", DELTAS, ids=lambda d: f"delta={d:g}")
@pytest.mark.parametrize("layout", sorted(DEGENERATE_LAYOUTS))
def test_degenerate_layouts_lose_nothing(layout, delta):
    rng = np.random.default_rng([sorted(DEGENERATE_LAYOUTS).index(layout), DELTAS.index(delta)])
    total = Score()
    for _ in range(60):
        sc = degenerate_scene(rng, layout, delta)
        truth = [(P.R, P.t) for P in p3p.exact_poses(sc.bearings, sc.points)]
        got = [(P.R, P.t) for P in p3p.solve(sc.bearings, sc.points)]
        total.add(score_poses(got, truth))
    assert (total.missed, total.spurious, total.nan) == (0, 0, 0), (layout, delta, total)
    assert total.found == total.true_poses > 0


def _exact_danger_cylinder_configurations(step=5):
    """Triangles with integer vertices on the circle of radius 5, the camera above another
    integer point of it: exactly representable data with an exact double (or triple)
    solution on the danger cylinder."""
    circle = [(5, 0), (-5, 0), (0, 5), (0, -5), (3, 4), (3, -4), (-3, 4), (-3, -4), (4, 3), (4, -3), (-4, 3), (-4, -3)]
    configs = []
    for tri in itertools.combinations(range(12), 3):
        for c in range(12):
            if c in tri:
                continue
            for h in (2.0, 5.0, 0.5):
                X = np.array([[*circle[i], 0.0] for i in tri])
                if abs(np.cross(X[1] - X[0], X[2] - X[0])[2]) > 1e-9:
                    configs.append((X - np.array([*circle[c], h]), X))
    return configs[::step]


def test_exact_double_and_triple_solutions_are_returned_once_and_flagged():
    configs = _exact_danger_cylinder_configurations()
    assert len(configs) > 1000
    multiple = 0
    for bearings, points in configs:
        truth = p3p.exact_poses(bearings, points)
        got = p3p.solve(bearings, points)
        s = score_poses([(P.R, P.t) for P in got], [(P.R, P.t) for P in truth])
        assert (s.missed, s.spurious, s.nan) == (0, 0, 0)
        assert len(got) == len(truth)
        # Each true solution of multiplicity > 1 comes back once, flagged; simple ones unflagged.
        for P in got:
            (match,) = [Q for Q in truth if poses_match(P.R, P.t, Q.R, Q.t)]
            assert (P.multiplicity > 1) == (match.multiplicity > 1)
        multiple += any(Q.multiplicity > 1 for Q in truth)
    assert multiple == len(configs)


def test_solve_batch_dtypes_threads_and_validation():
    scenes = _scenes(3000, 33)
    B = np.stack([s.bearings for s in scenes])
    X = np.stack([s.points for s in scenes])
    c64, R64, t64, _, _ = p3p.solve_batch(B, X)
    c1, R1, t1, _, _ = p3p.solve_batch(B, X, threads=1)
    assert np.array_equal(c64, c1) and np.array_equal(R64, R1) and np.array_equal(t64, t1)
    c32, R32, t32, _, _ = p3p.solve_batch(B.astype(np.float32), X.astype(np.float32))
    assert R32.dtype == np.float32
    agree = np.mean(c32 == c64)
    assert agree > 0.97, agree
    with pytest.raises(ValueError, match=r"\(N, 3, 3\)"):
        p3p.solve_batch(B[:, :2], X[:, :2])
    with pytest.raises(ValueError, match="instances"):
        p3p.solve_batch(B[:5], X[:6])
    with pytest.raises(ValueError, match="threads"):
        p3p.solve_batch(B, X, threads=0)
    with pytest.raises(TypeError, match="threads"):
        p3p.solve_batch(B, X, threads=2.7)


def test_solve_batch_into_reused_outputs_is_bit_identical():
    scenes = _scenes(700, 36)
    B = np.stack([s.bearings for s in scenes])
    X = np.stack([s.points for s in scenes])
    B[3, 1] = np.nan  # a bad row: a status, as without out=
    for dtype in (np.float64, np.float32):
        b, x = B.astype(dtype), X.astype(dtype)
        fresh = p3p.solve_batch(b, x)
        out = p3p.empty_batch_solution(len(b), dtype)
        for a in out:
            a.fill(7)  # stale contents, as from an earlier batch
        got = p3p.solve_batch(b, x, threads=2, out=out)
        assert got is out and got.status[3] == p3p.Status.NON_FINITE_BEARING
        for name, f, g in zip(fresh._fields, fresh, got):
            assert f.dtype == g.dtype and np.array_equal(f, g), (dtype, name)
    earlier = p3p.solve_batch(B, X)  # an earlier result as the outputs of the next batch
    again = p3p.solve_batch(B[::-1], X[::-1], out=earlier)
    assert again is earlier and np.array_equal(again.R, p3p.solve_batch(B[::-1], X[::-1]).R)
    block = np.zeros(700 * 36)  # bearings stored inside the R the poses would overwrite
    block[: B.size] = B.reshape(-1)
    with pytest.raises(ValueError, match="out.R shares memory with the inputs"):
        p3p.solve_batch(block[: B.size].reshape(B.shape), X, out=earlier._replace(R=block.reshape(700, 4, 3, 3)))


def test_solve_batch_out_is_checked():
    scenes = _scenes(10, 37)
    B = np.stack([s.bearings for s in scenes])
    X = np.stack([s.points for s in scenes])
    with pytest.raises(TypeError, match="BatchSolution"):
        p3p.solve_batch(B, X, out=tuple(p3p.empty_batch_solution(10)))
    with pytest.raises(ValueError, match=r"out.counts must be a \(10,\) int32"):
        p3p.solve_batch(B, X, out=p3p.empty_batch_solution(9))
    with pytest.raises(ValueError, match="out.R must be a .* float64"):
        p3p.solve_batch(B, X, out=p3p.empty_batch_solution(10, np.float32))
    out = p3p.empty_batch_solution(10)
    with pytest.raises(ValueError, match="out.t must be C-contiguous"):
        p3p.solve_batch(B, X, out=out._replace(t=np.empty((10, 4, 6))[:, :, ::2]))
    out.status.flags.writeable = False
    with pytest.raises(ValueError, match="out.status must be C-contiguous and writeable"):
        p3p.solve_batch(B, X, out=out)
    with pytest.raises(ValueError, match="dtype"):
        p3p.empty_batch_solution(3, np.int32)


def test_solve_batch_lanes_equal_single_solves():
    # Double rows run in SIMD lanes (include/p3p/batch.hpp) where the machine has them;
    # random scenes interleaved with degenerate ones put refused lanes beside answered ones.
    # The same counts and tangent flags; the poses bit for bit without lanes, and within
    # rounding (1e-9) of solve's, possibly in another order, where the lanes contract
    # their own products into fused multiply-adds (include/p3p/dispatch.hpp).
    from p3p import _core

    assert _core.batch_lanes_available() in (1, 4, 8)
    rng = np.random.default_rng(41)
    scenes = []
    for i in range(1200):
        layout = sorted(DEGENERATE_LAYOUTS)[i % len(DEGENERATE_LAYOUTS)]
        scenes.append(random_scene(rng) if i % 2 else degenerate_scene(rng, layout, [0.0, 1e-9, 1e-3][i % 3]))
    B = np.stack([s.bearings for s in scenes])
    X = np.stack([s.points for s in scenes])
    out = p3p.solve_batch(B[:1199], X[:1199], threads=1)  # a partial group at the end
    for i in range(1199):
        try:
            poses = p3p.solve(B[i], X[i])
        except ValueError:
            poses = []
        assert out.counts[i] == len(poses), i
        if _core.batch_lanes_available() == 1:
            for k, P in enumerate(poses):
                assert np.array_equal(out.R[i, k], P.R) and np.array_equal(out.t[i, k], P.t), (i, k)
                assert out.tangent[i, k] == (P.multiplicity > 1), (i, k)
            continue
        # Rounding may take another member of the pencil: the same poses in another order.
        unmatched = list(range(len(poses)))
        for k in range(len(poses)):
            match = [
                j for j in unmatched
                if np.abs(out.R[i, k] - poses[j].R).max() <= 1e-9
                and np.abs(out.t[i, k] - poses[j].t).max() <= 1e-9 * np.abs(poses[j].t).max()
                and out.tangent[i, k] == (poses[j].multiplicity > 1)
            ]
            assert match, (i, k)
            unmatched.remove(match[0])


def test_one_bad_row_is_a_status_and_leaves_the_others_bit_identical():
    scenes = _scenes(600, 35)
    B = np.stack([s.bearings for s in scenes])
    X = np.stack([s.points for s in scenes])
    clean = p3p.solve_batch(B, X)
    bad_B, bad_X = B.copy(), X.copy()
    bad_B[3, 0, 0] = np.nan
    bad_B[10, 1] = 0.0
    bad_X[20, 2] = bad_X[20, 1]
    bad_X[30, 1, 2] = np.inf
    bad_X[40, 2] = 2 * bad_X[40, 1] - bad_X[40, 0]  # collinear
    bad_B[50] = bad_B[50, 0]  # three bearings along one ray
    got = p3p.solve_batch(bad_B, bad_X)
    expected = {3: p3p.Status.NON_FINITE_BEARING, 10: p3p.Status.ZERO_BEARING, 20: p3p.Status.COINCIDENT_POINTS,
                30: p3p.Status.NON_FINITE_POINT, 40: p3p.Status.COLLINEAR_POINTS, 50: p3p.Status.PARALLEL_BEARINGS}
    for row, status in expected.items():
        assert got.status[row] == status and got.counts[row] == 0, (row, got.status[row])
    keep = np.setdiff1d(np.arange(len(B)), list(expected))
    for a, b in zip(clean, got):
        assert np.array_equal(a[keep], b[keep])


def test_mixed_dtypes_are_solved_in_float64():
    scenes = _scenes(50, 36)
    B = np.stack([s.bearings for s in scenes])
    X = np.stack([s.points for s in scenes])
    mixed = p3p.solve_batch(B.astype(np.float32), X)
    assert mixed.R.dtype == np.float64
    assert np.array_equal(mixed.counts, p3p.solve_batch(B.astype(np.float32).astype(np.float64), X).counts)


def test_solve_returns_pose_objects_with_conventions():
    sc = _scenes(1, 34)[0]
    poses = p3p.solve(sc.bearings * 7.0, sc.points)  # unnormalised bearings are fine
    best = min(poses, key=lambda P: np.abs(P.R - sc.R).max())
    assert np.allclose(best.R, sc.R, atol=1e-9) and np.allclose(best.t, sc.t, atol=1e-8)
    assert np.allclose(best.R @ best.camera_center + best.t, 0, atol=1e-9)
    w, x, y, z = best.quaternion
    assert w >= 0 and np.isclose(w * w + x * x + y * y + z * z, 1)
    with pytest.raises(ValueError, match="zero vector"):
        p3p.solve(np.zeros((3, 3)), sc.points)


def test_wild_inputs_never_give_nan_or_nonpositive_depths():
    # Random bearings (behind the camera too), scales from 1e-8 to 1e8, nearly collinear
    # points and nearly parallel bearings: the output contract holds for all of them.
    rng = np.random.default_rng(35)
    n = 50_000
    B = rng.normal(size=(n, 3, 3))
    X = rng.normal(size=(n, 3, 3)) * 10.0 ** rng.uniform(-8, 8, (n, 1, 1))
    X[:500, 2] = X[:500, 0] + 0.5 * (X[:500, 1] - X[:500, 0]) + 1e-9 * rng.normal(size=(500, 3))
    B[500:1000, 1] = B[500:1000, 0] + 1e-9 * rng.normal(size=(500, 3))
    counts, R, t, _, _ = p3p.solve_batch(B, X)
    assert np.isfinite(R).all() and np.isfinite(t).all()
    assert counts.max() <= 4 and counts.sum() > 0
    U = B / np.linalg.norm(B, axis=2, keepdims=True)
    for i in np.nonzero(counts)[0]:
        for k in range(counts[i]):
            cam = X[i] @ R[i, k].T + t[i, k]
            assert np.all(np.einsum("ij,ij->i", cam, U[i]) > 0), (i, k)


def test_both_generators_degenerate_branch():
    # Orthogonal rays onto an equilateral triangle (a cube corner): det D1 = det D2 = 0, so
    # the cubic's leading coefficient vanishes in both forms and the generators themselves
    # are the pencil's members (the lead == 0 branch of solve_depths).
    for k in (0.5, 1.0, 3.0):
        X = k * np.eye(3)
        truth = [(P.R, P.t) for P in p3p.exact_poses(np.eye(3), X)]
        got = [(P.R, P.t) for P in p3p.solve(np.eye(3), X)]
        s = score_poses(got, truth)
        assert (s.missed, s.spurious, s.nan) == (0, 0, 0) and s.found == len(truth) == 1


def test_camera_in_the_plane_of_the_points():
    # Coplanar instances (p^2 + q^2 + r^2 - pqr - 4 = 0) keep their finite solution set.
    rng = np.random.default_rng(36)
    total = Score()
    for _ in range(300):
        X = np.column_stack([rng.uniform(-3, 3, (3, 2)), np.zeros(3)])
        C = np.array([*rng.uniform(-6, 6, 2), 0.0])
        b = X - C
        if np.min(np.linalg.norm(b, axis=1)) < 1e-3:
            continue
        truth = [(P.R, P.t) for P in p3p.exact_poses(b, X)]
        total.add(score_poses([(P.R, P.t) for P in p3p.solve(b, X)], truth))
    assert (total.missed, total.spurious, total.nan) == (0, 0, 0) and total.found > 200


def test_camera_on_the_circumcircle_is_reported_not_solved():
    # Infinitely many poses (inscribed angles): said so, as the exact side says it.
    X = np.array([[5.0, 0, 0], [0, 5, 0], [-3, -4, 0]])
    b = X - np.array([4.0, -3, 0])
    with pytest.raises(p3p.InfiniteSolutions, match="infinitely many"):
        p3p.exact_poses(b, X)
    with pytest.raises(p3p.InfiniteSolutions, match="infinitely many poses"):
        p3p.solve(b, X)
