"""Gao et al.'s Section 3.4 remainder (p3p.papers.experiments.gao_slice): (15), (16), (17), Table 2,
Fig. 2's remarks and CASSC's residual, each against exact counts or exact polynomial identities."""

from fractions import Fraction as F

from p3p.exact import count_physical_solutions
from p3p.papers.experiments import gao_slice
from p3p.papers.experiments.gao_section_3_4 import count_16


def test_the_complete_statement_of_16_at_the_named_points():
    for p, q in ((F(0), F(-1)), (F(1, 2), F(0)), (F(1), F(3, 2)), (F(5, 4), F(1))):
        assert gao_slice.one_positive_16(p, q) and count_16(p, q) == 1
    assert not gao_slice.one_positive_16(F(1), F(-1, 2)) and count_16(F(1), F(-1, 2)) == 0
    # the whole problem agrees where (17) adds nothing (q < 1): one solution at (0, −1)
    assert count_physical_solutions((1, 1, 0, -1, -1)).count == 1


def test_15_and_17_as_printed_and_as_they_must_read():
    eq15, eq17 = gao_slice._system_claims()
    assert not eq15.agrees and eq15.ours["(16) a component of (15) with qxy"]
    assert not eq15.ours["(16) a component of (15) as printed"]
    assert not eq17.agrees and eq17.ours["printed R1 = resultant(g1, qx − 1 − t)"]
    assert eq17.ours["printed R2 = resultant(g1, x(qx − 1) − t)"] and not eq17.ours["printed R1 = resultant(g1, qx + 1 − t)"]


def test_table_2_regenerated():
    single = gao_slice._table_2_claim(1500, 3).ours["regenerated"]
    assert single["1"] == "(16)" and single["3"] == single["4"] == "(16) and (17)"
    assert sorted(v for k, v in single.items() if k.startswith("2")) == ["(16)", "(16)", "(17)"]


def test_likelihood_and_residual():
    import numpy as np

    from p3p.papers.experiments.fig2 import likelihood_on_slice

    shares = likelihood_on_slice(np.array([[1, 1, 1, 2], [-1, 3, 1, 4]]))
    assert shares["shares"][1] == round(4 / 7, 4) and shares["1 most likely, then 2, 3, 4"] is False  # 2, 3, 4 tie
    scenes = gao_slice.likelihood_on_scenes(60, 1, 60.0)
    assert abs(sum(scenes["shares"].values()) - 1) < 1e-9 and scenes["shares"][2] > scenes["shares"][1]
    assert gao_slice._residual_claim(10, 2).ours["parameter_sets"] == 10


def test_the_appendix_coefficients_term_by_term():
    from p3p.papers.experiments import appendix_polys

    claims = {c.id: c for c in appendix_polys.run()[0]}
    assert all(claims[f"gao2003.appendix.{k}"].agrees for k in ("a0", "a1", "a3", "a4", "b0"))
    a2 = claims["gao2003.appendix.a2"].ours
    assert not a2["equal"] and sorted(a2["derived, not printed"]) == ["-1·b·p·q·r", "1·b^2·p^2"]
    assert a2["class"].startswith("ambiguous")
    assert appendix_polys.with_products("br^2a+2(a-b)q") == "b*r^2*a+2*(a-b)*q"
