// Bindings of include/p3p/camera.hpp (part of the _core module): pixels to undistorted
// normalised coordinates and to unit bearings, N at a time. The camera matrix is checked
// here (the messages p3p.camera gives); the pixels' shape by nanobind.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "p3p/camera.hpp"

namespace nb = nanobind;

// _core.cpp: the poses of one instance as p3p.Pose objects, or ValueError.
nb::list solved_poses(const std::array<p3p::Vec3<double>, 3>& b, const std::array<p3p::Vec3<double>, 3>& X);

// The camera of a COLMAP model name and its parameters; std::invalid_argument (ValueError)
// naming what is wrong. Shared with _ransac.cpp.
p3p::Camera camera_of(const std::string& model, const std::vector<double>& params) {
  p3p::CameraModelId id{};
  if (!p3p::camera_model_of(model, id))
    throw std::invalid_argument("camera model " + model +
                                " is not one of SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV, OPENCV_FISHEYE, "
                                "FULL_OPENCV");
  const int count = p3p::camera_param_count(id);
  if (int(params.size()) != count)
    throw std::invalid_argument("camera model " + model + " takes " + std::to_string(count) + " params, got " +
                                std::to_string(params.size()));
  for (double p : params)
    if (!std::isfinite(p)) throw std::invalid_argument("camera params contain NaN or inf");
  const p3p::Camera c = p3p::Camera::of(id, params.data());
  if (!(c.K.fx > 0 && c.K.fy > 0)) throw std::invalid_argument("camera focal lengths must be positive");
  return c;
}

namespace {

using Rows3 = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Rows2 = nb::ndarray<const double, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;
using Mat33 = nb::ndarray<const double, nb::shape<3, 3>, nb::device::cpu>;
using Coefficients = nb::ndarray<const double, nb::shape<8>, nb::device::cpu>;

// The pinhole camera of K, or std::invalid_argument (ValueError) saying what is wrong.
p3p::PinholeCamera pinhole_of(const Mat33& K, bool distorted) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(K(i, j))) throw std::invalid_argument("K contains NaN or inf");
  if (K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1 || K(1, 0) != 0)
    throw std::invalid_argument("K must be upper triangular with K[2] = (0, 0, 1)");
  if (!(K(0, 0) > 0 && K(1, 1) > 0)) throw std::invalid_argument("K's focal lengths K[0,0], K[1,1] must be positive");
  if (distorted && K(0, 1) != 0) throw std::invalid_argument("K with skew (K[0,1] != 0) is not supported with distortion");
  return {K(0, 0), K(1, 1), K(0, 2), K(1, 2), K(0, 1)};
}

p3p::Distortion distortion_of(const Coefficients& dist) {
  p3p::Distortion d;
  for (int k = 0; k < 8; ++k) {
    if (!std::isfinite(dist(k))) throw std::invalid_argument("dist contains NaN or inf");
    d.k[k] = dist(k);
  }
  return d;
}

// OpenCV's 4, 5 or 8 coefficients as a list or tuple (the per-call path takes them as given).
p3p::Distortion distortion_of(const std::vector<double>& dist) {
  if (dist.size() != 0 && dist.size() != 4 && dist.size() != 5 && dist.size() != 8)
    throw std::invalid_argument("dist must hold 4, 5 or 8 OpenCV coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6]]), got " +
                                std::to_string(dist.size()));
  p3p::Distortion d;
  for (size_t k = 0; k < dist.size(); ++k) {
    if (!std::isfinite(dist[k])) throw std::invalid_argument("dist contains NaN or inf");
    d.k[k] = dist[k];
  }
  return d;
}

// (xy (N,2), ok (N,)): undistorted normalised coordinates; ok false where a pixel is not
// finite or cannot be undistorted (its row is then zero).
nb::tuple undistorted_normalized(Rows2 pixels, Mat33 K, Coefficients dist) {
  const p3p::Distortion d = distortion_of(dist);
  const p3p::PinholeCamera cam = pinhole_of(K, d.any());
  const size_t n = pixels.shape(0);
  auto* xy = new double[2 * n];
  nb::capsule own_xy(xy, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  auto* ok = new bool[n];
  nb::capsule own_ok(ok, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  const double* px = pixels.data();
  for (size_t i = 0; i < n; ++i) {
    double x = 0, y = 0;
    ok[i] = p3p::undistorted_normalized(cam, d, px[2 * i], px[2 * i + 1], x, y);
    xy[2 * i] = ok[i] ? x : 0.0;
    xy[2 * i + 1] = ok[i] ? y : 0.0;
  }
  return nb::make_tuple(nb::ndarray<nb::numpy, double>(xy, {n, 2}, own_xy), nb::ndarray<nb::numpy, bool>(ok, {n}, own_ok));
}

// (bearings (N,3), first): unit bearings of the pixels, and the first row that is not
// finite or cannot be undistorted (-1: none; the bearings are then all valid). One array and
// an int, not a mask: this is the per-call path of p3p.solve_pixels, whose distortion comes
// as an array of 8 or as the user's list.
nb::tuple bearings_of(Rows2 pixels, Mat33 K, const p3p::Distortion& d) {
  const p3p::PinholeCamera cam = pinhole_of(K, d.any());
  const size_t n = pixels.shape(0);
  auto* b = new double[3 * n];
  nb::capsule own_b(b, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  const double* px = pixels.data();
  long first = -1;
  for (size_t i = 0; i < n; ++i) {
    p3p::Vec3<double> v{};
    const bool ok = p3p::bearing_from_pixel(cam, d, px[2 * i], px[2 * i + 1], v);
    if (!ok && first < 0) first = static_cast<long>(i);
    for (int k = 0; k < 3; ++k) b[3 * i + k] = ok ? v[k] : 0.0;
  }
  return nb::make_tuple(nb::ndarray<nb::numpy, double>(b, {n, 3}, own_b), first);
}

nb::tuple bearings_from_pixels(Rows2 pixels, Mat33 K, Coefficients dist) { return bearings_of(pixels, K, distortion_of(dist)); }

nb::tuple bearings_from_pixels_list(Rows2 pixels, Mat33 K, const std::vector<double>& dist) {
  return bearings_of(pixels, K, distortion_of(dist));
}

// All poses of one instance given as three pixels (3,2), K, OpenCV's distortion and the
// world points (3,3): p3p.solve_pixels' per-call path, one call from Python.
template <class Dist>
nb::list solve_pixels_one(Rows2 pixels, Mat33 K, const Dist& dist, Mat33 points) {
  if (pixels.shape(0) != 3) throw std::invalid_argument("pixels must hold 3 points, got " + std::to_string(pixels.shape(0)));
  const p3p::Distortion d = distortion_of(dist);
  const p3p::PinholeCamera cam = pinhole_of(K, d.any());
  const double* px = pixels.data();
  std::array<p3p::Vec3<double>, 3> b, X;
  for (int i = 0; i < 3; ++i) {
    if (!p3p::bearing_from_pixel(cam, d, px[2 * i], px[2 * i + 1], b[i]))
      throw std::invalid_argument("pixel row " + std::to_string(i) + " is not finite or cannot be undistorted");
    for (int k = 0; k < 3; ++k) X[i][k] = points(i, k);
  }
  return solved_poses(b, X);
}

// (bearings (N,3), ok (N,)) of pixels of a COLMAP camera; a row that is not finite or
// cannot be undistorted is zero with ok false.
nb::tuple camera_bearings(Rows2 pixels, const std::string& model, const std::vector<double>& params) {
  const p3p::Camera camera = camera_of(model, params);
  const size_t n = pixels.shape(0);
  auto* b = new double[3 * n + 1];
  nb::capsule own_b(b, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  auto* ok = new bool[n + 1];
  nb::capsule own_ok(ok, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  const double* px = pixels.data();
  {
    nb::gil_scoped_release release;
    for (size_t i = 0; i < n; ++i) {
      p3p::Vec3<double> v{};
      ok[i] = camera.bearing(px[2 * i], px[2 * i + 1], v);
      for (int k = 0; k < 3; ++k) b[3 * i + k] = ok[i] ? v[k] : 0.0;
    }
  }
  return nb::make_tuple(nb::ndarray<nb::numpy, double>(b, {n, 3}, own_b), nb::ndarray<nb::numpy, bool>(ok, {n}, own_ok));
}

// (pixels (N,2), ok (N,)) of camera points (N,3) under a COLMAP camera; ok false (row zero)
// outside the model's valid region.
nb::tuple camera_pixels(Rows3 points, const std::string& model, const std::vector<double>& params) {
  const p3p::Camera camera = camera_of(model, params);
  const size_t n = points.shape(0);
  auto* px = new double[2 * n + 1];
  nb::capsule own_px(px, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  auto* ok = new bool[n + 1];
  nb::capsule own_ok(ok, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  const double* c = points.data();
  for (size_t i = 0; i < n; ++i) {
    ok[i] = camera.projected({c[3 * i], c[3 * i + 1], c[3 * i + 2]}, px + 2 * i, nullptr);
    if (!ok[i]) px[2 * i] = px[2 * i + 1] = 0.0;
  }
  return nb::make_tuple(nb::ndarray<nb::numpy, double>(px, {n, 2}, own_px), nb::ndarray<nb::numpy, bool>(ok, {n}, own_ok));
}

}  // namespace

void bind_camera(nb::module_& m) {
  m.def("undistorted_normalized", &undistorted_normalized, nb::arg("pixels"), nb::arg("K"), nb::arg("dist"),
        "Undistorted normalised coordinates (N,2) of pixels (N,2) under K and OpenCV's 8 distortion\n"
        "coefficients, and a mask (N,) of the pixels that could be undistorted (p3p/camera.hpp).");
  m.def("bearings_from_pixels", &bearings_from_pixels, nb::arg("pixels"), nb::arg("K"), nb::arg("dist"),
        "Unit bearings (N,3) of pixels (N,2) under K and OpenCV's 8 distortion coefficients, and the\n"
        "first row that cannot be undistorted or is not finite (-1: none) (p3p/camera.hpp).");
  m.def("bearings_from_pixels", &bearings_from_pixels_list, nb::arg("pixels"), nb::arg("K"), nb::arg("dist"),
        "The same with dist a sequence of 4, 5 or 8 coefficients.");
  const char* solve_doc =
      "All poses of one instance: pixels (3,2), K (3,3), OpenCV's distortion (8 as an array, or\n"
      "4, 5 or 8 as a sequence), world points (3,3); ValueError naming what is wrong.";
  m.def("solve_pixels_one", &solve_pixels_one<Coefficients>, nb::arg("pixels"), nb::arg("K"), nb::arg("dist"),
        nb::arg("points"), solve_doc);
  m.def("solve_pixels_one", &solve_pixels_one<std::vector<double>>, nb::arg("pixels"), nb::arg("K"), nb::arg("dist"),
        nb::arg("points"), solve_doc);
  m.def("camera_bearings", &camera_bearings, nb::arg("pixels"), nb::arg("model"), nb::arg("params"),
        "Unit bearings (N,3) of pixels (N,2) of a COLMAP camera (model name, params), and a mask (N,) of\n"
        "the pixels that could be undistorted (p3p/camera.hpp, p3p::Camera::bearing).");
  m.def("camera_pixels", &camera_pixels, nb::arg("points"), nb::arg("model"), nb::arg("params"),
        "Pixels (N,2) of camera points (N,3) under a COLMAP camera, and a mask (N,) of the points inside\n"
        "the model's valid region (p3p/camera.hpp, p3p::Camera::projected).");
}
