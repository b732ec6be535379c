// Bindings of include/p3p/ransac.hpp (part of the _core module): arrays are checked for
// shape and contiguity by nanobind, for finiteness and sizes by p3p/absolute_pose.py.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "p3p/ransac.hpp"

namespace nb = nanobind;

namespace {

using Rows2 = nb::ndarray<const double, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;
using Rows3 = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Mat33 = nb::ndarray<const double, nb::shape<3, 3>, nb::c_contig, nb::device::cpu>;

p3p::RansacOptions options_of(double threshold, int max_iterations, int min_iterations, double success_probability,
                              std::uint64_t seed, bool refine, int loss, int min_inliers) {
  p3p::RansacOptions o;
  o.threshold = threshold;
  o.max_iterations = max_iterations;
  o.min_iterations = min_iterations;
  o.success_probability = success_probability;
  o.seed = seed;
  o.refine = refine;
  o.loss = static_cast<p3p::Loss>(loss);
  o.min_inliers = min_inliers;
  return o;
}

nb::ndarray<nb::numpy, double> matrix_of(const p3p::Mat3<double>& R) {
  double* d = new double[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) d[3 * r + c] = R.m[r][c];
  nb::capsule owner(d, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return nb::ndarray<nb::numpy, double>(d, {3, 3}, owner);
}

nb::ndarray<nb::numpy, double> vector_of(const p3p::Vec3<double>& v) {
  double* d = new double[3]{v.x, v.y, v.z};
  nb::capsule owner(d, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return nb::ndarray<nb::numpy, double>(d, {3}, owner);
}

nb::tuple result_tuple(const p3p::RansacResult& r) {
  const size_t n = r.inliers.size();
  bool* mask = new bool[n > 0 ? n : 1];
  for (size_t i = 0; i < n; ++i) mask[i] = r.inliers[i] != 0;
  nb::capsule owner(mask, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  nb::ndarray<nb::numpy, bool> inliers(mask, {n}, owner);
  return nb::make_tuple(r.found, matrix_of(r.cam_from_world.R), vector_of(r.cam_from_world.t), inliers, r.num_inliers,
                        r.iterations, r.score, nb::make_tuple(r.sample[0], r.sample[1], r.sample[2]));
}

void check_rows(size_t n_obs, size_t n_points) {
  if (n_obs != n_points)
    throw std::invalid_argument(std::to_string(n_obs) + " observations but " + std::to_string(n_points) +
                                " world points; expected one per point");
}

nb::tuple ransac_image(Rows2 uv, double fx, double fy, Rows3 points, double threshold, int max_iterations,
                       int min_iterations, double success_probability, std::uint64_t seed, bool refine, int loss,
                       int min_inliers) {
  check_rows(uv.shape(0), points.shape(0));
  const p3p::ImagePoints obs{uv.data(), fx, fy};
  const auto options = options_of(threshold, max_iterations, min_iterations, success_probability, seed, refine, loss, min_inliers);
  p3p::RansacResult r;
  {
    nb::gil_scoped_release release;
    r = p3p::estimate_absolute_pose(int(points.shape(0)), obs, points.data(), options);
  }
  return result_tuple(r);
}

nb::tuple ransac_bearings(Rows3 bearings, Rows3 points, double threshold, int max_iterations, int min_iterations,
                          double success_probability, std::uint64_t seed, bool refine, int loss, int min_inliers) {
  check_rows(bearings.shape(0), points.shape(0));
  const p3p::BearingPoints obs{bearings.data()};
  const auto options = options_of(threshold, max_iterations, min_iterations, success_probability, seed, refine, loss, min_inliers);
  p3p::RansacResult r;
  {
    nb::gil_scoped_release release;
    r = p3p::estimate_absolute_pose(int(points.shape(0)), obs, points.data(), options);
  }
  return result_tuple(r);
}

// The pose refined on all n correspondences (no centring: the Python layer centres).
template <class Obs>
nb::tuple refined(const Obs& obs, Mat33 R, const double* t, Rows3 points, double threshold, int loss, int iterations) {
  const int n = int(points.shape(0));
  std::vector<p3p::Vec3<double>> X(static_cast<size_t>(n));
  std::vector<int> idx(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) X[i] = {points.data()[3 * i], points.data()[3 * i + 1], points.data()[3 * i + 2]}, idx[i] = i;
  p3p::Pose<double> pose;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pose.R.m[r][c] = R.data()[3 * r + c];
  pose.t = {t[0], t[1], t[2]};
  const double tau2 = obs.squared_threshold(threshold);
  {
    nb::gil_scoped_release release;
    pose = p3p::refined_pose(obs, X.data(), idx.data(), n, pose, static_cast<p3p::Loss>(loss), tau2, iterations);
  }
  return nb::make_tuple(matrix_of(pose.R), vector_of(pose.t));
}

}  // namespace

void bind_ransac(nb::module_& m) {
  using Vec = nb::ndarray<const double, nb::shape<3>, nb::c_contig, nb::device::cpu>;
  m.def("ransac_image", &ransac_image, nb::arg("uv"), nb::arg("fx"), nb::arg("fy"), nb::arg("points"), nb::arg("threshold"),
        nb::arg("max_iterations"), nb::arg("min_iterations"), nb::arg("success_probability"), nb::arg("seed"),
        nb::arg("refine"), nb::arg("loss"), nb::arg("min_inliers"),
        "p3p::estimate_absolute_pose on undistorted normalised image points (N,2) with focal lengths (pixels).\n"
        "Returns (found, R, t, inliers, num_inliers, iterations, score, sample).");
  m.def("ransac_bearings", &ransac_bearings, nb::arg("bearings"), nb::arg("points"), nb::arg("threshold"),
        nb::arg("max_iterations"), nb::arg("min_iterations"), nb::arg("success_probability"), nb::arg("seed"),
        nb::arg("refine"), nb::arg("loss"), nb::arg("min_inliers"),
        "p3p::estimate_absolute_pose on unit bearings (N,3), threshold in radians.\n"
        "Returns (found, R, t, inliers, num_inliers, iterations, score, sample).");
  m.def(
      "refine_image",
      [](Rows2 uv, double fx, double fy, Rows3 points, Mat33 R, Vec t, double threshold, int loss, int iterations) {
        check_rows(uv.shape(0), points.shape(0));
        return refined(p3p::ImagePoints{uv.data(), fx, fy}, R, t.data(), points, threshold, loss, iterations);
      },
      nb::arg("uv"), nb::arg("fx"), nb::arg("fy"), nb::arg("points"), nb::arg("R"), nb::arg("t"), nb::arg("threshold"),
      nb::arg("loss"), nb::arg("iterations"), "p3p::refined_pose on image points; returns (R, t).");
  m.def(
      "refine_bearings",
      [](Rows3 bearings, Rows3 points, Mat33 R, Vec t, double threshold, int loss, int iterations) {
        check_rows(bearings.shape(0), points.shape(0));
        return refined(p3p::BearingPoints{bearings.data()}, R, t.data(), points, threshold, loss, iterations);
      },
      nb::arg("bearings"), nb::arg("points"), nb::arg("R"), nb::arg("t"), nb::arg("threshold"), nb::arg("loss"),
      nb::arg("iterations"), "p3p::refined_pose on unit bearings; returns (R, t).");
}
