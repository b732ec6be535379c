"""P3P problems from files, for ``p3p solve``: JSON, CSV, .npy and .npz.

* JSON: one problem or a list of them (or ``{"problems": [...]}``); a problem is
  ``{"bearings": 3×3, "points": 3×3}`` or ``{"pixels": 3×2, "K": 3×3, "dist": [...],
  "points": 3×3}`` (``dist`` optional, OpenCV's coefficients).
* CSV with a header: bearings in columns ``bAx bAy bAz bBx … bCz`` or pixels in ``uA vA
  uB vB uC vC`` (then K from ``--K fx fy cx cy``), and points in ``XAx XAy XAz … XCz``.
* .npy: an (N, 2, 3, 3) array (bearings, points) or (2, 3, 3) for one problem; .npz:
  arrays ``bearings`` and ``points`` ((N,3,3) or (3,3)), or ``pixels`` (N,3,2) with ``K``
  (and ``dist``).

Every problem becomes bearings (pixels: unit bearings through K; given bearings: as given,
the solvers normalise them) and points, (N,3,3) float64 each. A file that is malformed (not
readable, wrong shapes, cells that are not numbers) raises ValueError naming the file, the
problem and what is wrong; a problem that is no P3P instance (a zero or NaN bearing, collinear
points) is read, and the solvers give it its status row by row.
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
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{what} is not numeric (or a number beyond float64)") from None
    if arr.shape == (3, 1, 2) and shape == (3, 2):
        arr = arr[:, 0, :]
    if arr.shape != shape:
        raise ValueError(f"{what} must have shape {shape}, got {arr.shape}")
    return arr


def _from_pixels(pixels, K, dist, what: str) -> np.ndarray:
    px = _array(pixels, (3, 2), f"{what}: pixels")
    try:
        return bearings_from_pixels(px, K, dist)
    except ValueError as err:
        raise ValueError(f"{what}: {err}") from None


def _problem(obj: Any, what: str, K_default) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(obj, dict):
        raise ValueError(f"{what}: expected an object with 'points' and 'bearings' or 'pixels'")
    if "points" not in obj:
        raise ValueError(f"{what}: missing 'points'")
    X = _array(obj["points"], (3, 3), f"{what}: points")
    if "bearings" in obj and "pixels" in obj:
        raise ValueError(f"{what}: give 'bearings' or 'pixels' (with 'K'), not both")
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
        data = json.loads(_text_of(path))
    except json.JSONDecodeError as err:
        raise ValueError(f"{path}: not valid JSON ({err.msg} at line {err.lineno})") from None
    if isinstance(data, dict) and "problems" in data:
        data = data["problems"]
    items = data if isinstance(data, list) else [data]
    return [_problem(item, f"{path}: problem {k}", K) for k, item in enumerate(items)]


def _text_of(path: Path) -> str:
    """The file as UTF-8 text (a byte-order mark dropped), or ValueError naming it."""
    try:
        return path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as err:
        raise ValueError(f"{path}: not UTF-8 text (byte {err.start}); JSON and CSV problem files are text") from None


def _read_csv(path: Path, K) -> list[tuple[np.ndarray, np.ndarray]]:
    import io

    with io.StringIO(_text_of(path), newline="") as fh:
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
            if None in row:  # DictReader's key for cells beyond the header
                raise ValueError(f"{what}: {len(row[None])} more cell(s) than the header has columns")
            try:
                X = np.array([float(row[c]) for c in POINT_COLUMNS]).reshape(3, 3)
                px = np.array([float(row[c]) for c in PIXEL_COLUMNS]).reshape(3, 2) if use_pixels else None
                b = None if use_pixels else np.array([float(row[c]) for c in BEARING_COLUMNS]).reshape(3, 3)
            except (TypeError, ValueError, OverflowError) as err:
                raise ValueError(f"{what}: {err}") from None
            if use_pixels:
                b = _from_pixels(px, K, None, what)  # its errors name the row already
            out.append((b, X))
        return out


def _read_numpy(path: Path, K) -> list[tuple[np.ndarray, np.ndarray]]:
    import zipfile

    try:
        data = np.load(path, allow_pickle=False)
    except EOFError:
        raise ValueError(f"{path}: the file is empty") from None
    except zipfile.BadZipFile:
        raise ValueError(f"{path}: not in NumPy's .npz format (a damaged or foreign zip file)") from None
    except (ValueError, OSError) as err:
        # numpy's own message may suggest loading pickles, which p3p never does: say what
        # the file is not, and what a problem file must hold.
        what = "an array of Python objects" if "Object arrays" in str(err) else "not in NumPy's .npy/.npz format"
        raise ValueError(f"{path}: {what}; a problem file holds float arrays (see 'p3p solve --help')") from None
    if isinstance(data, np.ndarray):
        arr = _floats(lambda: data, path, "its array")
        if arr.shape == (2, 3, 3):
            arr = arr[None]
        if arr.ndim != 4 or arr.shape[1:] != (2, 3, 3):
            raise ValueError(f"{path}: a .npy file must hold an (N, 2, 3, 3) array (bearings, points), got {arr.shape}")
        return [(a[0], a[1]) for a in arr]
    with data:
        if "points" not in data.files:
            raise ValueError(f"{path}: missing array 'points'")
        X = _floats(lambda: data["points"], path, "array 'points'")
        X = X[None] if X.shape == (3, 3) else X
        if X.ndim != 3 or X.shape[1:] != (3, 3):
            raise ValueError(f"{path}: points must be (N, 3, 3) or (3, 3), got {X.shape}")
        if "bearings" in data.files:
            b = _floats(lambda: data["bearings"], path, "array 'bearings'")
            b = b[None] if b.shape == (3, 3) else b
            if b.shape != X.shape:
                raise ValueError(f"{path}: bearings {b.shape} and points {X.shape} must both be (N, 3, 3)")
            return list(zip(b, X))
        if "pixels" in data.files:
            Kf = _floats(lambda: data["K"], path, "array 'K'") if "K" in data.files else K
            if Kf is None:
                raise ValueError(f"{path}: pixels need an array 'K' (or --K fx fy cx cy)")
            dist = _floats(lambda: data["dist"], path, "array 'dist'") if "dist" in data.files else None
            px = _floats(lambda: data["pixels"], path, "array 'pixels'")
            px = px[None] if px.shape == (3, 2) else px
            if px.shape[0] != X.shape[0]:
                raise ValueError(f"{path}: {px.shape[0]} pixel triples but {X.shape[0]} point triples")
            return [(_from_pixels(p, Kf, dist, f"{path}: problem {k}"), x) for k, (p, x) in enumerate(zip(px, X))]
        raise ValueError(f"{path}: needs an array 'bearings' or 'pixels'")


def _floats(load, path: Path, what: str) -> np.ndarray:
    """An array of the file as float64, or ValueError naming the file and the array."""
    try:
        arr = load()
    except ValueError as err:  # an object array: numpy's message would suggest unpickling
        raise ValueError(f"{path}: {what} is an array of Python objects; a problem file holds float arrays") from None
    if np.iscomplexobj(arr):
        raise ValueError(f"{path}: {what} is complex; a problem file holds real numbers")
    try:
        return np.asarray(arr, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{path}: {what} is not numeric ({arr.dtype})") from None


def read_problems(path: Any, K: Optional[Any] = None) -> tuple[np.ndarray, np.ndarray]:
    """(bearings, points), each (N,3,3) float64, from a .json, .csv, .npy or .npz file."""
    if str(path) == "":
        raise ValueError("no problem file named")
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{path}: a directory, not a problem file")
    if path.exists() and not path.is_file():
        raise ValueError(f"{path}: not a regular file (a device or a pipe)")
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
