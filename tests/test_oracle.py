"""The exact oracle on hand-checked instances, degenerate families and bad input."""

from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq

from p3p.exact import Params, count_physical_solutions

from families import circumcircle_in_plane, coplanar, leading_coefficient_zero, tangent


def test_accepts_every_exact_input_type():
    forms = [
        (1, 2, Fraction(7, 5), "1/2", fmpq(1, 2)),
        {"a": "1", "b": 2.0, "p": "1.4", "q": 0.5, "r": "0.5"},
        Params.of(1, 2, "7/5", "1/2", "1/2"),
    ]
    results = [count_physical_solutions(f) for f in forms]
    assert {r.count for r in results} == {2}
    assert results[1].params == results[2].params


def test_float_is_taken_at_its_exact_value():
    # 0.1 is not 1/10; the oracle classifies the instance the float denotes.
    res = count_physical_solutions((1, 2, 1.4, 0.5, 0.5))
    assert res.params.p == fmpq(*(1.4).as_integer_ratio())


@pytest.mark.parametrize(
    "params, message",
    [
        ((0, 1, 0, 0, 0), "a must be > 0"),
        ((1, -1, 0, 0, 0), "b must be > 0"),
        ((1, 1, 2.5, 0, 0), "p must lie in"),
        ((1, 1, 0, -3, 0), "q must lie in"),
        ((1, 1, 0, 0, "9/4"), "r must lie in"),
        ((1, 1, float("nan"), 0, 0), "p must be finite"),
        ((1, 1, 0, float("inf"), 0), "q must be finite"),
        ((1, 1, 0, 0), "expected five parameters"),
        ({"a": 1, "b": 1, "p": 0, "q": 0}, "missing"),
        ((1, 1, "zero", 0, 0), "p must be a rational"),
    ],
)
def test_bad_input_raises_value_error_naming_the_argument(params, message):
    with pytest.raises(ValueError, match=message):
        count_physical_solutions(params)


@pytest.mark.parametrize("bad", [(1, 1, None, 0, 0), (1, 1, 0j, 0, 0), (True, 1, 0, 0, 0), "1 1 0 0 0"])
def test_wrong_types_raise_type_error(bad):
    with pytest.raises(TypeError):
        count_physical_solutions(bad)


def test_equilateral_on_axis_hand_solved():
    # a = b = 1, p = q = r = 1 (60-degree rays, equilateral triangle): the camera at the
    # apex of a regular tetrahedron, x = y = 1. For a = b = 1, p = q = r = t the y-resultant
    # is -(t+1)(x-1)^2(x+1-t)(tx-x-1), here 2x(x-1)^2: degree 3, and x = 0 is not physical.
    res = count_physical_solutions((1, 1, 1, 1, 1))
    assert res.count == 1
    (sol,) = res.solutions
    (xl, xh), (yl, yh) = sol.box(80)
    assert xl <= 1 <= xh and yl <= 1 <= yh


def test_tangent_solution_has_multiplicity_two():
    rng = np.random.default_rng(3)
    seen = 0
    for _ in range(100):
        res = count_physical_solutions(tangent(rng))
        assert 2 in [s.multiplicity for s in res.solutions] or any(
            pt.multiplicity == 2 for pt in res.intersection.real_points()
        )
        seen += 2 in res.multiplicities
    assert seen > 0


def test_degree_drop_counts_three_complex_solutions():
    rng = np.random.default_rng(4)
    for _ in range(50):
        assert count_physical_solutions(leading_coefficient_zero(rng)).complex_count == 3


def test_coplanar_instances_are_counted_and_flagged():
    rng = np.random.default_rng(5)
    for _ in range(50):
        res = count_physical_solutions(coplanar(rng))
        assert res.coplanar and res.count is not None


def test_camera_on_circumcircle_has_infinitely_many_solutions():
    rng = np.random.default_rng(6)
    for _ in range(30):
        params = circumcircle_in_plane(rng)
        res = count_physical_solutions(params)
        assert res.coplanar and res.infinite and res.complex_count is None
        assert res.common_line is not None
        # The common line is a component of both conics.
        from p3p.exact.system import p3p_conics

        line = res.common_line
        for conic in p3p_conics(params):
            assert conic.to_mpoly().gcd(line.to_mpoly()).total_degree() == 1


def test_boxes_refine_to_requested_width_and_isolate():
    res = count_physical_solutions((1, 1, "3/2", "3/2", "4/3"))
    assert res.count == 4
    boxes = res.separate_boxes(100)
    for (xl, xh), (yl, yh) in boxes:
        assert xh - xl <= fmpq(1, 2**99) and yh - yl <= fmpq(1, 2**99)
    for i, bi in enumerate(boxes):
        for bj in boxes[i + 1 :]:
            assert bi[0][1] < bj[0][0] or bj[0][1] < bi[0][0] or bi[1][1] < bj[1][0] or bj[1][1] < bi[1][0]


def test_solutions_satisfy_the_system_to_high_precision():
    from flint import arb, ctx

    rng = np.random.default_rng(8)
    from families import generic

    for _ in range(200):
        params = generic(rng)
        res = count_physical_solutions(params)
        for sol in res.solutions:
            with ctx.workprec(200):
                a, b, p, q, r = (arb(v) for v in params.as_tuple())
                bx, by = sol.point.refine(150)
                p1 = (1 - a) * by**2 - a * bx**2 - p * by + a * r * bx * by + 1
                p2 = (1 - b) * bx**2 - b * by**2 - q * bx + b * r * bx * by + 1
                assert p1.contains(0) and p2.contains(0)
                assert abs(p1).upper() < 2**-100


def test_all_rays_equal_gives_a_quadruple_solution():
    from families import all_rays_equal

    rng = np.random.default_rng(9)
    for _ in range(50):
        res = count_physical_solutions(all_rays_equal(rng))
        if res.infinite:
            continue
        assert res.count == 1 and res.multiplicities == [4] and res.complex_count == 4
        (xl, xh), (yl, yh) = res.solutions[0].box(60)
        assert xl <= 1 <= xh and yl <= 1 <= yh
