// The input boundary (input.hpp) and the pose invariant (invariant.hpp): every bad input
// gets its status, every scale of a good one the same rotations, and every returned pose
// passes the invariant — in float, double and long double.
#include <p3p/p3p.hpp>

#include "check.hpp"

#include <cmath>
#include <string>
#include <cstdio>
#include <cstdlib>

namespace {

template <class T>
using Rows = std::array<p3p::Vec3<T>, 3>;

// R = I, t = 0 with bearings = the points themselves.
template <class T>
Rows<T> doc_points() {
  return {p3p::Vec3<T>{0, 0, 4}, p3p::Vec3<T>{1, 0, 5}, p3p::Vec3<T>{0, 1, 6}};
}

template <class T>
Rows<T> scaled(const Rows<T>& r, T s) {
  return {s * r[0], s * r[1], s * r[2]};
}

template <class T>
void statuses() {
  const Rows<T> X = doc_points<T>();
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  CHECK(p3p::input_status(X, X) == p3p::Status::ok, "the doc scene is not ok");
  Rows<T> b = X;
  b[1] = {0, 0, 0};
  CHECK(p3p::input_status(b, X) == p3p::Status::zero_bearing, "zero bearing");
  b = X;
  b[2].y = nan;
  CHECK(p3p::input_status(b, X) == p3p::Status::non_finite_bearing, "NaN bearing");
  Rows<T> Y = X;
  Y[0].z = inf;
  CHECK(p3p::input_status(X, Y) == p3p::Status::non_finite_point, "inf point");
  Y = X;
  Y[2] = Y[1];
  CHECK(p3p::input_status(X, Y) == p3p::Status::coincident_points, "B == C");
  Y = {p3p::Vec3<T>{0, 0, 0}, p3p::Vec3<T>{1, 1, 1}, p3p::Vec3<T>{2, 2, 2}};
  CHECK(p3p::input_status(X, Y) == p3p::Status::collinear_points, "collinear");
  CHECK(p3p::input_status(X, scaled(Y, T(1e30))) == p3p::Status::collinear_points, "collinear at 1e30");
  const T big = std::numeric_limits<T>::max() / T(4) * T(3);
  Y = {p3p::Vec3<T>{-big, 0, 0}, p3p::Vec3<T>{big, 0, 0}, p3p::Vec3<T>{0, 1, 0}};
  CHECK(p3p::input_status(X, Y) == p3p::Status::not_representable, "differences that overflow");
  b = {p3p::Vec3<T>{0, 0, 1}, p3p::Vec3<T>{0, 0, 2}, p3p::Vec3<T>{0, 0, -3}};
  CHECK(p3p::input_status(b, X) == p3p::Status::parallel_bearings, "three bearings on one line");
  std::array<p3p::Pose<T>, 4> poses;
  const auto solved = p3p::solve_checked(b, X, poses);
  CHECK(solved.count == 0 && solved.status == p3p::Status::parallel_bearings, "solve_checked on parallel bearings");
}

template <class T>
void every_scale(int lo, int hi, int step) {
  const Rows<T> X = doc_points<T>();
  std::array<p3p::Pose<T>, 4> base, poses;
  const int n = p3p::solve(X, X, base);
  CHECK(n == 2, "doc scene: %d poses", n);
  for (int k = lo; k <= hi; k += step) {
    const T s = std::ldexp(T(1), k);
    for (int which = 0; which < 2; ++which) {
      const Rows<T> b = which == 0 ? scaled(X, s) : X, P = which == 0 ? X : scaled(X, s);
      const auto solved = p3p::solve_checked(b, P, poses);
      CHECK(solved.count == n && solved.status == p3p::Status::ok, "2^%d (%s): %d poses, status %s", k,
            which == 0 ? "bearings" : "points", solved.count, p3p::describe(solved.status));
      for (int j = 0; j < solved.count; ++j) {
        CHECK(p3p::satisfies_pose_invariant(poses[j], b, P), "2^%d: pose %d fails the invariant", k, j);
        T best = std::numeric_limits<T>::infinity();  // the closest unscaled rotation
        for (int m = 0; m < n; ++m) {
          T e = 0;
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) e = std::fmax(e, std::fabs(poses[j].R.m[r][c] - base[m].R.m[r][c]));
          best = std::fmin(best, e);
        }
        CHECK(best <= T(64) * std::numeric_limits<T>::epsilon(), "2^%d: rotation %d differs by %g", k, j, double(best));
      }
    }
  }
}

template <class T>
void camera_on_a_world_point() {
  // A at the camera centre: the pose with A at depth ~0 is not physical (the exact count
  // of these instances is 1; tests/test_robustness.py checks it against the oracle).
  const Rows<T> X = {p3p::Vec3<T>{0, 0, 0}, p3p::Vec3<T>{1, 0, 5}, p3p::Vec3<T>{0, 1, 6}};
  Rows<T> b = X;
  b[0] = {T(0.3), T(-0.2), T(1)};
  std::array<p3p::Pose<T>, 4> poses;
  const int n = p3p::solve(b, X, poses);
  CHECK(n == 1, "camera on A: %d poses, expected 1", n);
}

template <class T>
void camera_on_the_circumcircle() {
  // Camera (3, -4, 0) on the circle of radius 5 through A, B, C in the plane z = 0: every
  // point of the arc from C to A sees the same angles (circumcircle.hpp).
  const Rows<T> X = {p3p::Vec3<T>{5, 0, 0}, p3p::Vec3<T>{0, 5, 0}, p3p::Vec3<T>{-5, 0, 0}};
  Rows<T> b;
  for (int i = 0; i < 3; ++i) b[i] = X[i] - p3p::Vec3<T>{3, -4, 0};
  std::array<p3p::Pose<T>, 4> poses;
  auto solved = p3p::solve_checked(b, X, poses);
  CHECK(solved.count == 0 && solved.status == p3p::Status::infinite_solutions, "on the circle: %d poses, status %s",
        solved.count, p3p::describe(solved.status));
  b[1].z = T(1) / T(64);  // B's bearing tilted out of the plane: a finite instance
  solved = p3p::solve_checked(b, X, poses);
  CHECK(solved.status == p3p::Status::ok || solved.status == p3p::Status::no_solution, "off the circle: status %s",
        p3p::describe(solved.status));
}

}  // namespace

// The enumerators' names of Status and Critical (the Python enums are built from them): one per code, distinct.
void status_names() {
  for (int k = 0; k < p3p::status_count; ++k)
    for (int j = 0; j < k; ++j)
      CHECK(std::string(p3p::name(static_cast<p3p::Status>(k))) != p3p::name(static_cast<p3p::Status>(j)),
            "status %d and %d share a name", k, j);
  CHECK(std::string(p3p::name(p3p::Status::infinite_solutions)) == "infinite_solutions", "the last status's name");
  CHECK(std::string(p3p::name(static_cast<p3p::Status>(p3p::status_count))) == "unknown", "a code past the last");
  for (int k = 0; k < p3p::critical_count; ++k)
    for (int j = 0; j < k; ++j)
      CHECK(std::string(p3p::name(static_cast<p3p::Critical>(k))) != p3p::name(static_cast<p3p::Critical>(j)),
            "critical reasons %d and %d share a name", k, j);
  CHECK(std::string(p3p::name(p3p::Critical::invalid_input)) == "invalid_input", "the last reason's name");
}

int main() {
  status_names();
  camera_on_the_circumcircle<float>();
  camera_on_the_circumcircle<double>();
  camera_on_the_circumcircle<long double>();
  statuses<float>();
  statuses<double>();
  statuses<long double>();
  every_scale<double>(-1000, 1000, 37);
  every_scale<float>(-100, 100, 7);
  every_scale<long double>(-300, 300, 41);
  camera_on_a_world_point<double>();
  std::printf("%s\n", p3p_test::failures == 0 ? "all passed" : "FAILED");
  return p3p_test::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
