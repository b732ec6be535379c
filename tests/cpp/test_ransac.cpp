// Consumer test of p3p/ransac.hpp alone: LO-RANSAC recovers a known pose from image points,
// from bearings and from a fisheye camera's pixels with outliers, is deterministic for a
// seed, says "no model" on pure noise, and refined_pose converges from a perturbed pose;
// the result's accessors (quaternion, centre, rvec, inlier indices), an initial pose that
// seeds or is refined only, and the covariance's calibration over noise draws.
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

// Normal deviates from SplitMix64 (Box–Muller), so the test needs nothing but the headers.
struct Gaussian {
  p3p::SplitMix64 rng;
  double next() {
    const double u = (double(rng.next() >> 11) + 0.5) * 0x1.0p-53, v = double(rng.next() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
};

void accessors_and_initial_pose() {
  const Scene s = make_scene(100, 0.3, 4);
  p3p::RansacOptions o;
  o.threshold = 1.0;
  const p3p::ImagePoints img{s.uv.data(), 500, 500};
  const auto r = p3p::estimate_absolute_pose(100, img, s.X.data(), o);
  const auto q = r.quaternion();
  const p3p::Vec3<double> w = r.rvec();
  const p3p::Mat3<double> Rq = p3p::detail::rotation_exp(w);
  double e = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) e = std::fmax(e, std::fabs(Rq.m[a][b] - r.cam_from_world.R.m[a][b]));
  const double th = p3p::norm(w);
  CHECK(e < 1e-14 && std::fabs(q[0] - std::cos(th / 2)) < 1e-15 && q[0] >= 0, "rvec/quaternion off by %g", e);
  const p3p::Vec3<double> c = r.camera_centre(), back = r.cam_from_world.R * c + r.cam_from_world.t;
  CHECK(p3p::norm(back) < 1e-12, "camera centre not mapped to the origin: %g", p3p::norm(back));
  const std::vector<int> idx = r.inlier_indices();
  CHECK(int(idx.size()) == r.num_inliers && r.inlier_ratio == 0.7 && r.refinements >= 2, "%zu inlier indices, ratio %g",
        idx.size(), r.inlier_ratio);

  p3p::RansacOptions only = o;
  only.has_initial_pose = true;
  only.initial_pose = s.truth;
  only.initial_pose.R = p3p::detail::rotation_exp({1e-4, -2e-4, 1e-4}) * s.truth.R;
  only.max_iterations = only.min_iterations = 0;
  const auto ro = p3p::estimate_absolute_pose(100, img, s.X.data(), only);
  CHECK(ro.found && ro.iterations == 0 && ro.sample[0] == -1 && max_difference(ro.cam_from_world, s.truth) < 1e-9,
        "refine only: found %d, %d iterations, off by %g", int(ro.found), ro.iterations, max_difference(ro.cam_from_world, s.truth));
}

void fisheye_camera() {
  const double params[8] = {190, 195, 320, 240, 0.02, -0.01, 0.003, -0.0005};
  const p3p::Camera cam = p3p::Camera::of(p3p::CameraModelId::opencv_fisheye, params);
  p3p::SplitMix64 rng{5};
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * double(rng.next() >> 11) * 0x1.0p-53; };
  p3p::Pose<double> truth;
  truth.R = p3p::detail::rotation_exp({-0.4, 0.2, 1.1});
  truth.t = {0.2, 0.1, -0.3};
  const int n = 100;
  std::vector<double> X, px;
  std::vector<p3p::Vec3<double>> b;
  for (int i = 0; i < n; ++i) {
    // Directions up to 100 degrees from the axis: beyond what any pinhole can see.
    const double th = uniform(0, 1.745), ph = uniform(0, 6.283), depth = uniform(2, 8);
    const p3p::Vec3<double> ray{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    const p3p::Vec3<double> P = p3p::transpose(truth.R) * (depth * ray - truth.t);
    double uv[2];
    CHECK(cam.projected(depth * ray, uv, nullptr), "point %d not imaged", i);
    if (i < 40) uv[0] = uniform(0, 640), uv[1] = uniform(0, 480);
    p3p::Vec3<double> bi{};
    CHECK(cam.bearing(uv[0], uv[1], bi), "pixel %d not undistorted", i);
    X.insert(X.end(), {P.x, P.y, P.z});
    px.insert(px.end(), {uv[0], uv[1]});
    b.push_back(bi);
  }
  p3p::RansacOptions o;
  o.threshold = 1.0;
  const std::vector<double> tangents = p3p::camera_tangents(cam, b.data(), n);
  const auto r = p3p::estimate_absolute_pose(n, p3p::CameraPoints{&cam, px.data(), b.data(), tangents.data()}, X.data(), o);
  CHECK(r.found && r.num_inliers == 60 && max_difference(r.cam_from_world, truth) < 1e-9, "fisheye: %d inliers, off by %g",
        r.num_inliers, max_difference(r.cam_from_world, truth));
}

// The covariance's calibration: over 60 draws of 1-pixel noise the true pose's mean squared
// Mahalanobis distance is near 6 (chi^2 with 6 degrees of freedom; the estimated sigma
// makes it a little larger).
void covariance_is_calibrated() {
  Gaussian g{p3p::SplitMix64{6}};
  double sum = 0;
  const int draws = 60;
  for (int k = 0; k < draws; ++k) {
    Scene s = make_scene(100, 0.2, 100 + k);
    for (std::size_t i = 0; i < s.uv.size(); ++i) s.uv[i] += g.next() / 500;
    p3p::RansacOptions o;
    o.threshold = 4.0;
    o.seed = k;
    const auto r = p3p::estimate_absolute_pose(100, p3p::ImagePoints{s.uv.data(), 500, 500}, s.X.data(), o);
    CHECK(r.has_covariance, "draw %d: no covariance", k);
    // (w, dt) with R_true = exp([w]x) R, t_true = t + dt; w from the small rotation's log.
    const p3p::Vec3<double> w = p3p::rotation_log(s.truth.R * p3p::transpose(r.cam_from_world.R));
    const p3p::Vec3<double> dt = s.truth.t - r.cam_from_world.t;
    double v[6] = {w.x, w.y, w.z, dt.x, dt.y, dt.z}, A[6][6], x[6];
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c) A[a][c] = r.covariance[6 * a + c];
    CHECK(p3p::detail::solved_spd6(A, v, x), "draw %d: covariance not positive definite", k);
    double d2 = 0;
    for (int a = 0; a < 6; ++a) d2 += v[a] * x[a];
    sum += d2;
  }
  const double mean = sum / draws;
  CHECK(mean >= 3.6 && mean <= 9.6, "mean squared Mahalanobis distance %g", mean);
}

}  // namespace

int main() {
  recovers_the_pose();
  no_model_on_noise();
  refines();
  accessors_and_initial_pose();
  fisheye_camera();
  covariance_is_calibrated();
  std::printf("%s\n", p3p_test::failures == 0 ? "all passed" : "FAILED");
  return p3p_test::failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
