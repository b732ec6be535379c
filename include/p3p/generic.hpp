// p3p/generic.hpp — the lean path of p3p::solve, for instances certified to be in
// generic position; everything else goes to the complete solver (solve.hpp).
//
// Contract.
//   int p3p::detail::solve_generic(bearings_in_cam, points_in_world, cam_from_world)
// returns n in 0..4 and writes the poses (R, t) with lambda_i x_i = R X_i + t, lambda_i > 0
// (cam_from_world; rows i = A, B, C), or returns -1 and claims nothing. It returns n >= 0
// only when the checks below certify that the instance is far (relative to the working
// precision) from every configuration where solutions merge or where rounding could decide
// their number; then the poses are all the physical solutions, each simple, finite, with
// positive depths, satisfying the distance equations to working precision — the same
// contract as p3p::solve. Floating-point T (double, long double; solve() runs float input
// through double).
//
// Method (derived for p3p, the conics of solve.hpp's contract comment). With unit bearings,
// b_ij = x_i.x_j and d_ij = |X_i - X_j|^2 (divided by their maximum), the depths L solve
//   L^T D1 L = L^T D2 L = 0,  D1 = d13 M12 - d12 M13,  D2 = d23 M13 - d13 M23
// (Gao et al. 2003 eq. (2) / Zhou & Wang 2016 (4.1) with x = l1/l3, y = l2/l3), plus one
// distance equation for the scale. The two conics meet in four points of the projective
// plane counted with multiplicity; the pencil D1 + g D2 has three degenerate members
// (det = 0, a cubic in g), one per way of pairing the four points into two lines:
//   * four distinct real points: three real roots, every member a real line pair;
//   * two real points and a conjugate pair: one real root, its member the real line
//     through the real points and the real line through the conjugate pair;
//   * two conjugate pairs (no real solution): three real roots.
// So when the cubic's roots are well separated (the four points are distinct: two points
// merging make two pairings coincide, a multiple root) any real root gives a real pair
// that carries every real solution; with one real root, the real solutions are on one of
// its two lines only, so the second line is skipped when the first has real points. A
// real scene always has a real solution (the true pose), so a root whose member is not a
// well-separated real pair is refused rather than interpreted.
//
// The checks, each a refusal (-1) so that the complete solver decides instead:
//   * a bearing or the world triangle degenerate or not finite;
//   * the larger of det D1, det D2 not clear of the coefficients' error bound (both near
//     zero: the conics (nearly) share a line and the cubic is rounding noise);
//   * the cubic's roots not separated beyond what that error bound can move
//     (roots.hpp separated_root_monic_cubic: the danger cylinder and every multiple
//     solution land here); "one real root" is trusted for skipping a line only with a
//     further margin;
//   * the member not degenerate to within the error bound (the root checked against the
//     conics themselves), or not a real pair of separate lines;
//   * the vertex nearly on the conic (it would be a double intersection);
//   * two intersections on a line closer than ~1e-3 relative (sign of the discriminant
//     within reach of rounding: solve.hpp's pair fit decides those);
//   * a candidate with a depth near 0 (its sign decided by rounding), or a solution whose
//     refined residual is above the contract's tolerance, or a pose that overflows.
// Each solution is refined by at most two Newton steps on the three distance equations and
// the pose follows in closed form from the two congruent triangles:
//   R [e01 e02 e01 x e02] = [y01 y02 y01 x y02],  e0k = X0 - Xk,  y0k = l0 x0 - lk xk,
// with the world matrix inverted once by its cross products.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "p3p/pose.hpp"
#include "p3p/roots.hpp"

namespace p3p {
namespace detail {

template <class T>
int solve_generic(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                  std::array<Pose<T>, 4>& cam_from_world) {
  using std::fabs;
  using std::sqrt;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  constexpr T huge = std::numeric_limits<T>::max();

  const T n0 = dot(bearings[0], bearings[0]), n1 = dot(bearings[1], bearings[1]), n2 = dot(bearings[2], bearings[2]);
  if (!(std::min(n0, std::min(n1, n2)) > T(0) && std::max(n0, std::max(n1, n2)) <= huge)) return -1;
  const Vec3<T> x[3] = {(T(1) / sqrt(n0)) * bearings[0], (T(1) / sqrt(n1)) * bearings[1], (T(1) / sqrt(n2)) * bearings[2]};
  const T b12 = dot(x[0], x[1]), b13 = dot(x[0], x[2]), b23 = dot(x[1], x[2]);
  const Vec3<T> e01 = points[0] - points[1], e02 = points[0] - points[2], e12 = points[1] - points[2];
  const T a12 = dot(e01, e01), a13 = dot(e02, e02), a23 = dot(e12, e12);
  const Vec3<T> normal = cross(e01, e02);
  const T nn = dot(normal, normal);
  const T dmax = std::max(a12, std::max(a13, a23));
  if (!(nn > T(1e4) * eps * a12 * a13 && dmax <= huge)) return -1;  // collinear or not finite
  const T inv = T(1) / dmax;
  const T d12 = a12 * inv, d13 = a13 * inv, d23 = a23 * inv;

  // D1 = [[p0, p1, p2], [p1, p3, 0], [p2, 0, p4]],  D2 = [[q0, 0, q2], [0, q3, q5], [q2, q5, q4]].
  const T p0 = d13 - d12, p1 = -d13 * b12, p2 = d12 * b13, p3 = d13, p4 = -d12;
  const T q0 = d23, q2 = -d23 * b13, q3 = -d13, q4 = d23 - d13, q5 = d13 * b23;
  // det(D1 + g D2) = c3 g^3 + c2 g^2 + c1 g + c0: c0 = det D1, c3 = det D2,
  // c1 = tr(D2 adj D1), c2 = tr(D1 adj D2), written out with the zero entries dropped.
  const T c0 = p0 * p3 * p4 - p1 * p1 * p4 - p2 * p2 * p3;
  const T c3 = q0 * (q3 * q4 - q5 * q5) - q2 * q2 * q3;
  const T c1 = q0 * p3 * p4 + q3 * (p0 * p4 - p2 * p2) + q4 * (p0 * p3 - p1 * p1) + T(2) * p2 * (p1 * q5 - q2 * p3);
  const T c2 = p0 * (q3 * q4 - q5 * q5) + p3 * (q0 * q4 - q2 * q2) + p4 * q0 * q3 + T(2) * q2 * (p1 * q5 - p2 * q3);
  const bool in_g = fabs(c3) >= fabs(c0);
  const T lead = in_g ? c3 : c0;
  // Error bound of the c_k. Every entry of D1, D2 lies in [-1, 1] (distances are scaled
  // to at most 1 and |b_ij| <= 1) and is off by at most ~8 eps absolute (the rounding of
  // the squared distances, their scaling and one subtraction); a c_k is a sum of products
  // of three entries with coefficients summing to at most 9, so |error c_k| is below
  // 9 (3 * 8 + 2) eps + 9 eps ~ 250 eps: c_error = 512 eps. The larger of |det D1|, |det D2|
  // must stand clear of it: both (nearly) zero is the pencil with a (nearly) shared line,
  // where the cubic is rounding noise.
  const T c_error = T(512) * eps;
  if (!(fabs(lead) > T(1e4) * c_error)) return -1;
  T root;
  const T il = T(1) / lead;
  const T coef_error = c_error * fabs(il);
  const int real_roots = in_g ? separated_root_monic_cubic(c2 * il, c1 * il, c0 * il, coef_error, T(1e3) * eps, root)
                              : separated_root_monic_cubic(c1 * il, c2 * il, c3 * il, coef_error, T(1e3) * eps, root);
  if (real_roots == 0) return -1;
  // The member M = g1 D1 + g2 D2 (g = g2 / g1), scaled so that max(|g1|, |g2|) = 1: its
  // entries are then O(1) (the largest distance is 1 and, by the triangle inequality, the
  // largest entry of D1 and of D2 is at least 1/4), so rounding in M is O(eps) absolute.
  T g1 = in_g ? T(1) : root, g2 = in_g ? root : T(1);
  if (fabs(root) > T(1)) {
    const T ir = T(1) / root;
    g1 = in_g ? ir : T(1);
    g2 = in_g ? T(1) : ir;
  }
  const T m00 = g1 * p0 + g2 * q0, m11 = g1 * p3 + g2 * q3, m22 = g1 * p4 + g2 * q4;
  const T m01 = g1 * p1, m02 = g1 * p2 + g2 * q2, m12 = g2 * q5;
  // On M's lines D1 and D2 restrict to proportional quadratics; K is the larger one.
  const bool use_d1 = fabs(g2) >= fabs(g1);
  const T K[3][3] = {{use_d1 ? p0 : q0, use_d1 ? p1 : T(0), use_d1 ? p2 : q2},
                     {use_d1 ? p1 : T(0), use_d1 ? p3 : q3, use_d1 ? T(0) : q5},
                     {use_d1 ? p2 : q2, use_d1 ? T(0) : q5, use_d1 ? p4 : q4}};

  // M is a real line pair (l m^T + m l^T) / 2 iff adj M = -w w^T / 4 with w = l x m, the
  // vertex, real: the most negative diagonal entry of adj M picks w's largest component i
  // and w is adj M's column i. det M = 0 to working precision certifies the root (M is
  // evaluated from the conics' entries directly, so this does not trust the cubic).
  const T ad00 = m11 * m22 - m12 * m12, ad11 = m00 * m22 - m02 * m02, ad22 = m00 * m11 - m01 * m01;
  const T ad01 = m02 * m12 - m01 * m22, ad02 = m01 * m12 - m02 * m11, ad12 = m01 * m02 - m00 * m12;
  if (!(fabs(m00 * ad00 + m01 * ad01 + m02 * ad02) <= T(100) * c_error)) return -1;  // not degenerate
  int i = 0;
  T aii = ad00;
  if (ad11 < aii) i = 1, aii = ad11;
  if (ad22 < aii) i = 2, aii = ad22;
  if (!(aii < T(-1e8) * eps)) return -1;  // not a real pair of separate lines
  const Vec3<T> w = i == 0 ? Vec3<T>{ad00, ad01, ad02} : (i == 1 ? Vec3<T>{ad01, ad11, ad12} : Vec3<T>{ad02, ad12, ad22});
  // Each line meets the coordinate line L_i = 0 (w_i != 0 is off it) in a point P with
  // M_jj P_j^2 + 2 M_jk P_j P_k + M_kk P_k^2 = 0, whose discriminant is -adj(M)_ii.
  const T mjj = i == 0 ? m11 : m00, mkk = i == 2 ? m11 : m22, mjk = i == 0 ? m12 : (i == 1 ? m02 : m01);
  const T sq = sqrt(-aii);
  const T qq = mjk >= T(0) ? -(mjk + sq) : sq - mjk;
  Vec3<T> P[2];
  const int j = i == 0 ? 1 : 0, k = i == 2 ? 1 : 2;  // P_i = 0
  P[0][j] = qq, P[0][k] = mjj;
  P[1][j] = mkk, P[1][k] = qq;

  const T dsum = d12 + d13 + d23;
  // Points of the line w + P with K: qa al^2 + 2 qb al be + qc be^2 = 0 for L = al w + be P,
  // with qb = (K w).P and qc = K(P) over P's two non-zero coordinates j, k. qa = K(w) is
  // shared; it is not small, or the vertex would be a (double) intersection point.
  const T kw[3] = {K[0][0] * w.x + K[0][1] * w.y + K[0][2] * w.z, K[1][0] * w.x + K[1][1] * w.y + K[1][2] * w.z,
                   K[2][0] * w.x + K[2][1] * w.y + K[2][2] * w.z};
  const T qa = kw[0] * w.x + kw[1] * w.y + kw[2] * w.z;
  if (!(fabs(qa) > T(1e-8) * dot(w, w))) return -1;
  const T kjj = K[j][j], kjk = K[j][k], kkk = K[k][k], kwj = kw[j], kwk = kw[k];

  // Poses: R = [y01 y02 y01 x y02] [e01 e02 normal]^-1, whose inverse has the rows
  // (e02 x normal) / nn, (normal x e01) / nn and normal / nn; R's third column is the
  // cross product of the first two. |R| stays below 1 / sin(angle of the world triangle)
  // (< 1e6 by the collinearity check), so only t can overflow (a point near the largest
  // float).
  const T inn = T(1) / nn;
  const Vec3<T> w1 = inn * cross(e02, normal), w2 = inn * cross(normal, e01), w3 = inn * normal;
  const T unit = sqrt(dmax);
  int n = 0;
  for (int which = 0; which < 2; ++which) {
    const Vec3<T>& Pl = P[which];
    const T pj = which == 0 ? qq : mkk, pk = which == 0 ? mjj : qq;
    const T qb = kwj * pj + kwk * pk, qc = (kjj * pj + T(2) * kjk * pk) * pj + kkk * pk * pk;
    const T disc = qb * qb - qa * qc;
    if (!(fabs(disc) > T(1e10) * eps * (qb * qb + fabs(qa * qc)))) return -1;  // a near pair
    if (disc < T(0)) continue;  // the line through a conjugate pair
    const T q = qb >= T(0) ? -(qb + sqrt(disc)) : sqrt(disc) - qb;
    const T ab[2][2] = {{q, qa}, {qc, q}};
    for (const auto& r : ab) {
      const T c[3] = {r[0] * w.x + r[1] * Pl.x, r[0] * w.y + r[1] * Pl.y, r[0] * w.z + r[1] * Pl.z};
      const T a0 = fabs(c[0]), a1 = fabs(c[1]), a2 = fabs(c[2]);
      if (!(std::min(a0, std::min(a1, a2)) > T(1e-9) * std::max(a0, std::max(a1, a2)))) return -1;  // a depth near 0
      if (!(c[0] * c[1] > T(0) && c[0] * c[2] > T(0))) continue;  // depths of mixed signs
      // Scale to the sum of the three distance equations; the residuals of the scaled point
      // u = f c follow from the unscaled squared distances without recomputing them.
      const T s0 = c[0] * c[0], s1 = c[1] * c[1], s2 = c[2] * c[2];
      const T h12 = s0 + s1 - T(2) * b12 * c[0] * c[1], h13 = s0 + s2 - T(2) * b13 * c[0] * c[2];
      const T h23 = s1 + s2 - T(2) * b23 * c[1] * c[2];
      const T f2 = dsum / (h12 + h13 + h23);
      T r1 = f2 * h12 - d12, r2 = f2 * h13 - d13, r3 = f2 * h23 - d23;
      T f = sqrt(f2);
      if (c[0] < T(0)) f = -f;
      T u0 = f * c[0], u1 = f * c[1], u2 = f * c[2];
      const T size = T(1) + f2 * (s0 + s1 + s2);
      T err = std::max(fabs(r1), std::max(fabs(r2), fabs(r3)));
      for (int it = 0; it < 2 && err > T(4) * eps * size; ++it) {
        // Jacobian rows / 2: g1 = (al, be, 0), g2 = (ga, 0, de), g3 = (0, ep, ze).
        const T al = u0 - b12 * u1, be = u1 - b12 * u0, ga = u0 - b13 * u2, de = u2 - b13 * u0;
        const T ep = u1 - b23 * u2, ze = u2 - b23 * u1;
        const T h = T(0.5) / (al * de * ep + be * ga * ze);  // -1 / (2 det): L -= J^-1 r
        u0 += h * (-r1 * de * ep - r2 * ze * be + r3 * be * de);
        u1 += h * (-r1 * ga * ze + r2 * ze * al - r3 * al * de);
        u2 += h * (r1 * ga * ep - r2 * ep * al - r3 * be * ga);
        r1 = u0 * u0 + u1 * u1 - T(2) * b12 * u0 * u1 - d12;
        r2 = u0 * u0 + u2 * u2 - T(2) * b13 * u0 * u2 - d13;
        r3 = u1 * u1 + u2 * u2 - T(2) * b23 * u1 * u2 - d23;
        err = std::max(fabs(r1), std::max(fabs(r2), fabs(r3)));
      }
      if (!(err <= T(1e4) * eps * size)) return -1;
      const Vec3<T> c0 = (unit * u0) * x[0];
      const Vec3<T> y01 = c0 - (unit * u1) * x[1], y02 = c0 - (unit * u2) * x[2];
      const Vec3<T> y3 = cross(y01, y02);
      Mat3<T>& R = cam_from_world[n].R;
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 2; ++col) R.m[row][col] = y01[row] * w1[col] + y02[row] * w2[col] + y3[row] * w3[col];
      R.m[0][2] = R.m[1][0] * R.m[2][1] - R.m[2][0] * R.m[1][1];
      R.m[1][2] = R.m[2][0] * R.m[0][1] - R.m[0][0] * R.m[2][1];
      R.m[2][2] = R.m[0][0] * R.m[1][1] - R.m[1][0] * R.m[0][1];
      const Vec3<T> t = c0 - R * points[0];
      if (!(t.x + t.y + t.z - (t.x + t.y + t.z) == T(0))) return -1;  // Inf or NaN
      cam_from_world[n].t = t;
      ++n;
    }
    if (real_roots == 1) break;  // one real root: the other line holds a conjugate pair
  }
  return n;
}

}  // namespace detail
}  // namespace p3p
