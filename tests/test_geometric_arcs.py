"""Gao et al. 2003, Section 5.1: the exact arc intersections and the printed existence conditions."""

from __future__ import annotations

import math
import random
from fractions import Fraction as F

import pytest

from p3p.papers import gao_geometric as geometric
from p3p.papers.experiments import geometric as experiment


def _angle_at(X, P, Q) -> float:
    u = (float(P[0] - X[0]), float(P[1] - X[1]))
    v = (float(Q[0] - X[0]), float(Q[1] - X[1]))
    return math.acos((u[0] * v[0] + u[1] * v[1]) / math.hypot(*u) / math.hypot(*v))


def test_angle_arithmetic_is_exact_with_turns():
    right = geometric.Angle(F(0), F(1))  # π/2
    assert float(right + right + right + right) == pytest.approx(2 * math.pi)
    assert not (right + right + right + right < geometric.Angle.full_turn())
    assert right + right + right < geometric.Angle.full_turn()
    with pytest.raises(ValueError):
        geometric.Angle(F(1), F(1))


def test_each_intersection_sees_the_sides_under_the_given_angles():
    rng = random.Random(5)
    seen = set()
    for _ in range(400):
        A, B, C, beta, gamma, _ = experiment._plane_sample(rng, boundary=False)
        for name, X in geometric.arc_intersections(A, B, C, beta, gamma).items():
            if X is None:
                continue
            seen.add(name)
            assert _angle_at(X, A, B) == pytest.approx(float(gamma), abs=1e-9)
            assert _angle_at(X, A, C) == pytest.approx(float(beta), abs=1e-9)
            # J, H lie across AB from C; K, I on C's side. J, K across AC from B; H, I on B's side.
            assert (geometric._side(A, B, X) == geometric._side(A, B, C)) == (name in "KI")
            assert (geometric._side(A, C, X) == geometric._side(A, C, B)) == (name in "HI")
    assert seen == set("JHKI")


def test_the_printed_conditions_hold_on_a_sample_with_boundary_cases():
    claims, _ = experiment.section_5_1(3000)
    assert {c.id for c in claims} == {f"gao2003.sec5.1.{k}" for k in ("J", "H1", "H2", "K1", "K2", "I1", "I2", "I.mixed")}
    for c in claims:
        assert c.ours["verdict"] == "correct", c
        assert c.ours["points"] > 100
