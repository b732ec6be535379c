"""Certified counts from float data (include/p3p/certify.hpp), with the exact oracle behind.

A float instance *is* an exact rational instance; :func:`certify` returns its exact number
of physical solutions, proved in floating point with bounded rounding, or says that the
instance is critical (within rounding of a configuration where the count changes) and
why. With ``exact_fallback=True`` a critical instance is decided by the exact oracle on the
same float data, so the count is then always the truth.

>>> import numpy as np, p3p
>>> X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])
>>> p3p.certify(X, X)
Certificate(count=2, critical=False, reason=Critical.NONE, exact=False, status=Status.OK)
"""

from __future__ import annotations

import enum
import math
import os
from concurrent.futures import ProcessPoolExecutor
from typing import Any, NamedTuple

import numpy as np

from p3p import _core
from p3p.camera import bearings_from_pixels
from p3p.exact import InfiniteSolutions
from p3p.geometry import Pose, batch_arguments, exact_pose_count, instance_arrays
from p3p.solver import Status, noise_argument

__all__ = ["BatchCertificate", "Certificate", "CertifiedSolve", "Critical", "StabilityRadius", "certified_noise_radius", "certify", "certify_batch",
           "solve_certified", "stability_radius", "stability_radius_pixels"]


Critical = enum.IntEnum("Critical", {name.upper(): code for name, code in _core.critical_codes().items()},
                        module=__name__)
Critical.__doc__ = """Why a count could not be certified in floating point: the codes and names of
``p3p::Critical`` (include/p3p/certify.hpp), as in :class:`Certificate` and
:class:`BatchCertificate`. ``NONE``: certified."""
Critical.label = property(lambda self: "certified" if self is Critical.NONE else self.name.lower(),
                          doc="The short name: 'certified', 'near_double', 'depth_near_zero', ...")
Critical.description = property(lambda self: _core.CRITICAL_DESCRIPTIONS[self.value],
                                doc="One line on what the code means.")
Critical.__repr__ = lambda self: f"Critical.{self.name}"


class Certificate(NamedTuple):
    """The number of physical solutions of an instance's exact value, or why it is unknown.

    ``count``: an int when certified in floating point or decided by the exact oracle
    (``exact`` True), else None (``critical`` True). ``reason``: the :class:`Critical` code of
    the float proof (``Critical.NONE`` when it certified; when ``exact``, why the oracle had
    to decide). ``status``: the :class:`p3p.Status` of the input, ``INFINITE_SOLUTIONS`` (with
    ``count`` None) for a camera on the circumcircle of the points. The same fields as a row of
    :class:`BatchCertificate` (:meth:`BatchCertificate.certificate`).
    """

    count: int | None
    critical: bool
    reason: Critical
    exact: bool
    status: Status = Status.OK

    @property
    def label(self) -> str:
        """'certified', 'exact', 'infinite_solutions' or the critical reason's label."""
        if self.status == Status.INFINITE_SOLUTIONS:
            return "infinite_solutions"
        if self.exact:
            return "exact"
        return self.reason.label


class CertifiedSolve(NamedTuple):
    """:func:`solve_certified`: the poses (with their flags) and the certificate."""

    poses: list[Pose]
    certificate: Certificate


class BatchCertificate(NamedTuple):
    """Certificates of N instances.

    ``counts`` (N,) int8: the count, -1 where critical, invalid or infinite; ``reasons`` (N,)
    uint8 :class:`Critical` codes; ``status`` (N,) uint8 :class:`p3p.Status` codes of the input;
    ``exact`` (N,) bool: the count was decided by the exact oracle (``exact_fallback``).
    With the fallback, a row is -1 only for invalid input or an infinite solution set
    (``status`` then says which). :meth:`certificate` gives row i as a :class:`Certificate`.
    """

    counts: np.ndarray
    reasons: np.ndarray
    status: np.ndarray
    exact: np.ndarray

    def certificate(self, i: int) -> Certificate:
        """Row ``i`` as a :class:`Certificate`, with its codes named."""
        n = int(self.counts[i])
        return Certificate(None if n < 0 else n, n < 0, Critical(int(self.reasons[i])), bool(self.exact[i]),
                           Status(int(self.status[i])))


def _exact_certificate(b: np.ndarray, X: np.ndarray, reason: Critical) -> Certificate:
    """The exact oracle's count of the float data, for a row the float proof left critical."""
    try:
        return Certificate(exact_pose_count(b, X), False, reason, True)
    except InfiniteSolutions:
        return Certificate(None, True, reason, True, Status.INFINITE_SOLUTIONS)


_CRITICAL = tuple(Critical)  # by code: indexing is cheaper than the enum's lookup, per call
_STATUS = tuple(Status)
_VALID = (int(Status.OK), int(Status.NO_SOLUTION), int(Status.INFINITE_SOLUTIONS))
_FLOAT_CERTIFICATES: dict[tuple[int, int, int], Certificate] = {}  # immutable: one per outcome


def _certificate(count: int, reason: int, status: int, b, X, exact_fallback: bool) -> Certificate:
    """The certificate of the float proof's (count, reason, status); with ``exact_fallback``
    a critical one decided by the exact oracle on the same data."""
    if exact_fallback is not False and exact_fallback is not True:
        raise TypeError(f"exact_fallback must be True or False, got {type(exact_fallback).__name__}")
    if exact_fallback and count < 0 and status != Status.INFINITE_SOLUTIONS:
        return _exact_certificate(b, X, _CRITICAL[reason])
    key = (count, reason, status)
    cert = _FLOAT_CERTIFICATES.get(key)
    if cert is None:
        cert = Certificate(None if count < 0 else count, count < 0, _CRITICAL[reason], False, _STATUS[status])
        _FLOAT_CERTIFICATES[key] = cert
    return cert


def _checked_core_call(core_call, bearings: Any, points: Any):
    """``core_call(bearings, points)`` and the arrays it ran on: float64 (3, 3) arrays go
    straight to the core (the cheap path per call); anything else is converted and checked."""
    try:
        return core_call(bearings, points), bearings, points
    except TypeError:
        b, X = instance_arrays(bearings, points)
        return core_call(b, X), b, X


def certify(bearings: Any, points: Any, *, exact_fallback: bool = False, noise: float = 0.0,
            point_noise: float = 0.0) -> Certificate:
    """The certified number of physical solutions of one instance (bearings, points (3,3)).

    With ``noise`` (radians: the largest angle between a given bearing and the true one)
    or ``point_noise`` (world units: the largest error of a world point's coordinate), the
    count is certified for *every* instance within that noise (include/p3p/noise.hpp), or
    the certificate is critical with the reason: ``NEAR_DOUBLE`` (two solutions may meet,
    or a complex pair turn real), ``DEPTH_NEAR_ZERO`` / ``NEAR_INFINITY`` (a depth may reach
    0), ``UNVERIFIED`` (a side may shrink to 0). ``noise=0`` is the certificate of the
    instance as given. ``exact_fallback`` decides one instance, so it takes no noise.

    Raises ValueError for input that is not an instance, as :func:`p3p.solve` does.
    """
    if noise != 0 or point_noise != 0:
        return _certify_under_noise(bearings, points, noise, point_noise, exact_fallback)
    (count, reason, status), b, X = _checked_core_call(_core.certify_one, bearings, points)
    if status not in _VALID:
        raise ValueError(_core.instance_problem(b, X, status))
    if reason == _NEAR_CIRCUMCIRCLE and status != _INFINITE and _on_the_circumcircle(b, X):
        status = _INFINITE
    return _certificate(count, reason, status, b, X, exact_fallback)


_NEAR_CIRCUMCIRCLE = int(Critical.NEAR_CIRCUMCIRCLE)


def _certify_under_noise(bearings: Any, points: Any, noise: Any, point_noise: Any, exact_fallback: Any) -> Certificate:
    """:func:`certify` with noise: the core's certificate of every instance within it."""
    sigma, s = noise_argument("noise", noise), noise_argument("point_noise", point_noise)
    if exact_fallback is not False:
        raise ValueError("exact_fallback decides the instance as given; it takes no noise")
    b, X = instance_arrays(bearings, points)
    count, reason, status = _core.certify_noise_one(b, X, sigma, s)
    if status not in _VALID:
        raise ValueError(_core.instance_problem(b, X, status))
    return _certificate(count, reason, status, b, X, False)


def _on_the_circumcircle(b, X) -> bool:
    """Whether the camera is exactly on the circumcircle of the points, in their plane (the
    solver's exact test, circumcircle.hpp): what a certificate critical near it becomes."""
    try:
        _core.solve_one(b, X)
    except InfiniteSolutions:
        return True
    return False


def solve_certified(bearings: Any, points: Any, *, exact_fallback: bool = False) -> CertifiedSolve:
    """All poses of one instance and its certificate, from one computation.

    On a certified instance the poses are the proved solutions (flags all False); on a
    critical one they are :func:`p3p.solve`'s, each flagged ``boundary`` or
    ``near_double`` where its error bound reaches a depth of 0 or another solution.
    Raises :class:`p3p.InfiniteSolutions` for a camera on the circumcircle of the points
    (no finite list of poses), ValueError for input that is not an instance.
    """
    # The core builds the CertifiedSolve itself, its certificate made once per outcome
    # (set_certified_types below): the cost per call is about that of p3p.solve
    # (bench/solve_bench.py). float64 (3, 3) arrays go to the core as they are.
    b, X = bearings, points
    try:
        out = _core.solve_certified_one(b, X)
    except TypeError:
        b, X = instance_arrays(bearings, points)
        out = _core.solve_certified_one(b, X)
    if exact_fallback is False:
        return out
    if exact_fallback is not True:
        raise TypeError(f"exact_fallback must be True or False, got {type(exact_fallback).__name__}")
    if out.certificate.critical:
        return CertifiedSolve(out.poses, _exact_certificate(b, X, out.certificate.reason))
    return out


def _float_certificate(count: int, reason: int, status: int) -> Certificate:
    """The certificate of the float proof's (count, reason, status) codes."""
    return _certificate(count, reason, status, None, None, False)


_core.set_certified_types(CertifiedSolve, _float_certificate)

_INFINITE = int(Status.INFINITE_SOLUTIONS)


def _noise_column(name: str, value: Any, n: int) -> np.ndarray:
    """A noise level per row: a number or an (n,) array, each finite and >= 0."""
    if np.isscalar(value):
        return np.full(n, noise_argument(name, value))
    a = np.ascontiguousarray(value, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"{name} must be a number or an array of shape ({n},), got shape {a.shape}")
    if not (np.all(np.isfinite(a)) and np.all(a >= 0)):
        raise ValueError(f"{name} must be finite and >= 0")
    return a


def _exact_counts(rows: tuple[np.ndarray, np.ndarray]) -> list[int]:
    """Worker: exact counts of a chunk of rows (-1 for an infinite set)."""
    out = []
    for b, x in zip(*rows):
        try:
            out.append(exact_pose_count(b, x))
        except InfiniteSolutions:
            out.append(-1)
    return out


# Rows decided exactly in the calling process below this many (a process pool costs more
# to start, ~0.2 s, than a few dozen exact counts at ~0.2-5 ms each).
_POOL_MIN_ROWS = 64


def certify_batch(bearings: Any, points: Any, *, exact_fallback: bool = False, threads: int | None = None,
                  noise: Any = 0.0, point_noise: Any = 0.0) -> BatchCertificate:
    """Certificates of N instances (arrays (N,3,3), float32 or float64): all cores, GIL
    released. With ``exact_fallback`` the critical rows (only those) are decided by the
    exact oracle, in parallel over ``threads`` processes (default: all cores).

    ``noise`` / ``point_noise``: as in :func:`certify`, a number or an (N,) array (one
    level per row); each row's count then holds for every instance within its noise
    (``exact_fallback`` takes no noise)."""
    if exact_fallback is not False and exact_fallback is not True:
        raise TypeError(f"exact_fallback must be True or False, got {type(exact_fallback).__name__}")
    b, X, nthreads = batch_arguments(bearings, points, threads)
    if not (np.isscalar(noise) and noise == 0 and np.isscalar(point_noise) and point_noise == 0):
        if exact_fallback:
            raise ValueError("exact_fallback decides the instances as given; it takes no noise")
        angle, coordinate = _noise_column("noise", noise, len(b)), _noise_column("point_noise", point_noise, len(b))
        counts, reasons, status = _core.certify_noise_batch(b.astype(np.float64), X.astype(np.float64), angle,
                                                            coordinate, nthreads)
        return BatchCertificate(counts, reasons, status, np.zeros(len(counts), dtype=bool))
    counts, reasons, status = _core.certify_batch(b, X, nthreads)
    near = np.flatnonzero(reasons == _NEAR_CIRCUMCIRCLE)
    if len(near):  # the solver's exact test says which of these are on the circumcircle
        solved_status = _core.solve_batch(np.ascontiguousarray(b[near]), np.ascontiguousarray(X[near]), nthreads)[4]
        status[near[solved_status == _INFINITE]] = _INFINITE
    exact = np.zeros(len(counts), dtype=bool)
    if exact_fallback:
        rows = np.flatnonzero((counts < 0) & ((status == 0) | (status == 1)))
        if len(rows):
            B64, X64 = b[rows].astype(np.float64), X[rows].astype(np.float64)
            workers = min(threads or os.cpu_count() or 1, max(1, len(rows) // _POOL_MIN_ROWS))
            if workers <= 1:
                found = _exact_counts((B64, X64))
            else:
                parts = np.array_split(np.arange(len(rows)), workers * 4)
                with ProcessPoolExecutor(max_workers=workers) as pool:
                    found = [n for chunk in pool.map(_exact_counts, [(B64[p], X64[p]) for p in parts]) for n in chunk]
            found = np.asarray(found, dtype=np.int8)
            counts[rows] = found
            exact[rows] = True
            status[rows[found < 0]] = Status.INFINITE_SOLUTIONS
    return BatchCertificate(counts, reasons, status, exact)


class StabilityRadius(NamedTuple):
    """:func:`stability_radius`: ``count`` holds for every instance whose bearings are each
    within the angle ``lower`` (radians) of the given ones (certified, :func:`certify` with
    ``noise=lower``); ``witness`` (bearings (3,3), with the same points) is within ``upper``
    of them and has ``witness_count`` poses (decided exactly), another count; ``upper`` is
    inf and ``witness`` None where the search found none. :func:`stability_radius_pixels`
    gives ``lower`` and ``upper`` in pixels."""

    lower: float
    upper: float
    count: int | None
    witness: np.ndarray | None
    witness_count: int | None


def _exact_count(b: np.ndarray, X: np.ndarray) -> int | None:
    """The exact count of a float instance (None for an infinite set)."""
    return certify(b, X, exact_fallback=True).count


def _angle(u: np.ndarray, v: np.ndarray) -> float:
    """The largest angle between corresponding rows (radians)."""
    u = u / np.linalg.norm(u, axis=1)[:, None]
    v = v / np.linalg.norm(v, axis=1)[:, None]
    return float(np.max(np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), np.sum(u * v, axis=1))))


def _turned(b: np.ndarray, directions: np.ndarray, angle: float) -> np.ndarray:
    """Each unit bearing turned by ``angle`` towards its direction (made tangent)."""
    u = b / np.linalg.norm(b, axis=1)[:, None]
    w = directions - np.sum(directions * u, axis=1)[:, None] * u
    w = w / np.linalg.norm(w, axis=1)[:, None]
    return np.cos(angle) * u + np.sin(angle) * w


def _witness_directions(b: np.ndarray, rng: np.random.Generator, n_random: int) -> list[np.ndarray]:
    """Directions to push the bearings: each towards or away from the other two (the 8 sign
    patterns, which move the three angles to the corners of their box), then random ones."""
    u = b / np.linalg.norm(b, axis=1)[:, None]
    mean_of_others = np.array([u[(i + 1) % 3] + u[(i + 2) % 3] for i in range(3)])
    out = [(2 * np.array(s)[:, None] - 1) * mean_of_others for s in np.ndindex(2, 2, 2)]
    return out + [rng.normal(size=(3, 3)) for _ in range(n_random)]


def certified_noise_radius(bearings: Any, points: Any, *, rel_tol: float = 0.05) -> float:
    """The largest bearing noise (radians, to ``rel_tol`` by bisection in log scale from
    1e-12) at which :func:`certify` with ``noise`` certifies the instance's count: a certified
    lower bound of its stability radius (:func:`stability_radius` adds the upper bound and
    its witness). 0.0 where the instance itself is critical."""
    b, X = instance_arrays(bearings, points)
    base = certify(b, X)
    if base.critical:
        return 0.0
    lo, hi, s = 0.0, None, 1e-12
    while s < 1.0:
        if certify(b, X, noise=s).count == base.count:
            lo, s = s, s * 10
        else:
            hi = s
            break
    while hi is not None and lo > 0 and hi / lo > 1 + rel_tol:
        mid = math.sqrt(lo * hi)
        if certify(b, X, noise=mid).count == base.count:
            lo = mid
        else:
            hi = mid
    return lo


def stability_radius(bearings: Any, points: Any, *, rel_tol: float = 0.05, n_random: int = 24,
                     seed: int = 0) -> StabilityRadius:
    """The bearing noise the instance's count survives: a certified lower bound (the
    largest angle at which :func:`certify` with ``noise`` certifies the count, by bisection
    in log scale to ``rel_tol``) and an upper bound with a witness: a perturbed instance
    within ``upper`` whose exact count differs (found by pushing the bearings towards and
    away from each other and in ``n_random`` random directions, at growing angles, then
    bisected along the direction that changed the count). ValueError for input that is
    not an instance."""
    b, X = instance_arrays(bearings, points)
    base = certify(b, X)
    count = base.count if not base.critical else _exact_count(b, X)
    lower = certified_noise_radius(b, X, rel_tol=rel_tol)
    rng = np.random.default_rng(seed)
    directions = _witness_directions(b, rng, n_random)
    t = max(lower, 1e-12)
    while t < math.pi / 8:
        for d in directions:
            found = _exact_count(_turned(b, d, t), X)
            if found != count:
                return _bisected_witness(b, X, d, t, lower, count)
        t *= 2
    return StabilityRadius(lower, math.inf, count, None, None)


def _bisected_witness(b, X, direction, t: float, lower: float, count) -> StabilityRadius:
    """The smallest angle along ``direction`` (to 1%) at which the exact count differs."""
    lo, hi = lower, t
    witness = _turned(b, direction, t)
    while hi - lo > 0.01 * hi:
        mid = (lo + hi) / 2
        cand = _turned(b, direction, mid)
        if _exact_count(cand, X) != count:
            hi, witness = mid, cand
        else:
            lo = mid
    upper = _angle(b, witness) * (1 + 1e-9)
    return StabilityRadius(lower, max(upper, lower), count, witness, _exact_count(witness, X))


def stability_radius_pixels(uv: Any, points: Any, K: Any, dist: Any = None, **options) -> StabilityRadius:
    """:func:`stability_radius` of pixels (3,2) with camera matrix K (and OpenCV distortion
    ``dist``), ``lower`` and ``upper`` in pixels. Without distortion both are exact
    conversions: a pixel moved by d moves its bearing by at most d / s_min(K[:2, :2]) (the
    inverse gnomonic map is 1-Lipschitz), so ``lower`` pixels is certified; ``upper`` is
    the largest pixel displacement of the witness. With ``dist`` they are first order:
    each pixel's bearing Jacobian (by central differences) converts them."""
    uv = np.asarray(uv, dtype=float).reshape(3, 2)
    K = np.asarray(K, dtype=float)
    b = bearings_from_pixels(uv, K, dist)
    r = stability_radius(b, points, **options)
    if dist is None:
        s_min = float(np.linalg.svd(K[:2, :2], compute_uv=False)[-1])
        upper = math.inf
        if r.witness is not None:
            w = r.witness
            m = w[:, :2] / w[:, 2:3]
            upper = float(np.max(np.linalg.norm(m @ K[:2, :2].T + K[:2, 2] - uv, axis=1)))
        return r._replace(lower=r.lower * s_min * (1 - 1e-12), upper=upper)
    h = 1e-3
    gains = []
    for i in range(3):
        cols = []
        for k in range(2):
            e = np.zeros(2)
            e[k] = h
            plus = bearings_from_pixels(uv[i:i + 1] + e, K, dist)[0]
            minus = bearings_from_pixels(uv[i:i + 1] - e, K, dist)[0]
            cols.append((plus - minus) / (2 * h))
        gains.append(np.linalg.svd(np.array(cols).T, compute_uv=False))
    largest = max(g[0] for g in gains)
    smallest = min(g[-1] for g in gains)
    return r._replace(lower=r.lower / largest, upper=r.upper / smallest)
