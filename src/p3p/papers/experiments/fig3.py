"""Gao et al. 2003, Section 4 experiments, with exact counts: Fig. 3a (how often a random
parameter set keeps its number of solutions under noise) and Fig. 3b (the same for the
sets S1, S2, S3, which the paper calls critical, critical and stable).

Noise models (the text does not define them precisely; ours, stated):
* Fig. 3a: each of a, b, p, q, r is multiplied by 1 + e·u, u uniform in (−1, 1);
  a perturbed set outside a, b > 0, |p|, |q|, |r| <= 2 is drawn again.
* Fig. 3b: "random numbers as noises nearing" e_i: each parameter gets an additive noise
  of magnitude uniform in [0.9 e_i, 1.1 e_i] with a random sign.
Every count, original or perturbed, is the exact oracle's on the float values.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np

from p3p.exact import Params, count_physical_solutions
from p3p.papers.claims import Claim

SOURCE = "Gao et al. 2003"
S_SETS = {"S1": (0.6, 0.5, 0.0, 0.0, 0.0), "S2": (1.0, 1.0, 1.2, 1.3, 1.2), "S3": (1.35, 1.65, 1.2, 1.67, 1.0)}
FIG3B_NOISE = (0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20)
FIG3A_NOISE = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2)


def _count(v) -> int:
    c = count_physical_solutions(tuple(float(x) for x in v)).count
    return -1 if c is None else c


def _valid(v) -> bool:
    return v[0] > 0 and v[1] > 0 and all(abs(x) <= 2 for x in v[2:])


def random_set(rng) -> np.ndarray:
    return np.concatenate([rng.uniform(0.1, 10, 2), rng.uniform(-2, 2, 3)])


def fig3a(trials: int, per_trial: int, seed: int = 3) -> dict:
    """Relative sets error |n_i − n| / n per noise level: median, mean, std over trials;
    beside it the share of noisy copies that the certified margin of their set
    (``p3p.exact.margin``) guarantees unchanged (``certified``), and how many of those
    changed all the same (``certified_but_changed``, 0 if the margin is sound). Returns the
    statistics and, per random set, (its count, whether a real camera has its parameters)."""
    from p3p.exact.margin import stability_margin

    rng = np.random.default_rng(seed)
    errors = {e: [] for e in FIG3A_NOISE}
    certified = {e: 0 for e in FIG3A_NOISE}
    broken = {e: 0 for e in FIG3A_NOISE}
    all_counts = []
    for _ in range(trials):
        sets = [random_set(rng) for _ in range(per_trial)]
        base = [_count(v) for v in sets]
        rho = [float(stability_margin(tuple(float(x) for x in v)).rho) for v in sets]
        all_counts += [(c, Params.of(tuple(float(x) for x in v)).is_geometric) for c, v in zip(base, sets)]
        for e in FIG3A_NOISE:
            same = 0
            for v, c, r in zip(sets, base, rho):
                while True:
                    w = v * (1 + e * rng.uniform(-1, 1, 5))
                    if _valid(w):
                        break
                unchanged = _count(w) == c
                same += unchanged
                if np.abs(w - v).max() < r:
                    certified[e] += 1
                    broken[e] += not unchanged
            errors[e].append(abs(same - per_trial) / per_trial)
    total = trials * per_trial
    stats = {e: {"median": float(np.median(x)), "mean": float(np.mean(x)), "std": float(np.std(x)),
                 "certified": certified[e] / total, "certified_but_changed": broken[e]} for e, x in errors.items()}
    return stats, all_counts


def fig3b(n: int, seed: int = 4) -> dict:
    """Per set and noise level: the share of n noisy copies whose count differs."""
    rng = np.random.default_rng(seed)
    out = {}
    for name, v in S_SETS.items():
        v = np.array(v)
        c = _count(v)
        shares = {}
        for e in FIG3B_NOISE:
            changed = 0
            for _ in range(n):
                while True:
                    w = v + rng.choice([-1, 1], 5) * rng.uniform(0.9 * e, 1.1 * e, 5)
                    if _valid(w):
                        break
                changed += _count(w) != c
            shares[e] = changed / n
        out[name] = {"count": c, "changed": shares, "copies": n}
    return out


def run(trials: int, per_trial: int, n3b: int, out_dir: Optional[Path] = None) -> tuple[list[Claim], dict]:
    a, counts = fig3a(trials, per_trial)
    b = fig3b(n3b)
    claims = []
    for name in S_SETS:
        claims.append(Claim(f"gao2003.{name}", f"{SOURCE}, Section 4 (second experiment)",
                            f"{name} = {S_SETS[name]}: its number of physical solutions (the paper states none)",
                            None, b[name]["count"], True, f"p3p classify {' '.join(str(x) for x in S_SETS[name])}"))
    # The paper calls the computation stable "for noises less than 10 percent": the verdict
    # compares the three sets there; the higher levels are reported, not judged.
    s3_below = all(b["S3"]["changed"][e] < min(b["S1"]["changed"][e], b["S2"]["changed"][e]) for e in FIG3B_NOISE if e <= 0.10)
    claims.append(Claim(
        "gao2003.fig3b", f"{SOURCE}, Fig. 3b",
        "S3 is stable and S1, S2 are critical (verdict: at the noise levels e = 0.08, 0.10, below the paper's 10 percent, fewer noisy copies of S3 change their count than of S1 and of S2; e up to 0.20 reported)",
        "S3 stable; S1, S2 critical",
        {k: {str(e): round(x, 3) for e, x in v["changed"].items()} for k, v in b.items()},
        s3_below, "p3p reproduce --only gao2003.fig3b"))
    small = [a[e]["median"] for e in FIG3A_NOISE if e <= 0.01]
    claims.append(Claim(
        "gao2003.fig3a", f"{SOURCE}, Fig. 3a",
        "the relative sets error degrades gracefully with the noise (it grows with the noise level and stays small for small noise)",
        "graceful degradation",
        {str(e): {"median": round(v["median"], 3), "certified_unchanged_share": round(v["certified"], 3),
                  "certified_but_changed": v["certified_but_changed"]} for e, v in a.items()},
        all(x <= y + 1e-12 for x, y in zip([a[e]["mean"] for e in FIG3A_NOISE], [a[e]["mean"] for e in FIG3A_NOISE][1:]))
        and max(small) <= 0.05,
        "p3p reproduce --only gao2003.fig3a"))
    counts, geometric = [c for c, _ in counts], [g for _, g in counts]
    values, freq = np.unique(counts, return_counts=True)
    realised = {int(v): int(sum(1 for c, g in zip(counts, geometric) if c == v and g)) for v in values}
    summary = {"fig3a": {str(e): v for e, v in a.items()}, "fig3b": b,
               "counts_of_the_random_sets": {int(v): int(f) for v, f in zip(values, freq)},
               "counts_where_a_real_camera_has_the_parameters": realised}
    if out_dir is not None:
        from p3p.plots import plot_count_histogram

        summary["figures"] = _plot(a, b, Path(out_dir))
        plot_count_histogram(counts, Path(out_dir) / "gao2003_counts.png",
                             f"Exact counts of {len(counts)} random sets (a, b in (1/10, 10); p, q, r in (-2, 2))",
                             geometric)
        summary["figures"].append("gao2003_counts.png")
    return claims, summary


def _plot(a: dict, b: dict, out_dir: Path) -> list[str]:
    from p3p.plots import require_matplotlib, saved

    from p3p.scale.sweep import wilson_interval

    plt = require_matplotlib()
    # Fig. 3a: the paper's error statistics, and beside them (another quantity, another
    # axis) the share of noisy copies the certified margin of their set proves unchanged.
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4), dpi=120)
    es = list(a)
    for key, style in (("median", "o-"), ("mean", "s--"), ("std", "^:")):
        ax.plot(es, [a[e][key] for e in es], style, label=key)
    ax.set_xscale("log")
    ax.set_xlabel("relative noise e")
    ax.set_ylabel("relative sets error |n_i − n| / n")
    ax.set_title("the paper's statistic, over the trials", fontsize=9)
    ax.legend(fontsize=8)
    bx.plot(es, [a[e]["certified"] for e in es], "d-", color="#21918c")
    bx.set_xscale("log")
    bx.set_ylim(0, 1.02)
    bx.set_xlabel("relative noise e")
    bx.set_ylabel("share of noisy copies")
    bx.set_title("copies the certified margin proves unchanged", fontsize=9)
    fig.suptitle("Fig. 3a with exact counts: random parameter sets under relative noise", fontsize=10)
    saved(fig, out_dir / "gao2003_fig3a.png")
    # Fig. 3b: the share of changed copies with its 95% Wilson interval.
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    for k, (name, v) in enumerate(b.items()):
        es = np.array(list(v["changed"]), dtype=float) + (k - 1) * 0.002  # side by side, not on top
        shares = np.array(list(v["changed"].values()))
        n = v["copies"]
        lo, hi = np.array([wilson_interval(round(x * n), n) for x in shares]).T
        solutions = f"{v['count']} solution" + ("" if v["count"] == 1 else "s")
        ax.errorbar(es, shares, yerr=[shares - lo, hi - shares], fmt="o-", capsize=3, label=f"{name} ({solutions})")
    ax.set_xlabel("noise e (each parameter moved by 0.9 e to 1.1 e, random sign)")
    ax.set_ylabel("share of noisy copies with another count")
    ax.set_ylim(-0.02, 1.02)
    n = next(iter(b.values()))["copies"]
    ax.set_title(f"Fig. 3b with exact counts: {n} noisy copies per set and level, 95% intervals", fontsize=10)
    ax.legend(fontsize=8)
    saved(fig, out_dir / "gao2003_fig3b.png")
    return ["gao2003_fig3a.png", "gao2003_fig3b.png"]
