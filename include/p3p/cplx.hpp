// p3p/cplx.hpp — complex numbers in rectangular form and the roots of a real quartic.
//
// Contract. `Cplx` is a complex double with the few operations the noise certificate
// needs (noise.hpp), and the overloads that let one template serve double and Cplx
// (modulus, squared_modulus, divided, all_finite). `largest_real_root_monic_cubic(A, B, C)`
// is the largest real root of t^3 + A t^2 + B t + C; `quartic_roots(c, roots)` writes the
// four complex roots of c[0] x^4 + ... + c[4] (c[0] != 0), conjugate pairs exactly
// conjugate, real roots with imaginary part exactly 0. Neither proves anything: their
// results are candidates, refined and proved by the caller. No NaN for finite input with
// c[0] != 0 and the roots within range.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "p3p/inline.hpp"

namespace p3p {
namespace detail {

// Complex numbers in rectangular form: std::complex's product checks for inf/NaN per call
// (Annex G), which costs more than the whole proof's arithmetic; every value here is finite.
struct Cplx {
  double re, im;
  Cplx() = default;
  constexpr Cplx(double r, double i = 0) : re(r), im(i) {}
};
P3P_INLINE Cplx operator+(Cplx u, Cplx v) { return {u.re + v.re, u.im + v.im}; }
P3P_INLINE Cplx operator-(Cplx u, Cplx v) { return {u.re - v.re, u.im - v.im}; }
P3P_INLINE Cplx operator*(Cplx u, Cplx v) { return {u.re * v.re - u.im * v.im, u.re * v.im + u.im * v.re}; }
P3P_INLINE Cplx operator*(double s, Cplx v) { return {s * v.re, s * v.im}; }
P3P_INLINE Cplx operator+(Cplx u, double s) { return {u.re + s, u.im}; }
P3P_INLINE double modulus(Cplx u) { return std::sqrt(u.re * u.re + u.im * u.im); }
P3P_INLINE double modulus(double u) { return std::fabs(u); }
P3P_INLINE double squared_modulus(Cplx u) { return u.re * u.re + u.im * u.im; }
P3P_INLINE double squared_modulus(double u) { return u * u; }
P3P_INLINE double divided(double u, double v) { return u / v; }
P3P_INLINE Cplx operator-(Cplx u, double s) { return {u.re - s, u.im}; }
P3P_INLINE bool all_finite(Cplx u) { return std::isfinite(u.re + u.im); }
P3P_INLINE bool all_finite(double u) { return std::isfinite(u); }
P3P_INLINE Cplx divided(Cplx u, Cplx v) {
  const double d = 1.0 / (v.re * v.re + v.im * v.im);
  return {(u.re * v.re + u.im * v.im) * d, (u.im * v.re - u.re * v.im) * d};
}
// The principal square root, without cancellation.
P3P_INLINE Cplx complex_sqrt(Cplx z) {
  const double m = modulus(z);
  if (m == 0.0) return {0.0, 0.0};
  if (z.re >= 0.0) {
    const double t = std::sqrt((m + z.re) / 2);
    return {t, z.im / (2 * t)};
  }
  const double t = std::sqrt((m - z.re) / 2);
  return {std::fabs(z.im) / (2 * t), std::copysign(t, z.im)};
}


// The largest real root of t^3 + A t^2 + B t + C: with t = u - A/3, u^3 + p u + q = 0; one
// real root (Cardano, the cube root of the cancellation-free sum) where 4 p^3 + 27 q^2 > 0,
// else the largest of three, 2 sqrt(-p/3) cos(acos(z) / 3), z = (3q / 2p) sqrt(-3/p); one
// Newton step. Only a candidate's accuracy depends on it.
P3P_INLINE double largest_real_root_monic_cubic(double A, double B, double C) {
  const double shift = A / 3, p = B - A * shift, q = C - shift * (B - 2 * shift * shift);
  const double disc = q * q / 4 + p * p * p / 27;
  double u;
  if (disc > 0) {
    const double w = std::cbrt(-q / 2 - std::copysign(std::sqrt(disc), q));
    u = w != 0 ? w - p / (3 * w) : 0.0;
  } else {
    const double r = std::sqrt(-p / 3);
    const double z = r > 0 ? std::min(1.0, std::max(-1.0, -q / (2 * r * r * r))) : 0.0;
    u = 2 * r * std::cos(std::acos(z) / 3);
  }
  double t = u - shift;
  const double f = ((t + A) * t + B) * t + C, df = (3 * t + 2 * A) * t + B;
  if (df != 0) t -= f / df;
  return t;
}

// The roots of c[0] x^4 + ... + c[4] (c[0] != 0) by Ferrari's resolvent: conjugate pairs
// come out exactly conjugate (each of two real quadratics gives two real roots or a pair).
// Accuracy is for Newton to finish; nothing is proved here. Writes 4 roots.
P3P_INLINE void quartic_roots(const std::array<double, 5>& c, Cplx roots[4]) {
  const double A = c[1] / c[0], B = c[2] / c[0], C = c[3] / c[0], D = c[4] / c[0];
  const double shift = A / 4;
  const double P = B - 6 * shift * shift;
  const double Q = C - 2 * B * shift + 8 * shift * shift * shift;
  const double R = D - C * shift + B * shift * shift - 3 * shift * shift * shift * shift;
  // m^3 + P m^2 + (P^2/4 - R) m - Q^2/8 = 0 makes (t^2 + P/2 + m)^2 - 2m (t - Q/(4m))^2 the
  // depressed quartic; its largest root is >= 0.
  const double m = largest_real_root_monic_cubic(P, P * P / 4 - R, -Q * Q / 8);
  // The two quadratics t^2 + beta t + gamma.
  double beta[2], gamma[2];
  const double s = m > 0 ? std::sqrt(2 * m) : 0.0;
  const bool biquadratic = !(s > 1e-8 * (std::fabs(P) + std::sqrt(std::fabs(R)) + 1e-300));
  if (!biquadratic) {
    beta[0] = -s, gamma[0] = P / 2 + m + Q / (2 * s);
    beta[1] = s, gamma[1] = P / 2 + m - Q / (2 * s);
  }
  int k = 0;
  if (biquadratic) {
    // t^4 + P t^2 + R (Q ~ 0): t = +- sqrt of the roots of u^2 + P u + R.
    const Cplx d = complex_sqrt({P * P - 4 * R, 0.0});
    const Cplx u[2] = {{(-P + d.re) / 2, d.im / 2}, {(-P - d.re) / 2, -d.im / 2}};
    for (const Cplx& v : u) {
      const Cplx t = complex_sqrt(v);
      roots[k++] = {t.re - shift, t.im};
      roots[k++] = {-t.re - shift, -t.im};
    }
    return;
  }
  for (int j = 0; j < 2; ++j) {
    const double disc = beta[j] * beta[j] - 4 * gamma[j];
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      const double qq = beta[j] >= 0 ? -(beta[j] + sq) / 2 : -(beta[j] - sq) / 2;
      roots[k++] = {qq - shift, 0.0};
      roots[k++] = {(qq != 0 ? gamma[j] / qq : qq) - shift, 0.0};
    } else {
      const double im = std::sqrt(-disc) / 2;
      roots[k++] = {-beta[j] / 2 - shift, im};
      roots[k++] = {-beta[j] / 2 - shift, -im};
    }
  }
}


}  // namespace detail
}  // namespace p3p
