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
* Section 5.1: in the plane ABC, the arcs AB_i / AB_e (∠AXB = γ, on C's side of AB or
  the other) and AC_i / AC_e (∠AXC = β) meet off A in the points J, H, K, I
  (:func:`arc_intersections`, exact: rational points and angles with rational cosine and
  sine, :class:`Angle`); :func:`section_5_1_printed` states the paper's existence
  conditions for J, H₁, H₂, K₁, K₂, I₁, I₂, each with the case it is stated for.

The parenthesised variants of Lemma 8 are printed as "(α, β; γ, α) ... (β > B; γ > C)";
we read them by the symmetry of the statement (the obtuse pair excludes the compared
vertex), which is how its proof (the point I₁ on S_BC) generalises.
"""

from __future__ import annotations

from typing import Any

from p3p.exact import Params

__all__ = [
    "exceeds_triangle_angle",
    "lemma_8_holds",
    "theorem_9_obtuse",
    "theorem_9_unique",
    "real_camera_angles",
    "Angle",
    "arc_intersections",
    "section_5_1_printed",
]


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


# ---------------------------------------------------------------- Section 5.1: the arcs in the plane ABC

class Angle:
    """An exact angle 2πk + φ, φ ∈ [0, 2π), from a rational unit vector (cos φ, sin φ).

    Sums of such angles stay exact (the turn count k carries), so the paper's comparisons
    like β + γ + A < 2π are decided in the rationals.
    """

    __slots__ = ("c", "s", "k")

    def __init__(self, c, s, k: int = 0):
        if c * c + s * s != 1:
            raise ValueError("an Angle needs cos² + sin² = 1 exactly")
        self.c, self.s, self.k = c, s, k

    @classmethod
    def from_half_tangent(cls, t) -> "Angle":
        """The angle 2·atan(t) ∈ (0, π) for t > 0: cos = (1 − t²)/(1 + t²), sin = 2t/(1 + t²)."""
        return cls((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t))

    def _key(self):
        upper = self.s > 0 or (self.s == 0 and self.c > 0)  # φ ∈ [0, π)
        return (self.k, 0, -self.c) if upper else (self.k, 1, self.c)

    def __add__(self, other: "Angle") -> "Angle":
        c = self.c * other.c - self.s * other.s
        s = self.s * other.c + self.c * other.s
        out = Angle(c, s, self.k + other.k)
        # φ₁ + φ₂ wrapped past 2π exactly when the sum's φ is below φ₁ (φ₂ > 0)
        if (other.s, other.c) != (0, 1) and (0,) + out._key()[1:] < (0,) + self._key()[1:]:
            out.k += 1
        return out

    def __lt__(self, other: "Angle") -> bool:
        return self._key() < other._key()

    @classmethod
    def full_turn(cls) -> "Angle":
        return cls(1, 0, 1)

    def __float__(self) -> float:
        import math

        return 2 * math.pi * self.k + math.atan2(float(self.s), float(self.c)) % (2 * math.pi)


def _arc_center(P, Q, toward, angle: Angle):
    """Centre of the circle through P, Q whose arc on the side of line PQ holding ``toward``
    sees PQ under ``angle`` (0 < angle < π): M + n·(|PQ|/2)·cot(angle), n the unit normal
    toward that side (scaled by |PQ|, so everything stays rational)."""
    dx, dy = Q[0] - P[0], Q[1] - P[1]
    nx, ny = -dy, dx  # |n| = |PQ|
    if nx * (toward[0] - P[0]) + ny * (toward[1] - P[1]) < 0:
        nx, ny = -nx, -ny
    cot = angle.c / angle.s
    return ((P[0] + Q[0]) / 2 + nx * cot / 2, (P[1] + Q[1]) / 2 + ny * cot / 2)


def _side(P, Q, X) -> int:
    v = (Q[0] - P[0]) * (X[1] - P[1]) - (Q[1] - P[1]) * (X[0] - P[0])
    return (v > 0) - (v < 0)


def arc_intersections(A, B, C, beta: Angle, gamma: Angle) -> dict[str, tuple | None]:
    """J, H, K, I of Section 5.1, exactly: the second intersection (besides A) of the arc
    AB_e or AB_i (∠AXB = γ; opposite / same side of AB as C) with AC_e or AC_i (∠AXC = β;
    opposite / same side of AC as B), or None where those arcs do not meet off A.

    ``A``, ``B``, ``C``: rational points of the plane; ``beta``, ``gamma``: :class:`Angle` in (0, π).
    """
    out = {}
    for name, ab_inner, ac_inner in (("J", False, False), ("H", False, True), ("K", True, False), ("I", True, True)):
        side_ab = _side(A, B, C) if ab_inner else -_side(A, B, C)  # the arc's side of AB
        side_ac = _side(A, C, B) if ac_inner else -_side(A, C, B)
        far_ab = C if ab_inner else _reflect(A, B, C)
        far_ac = B if ac_inner else _reflect(A, C, B)
        O1, O2 = _arc_center(A, B, far_ab, gamma), _arc_center(A, C, far_ac, beta)
        # circles through A: |X − A|² = 2 (O − A)·(X − A); the second common point lies on
        # the line through A orthogonal to O1 − O2
        u = (O1[0] - A[0], O1[1] - A[1])
        d = (-(O1[1] - O2[1]), O1[0] - O2[0])
        dd = d[0] * d[0] + d[1] * d[1]
        X = None
        if dd != 0:
            t = 2 * (u[0] * d[0] + u[1] * d[1]) / dd
            if t != 0:
                X = (A[0] + t * d[0], A[1] + t * d[1])
                if _side(A, B, X) != side_ab or _side(A, C, X) != side_ac:
                    X = None
        out[name] = X
    return out


def _reflect(P, Q, X):
    """X reflected in the line PQ (rational)."""
    dx, dy = Q[0] - P[0], Q[1] - P[1]
    t = ((X[0] - P[0]) * dx + (X[1] - P[1]) * dy) / (dx * dx + dy * dy)
    fx, fy = P[0] + t * dx, P[1] + t * dy
    return (2 * fx - X[0], 2 * fy - X[1])


def _vertex_exceeds(P, Q, R, angle: Angle) -> int:
    """sign(angle − ∠QPR): the angle at vertex P of triangle PQR (irrational cosine in general)
    compared with ``angle`` exactly (both in (0, π): larger angle, smaller cosine)."""
    u = (Q[0] - P[0]) * (R[0] - P[0]) + (Q[1] - P[1]) * (R[1] - P[1])
    w = ((Q[0] - P[0]) ** 2 + (Q[1] - P[1]) ** 2) * ((R[0] - P[0]) ** 2 + (R[1] - P[1]) ** 2)
    # cos(vertex) − cos(angle) = u/√w − c: its sign is that of u − c·√w
    return _sign_of_difference(u, angle.c, w)


def section_5_1_printed(A, B, C, beta: Angle, gamma: Angle, angle_A: Angle) -> dict[str, bool]:
    """The existence conditions of Section 5.1 as printed, each with the case it belongs to.

    ``angle_A``: the triangle's angle at A (exact: A, B, C are built with it). Keys: the
    printed conditions ``J``, ``H1``, ``H2``, ``K1``, ``K2``, ``I1``, ``I2``; the case each
    is stated for: ``case_H1`` (B < β), ``case_H2`` (β < B), ``case_K1`` (C < γ), ``case_K2``
    (γ < C), ``case_I1`` (B < β and C < γ), ``case_I2`` (β < B and γ < C).
    """
    b_lt_beta = _vertex_exceeds(B, A, C, beta) > 0  # B < β
    beta_lt_b = _vertex_exceeds(B, A, C, beta) < 0
    c_lt_gamma = _vertex_exceeds(C, A, B, gamma) > 0
    gamma_lt_c = _vertex_exceeds(C, A, B, gamma) < 0
    two_pi = Angle.full_turn()
    return {
        "J": beta + gamma < angle_A,
        "H1": b_lt_beta and beta + angle_A < gamma, "case_H1": b_lt_beta,
        "H2": beta_lt_b and gamma < beta + angle_A, "case_H2": beta_lt_b,
        "K1": c_lt_gamma and gamma + angle_A < beta, "case_K1": c_lt_gamma,
        "K2": gamma_lt_c and beta < gamma + angle_A, "case_K2": gamma_lt_c,
        "I1": b_lt_beta and c_lt_gamma and beta + gamma + angle_A < two_pi, "case_I1": b_lt_beta and c_lt_gamma,
        "I2": beta_lt_b and gamma_lt_c, "case_I2": beta_lt_b and gamma_lt_c,
        # the text names two cases for I; in the two mixed ones it implies I does not exist
        "I_mixed": False, "case_I_mixed": (b_lt_beta and gamma_lt_c) or (beta_lt_b and c_lt_gamma),
    }
