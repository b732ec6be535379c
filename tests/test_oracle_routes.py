"""Two independent exact routes (eliminate y, eliminate x) agree everywhere.

The routes share no resultant: one projects onto x, the other onto y, so they meet
different fibres, different shears and different degenerate branches. A third,
Gröbner-basis count of the quotient ring checks ``complex_count``.
"""

import zlib

import numpy as np
import pytest
from flint import fmpq, fmpz_mpoly_ctx, fmpz_mpoly_vec
from hypothesis import given, settings
from hypothesis import strategies as st

from p3p.exact import count_physical_solutions
from p3p.exact.system import Params, p3p_conics

from families import FAMILIES, generic


def _overlap(i1, i2):
    return i1[0] <= i2[1] and i2[0] <= i1[1]


def assert_routes_agree(params):
    by_y = count_physical_solutions(params, eliminate="y")
    by_x = count_physical_solutions(params, eliminate="x")
    key = lambda r: (r.count, r.complex_count, r.real_count, r.infinite)
    assert key(by_y) == key(by_x), (params, key(by_y), key(by_x))
    sy = sorted(by_y.solutions, key=lambda s: s.approx())
    sx = sorted(by_x.solutions, key=lambda s: s.approx())
    for a, b in zip(sy, sx):
        assert a.multiplicity == b.multiplicity, params
        (ax, ay), (bx, by) = a.box(60), b.box(60)
        assert _overlap(ax, bx) and _overlap(ay, by), (params, a, b)
    return by_y


def groebner_complex_count(params):
    """dim_Q Q[x,y]/<p1,p2> from the leading monomials of a Gröbner basis (None if infinite)."""
    ctx = fmpz_mpoly_ctx.get(("x", "y"), "degrevlex")
    x, y = ctx.gens()
    polys = []
    for conic in p3p_conics(params):
        cs = conic.coefficients()
        den = 1
        for c in cs:
            den = den * c.q // np.gcd(den, int(c.q))
        ints = [int(c * den) for c in cs]
        polys.append(ints[0] + ints[1] * x + ints[2] * y + ints[3] * x**2 + ints[4] * x * y + ints[5] * y**2)
    basis = fmpz_mpoly_vec(polys, ctx).buchberger_naive().autoreduction()
    leads = [tuple(g.monoms()[0]) for g in basis]
    if not any(m[1] == 0 for m in leads) or not any(m[0] == 0 for m in leads):
        return None
    bound = 8
    return sum(
        1
        for i in range(bound)
        for j in range(bound)
        if not any(i >= m[0] and j >= m[1] for m in leads)
    )


def test_routes_agree_on_10000_random_points():
    rng = np.random.default_rng(20261212)
    counts = np.zeros(5, dtype=int)
    for _ in range(10_000):
        res = assert_routes_agree(generic(rng))
        counts[res.count] += 1
    # A random box of parameters produces every count from 0 to 4.
    assert np.all(counts > 0), counts


@pytest.mark.parametrize("family", FAMILIES, ids=lambda f: f.__name__)
def test_routes_agree_on_degenerate_family(family):
    rng = np.random.default_rng(zlib.crc32(family.__name__.encode()))
    for _ in range(300):
        assert_routes_agree(family(rng))


@pytest.mark.parametrize("family", [generic] + FAMILIES, ids=lambda f: f.__name__)
def test_complex_count_equals_groebner_quotient_dimension(family):
    rng = np.random.default_rng(7)
    for _ in range(40):
        params = family(rng)
        res = count_physical_solutions(params)
        assert res.complex_count == groebner_complex_count(params), params


_positive = st.builds(fmpq, st.integers(1, 40), st.integers(1, 12))
_cosine2 = st.builds(fmpq, st.integers(-24, 24), st.integers(1, 12)).filter(lambda v: abs(v) <= 2)


@settings(max_examples=400, deadline=None)
@given(_positive, _positive, _cosine2, _cosine2, _cosine2)
def test_routes_agree_on_hypothesis_points(a, b, p, q, r):
    # Small denominators make hypothesis hit the special values (0, +-1, +-2, a = b, a + b = 1 ...).
    assert_routes_agree(Params(a, b, p, q, r))
