"""Gao et al. 2003, Section 5: Lemma 8 and Theorem 9 against exact counts, and the existence
conditions of the points J, H₁, H₂, K₁, K₂, I₁, I₂ of Section 5.1 against the exact
intersections of the arcs.

Samples are exact rational parameter points: a triangle with rational vertices (so
a = |BC|²/|AB|² and b = |AC|²/|AB|² are rational) and rational p, q, r with
4 − p² − q² − r² + pqr > 0 (a real camera has these angles), drawn where each hypothesis
holds; a fifth of them within 1e-6 of a hypothesis boundary (p, q or r near 0, or an angle
at P near the triangle's angle it is compared with). Predicates: p3p.papers.gao_geometric; counts:
the oracle.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction as F

from p3p.papers import gao_geometric as geometric
from p3p.exact import count_physical_solutions
from p3p.papers.claims import Claim

SOURCE = "Gao et al. 2003, Section 5"


def _triangle(rng: random.Random) -> tuple[F, F]:
    while True:
        A, B, C = [(F(rng.randint(-40, 40), 8), F(rng.randint(-40, 40), 8)) for _ in range(3)]
        ab = (A[0] - B[0]) ** 2 + (A[1] - B[1]) ** 2
        bc = (B[0] - C[0]) ** 2 + (B[1] - C[1]) ** 2
        ac = (A[0] - C[0]) ** 2 + (A[1] - C[1]) ** 2
        area2 = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0])
        if ab > 0 and area2 != 0:
            return bc / ab, ac / ab


def _two_cos_vertex(a: F, b: F, vertex: str) -> float:
    a, b = float(a), float(b)
    return {"A": (1 + b - a) / math.sqrt(b), "B": (1 + a - b) / math.sqrt(a), "C": (a + b - 1) / math.sqrt(a * b)}[vertex]


def _near(x: float, rng: random.Random) -> F:
    """A rational within 1e-6 of x (either side)."""
    return F(x) + F(rng.choice([-1, 1]) * rng.randint(1, 1000), 10**9)


def _sample(rng: random.Random, kind: str, boundary: bool):
    """(a, b, p, q, r) with a real camera, drawn where hypothesis ``kind`` tends to hold."""
    for _ in range(1000):
        a, b = _triangle(rng)
        neg = lambda: F(-rng.randint(1, 199), 100)  # noqa: E731
        anyv = lambda: F(rng.randint(-199, 199), 100)  # noqa: E731
        if kind == "thm9":
            p, q, r = neg(), neg(), neg()
            if boundary:
                which = rng.randrange(3)
                vals = [p, q, r]
                vertex = "ABC"[which]
                vals[which] = _near(_two_cos_vertex(a, b, vertex), rng) if rng.random() < 0.5 else -abs(_near(0.0, rng))
                p, q, r = vals
        else:  # lemma 8, variant at a random vertex
            vertex = rng.choice("ABC")
            vals = {"A": anyv(), "B": anyv(), "C": anyv()}
            for o in "ABC":
                if o != vertex:
                    vals[o] = neg()
            if boundary:
                vals[vertex] = _near(_two_cos_vertex(a, b, vertex), rng)
            p, q, r = vals["A"], vals["B"], vals["C"]
        if not all(-2 < v < 2 for v in (p, q, r)):
            continue
        pt = (a, b, p, q, r)
        if geometric.real_camera_angles(pt):
            return pt
    raise RuntimeError("no sample found")


def _count(pt) -> int:
    c = count_physical_solutions(pt).count
    return -1 if c is None else c


def run(n: int = 50_000, seed: int = 9) -> tuple[list[Claim], dict]:
    """Lemma 8 and Theorem 9 on n exact samples, then Section 5.1 on n configurations."""
    claims, detail = counts(n, seed)
    more, more_detail = section_5_1(n, seed + 42)
    return claims + more, {**detail, **more_detail}


def counts(n: int = 50_000, seed: int = 9) -> tuple[list[Claim], dict]:
    """Lemma 8 and Theorem 9 against the oracle's counts."""
    rng = random.Random(seed)
    rows = []
    for i in range(n):
        kind = "thm9" if i % 2 == 0 else "lemma8"
        pt = _sample(rng, kind, boundary=(i % 5 == 0))
        rows.append((pt, _count(pt)))
    claims, detail = [], {}

    def judge(cid, statement, hypothesis, allowed, paper, existing=False):
        # existing: only instances some camera realises (count >= 1): the statement is
        # about a P3P problem, which has its true pose.
        held = [(pt, c) for pt, c in rows if hypothesis(pt) and (c != 0 or not existing)]
        bad = [(pt, c) for pt, c in held if c not in allowed]
        ours = {"verdict": "correct" if not bad else "wrong", "points": len(rows), "points_where_it_holds": len(held),
                "counts_seen": sorted({c for _, c in held})}
        if bad:
            pt, c = min(bad, key=lambda row: sum(len(str(v)) for v in row[0]))  # the shortest to print
            ours["counterexample"] = {"a": str(pt[0]), "b": str(pt[1]), "p": str(pt[2]), "q": str(pt[3]), "r": str(pt[4]), "count": c}
        cmd = f"p3p classify {' '.join(ours['counterexample'][k] for k in 'abpqr')}" if bad else "p3p reproduce --only " + cid
        claims.append(Claim(cid, SOURCE, statement, paper, ours, not bad, cmd))
        detail[cid] = ours

    judge("gao2003.thm9", "Theorem 9: if α, β, γ are obtuse, the problem has at most one solution",
          geometric.theorem_9_obtuse, {0, 1}, "at most 1")
    judge("gao2003.thm9.unique", "Theorem 9: if α, β, γ are obtuse and A < α, B < β, C < γ, it has exactly one",
          geometric.theorem_9_unique, {1}, "exactly 1")
    judge("gao2003.lemma8", "Lemma 8: if β, γ are obtuse and α > A (or a rotation of the vertices), one or three solutions",
          lambda pt: bool(geometric.lemma_8_holds(pt)), {1, 3}, "1 or 3", existing=True)
    judge("gao2003.lemma8.A", "Lemma 8, as printed first (no rotation): β, γ obtuse and α > A give one or three solutions",
          lambda pt: "A" in geometric.lemma_8_holds(pt), {1, 3}, "1 or 3", existing=True)
    judge("gao2003.lemma8.corrected", "Lemma 8 corrected (checked, not proven): under its hypothesis, one or two solutions",
          lambda pt: bool(geometric.lemma_8_holds(pt)), {1, 2}, "1 or 2", existing=True)
    others = {"A": "BC", "B": "CA", "C": "AB"}
    judge("gao2003.lemma8.repaired", "Lemma 8 with B < β and C < γ added (each rotation alike): β, γ obtuse and α > A, "
          "β > B, γ > C give one or three solutions", lambda pt: any(
              all(geometric.exceeds_triangle_angle(pt, o) for o in others[v]) for v in geometric.lemma_8_holds(pt)),
          {1, 3}, "1 or 3 (the hypothesis the issue asks about)", existing=True)
    return claims, detail


def _angle_near(theta: float, rng: random.Random) -> geometric.Angle:
    """An exact angle within about 1e-6 of ``theta`` ∈ (0, π) (either side), by its half tangent."""
    t = F(math.tan(theta / 2)).limit_denominator(10**12) + F(rng.choice([-1, 1]) * rng.randint(1, 1000), 10**9)
    return geometric.Angle.from_half_tangent(max(t, F(1, 10**9)))


def _angle(rng: random.Random) -> geometric.Angle:
    return geometric.Angle.from_half_tangent(F(math.tan(rng.uniform(0.02, math.pi - 0.02) / 2)).limit_denominator(2000))


def _plane_sample(rng: random.Random, boundary: bool):
    """(A, B, C, β, γ, angle A): a rational triangle (A at the origin, B = (1, 0), C at the
    exact angle A, |AC| rational) and exact angles β = ∠APC, γ = ∠APB; with ``boundary``, one
    angle is placed within about 1e-6 of one of the printed conditions' boundaries."""
    angle_A = _angle(rng)
    L = F(rng.randint(1, 400), 100)
    A, B, C = (F(0), F(0)), (F(1), F(0)), (L * F(angle_A.c), L * F(angle_A.s))
    beta, gamma = _angle(rng), _angle(rng)
    if boundary:
        fa, fb, fg = float(angle_A), float(beta), float(gamma)
        fB = math.atan2(float(C[1]), 1 - float(C[0]))  # the triangle's angle at B
        fC = math.pi - fa - fB
        kind = rng.randrange(6)
        target = {0: ("beta", fa - fg), 1: ("gamma", fb + fa), 2: ("beta", fg + fa), 3: ("beta", fB), 4: ("gamma", fC),
                  5: ("gamma", 2 * math.pi - fa - fb)}[kind]
        if 0 < target[1] < math.pi:
            if target[0] == "beta":
                beta = _angle_near(target[1], rng)
            else:
                gamma = _angle_near(target[1], rng)
    return A, B, C, beta, gamma, angle_A


# (id, the printed condition's key, the case it is stated for (None: always), the point)
_SECTION_5_1 = [
    ("gao2003.sec5.1.J", "J", None, "J", "J exists iff β + γ < A"),
    ("gao2003.sec5.1.H1", "H1", "case_H1", "H", "if B < β: H (H₁) exists iff β + A < γ"),
    ("gao2003.sec5.1.H2", "H2", "case_H2", "H", "if β < B: H (H₂) exists iff γ < β + A"),
    ("gao2003.sec5.1.K1", "K1", "case_K1", "K", "if C < γ: K (K₁) exists iff γ + A < β"),
    ("gao2003.sec5.1.K2", "K2", "case_K2", "K", "if γ < C: K (K₂) exists iff β < γ + A"),
    ("gao2003.sec5.1.I1", "I1", "case_I1", "I", "if B < β and C < γ: I (I₁) exists iff β + γ + A < 2π"),
    ("gao2003.sec5.1.I2", "I2", "case_I2", "I", "if β < B and γ < C: I (I₂) exists"),
    ("gao2003.sec5.1.I.mixed", "I_mixed", "case_I_mixed", "I", "in the other cases (B < β, γ < C or β < B, C < γ) I does not exist"),
]


def _deg(a: geometric.Angle) -> str:
    return f"{math.degrees(float(a)):.6f}°"


def section_5_1(n: int = 50_000, seed: int = 51) -> tuple[list[Claim], dict]:
    """Each existence condition of Section 5.1, as an iff within its case, on n exact configurations."""
    rng = random.Random(seed)
    rows = []
    for i in range(n):
        A, B, C, beta, gamma, angle_A = _plane_sample(rng, boundary=(i % 5 == 0))
        rows.append(((A, B, C, beta, gamma, angle_A), geometric.arc_intersections(A, B, C, beta, gamma),
                     geometric.section_5_1_printed(A, B, C, beta, gamma, angle_A)))
    claims, detail = [], {}
    for cid, key, case, point, statement in _SECTION_5_1:
        inside = [(cfg, pts, pr) for cfg, pts, pr in rows if case is None or pr[case]]
        wrong = [r for r in inside if r[2][key] and r[1][point] is None]
        missed = [r for r in inside if not r[2][key] and r[1][point] is not None]
        verdict = "wrong" if wrong else "incomplete" if missed else "correct"
        ours = {"verdict": verdict, "points": len(inside), "points_where_it_holds": sum(r[2][key] for r in inside),
                "exists": sum(r[1][point] is not None for r in inside), "printed_but_absent": len(wrong),
                "present_but_not_printed": len(missed)}
        bad = (wrong or missed)
        if bad:
            (A, B, C, beta, gamma, angle_A), pts, _ = bad[0]
            ours["counterexample"] = {"A": _deg(angle_A), "beta": _deg(beta), "gamma": _deg(gamma), "C": [str(C[0]), str(C[1])],
                                      "beta_cos_sin": [str(beta.c), str(beta.s)], "gamma_cos_sin": [str(gamma.c), str(gamma.s)],
                                      "point": None if pts[point] is None else [str(v) for v in pts[point]]}
        claims.append(Claim(cid, SOURCE + ".1", statement, "exists iff the condition holds", ours, verdict == "correct",
                            f"python -m p3p.papers geometric --only {cid}"))
        detail[cid] = ours
    return claims, detail
