"""p3p reproduce --quick: every claim id, and the verdicts the exact computation gives."""

import json

import pytest

from p3p.cli import main


@pytest.fixture(scope="module")
def claims(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro")
    assert main(["reproduce", "--quick", "--out", str(out)]) == 0
    data = json.loads((out / "claims.json").read_text())
    assert (out / "report.md").is_file()
    for png in ("gao2003_fig2.png", "gao2003_fig2_regions.png", "gao2003_fig3a.png", "gao2003_fig3b.png", "gao2003_counts.png"):
        assert (out / png).stat().st_size > 10_000
    return {c["id"]: c for c in data}


def test_every_claim_has_its_fields(claims):
    for c in claims.values():
        assert set(c) == {"id", "source", "statement", "paper", "ours", "agrees", "command"}
    ids = set(claims)
    examples = {f"zw2016.ex{e}.P{k}" for e, n in (("5.5", 2), ("5.8", 3), ("5.11", 4), ("5.13", 3), ("5.14", 4)) for k in range(1, n + 1)}
    assert examples <= ids and {i + ".branch" for i in examples} <= ids
    assert {f"zw2016.thm4.1.branch{k}" for k in range(1, 14)} <= ids
    signs = {f"zw2016.ex{e}.P{k}.signs" for e, n in (("5.5", 2), ("5.8", 3), ("5.11", 4)) for k in range(1, n + 1)}
    assert signs <= ids
    assert {"gao2003.S1", "gao2003.S2", "gao2003.S3", "gao2003.fig2", "gao2003.fig3a", "gao2003.fig3b",
            "gao2003.residual", "gao2003.timing", "gao2003.eq16.one", "gao2003.eq16.two", "gao2003.eq17"} <= ids
    assert {f"gao2003.sec3.4.{k}" for k in ("one", "two", "three", "four")} <= ids
    assert {"gao2003.thm9", "gao2003.thm9.unique", "gao2003.lemma8", "gao2003.lemma8.A"} <= ids
    # Zhou & Wang's Section 5, statement by statement (python -m p3p.papers zw-criteria)
    assert {"zw2016.case1.branch1", "zw2016.case1.branch2", "zw2016.case1.branch10", "zw2016.cor5.1.i", "zw2016.cor5.1.ii.4",
            "zw2016.cor5.1.ii.complete", "zw2016.cor5.2.1.2.b", "zw2016.thm5.3", "zw2016.thm5.4.1", "zw2016.thm5.4.2",
            "zw2016.cor5.6.iii.10", "zw2016.cor5.7.3.1.a", "zw2016.cor5.9.iv.17", "zw2016.cor5.9.iv.complete",
            "zw2016.cor5.9.iv.corrected", "zw2016.cor5.10.4.1.b", "zw2016.thm5.12.i", "zw2016.thm5.12.ii.6",
            "zw2016.thm5.12.iii.11", "zw2016.thm5.12.ii.1.corrected", "zw2016.sec5.5.F2", "zw2016.sec5.5.y3.inverse_p",
            "zw2016.sec5.6.factor", "zw2016.ex5.13.P3.x2", "zw2016.thm5.4.vs.gao2003.thm3.2.6-7"} <= ids


def test_the_verdicts_are_the_exact_ones(claims):
    wrong = {i for i, c in claims.items() if not c["agrees"]}
    # Zhou & Wang 5.8 P1 and P2, Gao's Section 3.4 on the line q = 1 and on p = 1 and
    # p = 3 − 4/q² for the components (docs/errata.md).
    assert {"zw2016.ex5.8.P1", "zw2016.ex5.8.P2", "gao2003.fig2", "gao2003.sec3.4.one", "gao2003.eq16.one",
            "gao2003.eq17"} <= wrong
    assert not wrong & {"gao2003.sec3.4.two", "gao2003.sec3.4.three", "gao2003.sec3.4.four", "gao2003.eq16.two"}
    assert claims["gao2003.sec3.4.one"]["ours"]["verdict"] == "incomplete"
    assert claims["gao2003.sec3.4.one"]["ours"]["counterexample"]["q"] == "1"
    assert claims["gao2003.eq17"]["ours"]["verdict"] == "wrong"
    # Section 5: Lemma 8 is false (a count of 2 under its hypothesis), Theorem 9 holds.
    assert {"gao2003.lemma8", "gao2003.lemma8.A"} <= wrong and claims["gao2003.lemma8"]["ours"]["counterexample"]["count"] == 2
    assert claims["gao2003.thm9"]["agrees"] and claims["gao2003.thm9.unique"]["agrees"]
    assert not {i for i in wrong if i.startswith("zw2016.thm4.1") or i.endswith(".branch")}
    # Of the four sign-list differences of the OCR text, 5.5 P1 and 5.11 P2 are damage by the
    # text extraction (their evidence recomputed), 5.8 P1 and P2 misprints of the paper.
    assert {i for i in wrong if i.endswith(".signs")} == {"zw2016.ex5.8.P1.signs", "zw2016.ex5.8.P2.signs"}
    assert all(claims[f"zw2016.ex{e}.signs.extraction"]["agrees"] for e in ("5.5.P1", "5.11.P2"))
    assert claims["zw2016.ex5.8.P1"]["ours"] == 0 and claims["zw2016.ex5.11.P4"]["ours"] == 4
    assert {"zw2016.cor5.7.3.1.a", "zw2016.cor5.9.iv.4", "zw2016.cor5.10.3.2.a", "zw2016.cor5.9.iv.complete",
            "zw2016.thm5.12.ii.complete", "zw2016.ex5.13.P3.x2"} <= wrong
    assert not wrong & {"zw2016.cor5.1.ii.complete", "zw2016.cor5.6.iii.complete", "zw2016.thm5.12.i", "zw2016.thm5.3",
                        "zw2016.cor5.9.iv.corrected", "zw2016.thm5.12.ii.corrected.complete", "zw2016.sec5.5.y3"}
    assert claims["zw2016.cor5.9.iv.4"]["ours"]["counterexample"]["count"] == 0
    assert claims["zw2016.thm5.12.ii.1"]["ours"]["verdict"] == "empty"
    assert "(q, p) = (1," in claims["gao2003.fig2"]["ours"]
    assert [claims[f"gao2003.S{k}"]["ours"] for k in (1, 2, 3)] == [1, 4, 1]
    assert claims["gao2003.residual"]["agrees"] and claims["gao2003.fig3a"]["agrees"]


def test_gao_criteria_cassc_and_the_margin_are_in(claims):
    ids = set(claims)
    assert {"gao2003.thm3.1.1", "gao2003.thm3.2.12", "gao2003.thm4.2.1", "gao2003.thm5.3.2", "gao2003.thm6.1",
            "gao2003.eq13", "gao2003.eq13.corrected"} <= ids
    assert {f"gao2003.sec5.1.{k}" for k in ("J", "H1", "H2", "K1", "K2", "I1", "I2")} <= ids
    wrong = {i for i, c in claims.items() if not c["agrees"]}
    assert {"gao2003.eq13", "gao2003.thm3.2.2", "gao2003.thm4.3.1", "gao2003.thm6.3.1"} <= wrong
    assert not wrong & {"gao2003.eq13.corrected", "gao2003.thm5.1", "gao2003.thm4.1", "gao2003.sec5.1.J"}
    for name, verdict in (("S1", "critical"), ("S2", "critical"), ("S3", "stable")):
        assert claims[f"gao2003.{name}.{verdict}"]["agrees"]
    assert {"gao2003.cassc.S1", "gao2003.cassc.S2"} <= wrong  # the float rules pick wrong components and counts
    assert claims["p3p.margin.sound"]["agrees"] and claims["p3p.margin.border"]["agrees"]


def test_each_alternative_and_each_part_has_one_verdict(claims):
    """Gao's alternatives are sound, wrong or empty; their lists' completeness is a claim per part."""
    for cid, c in claims.items():
        if cid.startswith(("gao2003.thm3", "gao2003.thm4", "gao2003.thm5", "gao2003.thm6")) and "verdict" in c["ours"]:
            kinds = ("complete", "incomplete") if ".part" in cid else ("sound", "wrong", "empty")
            assert c["ours"]["verdict"] in kinds, (cid, c["ours"]["verdict"])
            assert c["agrees"] == (c["ours"]["verdict"] in ("sound", "empty", "complete"))
    assert claims["gao2003.thm3.2.10"]["ours"]["verdict"] == "wrong"
    assert claims["gao2003.thm3.1.2"]["ours"]["verdict"] == "empty"
    assert {f"gao2003.thm3.part{k}" for k in (1, 2)} | {f"gao2003.thm6.part{k}" for k in (1, 2, 3)} <= set(claims)
    for cid in ("gao2003.thm3.2.1", "gao2003.thm3.2.3", "gao2003.thm3.2.8", "gao2003.thm3.2.9"):
        assert claims[cid]["agrees"], cid


def test_section_3_4_and_4_statements(claims):
    wrong = {i for i, c in claims.items() if not c["agrees"]}
    assert {"gao2003.eq15", "gao2003.eq17.component", "gao2003.table2", "gao2003.fig2.likelihood.scenes"} <= wrong
    assert not wrong & {"gao2003.eq16.one.complete", "gao2003.fig2.likelihood", "gao2003.residual.cassc",
                        "gao2003.lemma8.repaired"}
    assert claims["gao2003.table2"]["ours"]["regenerated"]["2 (1 < q < 2, L1 < p < 2)"] == "(17)"
    assert {i for i in wrong if i.startswith("gao2003.appendix.")} == {"gao2003.appendix.a2"}
