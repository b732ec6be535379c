"""The common refinement of our CGS and Zhou & Wang's: which of our branches meet which
of theirs, each meeting with the closure of its points.

Two comprehensive Gröbner systems of one ideal need not cut the parameter space alike (a
CGS is not unique), so the map between them is in general a relation: our branch i and
their branch j *meet* when the constructible set ``B_i ∩ Z_j`` has a point, and are
*equal* when B_i meets no other Z and ``Z_j \\ B_i`` is empty. (Ours is cut to their
partition, :mod:`p3p.derive.p3p_cgs`, so the map is the identity; this checks it.) Their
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

from p3p.derive.ksw import KSW
from p3p.derive.singular import Singular
from p3p.derive.zhou_wang_2016 import COMPLEX_COUNT, PRINTED
from p3p.exact import cgs
from p3p.exact.polytext import parse, to_text

__all__ = ["Meeting", "ZhouWangCells", "zhou_wang_map", "map_markdown"]

PARAMETERS = ["a", "b", "p", "q", "r"]
# Zhou–Wang branches whose E is corrupted in the text, by their complex count.
_UNPRINTED = {COMPLEX_COUNT[j]: j for j in COMPLEX_COUNT if j not in PRINTED}


@dataclass
class Meeting:
    ours: int  # our branch index
    theirs: int  # Zhou–Wang branch number
    components: list[tuple[int, list[str]]] = field(default_factory=list)  # (dimension, prime) of the closure
    # Whether the two sets are equal: ours meets no other branch of theirs, and (where their
    # conditions are printed) none of theirs lies outside ours; None for their 1 and 3, which
    # are known only as what remains.
    equal: bool | None = None

    @property
    def dimension(self) -> int:
        return max(d for d, _ in self.components)


class ZhouWangCells:
    """Constructible-set arithmetic against Zhou & Wang's branches (module docstring)."""

    def __init__(self, engine: Singular):
        self.s = engine
        self._ksw = KSW(engine, ("y", "x"), tuple(PARAMETERS), "lp")  # for its emptiness test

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


    def meetings(self, E: list[str], N: list[str], complex_count: int) -> list[tuple[int, list[tuple[list[str], list[str]]]]]:
        """Each Zhou–Wang branch j that ``V(E) \\ V(N)`` meets, with cells covering the meeting."""
        out = []
        rest = [(E, N)]
        for j, (Ej, Nj) in sorted(PRINTED.items()):
            meet = (E + Ej, N + Nj)
            if self.nonempty(*meet):
                if COMPLEX_COUNT[j] != complex_count:
                    raise AssertionError(f"V({E}) \\ V({N}) meets Zhou–Wang {j} with another complex count")
                out.append((j, [meet]))
            rest = [c for cell in rest for c in self.minus(cell, (Ej, Nj))]
        if rest:
            j = _UNPRINTED.get(complex_count)
            if j is None:
                raise AssertionError(f"points of V({E}) \\ V({N}) lie in no Zhou–Wang branch")
            out.append((j, rest))
        return out

    def parts(self, branch) -> list[int]:
        """The Zhou–Wang branches a :class:`p3p.derive.ksw.Branch` meets."""
        E, N = [to_text(e) for e in branch.E], [to_text(n) for n in branch.N]
        return [j for j, _ in self.meetings(E, N, branch.complex_count)]


def zhou_wang_map(engine: Singular | None = None) -> list[Meeting]:
    """Every pair (our branch, Zhou–Wang branch) that meets, with its closure's components."""
    own = engine is None
    s = engine or Singular()
    try:
        cells = ZhouWangCells(s)
        out: list[Meeting] = []
        for br in cgs.branches():
            E, N = [to_text(e) for e in br.E], [to_text(n) for n in br.N]
            meetings = cells.meetings(E, N, br.complex_count)
            for j, meet in meetings:
                equal = None if j not in PRINTED else len(meetings) == 1 and not cells.minus(PRINTED[j], (E, N))
                out.append(Meeting(br.index, j, cells.components(meet), equal))
        return sorted(out, key=lambda m: (m.theirs, m.ours))
    finally:
        if own:
            s.close()


def map_markdown(meetings: list[Meeting]) -> str:
    """The map as Markdown: per Zhou–Wang branch, the branches of ours it meets."""
    lines = [
        "# Our CGS branches against Zhou & Wang's 13",
        "",
        "Generated by `python -m p3p.derive zw-map` (`p3p.derive.zhou_wang_map`); do not edit.",
        "A row is a non-empty intersection of our branch with a Zhou–Wang branch; *equal*",
        "says the two sets are the same (ours meets no other branch of theirs and, where",
        "their conditions are printed, theirs has no point outside ours; their 1 and 3 are",
        "known only as what remains of ours after their legible branches are removed, told",
        "apart by the complex count). The last column lists the irreducible components of",
        "the intersection's closure (dimension: prime ideal in a, b, p, q, r).",
        "",
        "| Zhou–Wang | ours | complex | equal | dim | components of the closure |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for m in meetings:
        comps = "; ".join(f"{d}: ⟨{', '.join(P)}⟩" for d, P in m.components)
        equal = {True: "yes", False: "no", None: "remainder"}[m.equal]
        lines.append(f"| {m.theirs} | {m.ours} | {COMPLEX_COUNT[m.theirs]} | {equal} | {m.dimension} | {comps} |")
    return "\n".join(lines) + "\n"
