// p3p/certify.hpp — the certified number of poses of float input, or "critical" and why.
//
// Contract.
//   Certificate p3p::certify(bearings_in_cam, points_in_world)
// takes the input at its exact rational value (the instance p3p.exact_pose_count counts) and
// returns either its exact number of physical solutions (count >= 0), proved with the
// rounding analysis below, or count = -1 with the reason the proof failed (Critical): the
// instance is within the reach of rounding of a configuration where the count changes, or
// the fast construction of the candidates did not find them all. `status` is the input's
// Status (input.hpp): a certificate is given only for valid input. No threshold is tuned:
// every comparison is of a computed value against a proved bound on its error, so a
// certified count is never wrong (tests/cpp/test_certify.cpp, bench/certify_bench.py).
// solve_certified.hpp gives the poses with the certificate of the same computation.
//
// Method (derived for p3p; Krawczyk 1969 / Moore 1977 for the existence test). With unit
// bearings and the squared distances over their maximum (pencil.hpp), the depths are the
// common points of the two conics L^T D1 L = L^T D2 L = 0 of P^2; a real common point is a
// physical solution iff its three coordinates have one sign (every real point has a real
// scale: its squared camera distances are positive).
//  1. Candidates: the lean path's construction (generic.hpp): a real root of the pencil's
//     cubic, its member's two lines, their points on one conic.
//  2. Each candidate is enclosed (enclose_point) in a chart where one of its coordinates
//     is 1 (A's depth, unless it is below 1/16 of the largest: then the largest): there
//     the conics are two quadratics F in two unknowns z with Jacobian 2V,
//     V = [D1 z, D2 z] restricted to the free coordinates, which moves by at most 4 per
//     unit step (entries of size <= 1). With Y = adj(V) / (2 det V), eta >= |Y F(z)| and
//     kappa >= |I - Y J(z)| (max-norms), the test 16 |adj V| eta < (det V - kappa)^2 proves
//     exactly one solution in the box of radius rho = 2 eta / (det V - kappa) about z. The
//     box decides the depths' signs, or it straddles 0 (Critical::depth_near_zero; for the
//     depth of C, x = |PA| / |PC| and y run off to infinity: Critical::near_infinity).
//     Boxes must be apart: the cross product of their centres (as points of P^2, in any
//     two charts) larger than the boxes and its rounding can make it (apart()).
//  3. Completeness: the conics meet in four points counted with multiplicity. The binary
//     cubic det(D1 + g D2) has discriminant Delta != 0 exactly when the four are distinct,
//     and then Delta < 0 means exactly two are real, Delta > 0 four or none. So four
//     proved boxes are all the solutions; two are when Delta < 0 is proved; none are when
//     a member of the pencil is proved definite (Sylvester's criterion with error bounds).
//     Where Delta's sign is below its bound but two real boxes are proved, a box proving a
//     non-real solution on the member's other line completes them (complex_box.hpp: with
//     its conjugate, four distinct solutions; all four near one line, as with nearly
//     coincident points, put Delta far below its rounding though none is near another).
//     Anything short of this is critical (Critical::near_double, or near_circumcircle when
//     every cubic coefficient is within its bound of 0).
//  4. A critical valid instance is proved again in double-double. First with the pencil
//     in double-double W only where double's rounding stood in the way (certify_with_wide_pencil):
//     Delta's sign from W's cubic where two boxes are proved and only it is missing, or
//     every box again with F and its bound from W (V from the pencil in T); otherwise the
//     whole proof
//     (certify_in_double_double: the same steps at rounding unit 2^-100, the cubic's root
//     polished by Newton steps and two Newton steps on each candidate first): this decides
//     all but the instances within ~1e-30 of a configuration where the count changes.
// Error bounds (u = eps / 2 of the working type, certified_epsilon; IEEE round to nearest —
// a fused multiply-add only removes a rounding; under -ffast-math nothing is certified):
//   b_ij: the bearings are normalised (1/sqrt: 4.5u per component) and dotted (3u):
//         |b - b*| <= 12u;  d_ij: differences, squares, sum and the division by the float
//         `scale`: |d - d*| <= 7u.  So each entry of D1, D2 (all of size <= 1) is within 20u
//         of the exact one, and each cubic coefficient, a sum of at most 9 products of three
//         entries evaluated with 5 roundings, within 27 * 20u + 45u < delta_c = 512 eps.
//   F(z) as computed (D z, then the dot with z; |z| <= Z, Enclosure::size <= 16):
//         coefficients 9 * 20u Z^2, rounding 6u * 9 Z^2: within 128 eps Z^2.  V's entries:
//         (3 * 20u + 9u) Z, 72 eps Z per row.
//   adj V is exact (V's own entries); det V = t1 - t2 within 2u (|t1| + |t2|).
// Each bound carries a factor (1 + 16 eps) for the rounding of the bound itself, and
// Sylvester's and the discriminant's bounds follow from delta_c as written beside them.
// Outside the lean path's range (huge, tiny or subnormal squares), and for input that
// input_status might reject, the instance is judged by input_status and rescaled exactly
// by powers of two (input.hpp), which changes no count.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "p3p/circumcircle.hpp"
#include "p3p/complex_box.hpp"
#include "p3p/ddouble.hpp"
#include "p3p/dispatch.hpp"
#include "p3p/input.hpp"
#include "p3p/members.hpp"
#include "p3p/pencil.hpp"
#include "p3p/roots.hpp"
#include "p3p/verify.hpp"

namespace p3p {

// Why a certificate could not be given (the instance is critical to working precision).
enum class Critical : std::uint8_t {
  none = 0,               // certified
  near_double = 1,        // two solutions within rounding of each other (a multiple root)
  depth_near_zero = 2,    // a solution with the depth of A or B within rounding of 0
  near_infinity = 3,      // a solution with the depth of C within rounding of 0 (x, y -> inf)
  near_circumcircle = 4,  // the pencil within rounding of a shared line: an infinite family
  unverified = 5,         // the candidates were not all found (rare; the exact oracle decides)
  invalid_input = 6,      // not a P3P instance (Certificate::status says why)
};
constexpr int critical_count = 7;

// The enumerator's name as spelled above (the Python enum is built from these).
inline const char* name(Critical c) {
  static const char* const names[critical_count] = {"none",           "near_double", "depth_near_zero", "near_infinity",
                                                    "near_circumcircle", "unverified", "invalid_input"};
  const int k = static_cast<int>(c);
  return k < critical_count ? names[k] : "unknown";
}

inline const char* describe(Critical c) {
  switch (c) {
    case Critical::none: return "certified";
    case Critical::near_double: return "two solutions within rounding of each other (near-double root)";
    case Critical::depth_near_zero: return "a solution with a depth within rounding of zero (near the physical boundary)";
    case Critical::near_infinity: return "a solution near infinity (the depth of C within rounding of zero)";
    case Critical::near_circumcircle: return "near an infinite solution set (the camera near the circumcircle, in the plane)";
    case Critical::unverified: return "the solutions could not all be verified in floating point";
    case Critical::invalid_input: return "not a P3P instance";
  }
  return "unknown";
}

struct Certificate {
  int count = -1;                     // the exact number of physical solutions, or -1 (critical)
  Critical reason = Critical::unverified;
  Status status = Status::ok;         // the input's status (ok for a valid instance)
  bool certified() const { return count >= 0; }
};

namespace detail {


// No real base point: Delta > 0 (three real roots t_k of the oriented cubic) and a member
// between two of them, or through infinity, definite. Cold: real scenes always have a real
// solution, so only input that is no scene gets here.
template <class T>
P3P_COLD bool no_real_solution(const Pencil<T>& P, const Cubic<T>& c, bool in_g) {
  T t[3];
  const int n = in_g ? real_roots_cubic(c.c3, c.c2, c.c1, c.c0, t) : real_roots_cubic(c.c0, c.c1, c.c2, c.c3, t);
  if (n != 3) return false;
  std::sort(t, t + 3);
  const T mids[2] = {(t[0] + t[1]) / T(2), (t[1] + t[2]) / T(2)};
  for (const T g : mids) {
    if (in_g ? member_definite(P, T(1), g) : member_definite(P, g, T(1))) return true;
  }
  return in_g ? member_definite(P, T(0), T(1)) : member_definite(P, T(1), T(0));
}

// What step 1 and 2 found: the verified solutions (physical ones first is not required).
// (At most two lines of two points each: four. The boxes are left unset until found: a
// union with an empty constructor, as their Vec3s would otherwise be zeroed.)
template <class T>
struct Verified {
  union Boxes {
    Boxes() {}
    Enclosure<T> box[4];
  } storage;
  int n = 0;
  // Set by a critical certify_pencil whose two boxes are proved and apart and whose only
  // failure is the sign of the cubic's discriminant (exactly two real solutions iff it is
  // negative): certify_with_wide_pencil may decide that sign in double-double.
  bool discriminant_undecided = false;
  Enclosure<T>& operator[](int k) { return storage.box[k]; }
  const Enclosure<T>& operator[](int k) const { return storage.box[k]; }
};

// The certificate where no box carries the count: 0 solutions where Delta > 0 is proved and
// a member is definite (no_real_solution), else critical (near_double where Delta's sign is
// undecided).
template <bool wide, class T>
P3P_COLD Certificate without_boxes(const Pencil<T>& P, const Cubic<T>& c, bool in_g, T delta_c, const Pencil<ddouble>* W,
                                   Certificate cert) {
  const int delta_sign = delta_sign_of<wide>(c, delta_c, W);
  if (delta_sign > 0 && no_real_solution(P, c, in_g)) {
    cert.count = 0;
    cert.reason = Critical::none;
  } else {
    cert.reason = delta_sign == 0 ? Critical::near_double : Critical::unverified;
  }
  return cert;
}

// Steps 1-3 on a pencil in range (make_pencil of valid, normally scaled input). `refine`:
// Newton steps on the physical solutions after their test (the poses of solve_certified
// want them; the count does not).
template <bool refine, class T, bool wide = false>
P3P_INLINE Certificate certify_pencil(const Pencil<T>& P, Verified<T>& found, const Pencil<ddouble>* W = nullptr) {
  using std::fabs;
  using std::sqrt;
  const T eps = certified_epsilon<T>();
  const T delta_c = T(512) * eps;  // the cubic coefficients' error bound (contract comment)
  Certificate cert;
  found.n = 0;
  found.discriminant_undecided = false;
#ifdef __FAST_MATH__
  // -ffast-math reorders and contracts arithmetic past the bounds' rounding model: nothing
  // is proved (solve() still works; every certificate says why not).
  cert.reason = Critical::unverified;
  return cert;
#endif
  const Cubic<T> c = pencil_cubic(P);
  const bool in_g = fabs(c.c3) >= fabs(c.c0);
  const T lead = in_g ? c.c3 : c.c0;
  if (!(std::max(std::max(fabs(c.c0), fabs(c.c1)), std::max(fabs(c.c2), fabs(c.c3))) > delta_c)) {
    cert.reason = Critical::near_circumcircle;  // every member degenerate within rounding
    return cert;
  }
  // A degenerate member: from a root of the cubic (its accuracy matters only for the
  // candidates; the boxes prove), or the cold choice among all of them.
  T g1 = T(1), g2 = T(0);
  if (!member_of_cubic(P, c, in_g, lead, delta_c, g1, g2)) {
    cert.reason = delta_sign_of<wide>(c, delta_c, W) == 0 ? Critical::near_double : Critical::unverified;
    return cert;
  }
  const Sym3<T> M = pencil_member(P, g1, g2);
  const Sym3<T> A = M.adj();
  const int axis = most_negative_diagonal(A);
  int delta_sign = 2;  // not computed yet
  if (!(A.diagonal(axis) < T(0))) {
    // Not a real pair of lines: with three real roots the member may hold two conjugate
    // lines; the instance then has no real solution, or another member carries them.
    return without_boxes<wide>(P, c, in_g, delta_c, W, cert);
  }
  const LinePair<T> lines = split_line_pair(M, A, axis);
  const Vec3<T>& w = lines.vertex;
  const bool use_d1 = fabs(g2) >= fabs(g1);
  const Vec3<T> kw = line_conic_times(P, w, use_d1);
  const LineConic<T> K = line_conic(P, kw, dot(kw, w), axis, use_d1);
  int complex_line = -1;  // a line whose two points are (approximately) complex
  for (int which = 0; which < 2; ++which) {
    const LineQuadratic<T> Q = line_quadratic(K, lines, which);
    if (!(Q.disc >= T(0))) complex_line = which;
    if (Q.disc >= T(0)) {
      const LineRoots<T> roots = line_roots(K, Q);
      for (int c = 0; c < 2; ++c) {
        const Vec3<T> L = roots.candidate(c, w, lines.point[which]);
        if (!(dot(L, L) > T(0))) {
          cert.reason = Critical::near_double;  // the two points of the line coincide at 0
          return cert;
        }
        Enclosure<T>& e = found[found.n];  // kept only if accepted (found.n + 1)
        e = enclose_point<std::is_same<T, ddouble>::value || wide ? 2 : 0, wide>(P, L, W);
        if (refine && e.sign == 1) {
          // The pose wants the solution to working precision (the box is proved as it is).
          const Depths<T> r = refined<false>(P, scaled_to_distances(P, e.z), 2);
          e.refined_u = r.u;
          e.refined_err = r.err;
        }
        if (!e.verified) {
          cert.reason = Critical::near_double;
          return cert;
        }
        if (e.sign < 0) {
          cert.reason = e.zero_axis == 2 ? Critical::near_infinity : Critical::depth_near_zero;
          return cert;
        }
        ++found.n;
      }
    }
    if (found.n == 2) {
      // Two real solutions are all of them when the cubic has one real root.
      if (delta_sign == 2) delta_sign = delta_sign_of<wide>(c, delta_c, W);
      if (delta_sign < 0) break;
    }
  }
  // The boxes hold distinct points (each line gives two boxes: 0, 2 or 4 of them; every
  // pair tested, without a branch per pair).
  bool distinct = found.n < 2 || apart(found[0], found[1]);
  if (found.n == 4) {
    // (as ints: & on bools is what is meant, and clang warns of it)
    distinct = (int(distinct) & int(apart(found[0], found[2])) & int(apart(found[0], found[3])) &
                int(apart(found[1], found[2])) & int(apart(found[1], found[3])) & int(apart(found[2], found[3]))) != 0;
  }
  if (!distinct) {
    cert.reason = Critical::near_double;
    return cert;
  }
  if (found.n == 2 && delta_sign == 2) delta_sign = delta_sign_of<wide>(c, delta_c, W);
  // Two real solutions are all of them where Delta < 0 is proved, or where the other line
  // carries a proved non-real pair (complex_box.hpp: four solutions near one line, whose
  // Delta is below its rounding).
  const bool complete = found.n == 4 || (found.n == 2 && delta_sign < 0) ||
                        (found.n == 2 && delta_sign == 0 && complex_line >= 0 &&
                         non_real_pair_proved(P, K, lines, complex_line));
  if (!complete) {
    if (found.n == 0) return without_boxes<wide>(P, c, in_g, delta_c, W, cert);
    cert.reason = delta_sign == 0 ? Critical::near_double : Critical::unverified;
    found.discriminant_undecided = found.n == 2 && delta_sign == 0;
    return cert;
  }
  cert.count = 0;
  for (int k = 0; k < found.n; ++k) cert.count += found[k].sign == 1;
  cert.reason = Critical::none;
  return cert;
}

// Whether make_pencil of this input is in the range the error bounds assume: normal squared
// lengths and areas with room to spare (the lean path's own gate, generic.hpp).
template <class T>
P3P_INLINE bool pencil_in_range(const std::array<Vec3<T>, 3>& bearings, const Pencil<T>& P) {
  const T eps = certified_epsilon<T>();
  const T safe_min = std::numeric_limits<T>::min() / eps;
  const T huge = std::numeric_limits<T>::max();
  for (int i = 0; i < 3; ++i) {
    const T n = dot(bearings[i], bearings[i]);
    if (!(n >= safe_min && n <= huge)) return false;
  }
  const T smallest = std::min(P.a12, std::min(P.a13, P.d23 * P.scale));
  return smallest >= safe_min && P.scale <= huge && P.normal_sq >= safe_min;
}

// Whether the input is certainly one that input_status (input.hpp) accepts, from what the
// pencil holds: bearings not all parallel (a cosine clear of +-1), points not coincident
// (each squared side above (2 coincident_ulps eps)^2 = 64 eps^2 times a bound on the
// squared coordinates: a max-norm difference above coincident_ulps eps of the coordinates,
// input_status's test, with a factor 2 to spare) and not collinear (the sine at A above
// 4 collinear_sine = 4e-14, twice input_status's bound beyond rounding). Anything else
// takes input_status itself (certify_rescaled), so certify and solve judge every input
// alike.
template <class T>
P3P_INLINE bool clearly_valid(const std::array<Vec3<T>, 3>& points, const Pencil<T>& P) {
  using std::fabs;
  const T eps = certified_epsilon<T>();
  const T not_parallel = T(1) - T(1024) * eps;
  if (!(fabs(P.b12) < not_parallel || fabs(P.b13) < not_parallel || fabs(P.b23) < not_parallel)) return false;
  // Every coordinate is within |X_A| + |X_i - X_A| of 0: its square below 2 (|X_A|^2 + scale).
  const T m0 = max_abs3(points[0]);
  // (2 coincident_ulps eps)^2 times the squared coordinates' bound, with the factor 2.
  const T twice_ulps = T(2) * T(coincident_ulps) * eps;
  const T coincident = T(2) * twice_ulps * twice_ulps * (m0 * m0 + P.scale);
  const T a23 = P.d23 * P.scale;
  const T sine = T(4) * T(collinear_sine);
  return P.a12 > coincident && P.a13 > coincident && a23 > coincident * (T(1) + T(8) * eps) &&
         P.normal_sq > sine * sine * P.a12 * P.a13;
}

// A camera on the circumcircle of the points, in their plane (circumcircle.hpp): the
// certificate says so (infinitely many solutions) and true is returned.
template <class T>
P3P_COLD bool marked_on_circumcircle(const NormalizedInstance<T>& N, Certificate& cert) {
  if (!camera_on_circumcircle(N.bearings, N.points)) return false;
  cert.status = Status::infinite_solutions;
  cert.reason = Critical::near_circumcircle;
  return true;
}

template <bool for_poses, class T>
P3P_COLD Certificate certify_rescaled(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                      Verified<T>& found, Pencil<T>& P) {
  Certificate cert;
  found.n = 0;
  found.discriminant_undecided = false;
  cert.status = input_status(bearings, points);
  if (cert.status != Status::ok) {
    cert.reason = Critical::invalid_input;
    return cert;
  }
  const NormalizedInstance<T> N = normalized_instance(bearings, points);
  if (marked_on_circumcircle(N, cert)) return cert;
  fill_pencil<T, for_poses>(P, N.bearings, N.points);
  if (!pencil_in_range(N.bearings, P)) {
    cert.reason = Critical::unverified;
    return cert;
  }
  return certify_pencil<for_poses>(P, found);
}

// The certificate with the pencil it was computed on (the poses and flags of
// solve_certified use it: for_poses builds its pose part and refines the candidates).
template <bool for_poses, class T>
P3P_INLINE Certificate certify_with(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                    Verified<T>& found, Pencil<T>& P, bool& rescaled) {
  fill_pencil<T, for_poses>(P, bearings, points);
  rescaled = !(pencil_in_range(bearings, P) && clearly_valid(points, P));
  if (!rescaled) {
    Certificate cert = certify_pencil<for_poses>(P, found);
    if (cert.certified() || cert.reason != Critical::unverified) return cert;
  }
  rescaled = true;
  return certify_rescaled<for_poses>(bearings, points, found, P);
}

// The rows of N in double-double (exactly).
inline void widened_exactly(const NormalizedInstance<double>& N, std::array<Vec3<ddouble>, 3>& bearings,
                            std::array<Vec3<ddouble>, 3>& points) {
  for (int i = 0; i < 3; ++i) {
    bearings[i] = {ddouble(N.bearings[i].x), ddouble(N.bearings[i].y), ddouble(N.bearings[i].z)};
    points[i] = {ddouble(N.points[i].x), ddouble(N.points[i].y), ddouble(N.points[i].z)};
  }
}

// The proof of step 4 on the rescaled double instance N converted exactly to ddouble
// (for_poses: the pencil's pose part and refined depths too, for the careful path's poses).
struct WideCertificate {
  std::array<Vec3<ddouble>, 3> bearings, points;
  Pencil<ddouble> P;
  Verified<ddouble> found;
  Certificate cert;
};

template <bool for_poses>
void certify_widened(const NormalizedInstance<double>& N, WideCertificate& W) {
  widened_exactly(N, W.bearings, W.points);
  fill_pencil<ddouble, for_poses>(W.P, W.bearings, W.points);
  if (pencil_in_range(W.bearings, W.P)) W.cert = certify_pencil<for_poses>(W.P, W.found);
}

// A critical certificate of valid input, proved again with the pencil W of the exact
// instance in double-double (its squared distances and cosines within 2^-100 of the exact
// ones) where double's rounding was the obstacle, before the whole retry: where two boxes
// are proved and apart and only Delta's sign is missing (Verified::discriminant_undecided),
// that sign from W's cubic; otherwise every box again with its residuals from W
// (enclose_point's `wide`: two solutions within ~1e-6 of each other, whose boxes double
// cannot prove), Delta's sign from W's cubic where the double one is undecided. W's D1 and
// D2 are those of P's instance: they depend on the unit bearings and the ratios of squared
// distances only, which the exact rescaling of N (and certify_rescaled's) does not change.
// Returns true with `cert` (and `found`, the boxes in P's charts) certified; false leaves
// both as they were. Cold: ~2e-4 of random scenes; a third of the whole retry's time.
template <bool refine, class T>
P3P_COLD bool certify_with_wide_pencil(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                       const Pencil<T>& P, Verified<T>& found, Certificate& cert) {
  if constexpr (std::is_same<T, double>::value) {
    if (cert.status != Status::ok) return false;
    std::array<Vec3<ddouble>, 3> wb, wx;
    widened_exactly(normalized_instance(bearings, points), wb, wx);
    Pencil<ddouble> W;
    fill_pencil<ddouble, false>(W, wb, wx);
    if (!pencil_in_range(wb, W)) return false;
    if (found.discriminant_undecided) {
      if (discriminant_sign(pencil_cubic(W), ddouble(512) * certified_epsilon<ddouble>()) >= 0) return false;
      cert.count = int(found[0].sign == 1) + int(found[1].sign == 1);
      cert.reason = Critical::none;
      return true;
    }
    Verified<double> wide_found;
    const Certificate wide = certify_pencil<refine, double, true>(P, wide_found, &W);
    if (!wide.certified()) return false;
    found = wide_found;
    cert.count = wide.count;
    cert.reason = Critical::none;
    return true;
  } else {
    (void)bearings, (void)points, (void)P, (void)found, (void)cert;
    return false;
  }
}

// The retry of a critical valid instance in double-double (about 2^-100 instead of 2^-53):
// the same proof on the exactly rescaled instance, converted exactly. Cold: critical
// instances are ~0.02% of random scenes; at a degenerate layout this decides all but
// those within ~1e-30 of it. Returns the certificate, or `critical` if it fails too.
template <class T>
P3P_COLD Certificate certify_in_double_double(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                              const Certificate& critical) {
  if constexpr (std::is_same<T, double>::value) {
    WideCertificate W;
    certify_widened<false>(normalized_instance(bearings, points), W);
    if (W.cert.certified()) return W.cert;
    // With |AC| the shortest side by far, D1 and D2 are both nearly multiples of M_AC
    // (pencil.hpp: each is d_AC M_. - d_.. M_AC, or d_.. M_AC - d_AC M_.), a basis of the
    // pencil too ill-conditioned for its line pairs (nearly coincident A and C: every
    // cubic coefficient near 0). Relabelling B and C changes no count and gives the basis
    // the other sides make.
    if (ac_far_shorter(points)) {
      const std::array<Vec3<T>, 3> b{bearings[0], bearings[2], bearings[1]}, X{points[0], points[2], points[1]};
      certify_widened<false>(normalized_instance(b, X), W);
      if (W.cert.certified()) return W.cert;
    }
    return critical;
  } else {
    (void)bearings, (void)points;
    return critical;
  }
}

// float rows in double, exactly (float input is certified and solved in double).
template <class T>
std::array<Vec3<double>, 3> rows_in_double(const std::array<Vec3<T>, 3>& v) {
  return {Vec3<double>{v[0].x, v[0].y, v[0].z}, Vec3<double>{v[1].x, v[1].y, v[1].z},
          Vec3<double>{v[2].x, v[2].y, v[2].z}};
}

}  // namespace detail

namespace detail {

// certify() for double or long double: the proof in T, then in double-double if critical.
template <class T>
P3P_INLINE Certificate certify_body(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  Verified<T> found;
  Pencil<T> P;
  bool rescaled = false;
  Certificate cert = certify_with<false>(bearings, points, found, P, rescaled);
  if (cert.certified() || cert.status != Status::ok) return cert;
  if (certify_with_wide_pencil<false>(bearings, points, P, found, cert)) return cert;
  return certify_in_double_double(bearings, points, cert);
}

#ifdef P3P_FMA_DISPATCH
// The proof compiled for AVX2 and FMA (dispatch.hpp), for processors that have them. The
// bounds hold unchanged: a fused multiply-add rounds once where the analysis counts two
// roundings (the contract comment's error model is per operation, each at most u relative).
P3P_TARGET_AVX2_FMA inline Certificate certify_avx2_fma(const std::array<Vec3<double>, 3>& bearings,
                                                        const std::array<Vec3<double>, 3>& points) {
  return certify_body(bearings, points);
}
#endif

template <class T>
Certificate certify_default(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  return certify_body(bearings, points);
}

}  // namespace detail

template <class T>
inline Certificate certify(const std::array<Vec3<T>, 3>& bearings_in_cam, const std::array<Vec3<T>, 3>& points_in_world) {
  static_assert(std::is_floating_point<T>::value, "p3p::certify takes float, double or long double input");
  if constexpr (std::is_same<T, float>::value) {
    // float input is exactly representable in double: its certificate is the double one.
    return certify(detail::rows_in_double(bearings_in_cam), detail::rows_in_double(points_in_world));
  } else {
#ifdef P3P_FMA_DISPATCH
    if constexpr (std::is_same<T, double>::value) {
      if (detail::cpu_has_avx2_fma()) return detail::certify_avx2_fma(bearings_in_cam, points_in_world);
    }
#endif
    return detail::certify_default(bearings_in_cam, points_in_world);
  }
}

}  // namespace p3p
