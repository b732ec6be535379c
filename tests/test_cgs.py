"""The derived comprehensive Gröbner system, checked against the exact oracle.

Points are drawn on every branch from its sampling recipe (exact points of the
constructible set, not near it), on the families of tests/families.py, near the walls of
the main branch, and at random. On each: the point lies in exactly one branch; the
specialised branch basis and {p1, p2} have the same reduced Gröbner basis (python-flint's
Buchberger); Theorem 4.1's complex count, count_by_cgs and its multiplicities equal the
oracle's.
"""

from __future__ import annotations

import random

import numpy as np
import pytest
from flint import fmpq, fmpz, fmpz_mpoly_ctx, fmpz_mpoly_vec

import families
from p3p.derive.zhou_wang_2016 import COMPLEX_COUNT, PRINTED
from p3p.exact import cgs
from p3p.exact.oracle import count_physical_solutions
from p3p.exact.polytext import parse
from p3p.exact.system import P1_TEXT, P2_TEXT, Params

BRANCHES = cgs.branches()
SAMPLED = [b for b in BRANCHES if cgs.sample_branch(b, random.Random(0)) is not None]
_XY = fmpz_mpoly_ctx.get(("y", "x"), "lex")  # y > x, as in the CGS
_PAR = cgs.PARAMETER_RING


def _members(point):
    """Branches and no-solution sets containing ``point`` (all of them, not the first)."""
    brs, empty, _ = cgs.load()
    return [b.index for b in brs if b.contains(point)], sum(e.contains(point) for e in empty)


def _check_point(point, branch=None):
    hits, empties = _members(point)
    assert len(hits) + empties == 1, (point, hits, empties)
    located = cgs.locate(Params.unchecked(*point))
    if branch is not None:
        assert located is branch
    res = count_physical_solutions(Params.unchecked(*point))
    if isinstance(located, str):
        assert located == cgs.NO_SOLUTION and res.complex_count == 0
        return
    counted = cgs.cgs_count(Params.unchecked(*point))
    assert res.complex_count == located.complex_count, point
    assert counted.count == res.count, (point, counted, res)
    assert counted.multiplicities == sorted(res.multiplicities, reverse=True), point


def _primitive(poly):
    """Integer-primitive with a positive leading coefficient (a unique representative)."""
    coeffs = poly.coeffs()
    g = fmpz(0)
    for c in coeffs:
        g = g.gcd(c)
    return poly / (g if coeffs[0] > 0 else -g)


def _integral(terms):
    """``{(deg_y, deg_x): fmpq}`` as an integer polynomial in Q[y, x] (scaled by a positive integer)."""
    den = fmpz(1)
    for c in terms.values():
        den = den.lcm(c.q)
    return _XY.from_dict({k: (c * den).p for k, c in terms.items()})


def _reduced(polys):
    vec = fmpz_mpoly_vec(polys, _XY).buchberger_naive().autoreduction()
    return sorted(str(_primitive(p)) for p in vec if not p.is_zero())


def _system_at(point):
    """p1 and p2 at ``point``, as integer polynomials in y, x."""
    out = []
    for text in (P1_TEXT, P2_TEXT):
        g = parse(text, cgs.FULL_RING).subs(dict(zip("abpqr", point)))
        terms = {(int(e[0]), int(e[1])): c for e, c in zip(g.monoms(), g.coeffs())}
        out.append(_integral(terms))
    return out


def test_the_data_is_our_derivation_and_covers_zhou_wang():
    # Zhou & Wang's 13, one-to-one and numbered alike (docs/zhou_wang_map.md).
    assert [(b.index, b.zhou_wang) for b in BRANCHES] == [(k, k) for k in range(1, 14)]
    for b in BRANCHES:
        # Theorem 4.1 agrees with the branch's own standard-monomial count.
        assert b.complex_count == COMPLEX_COUNT[b.zhou_wang], b


def _has_no_rational_point(branch) -> bool:
    """Some member of E is univariate with no rational root (so E has no rational zero)."""
    for e in branch.E:
        used = [i for i, d in enumerate(e.degrees()) if d > 0]
        if len(used) == 1 and not cgs.rational_roots(e, used[0]):
            return True
    return False


def test_branches_without_samples_have_no_rational_point():
    # Such branches never meet a rational input; tests/test_derive.py checks them over Q(sqrt 2).
    unsampled = [b for b in BRANCHES if b not in SAMPLED]
    assert len(unsampled) <= 2
    assert all(_has_no_rational_point(b) for b in unsampled)


@pytest.mark.parametrize("branch", SAMPLED, ids=[f"branch{b.index}-zw{b.zhou_wang}" for b in SAMPLED])
def test_branch_basis_is_the_reduced_basis_at_20_points(branch):
    rng = random.Random(branch.index)
    for _ in range(20):
        pt = cgs.sample_branch(branch, rng)
        assert pt is not None
        G = [_integral(t) for t in cgs.specialize(branch, pt)]
        assert _reduced(G) == _reduced(_system_at(pt)), pt


@pytest.mark.slow
@pytest.mark.parametrize("branch", SAMPLED, ids=[f"branch{b.index}-zw{b.zhou_wang}" for b in SAMPLED])
def test_count_by_cgs_on_1000_points_of_each_branch(branch):
    rng = random.Random(100 + branch.index)
    for _ in range(1000):
        pt = cgs.sample_branch(branch, rng)
        assert pt is not None
        _check_point(pt, branch)


def _zhou_wang_printed_branch(point):
    hits = []
    for i, (E, N) in PRINTED.items():
        if all(parse(e, _PAR)(*point) == 0 for e in E) and all(parse(n, _PAR)(*point) != 0 for n in N):
            hits.append(i)
    return hits


@pytest.mark.parametrize("branch", SAMPLED, ids=[f"branch{b.index}-zw{b.zhou_wang}" for b in SAMPLED])
def test_points_lie_in_the_printed_zhou_wang_branch(branch):
    # Branches 1 and 3 of the paper (corrupted E) are the complement of the printed ones.
    rng = random.Random(200 + branch.index)
    for _ in range(100):
        pt = cgs.sample_branch(branch, rng)
        hits = _zhou_wang_printed_branch(pt)
        expected = [branch.zhou_wang] if branch.zhou_wang in PRINTED else []
        assert hits == expected, (pt, hits)


def test_zhou_wang_branch_5_is_ours():
    # The paper splits p^2 = 4b off r = 0, a + b = 1 (its branch 5: f5 = (q^2+4b-4) x^2, a
    # double root x = 0) although its branch 6's basis stays a Gröbner basis there; the
    # derivation cuts along that wall too (docs/theory.md), so such points are our 5.
    rng = random.Random(5)
    for _ in range(200):
        p = fmpq(rng.randint(-40, 40), rng.randint(1, 20))
        b = p * p / 4
        pt = (1 - b, b, p, fmpq(rng.randint(-40, 40), rng.randint(1, 20)), fmpq(0))
        if pt[0] == 0 or b == 0 or cgs.locate(Params.unchecked(*pt)) == cgs.OUTSIDE_S:
            continue
        assert _zhou_wang_printed_branch(pt) == [5]
        assert cgs.branch_of(Params.unchecked(*pt)) == 5
        _check_point(pt)


def test_5000_main_branch_points_and_near_its_walls():
    # bench/cgs_bench.py compares the CGS count with the oracle on further random points.
    rng = random.Random(8)
    done = 0
    walls = [b for b in SAMPLED if b.E]
    while done < 5000:
        if done % 2:
            pt = tuple(fmpq(rng.randint(1, 300), rng.randint(1, 100)) for _ in range(2)) + tuple(
                fmpq(rng.randint(-200, 200), rng.randint(1, 100)) for _ in range(3)
            )
        else:  # a wall point moved off the wall by a tiny rational step
            wall = cgs.sample_branch(walls[done // 2 % len(walls)], rng)
            i = rng.randrange(5)
            step = fmpq(rng.choice([-1, 1]), 10 ** rng.randint(3, 12))
            pt = tuple(v + step if k == i else v for k, v in enumerate(wall))
        if cgs.locate(Params.unchecked(*pt)) == cgs.OUTSIDE_S:
            continue
        _check_point(pt)
        done += 1


def test_families_from_the_oracle_suite():
    rng = np.random.default_rng(4)
    for family in families.FAMILIES:
        for _ in range(40):
            prm = family(rng)
            if prm.is_coplanar:
                assert cgs.branch_of(prm) == cgs.OUTSIDE_S
                continue
            _check_point(prm.as_tuple())


def test_outside_s_and_errors():
    assert cgs.branch_of(Params.unchecked(0, 1, 0, 1, 0)) == cgs.OUTSIDE_S  # a = 0 (algebraic point)
    assert cgs.branch_of((1, 1, 2, 2, 2)) == cgs.OUTSIDE_S  # coplanar: 4+4+4-8-4 = 0
    with pytest.raises(ValueError, match="outside"):
        cgs.count_by_cgs((1, 1, 2, 2, 2))
    with pytest.raises(ValueError, match="five"):
        cgs.branch_of((1, 2, 3))
    with pytest.raises(ValueError, match="keys"):
        cgs.branch_of({"a": 1})


def test_points_of_the_no_solution_sets_have_no_complex_solution():
    _, empty, _ = cgs.load()
    rng = random.Random(9)
    sampled = 0
    for e in empty:
        if not e.samples:
            continue
        for _ in range(50):
            # Free values with 4 - v^2 a square (v = 2(1 - t^2)/(1 + t^2)): the relations
            # of these sets are quadratics whose discriminants carry that factor.
            t = fmpq(rng.randint(-30, 30), rng.randint(1, 30))
            pt = cgs.sample_branch(e, rng, draw=lambda rng, v: 2 * (1 - t * t) / (1 + t * t))
            if pt is None:
                continue
            sampled += 1
            assert cgs.locate(Params.unchecked(*pt)) == cgs.NO_SOLUTION
            assert count_physical_solutions(Params.unchecked(*pt)).complex_count == 0
    assert sampled >= 40


def _on_axis_points(rng, axis: str):
    """Points with a real solution on an axis: y = 0 (f and g~ share a root, Res(f, g~) = 0)
    or x = 0 (Res(f, x) = 0), the sub-cases Zhou & Wang leave to "treated similarly"."""
    while True:
        s = fmpq(rng.randint(1, 40), rng.randint(1, 20))
        other = [fmpq(rng.randint(1, 60), rng.randint(1, 20)), fmpq(rng.randint(-40, 40), rng.randint(1, 20)), fmpq(rng.randint(-40, 40), rng.randint(1, 20))]
        if axis == "y=0":  # p1(x, 0) = 1 - a x^2, p2(x, 0) = (1 - b) x^2 - q x + 1 at x = 1/s
            a, (b, p, r) = s * s, other
            q = (1 - b) / s + s
        else:  # p2(0, y) = 1 - b y^2, p1(0, y) = (1 - a) y^2 - p y + 1 at y = 1/s
            b, (a, q, r) = s * s, other
            p = (1 - a) / s + s
        pt = (a, b, p, q, r)
        if cgs.locate(Params.unchecked(*pt)) != cgs.OUTSIDE_S:
            return pt


@pytest.mark.parametrize("axis", ["y=0", "x=0"])
def test_solutions_on_an_axis(axis):
    rng = random.Random(12)
    for _ in range(300):
        _check_point(_on_axis_points(rng, axis))
