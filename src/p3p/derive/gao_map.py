"""Which of Gao et al.'s components C₁ … C₁₀ (triangular sets TS₁ … TS₁₁) holds each of our sets.

Our zero decomposition (``python -m p3p.derive gao``, data/p3p_zero_decomposition.json) is
derived from the CGS, not transcribed; the paper's (Appendix A) is partly unreadable. The
two are related point by point: on exact rational points of each of our sets (drawn from
the samplers of its CGS branch, fixed seed) every printed ``TS_k`` is tested for

* ``members``: its printed parameter members vanish at every point (``None`` if unreadable);
* ``T``: which printed factors of ``T_k`` vanish somewhere (``[]``: the point is in C_k);
* ``shared``: the degree of the gcd of our f(x) and its printed member of class x.

The set goes to the smallest k whose members vanish and whose T_k does not (the paper's
S1: the smallest k that holds); failing that, to the smallest k whose members vanish and
whose x-member shares every root with our f, the most specific such variety first
(a printed T_k that vanishes on its own component is a misprint, recorded); the sets that meet no readable ``TS_k`` are assigned
in :data:`ASSIGNED` with the evidence, and reported as such. The result is
data/p3p_gao_map.json (read by :mod:`p3p.exact.gao`) and docs/gao_map.md.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

from flint import fmpq_mpoly_ctx, fmpq_poly

from p3p.derive.gao_2003 import COMPONENT_OF_SET, INITIALS, MAX_SOLUTIONS, PRINTED
from p3p.exact import cgs
from p3p.exact.polytext import parse
from p3p.exact.sequences import without_roots_of

__all__ = ["gao_map", "map_markdown", "write_map", "FILENAME", "ASSIGNED"]

FILENAME = "p3p_gao_map.json"
_DATA = Path(__file__).resolve().parents[1] / "exact" / "data"
_P = cgs.PARAMETER_RING
_XP = fmpq_mpoly_ctx.get(("x", "a", "b", "p", "q", "r"), "lex")
_SAMPLES = 12

# Sets of ours that no readable TS_k holds, assigned by the structure of the printed text.
ASSIGNED: dict[int, tuple[int, str]] = {
    3: (1, "no rational point (3p² = q² with q ≠ 0), so no rational input reaches it; it lies on a₀ = b₀ = 0 "
           "where every printed TS_k needs a non-zero initial; listed under C₁'s number only as a placeholder"),
    15: (8, "b₀ = 0 with a₀ ≠ 0 (Zhou–Wang 13): the paper's TS₈ is the only set whose y-member has the initial "
            "p² + r² − pqr of b₀'s factor in a (the class-a member that TS₈ must contain is lost in the text); "
            "its printed T₈ = I₀I₂I₃ contains I₂ = b₀, which vanishes here"),
    16: (11, "the solutions x = p/r on b₀ = 0 (Zhou–Wang 13): the shape of TS₁₁ (rx − p, quadratic in y), whose "
             "printed parameter members do not vanish here: the printed decomposition has no set for them"),
}


def _x_poly(text: str, pt) -> fmpq_poly:
    m = parse(text, _XP)
    cs: dict[int, object] = {}
    for e, c in zip(m.monoms(), m.coeffs()):
        v = c
        for k in range(5):
            v *= pt[k] ** int(e[k + 1])
        cs[int(e[0])] = cs.get(int(e[0]), 0) + v
    return fmpq_poly([cs.get(i, 0) for i in range(max(cs) + 1)])


def _points(comp: dict, rng: random.Random) -> list:
    br = cgs.branches()[comp["cgs_branch"] - 1]
    chain = [parse(t, _P) for t in comp["parameter_chain"]]
    nonzero = [parse(t, _P) for t in comp["nonzero"] if "x" not in t and "y" not in t]
    out = []
    for _ in range(40 * _SAMPLES):
        pt = cgs.sample_branch(br, rng)
        if pt is not None and all(e(*pt) == 0 for e in chain) and all(n(*pt) != 0 for n in nonzero):
            out.append(pt)
            if len(out) == _SAMPLES:
                break
    return out


def gao_map() -> dict:
    """The map as JSON-ready data (deterministic)."""
    rng = random.Random(2003)
    comps = json.loads((_DATA / "p3p_zero_decomposition.json").read_text())["components"]
    rows = []
    for comp in comps:
        pts = _points(comp, rng)
        f_text = comp["unknown_chain"][0]
        # Roots of f where the set's non-zero condition in x vanishes belong to another set.
        x_nonzero = [t for t in comp["nonzero"] if "x" in t]
        ours = []
        for pt in pts:
            f = _x_poly(f_text, pt)
            for t in x_nonzero:
                f = without_roots_of(f, _x_poly(t, pt))
            ours.append(f)
        tests = []
        for k, pr in PRINTED.items():
            members = None if pr["parameters"] is None else all(
                parse(t, _P)(*pt) == 0 for t in pr["parameters"] for pt in pts)
            vanishing = [t for t in pr["T"] if any(parse(INITIALS[t], _P)(*pt) == 0 for pt in pts)]
            shared = None
            if pr["x"] is not None and pts:
                shared = min(_x_poly(pr["x"], pt).gcd(f).degree() for pt, f in zip(pts, ours))
            tests.append({"ts": k, "members": members, "T_vanishing": vanishing, "shared": shared})
        degree = ours[0].degree() if ours else None
        if not pts:
            holds = []
        else:
            holds = [t for t in tests if t["members"] and not t["T_vanishing"]]
        variety = [t for t in tests if t["members"] and t["shared"] is not None and t["shared"] == degree and pts]
        if comp["index"] in ASSIGNED:
            ts, why = ASSIGNED[comp["index"]]
            how = "assigned"
        elif holds:
            ts, why, how = holds[0]["ts"], "", "holds"
        elif variety:
            # the most specific printed variety (most members), then the smallest k
            t = min(variety, key=lambda t: (-len(PRINTED[t["ts"]]["parameters"]), t["ts"]))
            ts, how = t["ts"], "variety"
            why = (f"the printed members of TS_{ts} vanish and its x-member shares every root of ours, but the "
                   f"printed T_{ts} factor(s) {', '.join(t['T_vanishing'])} vanish at every point of this set")
        else:
            raise AssertionError(f"our set {comp['index']} meets no printed triangular set")
        rows.append({
            "set": comp["index"], "cgs_branch": comp["cgs_branch"], "zhou_wang": comp["zhou_wang"],
            "kind": comp["kind"], "x_degree": degree, "points": len(pts),
            "triangular_set": ts, "component": COMPONENT_OF_SET[ts], "how": how, "evidence": why,
            "tests": [t for t in tests if t["members"] or t["members"] is None and t["shared"]],
        })
    return {"source": "Gao et al. 2003, Appendix A (as printed); our sets: p3p_zero_decomposition.json",
            "max_solutions": {str(k): v for k, v in MAX_SOLUTIONS.items()},
            # the printed T_k as products of I₀ … I₈ (I₀ corrected): what CASSC's printed S1 tests
            "initials": INITIALS, "printed_T": {str(k): pr["T"] for k, pr in PRINTED.items()},
            "sets": rows}


def write_map(data: dict, out_dir: Path = _DATA) -> Path:
    path = out_dir / FILENAME
    path.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n")
    return path


def map_markdown(data: dict) -> str:
    lines = [
        "# Our triangular sets against Gao et al.'s components",
        "",
        "Generated by `python -m p3p.derive gao-map` (`p3p.derive.gao_map`); do not edit.",
        "Each of our sets (data/p3p_zero_decomposition.json, derived from the CGS) is tested on",
        f"{_SAMPLES} exact rational points against every triangular set TS_k printed in the paper's",
        "Appendix A: whether the printed parameter members vanish there, which printed factors of",
        "T_k vanish (the point is then outside C_k as printed), and how many roots our f(x) shares",
        "with the printed member of class x. *holds*: the point is in C_k as printed (smallest k);",
        "*variety*: the members vanish and the x-members agree, but a printed T_k factor vanishes",
        "on the whole set (a misprint of T_k); *assigned*: no readable TS_k holds (the reason is",
        "given). `p3p.exact.gao.component_of` reads this table.",
        "",
        "| ours | Zhou–Wang | kind | deg f | points | Gao TS | C | how | other printed TS_k whose members vanish |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    notes = []
    for r in data["sets"]:
        other = "; ".join(
            f"TS{t['ts']}" + (f" (T: {', '.join(t['T_vanishing'])} = 0)" if t["T_vanishing"] else "")
            + (f", shares {t['shared']}" if t["shared"] is not None else "")
            for t in r["tests"] if t["ts"] != r["triangular_set"]
        ) or "-"
        lines.append(f"| {r['set']} | {r['zhou_wang']} | {r['kind']} | {r['x_degree']} | {r['points']} | "
                     f"{r['triangular_set']} | {r['component']} | {r['how']} | {other} |")
        if r["evidence"]:
            notes.append(f"- Set {r['set']} → TS{r['triangular_set']}: {r['evidence']}.")
    lines += ["", "## Differences", ""] + notes
    lines += ["", "Unreadable in the printed text (so not tested):", ""]
    lines += [f"- TS{k}: {pr['unreadable']}." for k, pr in PRINTED.items() if pr["unreadable"]]
    return "\n".join(lines) + "\n"
