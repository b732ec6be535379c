// p3p/pencil.hpp — the conic pencil of P3P: the one layer of maths that both solver paths
// use (the lean path in generic.hpp, the complete solver in solve.hpp).
//
// Contract. With unit bearings x_i, cosines b_ij = x_i.x_j and squared world distances
// d_ij = |X_i - X_j|^2 divided by their maximum `scale`, the depths L = (l1, l2, l3) of a
// pose (lambda_i = sqrt(scale) * l_i) solve the three distance equations
//   L^T M_ij L = d_ij,   M_12 = [1 -b12 0; -b12 1 0; 0 0 0] (likewise M_13, M_23),
// and, without the scale, the two homogeneous conics
//   L^T D1 L = L^T D2 L = 0,   D1 = d13 M12 - d12 M13,   D2 = d23 M13 - d13 M23
// (Gao et al. 2003 eq. (2) / Zhou & Wang 2016 (4.1) with x = l1/l3, y = l2/l3). The pencil
// D1 + g D2 passes through every solution; its degenerate members (det = 0: the cubic
// c3 g^3 + c2 g^2 + c1 g + c0) are line pairs through them (Persson & Nordberg 2018,
// "Lambda Twist"; Ding et al. 2023, "Revisiting the P3P problem", CVPR, whose adjugate
// construction of the lines we follow). This file holds, once:
//   * Pencil: the instance in those terms, built from bearings (any non-zero length) and
//     points, and the inverse of the world triangle's frame for the pose;
//   * the cubic's coefficients, members of the pencil, the adjugate and the split of a real
//     line pair into its vertex and one point on each line;
//   * the depths of a projective solution scaled to the distances, Newton refinement on the
//     three distance equations, and the pose from depths.
// Preconditions are the callers': generic.hpp refuses what it cannot certify, solve.hpp
// handles every degenerate case. Nothing here allocates, throws or keeps state.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "p3p/inline.hpp"
#include "p3p/pose.hpp"

namespace p3p::detail {

// Symmetric 3x3 matrix stored as its 6 distinct entries: 00 11 22 01 02 12.
template <class T>
struct Sym3 {
  T a00, a11, a22, a01, a02, a12;

  Vec3<T> mul(const Vec3<T>& v) const {
    return {a00 * v.x + a01 * v.y + a02 * v.z, a01 * v.x + a11 * v.y + a12 * v.z, a02 * v.x + a12 * v.y + a22 * v.z};
  }
  Sym3 adj() const {
    return {a11 * a22 - a12 * a12, a00 * a22 - a02 * a02, a00 * a11 - a01 * a01,
            a02 * a12 - a01 * a22, a01 * a12 - a02 * a11, a01 * a02 - a00 * a12};
  }
  // det by the first row against the adjugate's first column (callers have adj already).
  T det_with(const Sym3& adjugate) const { return a00 * adjugate.a00 + a01 * adjugate.a01 + a02 * adjugate.a02; }
  T max_abs() const {
    using std::fabs;
    return std::max({fabs(a00), fabs(a11), fabs(a22), fabs(a01), fabs(a02), fabs(a12)});
  }
  T diagonal(int i) const { return i == 0 ? a00 : (i == 1 ? a11 : a22); }
  // With {i, j, k} = {0, 1, 2}, j < k: the diagonal entries (j, j), (k, k) and the entry (j, k)
  // (written out per i: runtime indexing into named fields costs the lean path).
  T diagonal_j(int i) const { return i == 0 ? a11 : a00; }
  T diagonal_k(int i) const { return i == 2 ? a11 : a22; }
  T off_diagonal_jk(int i) const { return i == 0 ? a12 : (i == 1 ? a02 : a01); }
  Vec3<T> column(int i) const { return i == 0 ? Vec3<T>{a00, a01, a02} : (i == 1 ? Vec3<T>{a01, a11, a12} : Vec3<T>{a02, a12, a22}); }
  T at(int i, int j) const { return column(j)[i]; }
};

template <class T>
struct Pencil {
  Vec3<T> x[3];        // unit bearings
  T b12, b13, b23;     // bearing cosines
  T d12, d13, d23;     // squared distances divided by `scale`
  T scale;             // largest squared distance
  T normal_sq;         // |(X0 - X1) x (X0 - X2)|^2: 4 area^2 of the world triangle
  T a12, a13;          // |X0 - X1|^2, |X0 - X2|^2 (unscaled)
  Sym3<T> D1, D2;      // the conics of the contract comment
  // Rows of [X0-X1, X0-X2, n]^-1 (n the triangle's normal): (e02 x n), (n x e01), n over |n|^2.
  Vec3<T> world_inverse[3];
};

// fill_pencil writes P in place (a Pencil is 40 numbers: returning one into an existing
// variable costs a copy); with_pose = false leaves world_inverse unset (certify.hpp needs
// no pose).
template <class T, bool with_pose = true>
P3P_INLINE void fill_pencil(Pencil<T>& P, const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  using std::sqrt;
  for (int i = 0; i < 3; ++i) {
    P.x[i] = (T(1) / sqrt(dot(bearings[i], bearings[i]))) * bearings[i];
  }
  P.b12 = dot(P.x[0], P.x[1]);
  P.b13 = dot(P.x[0], P.x[2]);
  P.b23 = dot(P.x[1], P.x[2]);
  const Vec3<T> e01 = points[0] - points[1], e02 = points[0] - points[2], e12 = points[1] - points[2];
  P.a12 = dot(e01, e01);
  P.a13 = dot(e02, e02);
  const T a23 = dot(e12, e12);
  const Vec3<T> normal = cross(e01, e02);
  P.normal_sq = dot(normal, normal);
  P.scale = std::max(P.a12, std::max(P.a13, a23));
  const T inv = T(1) / P.scale;
  P.d12 = P.a12 * inv;
  P.d13 = P.a13 * inv;
  P.d23 = a23 * inv;
  // D1 = d13 M12 - d12 M13 and D2 = d23 M13 - d13 M23, written out (entries 00 11 22 01 02 12):
  // D1 has a12 = 0 and D2 has a01 = 0, zeros the cubic below drops.
  P.D1 = {P.d13 - P.d12, P.d13, -P.d12, -P.d13 * P.b12, P.d12 * P.b13, T(0)};
  P.D2 = {P.d23, -P.d13, P.d23 - P.d13, T(0), -P.d23 * P.b13, P.d13 * P.b23};
  if constexpr (with_pose) {
    const T inn = T(1) / P.normal_sq;
    P.world_inverse[0] = inn * cross(e02, normal);
    P.world_inverse[1] = inn * cross(normal, e01);
    P.world_inverse[2] = inn * normal;
  }
}

template <class T>
P3P_INLINE Pencil<T> make_pencil(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  Pencil<T> P;
  fill_pencil(P, bearings, points);
  return P;
}

// det(D1 + g D2) = c3 g^3 + c2 g^2 + c1 g + c0: c0 = det D1, c3 = det D2,
// c1 = tr(D2 adj D1), c2 = tr(D1 adj D2), written out with the zero entries dropped.
template <class T>
struct Cubic {
  T c0, c1, c2, c3;
};

template <class T>
P3P_INLINE Cubic<T> pencil_cubic(const Pencil<T>& P) {
  const T p0 = P.D1.a00, p1 = P.D1.a01, p2 = P.D1.a02, p3 = P.D1.a11, p4 = P.D1.a22;
  const T q0 = P.D2.a00, q2 = P.D2.a02, q3 = P.D2.a11, q4 = P.D2.a22, q5 = P.D2.a12;
  return {p0 * p3 * p4 - p1 * p1 * p4 - p2 * p2 * p3,
          q0 * p3 * p4 + q3 * (p0 * p4 - p2 * p2) + q4 * (p0 * p3 - p1 * p1) + T(2) * p2 * (p1 * q5 - q2 * p3),
          p0 * (q3 * q4 - q5 * q5) + p3 * (q0 * q4 - q2 * q2) + p4 * q0 * q3 + T(2) * q2 * (p1 * q5 - p2 * q3),
          q0 * (q3 * q4 - q5 * q5) - q2 * q2 * q3};
}

// D1 v and D2 v with their zero entries dropped (D1.a12 = D2.a01 = 0).
template <class T>
P3P_INLINE Vec3<T> D1_times(const Pencil<T>& P, const Vec3<T>& v) {
  const Sym3<T>& D = P.D1;
  return {D.a00 * v.x + D.a01 * v.y + D.a02 * v.z, D.a01 * v.x + D.a11 * v.y, D.a02 * v.x + D.a22 * v.z};
}
template <class T>
P3P_INLINE Vec3<T> D2_times(const Pencil<T>& P, const Vec3<T>& v) {
  const Sym3<T>& D = P.D2;
  return {D.a00 * v.x + D.a02 * v.z, D.a11 * v.y + D.a12 * v.z, D.a02 * v.x + D.a12 * v.y + D.a22 * v.z};
}

// The member g1 D1 + g2 D2 (with D1's and D2's zero entries known).
template <class T>
P3P_INLINE Sym3<T> pencil_member(const Pencil<T>& P, T g1, T g2) {
  return {g1 * P.D1.a00 + g2 * P.D2.a00, g1 * P.D1.a11 + g2 * P.D2.a11, g1 * P.D1.a22 + g2 * P.D2.a22,
          g1 * P.D1.a01,                 g1 * P.D1.a02 + g2 * P.D2.a02, g2 * P.D2.a12};
}

// A real line pair M = (l m^T + m l^T) / 2 has adj M = -w w^T / 4 with w = l x m its vertex,
// so the diagonal of adj M is <= 0 and its most negative entry (index `axis`) picks w's
// largest component: w is adj M's column `axis`, off the coordinate line L_axis = 0. Each
// line meets that coordinate line in a point P with
//   M_jj P_j^2 + 2 M_jk P_j P_k + M_kk P_k^2 = 0   (P_axis = 0),
// a quadratic whose discriminant is -adj(M)_axis,axis; `point` holds its two roots, in the
// cancellation-free form. The lines are {vertex, point[0]} and {vertex, point[1]}.
template <class T>
struct LinePair {
  int axis;
  Vec3<T> vertex;
  Vec3<T> point[2];
  T pj[2], pk[2];  // point[n]'s two non-zero coordinates j, k (j < k, both != axis)
};

// Precondition: adj(M)_axis,axis < 0, the most negative diagonal entry of `adjugate`.
template <class T>
P3P_INLINE LinePair<T> split_line_pair(const Sym3<T>& M, const Sym3<T>& adjugate, int axis) {
  using std::sqrt;
  LinePair<T> out;
  out.axis = axis;
  out.vertex = adjugate.column(axis);
  const T mjj = M.diagonal_j(axis), mkk = M.diagonal_k(axis), mjk = M.off_diagonal_jk(axis);
  const T sq = sqrt(-adjugate.diagonal(axis));
  const T qq = mjk >= T(0) ? -(mjk + sq) : sq - mjk;
  out.pj[0] = qq, out.pk[0] = mjj;
  out.pj[1] = mkk, out.pk[1] = qq;
  const T z = T(0);
  for (int n = 0; n < 2; ++n) {
    const T pj = out.pj[n], pk = out.pk[n];
    out.point[n] = axis == 0 ? Vec3<T>{z, pj, pk} : (axis == 1 ? Vec3<T>{pj, z, pk} : Vec3<T>{pj, pk, z});
  }
  return out;
}

// The index of the most negative diagonal entry of an adjugate.
template <class T>
P3P_INLINE int most_negative_diagonal(const Sym3<T>& adjugate) {
  int i = 0;
  if (adjugate.a11 < adjugate.diagonal(i)) i = 1;
  if (adjugate.a22 < adjugate.diagonal(i)) i = 2;
  return i;
}

// L^T M_12 L, L^T M_13 L, L^T M_23 L: the squared camera-frame distances.
template <class T>
P3P_INLINE Vec3<T> squared_distances(const Pencil<T>& P, const Vec3<T>& L) {
  const T aa = L.x * L.x, bb = L.y * L.y, cc = L.z * L.z;
  return {aa + bb - T(2) * P.b12 * L.x * L.y, aa + cc - T(2) * P.b13 * L.x * L.z, bb + cc - T(2) * P.b23 * L.y * L.z};
}

// Depths u with their residuals r = squared_distances(u) - d and the size 1 + |u|^2 that
// rounding in r is relative to.
template <class T>
struct Depths {
  Vec3<T> u;
  Vec3<T> r;
  T size;
  T err;  // max |r| (set by `refined`)
};

// A projective solution L (any scale) scaled so that the three distance equations hold in
// sum, u = f L with f of the sign of `reference` (a coordinate of L clear of 0: the depth
// that is to come out positive): the residuals follow from L's own squared distances
// without recomputing them.
template <class T>
P3P_INLINE Depths<T> scaled_to_distances(const Pencil<T>& P, const Vec3<T>& L, T reference) {
  using std::sqrt;
  const Vec3<T> h = squared_distances(P, L);
  const T f2 = (P.d12 + P.d13 + P.d23) / (h.x + h.y + h.z);
  T f = sqrt(f2);
  if (reference < T(0)) f = -f;
  const Vec3<T> r = {f2 * h.x - P.d12, f2 * h.y - P.d13, f2 * h.z - P.d23};
  return {f * L, r, T(1) + f2 * dot(L, L), max_abs3(r)};
}

// The same for depths of one sign, u = f L with f > 0 relative to L's sign.
template <class T>
P3P_INLINE Depths<T> scaled_to_distances(const Pencil<T>& P, const Vec3<T>& L) {
  return scaled_to_distances(P, L, L.x);
}

// Residuals at this level are rounding: further Newton steps cannot improve a solution.
// Each of r's entries is a sum of three products of depths (|u|^2 terms) rounded a few
// times, so |error| <= ~3 eps (1 + |u|^2); 4 eps is that with a margin.
template <class T>
P3P_INLINE T rounding_floor(T size) {
  return T(4) * std::numeric_limits<T>::epsilon() * size;
}

// The Jacobian of the three distance equations at u, halved: rows (al, be, 0), (ga, 0, de),
// (0, ep, ze).
template <class T>
struct HalfJacobian {
  T al, be, ga, de, ep, ze;
  T minus_det() const { return al * de * ep + be * ga * ze; }
  // Product of the squared row norms: det^2 / gram is the squared sine-volume of the rows,
  // about the relative distance to another solution (0 for a multiple one).
  T gram() const { return (al * al + be * be) * (ga * ga + de * de) * (ep * ep + ze * ze); }
};

template <class T>
P3P_INLINE HalfJacobian<T> half_jacobian(const Pencil<T>& P, const Vec3<T>& u) {
  return {u.x - P.b12 * u.y, u.y - P.b12 * u.x, u.x - P.b13 * u.z, u.z - P.b13 * u.x, u.y - P.b23 * u.z, u.z - P.b23 * u.y};
}

// Newton steps on the three distance equations (a square system), at most `max_steps`,
// stopping at the rounding floor (of the starting point's size: the steps of a solution
// that is accepted move it by far less than its size). Near a double root a step may first raise the residual
// before converging, so the iterate with the smallest residual is kept: refinement never
// harms a solution. The inverse of the halved Jacobian is written out with its zeros
// dropped. keep_best = false takes every step (the lean path, whose certified simple
// solutions converge quadratically and which refuses whatever ends above tolerance).
template <bool keep_best = true, class T>
P3P_INLINE Depths<T> refined(const Pencil<T>& P, Depths<T> best, int max_steps) {
  Depths<T> cur = best;
  for (int it = 0; it < max_steps && best.err > rounding_floor(best.size); ++it) {
    const T u0 = cur.u.x, u1 = cur.u.y, u2 = cur.u.z;
    const HalfJacobian<T> J = half_jacobian(P, cur.u);
    const T al = J.al, be = J.be, ga = J.ga, de = J.de, ep = J.ep, ze = J.ze;
    // A singular Jacobian (a multiple solution) makes this step Inf or NaN, which the NaN
    // test below stops at; a nearly singular one a long step, which keep-best discards.
    const T h = T(0.5) / J.minus_det();
    const T r1 = cur.r.x, r2 = cur.r.y, r3 = cur.r.z;
    cur.u = {u0 + h * (-r1 * de * ep - r2 * ze * be + r3 * be * de), u1 + h * (-r1 * ga * ze + r2 * ze * al - r3 * al * de),
             u2 + h * (r1 * ga * ep - r2 * ep * al - r3 * be * ga)};
    const Vec3<T> s = squared_distances(P, cur.u);
    cur.r = {s.x - P.d12, s.y - P.d13, s.z - P.d23};
    cur.err = max_abs3(cur.r);
    if constexpr (keep_best) {
      if (!(cur.err == cur.err)) break;  // NaN: keep the best so far
      if (cur.err < best.err) best = cur;
    } else {
      best = cur;  // NaN ends the loop (the comparison fails)
    }
  }
  return best;
}

// How far depths d.u (with their computed residuals) can be from a solution of the exact
// instance, the rational value of the float input: a bound in the max-norm, in units of
// sqrt(scale), or +Inf where the Newton-Kantorovich theorem cannot place a solution near
// d.u. The exact system is F*(v) = 0 with the exact cosines b* and squared distances d*
// (|b - b*| <= 6 eps, |d - d*| <= 3.5 eps: certify.hpp's rounding analysis of fill_pencil),
// its Jacobian J* = 2 H* (H: half_jacobian with b*).
//   * |F*(u)| <= d.err + 32 eps size: the computed residual's own rounding (rounding_floor,
//     4 eps size, and as much again where d.u = f L was rounded after its residuals were
//     taken, scaled_to_distances), plus 2 |b - b*| |u_i u_j| + |d - d*| <= 9.5 eps size.
//   * |H^-1| <= nu = |adj H| / |det H| for the computed entries of H (|adj H| as computed
//     within 4 eps relative; det H = al de ep + be ga ze within 4 eps of |al de ep| + |be ga ze|,
//     subtracted from |det H| before the division), which are
//     within 16 eps max|u| of H*'s per row (their rounding and b's); with
//     nu 16 eps max|u| <= 1/2 that gives |H*^-1| <= 2 nu, so beta = |J*^-1| <= nu.
//   * J* is affine in v: |J*(v) - J*(w)| <= K |v - w| with K = 8 (each row of H has two
//     entries v_i - b v_j, and |b*| <= 1).
// Kantorovich: with eta = beta |F*(u)| and h = beta K eta < 1/2 (here 16 nu^2 |F*(u)| < 1)
// a solution lies within (1 - sqrt(1 - 2h)) / (beta K) <= 2 eta <= 2 nu |F*(u)| of u.
template <class T>
P3P_INLINE T certified_depth_error(const Pencil<T>& P, const Depths<T>& d) {
  using std::fabs;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const HalfJacobian<T> J = half_jacobian(P, d.u);
  const T al = fabs(J.al), be = fabs(J.be), ga = fabs(J.ga), de = fabs(J.de), ep = fabs(J.ep), ze = fabs(J.ze);
  // adj H by rows, H = [al be 0; ga 0 de; 0 ep ze]: (-de ep, -be ze, be de), (-ga ze, al ze,
  // -al de), (ga ep, -al ep, -be ga); det H = -minus_det.
  const T adj_norm = std::max(de * ep + be * ze + be * de, std::max(ga * ze + al * ze + al * de, ga * ep + al * ep + be * ga));
  const T det_low = fabs(J.minus_det()) - T(4) * eps * (al * de * ep + be * ga * ze);
  const T nu = adj_norm * (T(1) + T(8) * eps) / det_low;
  const T residual = (d.err + T(32) * eps * d.size) * (T(1) + T(8) * eps);
  if (!(det_low > T(0) && nu * T(16) * eps * max_abs3(d.u) <= T(0.5) && T(16) * nu * nu * residual < T(1)))
    return std::numeric_limits<T>::infinity();
  return T(2) * nu * residual * (T(1) + T(8) * eps);
}

// The candidates of a line pair (the lean path's, generic.hpp, and the certificate's,
// certify.hpp): on the line through the vertex w and point P of split_line_pair, the conic
// K (D1 or D2, whichever restricts well there) is the quadratic
//   qa al^2 + 2 qb al be + qc be^2 = 0   for L = al w + be P,
// with qa = K(w) shared by both lines, qb = (K w).P and qc = K(P) over P's two non-zero
// coordinates j, k. Its roots (al : be) are (q : qa) and (qc : q), q = -(qb + sgn(qb)
// sqrt(disc)), disc = qb^2 - qa qc: cancellation-free. K's entries are held as values (a
// reference to D1 or D2 would keep the pencil in memory).
template <class T>
struct LineConic {
  T qa;                     // K(w)
  T kwj, kwk;               // (K w)_j, (K w)_k
  T kjj, kjk, kkk;          // K_jj, K_jk, K_kk
};

// K from kw = K w and qa = K(w) (the lean path tests qa before it needs the rest).
template <class T>
P3P_INLINE LineConic<T> line_conic(const Pencil<T>& P, const Vec3<T>& kw, T qa, int axis, bool use_d1) {
  LineConic<T> K;
  K.qa = qa;
  K.kjj = use_d1 ? P.D1.diagonal_j(axis) : P.D2.diagonal_j(axis);
  K.kjk = use_d1 ? P.D1.off_diagonal_jk(axis) : P.D2.off_diagonal_jk(axis);
  K.kkk = use_d1 ? P.D1.diagonal_k(axis) : P.D2.diagonal_k(axis);
  K.kwj = axis == 0 ? kw.y : kw.x;
  K.kwk = axis == 2 ? kw.y : kw.z;
  return K;
}

// K w for K = D1 or D2.
template <class T>
P3P_INLINE Vec3<T> line_conic_times(const Pencil<T>& P, const Vec3<T>& w, bool use_d1) {
  return use_d1 ? D1_times(P, w) : D2_times(P, w);
}

// Whether |AC| is below 1/100 of the other sides (max-norms: no square overflows): there the
// pencil's basis (D1 and D2 both nearly multiples of M_AC) starts to lose what the instance
// holds; solve and certify then take the instance with B and C relabelled, which changes
// no pose and no count. Above it the labels as given serve as well as any.
template <class T>
bool ac_far_shorter(const std::array<Vec3<T>, 3>& points) {
  const T ab = max_abs3(points[1] - points[0]), ac = max_abs3(points[2] - points[0]), bc = max_abs3(points[2] - points[1]);
  return T(100) * ac < std::min(ab, bc);
}

// The quadratic on line `which` of the pair: qb, qc and disc.
template <class T>
struct LineQuadratic {
  T qb, qc, disc;
};

template <class T>
P3P_INLINE LineQuadratic<T> line_quadratic(const LineConic<T>& K, const LinePair<T>& lines, int which) {
  const T pj = lines.pj[which], pk = lines.pk[which];
  const T qb = K.kwj * pj + K.kwk * pk, qc = (K.kjj * pj + T(2) * K.kjk * pk) * pj + K.kkk * pk * pk;
  return {qb, qc, qb * qb - K.qa * qc};
}

// The two roots (al : be) of a line quadratic with disc >= 0 (above), each made a candidate
// L = al w + be P where it is used (the lean path may stop before the second).
template <class T>
struct LineRoots {
  T ab[2][2];
  Vec3<T> candidate(int c, const Vec3<T>& w, const Vec3<T>& point) const { return ab[c][0] * w + ab[c][1] * point; }
};

template <class T>
P3P_INLINE LineRoots<T> line_roots(const LineConic<T>& K, const LineQuadratic<T>& Q) {
  using std::sqrt;
  const T q = Q.qb >= T(0) ? -(Q.qb + sqrt(Q.disc)) : sqrt(Q.disc) - Q.qb;
  return {{{q, K.qa}, {Q.qc, q}}};
}

// A solution satisfies the distance equations to working precision, or it is not one.
// A refined simple solution sits at the rounding floor (4 eps). Near a double solution the
// Jacobian J is nearly singular and refinement stalls: r ~ J d + O(d^2) leaves depths
// within d ~ sqrt(|r|) of the true ones, so |r| <= 1e4 eps keeps them within
// sqrt(1e4 eps) ~ 1.5e-6 relative (a double root's own sensitivity). Safe as measured: no
// spurious pose on any family of tests/test_solver.py and bench/solve_bench.py.
constexpr double distance_residual_eps = 1e4;
template <class T>
P3P_INLINE bool solves_distance_equations(const Depths<T>& d) {
  return d.err <= T(distance_residual_eps) * std::numeric_limits<T>::epsilon() * d.size;
}

// The pose from scaled depths u and the world point X0 (of row A): the camera points c_i = sqrt(scale) u_i x_i form a
// triangle congruent to the world's, and R [e01 e02 e01 x e02] = [y01 y02 y01 x y02]
// (e0k = X0 - Xk, y0k = c0 - ck) with the world matrix inverted once (Pencil::world_inverse);
// R's third column is the cross product of the first two. Returns false for a pose that
// is not finite (t overflows for points near the largest float). |R| stays below
// 1 / sin(smallest angle of the world triangle), so R itself is finite for finite input;
// how far it is from a rotation follows from the residuals (residual_for_rotation).
// `unit` = sqrt(P.scale), which the lean path has at hand (a square root per pose less).
template <class T>
P3P_INLINE bool pose_from_depths(const Pencil<T>& P, T unit, const Vec3<T>& u, const Vec3<T>& X0, Pose<T>& pose) {
  const Vec3<T> c0 = (unit * u.x) * P.x[0];
  const Vec3<T> y01 = c0 - (unit * u.y) * P.x[1], y02 = c0 - (unit * u.z) * P.x[2];
  const Vec3<T> y3 = cross(y01, y02);
  const Vec3<T>* w = P.world_inverse;
  Mat3<T>& R = pose.R;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 2; ++col) R.m[row][col] = y01[row] * w[0][col] + y02[row] * w[1][col] + y3[row] * w[2][col];
  R.m[0][2] = R.m[1][0] * R.m[2][1] - R.m[2][0] * R.m[1][1];
  R.m[1][2] = R.m[2][0] * R.m[0][1] - R.m[0][0] * R.m[2][1];
  R.m[2][2] = R.m[0][0] * R.m[1][1] - R.m[1][0] * R.m[0][1];
  pose.t = c0 - R * X0;
  // NaN and Inf propagate into the sum (R's entries are bounded when t is finite).
  const T s = pose.t.x + pose.t.y + pose.t.z;
  return s - s == T(0);
}
template <class T>
P3P_INLINE bool pose_from_depths(const Pencil<T>& P, const Vec3<T>& u, const Vec3<T>& X0, Pose<T>& pose) {
  using std::sqrt;
  return pose_from_depths(P, sqrt(P.scale), u, X0, pose);
}

// The largest distance residual (max |r|, scaled units) for which pose_from_depths' R is
// certified a rotation within `tolerance` (|R^T R - I| entrywise; its third column is the
// cross product of the first two, so twice the first two's deviation bounds it).
// Derivation, in units of sqrt(scale): R = Y E^-1 with E = [e01 e02 n], Y = [y01 y02 y3],
// so R^T R - I = E^-T (Y^T Y - E^T E) E^-1 and |R^T R - I| <= |D| / sigma_min(E)^2 with
// D = Y^T Y - E^T E. The distance residuals give D's 2x2 block (D11 = r1, D22 = r2,
// D12 = (r1 + r2 - r3) / 2), D13 = D23 = 0, and D33 = |y3|^2 - |n|^2 <= 5 max|r| to first
// order (|e|^2 <= 1): |D|_F <= 6 max|r|. And sigma_min(E)^2 >= |n|^2 / 2 (the Gram
// determinant of e01, e02 is |n|^2, its trace at most 2). So the deviation is at most
// 12 max|r| / |n|^2 (rotation_deviation_per_residual), plus R's own rounding, below
// 64 eps / |n|^2 (rotation_rounding_eps); the third column doubles the deviation.
constexpr double rotation_deviation_per_residual = 12;
constexpr double rotation_rounding_eps = 64;
template <class T>
P3P_INLINE T residual_for_rotation(const Pencil<T>& P, T tolerance) {
  const T flatness = P.normal_sq / (P.scale * P.scale);  // |n|^2 in units of sqrt(scale)
  const T per_residual = T(rotation_deviation_per_residual);
  return flatness * (tolerance / (T(2) * per_residual)) -
         (T(rotation_rounding_eps) / per_residual) * std::numeric_limits<T>::epsilon();
}

}  // namespace p3p::detail
