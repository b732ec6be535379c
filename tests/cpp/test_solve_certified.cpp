// p3p::solve_certified against p3p::solve and p3p::certify: on random scenes the
// certificate is given and equals the number of poses, none flagged; on constructed
// boundary cases (a camera at a world point, an exact double root of the danger cylinder)
// it is refused with the right reason and the poses are flagged; where the proof in double
// fails and the one in double-double succeeds, solve and solve_certified return that
// proof's poses, those of the complete solver.
#include <p3p/solve_certified.hpp>

#include "check.hpp"
#include "random_rotation.hpp"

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

// Max over R's entries and t's (relative) of the difference of two poses.
double pose_distance(const p3p::Pose<double>& a, const p3p::Pose<double>& b) {
  double e = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e = std::max(e, std::fabs(a.R.m[i][j] - b.R.m[i][j]));
    e = std::max(e, std::fabs(a.t[i] - b.t[i]) / (1 + std::fabs(b.t[i])));
  }
  return e;
}

// Random 120 degree scenes (depths in [1, 10], camera anywhere) that the lean path refuses
// and whose proof in double is critical: two solutions closer than double can separate
// (~1e-6) or the cubic's discriminant within its bound, about 2 in 10^4. The proof in
// double-double decides them; solve() and solve_certified() then return its poses (the
// same bits), one per certified solution, each within 1e-9 of one of the complete solver's.
void proved_in_double_double() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double cos_max = std::cos(M_PI / 3);
  int found = 0, by_discriminant = 0, by_residuals = 0;
  for (int it = 0; it < 200000 && found < 24; ++it) {
    const p3p::Mat3<double> R = p3p_test::random_rotation(rng);
    const V t{10 * u(rng) - 5, 10 * u(rng) - 5, 10 * u(rng) - 5};
    Rows b, X;
    for (int i = 0; i < 3; ++i) {
      const double cz = cos_max + (1 - cos_max) * u(rng), phi = 2 * M_PI * u(rng), sz = std::sqrt(1 - cz * cz);
      b[i] = {sz * std::cos(phi), sz * std::sin(phi), cz};
      X[i] = p3p::transpose(R) * ((1 + 9 * u(rng)) * b[i] - t);
    }
    std::array<p3p::Pose<double>, 4> poses;
    if (p3p::detail::solve_generic(b, X, poses) >= 0) continue;
    p3p::detail::Verified<double> boxes;
    p3p::detail::Pencil<double> P;
    bool rescaled = false;
    const p3p::Certificate in_double = p3p::detail::certify_with<false>(b, X, boxes, P, rescaled);
    if (in_double.certified() || in_double.status != p3p::Status::ok) continue;
    ++found;
    const p3p::Certificate c = p3p::certify(b, X);
    CHECK(c.certified(), "scene %d: not proved in double-double (%s)", it, p3p::describe(c.reason));
    // The proof with the pencil in double-double where double's rounding stood in the way
    // (the discriminant's sign, or the boxes' residuals) gives the whole retry's count.
    p3p::Certificate by_wide = in_double;
    const bool sign_only = boxes.discriminant_undecided;
    if (p3p::detail::certify_with_wide_pencil<false>(b, X, P, boxes, by_wide)) {
      ++(sign_only ? by_discriminant : by_residuals);
      const p3p::Certificate whole = p3p::detail::certify_in_double_double(b, X, in_double);
      CHECK(whole.certified() && whole.count == by_wide.count, "scene %d: %d with the wide pencil, %d by the whole proof",
            it, by_wide.count, whole.count);
    }
    const int m = p3p::solve(b, X, poses);
    std::array<p3p::Pose<double>, 4> certified_poses, full;
    std::array<p3p::PoseFlags, 4> flags;
    const p3p::CertifiedSolutions s = p3p::solve_certified(b, X, certified_poses, &flags);
    CHECK(s.certificate.certified() && s.certificate.count == c.count && s.count == c.count && m == c.count,
          "scene %d: certified %d, solve %d, solve_certified %d poses (certificate %d)", it, c.count, m, s.count,
          s.certificate.count);
    std::array<bool, 4> tangent{};
    const int n = p3p::solve_complete(b, X, full, &tangent);
    int tangents = 0;
    for (int k = 0; k < n; ++k) tangents += tangent[k];
    CHECK(m == n || (m > n && m <= n + tangents), "scene %d: %d poses, the complete solver %d (%d tangent)", it, m, n, tangents);
    for (int k = 0; k < m && k < s.count; ++k) {
      CHECK(p3p::satisfies_pose_invariant(poses[k], b, X), "scene %d: pose %d fails the invariant", it, k);
      CHECK(pose_distance(poses[k], certified_poses[k]) == 0, "scene %d: solve and solve_certified differ in pose %d", it, k);
      CHECK(!flags[k].boundary && !flags[k].near_double, "scene %d: a certified pose flagged", it);
      double best = 1e300;
      for (int j = 0; j < n; ++j) best = std::min(best, pose_distance(poses[k], full[j]));
      CHECK(best < 1e-9, "scene %d: pose %d is %g from the complete solver's", it, k, best);
    }
  }
  // (Those whose only gap was the discriminant's sign are mostly proved in double now, by
  // the non-real pair of complex_box.hpp: by_discriminant may be 0.)
  CHECK(found >= 5 && by_residuals >= 1,
        "only %d scenes critical in double (%d by the discriminant, %d by the residuals)", found, by_discriminant,
        by_residuals);
  std::printf("scenes critical in double, proved in double-double: %d (%d by the discriminant's sign from the pencil in "
              "double-double, %d by residuals from it)\n",
              found, by_discriminant, by_residuals);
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
  proved_in_double_double();
  camera_at_a_world_point();
  exact_double_root();
  if (p3p_test::failures) std::printf("%d failures\n", p3p_test::failures);
  return p3p_test::failures ? 1 : 0;
}
