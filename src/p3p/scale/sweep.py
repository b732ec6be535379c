"""Sweeps at scale: how often a camera sees 0, 1, 2, 3 or 4 P3P poses, every sample certified.

A Monte-Carlo sweep draws scenes (random: bearings uniform on the cap of a field of view,
depths uniform in a range; or a degenerate layout of :mod:`p3p.scenes` moved off by δ),
classifies each by the certified count (:func:`p3p.certify_batch`, critical samples decided
by the exact oracle on the same float data) and aggregates: the number of samples with
each count, the share the float certificate could not decide (with its reasons), and
Wilson 95% intervals. No aggregate holds a guessed count.

Work is split into chunks of ``chunk`` samples; a random sample depends on (seed, index)
alone and a layout chunk on (seed, chunk index), so the local backend (all cores of this
machine) and a Dask cluster (``scheduler="tcp://HOST:PORT"`` or ``cluster=N`` for a
``LocalCluster`` of N worker processes) give identical aggregates. Finished chunks are
appended to ``resume`` (JSON lines) as they arrive, so an interrupted sweep continues
where it stopped; a Dask worker lost mid-sweep has its chunks rerun by the scheduler.

>>> r = run_sweep(SweepSpec(n=20_000, fov=60, chunk=10_000), progress=False)
>>> r.n, sum(r.counts) == r.n, r.counts[0]
(20000, True, 0)

A grid sweep over a parameter slice (:func:`run_grid_sweep`, ``p3p map``) is the exact count
at every grid point of a :class:`p3p.scale.countmap.Slice`, one task per row, on the same
backends, resumable the same way.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Optional

import numpy as np

from p3p import _core

__all__ = ["SweepResult", "SweepSpec", "run_grid_sweep", "run_noise_sweep", "run_sweep", "wilson_interval"]

MAX_COUNT = 4  #: at most four physical solutions
MAX_SAMPLES = 2**63 - 1  #: a sample's index is a 64-bit int in the C++ draw (_sweep.cpp)
MAX_CHUNKS = 10**6  #: tasks per sweep: each is a task object and a line of the resume file
N_REASONS = 7  #: p3p.Critical codes


@dataclass(frozen=True)
class SweepSpec:
    """What a sweep samples: ``n`` scenes of ``layout`` ("random" or a name of
    ``p3p.scenes.DEGENERATE_LAYOUTS`` with ``delta``), field of view ``fov`` degrees and
    depths in ``depth`` for random scenes, drawn from ``seed`` in chunks of ``chunk``."""

    n: int
    fov: float = 60.0
    depth: tuple = (1.0, 10.0)
    layout: str = "random"
    delta: float = 0.0
    seed: int = 0
    chunk: int = 1_000_000

    def __post_init__(self):
        from p3p.geometry import int_argument
        from p3p.scenes import DEGENERATE_LAYOUTS

        if isinstance(self.n, (int, np.integer)) and self.n > MAX_SAMPLES:
            raise ValueError(f"n = {self.n:.3g}: a sweep draws at most 2^63 - 1 samples (their index is a 64-bit int)")
        for name, low in (("n", 1), ("chunk", 1), ("seed", 0)):  # ints, np.int64 included, as ints
            object.__setattr__(self, name, int_argument(name, getattr(self, name), low, MAX_SAMPLES))
        if self.chunks > MAX_CHUNKS:
            raise ValueError(f"n = {self.n:.3g} in chunks of {self.chunk:,} is {self.chunks:.3g} tasks: at most "
                             f"{MAX_CHUNKS:,} (each a line of the resume file and a task); raise chunk")
        object.__setattr__(self, "fov", _real("fov", self.fov))
        if not 0 < self.fov < 180:
            raise ValueError(f"fov must be in (0, 180) degrees, got {self.fov!r}")
        depth = tuple(self.depth) if isinstance(self.depth, (tuple, list)) else None
        if depth is None or len(depth) != 2:
            raise ValueError(f"depth must be (min, max), got {self.depth!r}")
        d0, d1 = (_real("depth", v) for v in depth)
        if not 0 < d0 <= d1 < math.inf:
            raise ValueError(f"depth must be (min, max) with 0 < min <= max, got {self.depth!r}")
        object.__setattr__(self, "depth", (d0, d1))
        if self.layout != "random" and self.layout not in DEGENERATE_LAYOUTS:
            raise ValueError(f"layout must be 'random' or one of {sorted(DEGENERATE_LAYOUTS)}, got {self.layout!r}")
        object.__setattr__(self, "delta", _real("delta", self.delta))
        if not 0 <= self.delta < 1:
            raise ValueError(f"delta must be a relative perturbation in [0, 1), got {self.delta!r}")

    @property
    def chunks(self) -> int:
        return -(-self.n // self.chunk)

    def key(self) -> dict:
        """The spec as JSON (what a resume file is tied to)."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items()}


def _real(name: str, value: Any) -> float:
    """A finite real number as a float, or TypeError / ValueError naming it."""
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return float(value)


def wilson_interval(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """The Wilson score interval (95% by default) for k successes of n."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (0.0 if k == 0 else max(0.0, centre - half), 1.0 if k == n else min(1.0, centre + half))


@dataclass
class SweepResult:
    """Aggregates of a sweep. ``counts[k]``: samples with exactly k physical solutions (the
    truth: certified, or decided exactly); ``critical``: samples the float certificate
    could not decide (``reasons``: per :class:`p3p.Critical` code, ``exact`` of them then
    decided by the oracle); ``infinite``: samples with infinitely many solutions;
    ``invalid``: samples that are not P3P instances (degenerate layouts only)."""

    spec: SweepSpec
    counts: list = field(default_factory=lambda: [0] * (MAX_COUNT + 1))
    critical: int = 0
    reasons: list = field(default_factory=lambda: [0] * N_REASONS)
    infinite: int = 0
    invalid: int = 0
    chunks_done: int = 0
    seconds: float = 0.0

    @property
    def n(self) -> int:
        return sum(self.counts) + self.infinite + self.invalid

    def add(self, part: dict) -> None:
        for k in range(MAX_COUNT + 1):
            self.counts[k] += part["counts"][k]
        for k in range(N_REASONS):
            self.reasons[k] += part["reasons"][k]
        self.critical += part["critical"]
        self.infinite += part["infinite"]
        self.invalid += part["invalid"]
        self.chunks_done += 1

    def share(self, k: int) -> tuple[float, float, float]:
        """(probability, low, high) of exactly k physical solutions, 95% Wilson interval."""
        valid = sum(self.counts) + self.infinite
        p = self.counts[k] / valid if valid else float("nan")
        return (p, *wilson_interval(self.counts[k], valid))

    def critical_share(self) -> tuple[float, float, float]:
        valid = sum(self.counts) + self.infinite
        return (self.critical / valid if valid else float("nan"), *wilson_interval(self.critical, valid))

    def aggregates(self) -> dict:
        """Everything but timing: equal for equal specs whatever the backend."""
        return {"spec": self.spec.key(), "counts": list(self.counts), "critical": self.critical,
                "reasons": list(self.reasons), "infinite": self.infinite, "invalid": self.invalid}

    def to_json(self) -> dict:
        """:meth:`aggregates`, with the critical reasons by name, the shares with their 95%
        intervals and the timing."""
        from p3p.certify import Critical

        out = self.aggregates()
        out["reasons"] = {Critical(k).label: n for k, n in enumerate(self.reasons)}
        out["shares"] = {str(k): self.share(k) for k in range(MAX_COUNT + 1)}
        out["critical_share"] = self.critical_share()
        out["seconds"] = self.seconds
        out["samples_per_second"] = self.n / self.seconds if self.seconds else None
        return out


def _random_chunk(spec: SweepSpec, k: int, threads: int) -> dict:
    start = k * spec.chunk
    m = min(spec.chunk, spec.n - start)
    counts, reasons, critical = _core.certify_random_chunk(spec.seed, start, m, spec.fov, spec.depth[0], spec.depth[1], threads)
    counts = [int(c) for c in counts]
    infinite = 0
    if len(critical):
        from p3p.exact import InfiniteSolutions
        from p3p.geometry import exact_pose_count

        for index in critical:  # the exact oracle on the critical samples' float data
            b, X = _core.random_scenes(spec.seed, int(index), 1, spec.fov, spec.depth[0], spec.depth[1])
            try:
                counts[exact_pose_count(b[0], X[0])] += 1
            except InfiniteSolutions:
                infinite += 1
    return {"chunk": k, "counts": counts, "critical": int(len(critical)), "reasons": [int(r) for r in reasons],
            "infinite": infinite, "invalid": 0}


def _layout_chunk(spec: SweepSpec, k: int, threads: int) -> dict:
    from p3p.certify import certify_batch
    from p3p.scenes import degenerate_scene

    start = k * spec.chunk
    m = min(spec.chunk, spec.n - start)
    rng = np.random.default_rng([spec.seed, k])
    scenes = [degenerate_scene(rng, spec.layout, spec.delta) for _ in range(m)]
    B = np.array([s.bearings for s in scenes])
    X = np.array([s.points for s in scenes])
    out = certify_batch(B, X, exact_fallback=True, threads=threads or None)
    valid = out.counts >= 0
    counts = np.bincount(out.counts[valid], minlength=MAX_COUNT + 1)
    reasons = np.bincount(out.reasons, minlength=N_REASONS)
    infinite = int((out.status == 10).sum())
    return {"chunk": k, "counts": [int(c) for c in counts], "critical": int(out.exact.sum()),
            "reasons": [int(r) for r in reasons], "infinite": infinite, "invalid": int(m - valid.sum() - infinite)}


def sweep_chunk(spec: SweepSpec, k: int, threads: int = 0) -> dict:
    """The aggregates of chunk k of a sweep (what a backend's task computes)."""
    if not 0 <= k < spec.chunks:
        raise ValueError(f"chunk {k} outside 0 .. {spec.chunks - 1}")
    return _random_chunk(spec, k, threads) if spec.layout == "random" else _layout_chunk(spec, k, threads)


def _key_of(spec) -> dict:
    return spec if isinstance(spec, dict) else spec.key()


def _read_resume(path: Path, spec) -> dict[int, dict]:
    done: dict[int, dict] = {}
    if not path.exists():
        return done
    lines = path.read_text().splitlines()
    if not lines:
        return done
    head = json.loads(lines[0])
    if head.get("spec") != _key_of(spec):
        raise ValueError(f"{path} belongs to another sweep ({head.get('spec')}); use another --resume file")
    for line in lines[1:]:
        try:
            part = json.loads(line)
        except json.JSONDecodeError:  # a line cut short by the interruption
            continue
        done[int(part["chunk"])] = part
    return done


class _Writer:
    """Appends finished chunks to the resume file, one JSON line each, flushed at once."""

    def __init__(self, path: Optional[Path], spec):
        self.file = None
        if path is not None:
            new = not path.exists() or path.stat().st_size == 0
            self.file = path.open("a")
            if new:
                self.file.write(json.dumps({"spec": _key_of(spec)}) + "\n")
                self.file.flush()

    def write(self, part: dict) -> None:
        if self.file:
            self.file.write(json.dumps(part) + "\n")
            self.file.flush()
            os.fsync(self.file.fileno())

    def close(self) -> None:
        if self.file:
            self.file.close()


def _bar(total: int, initial: int, enabled: bool, unit: str = "task"):
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, initial=initial, desc="sweep", unit=unit, file=sys.stderr, leave=False)


def run_sweep(spec: SweepSpec, *, scheduler: Optional[str] = None, cluster: Optional[int] = None,
              resume: Optional[str | Path] = None, progress: bool = True, threads: int = 0,
              on_chunk: Optional[Callable[[dict], None]] = None) -> SweepResult:
    """Run a sweep: locally on all cores (default), on the Dask scheduler at ``scheduler``,
    or on a ``LocalCluster`` of ``cluster`` worker processes. ``resume``: a JSON-lines file
    of finished chunks, read first and appended to (the sweep continues where it stopped).
    """
    from p3p.geometry import MAX_THREADS, int_argument

    if not isinstance(spec, SweepSpec):
        raise TypeError(f"spec must be a SweepSpec, got {type(spec).__name__}")
    threads = int_argument("threads", threads, 0, MAX_THREADS)  # 0: all cores
    if scheduler is not None and cluster is not None:
        raise ValueError("give scheduler or cluster, not both")
    path = Path(resume) if resume is not None else None
    done = _read_resume(path, spec) if path is not None else {}
    result = SweepResult(spec)
    for part in done.values():
        result.add(part)
    todo = [k for k in range(spec.chunks) if k not in done]
    writer = _Writer(path, spec)
    bar = _bar(spec.chunks, len(done), progress)
    t0 = time.perf_counter()

    def finished(part: dict) -> None:
        writer.write(part)
        result.add(part)
        if bar is not None:
            bar.update(1)
        if on_chunk is not None:
            on_chunk(part)

    try:
        if scheduler is None and cluster is None:
            for k in todo:
                finished(sweep_chunk(spec, k, threads))
        else:
            for part in _dask_parts(spec, todo, scheduler, cluster):
                finished(part)
    finally:
        writer.close()
        if bar is not None:
            bar.close()
    result.seconds = time.perf_counter() - t0
    return result


def _grid_row(s, j: int) -> dict:
    from p3p.scale.countmap import count_row

    counts, real = count_row(s, j)
    return {"chunk": j, "counts": counts, "realizable": real}


def run_grid_sweep(s, *, scheduler: Optional[str] = None, cluster: Optional[int] = None, jobs: Optional[int] = None,
                   resume: Optional[str | Path] = None, progress: bool = True):
    """The exact count at every point of the slice ``s`` (:class:`p3p.scale.countmap.Slice`),
    one task per row: locally over ``jobs`` processes (default: all cores), on the Dask
    scheduler at ``scheduler`` or on a ``LocalCluster`` of ``cluster`` workers. ``resume``
    as for :func:`run_sweep`. Returns a :class:`p3p.scale.countmap.CountMap`."""
    from p3p.scale.countmap import CountMap, count_map

    if scheduler is not None and cluster is not None:
        raise ValueError("give scheduler or cluster, not both")
    if scheduler is None and cluster is None and resume is None:
        bar = _bar(s.res, 0, progress)
        try:
            return count_map(s, jobs=jobs, progress=(lambda done, _total: bar.update(done - bar.n)) if bar else None)
        finally:
            if bar is not None:
                bar.close()
    key = s.to_json_key()
    path = Path(resume) if resume is not None else None
    done = _read_resume(path, key) if path is not None else {}
    counts = np.zeros((s.res, s.res), dtype=np.int8)
    real = np.zeros((s.res, s.res), dtype=bool)

    def store(part: dict) -> None:
        counts[part["chunk"]] = part["counts"]
        real[part["chunk"]] = part["realizable"]

    for part in done.values():
        store(part)
    todo = [j for j in range(s.res) if j not in done]
    writer = _Writer(path, key)
    bar = _bar(s.res, len(done), progress)
    try:
        parts = (_grid_row(s, j) for j in todo) if scheduler is None and cluster is None else \
            _dask_tasks(_grid_row, [(s, j) for j in todo], scheduler, cluster)
        for part in parts:
            writer.write(part)
            store(part)
            if bar is not None:
                bar.update(1)
    finally:
        writer.close()
        if bar is not None:
            bar.close()
    return CountMap(s, counts, real)


def _dask_parts(spec: SweepSpec, todo: list[int], scheduler: Optional[str], cluster: Optional[int]) -> Iterable[dict]:
    return _dask_tasks(sweep_chunk, [(spec, k, 1) for k in todo], scheduler, cluster)


def _dask_tasks(function: Callable, arguments: list[tuple], scheduler: Optional[str], cluster: Optional[int]) -> Iterable[dict]:
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ImportError('the Dask backend needs dask.distributed: pip install "p3p[dist]"') from None
    local = None
    if cluster is not None:
        if isinstance(cluster, bool) or not isinstance(cluster, int) or cluster < 1:
            raise ValueError(f"cluster must be a positive number of workers, got {cluster!r}")
        local = LocalCluster(n_workers=cluster, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(local)
    else:
        client = Client(scheduler)
    try:
        # One task per chunk, each on one thread: the cluster's parallelism is its worker
        # threads. pure=False: a rerun after a lost worker recomputes, it does not reuse a
        # cached result.
        futures = client.map(function, *zip(*arguments), pure=False) if arguments else []
        for future in as_completed(futures):
            yield future.result()
    finally:
        client.close()
        if local is not None:
            local.close()


def run_noise_sweep(fovs: Iterable[float], sigmas: Iterable[float], n: int, *, depth: tuple = (1.0, 10.0), seed: int = 0,
                    chunk: int = 1_000_000, threads: int = 0) -> list[dict]:
    """How often the count of a random scene is ambiguous within a bearing noise: for each
    field of view and noise sigma (radians), ``n`` scenes of :class:`SweepSpec`'s
    distribution certified under noise in C++ (p3p::certify_under_noise, all cores); a
    scene is ambiguous when the certificate is critical (the noise may reach a double root,
    a complex pair turning real or a zero depth; or the proof could not show otherwise, so
    the share is an upper bound of the truly ambiguous one). Rows: fov, sigma, n,
    ambiguous (count and share with its 95% Wilson interval), counts (certified 0..4) and
    reasons (per p3p.Critical code). Local backend only; a sample depends on (seed, index)."""
    rows = []
    for fov in fovs:
        for sigma in sigmas:
            counts = np.zeros(MAX_COUNT + 1, dtype=np.int64)
            reasons = np.zeros(N_REASONS, dtype=np.int64)
            t0 = time.perf_counter()
            for start in range(0, n, chunk):
                c, r = _core.certify_noise_random_chunk(seed, start, min(chunk, n - start), float(fov), depth[0], depth[1],
                                                        float(sigma), threads)
                counts += c
                reasons += r
            ambiguous = int(n - counts.sum())
            lo, hi = wilson_interval(ambiguous, n)
            rows.append({"fov": float(fov), "sigma": float(sigma), "n": int(n), "ambiguous": ambiguous,
                         "share": ambiguous / n, "interval": [lo, hi], "counts": counts.tolist(),
                         "reasons": reasons.tolist(), "seconds": time.perf_counter() - t0})
    return rows

