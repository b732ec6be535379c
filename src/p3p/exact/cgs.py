"""Exact classification by the comprehensive Gröbner system (Zhou & Wang 2016, Secs. 4–5).

The branches are our own: ``python -m p3p.derive cgs`` computes a minimal comprehensive
Gröbner system of ``{p1, p2}`` (lex ``y ≻ x``) on ``S = {a·b·(p²+q²+r²−pqr−4) ≠ 0}`` and
writes ``data/p3p_cgs.json``; nothing here is transcribed from the paper. Each branch is a
constructible set ``A = V(E) \\ V(N)`` (every member of E vanishes, every member of N does
not) with a basis G that specialises to a Gröbner basis of ``⟨p1, p2⟩`` at every point of A.
Each also carries the number of the Zhou–Wang branch that contains it (their numbering,
1–13, for reading results against the paper; docs/theory.md has the map and where the
two systems differ).

Counting distinct real positive solutions on a branch (Sec. 5, made uniform): G at the point
is a lex basis ``{f(x), ...}``. Three shapes occur, and every sub-case the paper leaves to
"treated similarly" (shared roots of f and x or g̃, multiple roots, degree drops) is covered
by exact counts of roots of f under sign conditions (:func:`~p3p.exact.sequences.card_signs`):

* ``y`` linear with a constant coefficient: ``y = g̃(x)``; count ``Card(f, x > 0, g̃ > 0)``,
  Proposition 3.7 with its revised sign lists;
* ``y²`` only (``c2 y² + c1(x) y + c0(x)``): the positive roots of that quadratic at each
  positive root of f, by the signs of its discriminant, ``c1/c2`` and ``c0/c2``;
* ``y²`` and ``c(x) y + h0(x)`` with ``c`` not constant: ``y = −h0/c`` where ``c ≠ 0``, and the
  quadratic at the rational root of ``c`` when f vanishes there (the paper's ``rx = p``).

>>> br = branch_of({"a": 1, "b": 2, "p": "7/5", "q": "1/2", "r": "1/2"})
>>> br
8
>>> count_by_cgs({"a": 1, "b": 2, "p": "7/5", "q": "1/2", "r": "1/2"})
2
>>> branch_of({"a": 1, "b": 1, "p": 0, "q": 1, "r": 0}), branch_of({"a": 1, "b": 1, "p": 2, "q": 2, "r": 2})
(11, 'outside S')
>>> branch_of(Params.unchecked(0, 1, 0, 1, 0))    # an algebraic point (a = 0), asked for explicitly
'outside S'
>>> branch_of((0, 1, 0, 1, 0))
Traceback (most recent call last):
...
ValueError: a must be > 0 (a squared length ratio), got 0
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly

from p3p.exact.polytext import parse
from p3p.exact.sequences import card_signs, proposition_3_7_with_lists, rsgdl, without_roots_of
from p3p.exact.system import Params

__all__ = [
    "Branch",
    "CGSCount",
    "NO_SOLUTION",
    "OUTSIDE_S",
    "branches",
    "EmptyCell",
    "FULL_RING",
    "PARAMETER_RING",
    "load",
    "branch_of",
    "locate",
    "locate_point",
    "complex_count",
    "count_by_cgs",
    "cgs_count",
    "specialize",
    "sample_branch",
    "rational_roots",
    "univariate",
]

DATA = Path(__file__).resolve().parent / "data" / "p3p_cgs.json"
NO_SOLUTION = "no complex solution"
OUTSIDE_S = "outside S"
_PARAMS = ("a", "b", "p", "q", "r")
_X = fmpq_poly([0, 1])


def on_difference(point, vanishing, nonvanishing) -> bool:
    """Whether the parameter point lies in V(vanishing) \\ V(nonvanishing): every member of
    the first set vanishes there and none of the second does (exactly)."""
    return all(e(*point) == 0 for e in vanishing) and all(n(*point) != 0 for n in nonvanishing)


@dataclass(frozen=True)
class Branch:
    """One branch ``(V(E) \\ V(N), G)`` of the derived CGS."""

    index: int  # ours, 1..len(branches())
    zhou_wang: int  # the Zhou–Wang branch (1..13) that contains this one
    complex_count: int  # Theorem 4.1: complex solutions with multiplicity, on all of A
    E: tuple[fmpq_mpoly, ...]
    N: tuple[fmpq_mpoly, ...]
    G: tuple[fmpq_mpoly, ...]  # in Q[a, b, p, q, r][y, x]
    leading_monomials: tuple[tuple[int, int], ...]  # (deg_y, deg_x) of each member of G
    samples: tuple = field(default=(), repr=False, compare=False)  # one recipe per component

    def contains(self, point: tuple[fmpq, ...]) -> bool:
        return on_difference(point, self.E, self.N)

    def __repr__(self) -> str:
        return f"Branch({self.index}, zhou_wang={self.zhou_wang}, complex_count={self.complex_count}, |E|={len(self.E)})"


@dataclass(frozen=True)
class EmptyCell:
    """Parameters of S with no complex solution: V(E) \\ V(N), where some of nonzero_any is non-zero."""

    E: tuple[fmpq_mpoly, ...]
    N: tuple[fmpq_mpoly, ...]
    nonzero_any: tuple[fmpq_mpoly, ...]
    samples: tuple = field(default=(), repr=False, compare=False)

    def contains(self, point) -> bool:
        return on_difference(point, self.E, self.N) and (
            not self.nonzero_any or any(g(*point) != 0 for g in self.nonzero_any)
        )


PARAMETER_RING = fmpq_mpoly_ctx.get(_PARAMS, "degrevlex")
FULL_RING = fmpq_mpoly_ctx.get(("y", "x") + _PARAMS, "lex")


@lru_cache(maxsize=1)
def load() -> tuple[tuple[Branch, ...], tuple[EmptyCell, ...], tuple[fmpq_mpoly, ...]]:
    """The derived table: (branches, cells with no complex solution, the conditions defining S)."""
    data = json.loads(DATA.read_text())
    par = lambda ts: tuple(parse(t, PARAMETER_RING) for t in ts)  # noqa: E731
    out = tuple(
        Branch(
            index=b["index"],
            zhou_wang=b["zhou_wang"],
            complex_count=b["complex_count"],
            E=par(b["E"]),
            N=par(b["N"]),
            G=tuple(parse(t, FULL_RING) for t in b["G"]),
            leading_monomials=tuple(tuple(m) for m in b["leading_monomials"]),
            samples=tuple(b["samples"]),
        )
        for b in data["branches"]
    )
    empty = tuple(EmptyCell(par(e["E"]), par(e["N"]), par(e["nonzero_any"]), tuple(e["samples"])) for e in data["empty"])
    return out, empty, par(data["nonzero"])


@lru_cache(maxsize=1)
def _by_dimension() -> tuple[Branch, ...]:
    """The branches, fewest equations first: where generic input is found first."""
    return tuple(sorted(load()[0], key=lambda b: len(b.E)))


def branches() -> tuple[Branch, ...]:
    """The branches with complex solutions, in derive/'s order."""
    return load()[0]


def locate(params: Any) -> Branch | str:
    """Our branch containing ``params``, or ``"no complex solution"`` / ``"outside S"``.

    ``params`` goes through :meth:`Params.of` (out of range: ValueError); an algebraic point
    outside the geometric range is located when given as ``Params.unchecked(...)``.
    """
    return locate_point(Params.of(params).as_tuple())


def locate_point(pt: tuple[fmpq, ...]) -> Branch | str:
    """:func:`locate` of a point already given as five rationals (a, b, p, q, r)."""
    brs, empty, nonzero = load()
    if any(n(*pt) == 0 for n in nonzero):
        return OUTSIDE_S
    for b in _by_dimension():  # disjoint (tests/test_cgs.py checks it): the first hit is the one
        if b.contains(pt):
            return b
    if any(e.contains(pt) for e in empty):
        return NO_SOLUTION
    raise AssertionError(f"{pt} lies in no branch: the derived CGS does not cover S")


def branch_of(params: Any) -> int | str:
    """Zhou–Wang's branch number (1–13) of ``params``, or ``"no complex solution"`` / ``"outside S"``.

    Our branches are Zhou & Wang's 13 as sets, numbered alike (docs/zhou_wang_map.md), so
    this is also our branch's index; counts agree with the oracle everywhere.
    """
    b = locate(params)
    return b.zhou_wang if isinstance(b, Branch) else b


def complex_count(params: Any) -> int:
    """Complex solutions of p1 = p2 = 0 with multiplicity, from the branch (Theorem 4.1)."""
    b = locate(params)
    if b == OUTSIDE_S:
        raise ValueError("outside Zhou & Wang's parameter set S (a = 0, b = 0 or coplanar)")
    return 0 if b == NO_SOLUTION else b.complex_count


@lru_cache(maxsize=None)
def _grouped(index: int) -> tuple[tuple[tuple[tuple[int, int], fmpq_mpoly], ...], ...]:
    """Each member of branch ``index``'s G as ``((deg_y, deg_x), coefficient in Q[a,b,p,q,r])``."""
    out = []
    for g in branches()[index - 1].G:
        parts: dict[tuple[int, int], dict] = {}
        for exps, c in zip(g.monoms(), g.coeffs()):
            parts.setdefault((int(exps[0]), int(exps[1])), {})[tuple(exps[2:])] = c
        out.append(tuple((k, PARAMETER_RING.from_dict(v)) for k, v in parts.items()))
    return tuple(out)


def specialize(branch: Branch, point: tuple[fmpq, ...]) -> list[dict[tuple[int, int], fmpq]]:
    """G at ``point``: each member as ``{(deg_y, deg_x): coefficient}``."""
    out = []
    for member in _grouped(branch.index):
        vals = {k: c(*point) for k, c in member}
        out.append({k: v for k, v in vals.items() if v != 0})
    return out


def coefficient_of_y(terms: dict[tuple[int, int], fmpq], ydeg: int) -> fmpq_poly:
    """The coefficient of ``y^ydeg`` as a polynomial in x."""
    n = max((ex for (ey, ex) in terms if ey == ydeg), default=-1)
    cs = [fmpq(0)] * (n + 1)
    for (ey, ex), c in terms.items():
        if ey == ydeg:
            cs[ex] = c
    return fmpq_poly(cs)


@dataclass
class CGSCount:
    """What :func:`cgs_count` found: count, multiplicities and the sign lists it used."""

    count: int
    multiplicities: list[int]
    branch: Branch
    shape: str
    sign_lists: dict[str, list[int]]


def _multiplicity_split(f: fmpq_poly) -> list[tuple[fmpq_poly, int]]:
    """Squarefree decomposition ``f = c ∏ f_k^k`` as ``[(f_k, k)]``."""
    _, parts = f.factor_squarefree()
    return [(p, int(k)) for p, k in parts]


def _shape_linear(f, c, g0, out_lists) -> tuple[int, list[int]]:
    """``c y + g0(x) = 0`` with constant c: ``y = g̃ = −g0/c``; Card(f, x > 0, g̃ > 0)."""
    gt = -g0 / c
    count, lists = proposition_3_7_with_lists(f, gt)
    out_lists.update(lists)
    if f.gcd(f.derivative()).degree() < 1:
        return count, [1] * count
    mults = []
    for fk, k in _multiplicity_split(f):
        mults += [k] * card_signs(fk, [(_X, 1), (gt, 1)])
    return count, mults


def _positive_quadratic_roots(fk, c2, c1, c0) -> list[tuple[int, int]]:
    """For roots x > 0 of squarefree fk: [(number of such roots, positive y each, y-double?)]."""
    # Y^2 + B Y + C with B = c1/c2, C = c0/c2: signs via c1*c2 and c0*c2; D = c1^2 - 4 c0 c2.
    B, C, D = c1 * c2, c0 * c2, c1 * c1 - 4 * c0 * c2
    pos = (_X, 1)
    cases = [
        ([(D, 0), (B, -1)], 1, 2),  # double root y = -B/2 > 0
        ([(D, 1), (C, -1)], 1, 1),  # roots of opposite signs
        ([(D, 1), (C, 0), (B, -1)], 1, 1),  # roots 0 and -B > 0
        ([(D, 1), (C, 1), (B, -1)], 2, 1),  # two positive roots
    ]
    out = []
    for conds, per_root, mult in cases:
        n = card_signs(fk, [pos] + conds)
        if n:
            out.append((n * per_root, mult))
    return out


def _count_quadratic(f, c2, c1, c0, out_lists) -> tuple[int, list[int]]:
    if c1.is_zero() and c2.degree() == 0:  # y^2 = g~(x): the paper's Branch 11 treatment
        gt = -c0 / c2
        f2 = without_roots_of(f, _X * gt)
        if f2.degree() >= 1:
            out_lists.update({"GDL(f,x)": rsgdl(f2, _X), "GDL(f,g)": rsgdl(f2, gt)})
    count, mults = 0, []
    for fk, k in _multiplicity_split(f):
        for n, m in _positive_quadratic_roots(fk, c2, c1, c0):
            count += n
            mults += [k * m] * n
    return count, mults


def cgs_count(params: Any) -> CGSCount:
    """Distinct real positive solutions by the CGS method, with multiplicities and sign lists."""
    pt = Params.of(params).as_tuple()
    b = locate_point(pt)
    if b == OUTSIDE_S:
        raise ValueError("outside Zhou & Wang's parameter set S (a = 0, b = 0 or coplanar): use count_physical_solutions")
    if b == NO_SOLUTION:
        raise LookupError("no complex solution")
    G = specialize(b, pt)
    univariate = [g for g in G if all(ey == 0 for ey, _ in g)]
    withy = [g for g in G if any(ey > 0 for ey, _ in g)]
    if len(univariate) != 1:
        raise AssertionError(f"branch {b.index}: expected one member of G free of y, got {len(univariate)}")
    f = coefficient_of_y(univariate[0], 0)
    lists: dict[str, list[int]] = {}
    ydeg = {id(g): max(ey for ey, _ in g) for g in withy}
    linear = [g for g in withy if ydeg[id(g)] == 1]
    quadratic = [g for g in withy if ydeg[id(g)] == 2]
    if linear and coefficient_of_y(linear[0], 1).degree() == 0:
        g = linear[0]
        count, mults = _shape_linear(f, coefficient_of_y(g, 1), coefficient_of_y(g, 0), lists)
        shape = "y linear"
    elif quadratic and not linear and len(withy) == 1:
        g = quadratic[0]
        count, mults = _count_quadratic(f, coefficient_of_y(g, 2), coefficient_of_y(g, 1), coefficient_of_y(g, 0), lists)
        shape = "y quadratic"
    elif quadratic and linear and len(withy) == 2:
        g, h = quadratic[0], linear[0]
        c, h0 = coefficient_of_y(h, 1), coefficient_of_y(h, 0)
        # Roots of f where c != 0: y = -h0/c, positive iff -h0 c > 0.
        f2 = without_roots_of(f, c)
        if f2.degree() >= 1:
            lists.update({"GDL(f,x)": rsgdl(f2, _X), "GDL(f,-h0*c)": rsgdl(f2, -h0 * c)})
        count, mults = 0, []
        for fk, k in _multiplicity_split(f):
            n = card_signs(fk, [(_X, 1), (c, 1), (-h0 * c, 1)]) + card_signs(fk, [(_X, 1), (c, -1), (-h0 * c, 1)])
            count += n
            mults += [k] * n
        # Where c vanishes (x0 = p/r): the quadratic g(x0, y) decides, if f(x0) = h0(x0) = 0.
        common = f.gcd(c)
        if common.degree() > 1:
            raise AssertionError(f"branch {b.index}: c(x) = {c} shares {common.degree()} roots with f")
        if common.degree() == 1:
            x0 = -common.coeffs()[0] / common.coeffs()[1]
            if x0 > 0 and h0(x0) == 0:
                k = next(k for fk, k in _multiplicity_split(f) if fk(x0) == 0)
                q = [coefficient_of_y(g, d)(x0) for d in (2, 1, 0)]
                one = fmpq_poly([1])
                for n, m in _positive_quadratic_roots(_X - x0, *(qq * one for qq in q)):
                    count += n
                    mults += [m * k] * n
        shape = "y quadratic and c(x) y linear"
    else:
        raise AssertionError(f"branch {b.index}: a basis of shape {b.leading_monomials} is not handled")
    return CGSCount(count, sorted(mults, reverse=True), b, shape, lists)


def count_by_cgs(params: Any) -> int:
    """Number of distinct real positive solutions (x > 0, y > 0), by the CGS method.

    0 where there is no complex solution; ValueError outside S (a = 0, b = 0 or coplanar).
    """
    try:
        return cgs_count(params).count
    except LookupError:
        return 0


def univariate(poly: fmpq_mpoly, i: int) -> fmpq_poly:
    """``poly``, a polynomial in its i-th variable only, as an fmpq_poly."""
    cs = [fmpq(0)] * (int(poly.degrees()[i]) + 1)
    for exps, c in zip(poly.monoms(), poly.coeffs()):
        cs[int(exps[i])] += c
    return fmpq_poly(cs)


def rational_roots(poly: fmpq_mpoly, i: int) -> list[fmpq]:
    """The rational roots of ``poly``, a polynomial in its i-th variable only."""
    u = univariate(poly, i)
    if u.degree() < 1:
        return []
    return [-fmpq(f.coeffs()[0]) / fmpq(f.coeffs()[1]) for f, _ in u.factor()[1] if f.degree() == 1]


def sample_branch(branch, rng: random.Random, tries: int = 200, height: int = 12, draw=None) -> tuple[fmpq, ...] | None:
    """A random rational point of ``branch`` from a sampling recipe of one of its
    irreducible components, chosen at random (None if none found).

    Free parameters are drawn as small rationals (half of the time squares, so that
    relations like ``a b r² = (a+b−1)²`` have rational roots), or by ``draw(rng, name)``;
    every other parameter is a rational root of its relation; the point is kept only if
    it lies in the branch.
    """
    if not branch.samples:
        return None
    for _ in range(tries):
        recipe = rng.choice(branch.samples)
        rels = {v: parse(t, PARAMETER_RING) for v, t in recipe["relations"].items()}
        vals: dict[str, fmpq] = {}
        for v in recipe["free"]:
            if draw is not None:
                vals[v] = draw(rng, v)
                continue
            x = fmpq(rng.randint(-4 * height, 4 * height), rng.randint(1, height))
            vals[v] = x * x if rng.random() < 0.5 else x
        ok = True
        for v, rel in rels.items():
            rational = rational_roots(rel.subs({k: vals[k] for k in recipe["free"]}), _PARAMS.index(v))
            if not rational:
                ok = False
                break
            vals[v] = rng.choice(rational)
        if not ok:
            continue
        pt = tuple(vals[k] for k in _PARAMS)
        if branch.contains(pt):
            return pt
    return None
