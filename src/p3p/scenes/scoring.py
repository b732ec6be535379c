"""Scoring a solver's poses against ground truth: found, missed, spurious, NaN.

A true pose counts as found if a returned pose is within ``rot_tol`` radians in
rotation and ``trans_tol`` relative (to ``max(|t|, 1)``) in translation; two true poses
closer than that to each other may be matched by one returned pose. A returned pose
that matches no true pose is spurious; one with a NaN or Inf entry counts as NaN.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Score", "rotation_angle", "poses_match", "score_poses"]


def rotation_angle(R1: np.ndarray, R2: np.ndarray) -> float:
    """Angle (radians) of the rotation R1 R2^T, accurate for small angles."""
    # |R1 - R2|_F = 2 sqrt(2) sin(angle / 2): no arccos near 1.
    s = np.linalg.norm(np.asarray(R1) - np.asarray(R2)) / (2 * np.sqrt(2))
    return float(2 * np.arcsin(min(1.0, s)))


def poses_match(R1, t1, R2, t2, rot_tol: float = 1e-6, trans_tol: float = 1e-6) -> bool:
    scale = max(float(np.linalg.norm(t2)), 1.0)
    return rotation_angle(R1, R2) <= rot_tol and float(np.linalg.norm(np.asarray(t1) - t2)) <= trans_tol * scale


@dataclass
class Score:
    scenes: int = 0
    true_poses: int = 0
    found: int = 0
    missed: int = 0
    spurious: int = 0
    nan: int = 0
    design_found: int = 0
    examples: list = field(default_factory=list)

    def add(self, other: "Score") -> None:
        for name in ("scenes", "true_poses", "found", "missed", "spurious", "nan", "design_found"):
            setattr(self, name, getattr(self, name) + getattr(other, name))
        self.examples.extend(other.examples[: max(0, 5 - len(self.examples))])


def score_poses(returned, truth, design=None, rot_tol: float = 1e-6, trans_tol: float = 1e-6) -> Score:
    """Score one scene. ``returned``/``truth``: sequences of (R, t); ``design``: the pose
    the scene was made from (optional; then ``design_found`` says whether it was returned)."""
    sc = Score(scenes=1, true_poses=len(truth))
    finite = []
    for R, t in returned:
        if np.all(np.isfinite(R)) and np.all(np.isfinite(t)):
            finite.append((R, t))
        else:
            sc.nan += 1
    for Rt, tt in truth:
        if any(poses_match(R, t, Rt, tt, rot_tol, trans_tol) for R, t in finite):
            sc.found += 1
        else:
            sc.missed += 1
    for R, t in finite:
        if not any(poses_match(R, t, Rt, tt, rot_tol, trans_tol) for Rt, tt in truth):
            sc.spurious += 1
    if design is not None:
        sc.design_found = int(any(poses_match(R, t, *design, rot_tol, trans_tol) for R, t in finite))
    return sc
