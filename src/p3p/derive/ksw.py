"""Comprehensive Gröbner systems by the Kapur–Sun–Wang algorithm.

Kapur, Sun & Wang, "A new algorithm for computing comprehensive Gröbner systems",
ISSAC 2010 (their PGBMain). For a parametric ideal ⟨F⟩ ⊂ Q[U][X] on a constructible set
``V(E) \\ V(N)`` of parameter values:

1. stop if ``V(E) \\ V(N)`` is empty;
2. ``G`` = reduced Gröbner basis of ``F ∪ E`` in the block order ``X ≫ U``;
   ``G_r = G ∩ Q[U]``: where some member of ``G_r`` does not vanish there is no solution
   (an *empty branch*);
3. on ``V(G_r)``, a minimal Dickson basis ``G_m`` of ``G \\ G_r`` (the members whose leading
   monomials in X are minimal for divisibility) specialises to a minimal Gröbner basis
   wherever the product ``h`` of its leading coefficients in X does not vanish: the
   branch ``(G_r, N ∪ {h}, G_m)``;
4. recurse on ``(G_r ∪ {h_i}, N ∪ {h_1, ..., h_(i-1)})`` for the irreducible factors
   ``h_1, h_2, ...`` of ``h``.

The branches are pairwise disjoint and cover ``V(E) \\ V(N)``. Two choices make this
finish on P3P where Singular's grobcov.lib does not: a non-zero condition is a *list of
irreducible factors* (never multiplied out), and ``V(E) \\ V(N)`` is tested for emptiness
with one Rabinowitsch variable per factor: it is empty iff
``1 ∈ ⟨E, 1 - t_1 n_1, ..., 1 - t_k n_k⟩``. Non-emptiness is over the complex numbers,
the setting of a comprehensive Gröbner system.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpz

from p3p.derive.singular import Singular
from p3p.exact.polytext import parse, to_text

__all__ = [
    "Branch",
    "EmptyBranch",
    "CGS",
    "comprehensive_groebner_system",
    "KSW",
    "sort_key",
    "normalized",
    "show",
    "standard_monomial_count",
]


def normalized(f: fmpq_mpoly) -> fmpq_mpoly:
    """``f`` scaled to a primitive integer polynomial with a positive leading coefficient."""
    coeffs = f.coeffs()
    if not coeffs:
        return f
    den = fmpz(1)
    for c in coeffs:
        den = den.lcm(c.q)
    nums = [c.p * (den // c.q) for c in coeffs]
    g = fmpz(0)
    for n in nums:
        g = g.gcd(n)
    scale = fmpq(den, g) if coeffs[0] > 0 else fmpq(-den, g)
    return f * scale


def sort_key(f: fmpq_mpoly) -> tuple:
    return (f.total_degree(), len(f.coeffs()), to_text(f))


def standard_monomial_count(leading: list[tuple[int, ...]]) -> int | None:
    """Number of monomials divisible by none of ``leading``; None when infinite."""
    if not leading:
        return None
    n = len(leading[0])
    if any(all(e == 0 for e in m) for m in leading):
        return 0
    bounds = []
    for i in range(n):
        pure = [m[i] for m in leading if all(e == 0 for j, e in enumerate(m) if j != i)]
        if not pure:
            return None
        bounds.append(min(pure))
    return sum(
        1
        for mono in itertools.product(*(range(b) for b in bounds))
        if not any(all(mono[i] >= m[i] for i in range(n)) for m in leading)
    )


@dataclass
class Branch:
    """``V(E) \\ V(N)`` (every member of N non-zero) on which G specialises to a minimal Gröbner basis."""

    E: list[fmpq_mpoly]
    N: list[fmpq_mpoly]
    G: list[fmpq_mpoly]
    leading_monomials: list[tuple[int, ...]]
    complex_count: int | None


@dataclass
class EmptyBranch:
    """Parameters with no complex solution: ``V(E) \\ V(N)`` minus ``V(nonzero_any)``.

    ``nonzero_any`` empty means all of ``V(E) \\ V(N)``; otherwise a point belongs here iff at
    least one of its members does not vanish.
    """

    E: list[fmpq_mpoly]
    N: list[fmpq_mpoly]
    nonzero_any: list[fmpq_mpoly]


@dataclass
class CGS:
    variables: tuple[str, ...]
    parameters: tuple[str, ...]
    branches: list[Branch]
    empty: list[EmptyBranch]
    groebner_calls: int = 0
    seconds: float = 0.0
    tree: list[str] = field(default_factory=list)


class KSW:
    """The KSW engine over one Singular process: conversions, Gröbner calls, emptiness tests, PGBMain."""

    def __init__(self, engine: Singular, X: tuple[str, ...], U: tuple[str, ...], x_order: str, trace=None):
        self.s = engine
        self.trace = trace
        self.X, self.U = X, U
        self.full = fmpq_mpoly_ctx.get(X + U, "lex")
        self.par = fmpq_mpoly_ctx.get(U, "degrevlex")
        self.order = f"({x_order}({len(X)}),dp({len(U)}))"
        if x_order == "lp":
            self.x_key = lambda e: e
        elif x_order == "dp":
            self.x_key = lambda e: (sum(e), tuple(-v for v in reversed(e)))
        else:
            raise ValueError(f"x_order must be 'lp' or 'dp', got {x_order!r}")
        self.calls = 0
        self._consistent: dict[tuple[str, ...], bool] = {}
        self.tree: list[str] = []

    # -- conversions -------------------------------------------------------------------
    def to_par(self, f: fmpq_mpoly) -> fmpq_mpoly:
        return parse(to_text(f), self.par)

    def to_full(self, f: fmpq_mpoly) -> fmpq_mpoly:
        return parse(to_text(f), self.full)

    def split_x(self, g: fmpq_mpoly) -> tuple[tuple[int, ...], fmpq_mpoly]:
        """Leading monomial in X and its coefficient in Q[U]."""
        nx = len(self.X)
        parts: dict[tuple[int, ...], dict] = {}
        for exps, c in zip(g.monoms(), g.coeffs()):
            parts.setdefault(tuple(int(e) for e in exps[:nx]), {})[tuple(exps[nx:])] = c
        lm = max(parts, key=self.x_key)
        return lm, self.par.from_dict(parts[lm])

    def factors(self, f: fmpq_mpoly) -> list[fmpq_mpoly]:
        _, fac = f.factor()
        return [normalized(p) for p, _ in fac if not p.is_constant()]

    # -- Gröbner engine ----------------------------------------------------------------
    def groebner_full(self, polys: list[fmpq_mpoly]) -> list[fmpq_mpoly]:
        self.calls += 1
        out = self.s.groebner([to_text(p) for p in polys], list(self.X + self.U), self.order)
        return [normalized(parse(t, self.full)) for t in out]

    def closure(self, E: list[fmpq_mpoly], N: list[fmpq_mpoly]) -> list[fmpq_mpoly] | None:
        """Generators of the closure of ``V(E) \\ V(N)`` (None when that set is empty).

        Only the points of ``V(E) \\ V(N)`` matter (the specialisation theorem is pointwise),
        so components inside some ``V(n)`` are dropped and the radical is kept: the next
        Gröbner bases stay small, and each branch's E describes its own points only.
        """
        if not E:
            return []
        self.calls += 1
        out = self.s.closure([to_text(e) for e in E], [to_text(n) for n in N], list(self.U))
        if out == ["1"]:
            return None
        return sorted((normalized(parse(t, self.par)) for t in out), key=sort_key)

    def consistent(self, E: list[fmpq_mpoly], N: list[fmpq_mpoly]) -> bool:
        """Whether ``V(E) \\ V(N)`` (all of N non-zero) has a complex point."""
        key = (tuple(sorted(to_text(e) for e in E)), tuple(sorted(to_text(n) for n in N)))
        if key not in self._consistent:
            ts = [f"t_{i}" for i in range(len(N))]
            polys = [to_text(e) for e in E] + [f"1-t_{i}*({to_text(n)})" for i, n in enumerate(N)]
            if not polys:
                self._consistent[key] = True
            else:
                self.calls += 1
                out = self.s.groebner(polys, ts + list(self.U), "dp")
                self._consistent[key] = out != ["1"]
        return self._consistent[key]

    # -- PGBMain -----------------------------------------------------------------------
    def run(self, E, N, F, out: CGS, depth: int = 0) -> None:
        indent = "  " * depth
        if self.trace:
            self.trace(f"{indent}visit E={show(E)} N={show(N)}")
        if not self.consistent(E, N):
            return
        G = self.groebner_full(F + [self.to_full(e) for e in E])
        if any(g.is_constant() and not g.is_zero() for g in G):
            out.empty.append(EmptyBranch(E, N, []))
            self.tree.append(f"{indent}E={show(E)}  N+={show(N)}: no solution")
            return
        nx = len(self.X)
        Gr_raw = [self.to_par(g) for g in G if all(all(e == 0 for e in m[:nx]) for m in g.monoms())]
        Gx = [g for g in G if not all(all(e == 0 for e in m[:nx]) for m in g.monoms())]
        Gr = self.closure(Gr_raw, N)
        if Gr is None:  # V(G_r) \ V(N) is empty: nowhere in V(E) \ V(N) is there a solution
            out.empty.append(EmptyBranch(E, N, []))
            self.tree.append(f"{indent}E={show(E)}  N+={show(N)}: no solution")
            return
        if Gr and any(self.consistent(E, N + [g]) for g in Gr):
            out.empty.append(EmptyBranch(E, N, Gr))
        # Minimal Dickson basis: members whose LM_X no other LM_X properly divides; one per LM_X,
        # the one with the simplest leading coefficient (a fixed choice, so output is reproducible).
        split = [(g, *self.split_x(g)) for g in Gx]
        lms = {lm for _, lm, _ in split}
        minimal = {lm for lm in lms if not any(o != lm and all(a <= b for a, b in zip(o, lm)) for o in lms)}
        Gm = []
        for lm in sorted(minimal, key=self.x_key, reverse=True):
            g, _, lc = min((t for t in split if t[1] == lm), key=lambda t: (sort_key(t[2]), sort_key(t[0])))
            Gm.append((g, lm, lc))
        known = {to_text(n) for n in N}
        hs: list[fmpq_mpoly] = []
        for _, _, lc in Gm:
            for h in self.factors(lc):
                if to_text(h) not in known and all(h != o for o in hs):
                    hs.append(h)
        hs.sort(key=sort_key)
        if self.consistent(Gr, N + hs):
            leading = [lm for _, lm, _ in Gm]
            Eb = self.closure(Gr, N + hs) if Gr else []  # the branch's own points only
            out.branches.append(
                Branch(Eb, N + hs, [normalized(g) for g, _, _ in Gm], leading, standard_monomial_count(leading))
            )
            self.tree.append(
                f"{indent}E={show(Gr)}  N+={show(hs)}: branch {len(out.branches)}, "
                f"LM_X={leading}, complex count {out.branches[-1].complex_count}"
            )
        for i, h in enumerate(hs):
            sub = self.closure(Gr + [h], N + hs[:i])
            if sub is not None:
                self.run(sub, N + hs[:i], F, out, depth + 1)


def show(polys: list[fmpq_mpoly]) -> str:
    text = "{" + ", ".join(to_text(p) for p in polys) + "}"
    return text if len(text) < 100 else text[:97] + "..."


def comprehensive_groebner_system(
    F: list[str],
    X: tuple[str, ...],
    U: tuple[str, ...],
    E: list[str] = (),
    N: list[str] = (),
    x_order: str = "lp",
    engine: Singular | None = None,
) -> CGS:
    """A comprehensive Gröbner system of ⟨F⟩ on ``V(E) \\ V(N)`` (KSW 2010, module docstring).

    ``F``: polynomials (text) in the variables ``X`` with coefficients in Q[U]; ``E``, ``N``:
    polynomials in the parameters U (N's members are factored, and each factor is kept
    non-zero); ``x_order``: ``"lp"`` (lex in the order of X) or ``"dp"``.
    """
    own = engine is None
    s = engine or Singular()
    try:
        k = KSW(s, tuple(X), tuple(U), x_order)
        start = time.perf_counter()
        E0 = [normalized(parse(e, k.par)) for e in E]
        N0: list[fmpq_mpoly] = []
        for n in N:
            for h in k.factors(parse(n, k.par)):
                if all(h != o for o in N0):
                    N0.append(h)
        out = CGS(tuple(X), tuple(U), [], [])
        k.run(E0, N0, [parse(f, k.full) for f in F], out)
        out.groebner_calls = k.calls
        out.seconds = time.perf_counter() - start
        out.tree = k.tree
        return out
    finally:
        if own:
            s.close()


def sampling_recipe(E: list[fmpq_mpoly], U: tuple[str, ...], engine: Singular) -> dict:
    """How to draw rational points of the prime variety V(E): free parameters and relations.

    ``free`` is a maximal independent set S of parameters (``⟨E⟩ ∩ Q[S] = 0``), chosen to make
    the relations of lowest degree; ``relations[v]`` is the member of lowest degree in v of
    ``⟨E⟩ ∩ Q[S ∪ {v}]`` for every other parameter v. A sampler draws S, takes a rational
    root of each relation, and keeps the point if it satisfies E
    (:func:`p3p.exact.cgs.sample_branch`).
    """
    par = fmpq_mpoly_ctx.get(U, "degrevlex")
    texts = [to_text(e) for e in E]
    if not texts:
        return {"free": list(U), "relations": {}}
    best = None
    for size in range(len(U), -1, -1):
        for S in itertools.combinations(U, size):
            if engine.eliminate(texts, list(U), list(S)):
                continue
            relations = {}
            for v in U:
                if v in S:
                    continue
                rel = [parse(t, par) for t in engine.eliminate(texts, list(U), list(S) + [v])]
                vi = U.index(v)
                relations[v] = min(rel, key=lambda g: (g.degrees()[vi], sort_key(g)))
            cost = sum(g.degrees()[U.index(v)] for v, g in relations.items())
            if best is None or cost < best[0]:
                best = (cost, list(S), {v: to_text(g) for v, g in relations.items()})
        if best is not None:
            return {"free": best[1], "relations": best[2]}
    raise AssertionError("the empty set is always independent on a proper variety")
