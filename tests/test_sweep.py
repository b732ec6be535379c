"""Sweeps (p3p.scale.sweep): certified aggregates, equal on every backend, resumable, and
unchanged when a Dask worker dies mid-sweep."""

from __future__ import annotations

import json
import os
import signal

import numpy as np
import pytest

import p3p
from p3p.scale.sweep import SweepSpec, run_sweep, sweep_chunk, wilson_interval

distributed = pytest.importorskip("dask.distributed")

SPEC = SweepSpec(n=60_000, fov=60, chunk=6_000, seed=3)


@pytest.fixture(scope="module")
def local_result():
    return run_sweep(SPEC, progress=False)


def test_a_chunk_is_the_certificates_of_its_scenes():
    part = sweep_chunk(SPEC, 2)
    B, X = p3p._core.random_scenes(SPEC.seed, 2 * SPEC.chunk, SPEC.chunk, SPEC.fov, *SPEC.depth)
    out = p3p.certify_batch(B, X, exact_fallback=True)
    assert part["counts"] == np.bincount(out.counts, minlength=5).tolist()
    assert part["critical"] == int(out.exact.sum())
    # Sample i depends on (seed, i) alone: another chunking draws the same scenes.
    B2, X2 = p3p._core.random_scenes(SPEC.seed, 2 * SPEC.chunk + 17, 5, SPEC.fov, *SPEC.depth)
    assert (B2 == B[17:22]).all() and (X2 == X[17:22]).all()


def test_local_and_a_local_cluster_give_identical_aggregates(local_result):
    assert local_result.n == SPEC.n and sum(local_result.counts) == SPEC.n
    on_cluster = run_sweep(SPEC, cluster=2, progress=False)
    assert on_cluster.aggregates() == local_result.aggregates()


def test_a_worker_killed_mid_sweep_changes_nothing(local_result):
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = distributed.Client(cluster)
    try:
        pids = client.run(os.getpid)  # worker address -> process id
        killed = []

        def kill_one(_part):
            if not killed:
                pid = next(iter(pids.values()))
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)

        result = run_sweep(SPEC, scheduler=cluster.scheduler_address, progress=False, on_chunk=kill_one)
        assert killed
        assert result.aggregates() == local_result.aggregates()
    finally:
        client.close()
        cluster.close()


def test_an_interrupted_sweep_resumes_where_it_stopped(tmp_path, local_result):
    path = tmp_path / "sweep.jsonl"

    def stop_after_three(_part, seen=[]):
        seen.append(1)
        if len(seen) == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(SPEC, resume=path, progress=False, on_chunk=stop_after_three)
    assert len(path.read_text().splitlines()) == 1 + 3  # the spec, then one line per chunk
    resumed = run_sweep(SPEC, resume=path, progress=False)
    assert resumed.aggregates() == local_result.aggregates()
    with pytest.raises(ValueError, match="another sweep"):
        run_sweep(SweepSpec(n=10, chunk=5), resume=path, progress=False)


def test_layout_sweeps_and_arguments():
    r = run_sweep(SweepSpec(n=400, layout="danger_cylinder", delta=1e-6, chunk=200), progress=False)
    assert r.n == 400 and sum(r.counts) + r.infinite + r.invalid == 400
    for bad in (dict(n=0), dict(n=10, fov=180), dict(n=10, layout="nope"), dict(n=10, depth=(2, 1)), dict(n=10, chunk=0)):
        with pytest.raises(ValueError):
            SweepSpec(**bad)


def test_wilson_interval():
    lo, hi = wilson_interval(50, 100)
    assert lo < 0.5 < hi and abs((lo + hi) / 2 - 0.5) < 1e-12
    assert wilson_interval(0, 10)[0] == 0 and wilson_interval(10, 10)[1] == 1
    lo, hi = wilson_interval(3, 10**8)
    assert lo < 3e-8 < hi < 1e-7


def test_the_sweep_command(capsys, tmp_path):
    from p3p.cli import main

    assert main(["sweep", "--n", "2*10**4", "--chunk", "10**4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out[0]["counts"] == run_sweep(SweepSpec(n=20_000, chunk=10_000), progress=False).counts
    assert main(["sweep", "--n", "1e4", "--fov", "40", "80", "--plot", str(tmp_path / "fov.png")]) == 0
    assert (tmp_path / "fov.png").stat().st_size > 0
    assert main(["sweep", "--n", "10", "--fov", "200"]) == 2


def test_a_grid_sweep_on_dask_is_the_count_map(tmp_path):
    from p3p.scale.countmap import FIG2_SLICE, Slice, count_map
    from p3p.scale.sweep import run_grid_sweep

    s = Slice.parse(FIG2_SLICE.x, FIG2_SLICE.x_range, FIG2_SLICE.y, FIG2_SLICE.y_range, FIG2_SLICE.fixed, FIG2_SLICE.tied, 12)
    reference = count_map(s, jobs=1)
    on_cluster = run_grid_sweep(s, cluster=2, progress=False)
    assert (on_cluster.counts == reference.counts).all() and (on_cluster.realizable == reference.realizable).all()
    path = tmp_path / "rows.jsonl"
    half = run_grid_sweep(s, resume=path, progress=False)
    assert (half.counts == reference.counts).all()
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[: 1 + 5]) + "\n")  # as if stopped after 5 rows
    resumed = run_grid_sweep(s, resume=path, progress=False)
    assert (resumed.counts == reference.counts).all()
