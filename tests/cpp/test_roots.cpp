// roots.hpp's separated_root_monic_cubic: the root it returns is a root (when all three
// are real, the largest or the smallest, whichever is nearer the middle one), the count is
// right, and (nearly) multiple roots are refused;
// cube_root_pair and cube_root within a few ulps of libm over their whole range.
#include <p3p/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "check.hpp"

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

using p3p::CubicRoots;

const char* name(CubicRoots k) {
  return k == CubicRoots::unseparated ? "unseparated" : (k == CubicRoots::one_real ? "one_real" : "maybe_three_real");
}

CubicRoots call(double r1, double r2, double r3, double& root) {  // monic cubic with roots r1, r2, r3
  const double A = -(r1 + r2 + r3), B = r1 * r2 + r1 * r3 + r2 * r3, C = -r1 * r2 * r3;
  return p3p::separated_root_monic_cubic(A, B, C, 16 * eps, 1e3 * eps, root);
}

void three_real_roots() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 10000; ++k) {
    double r[3] = {u(rng), u(rng), u(rng)};
    if (std::fabs(r[0] - r[1]) < 0.1 || std::fabs(r[0] - r[2]) < 0.1 || std::fabs(r[1] - r[2]) < 0.1) continue;
    double root = 0;
    const CubicRoots n = call(r[0], r[1], r[2], root);
    std::sort(r, r + 3);
    const double expected = r[2] - r[1] < r[1] - r[0] ? r[2] : r[0];
    CHECK(n == CubicRoots::maybe_three_real, "roots %g %g %g: reported %s", r[0], r[1], r[2], name(n));
    CHECK(std::fabs(root - expected) < 1e-9, "roots %g %g %g: returned %.17g", r[0], r[1], r[2], root);
  }
}

void one_real_root() {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 10000; ++k) {
    // (t - r)(t^2 - 2 m t + m^2 + w^2), w >= 0.1: a real root and a conjugate pair m +- i w.
    const double r = u(rng), m = u(rng), w = 0.1 + std::fabs(u(rng));
    const double A = -(r + 2 * m), B = 2 * m * r + m * m + w * w, C = -r * (m * m + w * w);
    double root = 0;
    const CubicRoots n = p3p::separated_root_monic_cubic(A, B, C, 16 * eps, 1e3 * eps, root);
    CHECK(n != CubicRoots::unseparated, "one real root %g: refused", r);
    CHECK(std::fabs(root - r) < 1e-9, "one real root %g: returned %.17g", r, root);
  }
}

void multiple_roots_are_refused() {
  double root = 0;
  CHECK(call(1, 1, 2, root) == CubicRoots::unseparated, "a double root was not refused");
  CHECK(call(0.5, 0.5, 0.5, root) == CubicRoots::unseparated, "a triple root was not refused");
  CHECK(call(1, 1 + 1e-9, 2, root) == CubicRoots::unseparated, "roots 1e-9 apart were not refused");
  CHECK(call(1, 1 + 1e-2, 2, root) == CubicRoots::maybe_three_real, "roots 1e-2 apart were refused");
  // Far from three real roots: (t - 1)(t^2 + 1) is certified to have one.
  CHECK(p3p::separated_root_monic_cubic(-1.0, 1.0, -1.0, 16 * eps, 1e3 * eps, root) == CubicRoots::one_real,
        "t^3 - t^2 + t - 1 not certified to have one real root");
}

// Relative error in units of eps.
double ulps(double value, double exact) { return std::fabs(value - exact) / (eps * std::fabs(exact)); }

void cube_roots_are_accurate() {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-960, 960);  // 2^+-960 ~ 1e+-289: cube_root_pair's range
  double worst_root = 0, worst_inverse = 0;  // measured: 3.5 and 2.0 ulps (2e6 samples)
  for (int k = 0; k < 200000; ++k) {
    const double a = std::ldexp(mantissa(rng), exponent(rng));
    const p3p::CubeRootPair c = p3p::cube_root_pair(a);
    const long double exact = std::cbrt(static_cast<long double>(a));
    worst_root = std::fmax(worst_root, ulps(c.root, static_cast<double>(exact)));
    worst_inverse = std::fmax(worst_inverse, ulps(c.inverse, static_cast<double>(1.0L / exact)));
    CHECK(p3p::cube_root(-a) == -c.root, "cube_root(-%.17g) is not -cube_root_pair(%.17g).root", a, a);
  }
  CHECK(worst_root <= 8, "cube_root_pair's root %.2f ulps off", worst_root);
  CHECK(worst_inverse <= 8, "cube_root_pair's inverse %.2f ulps off", worst_inverse);
  // Outside the range, libm's cbrt.
  for (double x : {0.0, -0.0, 1e-300, -1e300, 5e-324, 1.7e308})
    CHECK(p3p::cube_root(x) == std::cbrt(x), "cube_root(%g) is not cbrt's", x);
  CHECK(std::isnan(p3p::cube_root(std::nan(""))), "cube_root(NaN) is not NaN");
}

}  // namespace

int main() {
  cube_roots_are_accurate();
  three_real_roots();
  one_real_root();
  multiple_roots_are_refused();
  std::printf("%s\n", p3p_test::failures == 0 ? "all passed" : "FAILED");
  return p3p_test::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
