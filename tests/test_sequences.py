"""Discriminant sequences and real-root counts, checked against exact root isolation."""

from flint import fmpq, fmpq_poly
from hypothesis import given, settings
from hypothesis import strategies as st

from p3p.exact.algebraic import real_roots
from p3p.exact.sequences import (
    card,
    card_positive,
    card_positive_both,
    card_zw_lemma_3_6,
    card_zw_proposition_3_7,
    gdl,
    revised_sign_list,
    sturm_tarski_query,
    tarski_query,
)

X = fmpq_poly([0, 1])
small = st.builds(fmpq, st.integers(-6, 6), st.integers(1, 3))


def _squarefree(f):
    return f / f.gcd(f.derivative())


def _signs_at_real_roots(f, polys):
    """Exact signs of each poly at every distinct real root of f (by isolation)."""
    out = []
    for root in real_roots(_squarefree(f)):
        out.append([root.sign_of(p) for p in polys])
    return out


@st.composite
def polynomial_pairs(draw):
    """f of degree 1..8 with repeated roots and a factor shared with g; g of degree 0..4."""
    shared = draw(st.lists(small, max_size=2))
    roots = draw(st.lists(small, min_size=0, max_size=4))
    mult = draw(st.lists(st.integers(1, 3), min_size=len(roots), max_size=len(roots)))
    f = fmpq_poly([draw(st.sampled_from([1, -2, 3]))])
    for r, m in zip(roots, mult):
        f *= (X - r) ** m
    for r in shared:
        f *= X - r
    if draw(st.booleans()):
        f *= X * X + draw(st.integers(1, 4))  # a complex pair
    if f.degree() == 0 or f.degree() > 8:
        f = (X - 1) * (X + fmpq(1, 2))
    g = fmpq_poly([draw(small)])
    for r in draw(st.lists(small, max_size=2)) + shared:
        g *= X - r
    if g.is_zero():
        g = fmpq_poly([1])
    return f, g


@settings(max_examples=400, deadline=None)
@given(polynomial_pairs())
def test_counts_match_root_isolation(pair):
    f, g = pair
    h = X - fmpq(1, 3)
    signs = _signs_at_real_roots(f, [g, h, X])
    assert card(f) == len(signs)
    assert tarski_query(f, g) == sum(s[0] for s in signs)
    assert sturm_tarski_query(f, g) == sum(s[0] for s in signs) == sturm_tarski_query(f, g * (h * h + 1))
    assert card_positive(f, g) == sum(s[0] > 0 for s in signs)
    assert card_positive_both(f, g, h) == sum(s[0] > 0 and s[1] > 0 for s in signs)
    assert card_zw_lemma_3_6(f, g) == sum(s[0] > 0 for s in signs)
    assert card_zw_proposition_3_7(f, g) == sum(s[0] > 0 and s[2] > 0 for s in signs)


def test_revised_sign_list_rules():
    # (i) zeros between non-zero signs become -s, -s, s, s, ...; (ii) trailing zeros stay.
    assert revised_sign_list([1, 0, 0, 0, 0, 0, 3]) == [1, -1, -1, 1, 1, -1, 1]
    assert revised_sign_list([-2, 0, 5]) == [-1, 1, 1]
    assert revised_sign_list([1, -1, 0, 0]) == [1, -1, 0, 0]


def test_discriminant_sequence_of_a_quadratic():
    # f = x^2 + 3x + 1: D1 = a0 * (n a0) = 2, and D2 has the sign of the discriminant.
    f = X * X + 3 * X + 1  # discriminant 5 > 0: two real roots
    D = gdl(f, fmpq_poly([1]))
    assert D[0] == 1 and D[1] == 2 and D[2] > 0 and card(f) == 2
    assert card(X * X + 1) == 0 and card((X - 2) ** 2) == 1


@settings(max_examples=300, deadline=None)
@given(polynomial_pairs())
def test_fast_sign_lists_equal_the_minors(pair):
    # rsgdl reads the signs off one fraction-free LU (or falls back to the minors).
    from p3p.exact.sequences import rsgdl

    f, g = pair
    assert rsgdl(f, g) == revised_sign_list(gdl(f, g))


def test_card_signs_with_zero_and_strict_conditions():
    from p3p.exact.sequences import card_signs

    f = (X - 1) ** 2 * (X - 2) * (X + 3) * X
    assert card_signs(f, []) == 4
    assert card_signs(f, [(X, 1)]) == 2
    assert card_signs(f, [(X - 1, 0)]) == 1
    assert card_signs(f, [(X, 1), (X - fmpq(3, 2), -1)]) == 1
    assert card_signs(f, [(X, -1), (X + 3, 1)]) == 0
    assert card_signs(f, [(fmpq_poly([0]), 1)]) == 0
