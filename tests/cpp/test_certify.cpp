// p3p::certify with certify.hpp as the only include: on scenes seen from a known camera the
// certificate is given almost always and one of its verified physical boxes holds the true
// pose's depths; float input is certified as its exact double value; invalid input gets
// its status; a camera at a world point is critical with the reason of that point's row;
// an exact double root (the danger cylinder) is critical; the scale changes nothing.
#include <p3p/certify.hpp>

#include "check.hpp"

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using V = p3p::Vec3<double>;
using Rows = std::array<V, 3>;

// Bearings of points seen from camera centre c (identity rotation).
Rows bearings_from(const Rows& X, const V& c) { return {X[0] - c, X[1] - c, X[2] - c}; }

// Whether a physical box of the certificate holds the depths |X_i - c| (in the box's chart:
// the depths divided by the depth of the chart's row, within the radius plus rounding).
bool true_depths_in_a_box(const Rows& b, const Rows& X, const V& c) {
  p3p::detail::Pencil<double> P;
  p3p::detail::fill_pencil<double, false>(P, b, X);
  p3p::detail::Verified<double> found;
  if (!p3p::detail::certify_pencil<false>(P, found).certified()) return true;  // nothing claimed
  const V depth{p3p::norm(X[0] - c), p3p::norm(X[1] - c), p3p::norm(X[2] - c)};
  for (int k = 0; k < found.n; ++k) {
    const auto& e = found[k];
    if (e.sign != 1) continue;
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && std::fabs(depth[i] / depth[e.chart] - e.z[i]) <= e.radius + 1e-12;
    if (inside) return true;
  }
  return false;
}

void random_scenes() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uni(-3, 3);
  int certified = 0, n = 20000;
  for (int it = 0; it < n; ++it) {
    Rows X;
    for (auto& x : X) x = {gauss(rng), gauss(rng), gauss(rng) + 5};
    const V c{uni(rng), uni(rng), uni(rng) - 2};
    const Rows b = bearings_from(X, c);
    const p3p::Certificate cert = p3p::certify(b, X);
    if (!cert.certified()) continue;
    ++certified;
    CHECK(cert.count >= 1 && cert.count <= 4, "a real scene has 1 to 4 poses, certified %d", cert.count);
    CHECK(true_depths_in_a_box(b, X, c), "the true pose is in a verified box (scene %d)", it);
  }
  CHECK(certified >= n * 999 / 1000, "certified %d of %d random scenes", certified, n);
  std::printf("random scenes: %d of %d certified\n", certified, n);
}

void float_input_is_certified_in_double() {
  const std::array<p3p::Vec3<float>, 3> X = {p3p::Vec3<float>{0, 0, 4}, p3p::Vec3<float>{1, 0, 5}, p3p::Vec3<float>{0, 1, 6}};
  const p3p::Certificate c = p3p::certify(X, X);
  const Rows Xd = {V{0, 0, 4}, V{1, 0, 5}, V{0, 1, 6}};
  CHECK(c.count == p3p::certify(Xd, Xd).count && c.count == 2, "float certificate %d", c.count);
}

void invalid_input_has_a_status() {
  const Rows X = {V{0, 0, 4}, V{1, 0, 5}, V{2, 0, 6}};  // collinear
  const p3p::Certificate c = p3p::certify(X, X);
  CHECK(c.status == p3p::Status::collinear_points && c.reason == p3p::Critical::invalid_input && c.count == -1,
        "collinear: status %d reason %d", int(c.status), int(c.reason));
  Rows b = X;
  b[1] = {0, 0, 0};
  const Rows Y = {V{0, 0, 4}, V{1, 0, 5}, V{0, 1, 6}};
  CHECK(p3p::certify(b, Y).status == p3p::Status::zero_bearing, "zero bearing");
}

// The camera at world point `row`: that depth is 0 (the point's bearing is then any
// direction; here that of a camera a little off it). Row A: x = 0; row C: x, y -> infinity.
void camera_at_a_world_point() {
  const Rows X = {V{1, 2, 0}, V{10, 1, 40}, V{-3, 10, 50}};  // integers: the differences are exact
  const p3p::Critical expected[3] = {p3p::Critical::depth_near_zero, p3p::Critical::depth_near_zero, p3p::Critical::near_infinity};
  for (int row = 0; row < 3; ++row) {
    Rows b = bearings_from(X, X[row]);
    b[row] = {5, -2, 100};
    const p3p::Certificate cert = p3p::certify(b, X);
    CHECK(!cert.certified() && cert.reason == expected[row], "camera at row %d: reason %d (%s)", row, int(cert.reason),
          p3p::describe(cert.reason));
  }
}

// The danger cylinder with integer data: the camera on the vertical line over a point of
// the circumcircle x^2 + y^2 = 25 of A, B, C: the true pose is a double root.
void exact_double_root() {
  const Rows X = {V{5, 0, 0}, V{0, 5, 0}, V{-3, 4, 0}};
  const p3p::Certificate cert = p3p::certify(bearings_from(X, {3, -4, 7}), X);
  CHECK(!cert.certified() && cert.reason == p3p::Critical::near_double, "danger cylinder: reason %d", int(cert.reason));
}

void scale_invariance() {
  const Rows X = {V{0.1, 0.2, 4.0}, V{1, 0.1, 4}, V{-0.3, 1, 5}};
  const Rows b = bearings_from(X, {0, 0, 0});
  const p3p::Certificate ref = p3p::certify(b, X);
  CHECK(ref.certified(), "reference certified");
  for (double s : {1e-200, 1e-30, 1e30, 1e200}) {
    Rows Xs = X, bs = b;
    for (int i = 0; i < 3; ++i) Xs[i] = s * X[i], bs[i] = (1 / s) * b[i];
    const p3p::Certificate c = p3p::certify(bs, Xs);
    CHECK(c.count == ref.count, "scale %g: %d vs %d", s, c.count, ref.count);
  }
}

}  // namespace

int main() {
  random_scenes();
  float_input_is_certified_in_double();
  invalid_input_has_a_status();
  camera_at_a_world_point();
  exact_double_root();
  scale_invariance();
  if (p3p_test::failures) std::printf("%d failures\n", p3p_test::failures);
  return p3p_test::failures ? 1 : 0;
}
