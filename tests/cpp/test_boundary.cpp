// Poses next to the physical boundary: a camera within ~1e-12 of the scene from a world
// point, so that one depth is below depth_tolerance of the largest (invariant.hpp). Where
// certify proves the count, solve, solve_checked and solve_certified return every proved
// pose (the one next to the boundary flagged `boundary`, never dropped) and solve_certified
// gives certify's certificate, with no pose flagged near_double (one answer from one
// certificate).
#include <p3p/solve_certified.hpp>

#include "check.hpp"
#include "random_rotation.hpp"

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using V = p3p::Vec3<double>;
using Rows = std::array<V, 3>;

struct Tally {
  int certified = 0, boundary = 0;
};

// One instance: every answer agrees with certify's proved count.
void check_against_certificate(const Rows& b, const Rows& X, const char* family, int it, Tally& tally) {
  const p3p::Certificate c = p3p::certify(b, X);
  if (!c.certified()) return;
  ++tally.certified;
  std::array<p3p::Pose<double>, 4> poses, certified_poses;
  std::array<bool, 4> tangent{};
  const p3p::Solutions solved = p3p::solve_checked(b, X, poses, &tangent);
  int tangents = 0;
  for (int k = 0; k < solved.count; ++k) tangents += tangent[k];
  CHECK(solved.status == (c.count > 0 ? p3p::Status::ok : p3p::Status::no_solution), "%s %d: status %s, certified %d",
        family, it, p3p::describe(solved.status), c.count);
  CHECK(solved.count == c.count || (solved.count < c.count && solved.count + tangents >= c.count),
        "%s %d: certified %d, solve_checked %d poses", family, it, c.count, solved.count);
  CHECK(p3p::solve(b, X, poses) == solved.count, "%s %d: solve and solve_checked differ", family, it);
  for (int k = 0; k < solved.count; ++k) {
    const p3p::PoseFit fit = p3p::pose_fit(poses[k], b, X);
    CHECK(fit != p3p::PoseFit::fails, "%s %d: pose %d fails the invariant", family, it, k);
    CHECK(solved.boundary[k] == (fit == p3p::PoseFit::boundary), "%s %d: pose %d's boundary flag is wrong", family, it, k);
    tally.boundary += solved.boundary[k];
  }
  std::array<p3p::PoseFlags, 4> flags;
  const p3p::CertifiedSolutions s = p3p::solve_certified(b, X, certified_poses, &flags);
  CHECK(s.certificate.certified() && s.certificate.count == c.count, "%s %d: certify %d, solve_certified's certificate %d (%s)",
        family, it, c.count, s.certificate.count, p3p::describe(s.certificate.reason));
  CHECK(s.count == solved.count && s.status == solved.status, "%s %d: solve_certified %d poses, solve_checked %d", family, it,
        s.count, solved.count);
  for (int k = 0; k < s.count; ++k) {
    CHECK(!flags[k].near_double, "%s %d: pose %d of a certified instance flagged near_double", family, it, k);
    CHECK(flags[k].boundary == (p3p::pose_fit(certified_poses[k], b, X) == p3p::PoseFit::boundary),
          "%s %d: pose %d's boundary flag disagrees with its depths", family, it, k);
  }
}

// The reproducer (integers but for one coordinate): the camera 6e-12 from A, whose depth is
// 5e-13 of the largest. certify and the exact count give 1 pose.
void reproducer() {
  const Rows b = {V{1, 7, -7}, V{-13, 4, 0}, V{-5, 0, 0}}, X = {V{5, -4, 0}, V{-8, 0, 8e-6}, V{0, -4, 0}};
  const p3p::Certificate c = p3p::certify(b, X);
  CHECK(c.certified() && c.count == 1, "reproducer: certified %d (%s)", c.count, p3p::describe(c.reason));
  std::array<p3p::Pose<double>, 4> poses;
  const p3p::Solutions s = p3p::solve_checked(b, X, poses);
  CHECK(s.count == 1 && s.status == p3p::Status::ok && s.boundary[0], "reproducer: %d poses (%s), boundary %d", s.count,
        p3p::describe(s.status), int(s.boundary[0]));
  Tally tally;
  check_against_certificate(b, X, "reproducer", 0, tally);
}

// The reproducer's family: the odd coordinate of B over 5e-8 ... 2e-5, which moves the
// camera's distance from A through the range where A's depth is below depth_tolerance.
void reproducer_family() {
  Tally tally;
  for (int k = 1; k <= 400; ++k) {
    const Rows b = {V{1, 7, -7}, V{-13, 4, 0}, V{-5, 0, 0}}, X = {V{5, -4, 0}, V{-8, 0, 5e-8 * k}, V{0, -4, 0}};
    check_against_certificate(b, X, "reproducer family", k, tally);
  }
  CHECK(tally.certified >= 350 && tally.boundary >= 250, "reproducer family: %d certified, %d boundary poses", tally.certified,
        tally.boundary);
  std::printf("reproducer family: %d of 400 certified, %d boundary poses returned\n", tally.certified, tally.boundary);
}

// Random scenes with the camera at a distance 10^-e (e in [11, 16]) of the scene's size
// from world point A, along a random direction: depths of A from above depth_tolerance to
// far below it, and down to the rounding of the input (near-point instances).
void camera_near_a_world_point() {
  std::mt19937_64 rng(29);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  const int n = 3000;
  for (int it = 0; it < n; ++it) {
    Rows X;
    for (auto& x : X) x = {gauss(rng), gauss(rng), gauss(rng)};
    const V dir{gauss(rng), gauss(rng), gauss(rng)};
    const V c = X[0] + (std::pow(10.0, -11 - 5 * u(rng)) / p3p::norm(dir)) * dir;
    const p3p::Mat3<double> R = p3p_test::random_rotation(rng);
    const Rows b = {R * (X[0] - c), R * (X[1] - c), R * (X[2] - c)};
    check_against_certificate(b, X, "near point", it, tally);
  }
  CHECK(tally.certified >= n / 2, "near point: only %d of %d certified", tally.certified, n);
  std::printf("camera near a world point: %d of %d certified, %d boundary poses returned\n", tally.certified, n,
              tally.boundary);
}

}  // namespace

int main() {
  reproducer();
  reproducer_family();
  camera_near_a_world_point();
  if (p3p_test::failures) {
    std::printf("FAILED\n");
    return 1;
  }
  std::printf("all passed\n");
  return 0;
}
