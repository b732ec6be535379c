"""Robustness of the solver: every returned pose is a true pose at any scale, bad input is
a status (batch) or a clear ValueError (one instance), and the answers respect the
problem's symmetries (docs/robustness.md has the table of input classes)."""

import threading

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

import p3p
from p3p.scenes import random_scene

X_DOC = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])  # R = I, t = 0 with bearings = X_DOC


def unit(v):
    v = np.asarray(v, dtype=float)
    v = np.ldexp(v, -np.frexp(np.abs(v).max(axis=-1, keepdims=True))[1])
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def assert_invariant(pose, bearings, points, tol=1e-9, angle=1e-6, eps=None):
    """R a rotation, t finite, every depth positive, every bearing matched (scale-free).

    ``eps``: the rounding unit R and t were stored in (float64's unless given)."""
    R, t = np.asarray(pose.R, dtype=float), np.asarray(pose.t, dtype=float)
    assert np.all(np.isfinite(R)) and np.all(np.isfinite(t))
    assert np.abs(R.T @ R - np.eye(3)).max() <= tol
    assert np.linalg.det(R) > 0
    # Work in the points' own scale so that no square overflows. As the invariant states,
    # a direction is checked to the rounding of R X + t relative to |R X + t| beyond `angle`.
    points = np.asarray(points, dtype=float)
    k = np.frexp(np.abs(points - points[0]).max())[1]
    cam = np.ldexp(points @ R.T + t, -k)
    eps = np.finfo(R.dtype).eps if eps is None else eps
    for X_i, c, b in zip(points, cam, unit(bearings)):
        cu = unit(c)
        assert cu @ b > 0
        rounding = 16 * eps * (np.abs(X_i).max() + np.abs(t).max()) / np.ldexp(np.abs(c).max(), k)
        assert np.arctan2(np.linalg.norm(np.cross(cu, b)), cu @ b) < angle + rounding


# float32 poses: rounded once from double, so a rotation to ~4 ulps and directions to ~1e-5,
# and a direction to a point near the camera to float32's rounding of R and t over |R X + t|.
FLOAT32_TOL = (4e-6, 1e-4, float(np.finfo(np.float32).eps))


def same_rotations(a, b, tol=1e-9):
    return len(a) == len(b) and all(min(np.abs(P.R - Q.R).max() for Q in b) < tol for P in a)


@pytest.mark.parametrize("k", list(range(-300, 301, 23)))
def test_points_at_any_scale_give_the_same_rotations(k):
    base = p3p.solve(X_DOC, X_DOC)
    scaled = p3p.solve(X_DOC, X_DOC * 10.0**k)
    assert same_rotations(base, scaled)
    for P in scaled:
        assert_invariant(P, X_DOC, X_DOC * 10.0**k)


@pytest.mark.parametrize("k", list(range(-300, 301, 23)))
def test_bearings_at_any_scale_give_the_same_poses(k):
    base = p3p.solve(X_DOC, X_DOC)
    scaled = p3p.solve(X_DOC * 10.0**k, X_DOC)
    assert same_rotations(base, scaled)
    for P in scaled:
        assert_invariant(P, X_DOC * 10.0**k, X_DOC)


def test_batch_rows_at_extreme_scales_agree_with_solve():
    scales = 10.0 ** np.arange(-300, 301, 50)
    B = np.stack([X_DOC] * len(scales))
    X = X_DOC[None] * scales[:, None, None]
    out = p3p.solve_batch(B, X)
    assert np.all(out.counts == 2) and np.all(out.status == p3p.Status.OK)
    for i, s in enumerate(scales):
        for k in range(out.counts[i]):
            assert_invariant(p3p.Pose(out.R[i, k], out.t[i, k]), B[i], X[i])


def test_degenerate_inputs_are_named():
    three = np.array([[0.0, 0, 1], [0, 0, 2], [0, 0, 3]])
    with pytest.raises(ValueError, match="one line through the camera"):
        p3p.solve(three, X_DOC)
    for d in (0.0, 1e-16):
        Y = X_DOC.copy()
        Y[2] = Y[1] + d
        with pytest.raises(ValueError, match="B and C coincide"):
            p3p.solve(X_DOC, Y)
    with pytest.raises(ValueError, match="collinear"):
        p3p.solve(X_DOC, np.array([[0.0, 0, 0], [1, 1, 1], [2, 2, 2]]) * 1e200)


# Three bearings within 1e-15 of one line that normalising in float rounds onto it: the
# exact side judged the normalised rows and refused what certify and solve take.
_NEARLY_ONE_LINE = (
    [["0x1.f9b2f68bc8a87p-3", "-0x1.0e9d79d99d269p-3", "0x1.eb82fe3cde9e3p-1"],
     ["0x1.9c66fc37ed1f7p-3", "-0x1.b960d939a39a9p-4", "0x1.90d5147d92a8dp-1"],
     ["0x1.67509526882fdp-2", "-0x1.808f902205f75p-3", "0x1.5d3bf4bf64250p+0"]],
    [["-0x1.11fcb10ab5f9ap+0", "0x1.ab790a832be22p+1", "0x1.012edfe58672fp+2"],
     ["-0x1.38394a02d8b92p-3", "0x1.40b24b2558267p+2", "0x1.a9ad86a359378p+2"],
     ["0x1.deda773640e19p+0", "0x1.5fe8cc8e11de4p+1", "0x1.6b0c74b43aac4p+1"]],
)


def _validity(b, X):
    """What each entry point says of the input: its count, or 'invalid'."""
    out = []
    for call in (lambda: p3p.certify(b, X).count, lambda: p3p.exact_pose_count(b, X),
                 lambda: len(p3p.solve(b, X)), lambda: p3p.solve_certified(b, X).certificate.count):
        try:
            out.append(call())
        except ValueError:
            out.append("invalid")
    return out


def test_nearly_parallel_bearings_are_judged_alike_everywhere():
    b, X = (np.array([[float.fromhex(v) for v in row] for row in rows]) for rows in _NEARLY_ONE_LINE)
    assert "invalid" not in _validity(b, X)
    rng = np.random.default_rng(3)
    for _ in range(300):
        sc = random_scene(rng, 60.0)
        b = sc.bearings.copy()
        for j in (1, 2):  # both within ~1e-17..1e-13 rad of A's bearing, any length
            u = rng.normal(size=3)
            u -= (u @ b[0]) * b[0]
            b[j] = (b[0] + 10 ** rng.uniform(-17, -13) * u / np.linalg.norm(u)) * rng.uniform(0.3, 3)
        said = _validity(b, sc.points)
        assert (said[0] == "invalid") == (said[1] == "invalid") == (said[2] == "invalid") == (said[3] == "invalid"), said


@pytest.mark.parametrize("d", [1e-15, 1e-14, 1e-13, 1e-12, 1e-9])
def test_nearly_coincident_points_never_give_a_non_rotation(d):
    Y = X_DOC.copy()
    Y[2] = Y[1] + d
    try:
        poses = p3p.solve(X_DOC, Y)
    except ValueError as exc:
        assert "coincide" in str(exc) or "collinear" in str(exc)
        return
    for P in poses:
        assert_invariant(P, X_DOC, Y)
    out = p3p.solve_batch(X_DOC[None], Y[None])
    assert out.counts[0] == len(poses)
    assert out.status[0] in (p3p.Status.OK, p3p.Status.NO_SOLUTION, p3p.Status.UNRESOLVED)


def test_a_world_point_on_the_camera_centre_has_the_exact_count():
    X = np.array([[0.0, 0, 0], [1, 0, 5], [0, 1, 6]])
    for bearing_of_A in ([0, 0, 1.0], [0.3, -0.2, 1.0], [1, 0, 0.0]):
        B = X.copy()
        B[0] = bearing_of_A
        assert len(p3p.solve(B, X)) == p3p.exact_pose_count(B, X)


# Lattice points of the circle x^2 + y^2 = 65^2: exact in float64, so a camera among them
# is exactly on the circumcircle of the other three.
_ON_CIRCLE_65 = [(x, y) for x in range(-65, 66) for y in range(-65, 66) if x * x + y * y == 65**2]


@pytest.mark.parametrize("seed", range(12))
def test_a_camera_on_the_circumcircle_has_infinitely_many_poses(seed):
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(_ON_CIRCLE_65), size=4, replace=False)
    plane = np.array([[_ON_CIRCLE_65[i][0], _ON_CIRCLE_65[i][1], 0.0] for i in pick])
    axes = rng.permutation(3)
    shift = rng.integers(-1000, 1000, size=3).astype(float)
    plane = plane[:, axes] + shift  # any coordinate plane, the circle's centre at shift
    camera, X = plane[0], plane[1:]
    B = (X - camera) * 2.0 ** rng.integers(-20, 20)
    with pytest.raises(p3p.InfiniteSolutions, match="infinitely many"):
        p3p.exact_pose_count(B, X)
    with pytest.raises(p3p.InfiniteSolutions, match="infinitely many poses"):
        p3p.solve(B, X)
    with pytest.raises(p3p.InfiniteSolutions):
        p3p.solve_certified(B, X)
    c = p3p.certify(B, X)  # critical in floating point, and on the circumcircle by the exact test
    assert c.count is None and c.critical and c.reason is p3p.Critical.NEAR_CIRCUMCIRCLE
    assert c.status == p3p.Status.INFINITE_SOLUTIONS and c.label == "infinite_solutions"
    batch = p3p.certify_batch(B[None], X[None])
    assert batch.counts[0] == -1 and batch.status[0] == p3p.Status.INFINITE_SOLUTIONS
    decided = p3p.certify(B, X, exact_fallback=True)
    assert decided.count is None and decided.status == p3p.Status.INFINITE_SOLUTIONS
    assert decided.label == "infinite_solutions"
    out = p3p.solve_batch(np.stack([B, X_DOC]), np.stack([X, X_DOC + [0, 0, 1]]))
    assert out.status[0] == p3p.Status.INFINITE_SOLUTIONS and out.counts[0] == 0
    assert out.status[1] != p3p.Status.INFINITE_SOLUTIONS
    # Off the circle, in the plane (a step along the radius, exact in float64): a finite
    # instance, solved as such. (Off the plane, above the circle, is the danger cylinder:
    # a double solution, near critical at small heights; certification decides those.)
    off_camera = camera + (camera - shift) * 2.0**-10
    off = X - off_camera
    out = p3p.solve_batch(off[None], X[None])
    assert out.status[0] in (p3p.Status.OK, p3p.Status.NO_SOLUTION)
    assert out.counts[0] == p3p.exact_pose_count(off, X)


def _scene_arrays(seed, n):
    rng = np.random.default_rng(seed)
    scenes = [random_scene(rng, fov_deg=120.0 if i % 2 else 60.0) for i in range(n)]
    return np.stack([s.bearings for s in scenes]), np.stack([s.points for s in scenes])


def test_concurrent_batches_agree_with_sequential_ones():
    batches = [_scene_arrays(seed, 2000) for seed in range(4)]
    sequential = [p3p.solve_batch(B, X) for B, X in batches]
    results = [None] * len(batches)

    def work(i):
        results[i] = p3p.solve_batch(*batches[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(batches))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for a, b in zip(sequential, results):
        for x, y in zip(a, b):
            assert np.array_equal(x, y)


def _rotation(q):
    q = np.asarray(q, dtype=float)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


scene_seeds = st.integers(0, 2**32 - 1)
quaternions = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1)


@settings(max_examples=150, deadline=None)
@given(scene_seeds, st.permutations([0, 1, 2]))
def test_permuting_the_correspondences_permutes_nothing_else(seed, perm):
    sc = random_scene(np.random.default_rng(seed))
    base = p3p.solve(sc.bearings, sc.points)
    permuted = p3p.solve(sc.bearings[perm], sc.points[perm])
    assert same_rotations(base, permuted, tol=1e-7)


@settings(max_examples=150, deadline=None)
@given(scene_seeds, quaternions, st.lists(st.floats(-1e3, 1e3), min_size=3, max_size=3))
def test_a_rigid_motion_of_the_world_moves_the_poses(seed, q, shift):
    sc = random_scene(np.random.default_rng(seed))
    M, s = _rotation(q), np.array(shift)
    moved = sc.points @ M.T + s  # X' = M X + s, so R' = R M^T, t' = t - R M^T s
    base = p3p.solve(sc.bearings, sc.points)
    got = p3p.solve(sc.bearings, moved)
    expected = [p3p.Pose(P.R @ M.T, P.t - P.R @ M.T @ s) for P in base]
    scale = 1 + np.abs(s).max()
    assert len(got) == len(expected)
    for P in expected:
        assert min(np.abs(P.R - Q.R).max() + np.abs(P.t - Q.t).max() / scale for Q in got) < 1e-6


@settings(max_examples=150, deadline=None)
@given(scene_seeds, st.integers(-250, 250), st.sampled_from([np.float64, np.float32]))
@example(seed=1748, k=0, dtype=np.float32)  # the camera 9e-4 from A: float32's t rounding turns A's direction by 4.6e-4
def test_scaling_keeps_rotations_and_scales_translations(seed, k, dtype):
    sc = random_scene(np.random.default_rng(seed))
    B, X = sc.bearings.astype(dtype), sc.points.astype(dtype)
    if dtype == np.float32:
        k = max(-30, min(30, k))
    s = dtype(2.0**k)
    base = p3p.solve_batch(B[None], X[None])
    scaled = p3p.solve_batch(B[None], X[None] * s)
    assert base.counts[0] == scaled.counts[0] <= 4
    n = base.counts[0]
    # A power of two scales the instance exactly; the paths may round differently (the lean
    # path hands extreme magnitudes to the complete solver), so compare to rounding.
    tol = 1e-9 if dtype == np.float64 else 1e-5
    for i in range(n):  # the same set of poses, in any order
        t_scale = float(s) * (1 + np.abs(base.t[0, i]).max())
        assert min(
            np.abs(base.R[0, i] - scaled.R[0, j]).max() + np.abs(base.t[0, i] * s - scaled.t[0, j]).max() / t_scale
            for j in range(n)
        ) < tol
    for i in range(n):
        assert_invariant(p3p.Pose(scaled.R[0, i], scaled.t[0, i]), B, X * s, *FLOAT32_TOL if dtype == np.float32 else ())


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.floats(allow_nan=True, allow_infinity=True, width=64), min_size=18, max_size=18),
    st.sampled_from([np.float64, np.float32]),
)
def test_any_input_gives_rotations_or_a_status(values, dtype):
    arr = np.array(values, dtype=np.float64).reshape(2, 3, 3)
    with np.errstate(over="ignore", invalid="ignore"):
        B, X = arr[0].astype(dtype), arr[1].astype(dtype)
    out = p3p.solve_batch(B[None], X[None])
    assert 0 <= out.counts[0] <= 4
    if out.status[0] == p3p.Status.OK:
        assert out.counts[0] > 0
    if out.counts[0] > 0:
        assert out.status[0] in (p3p.Status.OK, p3p.Status.UNRESOLVED)
    for i in range(out.counts[0]):
        assert_invariant(p3p.Pose(out.R[0, i], out.t[0, i]), B.astype(float), X.astype(float), *FLOAT32_TOL if dtype == np.float32 else ())


@pytest.mark.parametrize(
    "bearings, points, message",
    [
        (np.where(np.eye(3, dtype=bool)[:1].repeat(3, 0), np.nan, X_DOC), X_DOC, "bearings contains NaN or inf"),
        (np.vstack([X_DOC[:2], [[0, 0, 0]]]), X_DOC, "bearing C \\(row 2\\) is the zero vector"),
        (X_DOC, np.vstack([X_DOC[:2], [[np.inf, 0, 0]]]), "points contains NaN or inf"),
        (X_DOC, np.vstack([X_DOC[:2], X_DOC[1:2]]), "world points B and C coincide"),
        (X_DOC, np.array([[-1e308, 0, 0], [1e308, 0, 0], [0, 1, 0]]), "overflow"),
    ],
)
def test_each_rejected_input_has_its_message(bearings, points, message):
    with pytest.raises(ValueError, match=message):
        p3p.solve(bearings, points)
    out = p3p.solve_batch(np.asarray(bearings, dtype=float)[None], np.asarray(points, dtype=float)[None])
    assert out.counts[0] == 0 and out.status[0] not in (p3p.Status.OK, p3p.Status.NO_SOLUTION)


@pytest.mark.parametrize("digits", [10, 100, 1000])
def test_the_exact_side_takes_rationals_of_any_size(digits):
    from fractions import Fraction

    den = 10**digits + 7
    point = (Fraction(3, 2) + Fraction(1, den), Fraction(5, 4) - Fraction(3, den), Fraction(1, 2), Fraction(-1, 3) + Fraction(1, den), Fraction(7, 5))
    near = (Fraction(3, 2), Fraction(5, 4), Fraction(1, 2), Fraction(-1, 3), Fraction(7, 5))
    assert p3p.count_physical_solutions(point).count == p3p.count_physical_solutions(near).count
    for extreme in ((5e-324, 1, 1, 1, 1), (1e300, 1e300, 1, 1, 1), (1e200, 1, 1, 1, 1)):
        assert p3p.count_physical_solutions(extreme).count in (0, 1, 2, 3, 4)


def test_the_inputs_the_fuzzer_found():
    # Each gave a pose that failed the invariant before its fix (docs/robustness.md).
    from pathlib import Path

    for path in sorted((Path(__file__).parent / "fuzz" / "regressions").iterdir()):
        v = np.frombuffer(path.read_bytes()[:144], "<f8").reshape(2, 3, 3)
        out = p3p.solve_batch(v[0][None], v[1][None])
        for k in range(out.counts[0]):
            assert_invariant(p3p.Pose(out.R[0, k], out.t[0, k]), v[0], v[1])
    # The depth that refinement drove to 0: the exact count is 0, and no pose is returned.
    v = np.frombuffer((Path(__file__).parent / "fuzz" / "regressions" / "depth_to_zero_in_refinement").read_bytes()[:144], "<f8")
    v = v.reshape(2, 3, 3)
    assert p3p.solve_batch(v[0][None], v[1][None]).counts[0] == p3p.exact_pose_count(v[0], v[1]) == 0


def test_chunks_of_a_memory_mapped_batch_equal_the_whole_batch(tmp_path):
    B, X = _scene_arrays(7, 2500)
    np.save(tmp_path / "B.npy", B.astype(np.float32))
    np.save(tmp_path / "X.npy", X.astype(np.float32))
    Bm = np.load(tmp_path / "B.npy", mmap_mode="r")
    Xm = np.load(tmp_path / "X.npy", mmap_mode="r")
    whole = p3p.solve_batch(np.asarray(Bm), np.asarray(Xm))
    starts = []
    for start, part in p3p.solve_batch_chunks(Bm, Xm, chunk_size=1000):
        starts.append(start)
        for a, b in zip(whole, part):
            assert np.array_equal(a[start : start + len(part.counts)], b)
    assert starts == [0, 1000, 2000]
    # Into the first chunk's arrays: the same rows, one set of arrays for the full chunks.
    seen = []
    for start, part in p3p.solve_batch_chunks(Bm, Xm, chunk_size=1000, reuse_outputs=True):
        seen.append(id(part.R))
        for a, b in zip(whole, part):
            assert np.array_equal(a[start : start + len(part.counts)], b)
    assert seen[0] == seen[1] != seen[2]  # the last, shorter chunk has its own
    with pytest.raises(ValueError, match="chunk_size"):
        next(p3p.solve_batch_chunks(Bm, Xm, chunk_size=0))


def test_the_certificate_findings_of_the_fuzzer():
    # The far camera: the complete solver had lost both poses; certificate, poses and the
    # exact oracle now agree. The coincident points: certify judges them as solve does.
    from pathlib import Path

    regressions = Path(__file__).parent / "fuzz" / "regressions"
    v = np.frombuffer((regressions / "far_camera_nearly_parallel_bearings").read_bytes()[:144], "<f8").reshape(2, 3, 3)
    c = p3p.certify(v[0], v[1])
    assert c.count == len(p3p.solve(v[0], v[1])) == p3p.exact_pose_count(v[0], v[1]) == 2
    for name in ("ddouble_certificate_huge_and_tiny_points", "ddouble_certificate_coplanar_camera"):
        v = np.frombuffer((regressions / name).read_bytes()[:144], "<f8").reshape(2, 3, 3)
        assert p3p.certify(v[0], v[1]).count == len(p3p.solve(v[0], v[1])) == p3p.exact_pose_count(v[0], v[1]) == 1
    # Subnormal data: 2 poses proved (the oracle, on bearings of 1e-311, agrees), one with a
    # depth of 2e-14 of the largest: both returned, that one flagged boundary, never dropped.
    v = np.frombuffer((regressions / "unresolved_when_short_of_the_certificate").read_bytes()[:144], "<f8").reshape(2, 3, 3)
    out = p3p.solve_batch(v[0][None], v[1][None])
    assert p3p.certify(v[0], v[1]).count == p3p.exact_pose_count(v[0], v[1]) == 2
    assert out.status[0] == p3p.Status.OK and out.counts[0] == 2
    poses = p3p.solve(v[0], v[1])
    assert len(poses) == 2 and sum(P.boundary for P in poses) == 1
    # A camera in the plane of the points: solve had returned a second, spurious pose.
    v = np.frombuffer((regressions / "more_poses_than_the_certificate").read_bytes()[:144], "<f8").reshape(2, 3, 3)
    assert p3p.certify(v[0], v[1]).count == len(p3p.solve(v[0], v[1])) == p3p.exact_pose_count(v[0], v[1]) == 1
    # A flat scene with the camera within 1e-7 of the circumcircle: the lean path had
    # returned a pose with a depth of 5e-9 of the largest that the exact instance lacks.
    for name, count in (("spurious_pose_near_the_circumcircle", 0), ("spurious_pose_near_the_circumcircle_2", 1)):
        v = np.frombuffer((regressions / name).read_bytes()[:144], "<f8").reshape(2, 3, 3)
        assert p3p.certify(v[0], v[1]).count == len(p3p.solve(v[0], v[1])) == p3p.exact_pose_count(v[0], v[1]) == count
    # A camera 2e-42 from B, world coordinates 3e-28: B's camera point was above the
    # rounding of R X + t in size but nearly across its ray, its depth's sign rounding noise.
    # The one exact pose is not representable: no pose, and the status says so.
    v = np.frombuffer((regressions / "depth_across_the_ray_of_a_near_point").read_bytes()[:144], "<f8").reshape(2, 3, 3)
    out = p3p.solve_batch(v[0][None], v[1][None])
    assert out.status[0] == p3p.Status.UNRESOLVED and out.counts[0] == 0
    assert p3p.certify(v[0], v[1], exact_fallback=True).count == p3p.exact_pose_count(v[0], v[1]) == 1
    # A camera 1e12 away from points 6e8 apart: the complete solver had found one of the
    # two proved poses twice (in double, and in float for the second input).
    for name in ("repeated_pose_of_a_far_camera", "repeated_pose_of_a_far_camera_float"):
        v = np.frombuffer((regressions / name).read_bytes()[:144], "<f8").reshape(2, 3, 3)
        for dtype in (np.float64, np.float32):
            b, x = v[0].astype(dtype), v[1].astype(dtype)
            exact = p3p.exact_pose_count(b.astype(np.float64), x.astype(np.float64))
            assert p3p.solve_batch(b[None], x[None]).counts[0] == p3p.certify(b, x).count == exact == 2
    v = np.frombuffer((regressions / "coincident_points_judged_alike").read_bytes()[:144], "<f8").reshape(2, 3, 3)
    out = p3p.certify_batch(v[0][None], v[1][None])
    assert out.status[0] == p3p.solve_batch(v[0][None], v[1][None]).status[0] == p3p.Status.COINCIDENT_POINTS
