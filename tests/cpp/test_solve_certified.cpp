// p3p::solve_certified against p3p::solve and p3p::certify: on random scenes the
// certificate is given and equals the number of poses, none flagged; on constructed
// boundary cases (a camera at a world point, an exact double root of the danger cylinder)
// it is refused with the right reason and the poses are flagged.
#include <p3p/solve_certified.hpp>

#include "check.hpp"

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using V = p3p::Vec3<double>;
using Rows = std::array<V, 3>;

// Bearings of points seen from camera centre c (identity rotation).
Rows bearings_from(const Rows& X, const V& c) { return {X[0] - c, X[1] - c, X[2] - c}; }

void random_scenes() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  int certified = 0, n = 20000;
  for (int it = 0; it < n; ++it) {
    Rows X;
    for (auto& x : X) x = {gauss(rng), gauss(rng), gauss(rng) + 5};
    const Rows b = bearings_from(X, {0, 0, 0});
    const p3p::Certificate c = p3p::certify(b, X);
    std::array<p3p::Pose<double>, 4> poses, certified_poses;
    const int m = p3p::solve(b, X, poses);
    std::array<p3p::PoseFlags, 4> flags;
    const p3p::CertifiedSolutions s = p3p::solve_certified(b, X, certified_poses, &flags);
    CHECK(s.certificate.count == c.count && s.certificate.reason == c.reason, "solve_certified's certificate is certify's");
    if (!c.certified()) continue;
    ++certified;
    CHECK(c.count == m && s.count == m, "certified %d, solve %d, solve_certified %d poses", c.count, m, s.count);
    for (int k = 0; k < s.count; ++k) CHECK(!flags[k].boundary && !flags[k].near_double, "no flags on a certified instance");
  }
  CHECK(certified >= n * 999 / 1000, "certified %d of %d random scenes", certified, n);
  std::printf("random scenes: %d of %d certified\n", certified, n);
}



// The camera at world point A: the true pose has the depth of A equal to 0, a solution on
// the physical boundary (the bearing of A is then any direction; here that of a nearby
// point).
void camera_at_a_world_point() {
  const Rows X = {V{1, 2, 0}, V{10, 1, 40}, V{-3, 10, 50}};  // integers: the differences are exact
  const V c = X[0];
  Rows b = bearings_from(X, c);
  b[0] = {5, -2, 100};
  const p3p::Certificate cert = p3p::certify(b, X);
  CHECK(!cert.certified() && cert.reason == p3p::Critical::depth_near_zero, "camera at A: reason %d (%s)", int(cert.reason),
        p3p::describe(cert.reason));
  std::array<p3p::Pose<double>, 4> poses;
  std::array<p3p::PoseFlags, 4> flags;
  const p3p::CertifiedSolutions s = p3p::solve_certified(b, X, poses, &flags);
  bool any_boundary = false;
  for (int k = 0; k < s.count; ++k) any_boundary = any_boundary || flags[k].boundary;
  // The boundary solution itself may be returned (depth +0) or dropped (-0); either way the
  // certificate says why the count is unknown.
  std::printf("camera at A: %d poses, %s boundary flag\n", s.count, any_boundary ? "a" : "no");
}

// The danger cylinder with integer data: camera on the vertical line over a point of the
// circumcircle of A, B, C (the circle x^2 + y^2 = 25 through (5,0), (0,5), (-3,4), (3,-4)):
// the true pose is a double root.
void exact_double_root() {
  const Rows X = {V{5, 0, 0}, V{0, 5, 0}, V{-3, 4, 0}};
  const V c{3, -4, 7};
  const Rows b = bearings_from(X, c);
  const p3p::Certificate cert = p3p::certify(b, X);
  CHECK(!cert.certified() && cert.reason == p3p::Critical::near_double, "danger cylinder: reason %d", int(cert.reason));
  std::array<p3p::Pose<double>, 4> poses;
  std::array<p3p::PoseFlags, 4> flags;
  const p3p::CertifiedSolutions s = p3p::solve_certified(b, X, poses, &flags);
  bool any_double = false;
  for (int k = 0; k < s.count; ++k) any_double = any_double || flags[k].near_double;
  CHECK(s.count >= 1 && any_double, "the double pose is flagged near_double (%d poses)", s.count);
}


}  // namespace

int main() {
  random_scenes();
  camera_at_a_world_point();
  exact_double_root();
  if (p3p_test::failures) std::printf("%d failures\n", p3p_test::failures);
  return p3p_test::failures ? 1 : 0;
}
