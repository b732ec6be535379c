// p3p/noise_box.hpp — the parameters of every instance within a noise, and their conics.
//
// Contract.
//   bool p3p::noise_box(bearings, points, Noise noise, ParamBox& box)
// encloses the parameters (a, b, p, q, r) (params.hpp) of every instance whose bearings are
// each within the angle noise.bearing_angle of the given ones and whose world points are
// each within noise.point_coordinate (per coordinate) of the given ones, in a box about the
// given instance's parameters as computed, with every bound rounded outward (the rounding
// model of noise.hpp's contract). False where a side of the triangle may shrink to 0.
//   ConicBox p3p::detail::conics_of(box)
// the two conics of the P3P system in the depths v = (X, Y, Z), F_m(v) = v^T C_m v, with
// each entry's centre and a half-width holding the whole box (F and J are linear in them).
#pragma once

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>

#include "p3p/input.hpp"
#include "p3p/params.hpp"

namespace p3p {

// The noise of an instance: the largest angle (radians) between a given bearing and the
// true one, and the largest error of a world point's coordinate (world units).
struct Noise {
  double bearing_angle = 0;
  double point_coordinate = 0;
};

// The box of parameters holding every instance within the noise: centre +- half-width.
struct ParamBox {
  double a = 0, b = 0, p = 0, q = 0, r = 0;
  double da = 0, db = 0, dp = 0, dq = 0, dr = 0;
};

namespace detail {

constexpr double noise_eps = DBL_EPSILON;

// max(a, b) that keeps a NaN of either (std::fmax drops it, and is a library call).
P3P_INLINE double max_of(double a, double b) { return (a > b || a != a) ? a : b; }

// A bound computed in round to nearest from non-negative terms, widened past its rounding.
P3P_INLINE double up(double v) { return v * (1.0 + 64 * noise_eps) + DBL_MIN; }

// The two conics of the box, F_m(v) = v^T C_m v in the depths v = (X, Y, Z) ~ (x, y, 1):
// C_1 = [-a, ar/2, 0; ar/2, 1-a, -p/2; 0, -p/2, 1], C_2 = [1-b, br/2, -q/2; br/2, -b, 0;
// -q/2, 0, 1] at the centre (c), and half-widths (d) holding every instance of the box and
// the rounding of c's entries (4 eps relative). F and J are linear in these entries, so
// their variation over the box is bounded by d exactly.
struct ConicBox {
  double c[2][3][3], d[2][3][3];
  double ca[2][3][3];      // |c|
  double lip_var[3][2];    // per chart k and conic m: sum over free (c, d) of 2 (d + 64 eps |c|)
};

P3P_INLINE ConicBox conics_of(const ParamBox& B) {
  ConicBox K{};
  const double A = std::fabs(B.a), Bb = std::fabs(B.b), R = std::fabs(B.r);
  const double dar = B.da * R + A * B.dr + B.da * B.dr, dbr = B.db * R + Bb * B.dr + B.db * B.dr;
  const auto set = [&K](int m, int i, int j, double value, double half_width) {
    K.c[m][i][j] = K.c[m][j][i] = value;
    K.d[m][i][j] = K.d[m][j][i] = up(half_width + 4 * noise_eps * std::fabs(value));
  };
  set(0, 0, 0, -B.a, B.da), set(0, 0, 1, B.a * B.r / 2, dar / 2), set(0, 1, 1, 1 - B.a, B.da);
  set(0, 1, 2, -B.p / 2, B.dp / 2), set(0, 2, 2, 1.0, 0.0);
  set(1, 0, 0, 1 - B.b, B.db), set(1, 0, 1, B.b * B.r / 2, dbr / 2), set(1, 0, 2, -B.q / 2, B.dq / 2);
  set(1, 1, 1, -B.b, B.db), set(1, 2, 2, 1.0, 0.0);
  for (int m = 0; m < 2; ++m)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) K.ca[m][i][j] = std::fabs(K.c[m][i][j]);
  for (int k = 0; k < 3; ++k) {
    const int f[2] = {k == 0 ? 1 : 0, k == 2 ? 1 : 2};
    for (int m = 0; m < 2; ++m) {
      double sum = 0;
      for (int c = 0; c < 2; ++c)
        for (int d = 0; d < 2; ++d) sum += 2 * (K.d[m][f[c]][f[d]] + 64 * noise_eps * K.ca[m][f[c]][f[d]]);
      K.lip_var[k][m] = sum;
    }
  }
  return K;
}


}  // namespace detail

// The parameter box of every instance within `noise` of the given one (step 1 of the
// contract), on the exactly rescaled instance (input.hpp). Precondition: valid input
// (input_status ok), noise finite and >= 0. False where a side may shrink to 0.
P3P_INLINE bool noise_box(const std::array<Vec3<double>, 3>& bearings, const std::array<Vec3<double>, 3>& points,
                      Noise noise, ParamBox& box) {
  using detail::up;
  constexpr double eps = detail::noise_eps;
  // The exact power-of-two rescaling of input.hpp only where magnitudes are extreme (the
  // parameters do not depend on the scale; the rounding analysis wants normal squares).
  const auto normal = [](double m) { return m >= 0x1p-300 && m <= 0x1p300; };
  bool in_range = true;
  for (int i = 0; i < 3; ++i)
    in_range = in_range && normal(max_abs3(bearings[i])) && max_abs3(points[i]) <= 0x1p300 &&
               normal(max_abs3(points[(i + 1) % 3] - points[i]));
  detail::NormalizedInstance<double> N;
  if (in_range) {
    N.bearings = bearings, N.points = points, N.exponent = 0;
  } else {
    N = detail::normalized_instance(bearings, points);
  }
  const Params<double> c = params_from_correspondences(N.bearings, N.points);
  box.a = c.a, box.b = c.b, box.p = c.p, box.q = c.q, box.r = c.r;
  // The cosines: |d(2 cos)| <= 2 (|sin| h + h^2 / 2) for an angle moved by h = 2 sigma; |sin|
  // bounded from the rounded cosine (its error below 16 eps moves 1 - p^2/4 by < 16 eps).
  const double h = 2 * noise.bearing_angle;
  const auto cosine_width = [&](double v) {
    const double sine = std::min(1.0, up(std::sqrt(detail::max_of(0.0, 1 - v * v / 4) + 16 * eps)));
    return up(2 * h * sine + h * h + 16 * eps);
  };
  box.dp = cosine_width(c.p), box.dq = cosine_width(c.q), box.dr = cosine_width(c.r);
  const double s = std::ldexp(noise.point_coordinate, -N.exponent);
  if (!(s > 0)) {
    box.da = up(8 * eps * c.a), box.db = up(8 * eps * c.b);
    return true;
  }
  // Sides within 2 sqrt(3) s of the given ones (each point moves by <= sqrt(3) s); the
  // given sides as computed within 8 eps relative.
  const double e = up(2 * std::sqrt(3.0) * s);
  const auto side = [&](int i, int j) { return std::sqrt(dot(N.points[j] - N.points[i], N.points[j] - N.points[i])); };
  const double ab = side(0, 1), bc = side(1, 2), ac = side(0, 2);
  const auto low = [&](double d) { return d * (1 - 8 * eps) - e; };
  const auto high = [&](double d) { return up(d * (1 + 8 * eps) + e); };
  if (!(low(ab) > 0)) return false;
  const auto ratio_width = [&](double num, double centre) {
    const double lo = detail::max_of(0.0, low(num)), hi = high(num), den_lo = low(ab), den_hi = high(ab);
    const double r_lo = (lo * lo) / (den_hi * den_hi) * (1 - 8 * eps), r_hi = up((hi * hi) / (den_lo * den_lo));
    return up(detail::max_of(r_hi - centre, centre - r_lo));
  };
  box.da = ratio_width(bc, c.a), box.db = ratio_width(ac, c.b);
  return std::isfinite(box.da) && std::isfinite(box.db);
}


}  // namespace p3p
