"""Sub-families of P3P through the same CGS engine (evidence that derive/ is general).

``isosceles``: a = b (|BC| = |AC|, the isosceles layouts of Faugère et al. 2008 and Gao's
Sec. 3.4), parameters (a, p, q, r). ``equilateral``: a = b = 1, parameters (p, q, r).
"""

from __future__ import annotations

from p3p.derive.ksw import CGS, comprehensive_groebner_system
from p3p.exact.system import P1_TEXT, P2_TEXT

__all__ = ["FAMILIES", "family_system", "derive_family"]

FAMILIES = {
    "isosceles": ({"b": "a"}, ("a", "p", "q", "r"), ["a", "p^2+q^2+r^2-p*q*r-4"]),
    "equilateral": ({"a": "1", "b": "1"}, ("p", "q", "r"), ["p^2+q^2+r^2-p*q*r-4"]),
}


def family_system(name: str) -> list[str]:
    """p1 and p2 (text) with the family's substitutions made."""
    subs = FAMILIES[name][0]
    system = []
    for text in (P1_TEXT, P2_TEXT):
        for var, value in subs.items():
            text = text.replace(var, f"({value})")
        system.append(text)
    return system


def derive_family(name: str, engine=None) -> CGS:
    """A CGS of {p1, p2} restricted to the family ``name`` (lex y > x, non-coplanar)."""
    _, params, nonzero = FAMILIES[name]
    return comprehensive_groebner_system(family_system(name), ("y", "x"), params, N=nonzero, engine=engine)
