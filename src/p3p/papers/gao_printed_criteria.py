"""The counting criteria of Gao et al. 2003 (Theorems 3–6 and condition (13)) as printed, as data.

Each :class:`Statement` carries its id (``gao2003.thm5.3.2`` …, the paper's numbering; the
OCR prints Theorem 3's part-1 items as "2.1, 2.2", here 1.1 and 1.2), the number of physical
solutions it asserts, the condition as the paper prints it, how that text is read, and a
predicate evaluating the condition exactly at a parameter point. The predicates read the
printed formulas; what they need that the text only names is derived here, never guessed:

* ``D_i`` (Theorems 4–6, (13)): the Sylvester–Habicht principal coefficients of
  ``(f, f′)``, taken as Yang's discriminant sequence (p3p.exact.sequences.gdl; for the
  cubic of TS₂ the paper's D₆, D₇, D₈ are its D₁, D₂, D₃, so that "D₈ > 0 iff three real
  roots" holds as the paper says).
* ``C_f^{(n,j)}(h > 0)``: the paper defines it in words ("the conditions that make f(x)
  having j real solutions such that h > 0", f having n) and prints the formulas in an
  Appendix B that is not in the text (a URL); it is evaluated by that definition, exactly:
  ``V_f(h > 0) = j`` over the distinct real roots.
* ``b₁`` (TS₁): derived, ``b₁ = N(x)·C(x)`` with ``N = (1−a−b)x² + (a−1)qx + 1−a+b`` and
  ``C = (r⁴f(x) − r⁴f(p/r))/(rx − p)``, so that ``b₀y − b₁`` with ``b₀ = b·[(a+b−1)p² −
  (a−1)pqr + (a−b−1)r²]²`` vanishes on the solutions (checked in tests/test_gao_criteria.py);
  a condition evaluating b₁ at a point that is not a root of f needs this polynomial, not
  only the sign of y.
* ``g`` (TS₂) and the conditions at roots of f: the sign of y at that root.
* Theorem 6: ``H₁ = D₃x + D̄₃`` is ``D₃·(x − α)`` with α the double root, ``Q₁ = f/H₁²``
  (the constant c of ``f = cQ₁H₁²`` taken as 1), ``D_{Q₁} = resultant(Q₁, Q₁′)`` as printed;
  for ``D₃ = 0`` ``H₁ = D₂·gcd(f, f′)`` (monic gcd), ``D_{H₁} = resultant(H₁, H₁′)``.

Each theorem's statements are checked only where its hypothesis holds (``HYPOTHESES``):
its component, and the standing assumptions of its section (Sections 3.2 and 3.3 assume
that no root of f is shared with x or with the sign of y, and treat that case apart).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable

from flint import fmpq, fmpq_poly

from p3p.exact import gao
from p3p.exact.sequences import card_signs, gdl, tarski_query
from p3p.exact.system import Params

__all__ = ["Statement", "printed_criteria", "HYPOTHESES", "quantities", "gao_b1"]

_X = fmpq_poly([0, 1])
_ONE = fmpq_poly([1])


@dataclass(frozen=True)
class Statement:
    id: str
    group: str  # the theorem part it belongs to (its statements are checked for completeness together)
    count: int  # the number of physical solutions it asserts
    printed: str  # the condition as printed
    reading: str  # how the text is read ("" where it is used verbatim)
    holds: Callable[[dict], bool] | None  # on the quantities of its theorem at a point
    replaces: str | None = None  # for a corrected statement: the id of the printed one
    empty: str = ""  # where its conditions contradict each other: the proof (checked by empty_region_holds)


def _sgn(v) -> int:
    return (v > 0) - (v < 0)


def _v(f: fmpq_poly, h: fmpq_poly | None = None) -> int:
    """Distinct real roots of f (with h > 0)."""
    if f.degree() < 1:
        return 0
    if h is None:
        return tarski_query(f, _ONE)
    return card_signs(f, [(h, 1)])


def parity_empty(n: int, combo: tuple[int, int, int]) -> str:
    """The proof that the sign pattern (j_x, j_g, j_xg) of n distinct real roots, none a root of
    x or g, is impossible, or "" where it is possible: with N₊₊, N₊₋, N₋₊, N₋₋ the roots by
    the signs of (x, g), j_x + j_g + j_xg − n = 2N₊₊ (formula (7)) is even, and each N ≥ 0."""
    jx, jg, jxg = combo
    npp = jx + jg + jxg - n
    if npp % 2:
        return f"formula (7): j_x + j_g + j_xg − n = {jx}+{jg}+{jxg}−{n} = {npp} is odd, but it is 2·V(x>0, g>0)"
    npp //= 2
    if min(npp, jx - npp, jg - npp, jxg - npp, n - jx - jg + npp) < 0:
        return f"formula (7): (j_x, j_g, j_xg) = {combo} with n = {n} gives a negative number of roots in a sign class"
    return ""


def _root_of_linear(lin: fmpq_poly) -> fmpq:
    c = lin.coeffs()
    return -fmpq(c[0]) / fmpq(c[1])


def _set_polys(index: int, pt):
    ts = gao.sets()[index - 1]
    f, g, _ = gao.specialize(ts, pt)
    return f, g


# ---------------------------------------------------------------- Theorem 3 (TS₉: p = r = 0)

def _thm3(pt) -> dict:
    a, b, _, q, _ = pt
    return {
        "a": a, "b": b, "q": q,
        "D13": q * q * (a - 1) ** 2 - 4 * (a + b - 1) * (a - b - 1),
        "d1": q * q * a * (a - 1) - 2 * (a - b + 1) * (a + b - 1),
        "d2": q * q * a - (a - b + 1) ** 2,
        "d3": q * q * a * (a - 1) ** 2 - (a + b - 1) * (b - 3 * a * b - 1 - 2 * a + 3 * a * a),
    }


def _s3(cid, count, printed, holds, reading="", empty=""):
    part = cid.split(".")[0]
    return Statement(f"gao2003.thm3.{cid}", f"gao2003.thm3.{part}", count, "[p = r = 0, " + printed + "]", reading, holds,
                     empty=empty)


THM3_1_2_EMPTY = (
    "with u = q²a, a + b < 1 (so 0 < a < 1): Δ1 > 0 iff u < U1 = 2(a−b+1)(1−a−b)/(1−a), Δ2 < 0 iff u < U2 = (a−b+1)², "
    "Δ3 > 0 iff u > L = (1−a−b)(1+2a−3a²−b+3ab)/(1−a)²; (1−a)²(L − U1) = −(1−a−b)·((1−a)² − b(1+a)) and "
    "(1−a)²(L − U2) = −a(a−b−1)·((1−a)² − b(1+a)) with −a(a−b−1) > 0: where L < U1, L > U2, so u < min(U1, U2) ≤ L "
    "contradicts u > L (the two identities checked exactly)")


def thm3_1_2_identities() -> bool:
    """The identities of THM3_1_2_EMPTY, checked exactly in Q[a, b, q] on Theorem 3's own Δ₁, Δ₂, Δ₃."""
    from flint import fmpq_mpoly_ctx

    a, b, q = fmpq_mpoly_ctx.get(("a", "b", "q"), "lex").gens()
    Q, u = _thm3((a, b, 0, q, 0)), q * q * a
    minus_e = 1 + 2 * a - 3 * a * a - b + 3 * a * b
    w = (1 - a) ** 2 - b * (1 + a)
    lu1 = (1 - a - b) * minus_e - 2 * (a - b + 1) * (1 - a - b) * (1 - a)  # (1−a)²(L − U1)
    lu2 = (1 - a - b) * minus_e - (a - b + 1) ** 2 * (1 - a) ** 2  # (1−a)²(L − U2)
    linear_in_u = (Q["d1"] == u * (a - 1) + 2 * (a - b + 1) * (1 - a - b) and Q["d2"] == u - (a - b + 1) ** 2
                   and Q["d3"] == u * (1 - a) ** 2 - (1 - a - b) * minus_e)
    return linear_in_u and lu1 == -(1 - a - b) * w and lu2 == -a * (a - b - 1) * w


def _theorem_3() -> list[Statement]:
    s = _sgn
    return [
        _s3("1.1", 2, "a+b−1 > 0, q > 0, D13 > 0, Δ1 < 0, Δ2 < 0, Δ3 < 0",
            lambda Q: s(Q["a"] + Q["b"] - 1) > 0 and Q["q"] > 0 and Q["D13"] > 0 and Q["d1"] < 0 and Q["d2"] < 0 and Q["d3"] < 0,
            "printed as item 2.1 of part 1"),
        _s3("1.2", 2, "a+b−1 < 0, q > 0, D13 > 0, Δ1 > 0, Δ2 < 0, Δ3 > 0",
            lambda Q: Q["a"] + Q["b"] - 1 < 0 and Q["q"] > 0 and Q["D13"] > 0 and Q["d1"] > 0 and Q["d2"] < 0 and Q["d3"] > 0,
            "printed as item 2.2 of part 1", THM3_1_2_EMPTY),
        _s3("2.1", 1, "a = 1, q + b − 2 < 0", lambda Q: Q["a"] == 1 and Q["q"] + Q["b"] - 2 < 0),
        _s3("2.2", 1, "a − b + 1 = 0, q ≠ 0", lambda Q: Q["a"] - Q["b"] + 1 == 0 and Q["q"] != 0),
        _s3("2.3", 1, "a − b − 1 = 0, q > 0, q²a < 4", lambda Q: Q["a"] - Q["b"] - 1 == 0 and Q["q"] > 0 and Q["q"] ** 2 * Q["a"] < 4),
        _s3("2.4", 1, "a+b−1 > 0, D13 = 0, Δ1 < 0", lambda Q: Q["a"] + Q["b"] - 1 > 0 and Q["D13"] == 0 and Q["d1"] < 0),
        _s3("2.5", 1, "a+b−1 < 0, D13 = 0, Δ1 > 0", lambda Q: Q["a"] + Q["b"] - 1 < 0 and Q["D13"] == 0 and Q["d1"] > 0),
        _s3("2.6", 1, "a+b−1 > 0, Δ2 = 0, Δ1 < 0", lambda Q: Q["a"] + Q["b"] - 1 > 0 and Q["d2"] == 0 and Q["d1"] < 0),
        _s3("2.7", 1, "a+b−1 < 0, Δ2 = 0, Δ1 > 0", lambda Q: Q["a"] + Q["b"] - 1 < 0 and Q["d2"] == 0 and Q["d1"] > 0),
        _s3("2.8", 1, "q = 0, (a+b−1)(a−b−1) < 0, (a+b−1)(a−b+1) > 0",
            lambda Q: Q["q"] == 0 and (Q["a"] + Q["b"] - 1) * (Q["a"] - Q["b"] - 1) < 0 and (Q["a"] + Q["b"] - 1) * (Q["a"] - Q["b"] + 1) > 0),
        _s3("2.9", 1, "q > 0, a−b−1 > 0, D13 > 0, Δ1 < 0, Δ2 > 0, Δ3 ≠ 0",
            lambda Q: Q["q"] > 0 and Q["a"] - Q["b"] - 1 > 0 and Q["D13"] > 0 and Q["d1"] < 0 and Q["d2"] > 0 and Q["d3"] != 0),
        _s3("2.10", 1, "q > 0, a−b−1 > 0, D13 > 0, Δ1 > 0, Δ2 < 0, Δ3 ≠ 0",
            lambda Q: Q["q"] > 0 and Q["a"] - Q["b"] - 1 > 0 and Q["D13"] > 0 and Q["d1"] > 0 and Q["d2"] < 0 and Q["d3"] != 0),
        _s3("2.11", 1, "q > 0, a+b−1 > 0, D13 > 0, Δ1 < 0, Δ2 < 0, Δ3 ≠ 0",
            lambda Q: Q["q"] > 0 and Q["a"] + Q["b"] - 1 > 0 and Q["D13"] > 0 and Q["d1"] < 0 and Q["d2"] < 0 and Q["d3"] != 0),
        _s3("2.12", 1, "q > 0, a+b−1 > 0, D13 > 0, Δ1 > 0, Δ2 < 0, Δ3 ≠ 0",
            lambda Q: Q["q"] > 0 and Q["a"] + Q["b"] - 1 > 0 and Q["D13"] > 0 and Q["d1"] > 0 and Q["d2"] < 0 and Q["d3"] != 0),
    ]


# ---------------------------------------------------------------- Theorem 4 (TS₂: the cubic)

def _sign_of_y(g: dict[int, fmpq_poly]) -> fmpq_poly:
    """A polynomial with the sign of y at every root of f (g = c(x) y + h₀(x))."""
    return -g[0] * g[1]


def _thm4(pt) -> dict:
    f, g = _set_polys(8, pt)  # our set 8 is the paper's TS₂
    G = _sign_of_y(g)
    D = gdl(f, _ONE) if f.degree() == 3 else [1, 0, 0, 0]
    out = {"D6": D[1], "D7": D[2], "D8": D[3], "V": _v(f), "x": _v(f, _X), "g": _v(f, G), "xg": _v(f, _X * G)}
    if f.degree() == 3 and D[3] == 0 and D[2] != 0:
        h = f.gcd(f.derivative())  # H₃ = h₃₀x + h₃₁: the double root
        alpha = _root_of_linear(h)
        beta = _root_of_linear(f / (h * h))  # Q₂ = q₂₀x + q₂₁: the simple root
        out.update(alpha=alpha, beta=beta, g_alpha=G(alpha), g_beta=G(beta))
    if f.degree() == 3 and D[3] == 0 and D[2] == 0:
        c = f.coeffs()  # H₄ = 3a₅x + a₆: the triple root −a₆/(3a₅) (printed −a₂/(3a₁))
        out.update(triple=-fmpq(c[2]) / (3 * fmpq(c[3])), a_ratio=fmpq(c[2]) / fmpq(c[3]))
        out["g_triple"] = G(out["triple"])
    return out


def _c3(j_x, j_g, j_xg):
    return lambda Q: Q["D8"] > 0 and Q["V"] == 3 and (Q["x"], Q["g"], Q["xg"]) == (j_x, j_g, j_xg)


def _theorem_4() -> list[Statement]:
    C = "C_f2^(3,{})(x>0), C_f2^(3,{})(g>0), C_f2^(3,{})(xg>0)"
    out = [Statement("gao2003.thm4.1", "gao2003.thm4.1", 3, "[D8 > 0, " + C.format(3, 3, 3) + "]", "", _c3(3, 3, 3))]
    for k, combo in enumerate([(3, 2, 2), (2, 3, 2), (2, 2, 2)], 1):
        out.append(Statement(f"gao2003.thm4.2.{k}", "gao2003.thm4.2", 2, "[D8 > 0, " + C.format(*combo) + "]", "", _c3(*combo),
                             empty=parity_empty(3, combo)))
    out.append(Statement(
        "gao2003.thm4.2.4", "gao2003.thm4.2", 2,
        "[D8 = 0, D7 ≠ 0, h31/h30 < 0, g(−h31/h30) > 0, q21/q20 < 0, g(−q21/q20) > 0]",
        "H₃ = h₃₀x + h₃₁ is the double root's factor, Q₂ = q₂₀x + q₂₁ the simple root's (f₂ = cQ₂H₃²)",
        lambda Q: "alpha" in Q and Q["alpha"] > 0 and Q["g_alpha"] > 0 and Q["beta"] > 0 and Q["g_beta"] > 0))
    out.append(Statement("gao2003.thm4.3.1", "gao2003.thm4.3", 1, "[D8 = 0, D7 ≠ 0, q21/q20 < 0, g(−q21/q20) > 0]", "as 2.4",
                         lambda Q: "alpha" in Q and Q["beta"] > 0 and Q["g_beta"] > 0))
    out.append(Statement("gao2003.thm4.3.2", "gao2003.thm4.3", 1, "[D8 = 0, D7 ≠ 0, h31/h30 < 0, g(−h31/h30) > 0]", "as 2.4",
                         lambda Q: "alpha" in Q and Q["alpha"] > 0 and Q["g_alpha"] > 0))
    out.append(Statement("gao2003.thm4.3.3", "gao2003.thm4.3", 1, "[D8 = 0, D7 = 0, D6 ≠ 0, a2/a1 < 0, g(−a2/(3a1)) > 0]",
                         "a₁, a₂ are the two leading coefficients of f₂ (the text's H₄ = 3a₅x + a₆)",
                         lambda Q: "triple" in Q and Q["D6"] != 0 and Q["a_ratio"] < 0 and Q["g_triple"] > 0))
    out.append(Statement("gao2003.thm4.3.4", "gao2003.thm4.3", 1, "[D8 < 0, " + C.format(1, 1, 1).replace("(3,", "(1,") + "]", "",
                         lambda Q: Q["D8"] < 0 and (Q["x"], Q["g"], Q["xg"]) == (1, 1, 1)))
    for k, combo in enumerate([(3, 1, 1), (2, 2, 1), (2, 1, 2), (1, 3, 1), (1, 2, 2), (1, 1, 3)], 5):
        out.append(Statement(f"gao2003.thm4.3.{k}", "gao2003.thm4.3", 1, "[D8 > 0, " + C.format(*combo) + "]", "", _c3(*combo),
                             empty=parity_empty(3, combo)))
    return out


# ---------------------------------------------------------------- TS₁: Theorems 5, 6 and (13)

def gao_b1(pt, f: fmpq_poly) -> fmpq_poly:
    """The paper's b₁ = N(x)·C(x) at a point (module docstring)."""
    a, b, p, q, r = pt
    N = fmpq_poly([1 - a + b, (a - 1) * q, 1 - a - b])
    cs = [fmpq(c) for c in f.coeffs()] + [fmpq(0)] * (5 - len(f.coeffs()))
    r4f = fmpq_poly([c * r ** 4 for c in cs])
    F = sum(cs[i] * p ** i * r ** (4 - i) for i in range(5))
    C, rem = divmod(r4f - F, fmpq_poly([-p, r]))
    assert rem == 0
    return N * C


def _thm56(pt) -> dict:
    f, _ = _set_polys(9, pt)  # our set 9 is the paper's TS₁
    b1 = gao_b1(pt, f)
    D = gdl(f, _ONE)
    out = {"f": f, "b1": b1, "D1": D[1], "D2": D[2], "D3": D[3], "D4": D[4],
           "V": _v(f), "x": _v(f, _X), "b": _v(f, b1), "xb": _v(f, _X * b1)}
    if D[4] == 0 and D[3] != 0:
        alpha = _root_of_linear(f.gcd(f.derivative()))
        H1 = fmpq_poly([-D[3] * alpha, D[3]])
        Q1 = f / (H1 * H1)
        qc = [fmpq(c) for c in Q1.coeffs()]
        out.update(alpha=alpha, b1_alpha=b1(alpha), Q1=Q1, q10=qc[2], q11=qc[1],
                   DQ1=_res(Q1, Q1.derivative()), Q1_disc=qc[1] ** 2 - 4 * qc[2] * qc[0],
                   Q_physical=card_signs(Q1, [(_X, 1), (b1, 1)]),
                   VQ=_v(Q1), Qx=_v(Q1, _X), Qb=_v(Q1, b1), Qxb=_v(Q1, _X * b1))
        out["b1_q"] = b1(-qc[1] / qc[2])
    if D[4] == 0 and D[3] == 0 and D[2] != 0:
        g = f.gcd(f.derivative())
        g = g / fmpq(g.coeffs()[-1])
        H1 = g * D[2]
        hc = [fmpq(c) for c in H1.coeffs()]
        out.update(H1=H1, DH1=_res(H1, H1.derivative()), VH=_v(H1), Hx=_v(H1, _X), Hb=_v(H1, b1), Hxb=_v(H1, _X * b1),
                   h_ratio=hc[1] / hc[2], b1_h=b1(-hc[1] / hc[2]), H1_disc=hc[1] ** 2 - 4 * hc[2] * hc[0])
        if out["DH1"] == 0:  # H₁ = D₂(x − α)²: f₁ = c(x − α)³(x − β), a triple root α and a simple root β
            alpha = -hc[1] / (2 * hc[2])
            beta = _root_of_linear(f / fmpq_poly([-alpha, 1]) ** 3)
            out.update(triple=alpha, b1_triple=b1(alpha), simple=beta, b1_simple=b1(beta))
    if D[4] == 0 and D[3] == 0 and D[2] == 0:
        c = [fmpq(v) for v in f.coeffs()]
        out.update(a1_over_a0=c[3] / c[4], b1_a=b1(-c[3] / c[4]), b1_quad=b1(-c[3] / (4 * c[4])))
    return out


def _res(u: fmpq_poly, v: fmpq_poly) -> fmpq:
    """resultant(u, v) of a quadratic u and a linear v: lc(v)² · u(root of v)."""
    cv = [fmpq(c) for c in v.coeffs()]
    return cv[1] ** 2 * u(-cv[0] / cv[1])


def _c4(Q) -> bool:
    return Q["D2"] > 0 and Q["D3"] > 0 and Q["D4"] > 0


def _c2(Q) -> bool:  # (13) as printed
    D2, D3, D4 = Q["D2"], Q["D3"], Q["D4"]
    return (D2 > 0 and D3 > 0 and D4 < 0) or (D2 != 0 and D3 < 0 and D4 < 0) or (D2 <= 0 and D3 > 0 and D4 > 0) or (
        D2 > 0 and D3 == 0 and D4 > 0)


def _t5(n, combo):
    cn = _c4 if n == 4 else _c2
    return lambda Q: Q["D4"] != 0 and cn(Q) and (Q["x"], Q["b"], Q["xb"]) == combo


def _theorem_5() -> list[Statement]:
    C = "C_f1^({n},{})(x>0), C_f1^({n},{})(b1>0), C_f1^({n},{})(xb1>0), C_f1^({n})"
    parts = {
        1: (4, [(4, (4, 4, 4))]),
        2: (3, [(4, (4, 3, 3)), (4, (3, 4, 3)), (4, (3, 3, 3))]),
        3: (2, [(2, (2, 2, 2)), (4, (4, 2, 2)), (4, (3, 3, 2)), (4, (3, 2, 3)), (4, (2, 4, 2)), (4, (2, 3, 3)), (4, (2, 2, 4))]),
        4: (1, [(2, (2, 1, 1)), (2, (1, 2, 1)), (2, (1, 1, 2)), (4, (4, 1, 1)), (4, (3, 2, 1)), (4, (3, 1, 2)), (4, (2, 3, 1)),
                (4, (2, 2, 2)), (4, (2, 1, 3)), (4, (1, 4, 1)), (4, (1, 3, 2)), (4, (1, 2, 3)), (4, (1, 1, 4))]),
    }
    out = []
    for part, (count, items) in parts.items():
        for k, (n, combo) in enumerate(items, 1):
            cid = f"gao2003.thm5.{part}" + (f".{k}" if len(items) > 1 else "")
            text = "[" + C.format(*combo, n=n) + "]"
            out.append(Statement(cid, f"gao2003.thm5.{part}", count, text,
                                 "C^(2) is condition (13) as printed" if n == 2 else "", _t5(n, combo), empty=parity_empty(n, combo)))
    return out


_DQ1_EMPTY = (
    "D4 = 0 and D3 ≠ 0 say that gcd(f1, f1′) has degree exactly 1 (the subresultant theorem), f1 = c·Q1·(x − α)²: D_Q1 = resultant(Q1, Q1′) = −q10·disc(Q1) = 0 would make Q1 = q10(x − γ)², and (x − α)(x − γ) "
    "(γ ≠ α) or (x − α)² (γ = α) would divide gcd(f1, f1′), of degree 2: D3 ≠ 0 and D_Q1 = 0 exclude each other")


_DH1_EMPTY = (
    "H1 = D2·h with h = gcd(f1, f1′) monic: D_H1 = resultant(H1, H1′) = −D2³·disc(h); C_H1^(2,·) asks for two distinct real "
    "roots of H1 (disc(h) > 0), and then f1 = c·h² has two distinct real roots, so D2 > 0 by the revised sign list "
    "[D1, D2, 0, 0] (D1 = 4·a0² > 0): D_H1 < 0 wherever the rest holds")


def _theorem_6() -> list[Statement]:
    def q1(jx, jb, jxb):
        return lambda Q: "Q1" in Q and Q["DQ1"] > 0 and (Q["Qx"], Q["Qb"], Q["Qxb"]) == (jx, jb, jxb)

    def h1(jx, jb, jxb):
        return lambda Q: "H1" in Q and Q["DH1"] > 0 and (Q["Hx"], Q["Hb"], Q["Hxb"]) == (jx, jb, jxb)

    def dbl(Q):  # D3 ≠ 0, D̄3/D3 < 0, b1(−D̄3/D3) > 0: the double root α is physical
        return "alpha" in Q and Q["alpha"] > 0 and Q["b1_alpha"] > 0

    qread = "Q₁ = f/H₁², H₁ = D₃(x − α); D_Q1 = resultant(Q₁, Q₁′) as printed"
    hread = "H₁ = D₂·gcd(f, f′); D_H1 = resultant(H₁, H₁′); the printed C_H2(xb1) read as C_H1(xb1)"
    S = Statement
    return [
        S("gao2003.thm6.1", "gao2003.thm6.1", 3,
          "[D3 ≠ 0, −D̄3/D3 > 0, b1(−D̄3/D3) > 0, D_Q1 > 0, C_Q1^(2,2)(x>0), C_Q1^(2,2)(b1>0), C_Q1^(2,2)(xb1>0)]", qread,
          lambda Q: dbl(Q) and q1(2, 2, 2)(Q)),
        S("gao2003.thm6.2.1", "gao2003.thm6.2", 2, "[D3 ≠ 0, D_Q1 = 0, q11/q10 < 0, b1(−q11/q10), D̄3/D3 < 0, b1(−D̄3/D3)]",
          qread + "; the two b₁ conditions have lost their '> 0' in the text and are read with it",
          lambda Q: "Q1" in Q and Q["DQ1"] == 0 and Q["q11"] / Q["q10"] < 0 and Q["b1_q"] > 0 and dbl(Q), empty=_DQ1_EMPTY),
        S("gao2003.thm6.2.2", "gao2003.thm6.2", 2, "[D3 ≠ 0, D_Q1 > 0, C_Q1^(2,2)(x>0), C_Q1^(2,2)(b1>0), C_Q1^(2,2)(xb1>0)]", qread,
          q1(2, 2, 2)),
        S("gao2003.thm6.2.3", "gao2003.thm6.2", 2, "[D3 = 0, D2 ≠ 0, D_H1 > 0, C_H1^(2,2)(x>0), C_H1^(2,2)(b1>0), C_H2^(2,2)(xb1>0)]",
          hread, h1(2, 2, 2), empty=_DH1_EMPTY),
        S("gao2003.thm6.2.4", "gao2003.thm6.2", 2,
          "[D3 ≠ 0, D_Q1 > 0, D̄3/D3 < 0, b1(−D̄3/D3) > 0, C_Q1^(2,2)(x>0), C_Q1^(2,1)(b1>0), C_Q1^(2,1)(xb1>0)]", qread,
          lambda Q: dbl(Q) and q1(2, 1, 1)(Q)),
        S("gao2003.thm6.2.5", "gao2003.thm6.2", 2,
          "[D3 ≠ 0, D_Q1 > 0, D̄3/D3 < 0, b1(−D̄3/D3) > 0, C_Q1^(2,1)(x>0), C_Q1^(2,1)(b1>0), C_Q1^(2,1)(xb1>0)]", qread,
          lambda Q: dbl(Q) and q1(1, 1, 1)(Q), empty=parity_empty(2, (1, 1, 1))),
        S("gao2003.thm6.2.6", "gao2003.thm6.2", 2,
          "[D3 ≠ 0, D_Q1 > 0, D̄3/D3 < 0, b1(−D̄3/D3) > 0, C_Q1^(2,1)(x>0), C_Q1^(2,1)(b1>0), C_Q1^(2,2)(xb1>0)]", qread,
          lambda Q: dbl(Q) and q1(1, 1, 2)(Q)),
        S("gao2003.thm6.3.1", "gao2003.thm6.3", 1, "[D3 ≠ 0, D̄3/D3 < 0, b1(−D̄3/D3) > 0]", "", dbl),
        S("gao2003.thm6.3.2", "gao2003.thm6.3", 1, "[D3 ≠ 0, D_Q1 = 0, −q11/q10 > 0, b1(−q11/q10) > 0]", qread,
          lambda Q: "Q1" in Q and Q["DQ1"] == 0 and -Q["q11"] / Q["q10"] > 0 and Q["b1_q"] > 0, empty=_DQ1_EMPTY),
        S("gao2003.thm6.3.3", "gao2003.thm6.3", 1, "[D3 = 0, D2 = 0, D1 ≠ 0, a1/a0 < 0, b1(−a1/a0) > 0]",
          "a₀, a₁ are the two leading coefficients of f₁; b₁ is evaluated at −a₁/a₀ as printed",
          lambda Q: "a1_over_a0" in Q and Q["D1"] != 0 and Q["a1_over_a0"] < 0 and Q["b1_a"] > 0),
        S("gao2003.thm6.3.4", "gao2003.thm6.3", 1, "[D3 = 0, D2 ≠ 0, D_H2 = 0, D̄2/D2 < 0, b1(−D̄2/D2) > 0]",
          hread + "; D_H2 read as D_H1, D̄₂ the coefficient of x in H₁",
          lambda Q: "H1" in Q and Q["DH1"] == 0 and Q["h_ratio"] < 0 and Q["b1_h"] > 0),
        S("gao2003.thm6.3.5", "gao2003.thm6.3", 1, "[D3 ≠ 0, D_Q1 > 0, C_Q1^(2,2)(x>0), C_Q1^(2,1)(b1>0), C_Q1^(2,1)(xb1>0)]", qread,
          q1(2, 1, 1)),
        S("gao2003.thm6.3.6", "gao2003.thm6.3", 1, "[D3 ≠ 0, D_Q1 > 0, C_Q1^(2,1)(x>0), C_Q1^(2,2)(b1>0), C_Q1^(2,1)(xb1>0)]", qread,
          q1(1, 2, 1)),
        S("gao2003.thm6.3.7", "gao2003.thm6.3", 1, "[D3 ≠ 0, D_Q1 > 0, C_Q1^(2,1)(x>0), C_Q1^(2,1)(b1>0), C_Q1^(2,2)(xb1>0)]", qread,
          q1(1, 1, 2)),
        S("gao2003.thm6.3.8", "gao2003.thm6.3", 1, "[D3 = 0, D2 ≠ 0, D_H1 > 0, C_H1^(2,2)(x>0), C_H1^(2,1)(b1>0), C_H2^(2,1)(xb1>0)]",
          hread, h1(2, 1, 1), empty=_DH1_EMPTY),
        S("gao2003.thm6.3.9", "gao2003.thm6.3", 1, "[D3 = 0, D2 ≠ 0, D_H1 > 0, C_H1^(2,1)(x>0), C_H1^(2,2)(b1>0), C_H2^(2,1)(xb1>0)]",
          hread, h1(1, 2, 1), empty=_DH1_EMPTY),
        S("gao2003.thm6.3.10", "gao2003.thm6.3", 1, "[D3 = 0, D2 ≠ 0, D_H1 > 0, C_H1^(2,1)(x>0), C_H1^(2,1)(b1>0), C_H2^(2,2)(xb1>0)]",
          hread, h1(1, 1, 2), empty=_DH1_EMPTY),
    ]


def _eq13() -> list[Statement]:
    # Not a count of solutions but of real roots: "V_f1 = 2 iff (13)"; checked on V.
    return [Statement("gao2003.eq13", "gao2003.eq13", 2,
                      "V_f1 = 2 iff [D2 > 0, D3 > 0, D4 < 0] or [D2 ≠ 0, D3 < 0, D4 < 0] or [D2 ≤ 0, D3 > 0, D4 > 0] or "
                      "[D2 > 0, D3 = 0, D4 > 0]", "the count checked is V_f1, the number of distinct real roots of f₁",
                      lambda Q: Q["D4"] != 0 and _c2(Q))]


# The theorem each group belongs to: where its hypothesis holds, and the quantities it reads.
HYPOTHESES: dict[str, tuple[str, Callable]] = {
    "thm3": ("p = r = 0 and a + b ≠ 1 (the component C₉)", _thm3),
    "thm4": ("the component C₂ (a₀ = 0), Resultant(f₂, g, x) ≠ 0, f₂(0) ≠ 0", _thm4),
    "thm5": ("the main component C₁ with D₄ ≠ 0, Resultant(f₁, b₁, x) ≠ 0, f₁(0) ≠ 0", _thm56),
    "thm6": ("the main component C₁ with D₄ = 0, Resultant(f₁, b₁, x) ≠ 0, f₁(0) ≠ 0", _thm56),
    "eq13": ("the main component C₁ with D₄ ≠ 0", _thm56),
}


def in_hypothesis(theorem: str, params: Any) -> bool:
    """Whether ``params`` lies where ``theorem``'s statements claim anything."""
    pt = Params.of(params).as_tuple() if not isinstance(params, tuple) else params
    comp = gao.component_of(Params.unchecked(*pt))
    if comp is None:
        return False
    if theorem == "thm3":
        return comp.component == 9
    if theorem == "thm4":  # Section 3.2 assumes Resultant(f₂, g, x) ≠ 0 (and x = 0 is no root)
        if comp.component != 2:
            return False
        f, g = _set_polys(8, pt)
        return f.gcd(_X * _sign_of_y(g)).degree() < 1
    if comp.component != 1:
        return False
    f, _ = _set_polys(9, pt)
    disc_zero = f.gcd(f.derivative()).degree() > 0
    if theorem == "eq13":
        return not disc_zero
    # Section 3.3 assumes Resultant(f₁, b₁, x) ≠ 0 and Resultant(f₁, x, x) ≠ 0 throughout.
    if f.gcd(_X * gao_b1(pt, f)).degree() > 0:
        return False
    return disc_zero if theorem == "thm6" else not disc_zero


def quantities(theorem: str, params: Any) -> dict:
    pt = Params.of(params).as_tuple() if not isinstance(params, tuple) else params
    return HYPOTHESES[theorem][1](pt)


def _corrections() -> list[Statement]:
    """Our corrections of the statements the checks find wrong or that leave a gap, each
    checked like the printed ones (in the printed one's group, in its place)."""
    S = Statement

    def q1_disc(jx, jb, jxb):  # D_Q1 read as the discriminant of Q₁ (two distinct real roots)
        return lambda Q: "Q1" in Q and Q["Q1_disc"] > 0 and (Q["Qx"], Q["Qb"], Q["Qxb"]) == (jx, jb, jxb)

    def h1_disc(jx, jb, jxb):  # D_H1 read as the discriminant of H₁ (two distinct real roots)
        return lambda Q: "H1" in Q and Q["H1_disc"] > 0 and (Q["Hx"], Q["Hb"], Q["Hxb"]) == (jx, jb, jxb)

    dbl = lambda Q: "alpha" in Q and Q["alpha"] > 0 and Q["b1_alpha"] > 0  # noqa: E731
    return [
        S("gao2003.thm3.2.2.corrected", "gao2003.thm3.2", 1, "[p = r = 0, a − b + 1 = 0, q < 0]",
          "q ≠ 0 → q < 0: with b = a + 1, y² = −qx/2 at the positive root", lambda Q: Q["a"] - Q["b"] + 1 == 0 and Q["q"] < 0,
          "gao2003.thm3.2.2"),
        S("gao2003.thm4.2.3.corrected", "gao2003.thm4.2", 2, "[D8 > 0, C_f2^(3,2)(x>0), C_f2^(3,2)(g>0), C_f2^(3,3)(xg>0)]",
          "the printed (2, 2, 2) gives (2+2+2−3)/2 = 3/2 in formula (7); (2, 2, 3) is the missing case", _c3(2, 2, 3),
          "gao2003.thm4.2.3"),
        S("gao2003.thm4.3.1.corrected", "gao2003.thm4.3", 1,
          "[D8 = 0, D7 ≠ 0, q21/q20 < 0, g(−q21/q20) > 0, not (h31/h30 < 0 and g(−h31/h30) > 0)]",
          "the double root must not be physical too", lambda Q: "alpha" in Q and Q["beta"] > 0 and Q["g_beta"] > 0
          and not (Q["alpha"] > 0 and Q["g_alpha"] > 0), "gao2003.thm4.3.1"),
        S("gao2003.thm4.3.2.corrected", "gao2003.thm4.3", 1,
          "[D8 = 0, D7 ≠ 0, h31/h30 < 0, g(−h31/h30) > 0, not (q21/q20 < 0 and g(−q21/q20) > 0)]",
          "the simple root must not be physical too", lambda Q: "alpha" in Q and Q["alpha"] > 0 and Q["g_alpha"] > 0
          and not (Q["beta"] > 0 and Q["g_beta"] > 0), "gao2003.thm4.3.2"),
        S("gao2003.thm6.2.3.corrected", "gao2003.thm6.2", 2,
          "[D3 = 0, D2 ≠ 0, disc(H1) > 0, C_H1^(2,2)(x>0), C_H1^(2,2)(b1>0), C_H1^(2,2)(xb1>0)]",
          "D_H1 = resultant(H1, H1′) = −D2³·disc(H1/D2) is negative wherever H1 has two real roots: read as disc(H1) > 0",
          h1_disc(2, 2, 2), "gao2003.thm6.2.3"),
    ] + [
        S(f"gao2003.thm6.3.{k}.corrected", "gao2003.thm6.3", 1,
          f"[D3 = 0, D2 ≠ 0, disc(H1) > 0, C_H1^(2,{jx})(x>0), C_H1^(2,{jb})(b1>0), C_H1^(2,{jxb})(xb1>0)]",
          "D_H1 read as disc(H1), as in thm6.2.3", h1_disc(jx, jb, jxb), f"gao2003.thm6.3.{k}")
        for k, (jx, jb, jxb) in ((8, (2, 1, 1)), (9, (1, 2, 1)), (10, (1, 1, 2)))
    ] + [
        S("gao2003.thm6.3.3.corrected", "gao2003.thm6.3", 1, "[D3 = 0, D2 = 0, D1 ≠ 0, a1/a0 < 0, b1(−a1/(4a0)) > 0]",
          "f₁ = c·H₂⁴ with H₂ = 4a0·x + a1, as the paper itself writes before Theorem 6: the quadruple root is −a1/(4a0), "
          "not −a1/a0", lambda Q: "a1_over_a0" in Q and Q["D1"] != 0 and Q["a1_over_a0"] < 0 and Q["b1_quad"] > 0,
          "gao2003.thm6.3.3"),
        S("gao2003.thm6.3.4.corrected", "gao2003.thm6.3", 1,
          "[D3 = 0, D2 ≠ 0, D_H1 = 0, −D̄2/(2D2) > 0, b1(−D̄2/(2D2)) > 0, not (β > 0 and b1(β) > 0)]",
          "H₁ = D₂(x − α)² where D_H1 = 0, so the triple root is α = −D̄2/(2D2), not −D̄2/D2; β, the simple root of f₁, must "
          "not be physical too", lambda Q: "triple" in Q and Q["triple"] > 0 and Q["b1_triple"] > 0
          and not (Q["simple"] > 0 and Q["b1_simple"] > 0), "gao2003.thm6.3.4"),
        S("gao2003.eq13.corrected", "gao2003.eq13", 2, "V_f1 = 2 iff D4 < 0", "D4 > 0 gives 0 or 4 real roots, never 2",
          lambda Q: Q["D4"] < 0, "gao2003.eq13"),
        S("gao2003.thm5.2.3.corrected", "gao2003.thm5.2", 3, "[C_f1^(4,3)(x>0), C_f1^(4,3)(b1>0), C_f1^(4,4)(xb1>0), C_f1^(4)]",
          "the printed (3, 3, 3) gives (3+3+3−4)/2 = 5/2 in formula (7); (3, 3, 4) is the missing case", _t5(4, (3, 3, 4)),
          "gao2003.thm5.2.3"),
        S("gao2003.thm6.1.corrected", "gao2003.thm6.1", 3,
          "[D3 ≠ 0, −D̄3/D3 > 0, b1(−D̄3/D3) > 0, disc(Q1) > 0, C_Q1^(2,2)(x>0), C_Q1^(2,2)(b1>0), C_Q1^(2,2)(xb1>0)]",
          "D_Q1 = resultant(Q1, Q1′) = −q10·disc(Q1) has the sign of the discriminant only where q10 < 0",
          lambda Q: dbl(Q) and q1_disc(2, 2, 2)(Q), "gao2003.thm6.1"),
        S("gao2003.thm6.2.2.corrected", "gao2003.thm6.2", 2,
          "[D3 ≠ 0, disc(Q1) > 0, C_Q1^(2,2)(x>0), C_Q1^(2,2)(b1>0), C_Q1^(2,2)(xb1>0), not (−D̄3/D3 > 0 and b1(−D̄3/D3) > 0)]",
          "the double root must not be physical too; D_Q1 as in thm6.1", lambda Q: q1_disc(2, 2, 2)(Q) and not dbl(Q),
          "gao2003.thm6.2.2"),
        S("gao2003.thm6.3.1.corrected", "gao2003.thm6.3", 1,
          "[D3 ≠ 0, D̄3/D3 < 0, b1(−D̄3/D3) > 0, no root of Q1 physical]",
          "Q₁'s roots may be physical too", lambda Q: dbl(Q) and Q["Q_physical"] == 0, "gao2003.thm6.3.1"),
    ] + [
        S(f"gao2003.thm6.2.{k}.corrected", "gao2003.thm6.2", 2,
          f"[D3 ≠ 0, disc(Q1) > 0, D̄3/D3 < 0, b1(−D̄3/D3) > 0, C_Q1^(2,{jx})(x>0), C_Q1^(2,{jb})(b1>0), C_Q1^(2,{jxb})(xb1>0)]",
          "D_Q1 as in thm6.1" + ("; the printed (1, 1, 1) gives 1/2 a root of Q₁ in formula (7): (1, 2, 1) is the missing case"
                                 if k == 5 else ""),
          lambda Q, c=(jx, jb, jxb): dbl(Q) and q1_disc(*c)(Q), f"gao2003.thm6.2.{k}")
        for k, (jx, jb, jxb) in ((4, (2, 1, 1)), (5, (1, 2, 1)), (6, (1, 1, 2)))
    ] + [
        S(f"gao2003.thm6.3.{k}.corrected", "gao2003.thm6.3", 1,
          f"[D3 ≠ 0, disc(Q1) > 0, C_Q1^(2,{jx})(x>0), C_Q1^(2,{jb})(b1>0), C_Q1^(2,{jxb})(xb1>0), "
          "not (−D̄3/D3 > 0 and b1(−D̄3/D3) > 0)]", "the double root must not be physical too; D_Q1 as in thm6.1",
          lambda Q, c=(jx, jb, jxb): q1_disc(*c)(Q) and not dbl(Q), f"gao2003.thm6.3.{k}")
        for k, (jx, jb, jxb) in ((5, (2, 1, 1)), (6, (1, 2, 1)), (7, (1, 1, 2)))
    ]


def _section_3_4() -> list[Statement]:
    # Their predicates live with the slice a = b = 1, q = r (p3p.papers.experiments.fig2 and
    # gao_section_3_4, which check them on that slice); here they are listed as printed.
    return [
        Statement("gao2003.eq16.one", "gao2003.eq16", 1, "q > 0 and ((1/2)p = (4+q²)/4 or p < 1)",
                  "read p = (4+q²)/4 (the only reading consistent with the neighbour statement)", None),
        Statement("gao2003.eq16.two", "gao2003.eq16", 2, "q > 0 and (4+q²)/4 > p > 1", "", None),
        Statement("gao2003.eq17", "gao2003.eq17", 2, "q > 1 and p > 3 − 4/q² (otherwise no positive solution)",
                  "the second member of (17) is y = qx − 1 (printed y − qx − 1)", None),
        Statement("gao2003.sec3.4.one", "gao2003.sec3.4", 4, "2 > q > 1, (4+q²)/4 > p > 1, p > 3 − 4/q²", "", None),
        Statement("gao2003.sec3.4.two", "gao2003.sec3.4", 3,
                  "[1 < q < √2, 3 − 4/q² < p ≤ 1] or [1 < q < 2, p = (4+q²)/4]", "", None),
        Statement("gao2003.sec3.4.three", "gao2003.sec3.4", 2,
                  "[0 < q ≤ 1, 1 < p < (4+q²)/4] or [1 < q < 2, (4+q²)/4 < p < 2] or [√2 < q < 2, 1 < p ≤ 3 − 4/q², p > q² − 2]",
                  "", None),
        Statement("gao2003.sec3.4.four", "gao2003.sec3.4", 1,
                  "[−√3 < q < 1 or √2 ≤ q < √3, q² − 2 < p < 1] or [1 < q < √2, q² − 2 < p ≤ 3 − 4/q²] or "
                  "[0 < q ≤ 1 or √2 ≤ q < √3, p = 1] or [0 < q ≤ 1, p = (4+q²)/4]", "", None),
    ]


@lru_cache(maxsize=1)
def printed_criteria() -> tuple[Statement, ...]:
    """Every numbered statement of Theorems 3–6, condition (13) and Section 3.4, in the paper's
    order, then our corrections (``replaces`` names the printed statement each replaces).

    Section 3.4's (the slice a = b = 1, q = r) carry no predicate here (``holds`` is None):
    :mod:`p3p.papers.experiments.gao_section_3_4` checks them on that slice.
    """
    return tuple(_theorem_3() + _theorem_4() + _eq13() + _theorem_5() + _theorem_6() + _corrections() + _section_3_4())
