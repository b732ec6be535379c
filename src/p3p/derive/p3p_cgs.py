"""The comprehensive Gröbner system of the P3P equations, derived and written as data.

``derive_cgs()`` runs :mod:`p3p.derive.ksw` on ``{p1, p2}`` (:mod:`p3p.exact.system`) with
unknowns ``y ≻ x`` in lex order (Zhou & Wang 2016, Sec. 4) over the parameter set
``S = {a·b·(p²+q²+r²−pqr−4) ≠ 0}`` (each branch's E the closure of its own points, so
the tree's branches are irreducible), cuts each branch that meets two of Zhou & Wang's
along one of their printed non-zero conditions (:func:`p3p.derive.refine.cut_branches`;
:mod:`p3p.derive.zhou_wang_2016`), merges the pieces inside each of theirs where one
verified basis serves the union (:func:`p3p.derive.refine.merge_branches`), checks that the
result is their 13 branches one-to-one, and adds, per irreducible component, a recipe for
drawing rational points. The paper decides only *which* CGS (a CGS is not unique): every
condition and basis written is computed here and checked (tests/test_cgs.py).
``write_cgs()`` stores the result as ``p3p_cgs.json``, the file :mod:`p3p.exact.cgs` reads.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

from p3p.derive.ksw import comprehensive_groebner_system, sampling_recipe
from p3p.derive.refine import cut_branches, merge_branches
from p3p.derive.singular import Singular
from p3p.derive.zhou_wang_2016 import COMPLEX_COUNT, PRINTED, WALLS
from p3p.derive.zhou_wang_map import ZhouWangCells
from p3p.exact.polytext import to_text
from p3p.exact.system import P1_TEXT, P2_TEXT

__all__ = ["UNKNOWNS", "PARAMETERS", "NONZERO", "derive_cgs", "write_cgs", "FILENAME"]

UNKNOWNS = ("y", "x")
PARAMETERS = ("a", "b", "p", "q", "r")
NONZERO = ["a", "b", "p^2+q^2+r^2-p*q*r-4"]
FILENAME = "p3p_cgs.json"


def zhou_wang_index(E: list[str], N: list[str], complex_count: int, s: Singular) -> int:
    """The Zhou–Wang branch containing the generic point of every component of V(E) \\ V(N)."""
    found = set()
    for P in s.components(E, N, list(PARAMETERS)):
        hits = [
            i
            for i, (Ei, Ni) in PRINTED.items()
            if all(s.in_ideal(Ei, P, list(PARAMETERS))) and not any(s.in_ideal(Ni, P, list(PARAMETERS)))
        ]
        if len(hits) > 1:
            raise AssertionError(f"Zhou–Wang branches {hits} overlap at the generic point of {P}")
        if hits:
            found.add(hits[0])
        else:  # only branches 1 and 3 are not in PRINTED; Theorem 4.1 tells them apart
            found.add({1: 1, 2: 3}.get(complex_count, 0))
    if len(found) != 1 or 0 in found:
        raise AssertionError(f"branch E={E} has no single Zhou–Wang branch: {found}")
    (index,) = found
    if COMPLEX_COUNT[index] != complex_count:
        raise AssertionError(f"branch E={E}: complex count {complex_count}, Theorem 4.1 says {COMPLEX_COUNT[index]}")
    return index


def derive_cgs(engine: Singular | None = None) -> tuple[dict, dict]:
    """The P3P CGS as JSON-ready data, and run statistics (wall time, Gröbner calls)."""
    own = engine is None
    s = engine or Singular()
    try:
        start = time.perf_counter()
        cgs = comprehensive_groebner_system([P1_TEXT, P2_TEXT], UNKNOWNS, PARAMETERS, N=NONZERO, engine=s)
        ksw_seconds = time.perf_counter() - start
        def label(br) -> int:
            return zhou_wang_index([to_text(e) for e in br.E], [to_text(n) for n in br.N], br.complex_count, s)

        tree_branches = len(cgs.branches)
        # Zhou & Wang's partition: cut where a branch meets two of theirs (along a non-zero
        # condition of the one holding its generic point), then merge within each of theirs.
        cells = ZhouWangCells(s)
        cut_branches(cgs, s, cells.parts, lambda br: WALLS[label(br)])
        cut_pieces = len(cgs.branches)
        parts = {id(br): cells.parts(br) for br in cgs.branches}
        merge_branches(cgs, s, [P1_TEXT, P2_TEXT], lambda br: parts[id(br)][0])
        names = [cells.parts(br) for br in cgs.branches]
        if sorted(names) != [[j] for j in sorted(COMPLEX_COUNT)]:
            raise AssertionError(f"the merged branches are not Zhou–Wang's 13 one-to-one: {names}")
        # Numbered as theirs: our branch k is their branch k.
        cgs.branches = [br for _, br in sorted(zip(names, cgs.branches), key=lambda t: t[0])]
        branches = []
        for k, br in enumerate(cgs.branches, 1):
            E = [to_text(e) for e in br.E]
            N = [to_text(n) for n in br.N]
            branches.append(
                {
                    "index": k,
                    "zhou_wang": k,
                    "complex_count": br.complex_count,
                    "E": E,
                    "N": N,
                    "G": [to_text(g) for g in br.G],
                    "leading_monomials": [list(m) for m in br.leading_monomials],
                    "samples": _recipes(E, N, s),
                }
            )
        empty = []
        for eb in cgs.empty:
            E, N = [to_text(e) for e in eb.E], [to_text(n) for n in eb.N]
            empty.append(
                {
                    "E": E,
                    "N": N,
                    "nonzero_any": [to_text(g) for g in eb.nonzero_any],
                    "samples": _recipes(E, N, s) if E else [],
                }
            )
        data = {
            "system": [P1_TEXT, P2_TEXT],
            "unknowns": list(UNKNOWNS),
            "parameters": list(PARAMETERS),
            "order": "lex y > x on the unknowns, blocked above degrevlex a > b > p > q > r",
            "nonzero": NONZERO,
            "branches": branches,
            "empty": empty,
        }
        stats = {
            "seconds": time.perf_counter() - start,
            "ksw_seconds": ksw_seconds,
            "groebner_calls": cgs.groebner_calls,
            "tree_branches": tree_branches,
            "cut_pieces": cut_pieces,
            "singular_requests": s.requests,
            "tree": cgs.tree,
        }
        return data, stats
    finally:
        if own:
            s.close()


def _recipes(E: list[str], N: list[str], s: Singular) -> list[dict]:
    """A sampling recipe for each irreducible component of V(E) \\ V(N)."""
    from p3p.exact.polytext import parse
    from flint import fmpq_mpoly_ctx

    par = fmpq_mpoly_ctx.get(PARAMETERS, "degrevlex")
    return [sampling_recipe([parse(t, par) for t in P], PARAMETERS, s) for P in s.components(E, N, list(PARAMETERS))]


def write_cgs(data: dict, out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / FILENAME
    path.write_text(json.dumps(data, indent=1, sort_keys=False) + "\n")
    return path
