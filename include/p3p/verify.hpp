// p3p/verify.hpp — the proved tests a certificate is built from (certify.hpp), each
// comparing a computed value with a bound on its rounding error: one box holding exactly
// one common point of the two conics (Krawczyk's test, enclose_point), two boxes apart, the
// sign of the pencil cubic's discriminant, a definite member of the pencil. The error model
// and the bounds' derivations are certify.hpp's contract comment (u = certified_epsilon / 2).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "p3p/ddouble.hpp"
#include "p3p/inline.hpp"
#include "p3p/pencil.hpp"
#include "p3p/roots.hpp"

namespace p3p::detail {

// The rounding unit the bounds below are written in, eps = 2u: every +, -, *, /, sqrt of T
// errs by at most u relative. For IEEE types u is half the machine epsilon; for ddouble
// (ddouble.hpp: accurate addition, fma products, long division, one Newton step for sqrt,
// each within a few units of 2^-106) 2^-100 covers all of them with room.
template <class T>
inline T certified_epsilon() {
  if constexpr (std::is_same<T, ddouble>::value) {
    return T(0x1p-99);
  } else {
    return std::numeric_limits<T>::epsilon();
  }
}

// A box holding exactly one common point of the two conics (when verified), in a chart of
// P^2 where a coordinate of the candidate not below 1/16 of its largest is 1: the point is
// z (z[chart] = 1) and the box z +- radius in the two other coordinates.
// (No default member values: Verified holds four, set only as they are found.)
template <class T>
struct Enclosure {
  bool verified;
  int chart;      // the coordinate fixed to 1
  Vec3<T> z;
  T size;         // max(1, |z_i|, |z_j|): the bounds' scale (at most 16 before Newton steps)
  T radius;
  int sign;       // 1: all depths of one sign (physical), 0: mixed signs, -1: undecided
  int zero_axis;  // the row whose depth the box does not decide (sign == -1)
  Vec3<T> refined_u;  // (certify_pencil<true>, physical boxes) scaled depths after Newton steps
  T refined_err;      // their max |distance residual| as computed
};

// F(z) = (z^T D1 z, z^T D2 z) of the pencil W in double-double at a point z of T, rounded
// to T, and (E) a bound on its distance from the exact instance's F*(z): W's entries are
// within 20 u of the exact ones and its evaluation rounds as in T's analysis (the contract
// comment), with u of double-double, so 128 eps_dd Z^2 (|z| <= Z); the rounding to T adds
// at most eps |F| per component.
template <class T>
P3P_INLINE void wide_residual(const Pencil<ddouble>& W, const Vec3<T>& z, T Z, T& F1, T& F2, T& E) {
  const Vec3<ddouble> w{ddouble(z.x), ddouble(z.y), ddouble(z.z)};
  F1 = T(double(dot(D1_times(W, w), w)));
  F2 = T(double(dot(D2_times(W, w), w)));
  const T eps = certified_epsilon<T>(), eps_dd = T(double(certified_epsilon<ddouble>()));
  E = eps * std::max(std::fabs(F1), std::fabs(F2)) + T(128) * eps_dd * Z * Z;
}

// The radius of the box that the test 16 |adj| eta < (det - kappa)^2 proves (certify.hpp's
// step 2: rho = 2 eta / (det - kappa), below 1), from |adj V|, eta, a lower bound on |det V|
// (or its complex analogue, complex_box.hpp) and kappa; -1 where the test fails (NaN too).
template <class T>
P3P_INLINE T proved_radius(T adj, T eta, T det, T kappa) {
  const T eps = certified_epsilon<T>();
  const T up = T(1) + T(16) * eps;  // the bounds' own rounding
  const T gap = (det - kappa) * (T(1) - T(4) * eps);
  if (!(gap > T(0) && T(16) * adj * eta * up < gap * gap * (T(1) - T(4) * eps))) return T(-1);
  const T rho = up * T(2) * eta / gap;
  return rho < T(1) ? rho : T(-1);
}

// The existence and uniqueness test of step 2 (the contract comment) for the candidate L,
// after `newton` Newton steps on the two conics in its chart (the double-double retry's
// candidates come from a cubic root of long double accuracy). `wide` (T = double): F and
// its bound from the pencil W in double-double (wide_residual), V still from P: the test
// then proves boxes whose Jacobian is too near singular for F's rounding in double (two
// solutions within ~1e-6), where the steps' residuals come from W as well.
template <int newton = 0, bool wide = false, class T>
P3P_INLINE Enclosure<T> enclose_point(const Pencil<T>& P, const Vec3<T>& L, const Pencil<ddouble>* W = nullptr) {
  using std::fabs;
  const T eps = certified_epsilon<T>();
  const T up = T(1) + T(16) * eps;  // the bounds' own rounding
  Enclosure<T> e;
  e.verified = false;
  e.sign = -1;
  e.zero_axis = -1;
  e.radius = T(0);
  const T a0 = fabs(L.x), a1 = fabs(L.y), a2 = fabs(L.z);
  // The chart: that of A's depth (z_A = 1) unless |L_A| is below 1/16 of the largest, then
  // the largest's. One chart for nearly every candidate keeps the branches on it
  // predictable (the largest coordinate is data the processor cannot predict: half of the
  // candidates mispredicted a branch on it); the bounds below scale with
  // size = max(1, |z_i|, |z_j|) <= 16 (1 + 2u).
  const T largest = std::max(a0, std::max(a1, a2));
  const int k = T(16) * a0 >= largest ? 0 : (a1 >= a2 ? 1 : 2);
  // z = L / L_k with z_k = 1, and its free coordinates i < j written out per chart.
  const T inv = T(1) / (k == 0 ? L.x : (k == 1 ? L.y : L.z));
  Vec3<T> z;
  if (k == 0) {
    z = {T(1), inv * L.y, inv * L.z};
  } else if (k == 1) {
    z = {inv * L.x, T(1), inv * L.z};
  } else {
    z = {inv * L.x, inv * L.y, T(1)};
  }
  for (int step = 0; step < newton; ++step) {
    // z_free -= V^-1 F / 2 (the Jacobian is 2V), z_k = 1 kept.
    const Vec3<T> w1 = D1_times(P, z), w2 = D2_times(P, z);
    T G1 = dot(w1, z), G2 = dot(w2, z);
    if constexpr (wide) {
      T unused;
      wide_residual(*W, z, T(1), G1, G2, unused);
    }
    const T a = k == 0 ? w1.y : w1.x, b = k == 2 ? w1.y : w1.z, c = k == 0 ? w2.y : w2.x, d = k == 2 ? w2.y : w2.z;
    const T h = T(0.5) / (a * d - b * c);
    const T di = h * (d * G1 - b * G2), dj = h * (a * G2 - c * G1);
    if (k == 0) {
      z.y -= di, z.z -= dj;
    } else if (k == 1) {
      z.x -= di, z.z -= dj;
    } else {
      z.x -= di, z.y -= dj;
    }
  }
  e.chart = k;
  e.z = z;
  const Vec3<T> v1 = D1_times(P, z), v2 = D2_times(P, z);
  T F1 = dot(v1, z), F2 = dot(v2, z);
  const T v1i = k == 0 ? v1.y : v1.x, v1j = k == 2 ? v1.y : v1.z;
  const T v2i = k == 0 ? v2.y : v2.x, v2j = k == 2 ? v2.y : v2.z;
  const T zi = k == 0 ? z.y : z.x, zj = k == 2 ? z.y : z.z;
  // The scale Z of the bounds (exact). With |z| <= Z and the entries of D1, D2 within 20u
  // of the exact ones (contract comment): F*(z) - F(z) within 180u Z^2 (coefficients) +
  // 54u Z^2 (rounding), E_F = 128 eps Z^2; each row of V within 72 eps Z. V moves by at
  // most 4 per unit step whatever Z (only the free coordinates move).
  const T Z = std::max(T(1), std::max(fabs(zi), fabs(zj)));
  e.size = Z;
  T E_F = T(128) * eps * Z * Z;
  if constexpr (wide) wide_residual(*W, z, Z, F1, F2, E_F);
  const int i = k == 0 ? 1 : 0, j = k == 2 ? 1 : 2;  // their indices
  // V = [v1_i v1_j; v2_i v2_j] (the Jacobian is 2V), adj V exact, det V = t1 - t2.
  const T t1 = v1i * v2j, t2 = v1j * v2i;
  const T det = fabs(t1 - t2);
  const T adj = std::max(fabs(v2j) + fabs(v1j), fabs(v2i) + fabs(v1i));
  // |det_fl I - adj(V) V*| <= |det error| + |adj| |V* - V|: 2u (|t1| + |t2|) + 72 eps Z |adj|.
  const T kappa = up * (eps * (fabs(t1) + fabs(t2)) + T(72) * eps * Z * adj);
  // |adj(V) F*(z)| / 2 <= |adj| (|F| + E_F) / 2.
  const T eta = up * T(0.5) * adj * (std::max(fabs(F1), fabs(F2)) + E_F);
  const T rho = proved_radius(adj, eta, det, kappa);
  if (!(rho >= T(0))) return e;
  e.verified = true;
  e.radius = rho;
  if (zi < -rho || zj < -rho) {
    e.sign = 0;  // a depth of the other sign than the chart's
  } else if (zi > rho && zj > rho) {
    e.sign = 1;
  } else {
    e.zero_axis = zi > rho ? j : i;
  }
  return e;
}

// Whether two verified boxes certainly hold different points of P^2, in any two charts:
// one point p would make p_a x p_b = 0. With p_a = z_a + d_a, |d_a| <= rho_a and
// |z_a| <= Z_a (max-norms; Enclosure::size), each component of p_a x p_b - z_a x z_b is
// below 2 (rho_a Z_b + rho_b Z_a + rho_a rho_b), and the computed z_a x z_b errs by at most
// 2u (|u_i v_j| + |u_j v_i|) <= 2 eps Z_a Z_b per component: 4 eps Z_a Z_b covers it with
// the rounding of the bound itself. No branch.
template <class T>
P3P_INLINE bool apart(const Enclosure<T>& a, const Enclosure<T>& b) {
  const T eps = certified_epsilon<T>();
  const T reach = (T(1) + T(16) * eps) * (T(2) * (a.radius * b.size + b.radius * a.size + a.radius * b.radius) +
                                          T(4) * eps * a.size * b.size);
  return max_abs3(cross(a.z, b.z)) > reach;
}

// The discriminant of the binary cubic c3 g^3 + c2 g^2 h + c1 g h^2 + c0 h^3 (a, b, c, d),
//   Delta = 18abcd - 4b^3 d + b^2 c^2 - 4ac^3 - 27a^2 d^2,
// with a proved bound on its distance from the exact cubic's. Each coefficient is within
// delta_c of the exact one and all lie within C = max |c_k| + delta_c. By the mean value
// theorem |Delta* - Delta| <= delta_c sum_k max |d_k Delta| over the box, and each gradient
// entry moves by at most 228 C^2 delta_c there (the largest absolute row sum of Delta's
// Hessian coefficients: 54 + 18 + 30 + 126); the gradient's own evaluation errs by at most
// 6u 76 C^3 and Delta's by 10u 54 C^4 (absolute coefficient sums 76 and 54). The gradient
// keeps the bound tight where the roots cluster (Delta and its gradient both small).
// Returns +1 or -1 for a proved sign, 0 otherwise.
template <class T>
P3P_INLINE int discriminant_sign(const Cubic<T>& c, T delta_c) {
  using std::fabs;
  const T eps = certified_epsilon<T>();
  const T a = c.c3, b = c.c2, cc = c.c1, d = c.c0;
  // Shared products (each term of Delta at most 8 roundings deep with the sum).
  const T bc = b * cc, ad = a * d, c2 = cc * cc, b2 = b * b;
  const T D = bc * bc - T(4) * (a * (c2 * cc) + (b2 * b) * d) - T(27) * (ad * ad) + T(18) * (ad * bc);
  const T C = std::max(std::max(fabs(a), fabs(b)), std::max(fabs(cc), fabs(d))) + delta_c;
  const T C2 = C * C;
  // First the bound without the gradient (every entry of which is at most 76 C^3 on the
  // box): enough unless the roots cluster.
  const T coarse = (T(1) + T(16) * eps) * (delta_c * T(4) * T(76) * C2 * C + T(5) * eps * T(54) * C2 * C2);
  if (D > coarse) return 1;
  if (D < -coarse) return -1;
  const T da = T(18) * b * cc * d - T(4) * cc * cc * cc - T(54) * a * d * d;
  const T db = T(18) * a * cc * d - T(12) * b * b * d + T(2) * b * cc * cc;
  const T dc = T(18) * a * b * d + T(2) * b * b * cc - T(12) * a * cc * cc;
  const T dd = T(18) * a * b * cc - T(4) * b * b * b - T(54) * a * a * d;
  const T gradient = fabs(da) + fabs(db) + fabs(dc) + fabs(dd) + T(4) * (T(228) * C2 * delta_c + T(3) * eps * T(76) * C2 * C);
  const T bound = (T(1) + T(16) * eps) * (delta_c * gradient + T(5) * eps * T(54) * C2 * C2);
  if (D > bound) return 1;
  if (D < -bound) return -1;
  return 0;
}

// discriminant_sign of the pencil's cubic c in T; for `wide` (T = double), where that is
// within its bound, the sign from the cubic of the pencil W in double-double (the bound of
// the full double-double retry, delta_c = 512 eps_dd).
template <bool wide, class T>
P3P_INLINE int delta_sign_of(const Cubic<T>& c, T delta_c, const Pencil<ddouble>* W) {
  const int sign = discriminant_sign(c, delta_c);
  if constexpr (wide) {
    if (sign == 0) return discriminant_sign(pencil_cubic(*W), ddouble(512) * certified_epsilon<ddouble>());
  }
  return sign;
}

// Whether the member g1 D1* + g2 D2* of the exact pencil is definite (then the conics have
// no real common point). Entries within eM = 32 eps G of the exact ones (G = max(|g1|, |g2|):
// twice the 20u of each D entry, and the member's own rounding), all within S = 2G;
// Sylvester's leading minors with their perturbation and rounding bounds.
template <class T>
bool member_definite(const Pencil<T>& P, T g1, T g2) {
  using std::fabs;
  const T eps = certified_epsilon<T>();
  const T G = std::max(fabs(g1), fabs(g2));
  const T eM = T(32) * eps * G, S = T(2) * G + eM;
  const Sym3<T> M = pencil_member(P, g1, g2);
  const T m1 = M.a00, m2 = M.a00 * M.a11 - M.a01 * M.a01;
  const Sym3<T> A = M.adj();
  const T m3 = M.det_with(A);
  const T e1 = eM * (T(1) + T(16) * eps);
  const T e2 = (T(1) + T(16) * eps) * (T(4) * S * eM + T(2) * eM * eM + T(4) * eps * S * S);
  const T e3 = (T(1) + T(16) * eps) * (T(6) * (T(3) * S * S * eM + T(3) * S * eM * eM + eM * eM * eM) + T(16) * eps * S * S * S);
  if (m1 > e1 && m2 > e2 && m3 > e3) return true;   // positive definite
  if (m1 < -e1 && m2 > e2 && m3 < -e3) return true;  // negative definite
  return false;
}

}  // namespace p3p::detail
