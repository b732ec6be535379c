// Consumer test of p3p::solve against include/ alone: a hand-solved instance (R = I, t = 0)
// and random scenes, for float, double and long double, plus the output contract
// (finite, positive depths, equations satisfied).
#include <p3p/p3p.hpp>

#include "check.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <type_traits>

namespace {

template <class T>
T rotation_error(const p3p::Mat3<T>& A, const p3p::Mat3<T>& B) {
  T e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = std::max(e, T(std::fabs(double(A.m[i][j] - B.m[i][j]))));
  return e;
}

template <class T>
bool contract_holds(const std::array<p3p::Vec3<T>, 3>& bearings, const std::array<p3p::Vec3<T>, 3>& points,
                    const p3p::Pose<T>& pose, double tol) {
  for (int i = 0; i < 3; ++i) {
    const p3p::Vec3<T> c = pose.cam_from_world(points[i]);
    const T depth = p3p::norm(c);
    if (!(depth > 0) || !std::isfinite(double(depth))) return false;
    const p3p::Vec3<T> u = p3p::normalized(bearings[i]);
    if (!(p3p::dot(c, u) > 0)) return false;
    const p3p::Vec3<T> off = c - (p3p::dot(c, u)) * u;
    if (double(p3p::norm(off)) > tol * double(depth)) return false;
  }
  return true;
}

template <class T>
void hand_solved() {
  // Camera at the origin with R = I, t = 0: the bearings are the points' directions.
  const std::array<p3p::Vec3<T>, 3> points{{{0, 0, 4}, {1, 0, 5}, {0, 1, 6}}};
  const std::array<p3p::Vec3<T>, 3> bearings = points;  // unnormalised on purpose
  std::array<p3p::Pose<T>, 4> poses;
  const int n = p3p::solve(bearings, points, poses);
  const double tol = std::is_same<T, float>::value ? 1e-4 : 1e-10;
  bool found = false;
  for (int k = 0; k < n; ++k) {
    found = found || (double(rotation_error(poses[k].R, p3p::Mat3<T>::identity())) < tol &&
                      double(p3p::norm(poses[k].t)) < tol);
    CHECK(contract_holds(bearings, points, poses[k], tol), "hand-solved pose %d breaks the contract", k);
  }
  CHECK(found, "hand-solved: R = I, t = 0 not among %d poses", n);
}

template <class T>
void random_scenes(unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double tol = std::is_same<T, float>::value ? 2e-3 : 1e-8;
  int found = 0;
  for (int s = 0; s < count; ++s) {
    double q[4] = {g(rng), g(rng), g(rng), g(rng)};
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double w = q[0] / qn, x = q[1] / qn, y = q[2] / qn, z = q[3] / qn;
    p3p::Pose<T> truth;
    const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) truth.R.m[i][j] = T(R[i][j]);
    for (int i = 0; i < 3; ++i) truth.t[i] = T(10 * u(rng) - 5);
    std::array<p3p::Vec3<T>, 3> bearings, points;
    for (int i = 0; i < 3; ++i) {
      const p3p::Vec3<T> dir = p3p::normalized(p3p::Vec3<T>{T(0.4 * g(rng)), T(0.4 * g(rng)), T(1)});
      const p3p::Vec3<T> cam = T(1 + 9 * u(rng)) * dir;
      bearings[i] = dir;
      points[i] = p3p::transpose(truth.R) * (cam - truth.t);
    }
    std::array<p3p::Pose<T>, 4> poses;
    std::array<bool, 4> tangent{};
    const int n = p3p::solve(bearings, points, poses, &tangent);
    bool hit = false;
    for (int k = 0; k < n; ++k) {
      CHECK(contract_holds(bearings, points, poses[k], 100 * tol), "random scene %d pose %d breaks the contract", s, k);
      hit = hit || (double(rotation_error(poses[k].R, truth.R)) < tol &&
                    double(p3p::norm(poses[k].t - truth.t)) < tol * 10);
    }
    found += hit;
  }
  // float input is solved in double (solve.hpp), so it loses no scene either.
  CHECK(found == count, "random scenes: design pose found in %d of %d", found, count);
}

}  // namespace

int main() {
  hand_solved<float>();
  hand_solved<double>();
  hand_solved<long double>();
  random_scenes<float>(1, 2000);
  random_scenes<double>(2, 20000);
  random_scenes<long double>(3, 2000);
  std::printf("%d passed, %d failed\n", p3p_test::failures == 0 ? 1 : 0, p3p_test::failures == 0 ? 0 : 1);
  return p3p_test::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
