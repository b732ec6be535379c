// p3p/noise.hpp — the number of poses certified for every instance within the given noise.
//
// Contract.
//   Certificate p3p::certify_under_noise(bearings_in_cam, points_in_world, Noise noise,
//                                        NoiseSolutions* solutions = nullptr)
// says how many physical solutions EVERY instance has whose bearings are each within the
// angle noise.bearing_angle (radians) of the given ones and whose world points are each
// within noise.point_coordinate (world units, per coordinate) of the given ones; or, as
// Certificate::count = -1 with a Critical reason, why that could not be proved: a pair of
// solutions that may meet within the noise (near_double: a double root, or a complex pair
// that may turn real, is within reach), a depth of A or B that may reach 0
// (depth_near_zero), a depth of C that may (near_infinity), or a side that may shrink to 0
// under the point noise (unverified). Noise {0, 0} is certify() itself (certify.hpp),
// unchanged. Invalid input, or noise that is negative or not finite, gives
// Critical::invalid_input (Status as input_status says, ok for bad noise). A certified
// count holds for every instance in the set, never only for most of them.
//
// Method (derived for p3p). In x = |PA|/|PC|, y = |PB|/|PC| the law of cosines in the
// three triangles P-A-B, P-B-C, P-A-C, divided by |PC|^2 and by |AB|^2, is
//     F1 = (1-a) y^2 - a x^2 - p y + a r x y + 1 = 0,
//     F2 = (1-b) x^2 - b y^2 - q x + b r x y + 1 = 0          (params.hpp, docs/conventions.md)
// and, homogenised in the depths v = (X, Y, Z) ~ (x, y, 1), two conics v^T C_m v = 0 of
// P^2 (ConicBox). A real point with all three coordinates of one sign is a pose.
//  1. The noise set lies in a box of parameters (noise_box): an angle between two bearings
//     moves by at most 2 sigma, so p = 2 cos(angle) by at most 4 sigma |sin| + 4 sigma^2
//     (Taylor with |cos''| <= 1); a side moves by at most 2 sqrt(3) s, and a, b lie between
//     the quotients of the sides' extreme values. Every bound is rounded outward (below).
//     The conics' entries are then intervals c +- d (F and J are linear in them).
//  2. The four solutions of the centre instance: the quartic Res_y(F1, F2) = U^2 - V W in x
//     (U = b F1 + (1-a) F2 without its y term, V its y coefficient, quartic_in_x), its roots
//     by Ferrari's resolvent, y = -U(x) / V(x) (both roots of F2 in y where V(x) ~ 0: two
//     solutions share x), each in the chart of P^2 where its largest depth is 1 (so a
//     solution near infinity in (x, y) is not ill-conditioned); Newton steps there only
//     where the proof fails at Ferrari's point.
//  3. Each solution is proved over the whole box by a Krawczyk-type contraction in the
//     polydisc B of radius rho about it in its chart's two free coordinates (prove_disc):
//     with Y ~ J^-1 at the centre and, for every parameter in the box and z in B,
//     |Y F(centre)| <= eta and ||I - Y J(z)|| <= k0 + k1 rho (max-norm),
//     eta + (k0 + k1 rho) rho <= rho and k0 + k1 rho < 1 make z -> z - Y F(z) a
//     contraction of B into itself: exactly one solution in B, simple (Y J invertible),
//     for every instance of the box. A disc with a real centre is symmetric under
//     conjugation, and the system is real: its one solution is real. A disc whose free
//     coordinates' imaginary parts exceed rho in one of them holds a non-real solution, and
//     the conjugate disc the conjugate one (only one of each pair is proved).
//  4. Four pairwise disjoint proved discs (disjoint_discs, across charts) are four
//     isolated solutions, so the conics share no component, and by Bezout they are all
//     the solutions, for every instance of the box. The count is that of the real discs
//     whose free coordinates are both > rho (the chart's own is 1). A real disc reaching
//     0 in a free coordinate while no other is surely negative is depth_near_zero
//     (near_infinity for the depth of C); a disc not proved, not disjoint, or neither
//     real-centred nor clear of the real plane is near_double (where the leading forms'
//     resultant (1-a-b)^2 - a b r^2 may vanish over the box, a solution may run to
//     infinity: near_infinity).
// Rounding (IEEE double, round to nearest; u = 2^-53, eps = 2u). No rounding-mode switch:
// a bound is computed in round to nearest from non-negative terms and then widened
// (up(), a relative 64 eps and an absolute DBL_MIN, far more than the at most 30
// roundings of any bound, each relative u). The parameters of the given instance as
// computed: p, q, r within 12 eps (certify.hpp's 12u per cosine, doubled), a, b within
// 16u relative (differences, squares, sums, a division); 16 eps and 8 eps relative are
// used, and each conic entry carries 4 eps of its own rounding. F and J at the centre:
// C v, then a dot with v (at most 9 complex products with real factors and sums), within
// 64 eps of |v|^T |C| |v| and 2 |C| |v|. Input of extreme magnitude is rescaled exactly
// by powers of two first (input.hpp's normalized_instance; the point noise with it), and
// validity is input_status's (clearly_valid_instance only skips it where it must accept).
// Cost against certify(): bench/noise_bench.py (docs/benchmarks.md).
#pragma once

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>

#include "p3p/certify.hpp"
#include "p3p/cplx.hpp"
#include "p3p/noise_box.hpp"
#include "p3p/circumcircle.hpp"
#include "p3p/input.hpp"
#include "p3p/params.hpp"
#include "p3p/roots.hpp"

namespace p3p {


// What a proved disc holds (NoiseSolutions).
enum class DiscKind : unsigned char {
  physical = 0,         // real, x > 0 and y > 0 for every instance of the box
  unphysical = 1,       // real, x < 0 or y < 0 for every instance
  depth_near_zero = 2,  // real, x or y may reach 0 within the noise
  complex_pair = 3,     // a non-real solution and its conjugate (counted once here)
  near_real_pair = 4,   // a non-real candidate whose disc meets the real plane (not proved)
  unproved = 5,         // a candidate the contraction test could not prove
};

// One solution of the centre instance and its disc: every instance of the box has its
// solution there (proved kinds) or may have a pose near it (near_real_pair, unproved). The
// centre is the depths (|PA|, |PB|, |PC|) up to a common factor, in the chart where
// coordinate `chart` is 1 (the largest); the disc bounds the other two by `radius`.
struct NoiseDisc {
  double re[3] = {0, 0, 0}, im[3] = {0, 0, 0};
  int chart = 2;
  double radius = -1;  // -1: not proved
  DiscKind kind = DiscKind::unproved;
};

// The discs of certify_under_noise (one of each conjugate pair), in no particular order.
struct NoiseSolutions {
  std::array<NoiseDisc, 4> disc;
  int n = 0;
};

namespace detail {

// A point of P^2 in the chart where coordinate k is 1; f: the two free coordinates. T is
// double for a real candidate (a quarter of the complex arithmetic) or Cplx.
template <class T>
struct ChartPoint {
  T v[3];
  int k, f[2];
};

template <class T>
P3P_INLINE ChartPoint<T> in_largest_chart(const T v[3]) {
  int k = 0;
  double best = -1;
  for (int i = 0; i < 3; ++i) {
    const double m = squared_modulus(v[i]);
    if (m > best) best = m, k = i;
  }
  ChartPoint<T> P;
  for (int i = 0; i < 3; ++i) P.v[i] = i == k ? T(1.0) : divided(v[i], v[k]);
  P.k = k, P.f[0] = k == 0 ? 1 : 0, P.f[1] = k == 2 ? 1 : 2;
  return P;
}

// F_m and J[m][c] = dF_m / dv_{f[c]} = 2 (C_m v)_{f[c]} at the centre conics.
template <class T>
struct ChartSystem {
  T F[2], J[2][2];
};

template <class T>
P3P_INLINE ChartSystem<T> chart_system(const ConicBox& K, const ChartPoint<T>& P) {
  ChartSystem<T> s;
  for (int m = 0; m < 2; ++m) {
    T w[3];
    for (int i = 0; i < 3; ++i) w[i] = K.c[m][i][0] * P.v[0] + K.c[m][i][1] * P.v[1] + K.c[m][i][2] * P.v[2];
    s.F[m] = P.v[0] * w[0] + P.v[1] * w[1] + P.v[2] * w[2];
    s.J[m][0] = 2.0 * w[P.f[0]], s.J[m][1] = 2.0 * w[P.f[1]];
  }
  return s;
}

// Newton steps in the chart (the candidates' accuracy matters for the proof's yield only:
// the proof is of the disc about whatever centre it is given).
template <class T>
P3P_INLINE void newton_steps(const ConicBox& K, ChartPoint<T>& P, int steps) {
  for (int it = 0; it < steps; ++it) {
    const ChartSystem<T> s = chart_system(K, P);
    const T det = s.J[0][0] * s.J[1][1] - s.J[0][1] * s.J[1][0];
    if (!(squared_modulus(det) > 0)) return;
    P.v[P.f[0]] = P.v[P.f[0]] - divided(s.J[1][1] * s.F[0] - s.J[0][1] * s.F[1], det);
    P.v[P.f[1]] = P.v[P.f[1]] - divided(s.J[0][0] * s.F[1] - s.J[1][0] * s.F[0], det);
  }
}

}  // namespace detail

// Whether no instance of the box has a solution at infinity (step 2): the leading forms'
// resultant (1-a-b)^2 - a b r^2, kept from 0 by more than its variation over the box and
// its rounding (products telescoped: uvw - u0 v0 w0 = du v w + u0 dv w + u0 v0 dw).
inline bool no_solution_at_infinity(const ParamBox& B) {
  using detail::up;
  const double s = 1 - B.a - B.b, ds = B.da + B.db, w = B.r * B.r, dw = 2 * std::fabs(B.r) * B.dr + B.dr * B.dr;
  const double value = s * s - B.a * B.b * w;
  const double A = std::fabs(B.a), Bb = std::fabs(B.b);
  const double rounding = 8 * detail::noise_eps * ((1 + A + Bb) * (1 + A + Bb) + A * Bb * w);
  const double variation = 2 * std::fabs(s) * ds + ds * ds + B.da * (Bb + B.db) * (w + dw) + A * B.db * (w + dw) + A * Bb * dw;
  return std::fabs(value) > up(rounding + variation);
}

// The quartic Res_y(F1, F2) = U^2 - V W in x at the box's centre (step 3), coefficients of
// x^4 ... x^0: with U = (1-a-b) x^2 - (1-a) q x + (1-a+b) and V = b (r x - p), the sum
// b F1 + (1-a) F2 = V y + U has no y^2 term, and W = B G - E C is the third Sylvester minor.
P3P_INLINE std::array<double, 5> quartic_in_x(const ParamBox& B) {
  const double a = B.a, b = B.b, p = B.p, q = B.q, r = B.r;
  const double u2 = 1 - a - b, u1 = -(1 - a) * q, u0 = 1 - a + b;
  const double v1 = b * r, v0 = -b * p;
  const double w3 = a * r, w2 = -a * r * q - p * (1 - b), w1 = a * r + p * q - b * r, w0 = -p;
  return {u2 * u2 - v1 * w3, 2 * u2 * u1 - (v1 * w2 + v0 * w3), u1 * u1 + 2 * u2 * u0 - (v1 * w1 + v0 * w2),
          2 * u1 * u0 - (v1 * w0 + v0 * w1), u0 * u0 - v0 * w0};
}

// A candidate solution of the centre instance (one of each conjugate pair).
struct Candidate {
  detail::Cplx x, y;
  bool real;
};

// The candidates above the quartic's roots x: y = -U(x) / V(x) (b F1 + (1-a) F2 = V y + U),
// or, where V(x) is near 0, the two solutions above x share it (a double root of the
// quartic: V(x) = 0 makes U(x) = 0 too) and both roots y of F2 (a quadratic in y) are
// taken, once per x. Conjugate pairs once: x with Im x > 0, or a real x with the y of
// Im y > 0. Returns how many (at most 4).
P3P_INLINE int candidates_of(const ParamBox& B, const detail::Cplx xs[4], Candidate out[4]) {
  using namespace detail;
  int n = 0, n_shared = 0;
  Cplx shared[4];
  for (int j = 0; j < 4 && n < 4; ++j) {
    const Cplx x = xs[j];
    if (x.im < 0) continue;
    const bool real_x = x.im == 0;
    const Cplx U = (1 - B.a - B.b) * (x * x) - ((1 - B.a) * B.q) * x + (1 - B.a + B.b);
    const Cplx V = (B.b * B.r) * x + (-B.b * B.p);
    if (modulus(V) > 1e-6 * (std::fabs(B.b) * (std::fabs(B.r) * modulus(x) + std::fabs(B.p)) + 1e-300)) {
      const Cplx y = -1.0 * divided(U, V);
      out[n++] = {x, real_x ? Cplx(y.re) : y, real_x};
      continue;
    }
    bool seen = false;
    for (int k = 0; k < n_shared; ++k) seen = seen || modulus(x - shared[k]) <= 1e-6 * (1 + modulus(x));
    if (seen) continue;
    shared[n_shared++] = x;
    // b y^2 - b r x y - G(x) = 0, G = (1-b) x^2 - q x + 1.
    const Cplx G = (1 - B.b) * (x * x) - B.q * x + 1.0;
    const Cplx brx = (B.b * B.r) * x;
    const Cplx d = complex_sqrt(brx * brx + (4 * B.b) * G);
    const Cplx y0 = divided(brx + d, Cplx(2 * B.b)), y1 = divided(brx - d, Cplx(2 * B.b));
    if (real_x && d.im == 0) {
      out[n++] = {x, Cplx(y0.re), true};
      if (n < 4) out[n++] = {x, Cplx(y1.re), true};
    } else if (real_x) {
      out[n++] = {x, y0.im > 0 ? y0 : y1, false};
    } else {
      out[n++] = {x, y0, false};
      if (n < 4) out[n++] = {x, y1, false};
    }
  }
  return n;
}

// The radius of a polydisc about the chart point P holding exactly one solution of every
// instance of the box (step 4 of the contract), or -1 where the test fails. By rows i of
// Y ~ J^-1: eta_i = sum_m |Y_im| (|F_m| + e_m), e_m = F's rounding (64 eps of the moduli of
// its terms) + its variation over the box (d at |v|); k0_i = |E_i0| + |E_i1| +
// sum_m |Y_im| G_m, E = I - Y J as computed, G_m the row sum of J's rounding and variation
// at the centre; k1_i = sum_{d, c} |(Y J_d)_ic| + sum_m |Y_im| (the variation and rounding
// of J_d's row m), with J_d = dJ / dv_{f[d]} = [2 C_m[f[c]][f[d]]]_{m, c} (J is linear in v).
template <class T>
P3P_INLINE double prove_disc(const detail::ConicBox& K, const detail::ChartPoint<T>& P) {
  using namespace detail;
  constexpr double eps = noise_eps;
  const ChartSystem<T> s = chart_system(K, P);
  const double X[3] = {modulus(P.v[0]), modulus(P.v[1]), modulus(P.v[2])};
  double e[2], g[2];
  const double* lip_var = K.lip_var[P.k];
  for (int m = 0; m < 2; ++m) {
    double cv[3], dv[3];
    for (int i = 0; i < 3; ++i) {
      cv[i] = K.ca[m][i][0] * X[0] + K.ca[m][i][1] * X[1] + K.ca[m][i][2] * X[2];
      dv[i] = K.d[m][i][0] * X[0] + K.d[m][i][1] * X[1] + K.d[m][i][2] * X[2];
    }
    e[m] = 64 * eps * (X[0] * cv[0] + X[1] * cv[1] + X[2] * cv[2]) + (X[0] * dv[0] + X[1] * dv[1] + X[2] * dv[2]);
    g[m] = 2 * (64 * eps * (cv[P.f[0]] + cv[P.f[1]]) + dv[P.f[0]] + dv[P.f[1]]);
  }
  const T det = s.J[0][0] * s.J[1][1] - s.J[0][1] * s.J[1][0];
  if (!(squared_modulus(det) > 0)) return -1;
  const T id = divided(T(1.0), det);
  const T Y[2][2] = {{s.J[1][1] * id, (-1.0) * (s.J[0][1] * id)}, {(-1.0) * (s.J[1][0] * id), s.J[0][0] * id}};
  double eta = 0, k0 = 0, k1 = 0;
  for (int i = 0; i < 2; ++i) {
    const double y0 = modulus(Y[i][0]), y1 = modulus(Y[i][1]);
    const T E0 = (Y[i][0] * s.J[0][0] + Y[i][1] * s.J[1][0]) + (i == 0 ? -1.0 : 0.0);
    const T E1 = (Y[i][0] * s.J[0][1] + Y[i][1] * s.J[1][1]) + (i == 1 ? -1.0 : 0.0);
    double lip = y0 * lip_var[0] + y1 * lip_var[1];
    for (int d = 0; d < 2; ++d)
      for (int c = 0; c < 2; ++c)
        lip += modulus(2 * K.c[0][P.f[c]][P.f[d]] * Y[i][0] + 2 * K.c[1][P.f[c]][P.f[d]] * Y[i][1]);
    eta = detail::max_of(eta, y0 * (modulus(s.F[0]) + e[0]) + y1 * (modulus(s.F[1]) + e[1]));
    k0 = detail::max_of(k0, modulus(E0) + modulus(E1) + y0 * g[0] + y1 * g[1]);
    k1 = detail::max_of(k1, lip);
  }
  eta = up(eta), k0 = up(k0), k1 = up(k1);
  if (!(k0 < 1) || !std::isfinite(eta + k1)) return -1;
  const double gap = 1 - k0, disc = gap * gap - 4 * k1 * eta;
  if (!(disc > 0)) return -1;
  // The smaller root of k1 rho^2 - gap rho + eta, enlarged a little, then checked as is.
  const double rho = up(2 * eta / (gap + std::sqrt(disc))) * (1 + 1e-9);
  const double kappa = up(k0 + k1 * rho);
  if (!(kappa < 1) || !(up(eta + kappa * rho) <= rho)) return -1;
  return rho;
}

namespace detail {

// A proved disc: centre, radius, real centre or not.
struct ProvedDisc {
  ChartPoint<Cplx> P;
  double rho;
};

// Whether two proved discs (in any charts) are disjoint. Same chart: the centres further
// apart than the radii in a free coordinate. Else with chart k of D and l of E: a common
// point has coordinate l in chart k and coordinate k in chart l of product 1, impossible
// when (|D.v_l| + D.rho)(|E.v_k| + E.rho) < 1; otherwise E is moved into chart k, where its
// points w / w_k lie within rho (|w~_k| + 1) / ((|w~_k| - rho) |w~_k|) of w~ / w~_k
// (|w_e - w~_e| <= rho, |w~_e| <= 1), or D into chart l.
inline bool disjoint_discs(const ProvedDisc& D, const ProvedDisc& E, bool swapped = false) {
  constexpr double lo = 1 - 8 * noise_eps;
  const int k = D.P.k, l = E.P.k;
  if (k == l) {
    const double dist = detail::max_of(modulus(D.P.v[D.P.f[0]] - E.P.v[D.P.f[0]]), modulus(D.P.v[D.P.f[1]] - E.P.v[D.P.f[1]]));
    return dist * lo > up(D.rho + E.rho);
  }
  if (up(up(modulus(D.P.v[l]) + D.rho) * up(modulus(E.P.v[k]) + E.rho)) < lo) return true;
  const double wk = modulus(E.P.v[k]) * lo;
  if (wk > up(E.rho) * 2) {
    ChartPoint<Cplx> moved = D.P;
    for (int i = 0; i < 3; ++i) moved.v[i] = i == k ? Cplx{1.0, 0.0} : divided(E.P.v[i], E.P.v[k]);
    const double size = detail::max_of(modulus(moved.v[D.P.f[0]]), modulus(moved.v[D.P.f[1]]));
    const double rho = up(E.rho * (wk + 1) / ((wk - up(E.rho)) * wk) + 8 * noise_eps * size);
    return disjoint_discs(D, ProvedDisc{moved, rho});
  }
  return !swapped && disjoint_discs(E, D, true);
}

// The candidate v refined in the chart of its largest coordinate and proved (the radius,
// or -1), in P as a complex chart point.
template <class T>
P3P_INLINE double refined_and_proved(const ConicBox& K, const std::array<T, 3>& v, ChartPoint<Cplx>& P) {
  ChartPoint<T> Q = in_largest_chart(v.data());
  // Ferrari's candidates are mostly accurate enough for the proof, whose residual term is
  // dominated by the noise: a Newton step only where the proof fails at them (or they are
  // not finite), then the proof again.
  double rho = -1;
  for (int attempt = 0; attempt < 2 && rho < 0; ++attempt) {
    if (attempt == 1) newton_steps(K, Q, 2);
    bool finite = true;
    for (int i = 0; i < 3; ++i) finite = finite && all_finite(Q.v[i]);
    rho = finite ? prove_disc(K, Q) : -1;
  }
  for (int i = 0; i < 3; ++i) P.v[i] = Q.v[i];
  P.k = Q.k, P.f[0] = Q.f[0], P.f[1] = Q.f[1];
  return rho;
}

// Steps 2-4: the certificate and the discs.
P3P_INLINE Certificate count_over_box(const ParamBox& B, NoiseSolutions& S) {
  Certificate cert;
  S.n = 0;
  const ConicBox K = conics_of(B);
  Cplx xs[4];
  detail::quartic_roots(quartic_in_x(B), xs);
  // Every candidate, conjugate pairs once (Ferrari gives them exactly conjugate).
  ProvedDisc discs[4];
  int nd = 0;
  bool near_double = false;
  Candidate cand[4];
  const int n_cand = candidates_of(B, xs, cand);
  for (int j = 0; j < n_cand; ++j) {
    const bool real = cand[j].real;
    ChartPoint<Cplx> P;
    const double rho = real ? refined_and_proved(K, std::array<double, 3>{cand[j].x.re, cand[j].y.re, 1.0}, P)
                            : refined_and_proved(K, std::array<Cplx, 3>{cand[j].x, cand[j].y, Cplx(1.0)}, P);
    NoiseDisc& d = S.disc[S.n++];
    for (int i = 0; i < 3; ++i) d.re[i] = P.v[i].re, d.im[i] = P.v[i].im;
    d.chart = P.k, d.radius = rho;
    const double im_free = detail::max_of(std::fabs(P.v[P.f[0]].im), std::fabs(P.v[P.f[1]].im));
    if (rho < 0 || (!real && !(im_free > rho))) {
      d.kind = rho < 0 ? DiscKind::unproved : DiscKind::near_real_pair;
      near_double = true;
      continue;
    }
    if (real) {
      // The chart coordinate is 1 > 0: physical iff both free ones are surely positive.
      const double u0 = P.v[P.f[0]].re, u1 = P.v[P.f[1]].re;
      const bool pos = u0 > rho && u1 > rho, neg = u0 < -rho || u1 < -rho;
      d.kind = pos ? DiscKind::physical : neg ? DiscKind::unphysical : DiscKind::depth_near_zero;
    } else {
      d.kind = DiscKind::complex_pair;
    }
    discs[nd++] = {P, rho};
    if (!real) {
      discs[nd] = discs[nd - 1];
      for (Cplx& c : discs[nd].P.v) c.im = -c.im;
      ++nd;
    }
  }
  if (near_double || nd != 4) {
    cert.reason = Critical::near_double;
    return cert;
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (!disjoint_discs(discs[i], discs[j])) {
        cert.reason = Critical::near_double;
        return cert;
      }
  cert.count = 0;
  for (int k = 0; k < S.n; ++k) {
    if (S.disc[k].kind == DiscKind::depth_near_zero) {
      // Which depth may reach 0: that of C (the coordinate Z) is a solution near infinity.
      const NoiseDisc& d = S.disc[k];
      const int z_free = d.chart != 2;
      cert.count = -1;
      cert.reason = z_free && std::fabs(d.re[2]) <= d.radius ? Critical::near_infinity : Critical::depth_near_zero;
      return cert;
    }
    cert.count += S.disc[k].kind == DiscKind::physical;
  }
  cert.reason = Critical::none;
  return cert;
}

}  // namespace detail

namespace detail {

// Whether input_status (input.hpp) certainly accepts the instance, by its own tests with a
// factor 2 to spare, on input of moderate magnitude (where input_status's exact rescaling
// changes no rounding): finite; each pair of points apart by more than 2 coincident_ulps
// eps of their largest coordinate (max-norm); the sine at A above 2 collinear_sine; two
// bearings whose cosine is clear of +-1 by 1024 eps (a sine far above input_status's 8 eps).
// Anything else takes input_status itself, so both judge every input alike.
P3P_INLINE bool clearly_valid_instance(const std::array<Vec3<double>, 3>& b, const std::array<Vec3<double>, 3>& X) {
  constexpr double eps = noise_eps;
  double sum = 0, size = 0;
  for (int i = 0; i < 3; ++i) {
    sum += b[i].x + b[i].y + b[i].z + X[i].x + X[i].y + X[i].z;
    size = max_of(size, max_abs3(X[i]));
    const double m = max_abs3(b[i]);
    if (!(m >= 0x1p-300 && m <= 0x1p300)) return false;
  }
  if (!std::isfinite(sum) || !(size <= 0x1p300)) return false;
  const Vec3<double> ab = X[1] - X[0], ac = X[2] - X[0], bc = X[2] - X[1];
  const double apart = 2 * coincident_ulps * eps * size;
  if (!(max_abs3(ab) > apart && max_abs3(ac) > apart && max_abs3(bc) > apart && max_abs3(ab) >= 0x1p-300)) return false;
  const double cr = dot(cross(ab, ac), cross(ab, ac)), sine = 2 * collinear_sine;
  if (!(cr > sine * sine * dot(ab, ab) * dot(ac, ac))) return false;
  const auto cosine = [&](int i, int j) { return std::fabs(dot(b[i], b[j])) / std::sqrt(dot(b[i], b[i]) * dot(b[j], b[j])); };
  const double clear = 1 - 1024 * eps;
  return cosine(0, 1) < clear || cosine(0, 2) < clear || cosine(1, 2) < clear;
}

// certify_under_noise for a valid instance and noise > 0: the box, then the proof.
P3P_INLINE Certificate certify_box_body(const std::array<Vec3<double>, 3>& bearings_in_cam,
                                        const std::array<Vec3<double>, 3>& points_in_world, Noise noise,
                                        NoiseSolutions& S) {
  Certificate cert;
  ParamBox B;
  if (!noise_box(bearings_in_cam, points_in_world, noise, B)) {
    cert.reason = Critical::unverified;
    return cert;
  }
  Certificate counted = count_over_box(B, S);
  if (counted.certified() || counted.reason != Critical::near_double) return counted;
  // Why no proof: an infinite solution set at the instance itself, a solution that may run
  // to infinity, else a near-double pair (cold: critical instances only).
  const NormalizedInstance<double> N = normalized_instance(bearings_in_cam, points_in_world);
  if (!marked_on_circumcircle(N, counted) && !no_solution_at_infinity(B)) {
    counted.reason = Critical::near_infinity;
  }
  return counted;
}

#ifdef P3P_FMA_DISPATCH
// The same compiled for AVX2 and FMA (dispatch.hpp): a fused multiply-add only removes a
// rounding, and the bounds count every operation as rounded.
P3P_TARGET_AVX2_FMA inline Certificate certify_box_avx2_fma(const std::array<Vec3<double>, 3>& bearings,
                                                            const std::array<Vec3<double>, 3>& points, Noise noise,
                                                            NoiseSolutions& S) {
  return certify_box_body(bearings, points, noise, S);
}
#endif

inline Certificate certify_box_default(const std::array<Vec3<double>, 3>& bearings,
                                       const std::array<Vec3<double>, 3>& points, Noise noise, NoiseSolutions& S) {
  return certify_box_body(bearings, points, noise, S);
}

}  // namespace detail

// The certificate of every instance within `noise` (see the contract at the top), with the
// discs of the centre instance's solutions in `solutions` where given (not filled for
// noise {0, 0}, invalid input or a side that may vanish).
inline Certificate certify_under_noise(const std::array<Vec3<double>, 3>& bearings_in_cam,
                                       const std::array<Vec3<double>, 3>& points_in_world, Noise noise,
                                       NoiseSolutions* solutions = nullptr) {
  NoiseSolutions local;
  NoiseSolutions& S = solutions ? *solutions : local;
  S.n = 0;
  Certificate cert;
  if (!(noise.bearing_angle >= 0 && noise.point_coordinate >= 0 && std::isfinite(noise.bearing_angle) &&
        std::isfinite(noise.point_coordinate))) {
    cert.reason = Critical::invalid_input;
    return cert;
  }
  if (noise.bearing_angle == 0 && noise.point_coordinate == 0) return certify(bearings_in_cam, points_in_world);
  cert.status = detail::clearly_valid_instance(bearings_in_cam, points_in_world) ? Status::ok
                                                                                 : input_status(bearings_in_cam, points_in_world);
  if (cert.status != Status::ok) {
    cert.reason = Critical::invalid_input;
    return cert;
  }
#ifdef __FAST_MATH__
  cert.reason = Critical::unverified;  // as certify(): nothing is proved under -ffast-math
  return cert;
#endif
#ifdef P3P_FMA_DISPATCH
  if (detail::cpu_has_avx2_fma()) return detail::certify_box_avx2_fma(bearings_in_cam, points_in_world, noise, S);
#endif
  return detail::certify_box_default(bearings_in_cam, points_in_world, noise, S);
}

}  // namespace p3p
