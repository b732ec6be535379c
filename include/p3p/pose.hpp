// p3p/pose.hpp — the fixed-size 3-vector / 3x3-matrix algebra p3p needs, and Pose<T>.
//
// Convention (stated once for the whole library): a Pose is cam_from_world,
//     lambda_i * x_i = R * X_i + t,   lambda_i > 0,
// where x_i is a unit bearing in the camera frame and X_i a point in the world frame.
// The camera centre in the world frame is c = -R^T t.
//
// Header-only, C++17, standard library only, templated on the scalar so that
// float, double and long double builds share one code path. The small operations are
// force-inlined (P3P_INLINE): the solver's paths compiled for another instruction set
// (dispatch.hpp) would otherwise call them out of line.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "p3p/inline.hpp"

namespace p3p {

template <class T>
struct Vec3 {
  T x{}, y{}, z{};

  constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

template <class T> P3P_INLINE constexpr Vec3<T> operator+(const Vec3<T>& u, const Vec3<T>& v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
template <class T> P3P_INLINE constexpr Vec3<T> operator-(const Vec3<T>& u, const Vec3<T>& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
template <class T> P3P_INLINE constexpr Vec3<T> operator*(T s, const Vec3<T>& v) { return {s * v.x, s * v.y, s * v.z}; }
template <class T> P3P_INLINE constexpr T dot(const Vec3<T>& u, const Vec3<T>& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
template <class T> P3P_INLINE constexpr Vec3<T> cross(const Vec3<T>& u, const Vec3<T>& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
template <class T> P3P_INLINE T norm(const Vec3<T>& v) { using std::sqrt; return sqrt(dot(v, v)); }
// Largest |component| (the max-norm) of v.
template <class T> P3P_INLINE T max_abs3(const Vec3<T>& v) {
  using std::fabs;
  return std::max(fabs(v.x), std::max(fabs(v.y), fabs(v.z)));
}
// Unit vector along v; v must be non-zero (callers validate at the boundary).
template <class T> P3P_INLINE Vec3<T> normalized(const Vec3<T>& v) { return (T(1) / norm(v)) * v; }

// Row-major 3x3 matrix: m[row][col].
template <class T>
struct Mat3 {
  std::array<std::array<T, 3>, 3> m{};

  static constexpr Mat3 identity() {
    Mat3 r;
    r.m[0][0] = r.m[1][1] = r.m[2][2] = T(1);
    return r;
  }
  constexpr Vec3<T> row(int i) const { return {m[i][0], m[i][1], m[i][2]}; }
  constexpr Vec3<T> col(int j) const { return {m[0][j], m[1][j], m[2][j]}; }
};

template <class T> P3P_INLINE constexpr Vec3<T> operator*(const Mat3<T>& A, const Vec3<T>& v) {
  return {dot(A.row(0), v), dot(A.row(1), v), dot(A.row(2), v)};
}
template <class T> P3P_INLINE constexpr Mat3<T> operator*(const Mat3<T>& A, const Mat3<T>& B) {
  Mat3<T> C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C.m[i][j] = dot(A.row(i), B.col(j));
  return C;
}
template <class T> P3P_INLINE constexpr Mat3<T> transpose(const Mat3<T>& A) {
  Mat3<T> B;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) B.m[i][j] = A.m[j][i];
  return B;
}
// The matrix whose columns are u, v, w.
template <class T> P3P_INLINE constexpr Mat3<T> from_columns(const Vec3<T>& u, const Vec3<T>& v, const Vec3<T>& w) {
  Mat3<T> A;
  for (int i = 0; i < 3; ++i) {
    A.m[i][0] = u[i];
    A.m[i][1] = v[i];
    A.m[i][2] = w[i];
  }
  return A;
}

// R with its first two columns made orthonormal (Gram-Schmidt) and the third their cross
// product: the nearest rotation to first order (the one Gram-Schmidt of the core: the
// careful path's repair of a thin triangle's rounding, RANSAC's refinement steps).
template <class T>
Mat3<T> orthonormalized(const Mat3<T>& R) {
  const Vec3<T> c0 = normalized(R.col(0));
  const Vec3<T> c1 = normalized(R.col(1) - dot(c0, R.col(1)) * c0);
  return from_columns(c0, c1, cross(c0, c1));
}

// cam_from_world: a point X in the world frame maps to R * X + t in the camera frame.
template <class T>
struct Pose {
  Mat3<T> R = Mat3<T>::identity();
  Vec3<T> t{};

  constexpr Vec3<T> cam_from_world(const Vec3<T>& point_in_world) const { return R * point_in_world + t; }
  constexpr Vec3<T> camera_center_in_world() const { return T(-1) * (transpose(R) * t); }
};

}  // namespace p3p
