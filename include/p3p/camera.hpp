// p3p/camera.hpp — pixels to camera rays: the pinhole camera matrix and OpenCV's distortion.
//
// Contract. A pixel (u, v) of a pinhole camera K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]]
// (fx, fy > 0) is the image of the ray K^-1 (u, v, 1)^T. With distortion (OpenCV's model,
// coefficients k1 k2 p1 p2 k3 k4 k5 k6; missing ones are 0, and then no skew: s = 0) the
// pixel is (fx x_d + cx, fy y_d + cy) of the distorted normalised point
//     x_d = x R(r^2) + 2 p1 x y + p2 (r^2 + 2 x^2),   y_d = y R(r^2) + p1 (r^2 + 2 y^2) + 2 p2 x y,
//     R(r^2) = (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6),   r^2 = x^2 + y^2,
// and the ray is (x, y, 1)^T. The model has no closed-form inverse: undistorted() iterates
// the fixed point x <- (x_d - tangential(x)) / R(x) as OpenCV's undistortPoints does, then
// checks it: a point whose distortion does not reproduce (x_d, y_d) to 1e-12 (1 + |(x_d, y_d)|)
// is reported as not undistortable (strong distortion far from the centre, where the model
// is not invertible), never returned as a guess.
//
// Header-only, C++17, standard library only.
#pragma once

#include <array>
#include <cmath>

#include "p3p/pose.hpp"

namespace p3p {

// The pinhole part of K: focal lengths, principal point, skew.
struct PinholeCamera {
  double fx = 1, fy = 1, cx = 0, cy = 0, skew = 0;

  // Normalised coordinates of a pixel, undistorted or not: the first two of K^-1 (u, v, 1).
  void normalized(double u, double v, double& x, double& y) const {
    y = (v - cy) / fy;
    x = (u - cx - skew * y) / fx;
  }
};

// OpenCV's distortion coefficients k1 k2 p1 p2 k3 k4 k5 k6 (all 0: no distortion).
struct Distortion {
  std::array<double, 8> k{};

  bool any() const {
    for (double c : k)
      if (c != 0) return true;
    return false;
  }
  double radial(double r2) const {
    return (1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]))) / (1 + r2 * (k[5] + r2 * (k[6] + r2 * k[7])));
  }
  // The distorted normalised point of the undistorted (x, y).
  void distorted(double x, double y, double& xd, double& yd) const {
    const double r2 = x * x + y * y, f = radial(r2);
    xd = x * f + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
    yd = y * f + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
  }
  // The undistorted (x, y) of the distorted normalised (xd, yd); false where the fixed-point
  // iteration does not invert the model (the contract above).
  bool undistorted(double xd, double yd, double& x, double& y) const {
    x = xd;
    y = yd;
    if (!any()) return std::isfinite(x) && std::isfinite(y);
    for (int it = 0; it < max_iterations; ++it) {
      const double r2 = x * x + y * y, f = radial(r2);
      const double nx = (xd - (2 * k[2] * x * y + k[3] * (r2 + 2 * x * x))) / f;
      const double ny = (yd - (k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y)) / f;
      const double step = std::fabs(nx - x) + std::fabs(ny - y);
      x = nx;
      y = ny;
      // Settled to rounding: further steps move nothing the check below could see.
      if (step <= settled * (1 + std::fabs(x) + std::fabs(y))) break;
    }
    double ex = 0, ey = 0;
    distorted(x, y, ex, ey);
    return std::isfinite(x) && std::isfinite(y) &&
           std::hypot(ex - xd, ey - yd) <= tolerance * (1 + std::hypot(xd, yd));
  }

  // OpenCV's iteration count for undistortPoints' fixed point, at most; the iteration stops
  // early once a step is below `settled` (relative), a few ulps. The check, not the count,
  // decides whether a point was inverted.
  static constexpr int max_iterations = 100;
  static constexpr double settled = 4e-16;
  // The inversion is accepted where it reproduces the distorted point to this (relative):
  // about 5000 ulps of a coordinate of order 1, far above the rounding of one evaluation of
  // the model and far below any pixel.
  static constexpr double tolerance = 1e-12;
};

// The undistorted normalised coordinates of a pixel; false where it cannot be undistorted or
// is not finite.
inline bool undistorted_normalized(const PinholeCamera& K, const Distortion& d, double u, double v, double& x,
                                   double& y) {
  double xd = 0, yd = 0;
  K.normalized(u, v, xd, yd);
  return d.undistorted(xd, yd, x, y);
}

// The unit bearing (camera frame) of a pixel; false where it cannot be undistorted.
inline bool bearing_from_pixel(const PinholeCamera& K, const Distortion& d, double u, double v, Vec3<double>& bearing) {
  double x = 0, y = 0;
  if (!undistorted_normalized(K, d, u, v, x, y)) return false;
  bearing = normalized(Vec3<double>{x, y, 1.0});
  return true;
}

}  // namespace p3p
