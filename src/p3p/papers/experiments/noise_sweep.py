"""Certified under noise: how often noise can change the count of a random scene.

No paper states this number; p3p measures it (``p3p sweep --noise``) and checks what it
rests on. For random scenes (p3p.scale.sweep's distribution) at 60° and 120°:

* the share whose certificate under a bearing noise σ = 1e-6, 1e-5, 1e-4, 1e-3 rad is
  critical (the noise may reach a configuration where the count changes, or the proof
  could not show otherwise), with its 95% interval, and the figure noise_sweep.png;
* useful: at σ = 1e-5 rad (about 0.01 px at f = 800) at least 90% of 60° scenes certified;
* sound: on scenes certified under σ, bearings turned by 0.999 σ (towards and away from
  each other, and in random directions) keep the certified count by the exact oracle.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from p3p.certify import certify
from p3p.geometry import exact_pose_count
from p3p.papers.claims import Claim
from p3p.scale.sweep import run_noise_sweep
from p3p.scenes import random_scene

SOURCE = "p3p (certification under bearing noise; no paper gives this)"
SIGMAS = (1e-6, 1e-5, 1e-4, 1e-3)
FOVS = (60.0, 120.0)


def _turned(b: np.ndarray, directions: np.ndarray, angle: float) -> np.ndarray:
    """Each unit bearing turned by ``angle`` (radians) towards its direction's tangent part."""
    u = b / np.linalg.norm(b, axis=1)[:, None]
    w = directions - np.sum(directions * u, axis=1)[:, None] * u
    w /= np.linalg.norm(w, axis=1)[:, None]
    return np.cos(angle) * u + np.sin(angle) * w


def _perturbations_kept(scenes: int, sigma: float, seed: int) -> tuple[int, int, list]:
    """(certified scenes, perturbations checked, the first counterexamples) at noise sigma."""
    rng = np.random.default_rng(seed)
    certified = checked = 0
    bad: list = []
    for _ in range(scenes):
        sc = random_scene(rng, 60.0)
        b, X = sc.bearings, sc.points
        c = certify(b, X, noise=sigma)
        if c.critical:
            continue
        certified += 1
        centre = b.mean(axis=0)
        pushes = [b - centre, centre - b] + [rng.normal(size=(3, 3)) for _ in range(2)]
        for d in pushes:
            moved = _turned(b, d, 0.999 * sigma)
            checked += 1
            n = exact_pose_count(moved, X)
            if n != c.count and len(bad) < 3:
                bad.append({"bearings": moved.tolist(), "points": X.tolist(), "certified": c.count, "exact": n})
    return certified, checked, bad


def run(n: int = 100_000, out_dir: Path | None = None, scenes: int = 40, seed: int = 0):
    """The claims of the module docstring, from ``n`` certified samples per (fov, σ)."""
    rows = run_noise_sweep(FOVS, SIGMAS, n, seed=seed)
    if out_dir is not None:
        from p3p.plots import plot_noise_sweep

        plot_noise_sweep(rows, Path(out_dir) / "noise_sweep.png")
    table = {f"{r['fov']:g} deg, sigma {r['sigma']:g}": {"ambiguous share": r["share"], "interval": r["interval"]}
             for r in rows}
    at = next(r for r in rows if r["fov"] == 60.0 and r["sigma"] == 1e-5)
    certified, checked, bad = _perturbations_kept(scenes, 1e-5, seed)
    command = f"p3p sweep --n {n} --fov 60 120 --noise 1e-6 1e-5 1e-4 1e-3"
    rising = all(a["share"] <= b["share"] for a, b in zip(rows, rows[1:]) if a["fov"] == b["fov"])
    claims = [
        Claim("p3p.noise.sweep", SOURCE,
              "share of random scenes whose count noise can change, by field of view and σ (rising with σ)",
              None, table, rising, command),
        Claim("p3p.noise.useful", SOURCE, "at σ = 1e-5 rad at least 90% of random 60° scenes are certified", 0.9,
              1 - at["share"], 1 - at["share"] >= 0.9, command),
        Claim("p3p.noise.sound", SOURCE,
              "bearings turned by 0.999 σ (σ = 1e-5) keep the count certified under σ, by the exact oracle", 0,
              {"certified scenes": certified, "perturbations": checked, "changed": bad}, checked > 0 and not bad,
              "p3p reproduce --only p3p.noise"),
    ]
    return claims, {"rows": rows}
