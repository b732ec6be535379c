"""The seed papers' numbered examples, classified by the exact oracle.

Each row: (label, (a, b, p, q, r), paper's claimed count, our exact count). Where the
two differ the test asserts ours, and docs/errata.md has a row for exactly those examples.
"""

from pathlib import Path

import pytest

from p3p.exact import count_physical_solutions

EXAMPLES = [
    # Zhou & Wang 2016, Example 5.5 (branch 11: p = r = 0)
    ("ZW 5.5 P1", (1, "1/2", 0, "-7/4", 0), 1, 1),
    # P2 is garbled in the OCR; read as q = 14/9 (the only q in the text that fits).
    ("ZW 5.5 P2", ("5/2", 1, 0, "14/9", 0), 2, 2),
    # Example 5.8 (branch 7: a b r^2 = (a+b-1)^2)
    ("ZW 5.8 P1", (1, 1, "5/6", "-3/2", 1), 1, 0),  # erratum: the one real solution has y < 0
    # P2: the paper's discussion gives r = 0 (not in A7: a b r^2 - (a+b-1)^2 = -1 there);
    # r = 1 is the only reading inside A7. Both have one positive solution, not two.
    ("ZW 5.8 P2 (r = 0, as in the text)", (1, 1, "1/5", "1/2", 0), 2, 1),  # erratum
    ("ZW 5.8 P2 (r = 1, in A7)", (1, 1, "1/5", "1/2", 1), 2, 1),  # erratum
    ("ZW 5.8 P3", (1, 1, "5/4", "6/5", 1), 3, 3),
    # Example 5.11 (main branch 8)
    ("ZW 5.11 P1", (1, 2, "3/2", 1, "1/2"), 1, 1),
    ("ZW 5.11 P2", (1, 2, "7/5", "1/2", "1/2"), 2, 2),
    ("ZW 5.11 P3", (1, "1/2", 1, "31/20", "1/2"), 3, 3),
    ("ZW 5.11 P4", (1, 1, "3/2", "3/2", "4/3"), 4, 4),
    # Example 5.13 (branch 12)
    ("ZW 5.13 P1", (1, 1, 1, 1, 1), 1, 1),
    ("ZW 5.13 P2", (1, "1/4", "1/2", "225/128", "1/2"), 2, 2),
    ("ZW 5.13 P3", ("3/2", "2/3", 1, "29/18", "7/6"), 3, 3),
    # Example 5.14 (branch 13)
    ("ZW 5.14 P1", (1, 1, "-1/2", "1/2", "-1/2"), 1, 1),
    ("ZW 5.14 P2", (1, 1, "3/2", "5/3", "3/2"), 2, 2),
    ("ZW 5.14 P3", (1, 1, "4/3", 1, "4/3"), 3, 3),
    ("ZW 5.14 P4", (1, 1, "3/2", "4/3", "3/2"), 4, 4),
    # Gao et al. 2003, Sec. 5 stability experiment (counts not claimed in the paper)
    ("Gao S1", ("0.6", "0.5", 0, 0, 0), None, 1),
    ("Gao S2", (1, 1, "1.2", "1.3", "1.2"), None, 4),
    ("Gao S3", ("1.35", "1.65", "1.2", "1.67", "1.0"), None, 1),
]


@pytest.mark.parametrize("label, params, claimed, exact", EXAMPLES, ids=[e[0] for e in EXAMPLES])
def test_paper_example(label, params, claimed, exact):
    res = count_physical_solutions(params)
    assert res.count == exact
    assert count_physical_solutions(params, eliminate="x").count == exact


ERRATA = Path(__file__).resolve().parents[1] / "docs" / "errata.md"


def _errata_rows() -> dict[str, tuple[str, str]]:
    """The 'Example claims' table of docs/errata.md: label -> (paper claims, exact count)."""
    text = ERRATA.read_text()
    table = text.split("## Example claims", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and cells[0] not in ("example", "---"):
            rows[cells[0]] = (cells[2], cells[3].strip("*"))
    return rows


def test_errata_rows_are_exactly_the_examples_whose_claim_is_wrong():
    wrong = {label: (str(claimed), str(exact)) for label, _, claimed, exact in EXAMPLES if claimed is not None and claimed != exact}
    assert _errata_rows() == wrong


def test_zw_5_8_p1_real_solution_is_not_physical():
    # The erratum's evidence: exactly one real solution, at x ~ 0.93787, y ~ -1.15178.
    res = count_physical_solutions((1, 1, "5/6", "-3/2", 1))
    (pt,) = res.intersection.real_points()
    assert pt.sign_x() > 0 and pt.sign_y() < 0
    assert res.complex_count == 3 and res.count == 0


# Zhou–Wang branch of each example (the paper names it for its own examples) and the
# count by the CGS method; 5.8 P2 with r = 0 is in the main branch, not in A7 (errata).
BRANCHES = {
    "ZW 5.5 P1": 11,
    "ZW 5.5 P2": 11,
    "ZW 5.8 P1": 7,
    "ZW 5.8 P2 (r = 0, as in the text)": 8,
    "ZW 5.8 P2 (r = 1, in A7)": 7,
    "ZW 5.8 P3": 7,
    "ZW 5.11 P1": 8,
    "ZW 5.11 P2": 8,
    "ZW 5.11 P3": 8,
    "ZW 5.11 P4": 8,
    "ZW 5.13 P1": 12,
    "ZW 5.13 P2": 12,
    "ZW 5.13 P3": 12,
    "ZW 5.14 P1": 13,
    "ZW 5.14 P2": 13,
    "ZW 5.14 P3": 13,
    "ZW 5.14 P4": 13,
    "Gao S1": 11,
    "Gao S2": 13,
    "Gao S3": 8,
}


@pytest.mark.parametrize("label, params, claimed, exact", EXAMPLES, ids=[e[0] for e in EXAMPLES])
def test_paper_example_by_cgs(label, params, claimed, exact):
    from p3p.exact import cgs

    assert cgs.branch_of(params) == BRANCHES[label]
    assert cgs.count_by_cgs(params) == exact


def test_zhou_wang_branch_5_example_from_errata():
    from p3p.exact import cgs

    pt = ("3/4", "1/4", 1, 1, 0)
    assert cgs.branch_of(pt) == 5
    assert cgs.count_by_cgs(pt) == count_physical_solutions(pt).count
