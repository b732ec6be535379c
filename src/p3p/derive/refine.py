"""Refining a comprehensive Gröbner system towards a reference partition: cuts and merges.

KSW's tree (:mod:`p3p.derive.ksw`) is a correct CGS, but its branches are shaped by the
order in which factors appeared, not by where the bases differ. Two exact steps move it
onto a reference partition (for P3P, Zhou & Wang's 13 branches; :mod:`p3p.derive.p3p_cgs`):
:func:`cut_branches` splits a branch along a wall of the reference, and
:func:`merge_branches` joins branches that one verified basis serves. Both only use the
general engine; which walls and labels to use is the caller's (P3P-specific) choice.
"""

from __future__ import annotations

import itertools

from flint import fmpq_mpoly

from p3p.derive.ksw import CGS, KSW, Branch, normalized, show, sort_key
from p3p.derive.singular import Singular
from p3p.exact.polytext import parse, to_text

__all__ = ["cut_branches", "merge_branches"]


def cut_branches(cgs: CGS, engine: Singular, parts, walls) -> CGS:
    """Cut branches along walls until each lies in a single part of a reference partition.

    ``parts(branch)``: the parts of a reference partition of the parameter set (another
    CGS's branches, say) that the branch meets; ``walls(branch)``: polynomials (text) whose
    zero sets may separate them. A branch B that meets more than one part is cut along the
    first irreducible factor h of a wall that vanishes on part of B but not all of it, into
    ``V(E_B) \\ V(N_B ∪ {h})`` and ``V(E_B + h) \\ V(N_B)`` (its E the closure of its points);
    both keep B's basis (a basis that specialises well on B does so on each subset), and the
    pieces are cut again until every one meets a single part. A branch no wall separates
    raises: the reference partition is then not reachable this way.
    """
    k = KSW(engine, cgs.variables, cgs.parameters, "lp")
    out: list[Branch] = []
    work = list(reversed(cgs.branches))
    while work:
        br = work.pop()
        if len(parts(br)) <= 1:
            out.append(br)
            continue
        cut = next(
            (
                h
                for w in walls(br)
                for h in k.factors(parse(w, k.par))
                if all(h != n for n in br.N) and k.consistent(br.E + [h], br.N) and k.consistent(br.E, br.N + [h])
            ),
            None,
        )
        if cut is None:
            raise AssertionError(f"branch E={show(br.E)} meets parts {parts(br)} and no wall separates them")
        inside = k.closure(br.E + [cut], br.N)
        work.append(Branch(inside, br.N, br.G, br.leading_monomials, br.complex_count))
        work.append(Branch(br.E, br.N + [cut], br.G, br.leading_monomials, br.complex_count))
    cgs.branches = out
    return cgs


def merge_branches(cgs: CGS, engine: Singular, system: list[str], label=None) -> CGS:
    """Merge two branches into one when one basis serves both and their union is V(E) \\ V(N).

    KSW's tree separates sets because a factor appeared higher up in the tree (a point of
    ``q = 0`` inside ``r = 0, a + b = 1``, say), not always because the bases differ. Two
    branches A, B with the same leading monomials merge into ``M = V(E) \\ V(N')`` with
    ``E`` the ideal of ``V(E_A) ∪ V(E_B)`` and ``N'`` factors of ``N_A ∪ N_B`` (or of their
    normal forms modulo E, finer walls on V(E)) that vanish on neither, when (all exact
    Gröbner computations):
    * ``M = A ∪ B``: A and B lie in M, and ``V(E_A + h) \\ V(N')`` lies in B for every factor h of
      N_A left out of N' (and symmetrically);
    * a basis G (A's or B's) lies in ``⟨F ∪ E_A⟩`` and in ``⟨F ∪ E_B⟩`` and its leading
      coefficients vanish nowhere on M: then at each point of M, ``σ(G) ⊂ σ⟨F⟩`` has as many
      standard monomials as ``σ⟨F⟩`` has solutions, so σ(G) is a Gröbner basis of it
      (failing A's and B's bases, a basis of the union's own KSW node is tried).
    ``label(branch)``, if given, restricts merges to branches with equal labels (P3P uses
    the Zhou–Wang branch containing each, after :func:`cut_branches`, so that the merged
    system has their partition); merged branches keep the label.
    """
    k = KSW(engine, cgs.variables, cgs.parameters, "lp")
    U = list(cgs.parameters)
    XU = list(cgs.variables + cgs.parameters)
    text = lambda ps: [to_text(p) for p in ps]  # noqa: E731

    def union_ideal(A: Branch, B: Branch) -> list[fmpq_mpoly]:
        if not A.E or not B.E:
            return []
        return sorted((normalized(parse(t, k.par)) for t in engine.intersection(text(A.E), text(B.E), U)), key=sort_key)

    def vanishes_on(n: fmpq_mpoly, E: list[fmpq_mpoly]) -> bool:
        return bool(E) and engine.in_ideal([to_text(n)], text(E), U)[0]

    def inside(X: list[fmpq_mpoly], keep: list[fmpq_mpoly], B: Branch) -> bool:
        """Whether V(X) \\ V(keep) lies in branch B."""
        if B.E and not all(engine.in_ideal(text(B.E), text(X), U)):
            return False
        return not any(k.consistent(X + [n], keep) for n in B.N)

    def is_union(A: Branch, B: Branch, keep: list[fmpq_mpoly]) -> bool:
        """Whether V(E_A ∩ E_B) \\ V(keep) is exactly A ∪ B."""
        for X, Y in ((A, B), (B, A)):
            if any(k.consistent(X.E + [n], X.N) for n in keep):
                return False  # part of X is not in M
            for h in X.N:
                if any(h == o for o in keep):
                    continue
                extra = k.closure(X.E + [h], keep)
                if extra is not None and not inside(extra, keep, Y):
                    return False  # M has points outside A and B
        return True

    def try_merge(A: Branch, B: Branch) -> Branch | None:
        if A.leading_monomials != B.leading_monomials:
            return None
        E = union_ideal(A, B)
        # Candidate non-zero conditions: the factors of N_A and N_B that vanish on neither
        # variety, or those of only one of them (natural when one variety holds the other).
        # On V(E) a condition n != 0 reads NF(n) != 0, whose factors can be finer walls than
        # n's own (on p = q = 0, a*p*q + ... - a^2*r + ... + r is -r*(a-b-1)*(a-b+1)).
        def restricted(N: list[fmpq_mpoly]) -> list[fmpq_mpoly]:
            out: list[fmpq_mpoly] = []
            for t in engine.reduce(text(N), text(E), U) if E and N else []:
                if t != "0":
                    out += [h for h in k.factors(parse(t, k.par)) if all(h != o for o in out)]
            return out

        rA, rB = restricted(A.N), restricted(B.N)
        candidates = []
        for pool in (A.N + B.N, A.N, B.N, A.N + rA, B.N + rB, A.N + B.N + rA + rB):
            keep = []
            for n in pool:
                if all(n != o for o in keep) and not vanishes_on(n, A.E) and not vanishes_on(n, B.E):
                    keep.append(n)
            if all(keep != c for c in candidates):
                candidates.append(keep)
        keep = next((c for c in candidates if is_union(A, B, c)), None)
        if keep is None:
            return None
        def lc_nonzero_on_m(g) -> bool:
            return not any(k.consistent(X.E + [h], keep) for h in k.factors(k.split_x(k.to_full(g))[1]) for X in (A, B))

        for G in (A.G, B.G):
            members = text(G)
            if not all(engine.in_ideal(members, system + text(A.E), XU)) or not all(engine.in_ideal(members, system + text(B.E), XU)):
                continue
            if all(lc_nonzero_on_m(g) for g in G):
                return Branch(E, keep, G, A.leading_monomials, A.complex_count)
        # A basis of the union itself: from the reduced basis of F ∪ E (E the union's ideal),
        # per leading monomial the simplest member whose leading coefficient vanishes nowhere
        # on M (KSW's theorem at the node E).
        full = k.groebner_full([k.to_full(parse(f, k.full)) for f in system] + [k.to_full(e) for e in E])
        by_lm: dict[tuple[int, ...], list] = {}
        for g in full:
            if any(any(e for e in m[: len(cgs.variables)]) for m in g.monoms()):
                by_lm.setdefault(k.split_x(g)[0], []).append(g)
        G = []
        for lm in A.leading_monomials:
            pick = next((g for g in sorted(by_lm.get(tuple(lm), []), key=sort_key) if lc_nonzero_on_m(g)), None)
            if pick is None:
                return None
            G.append(normalized(pick))
        return Branch(E, keep, G, A.leading_monomials, A.complex_count)

    branches = list(cgs.branches)
    labels = [label(b) if label else None for b in branches]
    merged = True
    while merged:
        merged = False
        # Larger varieties (fewer generators) absorb smaller ones first.
        order = sorted(range(len(branches)), key=lambda i: (len(branches[i].E), i))
        for i, j in itertools.permutations(order, 2):
            if labels[i] != labels[j] or order.index(i) > order.index(j):
                continue
            new = try_merge(branches[i], branches[j])
            if new is not None:
                branches[i] = new
                del branches[j], labels[j]
                merged = True
                break
    cgs.branches = branches
    return cgs
