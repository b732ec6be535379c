"""Gao et al.'s printed criteria (Theorems 3–6, (13)) and our corrections, checked against the oracle.

Every verdict other than ``correct`` that ``python -m p3p.papers gao-criteria`` reports
at its default size (docs/errata.md) is pinned here by its rational counterexample and
re-judged exactly: ``wrong`` — the statement holds there and the count differs;
``incomplete`` — the count is the stated one and no statement of its group holds. A smaller
run then must find every other statement correct.
"""

from __future__ import annotations

import random

import pytest
from flint import fmpq

from p3p.exact import gao
from p3p.papers.gao_printed_criteria import gao_b1, printed_criteria
from p3p.exact.system import Params
from p3p.papers.experiments import gao_criteria

B24 = ('7/6', '531900/11146037', '-9193/17712', '66334897/33438111', '1/3')
B36 = ('35/12', '6572115/2231963', '-4327/5760', '1475619/8927852', '-3/2')
EXPECTED = {
    "gao2003.thm3.1.1": ("wrong", ('8/3', '43/24', '0', '1/4', '0')),
    "gao2003.thm3.1.2": ("incomplete", ('13/24', '3/8', '0', '3/2', '0')),
    "gao2003.thm3.2.1": ("incomplete", ('7/6', '3/2', '0', '-3/8', '0')),
    "gao2003.thm3.2.2": ("wrong", ('17/24', '41/24', '0', '7/8', '0')),
    "gao2003.thm3.2.3": ("incomplete", ('7/6', '3/2', '0', '-3/8', '0')),
    "gao2003.thm3.2.4": ("wrong", ('53/24', '29/24', '0', '0', '0')),
    "gao2003.thm3.2.5": ("wrong", ('1/24', '161/193', '0', '-190/193', '0')),
    "gao2003.thm3.2.6": ("wrong", ('1', '7/12', '0', '17/12', '0')),
    "gao2003.thm3.2.7": ("wrong", ('1/9', '17/24', '0', '29/24', '0')),
    "gao2003.thm3.2.8": ("incomplete", ('7/6', '3/2', '0', '-3/8', '0')),
    "gao2003.thm3.2.9": ("incomplete", ('7/6', '3/2', '0', '-3/8', '0')),
    "gao2003.thm3.2.10": ("incomplete", ('7/6', '3/2', '0', '-3/8', '0')),
    "gao2003.thm3.2.11": ("wrong", ('15/8', '5/6', '0', '23/24', '0')),
    "gao2003.thm3.2.12": ("wrong", ('7/12', '71/24', '0', '5/3', '0')),
    "gao2003.thm3.2.2.corrected": ("incomplete", ('7/6', '3/2', '0', '-3/8', '0')),
    "gao2003.thm4.2.1": ("incomplete", ('1', '9/4', '-19/24', '-1/8', '3/2')),
    "gao2003.thm4.2.2": ("incomplete", ('1', '9/4', '-19/24', '-1/8', '3/2')),
    "gao2003.thm4.2.3": ("incomplete", ('1', '9/4', '-19/24', '-1/8', '3/2')),
    "gao2003.thm4.2.4": ("incomplete", ('1', '9/4', '-19/24', '-1/8', '3/2')),
    "gao2003.thm4.3.1": ("wrong", ('1/4', '25/81', '2863/1920', '2935/2187', '-143/90')),
    "gao2003.thm4.3.2": ("wrong", ('1/4', '25/81', '2863/1920', '2935/2187', '-143/90')),
    "gao2003.eq13": ("wrong", ('55/24', '3/8', '-2/3', '37/24', '-19/24')),
    "gao2003.thm5.2.1": ("incomplete", ('29/24', '7/8', '11/12', '5/4', '23/24')),
    "gao2003.thm5.2.2": ("incomplete", ('29/24', '7/8', '11/12', '5/4', '23/24')),
    "gao2003.thm5.2.3": ("incomplete", ('29/24', '7/8', '11/12', '5/4', '23/24')),
    "gao2003.thm6.1": ("incomplete", ('1/8', '279424/551561', '1925/992', '752858/551561', '9/8')),
    "gao2003.thm6.2.1": ("incomplete", B24),
    "gao2003.thm6.2.2": ("wrong", ('21/8', '19230208/6166249', '12827/11520', '49135533/49329992', '7/4')),
    "gao2003.thm6.2.3": ("incomplete", B24),
    "gao2003.thm6.2.4": ("incomplete", B24),
    "gao2003.thm6.2.5": ("incomplete", B24),
    "gao2003.thm6.2.6": ("incomplete", B24),
    "gao2003.thm6.3.1": ("wrong", B24),
    "gao2003.thm6.3.2": ("incomplete", B36),
    "gao2003.thm6.3.3": ("incomplete", B36),
    "gao2003.thm6.3.4": ("incomplete", B36),
    "gao2003.thm6.3.5": ("wrong", ('1/6', '5200/9241', '407/216', '30979/27723', '11/12')),
    "gao2003.thm6.3.6": ("wrong", ('5/8', '7818333696/7823288933', '37387/115200', '195745035403/187758934392', '25/24')),
    "gao2003.thm6.3.7": ("wrong", ('25/24', '4990464/19018321', '2143/48384', '633737/366324', '-41/24')),
    "gao2003.thm6.3.8": ("incomplete", B36),
    "gao2003.thm6.3.9": ("incomplete", B36),
    "gao2003.thm6.3.10": ("incomplete", B36),
}


def _pt(texts):
    return tuple(fmpq(*map(int, t.split("/"))) if "/" in t else fmpq(int(t)) for t in texts)


@pytest.mark.parametrize("sid", sorted(EXPECTED))
def test_each_non_correct_verdict_at_its_counterexample(sid):
    found, texts = EXPECTED[sid]
    j = gao_criteria.judge_point(sid, _pt(texts))
    assert j["hypothesis"]
    if found == "wrong":
        assert j["holds"] and j["count"] != j["stated"], j
    else:
        assert j["count"] == j["stated"] and not j["covered"], j


def test_every_other_statement_is_correct_on_a_fresh_sample():
    claims, _ = gao_criteria.run(300, seed=77)
    for c in claims:
        if c.id in EXPECTED and EXPECTED[c.id][0] == "wrong":
            continue
        if c.id in EXPECTED:  # incomplete at 2,000 points: never contradicted
            assert c.ours["verdict"] in ("incomplete", "correct"), c
        else:
            assert c.ours["verdict"] == "correct", c


def test_the_ids_and_corrections_are_listed():
    ids = {s.id for s in printed_criteria()}
    assert {"gao2003.thm3.1.1", "gao2003.thm3.2.12", "gao2003.thm4.2.1", "gao2003.thm5.3.2", "gao2003.thm6.1",
            "gao2003.sec3.4.one", "gao2003.sec3.4.four", "gao2003.eq16.one", "gao2003.eq17", "gao2003.eq13"} <= ids
    assert len([s for s in printed_criteria() if s.id.startswith("gao2003.thm3.")]) == 15
    for s in printed_criteria():
        if s.replaces:
            assert s.replaces in ids and s.id == s.replaces + ".corrected"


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
    assert "gao2003.thm3.2.2" in out and "gao2003.thm4" not in out
    assert main(["gao-criteria", "--n", "0"]) == 2
