"""Gao et al. 2003, Section 5: Lemma 8 and Theorem 9 checked against exact counts.

Samples are exact rational parameter points: a triangle with rational vertices (so
a = |BC|²/|AB|² and b = |AC|²/|AB|² are rational) and rational p, q, r with
4 − p² − q² − r² + pqr > 0 (a real camera has these angles), drawn where each hypothesis
holds; a fifth of them within 1e-6 of a hypothesis boundary (p, q or r near 0, or an angle
at P near the triangle's angle it is compared with). Predicates: p3p.geometric; counts:
the oracle.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction as F

from p3p import geometric
from p3p.exact import count_physical_solutions
from p3p.experiments.claims import Claim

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
        ours = {"verdict": "correct" if not bad else "wrong", "points_where_it_holds": len(held),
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
    return claims, detail
