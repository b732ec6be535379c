// Consumer test: compiles against include/ alone (no Python, no build system needed).
// Checks params_from_correspondences on a hand-solved instance (R = I, t = 0) and on a
// random one against long double, for float, double and long double.
#include <p3p/p3p.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace {

int failures = 0;

void check(bool ok, const char* what, double got, double want) {
  if (!ok) {
    std::printf("FAIL %s: got %.17g want %.17g\n", what, got, want);
    ++failures;
  }
}

template <class T>
void hand_solved() {
  // Camera at the origin (R = I, t = 0); A, B, C on the axes at distance 1, 1, 2.
  // Bearings are the unit axes; |AB|^2 = 2, |BC|^2 = 5, |AC|^2 = 5: a = b = 5/2; all rays
  // orthogonal: p = q = r = 0; coplanarity = -4.
  const std::array<p3p::Vec3<T>, 3> points{{{1, 0, 0}, {0, 1, 0}, {0, 0, 2}}};
  const std::array<p3p::Vec3<T>, 3> bearings{{{3, 0, 0}, {0, 0.5, 0}, {0, 0, 7}}};  // unnormalised on purpose
  const auto prm = p3p::params_from_correspondences(bearings, points);
  const double tol = std::is_same<T, float>::value ? 1e-6 : 1e-15;
  check(std::fabs(double(prm.a) - 2.5) < tol, "hand a", prm.a, 2.5);
  check(std::fabs(double(prm.b) - 2.5) < tol, "hand b", prm.b, 2.5);
  check(std::fabs(double(prm.p)) < tol && std::fabs(double(prm.q)) < tol && std::fabs(double(prm.r)) < tol, "hand pqr",
        prm.p, 0);
  check(std::fabs(double(prm.coplanarity) + 4) < tol, "hand coplanarity", prm.coplanarity, -4);
}

template <class T>
void random_against_long_double(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    std::array<p3p::Vec3<long double>, 3> bl, xl;
    std::array<p3p::Vec3<T>, 3> bt, xt;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double bv = u(rng) + (k == 2 ? 2.0 : 0.0), xv = 5 * u(rng);
        bl[i][k] = bv;
        xl[i][k] = xv;
        bt[i][k] = T(bv);
        xt[i][k] = T(xv);
      }
    }
    const auto ref = p3p::params_from_correspondences(bl, xl);
    const auto got = p3p::params_from_correspondences(bt, xt);
    const double tol = std::is_same<T, float>::value ? 1e-3 : 1e-9;
    const long double want[6] = {ref.a, ref.b, ref.p, ref.q, ref.r, ref.coplanarity};
    const T have[6] = {got.a, got.b, got.p, got.q, got.r, got.coplanarity};
    for (int k = 0; k < 6; ++k)
      check(std::fabs(double(have[k] - T(want[k]))) <= tol * (1 + std::fabs(double(want[k]))), "random", have[k],
            double(want[k]));
  }
}

}  // namespace

int main() {
  hand_solved<float>();
  hand_solved<double>();
  hand_solved<long double>();
  std::mt19937_64 rng(42);
  random_against_long_double<float>(rng);
  random_against_long_double<double>(rng);
  std::printf("%d passed, %d failed\n", failures == 0 ? 1 : 0, failures == 0 ? 0 : 1);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
