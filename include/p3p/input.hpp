// p3p/input.hpp — the input boundary of the solver: status codes, the checks that assign
// them, and the exact rescaling that makes the solver invariant to the input's scale.
//
// Contract.
//   Status p3p::input_status(bearings_in_cam, points_in_world)
// says whether three bearing–point pairs are a P3P instance the solver can take, and if
// not, why (Status below). It is invariant under scaling the bearings or the points by any
// factor and under translating the points: every decision is made on the normalised
// instance of `normalized_instance`, so a finite input is judged by its geometry, not by
// its magnitude.
//   NormalizedInstance<T> p3p::detail::normalized_instance(bearings, points)
// rescales each bearing by a power of two (its largest component into [1/2, 1)) and the
// points by one power of two s (their largest difference X_i - X_A into [1/2, 1)). Powers
// of two are exact in binary floating point: the rescaled instance is the given one, only
// at another scale, so the solver's rounding is the same (no translation, which would
// round). The points need no centring: for points that pass input_status, |X| is at most
// ~1 / (4 eps) times their spread (else they coincide within rounding), so the rescaled
// coordinates stay near 1 where the spread is near 1. A pose (R, t') of the rescaled
// instance is the pose (R, t' / s) of the given one (`pose_of_given`).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "p3p/pose.hpp"

namespace p3p {

// Why an instance has the poses it has (ok / no_solution) or why it is not an instance.
enum class Status : std::uint8_t {
  ok = 0,                  // valid input; at least one pose returned
  no_solution = 1,         // valid input; no physical pose
  non_finite_bearing = 2,  // a bearing has a NaN or Inf component
  zero_bearing = 3,        // a bearing is the zero vector
  non_finite_point = 4,    // a world point has a NaN or Inf coordinate
  coincident_points = 5,   // two world points are equal, or equal within rounding
  collinear_points = 6,    // the world points are collinear (to working precision)
  parallel_bearings = 7,   // all three bearings on one line: only collinear points look so
  not_representable = 8,   // the points' differences or the pose overflow floating point
  unresolved = 9,          // a pose was found that fails the pose invariant: not returned
  infinite_solutions = 10, // the camera is on the circumcircle of ABC in its plane (circumcircle.hpp)
};

constexpr int status_count = 11;

// The enumerator's name as spelled above (the Python enum is built from these).
inline const char* name(Status s) {
  static const char* const names[status_count] = {"ok",
                                                  "no_solution",
                                                  "non_finite_bearing",
                                                  "zero_bearing",
                                                  "non_finite_point",
                                                  "coincident_points",
                                                  "collinear_points",
                                                  "parallel_bearings",
                                                  "not_representable",
                                                  "unresolved",
                                                  "infinite_solutions"};
  const int k = static_cast<int>(s);
  return k < status_count ? names[k] : "unknown";
}

inline const char* describe(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::no_solution: return "no solution";
    case Status::non_finite_bearing: return "a bearing contains NaN or inf";
    case Status::zero_bearing: return "a bearing is the zero vector";
    case Status::non_finite_point: return "a world point contains NaN or inf";
    case Status::coincident_points: return "two world points coincide";
    case Status::collinear_points: return "the world points are collinear";
    case Status::parallel_bearings: return "the three bearings lie on one line through the camera";
    case Status::not_representable: return "the points' differences or the pose overflow floating point";
    case Status::unresolved: return "a pose failed the pose invariant and was not returned";
    case Status::infinite_solutions:
      return "infinitely many poses: the camera is on the circumcircle of the points, in their plane";
  }
  return "unknown status";
}

// Collinear to working precision: the sine of the angle at A below 1e-14 (~50 ulps, what
// the rounding of the coordinates alone can produce).
constexpr double collinear_sine = 1e-14;
// Two points closer than 4 ulps of the larger coordinate (max-norm) are equal within the
// rounding of their own coordinates: the triangle's side between them is noise.
constexpr double coincident_ulps = 4;

namespace detail {

template <class T>
bool finite3(const Vec3<T>& v) {
  using std::isfinite;
  return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

// e with m in [2^(e-1), 2^e): m 2^-e lies in [1/2, 1) (0 for m = 0).
template <class T>
int binary_exponent(T m) {
  int e = 0;
  std::frexp(m, &e);
  return e;
}

// v 2^k, exact (ldexp, not a multiplication by 2^k, which could itself overflow).
template <class T>
Vec3<T> ldexp3(const Vec3<T>& v, int k) {
  return {std::ldexp(v.x, k), std::ldexp(v.y, k), std::ldexp(v.z, k)};
}

// The unit vector along a non-zero finite v, without overflow or underflow in |v|^2: v
// itself where its largest square is comfortably normal (the scaling by a power of two
// would change no rounding there), else v scaled exactly towards 1 first.
template <class T>
Vec3<T> unit_direction(const Vec3<T>& v) {
  const T m = max_abs3(v);
  const T low = std::sqrt(std::numeric_limits<T>::min()) * T(16), high = std::sqrt(std::numeric_limits<T>::max()) / T(16);
  if (m >= low && m <= high) return normalized(v);
  return normalized(ldexp3(v, -binary_exponent(m)));
}

template <class T>
struct NormalizedInstance {
  std::array<Vec3<T>, 3> bearings, points;
  int exponent;  // the points' scale s = 2^-exponent
};

// Precondition: the input passed input_status.
template <class T>
NormalizedInstance<T> normalized_instance(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  NormalizedInstance<T> out;
  T m = T(0);
  for (int i = 0; i < 3; ++i) {
    out.bearings[i] = ldexp3(bearings[i], -binary_exponent(max_abs3(bearings[i])));
    m = std::fmax(m, max_abs3(points[i] - points[0]));
  }
  out.exponent = binary_exponent(m);
  for (int i = 0; i < 3; ++i) out.points[i] = ldexp3(points[i], -out.exponent);
  return out;
}

// The pose of the given instance from a pose of the normalised one.
template <class T>
Pose<T> pose_of_given(const NormalizedInstance<T>& N, const Pose<T>& normalized_pose) {
  Pose<T> pose;
  pose.R = normalized_pose.R;
  pose.t = ldexp3(normalized_pose.t, N.exponent);
  return pose;
}

}  // namespace detail

// The bearings' own checks: finite and non-zero (their length is irrelevant).
template <class T>
Status bearing_status(const std::array<Vec3<T>, 3>& bearings) {
  for (int i = 0; i < 3; ++i) {
    if (!detail::finite3(bearings[i])) return Status::non_finite_bearing;
    if (!(max_abs3(bearings[i]) > T(0))) return Status::zero_bearing;
  }
  return Status::ok;
}

// Two world points equal within the rounding of their own coordinates (coincident_ulps).
template <class T>
bool coincident(const Vec3<T>& a, const Vec3<T>& b) {
  const T size = std::fmax(max_abs3(a), max_abs3(b));
  return !(max_abs3(a - b) > T(coincident_ulps) * std::numeric_limits<T>::epsilon() * size);
}

// The world points' own checks: finite, distinct beyond rounding, not collinear; judged
// on the translated and rescaled points, so the same at every scale and position.
template <class T>
Status point_status(const std::array<Vec3<T>, 3>& points) {
  for (int i = 0; i < 3; ++i)
    if (!detail::finite3(points[i])) return Status::non_finite_point;
  const int pairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  for (const auto& pr : pairs) {
    if (!detail::finite3(points[pr[0]] - points[pr[1]])) return Status::not_representable;
    if (coincident(points[pr[0]], points[pr[1]])) return Status::coincident_points;
  }
  T m = T(0);
  for (int i = 1; i < 3; ++i) m = std::fmax(m, max_abs3(points[i] - points[0]));
  const int e = detail::binary_exponent(m);
  const Vec3<T> e1 = detail::ldexp3(points[1] - points[0], -e), e2 = detail::ldexp3(points[2] - points[0], -e);
  if (!(norm(cross(e1, e2)) > T(collinear_sine) * norm(e1) * norm(e2))) return Status::collinear_points;
  return Status::ok;
}

// Whether the instance is one the solver takes (Status::ok), else why not.
template <class T>
Status input_status(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const Status b = bearing_status(bearings);
  if (b != Status::ok) return b;
  const Status x = point_status(points);
  if (x != Status::ok) return x;
  // Parallel bearings: every pair's sine within rounding (rescaled, the bearings have
  // components of at most 1, so their products carry errors of a few eps).
  std::array<Vec3<T>, 3> u;
  for (int i = 0; i < 3; ++i) u[i] = detail::ldexp3(bearings[i], -detail::binary_exponent(max_abs3(bearings[i])));
  const int pairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  bool all_parallel = true;
  for (const auto& pr : pairs)
    all_parallel = all_parallel && !(norm(cross(u[pr[0]], u[pr[1]])) > T(8) * eps * norm(u[pr[0]]) * norm(u[pr[1]]));
  return all_parallel ? Status::parallel_bearings : Status::ok;
}

}  // namespace p3p
