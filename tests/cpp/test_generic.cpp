// The lean path of p3p::solve (generic.hpp) against the complete solver: on random scenes
// it answers almost always and with the same poses; on exact and near-degenerate layouts
// it either refuses or gives the complete solver's answer, never a different one.
#include <p3p/p3p.hpp>

#include "check.hpp"
#include "random_rotation.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <type_traits>

namespace {

template <class T>
using Scene = std::array<std::array<p3p::Vec3<T>, 3>, 2>;  // bearings, points

template <class T>
double pose_distance(const p3p::Pose<T>& a, const p3p::Pose<T>& b) {
  double e = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e = std::max(e, std::fabs(double(a.R.m[i][j] - b.R.m[i][j])));
    e = std::max(e, std::fabs(double(a.t[i] - b.t[i])) / (1 + std::fabs(double(b.t[i]))));
  }
  return e;
}

// -1: the lean path refused; 1: it answered as the complete solver did; 0: it answered
// differently (a failure).
template <class T>
int compare(const Scene<T>& s, double tol) {
  std::array<p3p::Pose<T>, 4> lean, full;
  const int n = p3p::detail::solve_generic(s[0], s[1], lean);
  if (n < 0) return -1;
  const int m = p3p::solve_complete(s[0], s[1], full);
  if (n != m) return 0;
  for (int k = 0; k < m; ++k) {
    double best = 1e300;
    for (int j = 0; j < n; ++j) best = std::min(best, pose_distance(lean[j], full[k]));
    if (!(best < tol)) return 0;
  }
  return 1;
}

// What solve() gives where the lean path refuses (solve.hpp solve_by_boxes: the verified
// solutions of the certificate) against the complete solver: -1 the certificate is
// critical (the complete solver answers), 1 the same poses, 0 different (a failure). A
// pair of solutions the complete solver returns as one tangent pose may come as its two
// certified poses, both near it. Both are poses from depths, whose R errs by up to ~12
// max|residual| / |n|^2 (pencil.hpp's residual_for_rotation; n = e01 x e02 in units of
// the largest squared side): the tolerance grows with that for thin world triangles.
template <class T>
int compare_boxes(const Scene<T>& s, double tol) {
  const p3p::Vec3<double> X0{double(s[1][0].x), double(s[1][0].y), double(s[1][0].z)},
      X1{double(s[1][1].x), double(s[1][1].y), double(s[1][1].z)}, X2{double(s[1][2].x), double(s[1][2].y), double(s[1][2].z)};
  const double largest = std::max(p3p::dot(X1 - X0, X1 - X0), std::max(p3p::dot(X2 - X0, X2 - X0), p3p::dot(X2 - X1, X2 - X1)));
  const p3p::Vec3<double> normal = p3p::cross(X1 - X0, X2 - X0);
  const double flatness = p3p::dot(normal, normal) / (largest * largest);
  tol = std::max(tol, 1e3 * double(std::numeric_limits<T>::epsilon()) / flatness);
  std::array<p3p::Pose<T>, 4> boxed, full;
  const int n = p3p::detail::solve_by_boxes(s[0], s[1], boxed);
  if (n < 0) return -1;
  std::array<bool, 4> tangent{};
  const int m = p3p::solve_complete(s[0], s[1], full, &tangent);
  int tangents = 0;
  for (int k = 0; k < m; ++k) tangents += tangent[k];
  if (!(n == m || (n > m && n <= m + tangents))) return 0;
  for (int k = 0; k < m; ++k) {
    double best = 1e300;
    for (int j = 0; j < n; ++j) best = std::min(best, pose_distance(boxed[j], full[k]));
    if (!(best < tol)) return 0;
  }
  for (int j = 0; j < n; ++j) {
    double best = 1e300;
    for (int k = 0; k < m; ++k) best = std::min(best, pose_distance(boxed[j], full[k]));
    if (!(best < tol)) return 0;
  }
  return 1;
}

using p3p_test::random_rotation;

// Camera at `centre` looking at world points X (any orientation): bearings X - centre in a
// randomly rotated camera frame, points moved by a random rigid motion.
template <class T>
Scene<T> view(std::mt19937_64& rng, const std::array<p3p::Vec3<double>, 3>& X, const p3p::Vec3<double>& centre) {
  const p3p::Mat3<double> R = random_rotation(rng), S = random_rotation(rng);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const p3p::Vec3<double> shift{u(rng), u(rng), u(rng)};
  Scene<T> s;
  for (int i = 0; i < 3; ++i) {
    const p3p::Vec3<double> b = R * (X[i] - centre), P = S * X[i] + shift;
    s[0][i] = {T(b.x), T(b.y), T(b.z)};
    s[1][i] = {T(P.x), T(P.y), T(P.z)};
  }
  return s;
}

// Three points seen from the origin within a cone of half-angle half_fov_deg about +z, at
// depths uniform in [1, 10].
std::array<p3p::Vec3<double>, 3> points_in_view(std::mt19937_64& rng, double half_fov_deg) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double cos_max = std::cos(half_fov_deg * M_PI / 180);
  std::array<p3p::Vec3<double>, 3> X;
  for (auto& p : X) {
    const double cz = cos_max + (1 - cos_max) * u(rng), phi = 2 * M_PI * u(rng), sz = std::sqrt(1 - cz * cz);
    p = (1 + 9 * u(rng)) * p3p::Vec3<double>{sz * std::cos(phi), sz * std::sin(phi), cz};
  }
  return X;
}

template <class T>
void random_scenes(unsigned seed, int count, double half_fov_deg, double tol) {
  std::mt19937_64 rng(seed);
  int answered = 0, boxed = 0;
  for (int s = 0; s < count; ++s) {
    const Scene<T> scene = view<T>(rng, points_in_view(rng, half_fov_deg), {0, 0, 0});
    const int r = compare(scene, tol);
    CHECK(r != 0, "random scene %d (fov %g): the lean path disagrees with the complete solver", s, 2 * half_fov_deg);
    answered += r == 1;
    if (r == -1) {
      const int b = compare_boxes(scene, tol);
      CHECK(b != 0, "random scene %d (fov %g): the certified poses disagree with the complete solver", s, 2 * half_fov_deg);
      boxed += b == 1;
    }
  }
  std::printf("random scenes, fov %g: of %d the lean path refused, the certificate's poses answered %d\n",
              2 * half_fov_deg, count - answered, boxed);
  // Refusals cost speed, not correctness; on random scenes they are rare.
  CHECK(answered >= count * 99 / 100, "random scenes (fov %g): lean path answered %d of %d", 2 * half_fov_deg, answered,
        count);
  std::printf("random scenes, fov %g, %s: lean path answered %d of %d\n", 2 * half_fov_deg,
              std::is_same<T, double>::value ? "double" : "long double", answered, count);
}

// The symmetric layouts where other solvers lose poses, at perturbations 0 ... 1e-3 of the
// camera centre: refusing is allowed, a different answer is not.
void symmetric_layouts() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double deltas[] = {0.0, 1e-12, 1e-9, 1e-6, 1e-3};
  for (double delta : deltas) {
    int refused = 0, critical = 0, total = 0;
    for (int s = 0; s < 300; ++s) {
      std::array<p3p::Vec3<double>, 3> X;
      p3p::Vec3<double> centre;
      const int layout = s % 3;
      if (layout == 0) {  // equilateral triangle, camera on its axis
        for (int i = 0; i < 3; ++i) X[i] = {std::cos(2 * M_PI * i / 3), std::sin(2 * M_PI * i / 3), 0};
        centre = {0, 0, 0.2 + 3 * u(rng)};
      } else if (layout == 1) {  // isosceles (apex A), camera on the symmetry plane x = 0
        const double half = 0.2 + u(rng);
        X = {p3p::Vec3<double>{0, 1 + u(rng), 0}, p3p::Vec3<double>{-half, 0, 0}, p3p::Vec3<double>{half, 0, 0}};
        centre = {0, 2 * u(rng) - 0.5, 0.2 + 3 * u(rng)};
      } else {  // mutually orthogonal viewing rays
        centre = {0, 0, 0};
        X = {p3p::Vec3<double>{1 + 4 * u(rng), 0, 0}, p3p::Vec3<double>{0, 1 + 4 * u(rng), 0},
             p3p::Vec3<double>{0, 0, 1 + 4 * u(rng)}};
      }
      centre = centre + delta * p3p::Vec3<double>{g(rng), g(rng), g(rng)};
      const Scene<double> scene = view<double>(rng, X, centre);
      const int r = compare(scene, 1e-7);
      CHECK(r != 0, "layout %d delta %g scene %d: the lean path disagrees with the complete solver", layout, delta, s);
      refused += r == -1;
      const int b = compare_boxes(scene, 1e-7);
      CHECK(b != 0, "layout %d delta %g scene %d: the certified poses disagree with the complete solver", layout, delta, s);
      critical += b == -1;
      ++total;
    }
    std::printf("symmetric layouts, delta %g: lean path refused %d of %d, the certificate critical on %d\n", delta,
                refused, total, critical);
  }
}

// An exact double solution (integer data on the danger cylinder): the cubic of the pencil
// has a double root, so the lean path must refuse, and solve() returns the double pose
// once, flagged, beside the two simple ones.
void exact_double_solution() {
  const std::array<p3p::Vec3<double>, 3> bearings{{{-6, 8, -2}, {1, 7, -2}, {-7, 7, -2}}};
  const std::array<p3p::Vec3<double>, 3> points{{{-3, 4, 0}, {4, 3, 0}, {-4, 3, 0}}};
  std::array<p3p::Pose<double>, 4> poses;
  CHECK(p3p::detail::solve_generic(bearings, points, poses) == -1, "exact double solution: the lean path answered");
  std::array<bool, 4> tangent{};
  const int n = p3p::solve(bearings, points, poses, &tangent);
  CHECK(n == 3, "exact double solution: %d poses, expected 3", n);
  CHECK(int(tangent[0]) + int(tangent[1]) + int(tangent[2]) == 1, "exact double solution: not exactly one flagged");
}

// float input is solved in double and its poses rounded once: on random scenes it agrees
// with the complete solver run in double on the same (float) data, everywhere.
void float_input(unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  int agree = 0;
  for (int s = 0; s < count; ++s) {
    const Scene<float> f = view<float>(rng, points_in_view(rng, 30), {0, 0, 0});
    Scene<double> d;
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 3; ++i) d[k][i] = {f[k][i].x, f[k][i].y, f[k][i].z};
    std::array<p3p::Pose<float>, 4> got;
    std::array<p3p::Pose<double>, 4> ref;
    const int n = p3p::solve(f[0], f[1], got), m = p3p::solve_complete(d[0], d[1], ref);
    bool same = n == m;
    for (int k = 0; k < m && same; ++k) {
      double best = 1e300;
      for (int j = 0; j < n; ++j) {
        p3p::Pose<double> g;
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) g.R.m[r][c] = got[j].R.m[r][c];
          g.t[r] = got[j].t[r];
        }
        best = std::min(best, pose_distance(g, ref[k]));
      }
      same = best < 1e-5;
    }
    agree += same;
  }
  CHECK(agree == count, "float input: %d of %d agree with the complete solver in double", agree, count);
}

}  // namespace

int main() {
  random_scenes<double>(1, 20000, 30, 1e-9);
  random_scenes<double>(2, 20000, 60, 1e-9);
  random_scenes<double>(5, 100000, 60, 1e-9);  // (for ~100 refused scenes: most of them certified)
  random_scenes<long double>(3, 2000, 30, 1e-9);
  float_input(4, 5000);
  symmetric_layouts();
  exact_double_solution();
  std::printf("%s\n", p3p_test::failures == 0 ? "all passed" : "FAILED");
  return p3p_test::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
