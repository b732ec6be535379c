// p3p/params.hpp — the P3P parameters (a, b, p, q, r) of three bearing–point pairs.
//
// Contract. Given bearings x_A, x_B, x_C in the camera frame (any non-zero length:
// they are normalised here) and world points A, B, C (rows 0, 1, 2), returns
//     a = |BC|^2 / |AB|^2,   b = |AC|^2 / |AB|^2,
//     p = 2 cos(angle BPC) = 2 x_B.x_C,  q = 2 cos(angle APC) = 2 x_A.x_C,
//     r = 2 cos(angle APB) = 2 x_A.x_B,
// the parameters of both seed papers (Gao et al. 2003, Sec. 2, eq. (1);
// Zhou & Wang 2016, Sec. 4, system (4.1)), in which the unknowns are
// x = |PA|/|PC| and y = |PB|/|PC| and the system reads
//     p1 = (1-a) y^2 - a x^2 - p y + a r x y + 1 = 0,
//     p2 = (1-b) x^2 - b y^2 - q x + b r x y + 1 = 0.
// Also returns coplanarity = p^2 + q^2 + r^2 - pqr - 4, which is -4 times the Gram
// determinant of the unit bearings: zero iff the camera centre lies in the plane ABC.
// Erratum: Gao et al. print this term with "-1"; it is "-4" (docs/errata.md).
//
// Preconditions: bearings non-zero and finite, A != B (checked by the callers at the
// API boundary, not here, so the function stays branch-free).
#pragma once

#include "p3p/pose.hpp"

namespace p3p {

template <class T>
struct Params {
  T a, b, p, q, r;
  T coplanarity;  // p^2 + q^2 + r^2 - p q r - 4
};

template <class T>
inline T coplanarity_term(T p, T q, T r) {
  return p * p + q * q + r * r - p * q * r - T(4);
}

template <class T>
inline Params<T> params_from_correspondences(const std::array<Vec3<T>, 3>& bearings_in_cam,
                                             const std::array<Vec3<T>, 3>& points_in_world) {
  const Vec3<T> xa = normalized(bearings_in_cam[0]);
  const Vec3<T> xb = normalized(bearings_in_cam[1]);
  const Vec3<T> xc = normalized(bearings_in_cam[2]);
  const Vec3<T> ab = points_in_world[1] - points_in_world[0];
  const Vec3<T> bc = points_in_world[2] - points_in_world[1];
  const Vec3<T> ac = points_in_world[2] - points_in_world[0];
  const T inv_ab2 = T(1) / dot(ab, ab);
  Params<T> out;
  out.a = dot(bc, bc) * inv_ab2;
  out.b = dot(ac, ac) * inv_ab2;
  out.p = T(2) * dot(xb, xc);
  out.q = T(2) * dot(xa, xc);
  out.r = T(2) * dot(xa, xb);
  out.coplanarity = coplanarity_term(out.p, out.q, out.r);
  return out;
}

}  // namespace p3p
