"""Gao et al. 2003's printed triangular sets (Appendix A), kept only to align our sets with theirs.

Each entry is what the OCR text of the paper prints for ``TS_k`` and ``T_k``, read as it
stands: ``parameters`` (the members of class ``p``, ``q``, ``r``, ``b`` or ``a``), ``x`` (the
member of class ``x``) and the factors of ``T_k`` (``I_0 … I_8``). Where a line is
unreadable the entry says so (``None``, with the reason in ``unreadable``). Nothing in the
library reads these: ``python -m p3p.derive gao-map`` tests them on exact points of our
own sets to decide which of the paper's components holds each of ours, and writes what
disagrees (docs/gao_map.md). ``I_0`` is taken with the corrected constant ``−4``
(docs/errata.md); the rest are as printed.
"""

from __future__ import annotations

__all__ = ["INITIALS", "PRINTED", "COMPONENT_OF_SET", "MAX_SOLUTIONS"]

# I_0 … I_8 as printed (I_0 corrected; I_6 printed "rp − 4pq + rq²": TS_3's leading
# coefficient r²p² − 4pqr + r²q² = r(rp² − 4pq + rq²) shows the exponent lost in the OCR,
# so both readings are kept and tested).
INITIALS: dict[str, str | None] = {
    "I0": "p^2+q^2+r^2-p*q*r-4",
    "I1": "-2*b+b^2+a^2+1-b*r^2*a+2*b*a-2*a",  # a_0
    "I2": "b*(p^2*a-p^2+b*p^2+p*q*r-q*a*r*p+a*r^2-r^2-b*r^2)^2",  # b_0
    "I3": "a*p*r+2*q*a-r*p*b+2*b*q-2*q-a*r^2*q+p*r",  # a_5 (an unbalanced parenthesis dropped)
    "I4": (
        "b*(-4*a*r^3+4*r^3+a*r^5-2*p^3*q+4*r*p^2-6*p*q*r^2-4*r*p^2*b-4*p^2*a*r+6*p*a*r^2*q"
        "+2*p^2*r*q^2+2*p^2*a*r^3+2*p^3*b*q+2*p^3*q*a+p^4*a*r+p^2*a*r^3*q^2-2*p^2*r*q^2*a"
        "-p^2*r*b*q^2-2*p^3*a*r^2*q-2*p*a*r^4*q+2*p*r^2*b*q)"
    ),  # b_2
    "I5": "r",
    "I6": "r*p^2-4*p*q+r*q^2",
    "I7": "p",
    "I8": "(p^2+q^2)*b-p^2",
}

_A3 = "(-4*p^2+4*p*q*r+r^2*p^2+r^2*q^2-r^3*p*q-4*q^2)"
_C10 = "(-p*q*r^3+r^4+r*p^3*q-4*r^2-p^2*q^2+4*r*p*q-p^4)"

# TS_k: parameter members, the class-x member, the factors of T_k, and what is unreadable.
PRINTED: dict[int, dict] = {
    1: {"parameters": [], "x": None, "T": ["I0", "I1", "I2"],
        "unreadable": "a_2 of the quartic is corrupted (docs/errata.md); the quartic is Res_y(p1, p2)"},
    2: {"parameters": ["a^2+(-2+2*b-b*r^2)*a-2*b+b^2+1"], "x": None, "T": ["I0", "I2", "I3", "I4"],
        "unreadable": "a_6 … a_8 are printed but b_3 is not checkable term by term; the cubic is compared by its roots"},
    3: {"parameters": [f"{_A3}*a+r^2*p^2-4*p*q*r+4*q^2", f"{_A3}*b+r^2*q^2+4*p^2-4*p*q*r"],
        "x": "(r^2*p^2-4*p*q*r+r^2*q^2)*x^2+(4*p^2*q-p^2*r^2*q)*x-4*p^2+r^2*p^2",
        "T": ["I0", "I2", "I4", "I5", "I6", "I7"], "unreadable": None},
    4: {"parameters": ["a+b-1", "r"], "x": "(p^2*b+q^2*b-p^2)*x^2+(-4*b*q+p^2*q)*x+4*b-p^2",
        "T": ["I0", "I2", "I4", "I6", "I7", "I8"], "unreadable": None},
    5: {"parameters": ["(p^2+q^2)*a-q^2", "(p^2+q^2)*b-p^2", "r"], "x": "q*x-1",
        "T": ["I0", "I2", "I4", "I6", "I7"], "unreadable": None},
    6: {"parameters": ["(p^4-2*p^2*q^2+q^4)*a-p^2*q^2-q^4", "(p^4-2*p^2*q^2+q^4)*b-p^2*q^2-p^4", "(p^2+q^2)*r-4*p*q"],
        "x": "q*x-1", "T": ["I0", "I2", "I4", "I5", "I7"], "unreadable": None},
    7: {"parameters": None, "x": "(p^2*q-2*p*r)*x-p^2+r^2", "T": ["I0", "I2", "I3"],
        "unreadable": "only one parameter member (class b) is printed; the class-a member is lost"},
    8: {"parameters": None,
        "x": None, "T": ["I0", "I2", "I3"],
        "unreadable": "no parameter member is printed and the quadratic in x is garbled (an unbalanced parenthesis)"},
    9: {"parameters": ["p", "r"], "x": "(-1+a+b)*x^2+(-q*a+q)*x-1+a-b", "T": ["I0", "I1"], "unreadable": None},
    10: {"parameters": [f"{_C10}*a+p^2*q^2-4*r*p*q+4*r^2",
                        f"{_C10}*b+p^4+r^4+2*r^2*p^2+p^2*r^2*q^2-2*r*p^3*q-2*p*q*r^3"],
         "x": "(2*p*r-p^2*q)*x-r^2+p^2", "T": ["I0", "I1"], "unreadable": None},
    11: {"parameters": [f"{_C10}*a+p^2*q^2-4*r*p*q+4*r^2",
                        f"{_C10}*b+p^4+r^4+2*r^2*p^2+p^2*r^2*q^2-2*r*p^3*q-2*p*q*r^3"],
         "x": "r*x-p", "T": ["I0", "I1"], "unreadable": "the quadratic in y is cut off in the text"},
}

# C_i = Zero(TS_i / T_i) for i ≤ 9; C_10 = Zero(TS_10 / T_10) ∪ Zero(TS_11 / T_11).
COMPONENT_OF_SET = {k: min(k, 10) for k in range(1, 12)}

# Table 1: the maximal number of solutions of each component C_1 … C_10.
MAX_SOLUTIONS = {1: 4, 2: 3, 3: 2, 4: 2, 5: 1, 6: 1, 7: 1, 8: 2, 9: 4, 10: 3}
