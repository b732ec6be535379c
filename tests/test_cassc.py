"""CASSC as printed and certified: Gao's three sets, the solutions against the oracle, instances."""

from __future__ import annotations

import itertools
import random

import numpy as np
import pytest

import p3p

from p3p.scenes import random_scene
from p3p.papers import cassc
from p3p.exact import count_physical_solutions
from p3p.exact.system import Params
from p3p.papers.experiments import cassc as experiment
from p3p.papers.experiments import stability_margin


@pytest.mark.parametrize("mode", cassc.STABILITY)
def test_gao_sets_s1_s2_critical_s3_stable(mode):
    s1, s2, s3 = (cassc.solve(v, stability=mode) for v in [(0.6, 0.5, 0, 0, 0), (1, 1, 1.2, 1.3, 1.2), (1.35, 1.65, 1.2, 1.67, 1.0)])
    assert not s1.stable and not s2.stable and s3.stable
    assert (s1.digits, s2.digits, s3.digits) == (40, 40, 16)
    assert [s.name for s in s3.steps] == ["S1", "S2", "S3", "S4", "S5"]
    assert s3.count == 1 and s1.count == 1 and s1.component == 9


def test_the_paper_rules_lose_two_of_four_solutions_at_s2():
    paper, certified = cassc.solve((1, 1, 1.2, 1.3, 1.2), stability="paper"), cassc.solve((1, 1, 1.2, 1.3, 1.2))
    assert count_physical_solutions((1, 1, 1.2, 1.3, 1.2)).count == certified.count == 4
    assert paper.count == 2 and paper.component == 8  # TS₈ alone: the x = p/r solutions lie in no printed set


def test_certified_solutions_enclose_the_oracle_s():
    rng = random.Random(5)
    for _, prm in itertools.islice(stability_margin.random_points(rng), 60):
        r = cassc.solve(prm)
        truth = count_physical_solutions(prm)
        assert r.count == truth.count == len(r.solutions)
        for sol in truth.solutions:
            x, y = sol.approx()
            assert any(X.contains(x) or abs(float(X.mid()) - x) < 1e-14 * max(1, abs(x)) for X, _ in r.solutions)
    for kind, pts in experiment._samples(30, 6).items():  # every lower-dimensional branch
        for pt in pts:
            r = cassc.solve(Params.unchecked(*pt))
            assert r.count == count_physical_solutions(Params.unchecked(*pt)).count == len(r.solutions), (kind, pt)


def test_digits_are_honoured():
    r = cassc.solve((1, 2, "7/5", "1/2", "1/2"), digits=60)
    assert r.digits == 60
    for x, y in r.solutions:
        assert x.rad() < 1e-59 * abs(float(x.mid())) + 1e-300


def test_an_instance_gets_poses():
    sc = random_scene(np.random.default_rng(8))
    B = sc.bearings / np.linalg.norm(sc.bearings, axis=1, keepdims=True)
    r = cassc.solve((B, sc.points), stability="paper")
    assert r.poses is not None and len(r.poses) == r.count
    assert min(np.abs(P.R - sc.R).max() for P in r.poses) < 1e-8


def test_errors():
    with pytest.raises(ValueError, match="stability"):
        cassc.solve((1, 1, 1, 1, 1), stability="fast")
    with pytest.raises(ValueError, match="digits"):
        cassc.solve((1, 1, 1, 1, 1), digits=0)
    with pytest.raises(ValueError, match="coplanar"):
        cassc.solve((1, 1, 2, 2, 2))


def test_parameters_of_any_size():
    # The paper's double-precision rules cannot read 10^400 (nor polynomials of 10^200):
    # a clear error; the certified algorithm decides such points exactly.
    for huge in (10**200, 10**400):
        with pytest.raises(ValueError, match="double precision"):
            cassc.solve((huge, 1, 1, 1, 1), stability="paper")
        r = cassc.solve((huge, 1, 1, 1, 1))
        assert r.count == 0 == count_physical_solutions((huge, 1, 1, 1, 1)).count and r.stable
    # Within 10^-200 of a four-solution point: eliminants of huge height (the exact Sturm
    # route of p3p.exact.algebraic) and the same four enclosures as FLINT's route gives.
    from fractions import Fraction

    from p3p.exact import algebraic

    pt = tuple(Fraction(v) + Fraction(k + 1, 10**200) for k, v in enumerate(("1", "1", "3/2", "3/2", "4/3")))
    by_sturm = cassc.solve(pt)
    old = algebraic.STURM_HEIGHT_BITS
    try:
        algebraic.STURM_HEIGHT_BITS = 10**9
        by_flint = cassc.solve(pt)
    finally:
        algebraic.STURM_HEIGHT_BITS = old
    assert by_sturm.count == by_flint.count == len(by_sturm.solutions) == 4
    for (x, y), (u, v) in zip(by_sturm.solutions, by_flint.solutions):
        assert x.overlaps(u) and y.overlaps(v)


def test_a_critical_instance_is_critical_and_counted_exactly():
    # The danger cylinder with integer bearings: their cosines are irrational, so CASSC runs on
    # a rational point inside their enclosures, which has another count; the instance's own
    # margin is 0, and the count is then the exact oracle's on the data.
    D = np.array([[5.0, 0, 0], [0, 5, 0], [-3, 4, 0]])
    b = D - [3, -4, 7]
    res = cassc.solve((b, D))
    assert not res.stable and res.margin == 0
    assert res.count == len(res.poses) == p3p.exact_pose_count(b, D) == 3
    with pytest.raises(p3p.InfiniteSolutions):
        cassc.solve((D - [4, 3, 0], D))  # on the circumcircle, in the plane
