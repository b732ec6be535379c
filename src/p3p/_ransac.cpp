// Bindings of include/p3p/ransac.hpp (part of the _core module): arrays are checked for
// shape and contiguity by nanobind, for finiteness and sizes by p3p/absolute_pose.py; a
// camera's model name and parameter count here (the messages p3p.camera gives).
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "p3p/ransac.hpp"

namespace nb = nanobind;

// _camera.cpp: the camera of a COLMAP model name and its parameters, or ValueError.
p3p::Camera camera_of(const std::string& model, const std::vector<double>& params);

namespace {

using Rows2 = nb::ndarray<const double, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;
using Rows3 = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Mat33 = nb::ndarray<const double, nb::shape<3, 3>, nb::c_contig, nb::device::cpu>;
using Vec = nb::ndarray<const double, nb::shape<3>, nb::c_contig, nb::device::cpu>;

// The options as Python passes them: a dict of the RansacOptions fields it sets, the
// initial pose as (R, t) or None.
p3p::RansacOptions options_of(const nb::dict& d, const std::optional<std::pair<Mat33, Vec>>& initial) {
  p3p::RansacOptions o;
  o.threshold = nb::cast<double>(d["threshold"]);
  o.max_iterations = nb::cast<int>(d["max_iterations"]);
  o.min_iterations = nb::cast<int>(d["min_iterations"]);
  o.success_probability = nb::cast<double>(d["success_probability"]);
  o.seed = nb::cast<std::uint64_t>(d["seed"]);
  o.refine = nb::cast<bool>(d["refine"]);
  o.loss = static_cast<p3p::Loss>(nb::cast<int>(d["loss"]));
  o.min_inliers = nb::cast<int>(d["min_inliers"]);
  o.sigma = nb::cast<double>(d["sigma"]);
  if (initial) {
    o.has_initial_pose = true;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) o.initial_pose.R.m[r][c] = initial->first.data()[3 * r + c];
    for (int k = 0; k < 3; ++k) o.initial_pose.t[k] = initial->second.data()[k];
  }
  return o;
}

template <class T>
nb::ndarray<nb::numpy, T> array_of(const T* values, std::initializer_list<size_t> shape) {
  size_t n = 1;
  for (size_t s : shape) n *= s;
  T* d = new T[n > 0 ? n : 1];
  for (size_t i = 0; i < n; ++i) d[i] = values[i];
  nb::capsule owner(d, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  return nb::ndarray<nb::numpy, T>(d, shape, owner);
}

nb::ndarray<nb::numpy, double> matrix_of(const p3p::Mat3<double>& R) {
  const double d[9] = {R.m[0][0], R.m[0][1], R.m[0][2], R.m[1][0], R.m[1][1], R.m[1][2], R.m[2][0], R.m[2][1], R.m[2][2]};
  return array_of(d, {3, 3});
}
nb::ndarray<nb::numpy, double> vector_of(const p3p::Vec3<double>& v) {
  const double d[3] = {v.x, v.y, v.z};
  return array_of(d, {3});
}

// Every field of the result, with the names of RansacResult and its accessors; `seconds`
// is the call's wall time, measured here (the headers hold no timers).
nb::dict result_dict(const p3p::RansacResult& r, double seconds) {
  nb::dict d;
  const size_t n = r.inliers.size();
  bool* m = new bool[n > 0 ? n : 1];
  for (size_t i = 0; i < n; ++i) m[i] = r.inliers[i] != 0;
  nb::capsule owner(m, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  d["found"] = r.found;
  d["R"] = matrix_of(r.cam_from_world.R);
  d["t"] = vector_of(r.cam_from_world.t);
  d["inliers"] = nb::ndarray<nb::numpy, bool>(m, {n}, owner);
  const std::vector<int> idx = r.inlier_indices();
  d["inlier_indices"] = array_of(idx.data(), {idx.size()});
  d["num_inliers"] = r.num_inliers;
  d["iterations"] = r.iterations;
  d["refinements"] = r.refinements;
  d["inlier_ratio"] = r.inlier_ratio;
  d["score"] = r.score;
  d["sample"] = nb::make_tuple(r.sample[0], r.sample[1], r.sample[2]);
  const std::array<double, 4> q = r.quaternion();
  d["quaternion"] = array_of(q.data(), {4});
  d["camera_centre"] = vector_of(r.camera_centre());
  d["rvec"] = vector_of(r.rvec());
  d["covariance"] = r.has_covariance ? nb::cast(array_of(r.covariance.data(), {6, 6})) : nb::none();
  d["sigma"] = r.sigma;
  d["seconds"] = seconds;
  return d;
}

void check_rows(size_t n_obs, size_t n_points) {
  if (n_obs != n_points)
    throw std::invalid_argument(std::to_string(n_obs) + " observations but " + std::to_string(n_points) +
                                " world points; expected one per point");
}

template <class Obs>
nb::dict estimated(const Obs& obs, Rows3 points, const p3p::RansacOptions& options) {
  p3p::RansacResult r;
  double seconds = 0;
  {
    nb::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    r = p3p::estimate_absolute_pose(int(points.shape(0)), obs, points.data(), options);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return result_dict(r, seconds);
}

using Initial = std::optional<std::pair<Mat33, Vec>>;

nb::dict ransac_image(Rows2 uv, double fx, double fy, Rows3 points, nb::dict options, Initial initial) {
  check_rows(uv.shape(0), points.shape(0));
  return estimated(p3p::ImagePoints{uv.data(), fx, fy}, points, options_of(options, initial));
}

nb::dict ransac_bearings(Rows3 bearings, Rows3 points, nb::dict options, Initial initial) {
  check_rows(bearings.shape(0), points.shape(0));
  return estimated(p3p::BearingPoints{bearings.data()}, points, options_of(options, initial));
}

// Pixels of a camera with their bearings (rows the camera could undistort).
nb::dict ransac_camera(Rows2 pixels, Rows3 bearings, const std::string& model, const std::vector<double>& params,
                       Rows3 points, nb::dict options, Initial initial) {
  check_rows(pixels.shape(0), points.shape(0));
  check_rows(bearings.shape(0), points.shape(0));
  const p3p::Camera camera = camera_of(model, params);
  const auto* b = reinterpret_cast<const p3p::Vec3<double>*>(bearings.data());
  static_assert(sizeof(p3p::Vec3<double>) == 3 * sizeof(double), "Vec3<double> is three packed doubles");
  return estimated(p3p::CameraPoints{&camera, pixels.data(), b, nullptr}, points, options_of(options, initial));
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
  const char* returns =
      "Returns a dict: found, R, t, inliers, inlier_indices, num_inliers, iterations, refinements,\n"
      "inlier_ratio, score, sample, quaternion (w first), camera_centre, rvec, covariance (6x6 or None),\n"
      "sigma, seconds. options: threshold, max_iterations, min_iterations, success_probability, seed,\n"
      "refine, loss, min_inliers, sigma (p3p::RansacOptions); initial: (R, t) or None.";
  m.def("ransac_image", &ransac_image, nb::arg("uv"), nb::arg("fx"), nb::arg("fy"), nb::arg("points"), nb::arg("options"),
        nb::arg("initial").none(),
        (std::string("p3p::estimate_absolute_pose on undistorted normalised image points (N,2) with focal lengths.\n") + returns).c_str());
  m.def("ransac_bearings", &ransac_bearings, nb::arg("bearings"), nb::arg("points"), nb::arg("options"),
        nb::arg("initial").none(),
        (std::string("p3p::estimate_absolute_pose on unit bearings (N,3), threshold in radians.\n") + returns).c_str());
  m.def("ransac_camera", &ransac_camera, nb::arg("pixels"), nb::arg("bearings"), nb::arg("model"), nb::arg("params"),
        nb::arg("points"), nb::arg("options"), nb::arg("initial").none(),
        (std::string("p3p::estimate_absolute_pose on pixels (N,2) of a COLMAP camera with their bearings (N,3),\n"
                     "threshold in the image's pixels.\n") + returns).c_str());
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
  m.def(
      "refine_camera",
      [](Rows2 pixels, const std::string& model, const std::vector<double>& params, Rows3 points, Mat33 R, Vec t,
         double threshold, int loss, int iterations) {
        check_rows(pixels.shape(0), points.shape(0));
        const p3p::Camera camera = camera_of(model, params);
        return refined(p3p::CameraPoints{&camera, pixels.data(), nullptr, nullptr}, R, t.data(), points, threshold, loss, iterations);
      },
      nb::arg("pixels"), nb::arg("model"), nb::arg("params"), nb::arg("points"), nb::arg("R"), nb::arg("t"),
      nb::arg("threshold"), nb::arg("loss"), nb::arg("iterations"),
      "p3p::refined_pose on pixels of a COLMAP camera; returns (R, t).");
}
