"""Certified real-root isolation and exact signs at real algebraic numbers."""

from contextlib import contextmanager

from hypothesis import example, given, settings
from hypothesis import strategies as st
from flint import fmpq, fmpq_poly

from p3p.exact import algebraic
from p3p.exact.algebraic import real_root_count, real_roots

X = fmpq_poly([0, 1])

rationals = st.builds(fmpq, st.integers(-50, 50), st.integers(1, 20))


@contextmanager
def route(name: str):
    """Isolation by FLINT's complex roots ("flint") or by the exact Sturm chain ("sturm"),
    whatever the height."""
    old = algebraic.STURM_HEIGHT_BITS
    algebraic.STURM_HEIGHT_BITS = -1 if name == "sturm" else 10**9
    try:
        yield
    finally:
        algebraic.STURM_HEIGHT_BITS = old


@settings(max_examples=300, deadline=None)
# Regressions: isolating intervals that shared an endpoint (the Sturm bisection this
# module used before python-flint's certified roots).
@example(roots=[fmpq(10, 3), fmpq(23, 7), fmpq(13, 4)], complex_pairs=[(fmpq(2), 2)], way="flint")
@example(roots=[fmpq(-1), fmpq(-1, 2), fmpq(-5, 4), fmpq(-11, 9), fmpq(-16, 13)], complex_pairs=[], way="sturm")
@example(roots=[fmpq(10, 3), fmpq(23, 7), fmpq(13, 4)], complex_pairs=[(fmpq(2), 2)], way="sturm")
@example(roots=[fmpq(-1), fmpq(-1, 2), fmpq(-5, 4), fmpq(-11, 9), fmpq(-16, 13)], complex_pairs=[], way="flint")
@given(st.lists(rationals, min_size=1, max_size=8, unique=True), st.lists(st.tuples(rationals, st.integers(1, 30)), max_size=2),
       st.sampled_from(["flint", "sturm"]))
def test_isolation_finds_exactly_the_known_roots(roots, complex_pairs, way):
    h = fmpq_poly([1])
    for r in roots:
        h *= X - r
    for re, im2 in complex_pairs:  # (x - re)^2 + im2 has no real root
        h *= (X - re) ** 2 + im2
    with route(way):
        found = real_roots(h)
        assert len(found) == len(roots) == real_root_count(h)
    for rr, r in zip(found, sorted(roots)):
        assert rr.lo <= r <= rr.hi
    for a, b in zip(found, found[1:]):
        assert a.hi < b.lo


def test_clustered_roots_are_isolated_apart():
    eps = fmpq(1, 10**30)
    h = (X - 1) * (X - 1 - eps) * (X + 2) * (X * X + 1)
    for way in ["flint", "sturm"]:
        with route(way):
            found = real_roots(h)
        assert len(found) == 3
        assert found[1].lo <= 1 <= found[1].hi and found[2].lo <= 1 + eps <= found[2].hi


def test_near_squares_of_huge_height():
    # Within 10^-400 of a square: two clusters of two roots each, 10^-200 apart (FLINT's
    # complex roots need ~10^5 bits and tens of seconds here; the Sturm route, chosen by
    # the height, milliseconds).
    tiny = fmpq(1, 10**400)
    complex_clusters = (X**2 - X + 1) ** 2 + tiny
    real_clusters = ((X - 1) * (X - 2)) ** 2 - tiny
    assert algebraic.height_bits(complex_clusters) > algebraic.STURM_HEIGHT_BITS
    assert real_roots(complex_clusters) == [] and real_root_count(complex_clusters) == 0
    found = real_roots(real_clusters)
    assert len(found) == 4 == real_root_count(real_clusters)
    assert [r.sign_of(X - 1) for r in found] == [-1, 1, 1, 1] and [r.sign_of(X - 2) for r in found] == [-1, -1, -1, 1]
    assert all(a.hi < b.lo for a, b in zip(found, found[1:]))


def test_real_root_count():
    assert real_root_count(X**2 - 2) == 2 and real_root_count(X**2 + 2) == 0
    assert real_root_count(X**3 - X) == 3 and real_root_count(X**3 + X + 1) == 1
    assert real_root_count((X**2 - 2) * (X**2 + 1)) == 2
    assert real_root_count((X**2 - 2) * (X**2 - 3)) == 4 and real_root_count((X**2 + 2) * (X**2 + 3)) == 0
    assert real_root_count((X - 1) ** 3 * (X + 1)) == 2  # distinct roots
    assert real_root_count(fmpq_poly([5])) == 0


def test_zero_polynomial_is_refused():
    import pytest

    with pytest.raises(ValueError, match="infinitely many"):
        real_root_count(fmpq_poly([]))


def test_sign_of_is_exact_at_tiny_values():
    # sqrt(2) = 1.41421356237309504880168872420969807856967...: neighbours 1e-38 apart.
    r = real_roots(X**2 - 2)[1]
    approx = fmpq(141421356237309504880168872420969807856, 10**38)
    assert r.sign_of(X - approx) == 1
    assert r.sign_of(X - approx - fmpq(1, 10**38)) == -1
    assert r.sign_of(X**2 - 2) == 0
    assert r.sign_of((X**2 - 2) * (X + 5)) == 0
    assert r.sign_of(X**3 - 2 * X) == 0  # x (x^2 - 2): zero without being a multiple reduced to 0 first


def test_rational_root_of_squarefree_polynomial_is_signed_exactly():
    h = (X - fmpq(1, 3)) * (X**2 - 2)
    for r in real_roots(h):
        s = r.sign_of(3 * X - 1)
        assert (s == 0) == (r.lo <= fmpq(1, 3) <= r.hi)
