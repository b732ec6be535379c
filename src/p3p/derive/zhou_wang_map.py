"""The common refinement of our CGS and Zhou & Wang's: which of our branches meet which
of theirs, each meeting with the closure of its points.

Two comprehensive Gröbner systems of one ideal need not cut the parameter space alike (a
CGS is not unique), so the map between them is a relation, not a bijection: our branch i
and their branch j *meet* when the constructible set ``B_i ∩ Z_j`` has a point. Their
branches are read from the paper's printed conditions where those are legible
(:data:`p3p.derive.zhou_wang_2016.PRINTED`: 2, 4–13); their branches 1 and 3 (E corrupted
in the text) are what is left of ours after the legible ones are taken out, told apart by
Theorem 4.1's complex count (1 and 2), which both systems fix on every point.

``B_i \\ Z_j`` is split into disjoint cells (a point is outside ``V(E) \\ V(N)`` iff some
``e ∈ E`` does not vanish — the first such — or all do and some ``n ∈ N`` vanishes — the
first such), and every cell is tested for a complex point with one Rabinowitsch variable
per non-zero condition; a cell that does not meet ``Z_j`` is kept whole, which keeps the
tree small. ``python -m p3p.derive zw-map`` prints the result as a Markdown table
(``docs/zhou_wang_map.md``; tests/test_derive.py checks that it is reproduced).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from p3p.derive.ksw import _KSW
from p3p.derive.singular import Singular
from p3p.derive.zhou_wang_2016 import COMPLEX_COUNT, PRINTED
from p3p.exact import cgs
from p3p.exact.polytext import parse, to_text

__all__ = ["Meeting", "zhou_wang_map", "map_markdown"]

PARAMETERS = ["a", "b", "p", "q", "r"]
# Zhou–Wang branches whose E is corrupted in the text, by their complex count.
_UNPRINTED = {COMPLEX_COUNT[j]: j for j in COMPLEX_COUNT if j not in PRINTED}


@dataclass
class Meeting:
    ours: int  # our branch index
    theirs: int  # Zhou–Wang branch number
    components: list[tuple[int, list[str]]] = field(default_factory=list)  # (dimension, prime) of the closure

    @property
    def dimension(self) -> int:
        return max(d for d, _ in self.components)


class _Cells:
    def __init__(self, engine: Singular):
        self.s = engine
        self._ksw = _KSW(engine, ("y", "x"), tuple(PARAMETERS), "lp")  # for its emptiness test

    def nonempty(self, E: list[str], N: list[str]) -> bool:
        k = self._ksw
        return k.consistent([parse(e, k.par) for e in E], [parse(n, k.par) for n in N])

    def minus(self, cell: tuple[list[str], list[str]], Z: tuple[list[str], list[str]]) -> list[tuple[list[str], list[str]]]:
        E, N = cell
        Ez, Nz = Z
        if not self.nonempty(E + Ez, N + Nz):
            return [cell]
        out = [(E + Ez[:k], N + [e]) for k, e in enumerate(Ez)]
        out += [(E + Ez + [n], N + Nz[:k]) for k, n in enumerate(Nz)]
        return [c for c in out if self.nonempty(*c)]

    def components(self, cells: list[tuple[list[str], list[str]]]) -> list[tuple[int, list[str]]]:
        primes: dict[tuple[str, ...], int] = {}
        for E, N in cells:
            for P in self.s.components(E, N, PARAMETERS):
                primes[tuple(P)] = self.s.dimension(P, PARAMETERS)
        # Keep the primes of the union's closure: drop those inside another one.
        keys = list(primes)
        kept = [P for P in keys if not any(Q != P and all(self.s.in_ideal(list(Q), list(P), PARAMETERS)) for Q in keys)]
        return sorted(((primes[P], list(P)) for P in kept), key=lambda c: (-c[0], c[1]))


def zhou_wang_map(engine: Singular | None = None) -> list[Meeting]:
    """Every pair (our branch, Zhou–Wang branch) that meets, with its closure's components."""
    own = engine is None
    s = engine or Singular()
    try:
        cells = _Cells(s)
        out: list[Meeting] = []
        for br in cgs.branches():
            E, N = [to_text(e) for e in br.E], [to_text(n) for n in br.N]
            rest = [(E, N)]
            for j, (Ej, Nj) in sorted(PRINTED.items()):
                meet = (E + Ej, N + Nj)
                if cells.nonempty(*meet):
                    if COMPLEX_COUNT[j] != br.complex_count:
                        raise AssertionError(f"our {br.index} meets Zhou–Wang {j} with another complex count")
                    out.append(Meeting(br.index, j, cells.components([meet])))
                rest = [c for cell in rest for c in cells.minus(cell, (Ej, Nj))]
            if rest:
                j = _UNPRINTED.get(br.complex_count)
                if j is None:
                    raise AssertionError(f"points of our {br.index} lie in no Zhou–Wang branch")
                out.append(Meeting(br.index, j, cells.components(rest)))
        return sorted(out, key=lambda m: (m.theirs, m.ours))
    finally:
        if own:
            s.close()


def map_markdown(meetings: list[Meeting]) -> str:
    """The map as Markdown: per Zhou–Wang branch, the branches of ours it meets."""
    ours_zw = {br.index: br.zhou_wang for br in cgs.branches()}
    lines = [
        "# Our CGS branches against Zhou & Wang's 13",
        "",
        "Generated by `python -m p3p.derive zw-map` (`p3p.derive.zhou_wang_map`); do not edit.",
        "A row is a non-empty intersection of our branch (index, and the Zhou–Wang name it",
        "carries: the branch holding its generic point) with a Zhou–Wang branch; the last",
        "column lists the irreducible components of the intersection's closure (dimension:",
        "prime ideal in a, b, p, q, r). Zhou–Wang 1 and 3 are what remains of ours after",
        "their legible branches are removed, told apart by the complex count.",
        "",
        "| Zhou–Wang | ours (named) | complex | dim | components of the closure |",
        "| --- | --- | --- | --- | --- |",
    ]
    for m in meetings:
        comps = "; ".join(f"{d}: ⟨{', '.join(P)}⟩" for d, P in m.components)
        lines.append(f"| {m.theirs} | {m.ours} ({ours_zw[m.ours]}) | {COMPLEX_COUNT[m.theirs]} | {m.dimension} | {comps} |")
    return "\n".join(lines) + "\n"
