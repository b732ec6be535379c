"""Exact count maps: the number of physical P3P solutions at every point of a grid on a
2-D slice of the parameter space (a, b, p, q, r), each point an exact rational decided by
the oracle (``p3p.count_physical_solutions``), nothing decided in floating point.

>>> from p3p.scale.countmap import Slice, count_map
>>> s = Slice.parse("q", ("1/2", "3/2"), "p", ("1/2", "3/2"), {"a": "1", "b": "1"}, {"r": "q"}, 2)
>>> count_map(s, jobs=1).counts.tolist()
[[1, 3], [0, 4]]
"""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from fractions import Fraction
from typing import Callable, Optional

import numpy as np

from p3p.exact import Params, count_physical_solutions
from p3p.geometry import int_argument

__all__ = ["Slice", "CountMap", "count_map", "count_row", "FIG2_SLICE", "INFINITE", "NOT_A_CAMERA"]

NAMES = ("a", "b", "p", "q", "r")
INFINITE = -1  #: code of a grid point with infinitely many solutions
MAX_RES = 10_000  #: grid points per axis: 10^8 exact counts are days on a few cores
NOT_A_CAMERA = -2  #: no real camera has these angles (p² + q² + r² − pqr − 4 > 0); the count is still given


def _rational(text: str, what: str) -> Fraction:
    try:
        return Fraction(str(text))
    except (ValueError, ZeroDivisionError):
        raise ValueError(f"{what}: {text!r} is not a number (use an int, a decimal or a fraction like 3/2)") from None


@dataclass(frozen=True)
class Slice:
    """A grid on a plane of parameter space: ``x`` and ``y`` name the varying parameters,
    ``fixed`` the constant ones, ``tied`` parameters equal to another (``r = q``).
    Grid points are the centres of ``res × res`` cells of the rectangle."""

    x: str
    x_range: tuple[Fraction, Fraction]
    y: str
    y_range: tuple[Fraction, Fraction]
    fixed: dict
    tied: dict
    res: int

    @staticmethod
    def parse(x: str, x_range, y: str, y_range, fixed: dict, tied: dict, res: int) -> "Slice":
        for name in [x, y, *fixed, *tied, *tied.values()]:
            if name not in NAMES:
                raise ValueError(f"unknown parameter {name!r}; the parameters are a b p q r")
        if x == y:
            raise ValueError("--x and --y must name different parameters")
        given = [x, y, *fixed, *tied]
        if sorted(given) != sorted(NAMES):
            missing = sorted(set(NAMES) - set(given))
            twice = sorted({n for n in given if given.count(n) > 1})
            raise ValueError(
                "every parameter must be the x axis, the y axis, fixed (--fix a=1) or tied (--tie r=q) exactly once"
                + (f"; missing: {' '.join(missing)}" if missing else "")
                + (f"; given twice: {' '.join(twice)}" if twice else "")
            )
        for name, target in tied.items():
            if target in tied:
                raise ValueError(f"--tie {name}={target}: {target} is itself tied")
        if not (isinstance(res, int) and 1 <= res <= MAX_RES):
            raise ValueError(f"--res must be an int in [1, {MAX_RES:,}] (res² exact counts, a few ms each), got {res!r}")
        xr = (_rational(x_range[0], "--x"), _rational(x_range[1], "--x"))
        yr = (_rational(y_range[0], "--y"), _rational(y_range[1], "--y"))
        if not (xr[0] < xr[1] and yr[0] < yr[1]):
            raise ValueError("each range must be given as LOW HIGH with LOW < HIGH")
        fx = {k: _rational(v, f"--fix {k}") for k, v in fixed.items()}
        s = Slice(x, xr, y, yr, fx, dict(tied), res)
        # Every grid point must be a valid parameter point (a, b > 0; |p|, |q|, |r| <= 2).
        for corner in ((0, 0), (res - 1, res - 1)):
            Params.of(s.point(*corner))
        return s

    def coordinate(self, axis: str, k: int) -> Fraction:
        lo, hi = self.x_range if axis == "x" else self.y_range
        return lo + (hi - lo) * Fraction(2 * k + 1, 2 * self.res)

    def point(self, i: int, j: int) -> dict:
        """The exact parameters at column i (x) and row j (y)."""
        values = dict(self.fixed)
        values[self.x] = self.coordinate("x", i)
        values[self.y] = self.coordinate("y", j)
        for name, target in self.tied.items():
            values[name] = values[target]
        return values

    def to_json_key(self) -> dict:
        """The slice as JSON (what a grid sweep's resume file is tied to)."""
        return {"x": self.x, "x_range": [str(v) for v in self.x_range], "y": self.y,
                "y_range": [str(v) for v in self.y_range], "fixed": {k: str(v) for k, v in self.fixed.items()},
                "tied": dict(self.tied), "res": self.res}

    def describe(self) -> str:
        parts = [f"{self.x} in [{self.x_range[0]}, {self.x_range[1]}]", f"{self.y} in [{self.y_range[0]}, {self.y_range[1]}]"]
        parts += [f"{k} = {v}" for k, v in self.fixed.items()] + [f"{k} = {v}" for k, v in self.tied.items()]
        return ", ".join(parts) + f", {self.res}x{self.res} cell centres"


FIG2_SLICE = Slice.parse("q", ("-2", "2"), "p", ("-2", "2"), {"a": "1", "b": "1"}, {"r": "q"}, 200)


@dataclass(frozen=True)
class CountMap:
    """``counts[j, i]``: physical solutions at row j (y) and column i (x), ``INFINITE``
    for infinitely many; ``realizable[j, i]``: a real camera and triangle have these parameters."""

    slice: Slice
    counts: np.ndarray
    realizable: np.ndarray

    def to_json(self) -> dict:
        s = self.slice
        return {
            "x": s.x, "x_range": [str(v) for v in s.x_range], "y": s.y, "y_range": [str(v) for v in s.y_range],
            "fixed": {k: str(v) for k, v in s.fixed.items()}, "tied": s.tied, "res": s.res,
            "x_values": [str(s.coordinate("x", i)) for i in range(s.res)],
            "y_values": [str(s.coordinate("y", j)) for j in range(s.res)],
            "counts": self.counts.tolist(), "realizable": self.realizable.tolist(),
            "codes": {str(INFINITE): "infinitely many solutions"},
        }


def count_row(s: "Slice", j: int) -> tuple[list[int], list[bool]]:
    """Row ``j`` of the map of ``s``: the exact count at each of its points (INFINITE for
    infinitely many) and whether a real camera and triangle have those parameters."""
    counts, real = [], []
    for i in range(s.res):
        v = s.point(i, j)
        res = count_physical_solutions(v)
        counts.append(INFINITE if res.count is None else res.count)
        real.append(res.geometric)  # a real camera and triangle have the parameters
    return counts, real


def count_map(s: Slice, jobs: Optional[int] = None, progress: Optional[Callable[[int, int], None]] = None) -> CountMap:
    """The exact count at every grid point of ``s``, rows in parallel over ``jobs``
    processes (default: all cores); ``progress(done, total)`` after each row."""
    jobs = (os.cpu_count() or 1) if jobs is None else int_argument("jobs", jobs, 1)
    counts = np.zeros((s.res, s.res), dtype=np.int8)
    real = np.zeros((s.res, s.res), dtype=bool)
    rows = range(s.res)
    if jobs <= 1:
        results = map(count_row, [s] * s.res, rows)
        pool = None
    else:
        pool = ProcessPoolExecutor(max_workers=jobs)
        results = pool.map(count_row, [s] * s.res, rows, chunksize=max(1, s.res // (8 * jobs)))
    try:
        for j, (c, r) in enumerate(results):
            counts[j] = c
            real[j] = r
            if progress:
                progress(j + 1, s.res)
    finally:
        if pool:
            pool.shutdown(cancel_futures=True)
    return CountMap(s, counts, real)
