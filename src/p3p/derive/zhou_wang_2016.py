"""Zhou & Wang 2016's printed branch conditions, kept only to align our branches with theirs.

These are the constructible sets ``A_i = V(E_i) \\ V(N_i)`` as the paper prints them for the
branches whose conditions passed exact checks (docs/errata.md: 2, 4–6, 9–13; the
conditions, not the bases, of 7 and 8 are also legible). Nothing in the library reads them:
derive/ uses them to decide which of the paper's branches contains each of our own
(derived) branches, and, where a branch of ours meets two of theirs, which of their
non-zero conditions (``WALLS``) to cut it along; the map it writes is checked in tests.
Branches 1 and 3, whose E is corrupted in the text, are told apart from the rest by
elimination and their complex count (Theorem 4.1: 1 and 2).
"""

from __future__ import annotations

__all__ = ["PRINTED", "WALLS", "COMPLEX_COUNT"]

_COP = "(-p*q*r+p^2+q^2+r^2-4)"
_H1 = "(a*b*r^2-(a+b-1)^2)"
_H2 = "((a-1)*p*q*r-(a+b-1)*p^2-(a-b-1)*r^2)"

# branch: (E_i, factors of N_i) as printed (N_i is printed as one product).
PRINTED: dict[int, tuple[list[str], list[str]]] = {
    2: (["b-1", "a-3", "r^2-3", "q*r-3*p", "p*r-q", "3*p^2-q^2"], ["a", "b", "q", "-a*r^2+p^2+4*a-4", "q^2-3"]),
    4: (
        ["q", "p", _H1],
        ["a", "b", "r", "r^2-4", "a*r^2+b*r^2-4*a-4*b+4", "a^2-2*a*b+b^2-a-b", "a+b-1", "-a+b+1"],
    ),
    5: (["r", "a+b-1", "p^2-4*b"], ["b", "p", "q^2+4*b-4", "1-b", "b*q^2+4*b^2-4*b"]),
    6: (["r", "a+b-1"], ["b", "p", "p^2+q^2-4", "1-b", "b*p^2+b*q^2-p^2", "4*b-p^2"]),
    7: ([_H1], ["a", "b", _COP, "a*q*r^2-a*p*r+b*p*r-2*a*q-2*b*q-p*r+2*q", _H2]),
    8: ([], ["a", "b", _COP, _H1, _H2]),
    9: (["p", "a-b-1", "b*r^2+r^2-4*b"], ["b", "q^2+r^2-4", "b+1", "b*q^2+2*b*r^2+r^2-8*b"]),
    10: (["r", "p", "a+b-1"], ["b", "q", "q^2-4", "1-b"]),
    11: (["r", "p"], ["a", "b", "q^2-4", "a+b-1"]),
    12: (
        [
            _H1,
            _H2,
            "b*p^2*r+p*q*r^2-b*r^3-a*p*q-b*p*q-p^2*r-r^3+p*q+2*a*r+2*b*r-2*r",
            "b*p^3-a*p*q^2+p^2*q*r-b*p*r^2-p^3+p*q^2+a*q*r-b*q*r-p*r^2+2*a*p+2*b*p-q*r-2*p",
        ],
        ["a", "b", "p", "r", _COP, "a*q*r^2-a*p*r+b*p*r-2*a*q-2*b*q-p*r+2*q", "-p*q*r+a*r^2+b*r^2+r^2-4*a-4*b+4"],
    ),
    13: ([_H2], ["a", "b", "r", _H1, _COP]),
}

# Non-zero conditions printed for the branches whose E is corrupted (their N_1, N_3 are
# legible): with PRINTED's, every branch's walls, the candidates along which our branches
# are cut to Zhou & Wang's partition (p3p.derive.p3p_cgs; each cut is checked there).
WALLS: dict[int, list[str]] = {j: N for j, (_, N) in PRINTED.items()} | {
    1: ["a", "b", "q", _COP, "-p*q*r+a*r^2+q^2+r^2-4*a", "-p*q+r"],
    3: ["a", "b", "p", "r", _COP, "-b*p*q*r+b*p^2+b*q^2+a*r^2+b*r^2-p^2-4*a-4*b+4", "a*r^2-p^2-4*a+4"],
}

# Theorem 4.1: complex solutions (with multiplicity) per branch.
COMPLEX_COUNT = {1: 1, 2: 1, 3: 2, 4: 2, 5: 2, 6: 2, 7: 3, 8: 4, 9: 2, 10: 2, 11: 4, 12: 3, 13: 4}
