"""Generalized discriminant sequences, revised sign lists and real-root counts over Q.

Zhou & Wang 2016, Sec. 3.2 (after Yang, Hou & Zeng): for ``f = a0 x^n + ... + an``
(``a0 != 0``) and ``g``, let ``r`` be the remainder of ``f' g`` by ``f``, written
``c1 x^(n-1) + ... + cn``. The generalized discrimination matrix ``Discr(f, g)`` is the
``2n x 2n`` matrix whose row pairs are ``(a0 .. an)`` and ``(0 c1 .. cn)``, each pair
shifted one column right of the previous; ``D_k`` is its leading principal minor of
order ``2k`` and ``GDL(f, g) = [D0 = 1, D1, ..., Dn]``. The revised sign list replaces a
run of zeros strictly between non-zero signs ``s`` by ``-s, -s, s, s, -s, -s, ...`` and
leaves trailing zeros. With ``l`` its non-zero members and ``v`` its sign changes,

    l - 2v - 1 = #{f = 0, g > 0} - #{f = 0, g < 0}          (Lemma 3.5)

counting distinct real roots of ``f``. This is the Cauchy index of ``r/f`` computed from
subresultants, and it holds for every ``f`` and ``g`` — multiple roots of ``f`` and roots
shared with ``g`` included (a shared root contributes 0). Lemma 3.6 and Proposition 3.7
assume no shared roots; :func:`card_positive` and :func:`card_positive_both` remove the
shared roots first, so they are exact in every case.

>>> from flint import fmpq_poly
>>> x = fmpq_poly([0, 1])
>>> f = (x - 1) ** 2 * (x + 2) * (x * x + 1)            # distinct real roots 1, -2
>>> gdl(f, fmpq_poly([1]))            # D5 = 0: f has a multiple root
[1, 5, 20, 156, -7200, 0]
>>> revised_sign_list([1, 0, 0, 0, -1]), revised_sign_list([1, 2, 0, 0])
([1, -1, -1, 1, -1], [1, 1, 0, 0])
>>> card(f), card_positive(f, x), card_positive_both(f, x + 3, x - fmpq(1, 2))
(2, 1, 1)
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat, fmpq_poly, fmpz_mat

from p3p.exact.algebraic import sign, sign_changes, variations_between_infinities

__all__ = [
    "discrimination_matrix",
    "gdl",
    "sign_list",
    "revised_sign_list",
    "rsgdl",
    "sign_changes",
    "tarski_query",
    "sturm_tarski_query",
    "card",
    "card_positive",
    "card_positive_both",
    "card_signs",
    "without_roots_of",
    "card_zw_lemma_3_6",
    "card_zw_proposition_3_7",
    "proposition_3_7_with_lists",
]

_ONE = fmpq_poly([1])
_X = fmpq_poly([0, 1])


def _coefficients_high_first(p: fmpq_poly, n: int) -> list[fmpq]:
    cs = [fmpq(c) for c in p.coeffs()] + [fmpq(0)] * (n + 1)
    return list(reversed(cs[: n + 1]))


def _discrimination_rows(f: fmpq_poly, g: fmpq_poly) -> list[list[fmpq]]:
    n = f.degree()
    if n < 1:
        raise ValueError(f"f must have degree >= 1, got {f}")
    a = _coefficients_high_first(f, n)
    r = (f.derivative() * g) % f
    c = _coefficients_high_first(r, n)  # c[0] = 0 since deg r < n
    zero = fmpq(0)
    rows = []
    for i in range(n):
        rows.append([zero] * i + a[: 2 * n - i] + [zero] * max(0, n - 1 - i))
        rows.append([zero] * i + c[: 2 * n - i] + [zero] * max(0, n - 1 - i))
    return rows


def discrimination_matrix(f: fmpq_poly, g: fmpq_poly) -> fmpq_mat:
    """``Discr(f, g)``: the 2n x 2n generalized discrimination matrix (n = deg f >= 1)."""
    rows = _discrimination_rows(f, g)
    return fmpq_mat(len(rows), len(rows), [v for row in rows for v in row])


def gdl(f: fmpq_poly, g: fmpq_poly) -> list[fmpq]:
    """``GDL(f, g) = [D0, ..., Dn]``, the even leading principal minors of Discr(f, g)."""
    rows = _discrimination_rows(f, g)
    out = [fmpq(1)]
    for k in range(1, f.degree() + 1):
        m = 2 * k
        out.append(fmpq_mat(m, m, [v for row in rows[:m] for v in row[:m]]).det())
    return out


def _gdl_signs(f: fmpq_poly, g: fmpq_poly) -> list[int]:
    """``Sign(GDL(f, g))`` from one fraction-free LU of Discr(f, g) (Bareiss: without row
    exchanges the k-th pivot is the k-th leading principal minor of the integer matrix,
    a positive multiple of D_k); falls back to :func:`gdl` when a row exchange was needed."""
    rows = _discrimination_rows(f, g)
    m = len(rows)
    num, _ = fmpq_mat(m, m, [v for row in rows for v in row]).numer_denom()
    P, _, _, U = num.fflu()
    if P != _identity(m):
        return sign_list(gdl(f, g))
    out = [1]
    for k in range(1, m // 2 + 1):
        v = U[2 * k - 1, 2 * k - 1]
        out.append(1 if v > 0 else -1 if v < 0 else 0)
    return out


_IDENTITIES: dict[int, fmpz_mat] = {}


def _identity(m: int) -> fmpz_mat:
    if m not in _IDENTITIES:
        _IDENTITIES[m] = fmpz_mat(m, m, [int(i == j) for i in range(m) for j in range(m)])
    return _IDENTITIES[m]


def rsgdl(f: fmpq_poly, g: fmpq_poly) -> list[int]:
    """``RSGDL(f, g)``: the revised sign list of GDL(f, g) (Zhou & Wang's notation)."""
    return revised_sign_list(_gdl_signs(f, g))


def sign_list(D: list) -> list[int]:
    return [sign(fmpq(d)) for d in D]


def revised_sign_list(D: list) -> list[int]:
    """The revised sign list of a sequence (rules (i) and (ii) of Zhou & Wang, Sec. 3.2)."""
    s = sign_list(D)
    out = list(s)
    nonzero = [i for i, v in enumerate(s) if v != 0]
    for i, j in zip(nonzero, nonzero[1:]):
        for k in range(1, j - i):  # zeros strictly between two non-zero signs
            out[i + k] = s[i] * (-1 if (k % 4) in (1, 2) else 1)
    return out


def tarski_query(f: fmpq_poly, g: fmpq_poly) -> int:
    """``#{f = 0, g > 0} - #{f = 0, g < 0}`` over distinct real roots of f (Lemma 3.5)."""
    if f.degree() < 1:
        return 0
    s = rsgdl(f, g)
    l = sum(1 for v in s if v != 0)
    return l - 2 * sign_changes(s) - 1


def sturm_tarski_query(f: fmpq_poly, g: fmpq_poly) -> int:
    """The same Tarski query as :func:`tarski_query`, from the signed remainder sequence of
    ``(f, rem(f′g, f))`` (Sturm–Tarski: the sign variations at −∞ minus those at +∞; the
    Sylvester–Habicht sequence of Gao et al. has the same variations, its members being
    these up to positive factors). Exact for every f and g; a few flint remainders.

    >>> x = fmpq_poly([0, 1])
    >>> f = (x - 1) ** 2 * (x + 2) * (x * x + 1)
    >>> sturm_tarski_query(f, x), tarski_query(f, x)
    (0, 0)
    """
    if f.degree() < 1:
        return 0
    seq = [f]
    r = (f.derivative() * g) % f
    while not r.is_zero():
        seq.append(r)
        r = -(seq[-2] % seq[-1])
    return variations_between_infinities(seq)


def _squarefree(f: fmpq_poly) -> fmpq_poly:
    return f / f.gcd(f.derivative()) if f.degree() > 0 else f


def without_roots_of(f: fmpq_poly, h: fmpq_poly) -> fmpq_poly:
    """The squarefree part of f with every root shared with h removed."""
    fs = _squarefree(f)
    if h.is_zero():
        return fmpq_poly([1])
    common = fs.gcd(h)
    return fs / common if common.degree() > 0 else fs


def card(f: fmpq_poly) -> int:
    """Number of distinct real roots of f (Lemma 3.5 with g = 1)."""
    return tarski_query(f, _ONE)


def card_positive(f: fmpq_poly, g: fmpq_poly) -> int:
    """``#{x real : f(x) = 0, g(x) > 0}``, exact for every f and g."""
    f1 = without_roots_of(f, g)
    return (card(f1) + tarski_query(f1, g)) // 2


def card_positive_both(f: fmpq_poly, g: fmpq_poly, h: fmpq_poly) -> int:
    """``#{x real : f(x) = 0, g(x) > 0, h(x) > 0}``, exact for every f, g and h.

    Roots shared with ``g h`` are removed first; then each remaining root has
    ``g, h != 0`` and ``(1 + sg)(1 + sh)/4`` counts it, i.e. the sum of the four Tarski
    queries of 1, g, h and g h, over 4.
    """
    f1 = without_roots_of(f, g * h)
    return (card(f1) + tarski_query(f1, g) + tarski_query(f1, h) + tarski_query(f1, g * h)) // 4


def card_signs(f: fmpq_poly, conditions: list[tuple[fmpq_poly, int]]) -> int:
    """``#{x real : f(x) = 0 and sign(P(x)) = s for every (P, s) in conditions}``, exact.

    Conditions with ``s = 0`` keep the roots f shares with P (``f <- gcd(f, P)``); the others
    remove them; then the remaining k conditions have non-zero signs at every root, and
    ``prod (1 + s_i sign P_i) / 2^k`` -- a signed sum of the ``2^k`` Tarski queries of the
    products of the P_i -- counts the roots meeting all of them (Ben-Or, Kozen, Reif).

    >>> x = fmpq_poly([0, 1])
    >>> f = (x - 1) * (x - 2) * (x + 3) * x
    >>> card_signs(f, [(x, 1), (x - fmpq(3, 2), -1)]), card_signs(f, [(x, 0)]), card_signs(f, [])
    (1, 1, 4)
    """
    f1 = _squarefree(f)
    strict = []
    for P, s in conditions:
        if s not in (-1, 0, 1):
            raise ValueError(f"a sign condition is -1, 0 or 1, got {s}")
        if s == 0:
            f1 = f1.gcd(P) if not P.is_zero() else f1
        else:
            if P.is_zero():
                return 0
            common = f1.gcd(P)
            if common.degree() > 0:
                f1 = f1 / common
            strict.append((P, s))
    if f1.degree() < 1:
        return 0
    total = 0
    for mask in range(1 << len(strict)):
        prod, sgn = _ONE, 1
        for i, (P, s) in enumerate(strict):
            if mask >> i & 1:
                prod, sgn = prod * P, sgn * s
        total += sgn * tarski_query(f1, prod)
    return total >> len(strict)


def card_zw_lemma_3_6(f: fmpq_poly, g: fmpq_poly) -> int:
    """Zhou & Wang's Lemma 3.6, ``(l1 + l2 - 2 v1 - 2 v2 - 2)/2``, after removing the
    roots f shares with g (the lemma assumes there are none)."""
    f1 = without_roots_of(f, g)
    if f1.degree() < 1:
        return 0
    s1, s2 = revised_sign_list(gdl(f1, _ONE)), revised_sign_list(gdl(f1, g))
    l1, l2 = sum(v != 0 for v in s1), sum(v != 0 for v in s2)
    return (l1 + l2 - 2 * sign_changes(s1) - 2 * sign_changes(s2) - 2) // 2


def _lemma_3_6(s1: list[int], s2: list[int]) -> int:
    l1, l2 = sum(v != 0 for v in s1), sum(v != 0 for v in s2)
    return (l1 + l2 - 2 * sign_changes(s1) - 2 * sign_changes(s2) - 2) // 2


def proposition_3_7_with_lists(f: fmpq_poly, g: fmpq_poly) -> tuple[int, dict[str, list[int]]]:
    """``Card(f, g > 0, x > 0)`` by Zhou & Wang's Proposition 3.7, and the four revised sign
    lists it reads (RSGDL of f with 1, x, g and x g), after removing the roots f shares with
    x g (the proposition assumes Res(f, x) != 0 and Res(f, g) != 0)."""
    f1 = without_roots_of(f, _X * g)
    if f1.degree() < 1:
        return 0, {}
    lists = {
        "GDL(f,1)": rsgdl(f1, _ONE),
        "GDL(f,x)": rsgdl(f1, _X),
        "GDL(f,g)": rsgdl(f1, g),
        "GDL(f,xg)": rsgdl(f1, _X * g),
    }
    s1 = lists["GDL(f,1)"]
    n_real = sum(v != 0 for v in s1) - 2 * sign_changes(s1) - 1
    count = (
        _lemma_3_6(s1, lists["GDL(f,x)"]) + _lemma_3_6(s1, lists["GDL(f,g)"]) + _lemma_3_6(s1, lists["GDL(f,xg)"]) - n_real
    ) // 2
    return count, lists


def card_zw_proposition_3_7(f: fmpq_poly, g: fmpq_poly) -> int:
    """Zhou & Wang's Proposition 3.7, ``Card(f, g > 0, x > 0)``, after removing the roots
    f shares with x g (the proposition assumes Res(f, x) != 0 and Res(f, g) != 0)."""
    return proposition_3_7_with_lists(f, g)[0]
