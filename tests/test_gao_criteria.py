"""Gao et al.'s printed criteria (Theorems 3–6, (13)) and our corrections, checked against the oracle.

Each alternative is judged by itself (``python -m p3p.papers gao-criteria``): ``wrong`` —
pinned here by its rational counterexample and re-judged exactly (it holds there and the
count differs); ``empty`` — its conditions exclude each other (the proof is in the record,
and Theorem 3's item 1.2 rests on polynomial identities checked here); ``sound`` otherwise.
Each part's list is judged for completeness (``gao2003.thm3.part2``): ``incomplete`` parts
are pinned by a point with the part's count that no alternative covers. A fresh, smaller
run must then give every verdict again.
"""

from __future__ import annotations

import random

import pytest
from flint import fmpq

from p3p.exact import gao
from p3p.exact.system import Params
from p3p.papers.experiments import gao_criteria
from p3p.papers.gao_printed_criteria import gao_b1, in_hypothesis, parity_empty, printed_criteria, quantities, thm3_1_2_identities

WRONG = {
    "gao2003.thm3.1.1": ('3', '2', '0', '9/8', '0'),
    "gao2003.thm3.2.2": ('1', '2', '0', '3/2', '0'),
    "gao2003.thm3.2.4": ('8/3', '5/3', '0', '0', '0'),
    "gao2003.thm3.2.5": ('1/6', '7/30', '0', '48/25', '0'),
    "gao2003.thm3.2.6": ('4', '3', '0', '1', '0'),
    "gao2003.thm3.2.7": ('1/16', '5/8', '0', '7/4', '0'),
    "gao2003.thm3.2.10": ('25/12', '1/4', '0', '47/24', '0'),
    "gao2003.thm3.2.11": ('73/24', '2', '0', '5/12', '0'),
    "gao2003.thm3.2.12": ('1', '7/3', '0', '5/24', '0'),
    "gao2003.thm4.3.1": ('3/4', '3', '7/4', '4/3', '11/6'),
    "gao2003.thm4.3.2": ('3/4', '3', '7/4', '4/3', '11/6'),
    "gao2003.eq13": ('1/24', '1/12', '0', '5/3', '7/6'),
    "gao2003.thm6.2.2": ('5/3', '1833/21416', '2731/1368', '128453/64248', '2'),
    "gao2003.thm6.3.1": ('1/3', '544/815', '5/12', '407/326', '13/24'),
    "gao2003.thm6.3.3": ('416/125', '117/125', '-6/5', '8/5', '-24/13'),
    "gao2003.thm6.3.4": ('72/43', '72/43', '-1', '1', '-5/24'),
    "gao2003.thm6.3.5": ('11/8', '1000/1249', '37/64', '1402/1249', '5/4'),
    "gao2003.thm6.3.6": ('1/3', '544/815', '5/12', '407/326', '13/24'),
    "gao2003.thm6.3.7": ('2/3', '3663/8687', '179/192', '148747/104244', '-11/8'),
}
INCOMPLETE = {
    "gao2003.thm3.part1": ('11/12', '1/24', '0', '11/6', '0'),
    "gao2003.thm3.part2": ('7/3', '3', '0', '-1/3', '0'),
    "gao2003.thm3.part2.corrected": ('7/3', '3', '0', '-1/3', '0'),
    "gao2003.thm4.part2": ('1/2', '2', '29/24', '7/12', '3/2'),
    "gao2003.thm5.part2": ('344/389', '250/227', '4019/3112', '246/227', '1/2'),
    "gao2003.thm6.part1": ('11/4', '1127/20800', '-31/120', '2453/1248', '5/4'),
    "gao2003.thm6.part2": ('50/167', '2/7', '923/501', '11/7', '7/6'),
    "gao2003.thm6.part2.corrected": ('50/167', '2/7', '923/501', '11/7', '7/6'),
    "gao2003.thm6.part3": ('5/26', '1/2', '24/13', '0', '0'),
    "gao2003.thm6.part3.corrected": ('15/22', '15/22', '-4/3', '-4/3', '1/6'),
}
EMPTY = {"gao2003.thm3.1.2", "gao2003.thm4.2.3", "gao2003.thm5.2.3", "gao2003.thm6.2.1", "gao2003.thm6.2.3",
         "gao2003.thm6.2.5", "gao2003.thm6.3.2", "gao2003.thm6.3.8", "gao2003.thm6.3.9", "gao2003.thm6.3.10"}


def _pt(texts):
    return tuple(fmpq(*map(int, t.split("/"))) if "/" in t else fmpq(int(t)) for t in texts)


@pytest.mark.parametrize("sid", sorted(WRONG))
def test_each_wrong_alternative_at_its_counterexample(sid):
    j = gao_criteria.judge_point(sid, _pt(WRONG[sid]))
    assert j["hypothesis"] and j["holds"] and j["count"] != j["stated"], j


@pytest.mark.parametrize("part", sorted(INCOMPLETE))
def test_each_incomplete_part_at_its_gap(part):
    j = gao_criteria.judge_point(part, _pt(INCOMPLETE[part]))
    assert j["hypothesis"] and not j["holds"] and j["count"] == j["stated"], j


def test_the_empty_regions_proofs():
    assert thm3_1_2_identities()
    assert parity_empty(3, (2, 2, 2)) and parity_empty(4, (3, 3, 3)) and parity_empty(2, (1, 1, 1))
    assert not parity_empty(4, (3, 3, 4)) and not parity_empty(3, (1, 1, 3))
    assert {s.id for s in printed_criteria() if s.empty} == EMPTY


def test_a_fresh_smaller_sample_gives_the_same_verdicts():
    """Another seed and n = 300 (the samplers widen until each region is met): every verdict of
    the default run again, and every region reached but one (its proof stands)."""
    claims, _ = gao_criteria.run(300, seed=77)
    by_id = {c.id: c.ours for c in claims}
    for cid, ours in by_id.items():
        if cid in WRONG:
            assert ours["verdict"] == "wrong", cid
        elif cid in INCOMPLETE:
            assert ours["verdict"] == "incomplete", cid
        elif cid in EMPTY:
            assert ours["verdict"] == "empty", cid
        else:
            assert ours["verdict"] in ("sound", "complete"), (cid, ours)
    assert {c for c, o in by_id.items() if "note" in o} == {"gao2003.thm4.3.3"}


def test_the_samplers_reach_the_special_strata():
    """A triple root, two double roots and a quadruple root of f₁."""
    rng = random.Random(5)
    triples = [gao_criteria.triple_point(rng) for _ in range(40)]
    bitangents = [gao_criteria.bitangent_point(rng) for _ in range(60)]
    quadruples = [gao_criteria.quadruple_point(rng) for _ in range(40)]
    for pts, want in ((triples, "triple"), (bitangents, "H1"), (quadruples, "a1_over_a0")):
        got = [pt for pt in pts if pt is not None and in_hypothesis("thm6", pt)]
        assert got and all(want in quantities("thm6", pt) for pt in got)


def test_the_ids_and_corrections_are_listed():
    ids = {s.id for s in printed_criteria()}
    assert {"gao2003.thm3.1.1", "gao2003.thm3.2.12", "gao2003.thm4.2.1", "gao2003.thm5.3.2", "gao2003.thm6.1",
            "gao2003.sec3.4.one", "gao2003.sec3.4.four", "gao2003.eq16.one", "gao2003.eq17", "gao2003.eq13"} <= ids
    assert len([s for s in printed_criteria() if s.id.startswith("gao2003.thm3.")]) == 15
    for s in printed_criteria():
        if s.replaces:
            assert s.replaces in ids and s.id == s.replaces + ".corrected"
    assert gao_criteria.part_id("gao2003.thm3.2") == "gao2003.thm3.part2"
    assert [m.id for m in gao_criteria.part_members("gao2003.thm3.part2.corrected")][1] == "gao2003.thm3.2.2.corrected"


def test_the_derived_b1_gives_y_on_the_main_component():
    rng = random.Random(3)
    checked = 0
    while checked < 40:
        pt = tuple(fmpq(rng.randint(1, 90), 30) for _ in range(2)) + tuple(fmpq(rng.randint(-59, 59), 30) for _ in range(3))
        prm = Params.of(pt)
        comp = gao.component_of(prm)
        if comp is None or comp.component != 1:
            continue
        a, b, p, q, r = pt
        f, g, _ = gao.specialize(gao.sets()[8], pt)
        b0 = b * ((a + b - 1) * p * p - (a - 1) * p * q * r + (a - b - 1) * r * r) ** 2
        # b0 y − b1 ≡ 0 (mod f) with y = −h0/c from our own set's g = c y + h0
        c, h0 = g[1], g[0]
        assert ((gao_b1(pt, f) * c + h0 * b0) % f).is_zero()
        checked += 1


def test_command_line(capsys):
    from p3p.papers.__main__ import main

    assert main(["gao-criteria", "--n", "30", "--only", "gao2003.thm3"]) == 0
    out = capsys.readouterr().out
    assert "gao2003.thm3.2.2" in out and "gao2003.thm3.part2" in out and "gao2003.thm4" not in out
    assert main(["gao-criteria", "--n", "0"]) == 2
