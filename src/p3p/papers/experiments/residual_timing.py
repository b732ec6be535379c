"""Gao et al. 2003, Section 4: the residual check (max residual 0.3e-10 over 100 random
parameter sets) and the per-step timing (S2 0.011 s, S4 0.013 s, Maple V, 2 GHz PC),
side by side with p3p: the complete solver's residuals on scenes of random parameter
sets, the time of the exact count and of the solve, and CASSC itself (p3p.papers.cassc): the
residuals of its solutions substituted into (ES), as the paper checks them, and the mean
time of its steps S2 and S4 (certified mode, and S4 as printed at M digits)."""

from __future__ import annotations

import time

import numpy as np

import p3p
from p3p.papers import cassc
from p3p.exact.margin import instance_point
from p3p.exact.system import Params
from p3p.papers.claims import Claim
from p3p.scenes import random_scene

SOURCE = "Gao et al. 2003"


def run(n: int, seed: int = 5) -> tuple[list[Claim], dict]:
    rng = np.random.default_rng(seed)
    worst = 0.0
    t_count = t_solve = 0.0
    solved = 0
    es_worst = 0.0
    steps = {"certified S2": 0.0, "certified S4": 0.0, "paper S4": 0.0}
    for _ in range(n):
        sc = random_scene(rng)
        t0 = time.perf_counter()
        p3p.exact_pose_count(sc.bearings, sc.points)
        t1 = time.perf_counter()
        poses = p3p.solve(sc.bearings, sc.points)
        t2 = time.perf_counter()
        t_count += t1 - t0
        t_solve += t2 - t1
        X = sc.points
        b = sc.bearings / np.linalg.norm(sc.bearings, axis=1, keepdims=True)
        for P in poses:  # the distance equations |λ_i b_i − λ_j b_j| = |X_i − X_j|, relative
            lam = np.linalg.norm(X @ P.R.T + P.t, axis=1)
            for i, j in ((0, 1), (0, 2), (1, 2)):
                d = np.linalg.norm(X[i] - X[j])
                worst = max(worst, abs(np.linalg.norm(lam[i] * b[i] - lam[j] * b[j]) - d) / d)
        solved += 1
        for mode in ("certified", "paper"):
            r = cassc.solve((b, X), stability=mode)
            for st in r.steps:
                if f"{mode} {st.name}" in steps:
                    steps[f"{mode} {st.name}"] += st.seconds
            if mode == "paper":
                prm = Params.of(instance_point(b, X)[0])
                a_, b_, p_, q_, r_ = (float(v) for v in prm.as_tuple())
                for x, y in r.solutions:  # (ES): p1 = p2 = 0
                    p1 = (1 - a_) * y * y - a_ * x * x - p_ * y + a_ * r_ * x * y + 1
                    p2 = (1 - b_) * x * x - b_ * y * y - q_ * x + b_ * r_ * x * y + 1
                    es_worst = max(es_worst, abs(p1), abs(p2))
    mean = {k: float(f"{v / solved:.3g}") for k, v in steps.items()}
    claims = [
        Claim("gao2003.residual", f"{SOURCE}, Section 4", "the maximal residual over 100 random parameter sets is 0.3e-10",
              3e-11, float(f"{worst:.2e}"), bool(worst <= 3e-11), "p3p reproduce --only gao2003.residual"),
        Claim("gao2003.timing", f"{SOURCE}, Section 4",
              "S2 (counting) takes 0.011 s and S4 (solving) 0.013 s on average (Maple V, 2 GHz PC)",
              {"S2_s": 0.011, "S4_s": 0.013},
              {"exact_count_s": float(f"{t_count / solved:.3g}"), "solve_s": float(f"{t_solve / solved:.3g}"),
               "cassc_certified_S2_s": mean["certified S2"], "cassc_certified_S4_s": mean["certified S4"],
               "cassc_paper_S4_s": mean["paper S4"], "cassc_paper_max_ES_residual": float(f"{es_worst:.2e}")},
              bool(t_count / solved <= 0.011 and t_solve / solved <= 0.013 and mean["certified S2"] <= 0.011
                   and mean["certified S4"] <= 0.013), "p3p reproduce --only gao2003.timing"),
    ]
    return claims, {"scenes": solved, "max_relative_residual": float(worst)}
