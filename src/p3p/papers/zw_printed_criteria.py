"""Zhou & Wang 2016, Section 5: the printed counting statements, as data.

Each :class:`Statement` is one alternative of a printed list (or one printed condition),
with the count or property it asserts, the condition as printed, how the text is read, and
a predicate on the quantities of its domain at a point (``p3p.papers.experiments.zw_criteria``
draws the points and judges). Nothing here is transcribed from the paper's polynomials: the
quantities are derived, each where it is computed:

* Branch 11 (``p = r = 0``): ``b·p1 + (1−a)·p2 = −f₁₁(x)`` and ``p2 = g̃₁₁(x) − b y²`` with
  ``f₁₁ = (a+b−1)x² + (1−a)qx + a−b−1`` and ``g̃₁₁ = (1−b)x² − qx + 1`` (checked in
  tests/test_zw_criteria.py), so a root x of f₁₁ is physical iff ``x > 0`` and ``g̃₁₁(x) > 0``.
* Branches 7 and 8: f and g̃ from our comprehensive Gröbner system (``p3p.exact.cgs``), whose
  basis there is ``{f(x), c·y + h₀(x)}`` with c constant: g̃ = −c·h₀ has the sign of y.
* Branch 12: ``x₁ = p/r``, ``x₂`` the other root of our f₁₂, ``y₃`` from h₁₂(x₂, y) = 0,
  ``g̃₁₂(y) = r²·g₁₂(p/r, y)`` and its sequences (the paper's D₁, D₂, F₁, F₂) computed by
  ``p3p.exact.sequences.gdl``.

``C_f^{(n,j)}(h > 0)`` is read as the paper's Proposition 3.7 uses it: ``Card_R(f) = n`` and
``Card_R(f, h > 0) = j``. A case of Corollaries 5.1, 5.6 and 5.9 is encoded as printed,
``(count, Card, (n, j) for x, (n, j) for g̃, (n, j) for x·g̃)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, Optional

__all__ = ["Statement", "Case", "Row", "statements", "CASES", "ROWS"]


@dataclass(frozen=True)
class Statement:
    id: str
    group: str  # the list it belongs to: its completeness is judged with the group
    domain: str  # where it is judged (a key of zw_criteria.DOMAINS)
    asserts: str  # what it asserts where it holds
    printed: str
    reading: str
    holds: Callable[[dict], bool]
    truth: Callable[[dict], bool]  # the asserted property, evaluated exactly
    replaces: Optional[str] = None  # a correction: the printed id it replaces
    empty: str = ""  # why its region is empty (a proof), where it is
    proof: str = ""  # why it is sound, where a proof exists beside the sample


@dataclass(frozen=True)
class Case:
    """One printed case of Corollary 5.1, 5.6 or 5.9."""

    id: str
    count: int
    card: int
    x: tuple[int, int]
    g: tuple[int, int]
    xg: tuple[int, int]
    note: str = ""
    group: str = ""


@dataclass(frozen=True)
class Row:
    """One printed assertion of Corollary 5.2, 5.7 or 5.10: ``Card_R(f) = n`` (``j`` None) or
    ``C_f^{(n,j)}(g > 0)``, iff one of ``alternatives`` (each a dict on l1, v1, l2, v2)."""

    id: str
    degree: int
    n: int
    j: Optional[int]
    alternatives: tuple[dict, ...]
    printed: str
    note: str = ""


def _cases(prefix, count, items, notes=None):
    notes = notes or {}
    return [Case(f"{prefix}.{k}" if len(items) > 1 else prefix, count, it[0], it[1], it[2], it[3], notes.get(k, ""), prefix)
            for k, it in enumerate(items, 1)]


def _t(s):  # "44" -> (4, 4)
    return int(s[0]), int(s[1])


def _items(spec: str):
    """"4:44,43,43 3:43,43,43" -> [(4, (4,4), (4,3), (4,3)), ...]"""
    out = []
    for part in spec.split():
        card, rest = part.split(":")
        x, g, xg = (_t(s) for s in rest.split(","))
        out.append((int(card), x, g, xg))
    return out


CASES: dict[str, list[Case]] = {
    "cor5.1": _cases("zw2016.cor5.1.i", 2, _items("2:22,22,22"))
    + _cases("zw2016.cor5.1.ii", 1, _items("2:22,21,21 2:21,22,21 2:21,21,22 1:11,11,11")),
    "cor5.6": _cases("zw2016.cor5.6.i", 3, _items("3:33,33,33"))
    + _cases("zw2016.cor5.6.ii", 2, _items("3:33,32,32 3:32,33,32 3:32,32,33 2:22,22,22"))
    + _cases("zw2016.cor5.6.iii", 1, _items("3:33,31,31 3:31,33,31 3:31,31,33 3:31,32,32 3:32,31,32 3:32,32,31 "
                                             "2:22,21,21 2:21,22,21 2:21,21,22 1:11,11,11"),
             {5: "the text prints item 5 twice, the second time without superscripts"}),
    "cor5.9": _cases("zw2016.cor5.9.i", 4, _items("4:44,44,44"))
    + _cases("zw2016.cor5.9.ii", 3, _items("4:44,43,43 4:43,44,43 4:43,43,44 3:43,43,43"))
    + _cases("zw2016.cor5.9.iii", 2, _items("4:44,42,42 4:42,44,42 4:42,42,44 4:42,43,43 4:43,42,43 4:43,43,42 "
                                             "3:33,32,32 3:32,32,33 3:32,32,33 2:22,32,33"))
    + _cases("zw2016.cor5.9.iv", 1, _items("4:41,41,44 4:41,44,41 4:44,44,41 4:41,42,41 4:41,43,42 4:42,41,43 "
                                            "4:42,41,41 4:43,41,41 4:43,42,41 4:43,42,41 4:42,42,41 3:31,32,32 "
                                            "3:32,31,32 3:31,31,31 3:31,31,31 3:31,31,31 2:21,31,31"),
             {18: ""}),
}
# Corollary 5.9 (iv) has an item 18 that the text cuts off ("Card(f8) = 2, C^(2,1)(x > 0), C^(2…"):
# not judged; the list's completeness is judged without it.
TRUNCATED = {"zw2016.cor5.9.iv": "item 18 is cut off in the text after \"Card_R(f8) = 2, C^(2,1)(x > 0), C^(2\""}

# The cases of our corrections: the printed case that is evidently meant (the list's missing
# pattern in place of a duplicate, the superscript n equal to the printed Card).
CORRECTED_CASES = {
    "zw2016.cor5.9.ii.4": Case("zw2016.cor5.9.ii.4.corrected", 3, 3, (3, 3), (3, 3), (3, 3), "", "zw2016.cor5.9.ii"),
    "zw2016.cor5.9.iii.9": Case("zw2016.cor5.9.iii.9.corrected", 2, 3, (3, 2), (3, 3), (3, 2), "", "zw2016.cor5.9.iii"),
    "zw2016.cor5.9.iii.10": Case("zw2016.cor5.9.iii.10.corrected", 2, 2, (2, 2), (2, 2), (2, 2), "", "zw2016.cor5.9.iii"),
    "zw2016.cor5.9.iv.3": Case("zw2016.cor5.9.iv.3.corrected", 1, 4, (4, 4), (4, 1), (4, 1), "", "zw2016.cor5.9.iv"),
}


def _fmt_case(c: Case) -> str:
    return (f"Card_R(f) = {c.card}, C^({c.x[0]},{c.x[1]})(x > 0), C^({c.g[0]},{c.g[1]})(g̃ > 0), "
            f"C^({c.xg[0]},{c.xg[1]})(x·g̃ > 0)")


def case_analysis(c: Case) -> dict:
    """What Proposition 3.7 says of a case: its count, or why no point satisfies it."""
    ns = {c.card, c.x[0], c.g[0], c.xg[0]}
    if len(ns) > 1:
        return {"empty": f"contradictory: Card_R(f) = {c.card} and a superscript n of {sorted(ns - {c.card})}"}
    n, jx, jg, jxg = c.card, c.x[1], c.g[1], c.xg[1]
    twice = jx + jg + jxg - n
    if twice % 2:
        return {"empty": f"Proposition 3.7 gives ({jx} + {jg} + {jxg} − {n})/2 = {twice}/2, not an integer: "
                         "no sign pattern of n real roots has these counts"}
    pp = twice // 2
    cells = (pp, jx - pp, jg - pp, jxg - pp)  # roots with (x, g̃) signs ++, +−, −+, −−
    if min(cells) < 0:
        return {"empty": f"the roots with signs (x, g̃) = ++, +−, −+, −− would number {cells}: one is negative"}
    return {"count": pp, "cells": cells}


DEGREE = {"cor5.1": 2, "cor5.6": 3, "cor5.9": 4}


def missing_patterns(domain: str, group: str) -> list[tuple[int, int, int, int]]:
    """The sign patterns (Card, Jx, Jg, Jxg) with the group's count that none of its printed
    cases names (Jh = Card_R(f, h > 0)): every distribution of Card real roots over the four
    sign cells (x, g̃) = ++, +−, −+, −− with ``count`` roots in ++."""
    cases = [c for c in CASES[domain] if c.group == group]
    k = cases[0].count
    named = {(c.card, c.x[1], c.g[1], c.xg[1]) for c in cases if "count" in case_analysis(c)}
    out = []
    for n in range(1, DEGREE[domain] + 1):
        for pm in range(n - k + 1):
            for mp in range(n - k - pm + 1):
                mm = n - k - pm - mp
                pat = (n, k + pm, k + mp, k + mm)
                if pat not in named and pat not in out:
                    out.append(pat)
    return out


def _case_statements(domain: str) -> list[Statement]:
    out = []
    for c in CASES[domain] + [v for k, v in CORRECTED_CASES.items() if k.startswith(f"zw2016.{domain}.")]:
        ana = case_analysis(c)
        corrected = c.id.endswith(".corrected")
        base = c.id[: -len(".corrected")] if corrected else c.id
        group = c.group
        proof = ""
        if "count" in ana and ana["count"] == c.count:
            proof = (f"Proposition 3.7 (no root of f on x = 0 or g̃ = 0, the corollary's hypothesis): the count is "
                     f"({c.x[1]} + {c.g[1]} + {c.xg[1]} − {c.card})/2 = {c.count}")
        out.append(Statement(
            c.id, group, domain, f"{c.count} positive solution(s)", _fmt_case(c),
            c.note + ("; " if c.note else "") + ("the case evidently meant" if corrected else ""),
            lambda Q, c=c: Q["card"] == c.card == c.x[0] == c.g[0] == c.xg[0] and (Q["jx"], Q["jg"], Q["jxg"]) == (c.x[1], c.g[1], c.xg[1]),
            lambda Q, k=c.count: Q["count"] == k,
            replaces=base if corrected else None, empty=ana.get("empty", ""), proof=proof))
    # Each list that needs it corrected as a whole: Proposition 3.7 itself.
    for group, k in sorted({(s.group, int(s.asserts.split()[0])) for s in out if not s.replaces}):
        members = [s for s in out if s.group == group and not s.replaces]
        if not missing_patterns(domain, group) and all(s.proof for s in members):
            continue
        out.append(Statement(
            group + ".corrected", group, domain, f"{k} positive solution(s)",
            f"(Jx + Jg + Jxg − Card_R(f))/2 = {k}, with Jh = Card_R(f, h > 0)",
            "the list replaced by Proposition 3.7, of which its cases are instances",
            lambda Q, k=k: Q["card"] >= 1 and Q["jx"] + Q["jg"] + Q["jxg"] - Q["card"] == 2 * k,
            lambda Q, k=k: Q["count"] == k, replaces=group,
            proof="Proposition 3.7 under the corollary's hypothesis"))
    return out


# ---------------------------------------------------------------- Corollaries 5.2, 5.7, 5.10

def _rows(prefix, degree, spec):
    return [Row(f"{prefix}.{rid}", degree, n, j, tuple(alts), printed, note) for rid, n, j, alts, printed, note in spec]


_L1 = lambda l, v: {"l1": l, "v1": v}  # noqa: E731
_L2 = lambda l, v: {"l2": l, "v2": v}  # noqa: E731

ROWS: list[Row] = (
    _rows("zw2016.cor5.2", 2, [
        ("1", 2, None, [_L1(3, 0)], "Card_R(f) = 2 iff l1 = 3, v1 = 0", ""),
        ("1.1", 2, 2, [_L2(3, 0)], "C_f^(2,2)(g > 0) iff l2 = 3, v2 = 0", ""),
        ("1.2", 2, 1, [_L2(3, 1), _L2(1, 0)], "C_f^(2,1)(g > 0) iff l2 = 3, v2 = 1, or l2 = 1, v2 = 0", ""),
        ("2", 1, None, [_L1(2, 0)], "Card_R(f) = 1 iff l1 = 2, v1 = 0", ""),
        ("2.1", 1, 1, [_L2(2, 0)], "C_f^(1,1)(g > 0) iff l2 = 2, v2 = 0", ""),
    ])
    + _rows("zw2016.cor5.7", 3, [
        ("1", 3, None, [_L1(4, 0)], "Card_R(f) = 3 iff l1 = 4, v1 = 0", ""),
        ("1.1", 3, 3, [_L2(4, 0)], "C_f^(3,3)(g > 0) iff l2 = 4, v2 = 0", ""),
        ("1.2", 3, 2, [_L2(4, 1), _L2(2, 0)], "C_f^(3,2)(g > 0) iff l2 = 4, v2 = 1, or l2 = 2, v2 = 0", ""),
        ("1.3", 3, 1, [_L2(4, 2), _L2(2, 1)], "C_f^(3,1)(g > 0) iff l2 = 4, v2 = 2, or l2 = 2, v2 = 1", ""),
        ("2", 2, None, [_L1(3, 0)], "Card_R(f) = 2 iff l1 = 3, v1 = 0", ""),
        ("2.1", 2, 2, [_L2(3, 0)], "C_f^(2,2)(g > 0) iff l2 = 3, v2 = 0", ""),
        ("2.2", 2, 1, [_L2(3, 1), _L2(1, 0)], "C_f^(2,1)(g > 0) iff l2 = 3, v2 = 1, or l2 = 1, v2 = 0", ""),
        ("3", 1, None, [_L1(4, 1), _L1(2, 0)], "Card_R(f) = 1 iff l1 = 4, v1 = 1 or l1 = 2, v1 = 0", ""),
        ("3.1", 1, 1, [_L1(4, 1), _L2(2, 0)], "C_f^(1,1)(g > 0) iff l1 = 4, v1 = 1 or l2 = 2, v2 = 0",
         "the first alternative is printed on RSGDL(f, 1) (l1, v1)"),
    ])
    + _rows("zw2016.cor5.10", 4, [
        ("1", 4, None, [_L1(5, 0)], "Card_R(f) = 4 iff l1 = 5, v1 = 0, that is, B_i > 0", ""),
        ("1.1", 4, 4, [_L2(5, 0)], "C_f^(4,4)(g > 0) iff l2 = 5, v2 = 0, that is, C_i > 0", ""),
        ("1.2", 4, 3, [_L2(5, 1), _L2(3, 0)], "C_f^(4,3)(g > 0) iff l2 = 5, v2 = 1 or l2 = 3, v2 = 0", ""),
        ("1.3", 4, 2, [_L2(5, 2), _L2(3, 1), _L2(1, 0)],
         "C_f^(4,2)(g > 0) iff l2 = 5, v2 = 2 or l2 = 3, v2 = 1 or l2 = 1, v2 = 0", ""),
        ("1.4", 4, 1, [_L1(4, 0)], "C_f^(4,1)(g > 0) iff l1 = 4, v1 = 0, that is, B4 = 0, B_i > 0 for i = 1, 2, 3",
         "the condition is the one of Card_R(f) = 3; the row \"2) Card_R(f) = 3 iff …\" is missing from the text"),
        ("2.1", 3, 3, [_L2(4, 0)], "C_f^(3,3)(g > 0) iff l2 = 4, v2 = 0, that is, C4 = 0, C_i > 0", ""),
        ("2.2", 3, 2, [_L2(4, 1), _L2(2, 0)], "C_f^(3,2)(g > 0) iff l2 = 4, v2 = 1, or l2 = 2, v2 = 0", ""),
        ("2.3", 3, 1, [_L2(4, 2), _L2(2, 1)], "C_f^(3,1)(g > 0) iff l2 = 4, v2 = 2, or l2 = 2, v2 = 1", ""),
        ("3", 2, None, [_L1(5, 1), {"l1": 3, "v2": 0}], "Card_R(f) = 2 iff l1 = 5, v1 = 1, or l1 = 3, v2 = 0",
         "the second alternative is printed with v2 (of RSGDL(f, g)), judged as printed"),
        ("3.1", 2, 2, [_L2(5, 1), _L2(3, 0)], "C_f^(2,2)(g > 0) iff l2 = 5, v2 = 1, or l2 = 3, v2 = 0", ""),
        ("3.2", 2, 1, [_L2(5, 1), _L2(3, 0)], "C_f^(2,1)(g > 0) iff l2 = 5, v2 = 1, or l2 = 3, v2 = 0",
         "printed with the same alternatives as 3.1"),
        ("4", 1, None, [_L1(4, 1), _L1(2, 0)], "Card_R(f) = 1 iff l1 = 4, v1 = 1, or l1 = 2, v1 = 0", ""),
        ("4.1", 1, 1, [_L2(4, 1), _L2(2, 0)], "C_f^(1,1)(g > 0) iff l2 = 4, v2 = 1, or l2 = 2, v2 = 0", ""),
    ])
)

# Corrections of the rows found wrong or empty (Lemma 3.5: l − 2v − 1 = #{g > 0} − #{g < 0}).
CORRECTED_ROWS: list[Row] = [
    Row("zw2016.cor5.7.3.1.corrected", 3, 1, 1, (_L2(4, 1), _L2(2, 0)), "C_f^(1,1)(g > 0) iff l2 = 4, v2 = 1 or l2 = 2, v2 = 0",
        "the first alternative on RSGDL(f, g)"),
    Row("zw2016.cor5.10.1.4.corrected", 4, 4, 1, (_L2(5, 3),), "C_f^(4,1)(g > 0) iff l2 = 5, v2 = 3",
        "from Lemma 3.5: 4 + l2 − 2v2 − 1 = 2·1, and l2 = 5 when f has 4 simple real roots"),
    Row("zw2016.cor5.10.2.corrected", 4, 3, None, (_L1(4, 0),), "Card_R(f) = 3 iff l1 = 4, v1 = 0",
        "the row the text lacks (its condition is printed under 1.4)"),
    Row("zw2016.cor5.10.3.corrected", 4, 2, None, (_L1(5, 1), _L1(3, 0)), "Card_R(f) = 2 iff l1 = 5, v1 = 1, or l1 = 3, v1 = 0",
        "v1 for the printed v2"),
    Row("zw2016.cor5.10.3.2.corrected", 4, 2, 1, (_L2(5, 2), _L2(3, 1), _L2(1, 0)),
        "C_f^(2,1)(g > 0) iff l2 = 5, v2 = 2, or l2 = 3, v2 = 1, or l2 = 1, v2 = 0", "from Lemma 3.5: 2 + l2 − 2v2 − 1 = 2·1"),
]


def _alt_text(alt: dict) -> str:
    return ", ".join(f"{k} = {v}" for k, v in alt.items())


def row_analysis(row: Row, alt: dict) -> dict:
    """Lemma 3.5 on one alternative of a row: the value it forces, or why it cannot hold."""
    n, j = row.n, row.j
    if j is None:  # Card_R(f) = n
        if set(alt) == {"l1", "v1"}:
            m = alt["l1"] - 2 * alt["v1"] - 1
            return {"proof": f"Lemma 3.5 with g = 1: Card_R(f) = l1 − 2v1 − 1 = {m}"} if m == n else {"value": m}
        return {}
    if set(alt) == {"l1", "v1"}:  # under Card_R(f) = n
        m = alt["l1"] - 2 * alt["v1"] - 1
        if m != n:
            return {"empty": f"Lemma 3.5 with g = 1: l1 = {alt['l1']}, v1 = {alt['v1']} means Card_R(f) = {m}, not {n}"}
        return {}
    t = n + alt["l2"] - 2 * alt["v2"] - 1
    if n == row.degree and alt["l2"] < n + 1:
        return {"empty": f"with Card_R(f) = deg f = {n} (simple real roots) and no common zero, C{n} is a positive multiple "
                         "of ∏ g(xᵢ)·∏ (xᵢ − xⱼ)² ≠ 0, so the revised list has no zero: l2 = " f"{n + 1}, not {alt['l2']}"}
    if t == 2 * j:
        return {"proof": f"Lemma 3.5: with Card_R(f) = {n} and no common zero, #{{g > 0}} = ({n} + l2 − 2v2 − 1)/2 = {j}"}
    if t % 2 or not 0 <= t // 2 <= n:
        return {"empty": f"Lemma 3.5: #{{g > 0}} would be ({n} + {alt['l2']} − {2 * alt['v2']} − 1)/2 = {t}/2"}
    return {"value": t // 2}


def _row_statements() -> list[Statement]:
    out = []
    for row in ROWS + CORRECTED_ROWS:
        corrected = row.id.endswith(".corrected")
        base = row.id[: -len(".corrected")] if corrected else row.id
        domain = f"poly{row.degree}" if row.j is None else f"poly{row.degree}.n{row.n}"
        asserts = f"Card_R(f) = {row.n}" if row.j is None else f"Card_R(f, g > 0) = {row.j} (Card_R(f) = {row.n})"
        truth = (lambda Q, n=row.n: Q["card"] == n) if row.j is None else (lambda Q, j=row.j: Q["jg"] == j)
        alts = row.alternatives
        for k, alt in enumerate(alts):
            sid = row.id if len(alts) == 1 else (f"{base}.corrected.{'abc'[k]}" if corrected else f"{row.id}.{'abc'[k]}")
            ana = row_analysis(row, alt)
            proof = ana.get("proof", "")
            if row.id == "zw2016.cor5.10.3" and k == 1:
                proof = ("l1 = 3 means Card_R(f) = 2 (v1 = 0) or 0 (v1 = 1, f the square of an irreducible quadratic); "
                         "with Card_R(f) = 0 Lemma 3.5 forces l2 = 2v2 + 1, so v2 = 0 forces l2 = 1, i.e. f′g ≡ 0 mod f, "
                         "a common zero of f and g")
            out.append(Statement(sid, base + ".corrected" if corrected else row.id, domain, asserts, row.printed, row.note,
                                 lambda Q, alt=alt: all(Q[key] == val for key, val in alt.items()), truth,
                                 replaces=base if corrected else None, empty=ana.get("empty", ""), proof=proof))
    return out


# ---------------------------------------------------------------- Theorems 5.3, 5.4 (Branch 11)

def _theorems_5_3_5_4() -> list[Statement]:
    S = Statement
    return [
        S("zw2016.thm5.3.atmost", "zw2016.thm5.3.atmost", "thm5.3", "at most 1 positive solution",
          "[A11, Res(f11, x, x) = 0] at most one positive solution", "", lambda Q: True, lambda Q: Q["count"] <= 1),
        S("zw2016.thm5.3", "zw2016.thm5.3", "thm5.3", "1 positive solution", "[A11, a − b − 1 = 0] q > 0 and (b + 1)q² − 4 < 0",
          "", lambda Q: Q["q"] > 0 and (Q["b"] + 1) * Q["q"] ** 2 - 4 < 0, lambda Q: Q["count"] == 1),
        S("zw2016.thm5.4.1", "zw2016.thm5.4.1", "thm5.4.1", "1 positive solution",
          "[A11, q = (a − b + 1)/√a] a − b + 1 ≠ 0, x2 > 0 and (1 − b)x2² − q x2 + 1 > 0, x2 = √a(a − b − 1)/(a + b − 1)",
          "", lambda Q: Q["a-b+1"] != 0 and Q["x2"] > 0 and Q["g(x2)"] > 0, lambda Q: Q["count"] == 1),
        S("zw2016.thm5.4.2", "zw2016.thm5.4.2", "thm5.4.2", "1 positive solution",
          "[A11, q = −(a − b + 1)/√a] a − b + 1 ≠ 0, x̄2 > 0 and (1 − b)x̄2² − q x̄2 + 1 > 0, x̄2 = −√(a(a − b − 1))/(a + b − 1)",
          "x̄2 read as −√a(a − b − 1)/(a + b − 1), as the proof has it (the text's radical spans a(a − b − 1))",
          lambda Q: Q["a-b+1"] != 0 and Q["x2"] > 0 and Q["g(x2)"] > 0, lambda Q: Q["count"] == 1),
    ]


# ---------------------------------------------------------------- Theorem 5.12 (Branch 12)

def _pos2(Q):  # D1 > 0, D2 > 0, F1 > 0, F2 > 0
    return Q["D1"] > 0 and Q["D2"] > 0 and Q["F1"] > 0 and Q["F2"] > 0


def _y3(Q, s):  # y3 > 0 (s = 1) or y3 ≤ 0 (s = −1); false where y3 is undefined (x2 = x1)
    return Q["y3"] is not None and (Q["y3"] > 0 if s > 0 else Q["y3"] <= 0)


_F1_EMPTY = "F1 = p·b²·r⁴ and p·b·r ≠ 0 on A12 (N12), so F1 = 0 never holds"
_Y3 = "y3 = 1/p on A12 (zw2016.sec5.5.y3.inverse_p), so y3 has the sign of p and of F1 = p·b²·r⁴: "


def _theorem_5_12() -> list[Statement]:
    C0 = lambda Q: Q["C"] == 0  # noqa: E731
    C1 = lambda Q: Q["C"] != 0  # noqa: E731
    x1 = lambda Q: Q["x1"] > 0  # noqa: E731
    x2p = lambda Q: Q["x2"] > 0 and _y3(Q, 1)  # noqa: E731
    one_a = lambda Q: Q["D1"] > 0 and Q["D2"] == 0 and Q["F1"] > 0 and Q["F2"] == 0  # noqa: E731
    one_b = lambda Q: Q["D1"] > 0 and Q["D2"] > 0 and Q["F1"] == 0 and Q["F2"] == 0  # noqa: E731
    one_c = lambda Q: Q["D1"] > 0 and Q["D2"] > 0 and Q["F2"] < 0  # noqa: E731
    Cx = "apqr − ap² − ar² + br²"

    def S(sid, count, printed, holds, reading="", empty="", replaces=None):
        group = sid.rsplit(".", 1)[0] if sid.count(".") >= 3 and not sid.endswith(".i") else sid
        if replaces:
            group = replaces.rsplit(".", 1)[0]
        return Statement(sid, group, "thm5.12", f"{count} positive solution(s)", printed, reading, holds,
                         lambda Q, k=count: Q["count"] == k, replaces=replaces, empty=empty)

    out = [
        S("zw2016.thm5.12.i", 3, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0, F1 > 0, F2 > 0, x2 > 0 and y3 > 0",
          lambda Q: x1(Q) and C1(Q) and _pos2(Q) and x2p(Q)),
        S("zw2016.thm5.12.ii.1", 2, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0, F1 > 0, F2 > 0 and F2 < 0",
          lambda Q: x1(Q) and C1(Q) and _pos2(Q) and Q["F2"] < 0, empty="F2 > 0 and F2 < 0"),
        S("zw2016.thm5.12.ii.2", 2, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0, F1 > 0, F2 > 0 and F3 ≤ 0",
          lambda Q: x1(Q) and C1(Q) and _pos2(Q) and _y3(Q, -1), "F3, which the paper never defines, read as y3",
          empty=_Y3 + "F1 > 0 and y3 ≤ 0 contradict each other"),
        S("zw2016.thm5.12.ii.3", 2, f"x1 > 0, {Cx} = 0, p > 0, x2 > 0 and y3 > 0",
          lambda Q: x1(Q) and C0(Q) and Q["p"] > 0 and x2p(Q)),
        S("zw2016.thm5.12.ii.4", 2, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 = 0, F1 > 0, F2 = 0, F2 > 0 and F3 > 0",
          lambda Q: x1(Q) and C1(Q) and one_a(Q) and Q["F2"] > 0, empty="F2 = 0 and F2 > 0"),
        S("zw2016.thm5.12.ii.5", 2, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0, F1 = F2 = 0, x2 > 0 and y3 > 0",
          lambda Q: x1(Q) and C1(Q) and one_b(Q) and x2p(Q), empty=_F1_EMPTY),
        S("zw2016.thm5.12.ii.6", 2, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0, F2 < 0, x2 > 0 and y3 > 0",
          lambda Q: x1(Q) and C1(Q) and one_c(Q) and x2p(Q)),
        S("zw2016.thm5.12.iii.1", 1, "x2 > 0, y3 > 0 and x1 ≤ 0", lambda Q: x2p(Q) and Q["x1"] <= 0),
        S("zw2016.thm5.12.iii.2", 1, f"x2 > 0, y3 > 0, x1 > 0, {Cx} = 0 and p < 0", lambda Q: x2p(Q) and x1(Q) and C0(Q) and Q["p"] < 0,
          empty=_Y3 + "y3 > 0 and p < 0 contradict each other"),
        S("zw2016.thm5.12.iii.3", 1, f"x2 > 0, y3 > 0, x1 > 0, {Cx} ≠ 0, and none of (a) D1 > 0, D2 > 0, F1 > 0, F2 > 0, "
          "(b) D1 > 0, D2 = 0, F1 > 0, F2 = 0, (c) D1 > 0, D2 > 0, F1 = F2 = 0, (d) D1 > 0, D2 > 0, F2 < 0",
          lambda Q: x2p(Q) and x1(Q) and C1(Q) and not (_pos2(Q) or one_a(Q) or one_b(Q) or one_c(Q))),
        S("zw2016.thm5.12.iii.4", 1, f"x2 ≤ 0, x1 > 0, {Cx} = 0 and p > 0", lambda Q: Q["x2"] <= 0 and x1(Q) and C0(Q) and Q["p"] > 0),
        S("zw2016.thm5.12.iii.5", 1, f"x2 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 = 0, F1 > 0 and F2 = 0",
          lambda Q: Q["x2"] <= 0 and x1(Q) and C1(Q) and one_a(Q)),
        S("zw2016.thm5.12.iii.6", 1, f"x2 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0 and F1 = F2 = 0",
          lambda Q: Q["x2"] <= 0 and x1(Q) and C1(Q) and one_b(Q), empty=_F1_EMPTY),
        S("zw2016.thm5.12.iii.7", 1, f"x2 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0 and F2 < 0",
          lambda Q: Q["x2"] <= 0 and x1(Q) and C1(Q) and one_c(Q)),
        S("zw2016.thm5.12.iii.8", 1, f"y3 ≤ 0, x1 > 0, {Cx} = 0 and p > 0", lambda Q: _y3(Q, -1) and x1(Q) and C0(Q) and Q["p"] > 0,
          empty=_Y3 + "y3 ≤ 0 and p > 0 contradict each other"),
        S("zw2016.thm5.12.iii.9", 1, f"y3 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 = 0, F1 > 0 and F2 = 0",
          lambda Q: _y3(Q, -1) and x1(Q) and C1(Q) and one_a(Q), empty=_Y3 + "y3 ≤ 0 and F1 > 0 contradict each other"),
        S("zw2016.thm5.12.iii.10", 1, f"y3 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0 and F1 = F2 = 0",
          lambda Q: _y3(Q, -1) and x1(Q) and C1(Q) and one_b(Q), empty=_F1_EMPTY),
        S("zw2016.thm5.12.iii.11", 1, f"y3 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0 and F2 < 0",
          lambda Q: _y3(Q, -1) and x1(Q) and C1(Q) and one_c(Q)),
        # corrections: the two items whose printed conditions contradict each other, and the
        # case x2 = x1 (f12 a square: no solution besides those at x1; y3's denominator vanishes)
        S("zw2016.thm5.12.ii.1.corrected", 2, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0, F1 > 0, F2 > 0 and (x2 ≤ 0 or x2 = x1)",
          lambda Q: x1(Q) and C1(Q) and _pos2(Q) and (Q["x2"] <= 0 or Q["x2"] == Q["x1"]),
          "the second F2 read as x2 ≤ 0 (beside 2's y3 ≤ 0); x2 = x1 added", replaces="zw2016.thm5.12.ii.1"),
        S("zw2016.thm5.12.ii.4.corrected", 2, f"x1 > 0, {Cx} ≠ 0, D1 > 0, D2 = 0, F1 > 0, F2 = 0, x2 > 0 and y3 > 0",
          lambda Q: x1(Q) and C1(Q) and one_a(Q) and x2p(Q), "'F2 > 0 and F3 > 0' read as x2 > 0 and y3 > 0 (as items 5 and 6)",
          replaces="zw2016.thm5.12.ii.4"),
    ] + [
        S(f"zw2016.thm5.12.iii.{k}.corrected", 1, "(x2 ≤ 0 or x2 = x1)" + printed.split("x2 ≤ 0", 1)[1], (
            lambda Q, h=h: (Q["x2"] <= 0 or Q["x2"] == Q["x1"]) and h(Q)), "x2 = x1 added (f12 a square)",
          replaces=f"zw2016.thm5.12.iii.{k}")
        for k, printed, h in (
            (4, f"x2 ≤ 0, x1 > 0, {Cx} = 0 and p > 0", lambda Q: x1(Q) and C0(Q) and Q["p"] > 0),
            (5, f"x2 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 = 0, F1 > 0 and F2 = 0", lambda Q: x1(Q) and C1(Q) and one_a(Q)),
            (7, f"x2 ≤ 0, x1 > 0, {Cx} ≠ 0, D1 > 0, D2 > 0 and F2 < 0", lambda Q: x1(Q) and C1(Q) and one_c(Q)))
    ]
    for s in out:
        if s.id == "zw2016.thm5.12.i":
            object.__setattr__(s, "group", "zw2016.thm5.12.i")
    return out


# ---------------------------------------------------------------- Section 5.5: the positive roots of g̃12

def _section_5_5() -> list[Statement]:
    two = lambda Q: Q["npos"] == 2  # noqa: E731
    one = lambda Q: Q["npos"] == 1  # noqa: E731
    hyp = "[A12, Res(g̃12, y, y) = apqr − ap² − ar² + br² ≠ 0] "
    return [
        Statement("zw2016.sec5.5.two", "zw2016.sec5.5.two", "sec5.5", "g̃12 has 2 distinct positive roots",
                  hyp + "D1 > 0, D2 > 0, F1 > 0, F2 > 0", "", lambda Q: Q["D1"] > 0 and Q["D2"] > 0 and Q["F1"] > 0 and Q["F2"] > 0, two),
        Statement("zw2016.sec5.5.one.1", "zw2016.sec5.5.one", "sec5.5", "g̃12 has 1 distinct positive root",
                  hyp + "D1 > 0, D2 = 0, F1 > 0, F2 = 0", "", lambda Q: Q["D1"] > 0 and Q["D2"] == 0 and Q["F1"] > 0 and Q["F2"] == 0, one),
        Statement("zw2016.sec5.5.one.2", "zw2016.sec5.5.one", "sec5.5", "g̃12 has 1 distinct positive root",
                  hyp + "D1 > 0, D2 > 0, F1 = F2 = 0", "", lambda Q: Q["D1"] > 0 and Q["D2"] > 0 and Q["F1"] == 0 and Q["F2"] == 0, one,
                  empty=_F1_EMPTY),
        Statement("zw2016.sec5.5.one.3", "zw2016.sec5.5.one", "sec5.5", "g̃12 has 1 distinct positive root",
                  hyp + "D1 > 0, D2 > 0, F2 < 0", "", lambda Q: Q["D1"] > 0 and Q["D2"] > 0 and Q["F2"] < 0, one),
    ]


# ---------------------------------------------------------------- Section 5.1: Case 1

def _case_1() -> list[Statement]:
    S = Statement
    return [
        S("zw2016.case1.branch1.x", "zw2016.case1.branch1.x", "branch1", "the solution has x = 1/q",
          "[A1] the solution of {f1 = 0, g1 = 0} is x = 1/q, y = …", "", lambda Q: True, lambda Q: Q["x"] == 1 / Q["q"]
          if Q["q"] != 0 else False),
        S("zw2016.case1.branch1", "zw2016.case1.branch1", "branch1", "1 positive solution",
          "[A1] q > 0 and −b1,1(b1,2 + b1,3q² + b1,4q³ + b1,5q⁴) > 0",
          "b1,1 is missing from the text and b1,2…b1,5 are corrupted: the second condition read as what it stands for, "
          "y > 0 at the solution (y from our derived basis of A1)",
          lambda Q: Q["q"] > 0 and Q["y"] > 0, lambda Q: Q["count"] == 1),
        S("zw2016.case1.branch2", "zw2016.case1.branch2", "branch2", "1 positive solution", "[A2] p > 0 and q > 0 (x = 1/q, y = 1/p)",
          "", lambda Q: Q["p"] > 0 and Q["q"] > 0, lambda Q: Q["count"] == 1),
        S("zw2016.case1.branch10", "zw2016.case1.branch10", "branch10", "1 positive solution",
          "[A10] q > 0 and 4(1 − b) − q² > 0 (x = 2/q, y = ±√((4(1 − b) − q²)/(bq²)))", "",
          lambda Q: Q["q"] > 0 and 4 * (1 - Q["b"]) - Q["q"] ** 2 > 0, lambda Q: Q["count"] == 1),
        S("zw2016.case1.atmost", "zw2016.case1.atmost", "case1", "at most 1 positive solution",
          "[A1, A2, A10] at most one positive solution (Theorem 4.1)", "", lambda Q: True, lambda Q: Q["count"] <= 1),
    ]


@lru_cache(maxsize=1)
def statements() -> tuple[Statement, ...]:
    """Every judged statement of Section 5, in the paper's order, our corrections beside."""
    return tuple(_case_1() + _case_statements("cor5.1") + [s for s in _row_statements() if s.id.startswith("zw2016.cor5.2")]
                 + _theorems_5_3_5_4() + _case_statements("cor5.6") + [s for s in _row_statements() if s.id.startswith("zw2016.cor5.7")]
                 + _case_statements("cor5.9") + [s for s in _row_statements() if s.id.startswith("zw2016.cor5.10")]
                 + _section_5_5() + _theorem_5_12())
