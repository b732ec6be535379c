"""Seed corpus of tests/fuzz/fuzz_solve.cpp: the bench's degenerate families at every δ,
random scenes, cameras exactly on the circumcircle (infinitely many poses), all at extreme
scales (18 float64 each: bearings, then points).

    python tests/fuzz/make_corpus.py DIR
"""

import sys
from pathlib import Path

import numpy as np

from p3p.scenes import DEGENERATE_LAYOUTS, degenerate_scene, random_scene

DELTAS = [0.0, 1e-12, 1e-9, 1e-6, 1e-3]
SCALES = [1e-300, 1e-160, 1e-80, 1.0, 1e80, 1e155, 1e300]


def main() -> None:
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(2026)
    scenes = [random_scene(rng, fov_deg=f) for f in (60.0, 120.0) for _ in range(10)]
    scenes += [degenerate_scene(rng, layout, d) for layout in sorted(DEGENERATE_LAYOUTS) for d in DELTAS for _ in range(2)]
    pairs = [(sc.bearings, sc.points) for sc in scenes]
    circle = np.array([[5.0, 0, 0], [0, 5, 0], [-5, 0, 0], [3, -4, 0], [-4, 3, 0]])
    for camera in (3, 4):  # the lattice points of the circle of radius 5 are exact
        pairs.append((circle[:3] - circle[camera], circle[:3]))
    k = 0
    for bearings, points in pairs:
        for sb in (1.0, 1e-200, 1e200):
            for sx in SCALES:
                data = np.concatenate([(bearings * sb).ravel(), (points * sx).ravel()]).astype("<f8")
                (out / f"seed_{k:04d}").write_bytes(data.tobytes())
                k += 1
    print(f"{k} seeds in {out}")


if __name__ == "__main__":
    main()
