// p3p/roots.hpp — real roots of quadratics and cubics in floating point, Newton-polished.
//
// Contract: `real_roots_cubic(c3, c2, c1, c0, roots)` writes the real roots of
// c3 t^3 + c2 t^2 + c1 t + c0 (c3 != 0) into roots[0..n) and returns n (1 or 3; a double
// root appears twice). Each root is polished by Newton steps that are kept only when they
// reduce |f|, so a polish never makes a root worse. No NaN is produced for finite input.
// `real_roots_quadratic` uses the cancellation-free form q = -(b + sign(b) sqrt(disc))/2.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "p3p/inline.hpp"

namespace p3p {

// cbrt(a) and 1 / cbrt(a) of a positive double in [1e-290, 1e290] (callers check the
// range), without a division: a bit-level first guess of r = a^(-1/3) (the biased exponent
// divided by 3 and subtracted from a constant, within 3.5% on every binade), then four
// division-free Newton steps r <- r (4 - a r^3) / 3 (each takes a relative error e to
// about -2 e^2: 3.5e-2, 2.4e-3, 1.2e-5, 2.8e-10, 1.6e-19, so four reach double precision
// and three do not). cbrt(a) = a r^2, within a few ulps. In that range a r^3 ~ 1 and every
// intermediate stays far inside double's range.
struct CubeRootPair {
  double root, inverse;
};
constexpr double cube_root_range = 1e290;

// The bit-level first guess of a^(-1/3) for a > 0 (within 3.5%).
P3P_INLINE double inverse_cube_root_guess(double a) {
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  bits = 0x553EF10000000000ull - bits / 3;
  double r;
  std::memcpy(&r, &bits, sizeof r);
  return r;
}

// The four Newton steps from that guess r, in place, for double or a SIMD lane type D
// (batch_lanes.hpp, which makes the guess lane by lane: a 64-bit division by 3 has no
// vector form; by reference, so that no vector is passed by value outside its target).
template <class D>
P3P_INLINE void refine_inverse_cube_root(const D& a, D& r) {
  for (int k = 0; k < 4; ++k) r = r * (4.0 / 3.0) - (r * (1.0 / 3.0)) * ((a * r) * (r * r));
}

P3P_INLINE CubeRootPair cube_root_pair(double a) {
  double r = inverse_cube_root_guess(a);
  refine_inverse_cube_root(a, r);
  return {a * r * r, r};
}

// Real cube root: cube_root_pair for double in its range (about 100 instructions fewer
// per solve than libm's cbrt, at about the same speed, and within a few ulps of it; the
// callers polish the cubic's roots by Newton steps on the cubic itself in any case), libm's
// cbrt elsewhere and for other types.
template <class T>
inline T cube_root(T x) {
  using std::cbrt;
  if constexpr (std::is_same<T, double>::value) {
    const double a = std::fabs(x);
    if (!(a >= 1.0 / cube_root_range && a <= cube_root_range)) return std::cbrt(x);  // also 0, Inf, NaN
    const double root = cube_root_pair(a).root;
    return x < 0 ? -root : root;
  } else {
    return cbrt(x);
  }
}

template <class T>
inline T cubic_value(T c3, T c2, T c1, T c0, T t) {
  return ((c3 * t + c2) * t + c1) * t + c0;
}

// `steps` Newton steps on the cubic, each kept only if it reduces |f|.
template <class T>
inline T polish_cubic_root(T c3, T c2, T c1, T c0, T t, int steps = 2) {
  using std::fabs;
  T f = cubic_value(c3, c2, c1, c0, t);
  for (int k = 0; k < steps; ++k) {
    const T df = (T(3) * c3 * t + T(2) * c2) * t + c1;
    if (df == T(0)) break;
    const T next = t - f / df;
    const T fn = cubic_value(c3, c2, c1, c0, next);
    if (!(fabs(fn) < fabs(f))) break;
    t = next;
    f = fn;
  }
  return t;
}

// Real roots of a t^2 + b t + c = 0, a != 0. Returns 0 or 2 (a double root twice).
template <class T>
inline int real_roots_quadratic(T a, T b, T c, T roots[2]) {
  using std::sqrt;
  const T disc = b * b - T(4) * a * c;
  if (disc < T(0)) return 0;
  const T s = sqrt(disc);
  const T q = b >= T(0) ? -(b + s) / T(2) : -(b - s) / T(2);
  roots[0] = q / a;
  roots[1] = q != T(0) ? c / q : roots[0];
  return 2;
}

template <class T>
inline int real_roots_cubic(T c3, T c2, T c1, T c0, T roots[3]) {
  using std::acos;
  using std::cos;
  using std::fabs;
  using std::sqrt;
  const T b = c2 / c3, c = c1 / c3, d = c0 / c3;
  // Depressed cubic s^3 + P s + Q with t = s - b/3.
  const T shift = b / T(3);
  const T P = c - b * shift;
  const T Q = (T(2) * b * b * b / T(27)) - (b * c / T(3)) + d;
  const T disc = (Q * Q / T(4)) + (P * P * P / T(27));
  int n;
  if (disc > T(0) || P >= T(0)) {
    // One real root (Cardano): the real cube root needs no complex arithmetic.
    const T s = sqrt(disc > T(0) ? disc : T(0));
    const T u = cube_root(-Q / T(2) + (Q < T(0) ? s : -s));
    const T root = u != T(0) ? u - P / (T(3) * u) : cube_root(-Q);
    roots[0] = root - shift;
    n = 1;
  } else {
    // Three real roots (trigonometric form); P < 0 here.
    const T m = T(2) * sqrt(-P / T(3));
    T arg = (T(3) * Q / (P * m));
    if (arg > T(1)) arg = T(1);
    if (arg < T(-1)) arg = T(-1);
    const T theta = acos(arg) / T(3);
    const T two_pi_3 = T(2.0943951023931954923084289221863);
    for (int k = 0; k < 3; ++k) roots[k] = m * cos(theta - T(k) * two_pi_3) - shift;
    n = 3;
  }
  for (int k = 0; k < n; ++k) roots[k] = polish_cubic_root(c3, c2, c1, c0, roots[k]);
  return n;
}

// What separated_root_monic_cubic certified about the cubic's real roots.
enum class CubicRoots {
  unseparated,       // two roots closer than the coefficients can tell apart: no root given
  one_real,          // exactly one real root, by a margin (D > 1e3 times its noise)
  maybe_three_real,  // three real roots, or one not by that margin: treat as three
};

// One real root of the monic cubic t^3 + A t^2 + B t + C, for the generic-position path
// of the solver (generic.hpp), and what is certain about the others (CubicRoots).
//
// With t = u - A/3 the cubic is u^3 - 3 Q u + 2 R, Q = (A/3)^2 - B/3,
// R = (A/3)^3 - (A/3) B / 2 + C / 2, and D = R^2 - Q^3 decides the real roots: D > 0 one
// (Cardano, cancellation-free sign), D < 0 three, and then the largest or the smallest,
// whichever is nearer the middle one (the pair that merges as D -> 0: with two solutions
// of P3P close together, it is the member whose two lines each carry one of them, not the
// one line carrying both, where their candidates would be a near pair). With
// v = u / sqrt(Q) the roots solve v^3 - 3 v - 2 z = 0, z = -R / Q^(3/2) in [-1, 1]; the
// root taken is -sign(z) times the largest root of v^3 - 3 v + 2 |z|, which lies in
// [1, sqrt 3] and is analytic in s = sqrt(1 - |z|) on [0, 1]: a degree-6 fit in s (least
// squares on Chebyshev points, within 1.3e-7) and one Halley step
// v -= f f' / (f'^2 - f f'' / 2) give it to within 6 ulps for 1 - |z| > 1e-3 and within
// 16 times its own sensitivity to z's rounding nearer the double root (checked against
// 2 cos(acos(-|z|) / 3) in 40-digit arithmetic on 2e4 points), without trigonometry and
// with one division. The root is not polished: the solver refines what it leads to.
// Refused (unseparated): |D| within 64 times what errors of `coef_error` (absolute, in each of A, B,
// C) can move it, or within `separation` times the size of its own terms: two roots
// closer than the coefficients can tell apart, or a triple root. There the rounding
// decides how many roots are real, and the caller must not guess. (The simple root beside
// such a pair is no way out for the lean path: where four solutions lie near one line the
// pair is a member near a double line, and the simple root's member then splits into
// lines whose points rounding decides: a random 120 degree scene showed both its lines
// carrying complex points where the instance has two real solutions.)
template <class T>
P3P_INLINE CubicRoots separated_root_monic_cubic(T A, T B, T C, T coef_error, T separation, T& root) {
  using std::fabs;
  using std::sqrt;
  // (Thirds as products: a division would lengthen the chain every later step waits on.)
  const T third = T(1) / T(3);
  const T a3 = A * third;
  const T Q = a3 * a3 - B * third;
  const T R = (a3 * a3 - B / T(2)) * a3 + C / T(2);
  const T D = R * R - Q * Q * Q;
  const T q_size = a3 * a3 + fabs(B) / T(3);
  const T r_size = fabs(a3) * q_size + fabs(C) / T(2);
  // D's own rounding (separation * size) and, to first order, what an error coef_error
  // in each of A, B, C moves it by: |dD/dA| + |dD/dB| + |dD/dC| times coef_error.
  const T size = q_size * q_size * q_size + r_size * r_size;
  const T moved = coef_error * (T(2) * fabs(R) * fabs(a3 * a3 - B / T(6)) + T(2) * Q * Q * fabs(a3) + fabs(a3 * R) + Q * Q + fabs(R));
  const T noise = separation * size + T(64) * moved;
  if (!(fabs(D) > noise)) return CubicRoots::unseparated;
  T u;
  if (D > T(0)) {
    // u = S + Q / S with S = -sign(R) cbrt(|R| + sqrt(D)) (Cardano, the cancellation-free
    // sign; S != 0: |R| + sqrt(D) > 0 when D > 0). For double in cube_root_pair's range
    // 1 / |S| is its second output: u = -sign(R) r (a r + Q), no division.
    const T a = fabs(R) + sqrt(D);
    if constexpr (std::is_same<T, double>::value) {
      if (a >= 1.0 / cube_root_range && a <= cube_root_range) {
        const CubeRootPair c = cube_root_pair(a);
        u = c.inverse * (a * c.inverse + Q);
      } else {
        const T S = std::cbrt(a);
        u = S + Q / S;
      }
    } else {
      const T S = cube_root(a);
      u = S + Q / S;
    }
    if (R > T(0)) u = -u;
  } else {
    const T sq = sqrt(Q);  // Q > 0: Q^3 > R^2 >= 0
    T z = -R / (Q * sq);
    z = z > T(1) ? T(1) : (z < T(-1) ? T(-1) : z);
    const T za = fabs(z), s = sqrt(T(1) - za), s2 = s * s;
    T v = (T(1.000000121) + T(0.8164895606) * s) +
          s2 * ((T(-0.1110113867) + T(0.0372045297) * s) + s2 * ((T(-0.014623873) + T(0.004873994769) * s) + s2 * T(-0.0008822343995)));
    const T f = (v * v - T(3)) * v + T(2) * za, df = T(3) * (v * v - T(1));
    v -= f * df / (df * df - T(3) * v * f);
    u = z < T(0) ? sq * v : -(sq * v);
  }
  root = u - a3;
  if (!(root == root)) return CubicRoots::unseparated;
  // One real root only with D a thousand times its noise: the caller then skips the second
  // line of the member (it holds the complex pair), a decision that must not be near.
  return D > T(1e3) * noise ? CubicRoots::one_real : CubicRoots::maybe_three_real;
}

}  // namespace p3p
