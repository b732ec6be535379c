"""P3P problems from files, for ``p3p solve``: JSON, CSV, .npy and .npz.

* JSON: one problem or a list of them (or ``{"problems": [...]}``); a problem is
  ``{"bearings": 3×3, "points": 3×3}`` or ``{"pixels": 3×2, "K": 3×3, "dist": [...],
  "points": 3×3}`` (``dist`` optional, OpenCV's coefficients).
* CSV with a header: bearings in columns ``bAx bAy bAz bBx … bCz`` or pixels in ``uA vA
  uB vB uC vC`` (then K from ``--K fx fy cx cy``), and points in ``XAx XAy XAz … XCz``.
* .npy: an (N, 2, 3, 3) array (bearings, points) or (2, 3, 3) for one problem; .npz:
  arrays ``bearings`` and ``points`` ((N,3,3) or (3,3)), or ``pixels`` (N,3,2) with ``K``
  (and ``dist``).

Every problem becomes unit bearings and points, (N,3,3) float64 each; anything malformed
raises ValueError naming the file, the problem and what is wrong.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any, Optional

import numpy as np

from p3p.camera import bearings_from_pixels

__all__ = ["read_problems"]

_ROWS = "ABC"
BEARING_COLUMNS = [f"b{r}{c}" for r in _ROWS for c in "xyz"]
PIXEL_COLUMNS = [f"{a}{r}" for r in _ROWS for a in "uv"]
POINT_COLUMNS = [f"X{r}{c}" for r in _ROWS for c in "xyz"]


def _array(value: Any, shape: tuple, what: str) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what} is not numeric") from None
    if arr.shape == (3, 1, 2) and shape == (3, 2):
        arr = arr[:, 0, :]
    if arr.shape != shape:
        raise ValueError(f"{what} must have shape {shape}, got {arr.shape}")
    return arr


def _from_pixels(pixels, K, dist, what: str) -> np.ndarray:
    try:
        return bearings_from_pixels(_array(pixels, (3, 2), f"{what}: pixels"), K, dist)
    except ValueError as err:
        raise ValueError(f"{what}: {err}") from None


def _problem(obj: Any, what: str, K_default) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(obj, dict):
        raise ValueError(f"{what}: expected an object with 'points' and 'bearings' or 'pixels'")
    if "points" not in obj:
        raise ValueError(f"{what}: missing 'points'")
    X = _array(obj["points"], (3, 3), f"{what}: points")
    if "bearings" in obj:
        return _array(obj["bearings"], (3, 3), f"{what}: bearings"), X
    if "pixels" in obj:
        K = obj.get("K", K_default)
        if K is None:
            raise ValueError(f"{what}: pixels need 'K' (or --K fx fy cx cy)")
        return _from_pixels(obj["pixels"], K, obj.get("dist"), what), X
    raise ValueError(f"{what}: missing 'bearings' (or 'pixels' with 'K')")


def _read_json(path: Path, K) -> list[tuple[np.ndarray, np.ndarray]]:
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise ValueError(f"{path}: not valid JSON ({err.msg} at line {err.lineno})") from None
    if isinstance(data, dict) and "problems" in data:
        data = data["problems"]
    items = data if isinstance(data, list) else [data]
    return [_problem(item, f"{path}: problem {k}", K) for k, item in enumerate(items)]


def _read_csv(path: Path, K) -> list[tuple[np.ndarray, np.ndarray]]:
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        header = reader.fieldnames or []
        missing = [c for c in POINT_COLUMNS if c not in header]
        if missing:
            raise ValueError(f"{path}: missing column(s) {' '.join(missing)} (points are XAx XAy XAz ... XCz)")
        use_pixels = not all(c in header for c in BEARING_COLUMNS)
        if use_pixels and not all(c in header for c in PIXEL_COLUMNS):
            raise ValueError(f"{path}: needs bearing columns {' '.join(BEARING_COLUMNS)} or pixel columns {' '.join(PIXEL_COLUMNS)}")
        if use_pixels and K is None:
            raise ValueError(f"{path}: pixel columns need --K fx fy cx cy")
        out = []
        for k, row in enumerate(reader):
            what = f"{path}: row {k + 2}"
            empty = [c for c in header if row.get(c) in (None, "")]
            if empty:
                raise ValueError(f"{what}: no value in column(s) {' '.join(empty[:6])}{' ...' if len(empty) > 6 else ''}")
            try:
                X = np.array([float(row[c]) for c in POINT_COLUMNS]).reshape(3, 3)
                if use_pixels:
                    b = _from_pixels(np.array([float(row[c]) for c in PIXEL_COLUMNS]).reshape(3, 2), K, None, what)
                else:
                    b = np.array([float(row[c]) for c in BEARING_COLUMNS]).reshape(3, 3)
            except (TypeError, ValueError) as err:
                raise ValueError(f"{what}: {err}") from None
            out.append((b, X))
        return out


def _read_numpy(path: Path, K) -> list[tuple[np.ndarray, np.ndarray]]:
    try:
        data = np.load(path, allow_pickle=False)
    except EOFError:
        raise ValueError(f"{path}: the file is empty") from None
    except (ValueError, OSError) as err:
        # numpy's own message may suggest loading pickles, which p3p never does: say what
        # the file is not, and what a problem file must hold.
        what = "an array of Python objects" if "Object arrays" in str(err) else "not in NumPy's .npy/.npz format"
        raise ValueError(f"{path}: {what}; a problem file holds float arrays (see 'p3p solve --help')") from None
    if isinstance(data, np.ndarray):
        arr = data.astype(float)
        if arr.shape == (2, 3, 3):
            arr = arr[None]
        if arr.ndim != 4 or arr.shape[1:] != (2, 3, 3):
            raise ValueError(f"{path}: a .npy file must hold an (N, 2, 3, 3) array (bearings, points), got {arr.shape}")
        return [(a[0], a[1]) for a in arr]
    with data:
        if "points" not in data.files:
            raise ValueError(f"{path}: missing array 'points'")
        X = np.asarray(data["points"], float)
        X = X[None] if X.shape == (3, 3) else X
        if "bearings" in data.files:
            b = np.asarray(data["bearings"], float)
            b = b[None] if b.shape == (3, 3) else b
            if b.shape != X.shape or b.shape[1:] != (3, 3):
                raise ValueError(f"{path}: bearings {b.shape} and points {X.shape} must both be (N, 3, 3)")
            return list(zip(b, X))
        if "pixels" in data.files:
            Kf = data["K"] if "K" in data.files else K
            if Kf is None:
                raise ValueError(f"{path}: pixels need an array 'K' (or --K fx fy cx cy)")
            dist = data["dist"] if "dist" in data.files else None
            px = np.asarray(data["pixels"], float)
            px = px[None] if px.shape == (3, 2) else px
            if px.shape[0] != X.shape[0]:
                raise ValueError(f"{path}: {px.shape[0]} pixel triples but {X.shape[0]} point triples")
            return [(_from_pixels(p, Kf, dist, f"{path}: problem {k}"), x) for k, (p, x) in enumerate(zip(px, X))]
        raise ValueError(f"{path}: needs an array 'bearings' or 'pixels'")


def read_problems(path: Any, K: Optional[Any] = None) -> tuple[np.ndarray, np.ndarray]:
    """(bearings, points), each (N,3,3) float64, from a .json, .csv, .npy or .npz file."""
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{path}: a directory, not a problem file")
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    suffix = path.suffix.lower()
    readers = {".json": _read_json, ".csv": _read_csv, ".npy": _read_numpy, ".npz": _read_numpy}
    if suffix not in readers:
        raise ValueError(f"{path}: unknown format {suffix!r} (use .json, .csv, .npy or .npz)")
    problems = readers[suffix](path, K)
    if not problems:
        raise ValueError(f"{path}: no problems in the file")
    b = np.ascontiguousarray(np.stack([p[0] for p in problems]))
    X = np.ascontiguousarray(np.stack([p[1] for p in problems]))
    return b, X
