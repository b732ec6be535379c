"""Gao et al. 2003's components and their counting route, decided exactly (Sections 2–3).

The decomposition is ours: ``python -m p3p.derive gao`` writes the triangular sets
``{f(x), g(x, y)}`` over pieces ``V(chain) \\ V(nonzero)`` of the parameter space
(data/p3p_zero_decomposition.json, order p ≺ q ≺ r ≺ b ≺ a ≺ x ≺ y as the paper), and
``python -m p3p.derive gao-map`` relates each to the paper's TS₁ … TS₁₁ and components
C₁ … C₁₀ (data/p3p_gao_map.json, docs/gao_map.md; nothing is transcribed from Appendix A,
which is partly unreadable).

:func:`component_of` is the paper's step S1 decided exactly: the sets whose parameter
conditions hold at the point (two at once where a set is split along ``c(x) = 0``, like
the paper's C₁₀ = TS₁₀ ∪ TS₁₁), reported under the smallest Gao number.

:func:`count_by_gao` counts as Section 3 does: on a set with ``g = c(x)·y + h₀(x)`` (or
``c₂·y² + c₀(x)``, one positive y wherever ``y² > 0``) a root x of f is physical iff
``x > 0`` and ``G(x) > 0`` with ``G = −h₀·c`` (``−c₀·c₂``), and formula (7),

    V_f(x > 0, G > 0) = ½ (V_f(x > 0) + V_f(G > 0) + V_f(xG > 0) − V_f),

with each ``V_f(h > 0) = ½ (V_f + TaQ(f, h))`` read from the sign variations of the
sequence of ``(f, f′·h)`` (the A, B, C sequences of Section 3.3, here as signed remainders:
:func:`p3p.exact.sequences.sturm_tarski_query`, which also counts correctly where a
principal coefficient vanishes, a case the paper's sign formula omits). The paper's sub-cases are exact here: a root shared
with x or G (the resultants of (7) vanish) has x = 0, y = 0 or c = 0 and is removed before
counting (its c = 0 part is the sibling set's); a multiple root (D₄ = 0, Theorem 6) is
counted once, on the squarefree part. Where ``g`` keeps a y-linear term with f linear (the
paper's ``rx = p`` set TS₁₁) the quadratic in y at the rational x decides.

>>> component_of({"a": 1, "b": 2, "p": "7/5", "q": "1/2", "r": "1/2"})
GaoComponent(component=1, triangular_set=1, sets=(9,))
>>> count_by_gao({"a": 1, "b": 2, "p": "7/5", "q": "1/2", "r": "1/2"})
2
>>> component_of({"a": 2, "b": 3, "p": 0, "q": 1, "r": 0}).component     # p = r = 0: TS₉
9
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly

from p3p.exact import cgs
from p3p.exact.polytext import parse
from p3p.exact.sequences import sturm_tarski_query, without_roots_of
from p3p.exact.system import Params

__all__ = [
    "TriangularSet",
    "GaoComponent",
    "GaoCount",
    "sets",
    "sets_at",
    "component_of",
    "component_of_sets",
    "count_in_branch",
    "count_on_set",
    "sets_in",
    "gao_count",
    "count_by_gao",
    "specialize",
]

_DATA = Path(__file__).resolve().parent / "data"
_X = fmpq_poly([0, 1])
_ONE = fmpq_poly([1])
PARAMETER_RING = cgs.PARAMETER_RING
_XP = fmpq_mpoly_ctx.get(("x", "a", "b", "p", "q", "r"), "lex")
_YXP = fmpq_mpoly_ctx.get(("y", "x", "a", "b", "p", "q", "r"), "lex")


@dataclass(frozen=True)
class TriangularSet:
    """One of our sets ``{f(x), g(x, y)}`` on ``V(chain) \\ V(nonzero)``, with its Gao numbers."""

    index: int  # ours, 1..16 (data/p3p_zero_decomposition.json)
    cgs_branch: int
    zhou_wang: int
    kind: str  # "basis", "c(x) != 0" or "c(x) = 0"
    chain: tuple[fmpq_mpoly, ...]  # parameter members (all vanish)
    nonzero: tuple[fmpq_mpoly, ...]  # parameter conditions (none vanishes)
    x_nonzero: tuple[fmpq_mpoly, ...]  # conditions on x (roots of f where one vanishes are excluded)
    f: fmpq_mpoly  # in x and the parameters
    g: fmpq_mpoly  # in y, x and the parameters
    triangular_set: int  # Gao's TS number, 1..11
    component: int  # Gao's C number, 1..10
    how: str  # how the map was decided (docs/gao_map.md)

    def contains(self, pt: tuple[fmpq, ...]) -> bool:
        return cgs.on_difference(pt, self.chain, self.nonzero)

    def __repr__(self) -> str:
        return f"TriangularSet({self.index}, gao=TS{self.triangular_set}/C{self.component}, zhou_wang={self.zhou_wang})"


@dataclass(frozen=True)
class GaoComponent:
    """Step S1: Gao's component and triangular set at a point, and our sets that hold there."""

    component: int
    triangular_set: int
    sets: tuple[int, ...]


@dataclass
class GaoCount:
    """What :func:`gao_count` found, with the quantities of formula (7) per set."""

    count: int
    multiplicities: list[int]
    component: GaoComponent
    complex_count: int
    steps: list[dict] = field(default_factory=list)


@lru_cache(maxsize=1)
def sets() -> tuple[TriangularSet, ...]:
    decomposition = json.loads((_DATA / "p3p_zero_decomposition.json").read_text())
    gmap = {r["set"]: r for r in json.loads((_DATA / "p3p_gao_map.json").read_text())["sets"]}
    out = []
    for c in decomposition["components"]:
        m = gmap[c["index"]]
        f_text, g_text = c["unknown_chain"]
        out.append(
            TriangularSet(
                index=c["index"],
                cgs_branch=c["cgs_branch"],
                zhou_wang=c["zhou_wang"],
                kind=c["kind"],
                chain=tuple(parse(t, PARAMETER_RING) for t in c["parameter_chain"]),
                nonzero=tuple(parse(t, PARAMETER_RING) for t in c["nonzero"] if "x" not in t and "y" not in t),
                x_nonzero=tuple(parse(t, _XP) for t in c["nonzero"] if "x" in t),
                f=parse(f_text, _XP),
                g=parse(g_text, _YXP),
                triangular_set=m["triangular_set"],
                component=m["component"],
                how=m["how"],
            )
        )
    return tuple(out)


@lru_cache(maxsize=None)
def _coefficients(index: int):
    """f, g and the x-conditions of set ``index`` as ``{(deg_y, deg_x): parameter polynomial}``."""
    ts = sets()[index - 1]

    def split(poly, ydim: bool):
        parts: dict[tuple[int, int], dict] = {}
        for exps, c in zip(poly.monoms(), poly.coeffs()):
            key = (int(exps[0]), int(exps[1])) if ydim else (0, int(exps[0]))
            rest = tuple(exps[2:]) if ydim else tuple(exps[1:])
            parts.setdefault(key, {})[rest] = c
        return tuple((k, PARAMETER_RING.from_dict(v)) for k, v in parts.items())

    return split(ts.f, False), split(ts.g, True), tuple(split(h, False) for h in ts.x_nonzero)


def specialize(ts: TriangularSet, pt: tuple[fmpq, ...]) -> tuple[fmpq_poly, dict[int, fmpq_poly], list[fmpq_poly]]:
    """f(x), g as ``{deg_y: coefficient in x}`` and the x-conditions, at the point ``pt``."""
    fc, gc, hc = _coefficients(ts.index)
    f = cgs.coefficient_of_y({k: c(*pt) for k, c in fc}, 0)
    gv = {k: c(*pt) for k, c in gc}
    g = {d: cgs.coefficient_of_y(gv, d) for d in sorted({ey for ey, _ in gv})}
    hs = [cgs.coefficient_of_y({k: c(*pt) for k, c in h}, 0) for h in hc]
    return f, g, hs


def _located(params: Any) -> tuple[tuple[fmpq, ...], list[TriangularSet]]:
    """The point and our sets holding there (found within its CGS branch: the sets refine it)."""
    pt = Params.of(params).as_tuple()
    return pt, sets_in(pt, cgs.locate_point(pt))


def sets_in(pt: tuple[fmpq, ...], branch) -> list[TriangularSet]:
    """Our sets holding at the point ``pt`` of the CGS branch ``branch`` (``cgs.locate``)."""
    if branch == cgs.OUTSIDE_S:
        raise ValueError("outside the parameter set of the decomposition (a = 0, b = 0 or a coplanar camera)")
    if branch == cgs.NO_SOLUTION:
        return []
    return [ts for ts in _by_branch().get(branch.index, ()) if ts.contains(pt)]


@lru_cache(maxsize=1)
def _by_branch() -> dict[int, tuple[TriangularSet, ...]]:
    out: dict[int, list[TriangularSet]] = {}
    for ts in sets():
        out.setdefault(ts.cgs_branch, []).append(ts)
    return {k: tuple(v) for k, v in out.items()}


def sets_at(params: Any) -> list[TriangularSet]:
    """Our sets whose parameter conditions hold at ``params`` (empty: no complex solution)."""
    return _located(params)[1]


def component_of_sets(found: list[TriangularSet]) -> GaoComponent | None:
    """:func:`component_of` from the sets already found at a point (:func:`sets_in`)."""
    if not found:
        return None
    first = min(found, key=lambda t: (t.component, t.triangular_set))
    return GaoComponent(first.component, first.triangular_set, tuple(t.index for t in found))


def component_of(params: Any) -> GaoComponent | None:
    """Gao's step S1 exactly: the component (1–10) and triangular set (1–11) that provide the
    solutions at ``params`` (the smallest number where two sets hold at once), and ours.

    None where the system has no complex solution; ValueError outside the parameter set
    (a coplanar camera).
    """
    return component_of_sets(sets_at(params))


def _formula_7(f: fmpq_poly, G: fmpq_poly) -> dict:
    """The quantities of formula (7) on f with the roots shared with x·G removed."""
    f1 = without_roots_of(f, _X * G)
    V = sturm_tarski_query(f1, _ONE)
    tx, tg, txg = sturm_tarski_query(f1, _X), sturm_tarski_query(f1, G), sturm_tarski_query(f1, _X * G)
    vx, vg, vxg = (V + tx) // 2, (V + tg) // 2, (V + txg) // 2
    count = (vx + vg + vxg - V) // 2
    return {"V": V, "V(x>0)": vx, "V(G>0)": vg, "V(xG>0)": vxg, "count": count, "f": f1}


def _positive_y_roots(c2: fmpq, c1: fmpq, c0: fmpq) -> list[int]:
    """Multiplicities of the distinct positive roots of c2 y² + c1 y + c0 (c2 ≠ 0)."""
    D = c1 * c1 - 4 * c2 * c0
    if D < 0:
        return []
    if D == 0:
        return [2] if -c1 / c2 > 0 else []
    # two real roots: positive ones by Descartes on a quadratic with real roots
    prod, total = c0 / c2, -c1 / c2
    if prod < 0:
        return [1]
    if prod == 0:
        return [1] if total > 0 else []
    return [1, 1] if total > 0 else []


def count_on_set(ts: TriangularSet, pt: tuple[fmpq, ...]) -> tuple[int, list[int], dict]:
    """(count, multiplicities, formula (7)'s quantities) of the physical solutions that the
    set ``ts`` provides at the point ``pt``."""
    full, g, hs = specialize(ts, pt)
    f = full
    for h in hs:  # roots where the set's condition in x vanishes are the sibling set's
        f = without_roots_of(f, h) if h.degree() >= 1 else (f if not h.is_zero() else _ONE)
    step: dict = {"set": ts.index, "triangular_set": ts.triangular_set, "deg_f": f.degree()}
    if f.degree() < 1:
        step["count"] = 0
        return 0, [], step
    ydeg = max(g)
    if ydeg == 2 and not g.get(1, fmpq_poly([])).is_zero():
        # TS₁₁'s shape: f linear (x = x0 rational), a quadratic in y with a linear term
        if f.degree() != 1:
            raise AssertionError(f"set {ts.index}: a quadratic in y with a linear term over f of degree {f.degree()}")
        c = f.coeffs()
        x0 = -fmpq(c[0]) / fmpq(c[1])
        if not x0 > 0:
            step["count"] = 0
            return 0, [], step
        mults = _positive_y_roots(*(g[d](x0) for d in (2, 1, 0)))
        step.update({"x": str(x0), "count": len(mults)})
        return len(mults), mults, step
    if ydeg == 1:  # c(x) y + h0(x): y = −h0/c
        G = -g[0] * g[1]
    elif ydeg == 2:  # c2 y² + c0(x): y² = −c0/c2
        G = -g[0] * g[2]
    else:
        raise AssertionError(f"set {ts.index}: g of degree {ydeg} in y")
    q = _formula_7(f, G)
    count = q.pop("count")
    q.pop("f")
    step.update(q, count=count)
    mults: list[int] = []
    parts = full.factor_squarefree()[1] if count else []
    if all(k == 1 for _, k in parts):
        return count, [1] * count, step
    if count:  # the multiplicity of a physical solution is that of its root of f
        for part, k in parts:
            kept = part.gcd(f)
            if kept.degree() >= 1:
                mults += [int(k)] * _formula_7(kept, G)["count"]
    return count, sorted(mults, reverse=True), step


def gao_count(params: Any) -> GaoCount:
    """Distinct physical solutions by Gao's route, with multiplicities and the steps."""
    pt = Params.of(params).as_tuple()
    return count_in_branch(pt, cgs.locate_point(pt))


def count_in_branch(pt: tuple[fmpq, ...], branch) -> GaoCount:
    """:func:`gao_count` at a point whose CGS branch is already known (``cgs.locate``)."""
    found = sets_in(pt, branch)
    comp = component_of_sets(found)
    if comp is None:
        return GaoCount(0, [], None, 0, [])
    count, mults, steps = 0, [], []
    for ts in found:
        n, m, step = count_on_set(ts, pt)
        count += n
        mults += m
        steps.append(step)
    return GaoCount(count, sorted(mults, reverse=True), comp, branch.complex_count, steps)


def count_by_gao(params: Any) -> int:
    """The number of distinct physical solutions (x > 0, y > 0), by Gao's route."""
    return gao_count(params).count
