"""Zhou & Wang 2016: the numbered examples of Section 5 (count and branch of every example
point) and Theorem 4.1 (the complex count of every branch), checked exactly."""

from __future__ import annotations

import random

from p3p.exact.classification import classify
from p3p.exact import Params, cgs, count_physical_solutions
from p3p.papers.claims import Claim

SOURCE = "Zhou & Wang 2016"

# (example, point, parameters as the paper gives them, its count, the branch its section treats)
EXAMPLES = [
    ("5.5", "P1", (1, "1/2", 0, "-7/4", 0), 1, 11),
    ("5.5", "P2", ("5/2", 1, 0, "14/9", 0), 2, 11),  # OCR-garbled q; 14/9 is the only reading that fits
    ("5.8", "P1", (1, 1, "5/6", "-3/2", 1), 1, 7),
    ("5.8", "P2", (1, 1, "1/5", "1/2", 1), 2, 7),  # r = 1: the only reading inside A7
    ("5.8", "P3", (1, 1, "5/4", "6/5", 1), 3, 7),
    ("5.11", "P1", (1, 2, "3/2", 1, "1/2"), 1, 8),
    ("5.11", "P2", (1, 2, "7/5", "1/2", "1/2"), 2, 8),
    ("5.11", "P3", (1, "1/2", 1, "31/20", "1/2"), 3, 8),
    ("5.11", "P4", (1, 1, "3/2", "3/2", "4/3"), 4, 8),
    ("5.13", "P1", (1, 1, 1, 1, 1), 1, 12),
    ("5.13", "P2", (1, "1/4", "1/2", "225/128", "1/2"), 2, 12),
    ("5.13", "P3", ("3/2", "2/3", 1, "29/18", "7/6"), 3, 12),
    ("5.14", "P1", (1, 1, "-1/2", "1/2", "-1/2"), 1, 13),
    ("5.14", "P2", (1, 1, "3/2", "5/3", "3/2"), 2, 13),
    ("5.14", "P3", (1, 1, "4/3", 1, "4/3"), 3, 13),
    ("5.14", "P4", (1, 1, "3/2", "4/3", "3/2"), 4, 13),
]

# Theorem 4.1: complex solutions (with multiplicity) on each branch's constraint A_k.
THEOREM_4_1 = {1: 1, 2: 1, 3: 2, 4: 2, 5: 2, 6: 2, 9: 2, 10: 2, 7: 3, 12: 3, 8: 4, 11: 4, 13: 4}


# The revised sign lists the examples quote, RSGDL(f_k, h)|_P for h = 1, x, g̃_k, x·g̃_k, as
# read from the paper (keys as p3p.classify's sign_lists). Not quoted, or unreadable in the
# text: 5.5's RSGDL(f, 1) (our branch-11 route does not form it), 5.8 P2's RSGDL(f, x g̃)
# (OCR: "[1$ [-1,-1]"), 5.11 P2's RSGDL(f, x g̃) (absent). Examples 5.13 and 5.14 quote
# discriminant values, not sign lists.
QUOTED_SIGN_LISTS = {
    ("5.5", "P1"): {"GDL(f,x)": [1, -1, -1], "GDL(f,g)": [1, -1, -1]},
    ("5.5", "P2"): {"GDL(f,x)": [1, 1, 1], "GDL(f,g)": [1, 1, 1]},
    ("5.8", "P1"): {"GDL(f,1)": [1, 1, -1, -1], "GDL(f,x)": [1, 1, 1, -1], "GDL(f,g)": [1, 1, -1, -1], "GDL(f,xg)": [1, -1, -1, 1]},
    ("5.8", "P2"): {"GDL(f,1)": [1, 1, 1, 1], "GDL(f,x)": [1, 1, 1, 1], "GDL(f,g)": [1, -1, 1, 1]},
    ("5.8", "P3"): {"GDL(f,1)": [1, 1, 1, 1], "GDL(f,x)": [1, 1, 1, 1], "GDL(f,g)": [1, 1, 1, 1], "GDL(f,xg)": [1, 1, 1, 1]},
    ("5.11", "P1"): {"GDL(f,1)": [1, 1, 1, -1, -1], "GDL(f,x)": [1, -1, -1, 1, 1], "GDL(f,g)": [1, 1, -1, 1, 1],
                     "GDL(f,xg)": [1, 1, 1, -1, -1]},
    ("5.11", "P2"): {"GDL(f,1)": [1, 1, 1, 1, 1], "GDL(f,x)": [1, -1, -1, -1, 1], "GDL(f,g)": [1, 1, 1, 1, -1]},
    ("5.11", "P3"): {"GDL(f,1)": [1, 1, 1, 1, 1], "GDL(f,x)": [1, -1, -1, -1, -1], "GDL(f,g)": [1, -1, -1, -1, -1],
                     "GDL(f,xg)": [1, 1, 1, 1, 1]},
    ("5.11", "P4"): {"GDL(f,1)": [1, 1, 1, 1, 1], "GDL(f,x)": [1, 1, 1, 1, 1], "GDL(f,g)": [1, 1, 1, 1, 1],
                     "GDL(f,xg)": [1, 1, 1, 1, 1]},
}


# Where the extracted text, not the paper, is at fault: the lists the paper prints, as read,
# with the evidence (docs/errata.md, "Quoted sign lists"). Checked in example_claims: the
# evidence must hold, or the OCR reading stands.
EXTRACTION_DAMAGE = {
    ("5.5", "P1"): ({"GDL(f,x)": [1, -1, -1], "GDL(f,g)": [1, 1, -1]},
                    "the OCR line reads 'RSGDL(f11, g11)|P1 = [1, −1, −1] [1,1,−1] and …': two lists where one is printed "
                    "(at P2 the same sentence carries the list twice, '[1,1,1] [1,1,1]'); the first copy repeats the "
                    "list just before it, RSGDL(f11, x), the second is the exact list and gives the paper's own "
                    "conclusion C^(2,1)(g̃11 > 0)"),
    ("5.11", "P2"): ({"GDL(f,1)": [1, 1, 1, 1, 1], "GDL(f,x)": [1, -1, -1, -1, 1], "GDL(f,xg)": [1, 1, 1, 1, -1]},
                     "the OCR sentence has three lists where P1, P3 and P4 have four, and no '… and RSGDL(f8, x·g̃8)': "
                     "the list it labels RSGDL(f8, g̃8), [1, 1, 1, 1, −1], is exactly the revised sign list of "
                     "(f8, x·g̃8); the g̃8-list and the label between were lost in the extraction"),
}


def _damage_evidence(ex: str, pt: str, exact: dict) -> bool:
    """The evidence of EXTRACTION_DAMAGE, recomputed: the list the OCR line also carries (5.5 P1)
    or the x·g̃ list the quoted one is (5.11 P2) is the exact one."""
    read, _ = EXTRACTION_DAMAGE[(ex, pt)]
    if (ex, pt) == ("5.11", "P2"):
        return QUOTED_SIGN_LISTS[(ex, pt)]["GDL(f,g)"] == exact["GDL(f,xg)"] == read["GDL(f,xg)"]
    return read["GDL(f,g)"] == exact["GDL(f,g)"] and QUOTED_SIGN_LISTS[(ex, pt)]["GDL(f,g)"] == exact["GDL(f,x)"]


def _fmt(params) -> str:
    return " ".join(str(v) for v in params)


def example_claims() -> list[Claim]:
    out = []
    for ex, pt, params, count, branch in EXAMPLES:
        res = count_physical_solutions(params)
        c = classify(params, method="cgs")
        cmd = f"p3p classify {_fmt(params)}"
        out.append(Claim(f"zw2016.ex{ex}.{pt}", f"{SOURCE}, Example {ex}",
                         f"{pt} = (a, b, p, q, r) = ({', '.join(map(str, params))}) has {count} real positive solution(s)",
                         count, res.count, res.count == count, cmd))
        out.append(Claim(f"zw2016.ex{ex}.{pt}.branch", f"{SOURCE}, Example {ex}",
                         f"{pt} lies in branch {branch} (the branch Example {ex} illustrates)", branch, c.branch,
                         c.branch == branch, cmd))
        quoted = QUOTED_SIGN_LISTS.get((ex, pt))
        if quoted:
            # The lists are invariant under f -> -f and positive multiples of g̃ (each minor
            # takes as many rows of f as of f'g̃), so ours, of the same f and g̃ = y, are the truth.
            exact = dict(c.sign_lists)
            if (ex, pt) in EXTRACTION_DAMAGE and _damage_evidence(ex, pt, exact):
                read, evidence = EXTRACTION_DAMAGE[(ex, pt)]
                ours = {k: exact.get(k) for k in read}
                out.append(Claim(f"zw2016.ex{ex}.{pt}.signs", f"{SOURCE}, Example {ex}",
                                 f"the revised sign lists RSGDL(f, h) at {pt} as printed (the OCR text damaged: "
                                 "docs/errata.md)", read, ours, ours == read, cmd))
                out.append(Claim(f"zw2016.ex{ex}.{pt}.signs.extraction", f"{SOURCE}, Example {ex}",
                                 f"the OCR's lists at {pt} differ from the exact ones by damage of the text extraction, "
                                 "not by a misprint of the paper", {"ocr": quoted, "read": read},
                                 {"class": "extraction damage", "evidence": evidence, "exact": ours}, True, cmd))
                continue
            ours = {k: exact.get(k) for k in quoted}
            out.append(Claim(f"zw2016.ex{ex}.{pt}.signs", f"{SOURCE}, Example {ex}",
                             f"the revised sign lists RSGDL(f, h) at {pt}, h = 1, x, g̃, x·g̃ as quoted", quoted, ours,
                             ours == quoted, cmd))
    return out


def theorem_4_1_claims(samples: int = 20, seed: int = 2016) -> list[Claim]:
    """Each branch's complex count, checked by the oracle at ``samples`` random rational
    points of the branch (``p3p.exact.cgs.sample_branch``; points of the whole complex
    parameter space, so outside the geometric range too, as the theorem is stated)."""
    rng = random.Random(seed)
    out = []
    by_zw: dict[int, list] = {}
    for b in cgs.branches():
        by_zw.setdefault(b.zhou_wang, []).append(b)
    for k in sorted(THEOREM_4_1):
        seen = set()
        for b in by_zw.get(k, []):
            for _ in range(samples):
                pt = cgs.sample_branch(b, rng)
                if pt is None:
                    continue
                seen.add(count_physical_solutions(Params.unchecked(*pt)).complex_count)
        derived = sorted({b.complex_count for b in by_zw.get(k, [])})
        # Our CGS's count on the branch (the degree of its basis, exact over the branch),
        # and the oracle at rational points of it where the branch has any (branch 2,
        # r^2 = 3, has none).
        consistent = seen <= set(derived)
        out.append(Claim(f"zw2016.thm4.1.branch{k}", f"{SOURCE}, Theorem 4.1",
                         f"under A_{k} the P3P system has {THEOREM_4_1[k]} complex solution(s) with multiplicity",
                         THEOREM_4_1[k], derived[0] if len(derived) == 1 else derived,
                         derived == [THEOREM_4_1[k]] and consistent, "p3p reproduce --only zw2016.thm4.1"))
    return out
