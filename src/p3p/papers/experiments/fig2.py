"""Gao et al. 2003, Fig. 2 and Section 3.4: the slice a = b = 1, r = q over (q, p), the
exact count at every grid point against the paper's four region statements.

The statements are encoded as printed in p3p.papers.experiments.gao_section_3_4.paper_count
(Section 3.4, "Combining the above conditions", under the paper's reality conditions); a
point that no statement covers is predicted to have no solution. Also: the shares of the
counts on the slice (Fig. 2's likelihood remark) and the slice drawn with each region's
count and component beside Table 2 as printed.
"""

from __future__ import annotations

from collections import Counter
from fractions import Fraction
from pathlib import Path
from typing import Optional

import numpy as np

from p3p.scale.countmap import Slice, count_map
from p3p.papers.claims import Claim
from p3p.papers.experiments.gao_section_3_4 import paper_count

SOURCE = "Gao et al. 2003"


def likelihood_on_slice(counts: np.ndarray) -> dict:
    """Shares of 0 … 4 solutions among the cells of Fig. 2's slice where a camera exists
    (negative counts mark cells without one), and whether 1, 2, 3, 4 decrease in that order."""
    seen = Counter(int(c) for c in np.asarray(counts).ravel() if c >= 0)
    total = sum(seen.values())
    shares = {k: round(seen.get(k, 0) / total, 4) for k in range(5)}
    return {"shares": shares, "1 most likely, then 2, 3, 4": shares[1] > shares[2] > shares[3] > shares[4]}


def run(res: int, out_dir: Optional[Path] = None, jobs: Optional[int] = None) -> tuple[list[Claim], dict]:
    s = Slice.parse("q", ("-2", "2"), "p", ("-2", "2"), {"a": "1", "b": "1"}, {"r": "q"}, res)
    cmap = count_map(s, jobs=jobs)
    differ = []
    checked = 0
    inside: list[int] = []  # the exact counts of the cells under the paper's reality conditions
    for j in range(res):
        p = s.coordinate("y", j)
        for i in range(res):
            q = s.coordinate("x", i)
            pc = paper_count(p, q)
            if pc is None:
                continue
            checked += 1
            inside.append(int(cmap.counts[j, i]))
            if pc != int(cmap.counts[j, i]):
                differ.append((str(q), str(p), pc, int(cmap.counts[j, i])))
    # The region boundaries themselves (the statements with p = 1, p = L1, p <= L3, q <= 1):
    # rational points on p = 1, p = L1(q), p = L3(q) and q = 1.
    from p3p.exact import count_physical_solutions

    on_curves = []
    for i in range(res):
        q = s.coordinate("x", i)
        for p in (Fraction(1), (4 + q * q) / 4, (3 - 4 / (q * q)) if q != 0 else None):
            if p is not None:
                on_curves.append((q, p))
        on_curves.append((Fraction(1), s.coordinate("y", i)))
    for q, p in on_curves:
        pc = paper_count(p, q)
        if pc is None:
            continue
        checked += 1
        exact = count_physical_solutions((1, 1, p, q, q)).count
        exact = -1 if exact is None else exact
        if pc != exact:
            differ.append((str(q), str(p), pc, exact))
    summary = {"grid": f"{res}x{res} cell centres and {len(on_curves)} points on p = 1, L1, L3 and q = 1",
               "points_checked": checked, "points_differing": len(differ), "examples": differ[:5]}
    if out_dir is not None:
        from p3p.plots import plot_count_map

        curves = [("L1: p = (4+q²)/4", lambda q: (4 + q * q) / 4), ("L2: p = q² − 2", lambda q: q * q - 2),
                  ("L3: p = 3 − 4/q²", lambda q: 3 - 4 / (q * q))]
        note = (f"{len(differ)} of {checked} checked points differ from Section 3.4's regions (crosses; report.md lists "
                "them); p3p reproduce judges Section 3.4's statements one by one") if differ else ""
        marks = [(float(Fraction(q)), float(Fraction(p))) for q, p, _, _ in differ]
        path = plot_count_map(cmap, Path(out_dir) / "gao2003_fig2.png", curves, note, marks,
                              "exact count ≠ Section 3.4's")
        summary["figure"] = path.name
        from p3p.papers.experiments.gao_slice import TABLE_2, region_labels
        from p3p.plots import plot_region_labels

        reading = "Table 2 as printed:\n" + "\n".join(f"  {k:>2}: {v}" for k, v in TABLE_2.items())
        labelled = plot_region_labels(cmap, Path(out_dir) / "gao2003_fig2_regions.png", region_labels(), curves, reading)
        summary["figures"] = [labelled.name]
    statement = ("the count map of a = b = 1, q = r is the four-region classification of Section 3.4 "
                 "(bounded by L1: p = (4+q²)/4, L2: p = q² − 2, L3: p = 3 − 4/q²)")
    ours = f"{len(differ)} of {checked} grid points differ" + (
        "" if not differ else f", e.g. (q, p) = ({differ[0][0]}, {differ[0][1]}): paper {differ[0][2]}, exact {differ[0][3]}")
    claim = Claim("gao2003.fig2", f"{SOURCE}, Section 3.4 and Fig. 2", statement, "the classification of Section 3.4",
                  ours, not differ, f"p3p map --res {res} --out fig2.png")
    shares = likelihood_on_slice(np.array(inside))
    likely = Claim("gao2003.fig2.likelihood", f"{SOURCE}, Section 3.4 (Fig. 2)",
                   "on the slice a = b = 1, q = r the P3P problem most probably has one solution; two, three and four are "
                   "less likely in that order (shares of the slice's area under the reality conditions, exact counts)",
                   "1 > 2 > 3 > 4", {**shares, "cells": len(inside)}, shares["1 most likely, then 2, 3, 4"],
                   "p3p reproduce --only gao2003.fig2.likelihood")
    return [claim, likely], summary

