"""Certified counts from float data (include/p3p/certify.hpp), with the exact oracle behind.

A float instance *is* an exact rational instance; :func:`certify` returns its exact number
of physical solutions, proved in floating point with bounded rounding, or says that the
instance is critical (within rounding of a configuration where the count changes) and
why. With ``exact_fallback=True`` a critical instance is decided by the exact oracle on the
same float data, so the count is then always the truth.

>>> import numpy as np, p3p
>>> X = np.array([[0.0, 0, 4], [1, 0, 5], [0, 1, 6]])
>>> p3p.certify(X, X)
Certificate(count=2, critical=False, reason='certified', exact=False)
"""

from __future__ import annotations

import enum
import os
from concurrent.futures import ProcessPoolExecutor
from typing import Any, NamedTuple

import numpy as np

from p3p import _core
from p3p.geometry import Pose
from p3p.solver import instance_arrays

__all__ = ["BatchCertificate", "Certificate", "CertifiedSolve", "Critical", "certify", "certify_batch", "solve_certified"]


class Critical(enum.IntEnum):
    """Why a count could not be certified in floating point (codes of ``p3p::Critical``)."""

    NONE = 0  #: certified
    NEAR_DOUBLE = 1  #: two solutions within rounding of each other (a near-double root)
    DEPTH_NEAR_ZERO = 2  #: a solution whose depth of A or B is within rounding of 0
    NEAR_INFINITY = 3  #: a solution whose depth of C is within rounding of 0 (x, y -> inf)
    NEAR_CIRCUMCIRCLE = 4  #: within rounding of an infinite solution set
    UNVERIFIED = 5  #: the fast construction did not find every solution
    INVALID_INPUT = 6  #: not a P3P instance (the batch's status says why)

    @property
    def label(self) -> str:
        """The short name used in :class:`Certificate` (``'near_double'``, ...)."""
        return "certified" if self is Critical.NONE else self.name.lower()

    @property
    def description(self) -> str:
        return _core.CRITICAL_DESCRIPTIONS[self.value]


class Certificate(NamedTuple):
    """The number of physical solutions of an instance's exact value, or why it is unknown.

    ``count`` is an int when certified (``critical`` False) or decided exactly (``exact``
    True), else None. ``reason`` is ``'certified'``, ``'exact'`` or a :class:`Critical`
    label; ``'infinite_solutions'`` with ``count`` None when the exact oracle finds
    infinitely many.
    """

    count: int | None
    critical: bool
    reason: str
    exact: bool


class CertifiedSolve(NamedTuple):
    """``p3p.solve(..., certify=True)``: the poses (with their flags) and the certificate."""

    poses: list[Pose]
    certificate: Certificate


class BatchCertificate(NamedTuple):
    """Certificates of N instances.

    ``counts`` (N,) int8: the count, -1 where critical (or invalid); ``reasons`` (N,) uint8
    :class:`Critical` codes; ``status`` (N,) uint8 :class:`p3p.Status` codes of the input;
    ``exact`` (N,) bool: the count was decided by the exact oracle (``exact_fallback``).
    With the fallback, a row is -1 only for invalid input or an infinite solution set
    (``status`` then says which).
    """

    counts: np.ndarray
    reasons: np.ndarray
    status: np.ndarray
    exact: np.ndarray


def _exact_count(b: np.ndarray, X: np.ndarray) -> int | None:
    """The exact oracle on the float data (None: infinitely many solutions)."""
    from p3p.geometry import exact_pose_count

    try:
        return exact_pose_count(b, X)
    except ValueError:
        return None


def _exact_certificate(b: np.ndarray, X: np.ndarray) -> Certificate:
    n = _exact_count(b, X)
    if n is None:
        return Certificate(None, True, "infinite_solutions", True)
    return Certificate(n, False, "exact", True)


def certify(bearings: Any, points: Any, exact_fallback: bool = False) -> Certificate:
    """The certified number of physical solutions of one instance (bearings, points (3,3)).

    Raises ValueError for input that is not an instance, as :func:`p3p.solve` does.
    """
    b, X = instance_arrays(bearings, points)
    count, reason, status = _core.certify_one(b, X)
    if status not in (0, 1) and status != 10:
        raise ValueError(_core.instance_problem(b, X, status))
    if count >= 0:
        return Certificate(count, False, "certified", False)
    if exact_fallback:
        return _exact_certificate(b, X)
    return Certificate(None, True, Critical(reason).label, False)


def solve_certified(bearings: Any, points: Any, exact_fallback: bool = False) -> CertifiedSolve:
    """All poses of one instance and its certificate, from one computation.

    On a certified instance the poses are the proved solutions (flags all False); on a
    critical one they are :func:`p3p.solve`'s, each flagged ``boundary`` or
    ``near_double`` where its error bound reaches a depth of 0 or another solution.
    """
    b, X = instance_arrays(bearings, points)
    poses, count, reason = _core.solve_certified_one(b, X)
    if count >= 0:
        return CertifiedSolve(poses, Certificate(count, False, "certified", False))
    if exact_fallback:
        return CertifiedSolve(poses, _exact_certificate(b, X))
    return CertifiedSolve(poses, Certificate(None, True, Critical(reason).label, False))


def _exact_counts(rows: tuple[np.ndarray, np.ndarray]) -> list[int]:
    """Worker: exact counts of a chunk of rows (-1 for an infinite set)."""
    B, X = rows
    out = []
    for b, x in zip(B, X):
        n = _exact_count(b, x)
        out.append(-1 if n is None else n)
    return out


def _pool_size(threads: int | None) -> int:
    return threads if threads is not None else (os.cpu_count() or 1)


# Rows decided exactly in the calling process below this many (a process pool costs more
# to start, ~0.2 s, than a few dozen exact counts at ~0.2-5 ms each).
_POOL_MIN_ROWS = 64


def certify_batch(bearings: Any, points: Any, exact_fallback: bool = False, threads: int | None = None) -> BatchCertificate:
    """Certificates of N instances (arrays (N,3,3), float32 or float64): all cores, GIL
    released. With ``exact_fallback`` the critical rows (only those) are decided by the
    exact oracle, in parallel over ``threads`` processes (default: all cores)."""
    from p3p.solver import batch_arguments

    b, X, nthreads = batch_arguments(bearings, points, threads)
    counts, reasons, status = _core.certify_batch(b, X, nthreads)
    exact = np.zeros(len(counts), dtype=bool)
    if exact_fallback:
        rows = np.flatnonzero((counts < 0) & ((status == 0) | (status == 1)))
        if len(rows):
            B64, X64 = b[rows].astype(np.float64), X[rows].astype(np.float64)
            workers = min(_pool_size(threads), max(1, len(rows) // _POOL_MIN_ROWS))
            if workers <= 1:
                found = _exact_counts((B64, X64))
            else:
                parts = np.array_split(np.arange(len(rows)), workers * 4)
                with ProcessPoolExecutor(max_workers=workers) as pool:
                    found = [n for chunk in pool.map(_exact_counts, [(B64[p], X64[p]) for p in parts]) for n in chunk]
            found = np.asarray(found, dtype=np.int8)
            counts[rows] = found
            exact[rows] = True
            status[rows[found < 0]] = 10  # p3p.Status.INFINITE_SOLUTIONS
    return BatchCertificate(counts, reasons, status, exact)
