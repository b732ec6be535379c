"""The certified stability margin: sound against the oracle, 0 exactly on the border."""

from __future__ import annotations

import itertools
import random

import numpy as np
import pytest
from flint import fmpq

import p3p
from p3p.scenes import random_scene
from p3p.exact import cgs, count_physical_solutions
from p3p.exact.margin import stability_margin
from p3p.exact.system import Params
from p3p.papers.experiments import stability_margin as experiment


def test_perturbations_inside_the_margin_keep_the_count():
    rng = random.Random(1)
    for pt, prm in itertools.islice(experiment.random_points(rng, in_s=False), 120):
        m = stability_margin(prm)
        if cgs.branch_of(prm) != 8:
            assert m.rho == 0 and m.reason
            continue
        assert m.rho > 0 and m.count == count_physical_solutions(prm).count
        inside = m.rho * fmpq(999, 1000)
        for _ in range(6):
            q = tuple(x + inside * rng.choice([-1, 1]) for x in pt)
            try:
                assert count_physical_solutions(Params.of(q)).count == m.count, (pt, q)
            except ValueError:
                pass  # left the parameter domain


def test_huge_height_points_get_the_same_margin_by_both_routes():
    # Parameters within 10^-200 of short rationals: eliminants of ~2,000-bit height, whose
    # real roots the Sturm route isolates (the margin's count-only certificate needs no
    # other); FLINT's complex roots give the same margin.
    from p3p.exact import algebraic

    pts = [tuple(fmpq(v) + fmpq(k + 1, 10**200) for k, v in enumerate(base))
           for base in [("1", "1", "3/2", "3/2", "4/3"), ("7/10", "6/5", "1/2", "-3/10", "1"), ("6/5", "1/2", "1", "1", "1/5")]]
    old = algebraic.STURM_HEIGHT_BITS
    try:
        algebraic.STURM_HEIGHT_BITS = 10**9
        by_flint = [stability_margin(pt) for pt in pts]
    finally:
        algebraic.STURM_HEIGHT_BITS = old
    by_sturm = [stability_margin(pt) for pt in pts]
    assert [(m.rho, m.count) for m in by_sturm] == [(m.rho, m.count) for m in by_flint]
    assert all(m.rho > 0 for m in by_sturm) and {m.count for m in by_sturm} >= {4}


def test_huge_height_points_fall_back_to_all_solutions_unless_they_cluster(monkeypatch):
    # Where the count-only certificate fails, the four tracked solutions decide: at a huge
    # height with separated roots FLINT's complex roots are computed then, as on its route;
    # where Mahler's bound lets the roots cluster (FLINT may take minutes), ρ = 0 and why.
    from p3p.exact import algebraic, margin

    clustered = stability_margin((10**400, fmpq(1, 10**400), fmpq(1, 2), fmpq(1, 3), fmpq(1, 4)))
    assert clustered.rho == 0 and "may lie within 2^-700" in clustered.reason
    monkeypatch.setattr(margin._CountCertificate, "certify", lambda self, box, rho: False)
    pt = tuple(fmpq(v) + fmpq(k + 1, 10**200) for k, v in enumerate(("7/10", "6/5", "1/2", "-3/10", "1")))
    by_sturm = stability_margin(pt)
    monkeypatch.setattr(algebraic, "STURM_HEIGHT_BITS", 10**9)
    by_flint = stability_margin(pt)
    assert by_sturm.rho == by_flint.rho > 0 and len(by_sturm.solutions) == len(by_flint.solutions) == 4


def test_the_border_gets_zero():
    rng = random.Random(2)
    kinds = set()
    for kind, pt in experiment.border_points(rng, 60):
        m = stability_margin(pt)
        assert m.rho == 0 and m.critical, (kind, pt)
        kinds.add(kind)
    assert kinds == {"double solution", "solution on an axis", "a₀ = 0", "p = r = 0", "b₀ = 0"}


def test_gao_s1_s2_s3():
    s1, s2, s3 = (stability_margin(v) for v in [(0.6, 0.5, 0, 0, 0), (1, 1, 1.2, 1.3, 1.2), (1.35, 1.65, 1.2, 1.67, 1.0)])
    assert s1.rho == 0 and "branch 11" in s1.reason
    assert s2.rho == 0 and "branch 13" in s2.reason
    assert s3.rho > fmpq(1, 1000) and s3.count == 1


def test_instance_margin_in_angles_and_side_ratios():
    rng = np.random.default_rng(4)
    sc = random_scene(rng)
    m = stability_margin(sc.bearings, sc.points)
    assert m.coordinates == "instance" and m.rho > 0 and m.count == p3p.exact_pose_count(sc.bearings, sc.points)
    # rotate bearing C by 0.99·ρ about the axis B × C: the angle at the camera between the
    # rays changes by that much at most, the side ratios not at all
    rho = float(m.rho) * 0.99
    b, c = sc.bearings[1], sc.bearings[2]
    axis = np.cross(b, c) / np.linalg.norm(np.cross(b, c))
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    Rot = np.eye(3) + np.sin(rho) * K + (1 - np.cos(rho)) * K @ K
    moved = sc.bearings.copy()
    moved[2] = Rot @ c
    assert p3p.exact_pose_count(moved, sc.points) == m.count


def test_classification_carries_the_margin():
    c = p3p.classify((1, 2, "7/5", "1/2", "1/2"), method="gao")
    assert c.margin.rho > 0 and not c.critical
    assert p3p.classify((1, 1, 1, 1, 0), method="oracle").critical


def test_bad_calls():
    with pytest.raises(TypeError):
        stability_margin(1, 2, 3)
    with pytest.raises(ValueError):
        stability_margin((1, 1, 3, 0, 0))
