"""CASSC (Gao et al. 2003, Section 4): pick the component, count, decide stable or critical,
solve at the right precision, select — as printed, and with every decision certified.

``solve(params, stability="paper")`` runs the algorithm as the paper states it, on the
float values of the parameters:

* S1: the smallest k with ``|P| < 10⁻⁴·m`` for every parameter member P of TS_k and
  ``|T_k| > 10⁻²·m``, ``m = max(a, b, p, q, r)``. The members are our derived ones (the
  printed ones are partly lost); T_k is the printed one (data/p3p_gao_map.json, I₀
  corrected) except where it vanishes on its own component (docs/gao_map.md), where ours
  stands in (:func:`paper_component` with ``printed_T`` keeps the printed one).
* S2: the number of physical solutions on the chosen TS_k by formula (7)
  (:mod:`p3p.exact.gao`), evaluated on the exact value of the input.
* S3: stable iff every φ of the criterion used has ``|φ| > δ``, δ = 0.12: "1 percent of
  the value range of the parameters", the range being that of the paper's experiments,
  a, b ∈ (1/10, 10) and p, q, r ∈ (−2, 2), so (−2, 10). For TS₉ the φ are those of the
  Theorem 3 statement that holds;
  elsewhere the quantities formula (7) reads (the discriminant sequence of f, the
  coefficients of f and of r₁(T) = res(f, G − T), r₂(T) = res(f, xG − T), with G the
  paper's b₁ on TS₁ and the sign of y elsewhere). M = 16 digits if stable, else 40.
* S4: the roots of f at M digits (numpy's eigenvalue roots, polished by Newton steps in
  arb at M digits), y from the set's second member.
* S5: imaginary parts below 10⁻⁴·m dropped; if the count is not N, the N positive
  solutions with the largest x.

``solve(params, stability="certified")`` makes every decision exact: S1 and S2 by
:mod:`p3p.exact.gao`, S3 by the certified margin (:func:`stability_margin`; stable iff
ρ > 0) and S4 by exact real-root isolation (bisection on rational intervals with exact
signs) refined until x and y of every physical solution are known to ``digits`` digits
(default: 16 where stable, 40 where critical). Where the paper's float rules and the exact
truth differ, ``python -m p3p.papers cassc`` counts it (docs/errata.md).

>>> r = solve((1.35, 1.65, 1.2, 1.67, 1.0))
>>> r.count, r.component, r.stable, r.digits
(1, 1, True, 16)
>>> solve((0.6, 0.5, 0, 0, 0)).stable          # Gao's S1: p = r = 0, a lower-dimensional component
False
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
from flint import acb, arb, ctx, fmpq, fmpq_poly

from p3p.exact import algebraic, cgs, gao
from p3p.papers.gao_printed_criteria import gao_b1, printed_criteria, quantities
from p3p.exact.margin import Margin, stability_margin
from p3p.exact.polytext import parse
from p3p.exact.sequences import card_signs, gdl, without_roots_of
from p3p.exact.system import Params

__all__ = ["CASSCResult", "Step", "solve", "stability_margin", "paper_component", "STABILITY"]

STABILITY = ("paper", "certified")
PAPER_DELTA = 0.01 * (10 - (-2))  # 1% of the value range of the paper's parameters
_X = fmpq_poly([0, 1])
_ONE = fmpq_poly([1])


@dataclass
class Step:
    name: str  # "S1" … "S5"
    outcome: Any
    seconds: float


@dataclass
class CASSCResult:
    """``count``: N; ``component``: Gao's C_k (None: no component, no solution);
    ``criterion``: what decided N; ``stable``: S3's verdict; ``margin``: the certified ρ
    (certified mode) or min |φ| over the criterion (paper mode); ``digits``: M;
    ``solutions``: physical (x, y) — arb enclosures (certified) or floats (paper);
    ``poses``: for an instance, the poses of those solutions; ``steps``: S1 … S5."""

    count: int
    component: int | None
    criterion: str
    stable: bool
    margin: Any
    digits: int
    solutions: list
    steps: list[Step] = field(default_factory=list)
    stability: str = "certified"
    triangular_set: int | None = None
    poses: list | None = None


@lru_cache(maxsize=1)
def _printed_T() -> tuple[dict, dict]:
    data = json.loads((Path(gao.__file__).parent / "data" / "p3p_gao_map.json").read_text())
    ring = gao.PARAMETER_RING
    initials = {k: parse(v, ring) for k, v in data["initials"].items()}
    return initials, {int(k): v for k, v in data["printed_T"].items()}


def _float_value(poly, pt) -> float:
    return float(poly(*pt))


def paper_component(params: Any, printed_T: bool = False) -> tuple[int | None, list]:
    """S1 as printed: (the Gao TS number chosen, our sets that carry it) or (None, []).

    ``|P| < 10⁻⁴·m`` for every parameter member P of a set of TS_k and ``|T_k| > 10⁻²·m``,
    the smallest such k (TS₁₀ brings TS₁₁ along: C₁₀ is their union). T_k is the printed
    product of I₀ … I₈ where it holds on its component (docs/gao_map.md: "holds"), and the
    product of our set's non-zero conditions where the printed one vanishes there (a
    misprint); ``printed_T`` uses the printed product everywhere.
    """
    pt = Params.of(params).as_tuple()
    m = float(max(pt))
    initials, printed = _printed_T()

    def passes(ts) -> bool:
        if not all(abs(_float_value(P, pt)) < 1e-4 * m for P in ts.chain):
            return False
        own = ts.how != "holds"  # the printed T_k vanishes on this set: a misprint, ours instead
        factors = ts.nonzero if own and not printed_T else [initials[name] for name in printed[ts.triangular_set]]
        return abs(math.prod(_float_value(P, pt) for P in factors)) > 1e-2 * m

    by_ts: dict[int, list] = {}
    for ts in sorted(gao.sets(), key=lambda ts: -len(ts.chain)):  # the most specific set first
        by_ts.setdefault(ts.triangular_set, []).append(ts)
    for k in range(1, 12):
        chosen = next((ts for ts in by_ts.get(k, []) if passes(ts)), None)
        if chosen is None:
            continue
        sets = [chosen]
        if k == 10:  # C₁₀ = TS₁₀ ∪ TS₁₁
            sets += [ts for ts in by_ts.get(11, []) if passes(ts)][:1]
        return k, sets
    return None, []


def _set_f(ts, pt) -> tuple[fmpq_poly, dict]:
    """f (without the roots its set excludes, c(x) = 0) and g of a set at a point."""
    f, g, hs = gao.specialize(ts, pt)
    for h in hs:
        if h.degree() >= 1 and f.gcd(h).degree() >= 1:
            f = f / f.gcd(h)
    return f, g


def _sign_poly(ts, pt, f, g) -> fmpq_poly:
    if ts.triangular_set == 1:
        return gao_b1(pt, f)
    if 1 in g and not g[1].is_zero():
        return -g[0] * g[1]
    return -g[0] * g[2]


def _resultant_in_T(f: fmpq_poly, G: fmpq_poly) -> fmpq_poly:
    """r(T) = res_x(f, G − T), by interpolation at deg f + 1 points."""
    n = f.degree()
    xs = [fmpq(k) for k in range(n + 1)]
    ys = [f.resultant(G - t) for t in xs]
    # Lagrange interpolation over Q
    out = fmpq_poly([0])
    for i, xi in enumerate(xs):
        term = fmpq_poly([ys[i]])
        for j, xj in enumerate(xs):
            if j != i:
                term *= fmpq_poly([-xj, 1]) * (1 / (xi - xj))
        out += term
    return out


def _criterion(sets, pt) -> tuple[str, list[float]]:
    """The criterion S2 reads and its φ values (floats of the exact values)."""
    if sets and sets[0].triangular_set == 9:
        Q = quantities("thm3", pt)
        for s in printed_criteria():
            if s.id.startswith("gao2003.thm3.") and not s.replaces and s.holds(Q):
                names = {"a+b−1": Q["a"] + Q["b"] - 1, "q": Q["q"], "D13": Q["D13"], "Δ1": Q["d1"], "Δ2": Q["d2"],
                         "Δ3": Q["d3"], "a−1": Q["a"] - 1, "a−b+1": Q["a"] - Q["b"] + 1, "a−b−1": Q["a"] - Q["b"] - 1}
                used = [v for k, v in names.items() if k in s.printed]
                return s.id, [float(v) for v in used]
        return "Theorem 3 (no statement holds)", []
    phis: list[float] = []
    for ts in sets:
        f, g = _set_f(ts, pt)
        if f.degree() < 1:
            continue
        G = _sign_poly(ts, pt, f, g)
        D = gdl(f, _ONE)[2:]
        phis += [float(v) for v in D] + [float(c) for c in f.coeffs()]
        for H in (G, _X * G):
            phis += [float(c) for c in _resultant_in_T(f, H).coeffs()]
    return "formula (7): Descartes' rule on f, r₁(T), r₂(T) and the discriminant sequence of f", phis


def _numeric_roots(f: fmpq_poly, digits: int) -> list[complex | acb]:
    """S4 at M digits: eigenvalue roots, polished by Newton steps in arb at M digits."""
    cs = [float(c) for c in reversed(f.coeffs())]
    approx = np.roots(cs) if len(cs) > 1 else []
    bits = int(math.ceil(digits * math.log2(10))) + 8
    out = []
    with ctx.workprec(bits):
        fc = [acb(arb(fmpq(c))) for c in f.coeffs()]
        dc = [acb(arb(fmpq(c))) for c in f.derivative().coeffs()]
        for z0 in approx:
            z = acb(z0.real, z0.imag)
            for _ in range(8):
                fz = sum((c * z ** i for i, c in enumerate(fc)), acb(0))
                dz = sum((c * z ** i for i, c in enumerate(dc)), acb(0))
                if dz == 0:
                    break
                z = (z - fz / dz).mid()
            out.append(complex(z))
    return out


def _y_values(g: dict, x: complex) -> list[complex]:
    def ev(p):
        return sum(float(c) * x ** i for i, c in enumerate(p.coeffs())) if not p.is_zero() else 0

    if max(g) == 1:
        return [-ev(g[0]) / ev(g[1])]
    c2, c1, c0 = ev(g[2]), ev(g.get(1, fmpq_poly([0]))), ev(g[0])
    disc = complex(c1 * c1 - 4 * c2 * c0) ** 0.5
    return [(-c1 + disc) / (2 * c2), (-c1 - disc) / (2 * c2)]


def _paper(pt, prm, steps) -> CASSCResult:
    t0 = time.perf_counter()
    k, sets = paper_component(prm)
    m = float(max(pt))
    steps.append(Step("S1", {"triangular_set": k, "our_sets": [ts.index for ts in sets]}, time.perf_counter() - t0))
    if k is None:
        return CASSCResult(0, None, "S1: no component", True, None, 16, [], steps, "paper")
    component = sets[0].component
    t0 = time.perf_counter()
    N = sum(gao.count_on_set(ts, pt)[0] for ts in sets)
    steps.append(Step("S2", {"count": N}, time.perf_counter() - t0))
    if N == 0:
        return CASSCResult(0, component, "formula (7)", True, None, 16, [], steps, "paper", k)
    t0 = time.perf_counter()
    criterion, phis = _criterion(sets, pt)
    delta = PAPER_DELTA
    smallest = min((abs(v) for v in phis), default=math.inf)
    stable = smallest > delta
    M = 16 if stable else 40
    steps.append(Step("S3", {"criterion": criterion, "min_phi": smallest, "delta": delta, "stable": stable, "M": M},
                      time.perf_counter() - t0))
    t0 = time.perf_counter()
    found = []
    for ts in sets:
        f, g = _set_f(ts, pt)
        for x in _numeric_roots(f, M):
            for y in _y_values(g, x):
                found.append((x, y))
    steps.append(Step("S4", {"solutions": len(found)}, time.perf_counter() - t0))
    t0 = time.perf_counter()
    cleaned = [(x.real if abs(x.imag) < 1e-4 * m else x, y.real if abs(y.imag) < 1e-4 * m else y) for x, y in found]
    positive = [(x, y) for x, y in cleaned if not isinstance(x, complex) and not isinstance(y, complex) and x > 0 and y > 0]
    selected = sorted(positive, key=lambda s: -s[0])[:N]
    steps.append(Step("S5", {"positive": len(positive), "selected": len(selected)}, time.perf_counter() - t0))
    return CASSCResult(N, component, criterion, stable, smallest, M, selected, steps, "paper", k)


def _isolate_physical(f1: fmpq_poly, G: fmpq_poly, gy: dict, digits: int) -> list[tuple[arb, arb]]:
    """Physical roots of squarefree f1 (no root shared with x·G), each x isolated on a
    rational interval by exact sign bisection until x and y are known to ``digits``."""
    out = []
    with ctx.workprec(int(digits * 3.33) + 40):
        for lo, hi in _real_intervals(f1):
            slo = f1(lo)
            if slo == 0:
                lo = hi
                slo = f1(lo)
            while True:
                xs = arb((lo + hi) / 2, (hi - lo) / 2)
                width_ok = (hi - lo) < fmpq(1, 10 ** digits) * max(1, abs(hi))
                gx = _eval_arb(G, xs)
                if width_ok and not gx.contains(0) and not xs.contains(0):
                    break
                mid = (lo + hi) / 2
                sm = f1(mid)
                if sm == 0:
                    lo = hi = mid
                    xs = arb(mid)
                    break
                if (sm > 0) == (slo > 0):
                    lo, slo = mid, sm
                else:
                    hi = mid
            if not (xs > 0 and _eval_arb(G, xs) > 0):
                continue
            ys = _y_of(gy, xs)
            out.append((xs, ys))
    return out


def _real_intervals(f1: fmpq_poly) -> list[tuple[fmpq, fmpq]]:
    """Rational intervals each holding one real root of squarefree f1: FLINT's balls at
    the working precision, or the exact Sturm route's intervals at huge heights, where
    FLINT's iteration may take minutes (p3p.exact.algebraic.STURM_HEIGHT_BITS)."""
    if algebraic.height_bits(f1) > algebraic.STURM_HEIGHT_BITS:
        return [(r.lo, r.hi) for r in algebraic.real_roots(f1)]
    return [(_to_fmpq(z.real.lower()), _to_fmpq(z.real.upper())) for z, _ in f1.complex_roots() if z.imag == 0]


def _to_fmpq(v: arb) -> fmpq:
    """The exact midpoint of an arb (a dyadic rational)."""
    m, e = v.mid().man_exp()
    return fmpq(int(m)) * fmpq(2) ** int(e) if e >= 0 else fmpq(int(m), 2 ** int(-e))


def _eval_arb(p: fmpq_poly, x: arb) -> arb:
    out = arb(0)
    for c in reversed(p.coeffs()):
        out = out * x + arb(fmpq(c))
    return out


def _y_of(gy: dict, x: arb) -> arb:
    if max(gy) == 1:
        return -_eval_arb(gy[0], x) / _eval_arb(gy[1], x)
    return (-_eval_arb(gy[0], x) / _eval_arb(gy[2], x)).sqrt()


def _certified(pt, prm, steps, digits) -> CASSCResult:
    t0 = time.perf_counter()
    located = cgs.locate(prm)
    found = gao.sets_in(pt, located)
    comp = gao.component_of_sets(found)
    steps.append(Step("S1", {"component": None if comp is None else comp.component,
                             "triangular_set": None if comp is None else comp.triangular_set,
                             "our_sets": [ts.index for ts in found]}, time.perf_counter() - t0))
    t0 = time.perf_counter()
    res = gao.count_in_branch(pt, located)
    steps.append(Step("S2", {"count": res.count, "formula_7": res.steps}, time.perf_counter() - t0))
    t0 = time.perf_counter()
    from p3p.exact.margin import parameter_margin

    with ctx.workprec(128):
        margin: Margin = parameter_margin(prm, count=res.count)
    stable = margin.rho > 0
    M = digits if digits is not None else (16 if stable else 40)
    steps.append(Step("S3", {"margin": str(margin.rho), "reason": margin.reason, "stable": stable, "M": M},
                      time.perf_counter() - t0))
    t0 = time.perf_counter()
    solutions = []
    for ts in found:
        f, g, hs = gao.specialize(ts, pt)
        if f.degree() < 1:
            continue
        if max(g) == 2 and 1 in g and not g[1].is_zero():  # TS₁₁'s shape: x rational, y from a quadratic
            x0 = -fmpq(f.coeffs()[0]) / fmpq(f.coeffs()[1])
            if x0 > 0:
                c2, c1, c0 = (g[d](x0) for d in (2, 1, 0))
                with ctx.workprec(int(M * 3.33) + 40):
                    disc = arb(c1 * c1 - 4 * c2 * c0)
                    for sgn in (1, -1):
                        if disc >= 0:
                            y = (-arb(c1) + sgn * disc.sqrt()) / (2 * arb(c2))
                            if y > 0 and (sgn == 1 or disc > 0):
                                solutions.append((arb(x0), y))
            continue
        G = -g[0] * (g[1] if max(g) == 1 else g[2])
        f1 = f
        for h in hs:
            f1 = without_roots_of(f1, h)
        f1 = without_roots_of(f1, _X * G)
        if f1.degree() >= 1:
            solutions += _isolate_physical(f1, G, g, M)
    steps.append(Step("S4", {"digits": M, "solutions": len(solutions)}, time.perf_counter() - t0))
    t0 = time.perf_counter()
    if len(solutions) != res.count:
        raise AssertionError(f"S4 isolated {len(solutions)} physical solutions where S2 counted {res.count}")
    steps.append(Step("S5", {"selected": len(solutions)}, time.perf_counter() - t0))
    return CASSCResult(res.count, None if comp is None else comp.component, "formula (7) with exact Tarski queries",
                       stable, margin.rho, M, solutions, steps, "certified", None if comp is None else comp.triangular_set)


def solve(params_or_instance: Any, *, stability: str = "certified", digits: int | None = None) -> CASSCResult:
    """CASSC on a parameter point (five values, a mapping, Params) or an instance
    ``(bearings, points)``; ``stability``: ``"paper"`` or ``"certified"`` (module docstring).
    ``digits``: S4's precision in certified mode (default 16 where stable, 40 where critical)."""
    if stability not in STABILITY:
        raise ValueError(f"stability must be one of {', '.join(STABILITY)}, got {stability!r}")
    if digits is not None and not (isinstance(digits, int) and 1 <= digits <= 10_000):
        raise ValueError(f"digits must be an integer in 1..10000, got {digits!r}")
    instance = isinstance(params_or_instance, tuple) and len(params_or_instance) == 2 and all(
        np.shape(o) == (3, 3) for o in params_or_instance)
    if instance:  # rational cosines: the instance's own point; else rationals inside the
        # enclosures of the irrational p, q, r (p3p.exact.margin.instance_point)
        from p3p.exact.margin import instance_point

        prm = Params.of(instance_point(*params_or_instance)[0])
    else:
        prm = Params.of(params_or_instance)
    if cgs.locate(prm) == cgs.OUTSIDE_S:
        raise ValueError("a coplanar camera (outside the decomposition's parameter set): use p3p.count_physical_solutions")
    pt = prm.as_tuple()
    steps: list[Step] = []
    if stability == "paper":
        try:
            result = _paper(pt, prm, steps)
        except OverflowError:
            raise ValueError("stability='paper' runs the paper's rules in double precision, and a value they read "
                             "(a parameter, a polynomial of them) lies beyond its range (~1.8e308): "
                             "stability='certified' decides such points exactly") from None
    else:
        result = _certified(pt, prm, steps, digits)
    if instance:
        if stability == "certified":
            _certify_the_instance(result, *params_or_instance)
        if result.poses is None:
            from p3p.geometry import poses_from_solutions

            sols = [(float(x.mid()) if isinstance(x, arb) else x, float(y.mid()) if isinstance(y, arb) else y)
                    for x, y in result.solutions]
            result.poses = poses_from_solutions(*params_or_instance, sols)
    return result


def _certify_the_instance(result: CASSCResult, bearings, points) -> None:
    """S3 for the instance itself, not the rational point CASSC ran on: where its cosines are
    irrational that point only lies within their enclosures, so its count is the instance's
    only if the instance's own margin (a box around the enclosures,
    :func:`p3p.exact.margin.stability_margin` of bearings and points) is positive. Where it is
    0 the instance is critical, and its count and poses are the exact oracle's on its data.
    Raises :class:`p3p.InfiniteSolutions` for infinitely many solutions."""
    from p3p.geometry import exact_poses

    margin = stability_margin(bearings, points)
    result.steps.append(Step("S3 (instance)", {"margin": str(margin.rho), "reason": margin.reason}, 0.0))
    if margin.rho > 0:
        return
    poses = exact_poses(bearings, points)
    result.count, result.stable, result.margin = len(poses), False, margin.rho
    result.solutions, result.poses = [], poses
    result.component = result.triangular_set = None  # they were the rational point's
    result.criterion = "critical instance: the exact count of its data (the oracle), not the nearby rational point's"
