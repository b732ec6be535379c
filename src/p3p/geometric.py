"""The geometric criteria of Gao et al. 2003, Section 5, as exact predicates.

Angles: α = ∠BPC, β = ∠APC, γ = ∠APB at the camera P (p = 2cos α, q = 2cos β,
r = 2cos γ) and A, B, C the angles of the triangle at its vertices. With |AB| = 1,
|BC|² = a and |AC|² = b (the parameters), cos A = (1 + b − a)/(2√b),
cos B = (1 + a − b)/(2√a), cos C = (a + b − 1)/(2√(ab)). Every comparison of an angle
at P with an angle of the triangle is decided exactly: α > A ⇔ cos α < cos A ⇔
p·√b < 1 + b − a, signs and squares compared in the rationals.

* Lemma 8: if β and γ are obtuse and α > A (or the same with the roles of the vertices
  rotated: γ, α obtuse and β > B; α, β obtuse and γ > C), then the problem has one or
  three solutions.
* Theorem 9: if α, β and γ are obtuse (and the reality conditions hold), the problem has
  at most one solution; if moreover A < α, B < β and C < γ, it has exactly one.

The parenthesised variants of Lemma 8 are printed as "(α, β; γ, α) ... (β > B; γ > C)";
we read them by the symmetry of the statement (the obtuse pair excludes the compared
vertex), which is how its proof (the point I₁ on S_BC) generalises.
"""

from __future__ import annotations

from typing import Any

from p3p.exact import Params

__all__ = ["exceeds_triangle_angle", "lemma_8_holds", "theorem_9_obtuse", "theorem_9_unique", "real_camera_angles"]


def _sign_of_difference(u, v, w) -> int:
    """sign(u − v·√w) for rationals u, v and w >= 0."""
    if v == 0 or w == 0:
        return (u > 0) - (u < 0)
    if u <= 0 and v > 0:
        return -1
    if u >= 0 and v < 0:
        return 1
    d = u * u - v * v * w  # same signs: compare u² with v² w
    s = (d > 0) - (d < 0)
    return s if u > 0 else -s


def exceeds_triangle_angle(params: Any, vertex: str) -> bool:
    """The angle at P opposite ``vertex`` exceeds the triangle's angle at ``vertex``:
    α > A, β > B or γ > C."""
    prm = Params.of(params)
    a, b, p, q, r = (prm.a, prm.b, prm.p, prm.q, prm.r)
    # cos(angle at P) < cos(vertex angle)  ⇔  (2 cos at P)·√w < numerator, w > 0
    if vertex == "A":
        two_cos, num, w = p, 1 + b - a, b
    elif vertex == "B":
        two_cos, num, w = q, 1 + a - b, a
    elif vertex == "C":
        two_cos, num, w = r, a + b - 1, a * b
    else:
        raise ValueError(f"vertex must be 'A', 'B' or 'C', got {vertex!r}")
    return _sign_of_difference(num, two_cos, w) > 0


def real_camera_angles(params: Any) -> bool:
    """Some real camera sees the three points under these angles (the Gram matrix of unit
    bearings with cosines p/2, q/2, r/2 is positive definite: 4 − p² − q² − r² + pqr > 0,
    which implies all of the reality conditions on α, β, γ)."""
    prm = Params.of(params)
    return 4 - prm.p ** 2 - prm.q ** 2 - prm.r ** 2 + prm.p * prm.q * prm.r > 0


def lemma_8_holds(params: Any) -> list[str]:
    """The vertices whose variant of Lemma 8's hypothesis holds ("A": β, γ obtuse and α > A, …)."""
    prm = Params.of(params)
    obtuse = {"A": prm.p < 0, "B": prm.q < 0, "C": prm.r < 0}  # α, β, γ obtuse
    others = {"A": ("B", "C"), "B": ("C", "A"), "C": ("A", "B")}
    return [v for v in "ABC" if all(obtuse[o] for o in others[v]) and exceeds_triangle_angle(prm, v)]


def theorem_9_obtuse(params: Any) -> bool:
    prm = Params.of(params)
    return prm.p < 0 and prm.q < 0 and prm.r < 0


def theorem_9_unique(params: Any) -> bool:
    return theorem_9_obtuse(params) and all(exceeds_triangle_angle(params, v) for v in "ABC")
