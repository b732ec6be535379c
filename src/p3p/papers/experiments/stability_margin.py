"""The certified stability margin (p3p.exact.margin) checked against the oracle: soundness and tightness.

``python -m p3p.papers margin [--n N]``. N random rational points (a, b ∈ (0, 3],
p, q, r ∈ [−2, 2], small denominators; those of the main branch get a positive margin),
plus points constructed on the border, where ρ must be 0:

* soundness: at each point with ρ > 0, perturbations inside the box (random corners at
  0.999ρ, and along two random directions at 0.999ρ) never change the oracle's count;
* tightness: along twelve directions (±e_k and the two random ones) the distance to the
  nearest count change is found by bisection with the oracle; their minimum is an upper
  bound of the true distance to the nearest change, and its ratio to ρ is reported
  (median, 90th percentile, share within 10×);
* border: a double solution (tangency), a solution with x = 0 or y = 0, a₀ = 0, b₀ = 0,
  p = r = 0 — each gets ρ = 0.
"""

from __future__ import annotations

import random

import numpy as np
from flint import fmpq

from p3p.exact import cgs, count_physical_solutions
from p3p.exact.margin import stability_margin
from p3p.exact.system import Params
from p3p.papers.claims import Claim

SOURCE = "p3p (the certified margin that replaces Gao et al.'s 1% rule)"


def _count(pt) -> int | None:
    try:
        prm = Params.of(pt)
    except ValueError:
        return None  # outside the parameter domain: not claimed
    return count_physical_solutions(prm).count


def _random_point(rng: random.Random):
    return tuple(fmpq(rng.randint(1, 300), 100) for _ in range(2)) + tuple(fmpq(rng.randint(-200, 200), 100) for _ in range(3))


def drawn_point(rng: random.Random, *, in_s: bool = True):
    """One random draw (a, b in (0, 3], p, q, r in [-2, 2], denominators 100): ``(pt, Params)``,
    or None where it falls outside the parameter domain (or outside S, with ``in_s``)."""
    pt = _random_point(rng)
    try:
        prm = Params.of(pt)
    except ValueError:
        return None
    if in_s and cgs.locate(prm) == cgs.OUTSIDE_S:
        return None
    return pt, prm


def random_points(rng: random.Random, *, in_s: bool = True):
    """The draws of ``drawn_point`` that are kept, endlessly."""
    while True:
        drawn = drawn_point(rng, in_s=in_s)
        if drawn is not None:
            yield drawn


def _direction(rng: random.Random) -> list[fmpq]:
    """A random direction of max-norm 1 (rational)."""
    v = [fmpq(rng.randint(-1000, 1000), 1000) for _ in range(5)]
    k = rng.randrange(5)
    v[k] = fmpq(rng.choice([-1, 1]))
    return v


def _along(pt, u, t):
    return tuple(x + t * d for x, d in zip(pt, u))


def _first_change(pt, u, count, start: fmpq, limit: fmpq = fmpq(4)) -> fmpq | None:
    """The distance along u to the first count change found (bisection to 1e-9 relative)."""
    lo, hi = fmpq(0), start
    while True:
        c = _count(_along(pt, u, hi))
        if c is None:
            return None  # left the domain before a change
        if c != count:
            break
        lo, hi = hi, hi * 2
        if hi > limit:
            return None
    for _ in range(30):
        mid = (lo + hi) / 2
        c = _count(_along(pt, u, mid))
        if c is None or c != count:
            hi = mid
        else:
            lo = mid
    return hi


def border_points(rng: random.Random, n: int) -> list[tuple[str, tuple]]:
    """Points constructed on the border, with the kind of border."""
    from p3p.papers.experiments.gao_criteria import axis_point, tangent_point

    out = []
    while len(out) < n:
        kind = len(out) % 5
        if kind == 0:
            pt, name = tangent_point(rng), "double solution"
        elif kind == 1:
            pt, name = axis_point(rng), "solution on an axis"
        elif kind == 2:  # a₀ = (a + b − 1)² − a b r² = 0
            a, m = fmpq(rng.randint(5, 300), 100), fmpq(rng.randint(20, 200), 100)
            b = a * m * m
            pt, name = (a, b, fmpq(rng.randint(-190, 190), 100), fmpq(rng.randint(-190, 190), 100), (a + b - 1) / (a * m)), "a₀ = 0"
        elif kind == 3:
            pt, name = (fmpq(rng.randint(5, 300), 100), fmpq(rng.randint(5, 300), 100), fmpq(0), fmpq(rng.randint(-190, 190), 100), fmpq(0)), "p = r = 0"
        else:  # b₀'s factor (a+b−1)p² − (a−1)pqr + (a−b−1)r² = 0, solved for b (linear)
            a, p, q, r = fmpq(rng.randint(5, 300), 100), *(fmpq(rng.randint(-190, 190), 100) for _ in range(3))
            den = p * p - r * r
            if den == 0:
                continue
            b = -((a - 1) * p * p - (a - 1) * p * q * r + (a - 1) * r * r) / den
            pt, name = (a, b, p, q, r), "b₀ = 0"
        try:
            prm = Params.of(pt)
        except (ValueError, TypeError):
            continue
        if cgs.locate(prm) != cgs.OUTSIDE_S:
            out.append((name, prm.as_tuple()))
    return out


def run(n: int = 10_000, seed: int = 13, tight: int | None = None) -> tuple[list[Claim], dict]:
    """Soundness on n random points (tightness on ``tight`` of them, default min(n, 200))."""
    rng = random.Random(seed)
    tight = min(n, 200) if tight is None else tight
    positive = checked = unsound = 0
    ratios = []
    example = None
    for i in range(n):
        drawn = drawn_point(rng)
        if drawn is None:
            continue
        pt, prm = drawn
        m = stability_margin(prm)
        if m.rho == 0:
            continue
        positive += 1
        count = m.count
        inside = m.rho * fmpq(999, 1000)
        probes = [tuple(x + inside * rng.choice([-1, 1]) for x in pt) for _ in range(4)]
        dirs = [_direction(rng) for _ in range(2)]
        probes += [_along(pt, u, inside) for u in dirs]
        for q in probes:
            c = _count(q)
            if c is None:
                continue
            checked += 1
            if c != count:
                unsound += 1
                example = example or {"point": [str(v) for v in pt], "rho": str(m.rho), "probe": [str(v) for v in q]}
        if len(ratios) < tight:  # the nearest change over 12 directions: ±e_k and the two random ones
            axes = [[fmpq(int(j == k) * sgn) for j in range(5)] for k in range(5) for sgn in (1, -1)]
            found = [d for d in (_first_change(pt, u, count, m.rho) for u in axes + dirs) if d is not None]
            if found:
                d = min(found)
                unsound += d <= inside
                ratios.append(float(d / m.rho))
    border = border_points(rng, max(50, n // 20))
    border_bad = [(k, [str(v) for v in pt]) for k, pt in border if stability_margin(pt).rho != 0]
    ratios_arr = np.array(ratios) if ratios else np.array([np.nan])
    detail = {
        "points_with_positive_margin": positive, "perturbations_checked": checked, "count_changed_inside": unsound,
        "tightness": {"points": len(ratios), "median_ratio": float(np.median(ratios_arr)),
                      "p90_ratio": float(np.percentile(ratios_arr, 90)), "within_10x": float(np.mean(ratios_arr <= 10))},
        "border_points": len(border), "border_with_positive_margin": len(border_bad),
    }
    claims = [
        Claim("p3p.margin.sound", SOURCE, "no count change inside the certified margin", 0,
              {**detail, **({"example": example} if example else {})}, unsound == 0, f"python -m p3p.papers margin --n {n}"),
        Claim("p3p.margin.border", SOURCE, "ρ = 0 on points constructed on the border", 0,
              {"points": len(border), "positive": border_bad[:3]}, not border_bad, f"python -m p3p.papers margin --n {n}"),
    ]
    return claims, detail
