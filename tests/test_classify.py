"""p3p.classify: every method fills the same Classification, and they agree."""

from fractions import Fraction as F

import numpy as np
import pytest

import p3p
from p3p.exact.system import Params


@pytest.mark.parametrize(
    "params",
    [(1, 2, "3/2", 1, "1/2"), (1, 1, "3/2", "3/2", "4/3"), (1, "1/2", 0, "-7/4", 0), (1, 1, "5/4", "6/5", 1), ("0.6", "0.5", 0, 0, 0)],
)
def test_methods_agree(params):
    a, b = p3p.classify(params, method="cgs"), p3p.classify(params, method="oracle")
    assert (a.count, a.multiplicities, a.complex_count, a.branch, a.cgs_branch) == (
        b.count,
        b.multiplicities,
        b.complex_count,
        b.branch,
        b.cgs_branch,
    )
    assert a.method == "cgs" and b.method == "oracle" and a.sign_lists and not b.sign_lists
    g = p3p.classify(params, method="gao")
    assert (g.count, g.multiplicities, g.complex_count, g.branch, g.cgs_branch) == (
        b.count, b.multiplicities, b.complex_count, b.branch, b.cgs_branch)
    assert 1 <= g.component <= 10 and 1 <= g.triangular_set <= 11 and g.gao_steps


def test_instance_with_rational_cosines():
    bearings = np.array([[F(3, 5), F(4, 5), 0], [0, F(3, 5), F(4, 5)], [F(4, 5), 0, F(3, 5)]], dtype=object)
    points = np.array([[0, 0, 5], [1, 0, 6], [0, 2, 7]], dtype=object)
    by_instance = p3p.classify((bearings, points))
    by_params = p3p.classify(p3p.exact_params_from_correspondences(bearings, points))
    assert by_instance.count == by_params.count and by_instance.branch == by_params.branch
    assert by_instance.params == by_params.params


def test_algebraic_points_outside_the_geometric_box():
    # a CGS is over C: b < 0 or |p| > 2 is classified when asked for explicitly (Params.unchecked).
    point = Params.unchecked(2, -1, 3, "1/2", "1/3")
    c = p3p.classify(point)
    assert c.params == point
    assert c.count == p3p.count_physical_solutions(point).count == p3p.classify(point, method="oracle").count


BAD_PARAMETERS = [
    ((-1, 1, 1, 1, 1), "a must be > 0"),
    ((1, 0, 1, 1, 1), "b must be > 0"),
    ((1, 1, -3, 1, 1), "p must lie in"),
    ((1, 1, 1, "5/2", 1), "q must lie in"),
    ((1, 1, 1, 1, 2.5), "r must lie in"),
    ((1, 1, float("nan"), 1, 1), "p must be finite"),
    ((1, 1, "x", 1, 1), "p must be a rational"),
    ((1, 1, 1, 1), "five parameters"),
    ({"a": 1, "b": 1, "p": 1, "q": 1}, "missing"),
]


@pytest.mark.parametrize("values, message", BAD_PARAMETERS)
def test_every_entry_point_raises_value_error_naming_the_argument(values, message):
    from p3p.exact import cgs, gao

    entry_points = [
        p3p.classify,
        lambda v: p3p.classify(v, method="oracle"),
        lambda v: p3p.classify(v, method="gao"),
        p3p.count_physical_solutions,
        p3p.Params.of,
        cgs.branch_of,
        cgs.count_by_cgs,
        cgs.cgs_count,
        cgs.complex_count,
        cgs.locate,
        gao.count_by_gao,
        gao.component_of,
    ]
    for entry in entry_points:
        with pytest.raises(ValueError, match=message):
            entry(values)


def test_errors():
    with pytest.raises(ValueError, match="method"):
        p3p.classify((1, 1, 1, 1, 1), method="gao-later")
    with pytest.raises(ValueError, match="coplanar"):
        p3p.classify((1, 1, 2, 2, 2))
    coplanar = p3p.classify((1, 1, 2, 2, 2), method="oracle")
    assert coplanar.branch == "outside S" and coplanar.count == 1 and coplanar.multiplicities == [4]
