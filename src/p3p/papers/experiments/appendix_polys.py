"""Gao et al. 2003, Appendix A: the printed coefficients a₀ … a₄ and b₀ of TS₁ beside the
derived ones, term by term.

The printed text is the OCR's (implicit products written out, nothing else changed); the
derived coefficients are those of Res_y(p1, p2) in x, computed here exactly, and b₀ is the
factor that makes b₀y − b₁ vanish on the solutions (tests/test_gao_criteria.py checks that
identity). Each printed coefficient is compared with ±(derived) (a resultant's sign is a
convention); a difference is listed as the printed terms that are not derived and the
derived terms that are not printed, and classed: **one letter** (a term printed with one
variable dropped, added or swapped for another, the same coefficient: a slip of an
extraction as likely as of a typesetter, so *ambiguous*) or **misprint of the paper**
otherwise.
"""

from __future__ import annotations

import re

from flint import fmpq_mpoly_ctx

from p3p.exact.polytext import parse
from p3p.papers.claims import Claim

SOURCE = "Gao et al. 2003, Appendix A"
_CTX = fmpq_mpoly_ctx.get(("x", "y", "a", "b", "p", "q", "r"), "lex")
_PARAMS = fmpq_mpoly_ctx.get(("a", "b", "p", "q", "r"), "lex")

# As the OCR reads them (002_…, Appendix A), implicit products as printed.
PRINTED = {
    "a0": "-2b+b^2+a^2+1-br^2a+2ba-2a",
    "a1": "-2bqa-2a^2q+br^2qa-2q+2bq+4aq+pbr+brpa-b^2rp",
    "a2": "q^2+b^2r^2-bp^2-qpb+r^2p^2-br^2a+2-2b^2-abrpq+2a^2-4a-2q^2a+q^2a^2",
    "a3": "-b^2rp+brpa-2a^2q+qp^2b+2bqa+4aq+pbr-2bq-2q",
    "a4": "1-2a+2b+b^2-bp^2+a^2-2ba",
    "b0": "b(p^2a-p^2+bp^2+pqr-qarp+ar^2-r^2-br^2)^2",
}


def with_products(text: str) -> str:
    """'br^2a' → 'b*r^2*a': a '*' between a variable, a power or ')' and the next variable or '('."""
    text = re.sub(r"(?<=[a-z0-9)])(?=[a-z(])", "*", text)
    return text.replace("^*", "^")


def derived() -> dict:
    """a₀ … a₄ (Res_y(p1, p2) = Σ a_i x^(4−i)) and b₀, in Q[a, b, p, q, r]."""
    x, y, a, b, p, q, r = _CTX.gens()
    p1 = (1 - a) * y * y - a * x * x - p * y + a * r * x * y + 1
    p2 = (1 - b) * x * x - b * y * y - q * x + b * r * x * y + 1
    res = p1.resultant(p2, "y")
    out: dict = {f"a{i}": {} for i in range(5)}
    for exps, c in zip(res.monoms(), res.coeffs()):
        out[f"a{4 - exps[0]}"][tuple(int(e) for e in exps[2:])] = c
    polys = {k: _PARAMS.from_dict(v) for k, v in out.items()}
    A, B, P, Q, R = _PARAMS.gens()
    polys["b0"] = B * ((A + B - 1) * P * P - (A - 1) * P * Q * R + (A - B - 1) * R * R) ** 2
    return polys


def _terms(poly) -> dict:
    return {tuple(int(e) for e in m): c for m, c in zip(poly.monoms(), poly.coeffs())}


def _monomial(m) -> str:
    return "·".join(v + (f"^{e}" if e > 1 else "") for v, e in zip("abpqr", m) if e) or "1"


def compare(name: str) -> dict:
    """The printed coefficient beside ±(derived): the sign that fits best, the terms printed
    and not derived and those derived and not printed, and the class of the difference."""
    printed = parse(with_products(PRINTED[name]), _PARAMS)
    truth = derived()[name]
    sign = min((1, -1), key=lambda s: len(_terms(printed - s * truth)))
    extra = _terms(printed - sign * truth)
    only_printed = {m: c for m, c in _terms(printed).items() if _terms(sign * truth).get(m) != c}
    only_derived = {m: c for m, c in _terms(sign * truth).items() if _terms(printed).get(m) != c}
    out = {"sign": sign, "equal": not extra,
           "printed, not derived": [f"{c}·{_monomial(m)}" for m, c in only_printed.items()],
           "derived, not printed": [f"{c}·{_monomial(m)}" for m, c in only_derived.items()]}
    if extra:
        one_letter = len(only_printed) == len(only_derived) and all(
            any(c == d and sum(u != v for u, v in zip(m, n)) <= 2 for n, d in only_derived.items())
            for m, c in only_printed.items())
        out["class"] = ("ambiguous: each differing term differs from a derived one in one letter (dropped, added or "
                        "swapped, exponents kept), as an extraction or a typesetter slips" if one_letter else
                        "misprint of the paper")
    return out


def run() -> tuple[list[Claim], dict]:
    claims, detail = [], {}
    for name in PRINTED:
        ours = compare(name)
        claims.append(Claim(f"gao2003.appendix.{name}", SOURCE,
                            f"TS₁'s {name} as printed is the coefficient of Res_y(p1, p2) (up to the sign of the resultant)"
                            if name != "b0" else "TS₁'s b₀ as printed (y = b₁/b₀ on the main component)",
                            PRINTED[name], ours, ours["equal"], f"p3p reproduce --only gao2003.appendix.{name}"))
        detail[name] = ours
    return claims, detail
