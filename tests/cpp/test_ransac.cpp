// Consumer test of p3p/ransac.hpp alone: LO-RANSAC recovers a known pose from image points
// and from bearings with outliers, is deterministic for a seed, says "no model" on pure
// noise, and refined_pose converges from a perturbed pose.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "check.hpp"
#include "p3p/ransac.hpp"

namespace {

struct Scene {
  std::vector<double> X, uv, b;
  std::vector<int> outlier;
  p3p::Pose<double> truth;
};

Scene make_scene(int n, double outlier_share, std::uint64_t seed) {
  p3p::SplitMix64 rng{seed};
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * double(rng.next() >> 11) * 0x1.0p-53; };
  Scene s;
  s.truth.R = p3p::detail::rotation_exp({0.3, -0.5, 0.8});
  s.truth.t = {0.5, -0.2, 1.0};
  for (int i = 0; i < n; ++i) {
    const double u = uniform(-0.6, 0.6), v = uniform(-0.45, 0.45), depth = uniform(3, 9);
    const p3p::Vec3<double> cam{u * depth, v * depth, depth};
    const p3p::Vec3<double> X = p3p::transpose(s.truth.R) * (cam - s.truth.t);
    const bool bad = i < int(outlier_share * n);
    const double bu = bad ? uniform(-0.6, 0.6) : u, bv = bad ? uniform(-0.45, 0.45) : v;
    s.X.insert(s.X.end(), {X.x, X.y, X.z});
    s.uv.insert(s.uv.end(), {bu, bv});
    const double len = std::sqrt(bu * bu + bv * bv + 1);
    s.b.insert(s.b.end(), {bu / len, bv / len, 1 / len});
    s.outlier.push_back(bad ? 1 : 0);
  }
  return s;
}

double max_difference(const p3p::Pose<double>& a, const p3p::Pose<double>& b) {
  double e = 0;
  for (int r = 0; r < 3; ++r) {
    e = std::fmax(e, std::fabs(a.t[r] - b.t[r]));
    for (int c = 0; c < 3; ++c) e = std::fmax(e, std::fabs(a.R.m[r][c] - b.R.m[r][c]));
  }
  return e;
}

void recovers_the_pose() {
  const Scene s = make_scene(100, 0.5, 1);
  p3p::RansacOptions o;
  o.threshold = 1.0;
  const p3p::ImagePoints img{s.uv.data(), 500, 500};
  const auto r = p3p::estimate_absolute_pose(100, img, s.X.data(), o);
  CHECK(r.found && r.num_inliers == 50, "image points: found %d, %d inliers", int(r.found), r.num_inliers);
  CHECK(max_difference(r.cam_from_world, s.truth) < 1e-9, "image points: pose off by %g", max_difference(r.cam_from_world, s.truth));
  int wrong = 0;
  for (int i = 0; i < 100; ++i) wrong += (r.inliers[i] != 0) == (s.outlier[i] != 0);
  CHECK(wrong == 0, "image points: %d inlier flags wrong", wrong);

  o.threshold = 1e-3;  // radians
  const p3p::BearingPoints bear{s.b.data()};
  const auto rb = p3p::estimate_absolute_pose(100, bear, s.X.data(), o);
  CHECK(rb.found && rb.num_inliers == 50, "bearings: found %d, %d inliers", int(rb.found), rb.num_inliers);
  CHECK(max_difference(rb.cam_from_world, s.truth) < 1e-9, "bearings: pose off by %g", max_difference(rb.cam_from_world, s.truth));

  const auto again = p3p::estimate_absolute_pose(100, bear, s.X.data(), o);
  CHECK(again.iterations == rb.iterations && again.score == rb.score && again.sample == rb.sample, "not deterministic");
}

void no_model_on_noise() {
  const Scene s = make_scene(60, 1.0, 2);
  p3p::RansacOptions o;
  o.threshold = 1.0;
  o.max_iterations = 3000;
  const auto r = p3p::estimate_absolute_pose(60, p3p::ImagePoints{s.uv.data(), 500, 500}, s.X.data(), o);
  CHECK(!r.found && r.iterations == 3000 && r.num_inliers == 0, "pure noise: found %d after %d iterations", int(r.found),
        r.iterations);
  const auto tiny = p3p::estimate_absolute_pose(2, p3p::ImagePoints{s.uv.data(), 500, 500}, s.X.data(), o);
  CHECK(!tiny.found && tiny.inliers.size() == 2, "two points: no model");
}

void refines() {
  const Scene s = make_scene(40, 0.0, 3);
  std::vector<int> idx(40);
  for (int i = 0; i < 40; ++i) idx[i] = i;
  std::vector<p3p::Vec3<double>> X;
  for (int i = 0; i < 40; ++i) X.push_back({s.X[3 * i], s.X[3 * i + 1], s.X[3 * i + 2]});
  p3p::Pose<double> start = s.truth;
  start.R = p3p::detail::rotation_exp({0.01, 0.02, -0.01}) * start.R;
  start.t = start.t + p3p::Vec3<double>{0.05, -0.03, 0.1};
  const auto fine = p3p::refined_pose(p3p::ImagePoints{s.uv.data(), 500, 500}, X.data(), idx.data(), 40, start,
                                      p3p::Loss::cauchy, 4.0, 50);
  CHECK(max_difference(fine, s.truth) < 1e-9, "refined_pose off by %g", max_difference(fine, s.truth));
}

}  // namespace

int main() {
  recovers_the_pose();
  no_model_on_noise();
  refines();
  std::printf("%s\n", p3p_test::failures == 0 ? "all passed" : "FAILED");
  return p3p_test::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
