// p3p/generic.hpp — the lean path of p3p::solve, for instances certified to be in
// generic position; everything else goes to the complete solver (solve.hpp).
//
// Contract.
//   int p3p::detail::solve_generic(bearings_in_cam, points_in_world, cam_from_world)
// (for double on x86-64, a copy compiled for AVX2 and FMA where the processor has them:
// dispatch.hpp)
// returns n in 0..4 and writes the poses (R, t) with lambda_i x_i = R X_i + t, lambda_i > 0
// (cam_from_world; rows i = A, B, C), or returns -1 and claims nothing. It returns n >= 0
// only when the checks below certify that the instance is far (relative to the working
// precision) from every configuration where solutions merge or where rounding could decide
// their number; then the poses are all the physical solutions, each simple, finite, with
// positive depths, satisfying the distance equations to working precision — the same
// contract as p3p::solve. Floating-point T (double, long double; solve() runs float input
// through double).
//
// Method (derived for p3p on the pencil of pencil.hpp; the line construction from the
// adjugate of one degenerate member follows Ding et al. 2023, "Revisiting the P3P
// problem", CVPR). With unit bearings,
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
//     solution land here, as do four solutions near one line); "one real root" is trusted
//     for skipping a line only with a further margin;
//   * the member not degenerate to within the error bound (the root checked against the
//     conics themselves), or not a real pair of separate lines;
//   * the vertex nearly on the conic (it would be a double intersection);
//   * two intersections on a line closer than ~1e-3 relative (sign of the discriminant
//     within reach of rounding: solve.hpp's pair fit decides those);
//   * a solution with a depth below 1e-3 of the largest (the camera near a world point,
//     where the conditioning decides signs) whose sign the Newton-Kantorovich bound of
//     pencil.hpp's certified_depth_error does not prove for the exact instance (a
//     candidate with two other depths of opposite signs is skipped before: unphysical
//     whatever that sign), or a solution whose refined residual is above the contract's
//     tolerance, or a pose that overflows;
//   * squared lengths or areas outside the comfortably normal range, world coordinates
//     beyond 1e8 scene sizes, or a pose that fails the pose invariant (invariant.hpp: R a
//     rotation by the residual bound, or else by checking the pose itself).
// Each solution is refined by at most two Newton steps on the three distance equations and
// the pose follows in closed form from the two congruent triangles (pencil.hpp's
// refined and pose_from_depths, shared with the complete solver). Every threshold below
// is named where it is used, with the reason for its value.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "p3p/dispatch.hpp"
#include "p3p/invariant.hpp"
#include "p3p/pencil.hpp"
#include "p3p/pose.hpp"
#include "p3p/roots.hpp"

namespace p3p {
namespace detail {

// The lean path's thresholds, each with its reason, defined once: solve_generic_body below
// and the SIMD lanes (batch_lanes.hpp) read them (values in units of eps where named _eps).
namespace lean {

// Error bound of the c_k. Every entry of D1, D2 lies in [-1, 1] (distances are scaled
// to at most 1 and |b_ij| <= 1) and is off by at most ~8 eps absolute (the rounding of
// the squared distances, their scaling and one subtraction); a c_k is a sum of products
// of three entries with coefficients summing to at most 9, so |error c_k| is below
// 9 (3 * 8 + 2) eps + 9 eps ~ 250 eps: c_error = 512 eps. The larger of |det D1|, |det D2|
// must stand clear of it: both (nearly) zero is the pencil with a (nearly) shared line,
// where the cubic is rounding noise.
constexpr double cubic_error_eps = 512;

// The monic cubic's coefficients are c_k / lead: with |lead| > 1e4 c_error their
// relative error stays below 1e-4, so coef_error below is a first-order bound.
constexpr double lead_margin = 1e4;

// The discriminant's own rounding: a few products of terms of size `size`, ~1e3 eps.
constexpr double discriminant_rounding_eps = 1e3;

// det M = 0 to working precision certifies the root (M is evaluated from the conics'
// entries directly, so this does not trust the cubic): M's entries carry at most twice
// the D's error, so det M's error is below ~4 c_error; 100 c_error is that with a margin
// wide enough for the root's own error.
constexpr double member_det_margin = 100;

// A separate real pair: -adj(M)_ii = |w_i|^2 / 4 is the squared sine of the lines' angle
// (times O(1) norms); below 1e8 eps (angle < ~1.5e-4) the two lines, and the points on
// them, are decided by rounding, and the complete solver's careful split takes over.
constexpr double separate_lines_eps = 1e8;

// Points of the line w + P with K: qa al^2 + 2 qb al be + qc be^2 = 0 for L = al w + be P,
// with qb = (K w).P and qc = K(P) over P's two non-zero coordinates j, k. qa = K(w) is
// shared; it is not small, or the vertex would be a (double) intersection point: |K(w)|
// above 1e-8 |w|^2 keeps the vertex at least ~1e-8 (relative) off the conic, where the
// line quadratics below are still far from degenerate.
constexpr double vertex_off_conic = 1e-8;

// The line quadratic's discriminant has rounding ~4 eps (qb^2 + |qa qc|) from its own
// products, plus the member's error amplified by the pair's conditioning (up to ~1e4
// from separate_lines): 1e10 eps relative (~2e-6) keeps its sign certain with a wide
// margin; nearer pairs (the danger cylinder) go to the complete solver's pair fit.
constexpr double line_discriminant_margin_eps = 1e10;

// A depth below 1e-3 of the largest puts the solution near the physical boundary x = 0
// or y = 0 (the camera near a world point). Its sign, and whether the solution exists at
// all, rest there on the conditioning of the instance, which the checks above do not
// bound: a flat scene with the camera within 1e-7 of the points' circumcircle gave a pose
// with a depth of 5e-9 of the largest that the exact instance does not have (found by the
// fuzzer: tests/fuzz/regressions/spurious_pose_near_the_circumcircle*). Such a candidate
// is refined and its signs proved (certified_depth_error), or the instance goes to the
// complete solver, whose certificate (certify.hpp) decides.
constexpr double depth_near_zero = 1e-3;

// The invariant wants every depth above the rounding of R X + t, 8 eps (|X_i| + |t|).
// With |X_i| <= sqrt(3) max|X0| + sqrt(scale) and |t| <= |c0| + sqrt(3) max|X0|, in scaled
// depths (units of sqrt(scale)) that is below 8 eps (4 max|X0| / sqrt(scale) + 1 + max u).
// For world coordinates within 1e8 scene sizes, a depth of at least 1e-3 of the largest
// stands far above it (smaller depths are refused); beyond 1e8, every
// instance goes to the complete solver, which checks the whole invariant.
constexpr double far_coordinates = 1e8;

// The world matrix's inverse grows like 1 / sin(angle at A), and R inherits the depths'
// error (<= 1e4 eps, solves_distance_equations) times that. With sin^2 > 1e4 eps (angle
// > ~1.5e-6 rad) the factor stays below ~7e5 and R's error below ~1.5e-6; flatter
// triangles go to the complete solver, whose poses are more accurate there.
constexpr double collinear_sin2_eps = 1e4;

}  // namespace lean

// Whether the world triangle is far enough from collinear for the pose from depths
// (pencil.hpp's pose_from_depths) to be accurate (lean::collinear_sin2_eps).
template <class T>
P3P_INLINE bool far_from_collinear(const Pencil<T>& P) {
  constexpr T collinear_sin2 = T(lean::collinear_sin2_eps) * std::numeric_limits<T>::epsilon();
  return P.normal_sq > collinear_sin2 * P.a12 * P.a13;
}

// Whether the depths L of a candidate (before scaling) can be those of a physical solution,
// and the depth, clear of 0, whose sign the scaled depths get (`reference`). A depth near
// zero (below lean::depth_near_zero of the largest) decides nothing when two others, clear
// of it, have opposite signs: the candidate is not physical whatever its sign (the same
// reliance on depths above 1e-3 of the largest as the sign test). Otherwise the exact
// solution's sign is proved after refinement (proved_sign_near_boundary), or the instance
// refused.
template <class T>
P3P_INLINE bool physical_signs(const Vec3<T>& L, T& reference) {
  using std::fabs;
  const T a0 = fabs(L.x), a1 = fabs(L.y), a2 = fabs(L.z);
  const T large = std::max(a0, std::max(a1, a2)), near_zero = T(lean::depth_near_zero) * large;
  reference = L.x;
  if (!(std::min(a0, std::min(a1, a2)) > near_zero)) {
    reference = a0 == large ? L.x : (a1 == large ? L.y : L.z);
    const T top = reference;
    return !((a0 > near_zero && L.x * top < T(0)) || (a1 > near_zero && L.y * top < T(0)) || (a2 > near_zero && L.z * top < T(0)));
  }
  return L.x * L.y > T(0) && L.x * L.z > T(0);  // else depths of mixed signs: not physical
}

// A refined candidate with a depth near zero (the camera near a world point, where the
// instance's conditioning decides signs): the exact solution's signs are those of d.u where
// d.u is proved within its distance of one (certified_depth_error, Newton-Kantorovich on
// the exact instance). Returns +1 (proved physical), -1 (a negative depth so proved: no
// physical solution) or 0 (nearer zero: the complete solver decides). A pose with a depth
// this small is checked against the whole pose invariant (it wants depths above the
// rounding of R X + t).
template <class T>
P3P_INLINE int proved_sign_near_boundary(const Pencil<T>& P, const Depths<T>& d, T u_min, T u_max) {
  const T error = certified_depth_error(P, d);
  if (!(u_max > error)) return 0;  // also Inf: not proved
  if (u_min < -error) return -1;
  return u_min > error ? 1 : 0;
}

template <class T>
P3P_INLINE int solve_generic_body(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                  std::array<Pose<T>, 4>& cam_from_world) {
  using std::fabs;
  using std::sqrt;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  constexpr T huge = std::numeric_limits<T>::max();
  // Squared lengths and areas must be normal numbers with room to spare (a subnormal one
  // has lost bits, and its reciprocal may overflow): below min / eps the input goes to the
  // complete solver, which rescales it exactly first (input.hpp).
  constexpr T safe_min = std::numeric_limits<T>::min() / eps;

  const T n0 = dot(bearings[0], bearings[0]), n1 = dot(bearings[1], bearings[1]), n2 = dot(bearings[2], bearings[2]);
  if (!(std::min(n0, std::min(n1, n2)) >= safe_min && std::max(n0, std::max(n1, n2)) <= huge)) return -1;
  const Pencil<T> P = make_pencil(bearings, points);
  // (normal_sq <= a12 a13, so a normal normal_sq keeps both distances normal too.)
  if (!(far_from_collinear(P) && P.normal_sq >= safe_min && P.scale <= huge)) return -1;

  const Cubic<T> c = pencil_cubic(P);
  const bool in_g = fabs(c.c3) >= fabs(c.c0);
  // The monic cubic's A, B, C are c2, c1, c0 over c3 in g and c1, c2, c3 over c0 in 1/g;
  // taken by index, so that the orientation (decided by data) costs no branch.
  const T coefficients[4] = {c.c0, c.c1, c.c2, c.c3};
  const int o = in_g ? 0 : 3, a_index = in_g ? 2 : 1;
  const T lead = coefficients[3 - o];
  // The error bound of the c_k (lean::cubic_error_eps); the larger of |det D1|, |det D2|
  // must stand clear of it (lean::lead_margin).
  const T c_error = T(lean::cubic_error_eps) * eps;
  if (!(fabs(lead) > T(lean::lead_margin) * c_error)) return -1;
  T root;
  const T il = T(1) / lead;
  const T coef_error = c_error * fabs(il);
  const CubicRoots roots = separated_root_monic_cubic(coefficients[a_index] * il, coefficients[3 - a_index] * il,
                                                      coefficients[o] * il, coef_error, T(lean::discriminant_rounding_eps) * eps, root);
  if (roots == CubicRoots::unseparated) return -1;
  // The member M = g1 D1 + g2 D2 (g = g2 / g1), (g1, g2) = (1, root) or (root, 1). The
  // checks below are written for M / s, s = max(1, |root|), the member scaled so that
  // max(|g1|, |g2|) = 1: its entries are then O(1) (the largest distance is 1 and, by the
  // triangle inequality, the largest entry of D1 and of D2 is at least 1/4), so rounding
  // in it is O(eps) absolute. Instead of that division (on the path every later step waits
  // for), their bounds are multiplied by s^3 (det M) and s^2 (adj M); the rest is
  // homogeneous in M.
  const T g1 = in_g ? T(1) : root, g2 = in_g ? root : T(1);
  const T scale = std::max(T(1), fabs(root)), scale2 = scale * scale;
  const Sym3<T> M = pencil_member(P, g1, g2);
  // On M's lines D1 and D2 restrict to proportional quadratics; K is the larger one.
  const bool use_d1 = fabs(g2) >= fabs(g1);

  // M is a real line pair iff adj M = -w w^T / 4 with w, the vertex, real (pencil.hpp);
  // det M = 0 to working precision certifies the root (lean::member_det_margin).
  const Sym3<T> A = M.adj();
  if (!(fabs(M.det_with(A)) <= T(lean::member_det_margin) * c_error * scale2 * scale)) return -1;  // not degenerate
  const int axis = most_negative_diagonal(A);
  // A separate real pair (lean::separate_lines_eps).
  if (!(A.diagonal(axis) < -(T(lean::separate_lines_eps) * eps) * scale2)) return -1;
  const LinePair<T> lines = split_line_pair(M, A, axis);
  const Vec3<T>& w = lines.vertex;

  // The line quadratics (pencil.hpp's line_conic), qa = K(w) clear of 0
  // (lean::vertex_off_conic).
  const Vec3<T> kw = line_conic_times(P, w, use_d1);
  const T qa = dot(kw, w);
  if (!(fabs(qa) > T(lean::vertex_off_conic) * dot(w, w))) return -1;
  const LineConic<T> K = line_conic(P, kw, qa, axis, use_d1);
  const T rotation_residual = residual_for_rotation(P, rotation_tolerance<T>());
  const T unit = sqrt(P.scale);
  if (!(max_abs3(points[0]) <= T(lean::far_coordinates) * unit)) return -1;  // (the depths' rounding)
  int n = 0;
  for (int which = 0; which < 2; ++which) {
    const LineQuadratic<T> Q = line_quadratic(K, lines, which);
    const T spread = Q.qb * Q.qb + fabs(K.qa * Q.qc);
    if (!(fabs(Q.disc) > (T(lean::line_discriminant_margin_eps) * eps) * spread)) return -1;  // a near pair
    if (Q.disc < T(0)) continue;  // the line through a conjugate pair
    const LineRoots<T> line = line_roots(K, Q);
    for (int c = 0; c < 2; ++c) {
      const Vec3<T> L = line.candidate(c, w, lines.point[which]);
      T reference;
      if (!physical_signs(L, reference)) continue;
      const Depths<T> d = refined<false>(P, scaled_to_distances(P, L, reference), 2);
      if (!solves_distance_equations(d)) return -1;
      // The depths after refinement (which may have moved one towards 0, or past it).
      const T u_min = std::min(d.u.x, std::min(d.u.y, d.u.z)), u_max = std::max(d.u.x, std::max(d.u.y, d.u.z));
      const bool near_boundary = !(u_min > T(lean::depth_near_zero) * u_max);
      if (near_boundary) {
        const int sign = proved_sign_near_boundary(P, d, u_min, u_max);
        if (sign == 0) return -1;
        if (sign < 0) continue;
      }
      // The pose invariant (invariant.hpp): R is a rotation within its tolerance when the
      // residuals are below residual_for_rotation (pencil.hpp's derivation), t is finite
      // (pose_from_depths), the depths' signs were checked before scaling, and the bearings
      // are matched by construction (R maps X0 - Xk onto c0 - ck up to rounding, and t
      // puts A on its ray). A pose failing any of it goes to the complete solver.
      // (d.err is computed: the true residual may be larger by its rounding, 4 eps size.)
      // Where that a-priori bound is too coarse (thin world triangles: it grows like
      // 1 / |n|^2), or a depth is near zero, the pose itself is checked against the whole
      // invariant, as the complete path checks its poses; the count does not depend on it.
      if (!pose_from_depths(P, unit, d.u, points[0], cam_from_world[n])) return -1;  // Inf or NaN
      if ((near_boundary || !(d.err + rounding_floor(d.size) <= rotation_residual)) &&
          !satisfies_pose_invariant(cam_from_world[n], bearings, points))
        return -1;
      ++n;
    }
    if (roots == CubicRoots::one_real) break;  // the other line holds a conjugate pair
  }
  return n;
}

#ifdef P3P_FMA_DISPATCH
// The lean path compiled for AVX2 and FMA (dispatch.hpp), for processors that have them.
P3P_TARGET_AVX2_FMA inline int solve_generic_avx2_fma(const std::array<Vec3<double>, 3>& bearings,
                                                      const std::array<Vec3<double>, 3>& points,
                                                      std::array<Pose<double>, 4>& cam_from_world) {
  return solve_generic_body(bearings, points, cam_from_world);
}
#endif

template <class T>
int solve_generic_default(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                          std::array<Pose<T>, 4>& cam_from_world) {
  return solve_generic_body(bearings, points, cam_from_world);
}

// (A small dispatcher, inlined into solve(); the two bodies are functions of their own.)
template <class T>
P3P_INLINE int solve_generic(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                             std::array<Pose<T>, 4>& cam_from_world) {
#ifdef P3P_FMA_DISPATCH
  if constexpr (std::is_same<T, double>::value) {
    if (cpu_has_avx2_fma()) return solve_generic_avx2_fma(bearings, points, cam_from_world);
  }
#endif
  return solve_generic_default(bearings, points, cam_from_world);
}

}  // namespace detail
}  // namespace p3p
