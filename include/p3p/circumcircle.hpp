// p3p/circumcircle.hpp — the one P3P configuration with infinitely many poses: the camera
// in the plane of A, B, C, on their circumcircle.
//
// Why (the inscribed angle theorem): let the camera P lie on the arc from B to C that does
// not hold A. Every point of that arc sees the chords AB, AC and BC under the angles at C,
// at B and pi minus the angle at A of the triangle, so every such point is a camera with
// the same three bearing angles: a one-parameter family of poses (Gao et al. 2003, Section
// 2, the component where the P3P equations share a curve; Zhou & Wang 2016 exclude it
// from the count).
//
// Conversely, bearing angles  angle(b_A, b_B) = C,  angle(b_A, b_C) = B,  angle(b_B, b_C) =
// pi - A  force b_A onto the great arc between b_B and b_C (the third angle is the sum of
// the other two), so the bearings are coplanar and the camera, seeing each chord under its
// inscribed angle, lies on the circumcircle. The test is these three equalities of cosines
// for each choice of the middle bearing, nothing else.
//
// Precision: the cosines are formed in double-double from the values as given (differences
// of doubles exact, about 2^-100 relative error after the normalisations), and compared with
// an absolute allowance of 2^-90: an instance is reported as on the circle only when it is
// there to about 27 digits. Finer decisions are the exact classifier's (p3p.exact).
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "p3p/ddouble.hpp"
#include "p3p/pose.hpp"

namespace p3p {

namespace detail {

inline ddouble as_ddouble(float v) { return ddouble(double(v)); }
inline ddouble as_ddouble(double v) { return ddouble(v); }
inline ddouble as_ddouble(long double v) { return ddouble(v); }
inline ddouble as_ddouble(ddouble v) { return v; }

inline ddouble cosine_between(const Vec3<ddouble>& u, const Vec3<ddouble>& v) {
  return dot(u, v) / sqrt(dot(u, u) * dot(v, v));
}

// A necessary condition for the test below, in double: for some choice of the middle
// bearing, all three of its cosine equalities hold within 1e-9. Each cosine computed here
// from the values as given (float or double, exact in double; their differences rounded
// once) is within ~10 eps of the exact one, and the double-double test asks for equality
// within 2^-90, so an instance this rules out the test would rule out too; it only saves
// the double-double arithmetic (~5,000 instructions) on the instances that are plainly
// off the circle. Squared lengths outside [1e-200, 1e200] (or not finite) leave it to the
// exact-enough test.
template <class T>
bool may_be_on_circumcircle(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  if constexpr (!std::is_same<T, double>::value && !std::is_same<T, float>::value) {
    return true;  // (long double and double-double values would be rounded here)
  } else {
    const auto cosine = [](const Vec3<double>& u, const Vec3<double>& v, double& c) {
      const double uu = dot(u, u), vv = dot(v, v);
      if (!(uu >= 1e-200 && uu <= 1e200 && vv >= 1e-200 && vv <= 1e200)) return false;
      c = dot(u, v) / std::sqrt(uu * vv);
      return true;
    };
    const auto wide = [](const Vec3<T>& v) { return Vec3<double>{double(v.x), double(v.y), double(v.z)}; };
    double cos_bearing[3], cos_vertex[3];
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      if (!cosine(wide(bearings[i]), wide(bearings[j]), cos_bearing[k]) ||
          !cosine(wide(points[i]) - wide(points[k]), wide(points[j]) - wide(points[k]), cos_vertex[k]))
        return true;
    }
    constexpr double slack = 1e-9;
    for (int m = 0; m < 3; ++m) {
      const int i = (m + 1) % 3, j = (m + 2) % 3;
      if (std::fabs(cos_bearing[j] - cos_vertex[j]) <= slack && std::fabs(cos_bearing[i] - cos_vertex[i]) <= slack &&
          std::fabs(cos_bearing[m] + cos_vertex[m]) <= slack)
        return true;
    }
    return false;
  }
}

}  // namespace detail

// True when the camera lies on the circumcircle of the world points in their plane, to the
// precision stated above. Preconditions: input_status(bearings, points) == Status::ok and
// magnitudes near 1 (the solver calls it on the rescaled instance, input.hpp), so that no
// double-double product overflows or underflows.
template <class T>
bool camera_on_circumcircle(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  using detail::as_ddouble;
  if (!detail::may_be_on_circumcircle(bearings, points)) return false;
  std::array<Vec3<ddouble>, 3> b, X;
  for (int i = 0; i < 3; ++i) {
    b[i] = {as_ddouble(bearings[i].x), as_ddouble(bearings[i].y), as_ddouble(bearings[i].z)};
    X[i] = {as_ddouble(points[i].x), as_ddouble(points[i].y), as_ddouble(points[i].z)};
  }
  // cos_bearing[k]: cosine of the angle between the bearings other than k;
  // cos_vertex[k]: cosine of the triangle's angle at vertex k.
  ddouble cos_bearing[3], cos_vertex[3];
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    cos_bearing[k] = detail::cosine_between(b[i], b[j]);
    cos_vertex[k] = detail::cosine_between(X[i] - X[k], X[j] - X[k]);
  }
  const ddouble allowance = std::ldexp(1.0, -90);
  const auto equal = [&](ddouble u, ddouble v) { return fabs(u - v) <= allowance; };
  for (int m = 0; m < 3; ++m) {  // m: the middle bearing; the camera on the arc opposite m
    const int i = (m + 1) % 3, j = (m + 2) % 3;
    // angle(b_m, b_i) = angle at j, angle(b_m, b_j) = angle at i, angle(b_i, b_j) = pi - angle at m.
    if (equal(cos_bearing[j], cos_vertex[j]) && equal(cos_bearing[i], cos_vertex[i]) &&
        equal(cos_bearing[m], -cos_vertex[m]))
      return true;
  }
  return false;
}

}  // namespace p3p
