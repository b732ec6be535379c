"""Zhou & Wang 2016, Section 5, statement by statement: the derived quantities, the verdicts
the exact computation gives, the counterexamples recomputed by the oracle, the command line."""

import json

import pytest
from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from p3p.exact import Params, count_physical_solutions
from p3p.exact.sequences import rsgdl, sign_changes
from p3p.papers.__main__ import main
from p3p.papers.experiments import zw_criteria as zw
from p3p.papers.zw_printed_criteria import CASES, case_analysis, missing_patterns, statements

X = fmpq_poly([0, 1])


@pytest.fixture(scope="module")
def claims():
    cs, _ = zw.run(n=20, seed=7)
    return {c.id: c for c in cs}


def test_branch_11_quantities_are_derived():
    ctx = fmpq_mpoly_ctx.get(("x", "y", "a", "b", "q"), "lex")
    x, y, a, b, q = ctx.gens()
    p1 = (1 - a) * y * y - a * x * x + 1  # p = r = 0
    p2 = (1 - b) * x * x - b * y * y - q * x + 1
    f11 = (a + b - 1) * x * x + (1 - a) * q * x + a - b - 1
    g11 = (1 - b) * x * x - q * x + 1
    assert b * p1 + (1 - a) * p2 == -f11 and p2 == g11 - b * y * y
    at = (fmpq(5, 2), fmpq(1), fmpq(14, 9))  # Example 5.5 P2
    assert zw.f11(*at) == fmpq_poly([at[0] - at[1] - 1, (1 - at[0]) * at[2], at[0] + at[1] - 1])
    assert zw.g11(at[1], at[2]) == fmpq_poly([1, -at[2], 1 - at[1]])


def test_the_case_lists_by_proposition_3_7():
    assert all("count" in case_analysis(c) for c in CASES["cor5.1"] + CASES["cor5.6"])
    assert not missing_patterns("cor5.6", "zw2016.cor5.6.iii") and not missing_patterns("cor5.1", "zw2016.cor5.1.ii")
    assert missing_patterns("cor5.9", "zw2016.cor5.9.ii") == [(3, 3, 3, 3)]
    iv = {c.id: case_analysis(c) for c in CASES["cor5.9"] if c.group == "zw2016.cor5.9.iv"}
    assert "empty" in iv["zw2016.cor5.9.iv.3"] and iv["zw2016.cor5.9.iv.4"]["count"] == 0
    assert len({s.id for s in statements()}) == len(statements())


def test_y3_is_one_over_p_on_branch_12():
    assert all(zw.y3_identity().values())


def test_the_verdicts(claims):
    v = {i: c.ours["verdict"] for i, c in claims.items() if isinstance(c.ours, dict) and "verdict" in c.ours}
    assert "unexercised" not in v.values()
    for cid in ("zw2016.cor5.1.i", "zw2016.cor5.1.ii.4", "zw2016.thm5.3", "zw2016.thm5.4.1", "zw2016.thm5.4.2",
                "zw2016.cor5.6.i", "zw2016.cor5.9.iv.1", "zw2016.thm5.12.i", "zw2016.case1.branch10", "zw2016.case1.branch2",
                "zw2016.cor5.9.iv.corrected", "zw2016.cor5.10.3.2.corrected.a", "zw2016.cor5.7.3.1.corrected.a",
                "zw2016.thm5.12.ii.1.corrected", "zw2016.sec5.5.F2", "zw2016.sec5.5.two", "zw2016.sec5.5.one.3", "zw2016.sec5.5.y3", "zw2016.sec5.6.factor"):
        assert v[cid] == "sound", cid
    for cid in ("zw2016.cor5.1.ii.complete", "zw2016.cor5.6.iii.complete", "zw2016.thm5.3.complete",
                "zw2016.cor5.9.iv.corrected.complete", "zw2016.thm5.12.ii.corrected.complete",
                "zw2016.thm5.12.iii.corrected.complete", "zw2016.cor5.10.3.2.corrected.complete",
                "zw2016.sec5.5.two.complete", "zw2016.sec5.5.one.complete"):
        assert v[cid] == "complete", cid
    for cid in ("zw2016.cor5.9.iv.3", "zw2016.cor5.9.ii.4", "zw2016.thm5.12.ii.1", "zw2016.thm5.12.ii.2",
                "zw2016.thm5.12.iii.6", "zw2016.cor5.10.1.4", "zw2016.cor5.10.1.2.b", "zw2016.thm5.12.iii.8",
                "zw2016.sec5.5.one.2"):
        assert v[cid] == "empty", cid
    assert {i for i, x in v.items() if x == "wrong" and ".vs." not in i} == {
        "zw2016.cor5.7.3.1.a", "zw2016.cor5.10.3.2.a", "zw2016.cor5.10.3.2.b",
        "zw2016.cor5.9.iv.4", "zw2016.cor5.9.iv.7", "zw2016.cor5.9.iv.14", "zw2016.cor5.9.iv.15", "zw2016.cor5.9.iv.16"}
    assert {i for i, x in v.items() if x == "incomplete"} >= {
        "zw2016.cor5.9.ii.complete", "zw2016.cor5.9.iii.complete", "zw2016.cor5.9.iv.complete",
        "zw2016.thm5.12.ii.complete", "zw2016.thm5.12.iii.complete", "zw2016.cor5.10.3.2.complete"}
    assert not claims["zw2016.ex5.13.P3.x2"].agrees and claims["zw2016.ex5.13.P3.x2"].ours == "1/2"
    assert all(claims[f"zw2016.ex5.13.P2.{k}"].agrees for k in ("x1", "C", "D", "F", "x2"))


def _point(ce):
    return tuple(fmpq(*map(int, (ce[k] + "/1").split("/")[:2])) for k in "abpqr")


@pytest.mark.parametrize("cid", ["zw2016.cor5.9.iv.4", "zw2016.cor5.9.iv.7", "zw2016.cor5.9.iv.14"])
def test_a_wrong_case_has_a_verifiable_counterexample(claims, cid):
    ce = claims[cid].ours["counterexample"]
    pt = _point(ce)
    assert count_physical_solutions(Params.of(pt)).count == ce["count"] == 0  # the case claims 1
    s = next(s for s in statements() if s.id == cid)
    assert s.holds(zw._qlin(pt, 8)) and claims[cid].command == "p3p classify " + " ".join(map(str, pt))


def test_an_incomplete_list_has_a_point_no_item_covers(claims):
    ce = claims["zw2016.thm5.12.iii.complete"].ours["counterexample"]
    pt = _point(ce)
    assert count_physical_solutions(Params.of(pt)).count == 1
    Q = zw._q12(pt)
    assert not any(s.holds(Q) for s in statements() if s.group == "zw2016.thm5.12.iii" and not s.replaces)


def test_corollary_5_7_row_3_1_as_printed_is_wrong():
    # Card_R(f) = 1 (l1 = 4, v1 = 1), and the root has g < 0: the printed first alternative claims C^(1,1)(g > 0).
    f, g = X ** 3 + X ** 2 + X + 1, fmpq_poly([-3])
    s1 = rsgdl(f, fmpq_poly([1]))
    assert (sum(1 for s in s1 if s), sign_changes(s1)) == (4, 1)
    Q = zw._qpoly((f, g))
    assert Q["card"] == 1 and Q["jg"] == 0


def test_corollary_5_10_row_3_2_is_row_3_1_again():
    f, g = (X - 1) * (X - 2) * (X * X + 1), fmpq_poly([1])  # two real roots, g > 0 at both
    Q = zw._qpoly((f, g))
    assert (Q["l2"], Q["v2"], Q["card"], Q["jg"]) == (5, 1, 2, 2)  # 3.2's first alternative, and 2 roots with g > 0


def test_the_command_line(capsys):
    assert main(["zw-criteria", "--n", "10", "--only", "zw2016.cor5.2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out and all(c["id"].startswith("zw2016.cor5.2") for c in out)
    assert main(["zw-criteria", "--n", "10", "--only", "zw2016.thm5.3"]) == 0
    assert "| zw2016.thm5.3 | sound |" in capsys.readouterr().out


def test_beside_gao_on_the_same_slice(claims):
    assert claims["zw2016.thm5.3.vs.gao2003.thm3.2.3"].ours["verdict"] == "sound"
    c = claims["zw2016.thm5.4.vs.gao2003.thm3.2.6-7"]
    assert c.ours["verdict"] == "wrong" and c.ours["right"] == "Zhou & Wang"
    ce = c.ours["counterexample"]
    assert count_physical_solutions(Params.of(_point(ce))).count == ce["count"] and (ce["count"] == 1) == ce["zw_says_one"]
