// p3p/camera.hpp — pixels to camera rays and camera points to pixels: the pinhole camera
// matrix, OpenCV's distortion, and COLMAP's camera models.
//
// Contract. A pixel (u, v) of a pinhole camera K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]]
// (fx, fy > 0) is the image of the ray K^-1 (u, v, 1)^T. With distortion (OpenCV's model,
// coefficients k1 k2 p1 p2 k3 k4 k5 k6; missing ones are 0, and then no skew: s = 0) the
// pixel is (fx x_d + cx, fy y_d + cy) of the distorted normalised point
//     x_d = x R(r^2) + 2 p1 x y + p2 (r^2 + 2 x^2),   y_d = y R(r^2) + p1 (r^2 + 2 y^2) + 2 p2 x y,
//     R(r^2) = (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6),   r^2 = x^2 + y^2,
// and the ray is (x, y, 1)^T. The fisheye model (OpenCV's fisheye, COLMAP's OPENCV_FISHEYE)
// maps a camera point c at angle theta = atan2(|c_xy|, c_z) from the axis to the distorted
// normalised point  theta_d (c_x, c_y) / |c_xy|,  theta_d = theta (1 + k1 theta^2 + k2 theta^4
// + k3 theta^6 + k4 theta^8). Neither model has a closed-form inverse: undistortion is
// Newton's method (2-D for the first, in theta for the fisheye), started at the distorted
// point, each step halved until the residual drops. It is accepted only where it converged
// (the distortion of the result reproduces the given point to `tolerance`) and the result
// lies in the region where the model is one-to-one: the Jacobian of the map has a positive
// determinant (the fisheye: d theta_d / d theta > 0) at the result and at `fold_samples`
// points on the segment from the centre to it. Anything else (strong distortion beyond the
// fold, NaN/inf) is reported as not undistortable, never returned as a guess. Projection
// (Camera::projected) is valid in the same region and, for the non-fisheye models, in front
// of the camera (c_z > 0); the fisheye takes any direction with theta < pi.
//
// Header-only, C++17, standard library only.
#pragma once

#include <array>
#include <cmath>
#include <string>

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
  // The same and its Jacobian J[a][b] = d(xd, yd)_a / d(x, y)_b.
  void distorted(double x, double y, double& xd, double& yd, double J[2][2]) const {
    const double r2 = x * x + y * y;
    const double num = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4])), den = 1 + r2 * (k[5] + r2 * (k[6] + r2 * k[7]));
    const double dnum = k[0] + r2 * (2 * k[1] + 3 * r2 * k[4]), dden = k[5] + r2 * (2 * k[6] + 3 * r2 * k[7]);
    const double f = num / den, df = (dnum * den - num * dden) / (den * den);  // dR/d(r^2)
    xd = x * f + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
    yd = y * f + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
    J[0][0] = f + 2 * x * x * df + 2 * k[2] * y + 6 * k[3] * x;
    J[0][1] = 2 * x * y * df + 2 * k[2] * x + 2 * k[3] * y;
    J[1][0] = J[0][1];
    J[1][1] = f + 2 * y * y * df + 6 * k[2] * y + 2 * k[3] * x;
  }
  // det of the Jacobian at (x, y) > 0 there and at fold_samples points from the centre to it.
  bool one_to_one_up_to(double x, double y) const {
    for (int s = fold_samples; s >= 1; --s) {
      const double a = double(s) / fold_samples;
      double xd = 0, yd = 0, J[2][2];
      distorted(a * x, a * y, xd, yd, J);
      if (!(J[0][0] * J[1][1] - J[0][1] * J[1][0] > 0)) return false;
    }
    return true;
  }
  // The undistorted (x, y) of the distorted normalised (xd, yd); false where Newton's method
  // does not invert the model (the contract above).
  bool undistorted(double xd, double yd, double& x, double& y) const {
    x = xd;
    y = yd;
    if (!(std::isfinite(x) && std::isfinite(y))) return false;
    if (!any()) return true;
    const double goal = tolerance * (1 + std::hypot(xd, yd));
    double ex = 0, ey = 0, J[2][2];
    distorted(x, y, ex, ey, J);
    double res = std::hypot(ex - xd, ey - yd);
    // Newton's method converges quadratically: iterate to rounding, then judge by `goal`.
    for (int it = 0; it < max_iterations && res > 1e-4 * goal; ++it) {
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      if (!(std::fabs(det) > 0) || !std::isfinite(det)) return false;
      const double fx = ex - xd, fy = ey - yd;
      double sx = -(J[1][1] * fx - J[0][1] * fy) / det, sy = -(-J[1][0] * fx + J[0][0] * fy) / det;
      bool lowered = false;
      for (int half = 0; half < 30 && !lowered; ++half, sx *= 0.5, sy *= 0.5) {
        double nx = 0, ny = 0, NJ[2][2];
        distorted(x + sx, y + sy, nx, ny, NJ);
        const double nres = std::hypot(nx - xd, ny - yd);
        if (nres < res) {
          x += sx, y += sy, ex = nx, ey = ny, res = nres, lowered = true;
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) J[a][b] = NJ[a][b];
        }
      }
      if (!lowered) break;
    }
    return std::isfinite(x) && std::isfinite(y) && res <= goal && one_to_one_up_to(x, y);
  }

  // Newton's steps, at most; it converges in a handful where the model is one-to-one.
  static constexpr int max_iterations = 60;
  // The inversion is accepted where it reproduces the distorted point to this (relative):
  // about 5000 ulps of a coordinate of order 1, far above the rounding of one evaluation of
  // the model and far below any pixel.
  static constexpr double tolerance = 1e-12;
  // Points on the segment from the centre where the Jacobian must be positive: a fold of the
  // model between them would show as a sign change at some sample for any model whose fold
  // is wider than a twelfth of the radius (the polynomials here have at most a few folds).
  static constexpr int fold_samples = 12;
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

// COLMAP's camera models (src/colmap/sensor/models.h), the parameters in its order:
//   SIMPLE_PINHOLE f cx cy · PINHOLE fx fy cx cy · SIMPLE_RADIAL f cx cy k ·
//   RADIAL f cx cy k1 k2 · OPENCV fx fy cx cy k1 k2 p1 p2 ·
//   OPENCV_FISHEYE fx fy cx cy k1 k2 k3 k4 · FULL_OPENCV fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6.
enum class CameraModelId : int {
  simple_pinhole = 0, pinhole = 1, simple_radial = 2, radial = 3, opencv = 4, opencv_fisheye = 5, full_opencv = 6
};

// COLMAP's name of a model, and its number of parameters.
inline const char* camera_model_name(CameraModelId id) {
  static const char* const names[] = {"SIMPLE_PINHOLE", "PINHOLE", "SIMPLE_RADIAL", "RADIAL", "OPENCV", "OPENCV_FISHEYE",
                                      "FULL_OPENCV"};
  return names[int(id)];
}
inline int camera_param_count(CameraModelId id) {
  static const int counts[] = {3, 4, 4, 5, 8, 8, 12};
  return counts[int(id)];
}
// The model of a COLMAP name; false for a name not listed above.
inline bool camera_model_of(const std::string& name, CameraModelId& id) {
  for (int i = 0; i <= int(CameraModelId::full_opencv); ++i)
    if (name == camera_model_name(CameraModelId(i))) return id = CameraModelId(i), true;
  return false;
}

// A camera of one of COLMAP's models: the pinhole part, and OpenCV's distortion or the
// fisheye's four coefficients.
struct Camera {
  CameraModelId model = CameraModelId::pinhole;
  PinholeCamera K;
  Distortion distortion;               // the non-fisheye models
  std::array<double, 4> fisheye{};     // k1..k4 of OPENCV_FISHEYE

  // The camera of COLMAP's parameters (camera_param_count(model) of them, in its order).
  static Camera of(CameraModelId model, const double* p) {
    Camera c;
    c.model = model;
    const bool one_focal = model == CameraModelId::simple_pinhole || model == CameraModelId::simple_radial ||
                           model == CameraModelId::radial;
    const int pp = one_focal ? 1 : 2;  // where the principal point starts
    c.K = {p[0], one_focal ? p[0] : p[1], p[pp], p[pp + 1], 0};
    const double* d = p + pp + 2;
    switch (model) {
      case CameraModelId::simple_radial: c.distortion.k[0] = d[0]; break;
      case CameraModelId::radial: c.distortion.k[0] = d[0], c.distortion.k[1] = d[1]; break;
      case CameraModelId::opencv:
        for (int i = 0; i < 4; ++i) c.distortion.k[i] = d[i];
        break;
      case CameraModelId::full_opencv:
        for (int i = 0; i < 8; ++i) c.distortion.k[i] = d[i];
        break;
      case CameraModelId::opencv_fisheye:
        for (int i = 0; i < 4; ++i) c.fisheye[i] = d[i];
        break;
      default: break;
    }
    return c;
  }

  // theta_d of theta, and d theta_d / d theta (the fisheye).
  double fisheye_distorted(double th, double& dth) const {
    const double t2 = th * th, *k = fisheye.data();
    dth = 1 + t2 * (3 * k[0] + t2 * (5 * k[1] + t2 * (7 * k[2] + t2 * 9 * k[3])));
    return th * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
  }

  // The unit bearing of a pixel; false where it cannot be undistorted (the contract above).
  bool bearing(double u, double v, Vec3<double>& b) const {
    double xd = 0, yd = 0;
    K.normalized(u, v, xd, yd);
    if (model != CameraModelId::opencv_fisheye) {
      double x = 0, y = 0;
      if (!distortion.undistorted(xd, yd, x, y)) return false;
      b = normalized(Vec3<double>{x, y, 1.0});
      return true;
    }
    const double rd = std::hypot(xd, yd);
    if (!std::isfinite(rd)) return false;
    double th = std::min(rd, 3.0), dth = 1, f = fisheye_distorted(th, dth);
    const double goal = Distortion::tolerance * (1 + rd);
    for (int it = 0; it < Distortion::max_iterations && std::fabs(f - rd) > 1e-4 * goal; ++it) {
      if (!(dth > 0)) return false;
      double step = (rd - f) / dth;
      bool lowered = false;
      for (int half = 0; half < 30 && !lowered; ++half, step *= 0.5) {
        double nd = 0;
        const double nf = fisheye_distorted(th + step, nd);
        if (std::fabs(nf - rd) < std::fabs(f - rd)) th += step, f = nf, dth = nd, lowered = true;
      }
      if (!lowered) break;
    }
    if (!(std::fabs(f - rd) <= goal && th >= 0 && th < pi)) return false;
    for (int s = 1; s <= Distortion::fold_samples; ++s) {
      double d = 0;
      fisheye_distorted(th * s / Distortion::fold_samples, d);
      if (!(d > 0)) return false;
    }
    const double sr = rd > 0 ? std::sin(th) / rd : 0;
    b = Vec3<double>{sr * xd, sr * yd, std::cos(th)};
    if (rd == 0) b = Vec3<double>{0, 0, 1};
    return true;
  }

  // The pixel of a camera point c and (J non-null) its Jacobian d pixel / d c (2 x 3);
  // false outside the region where the model is valid (the contract above; the fold test
  // at the point only, as a projection is not a check of a user's pixel).
  bool projected(const Vec3<double>& c, double px[2], double J[2][3]) const {
    double xd = 0, yd = 0, D[2][3];
    const double rho2 = c.x * c.x + c.y * c.y, rho = std::sqrt(rho2);
    const bool fish = model == CameraModelId::opencv_fisheye;
    if ((fish && !(rho > 1e-9 * std::fabs(c.z))) || (!fish && !distortion.any())) {
      // The pinhole models, and the fisheye on its axis (theta_d ~ theta there): x / z.
      if (!(c.z > 0)) return false;
      const double iz = 1 / c.z;
      xd = c.x * iz, yd = c.y * iz;
      D[0][0] = iz, D[0][1] = 0, D[0][2] = -xd * iz, D[1][0] = 0, D[1][1] = iz, D[1][2] = -yd * iz;
    } else if (fish) {
      const double r2 = rho2 + c.z * c.z, th = std::atan2(rho, c.z);
      double dth = 0;
      const double thd = fisheye_distorted(th, dth);
      if (!(dth > 0)) return false;
      const double m = thd / rho, ux = c.x / rho, uy = c.y / rho;
      // dm/drho with dtheta/drho = z / r2; dtheta/dz = -rho / r2.
      const double dm = (dth * c.z / r2 * rho - thd) / rho2, dz = -dth / r2;
      xd = m * c.x, yd = m * c.y;
      D[0][0] = m + c.x * dm * ux, D[0][1] = c.x * dm * uy, D[0][2] = c.x * dz;
      D[1][0] = c.y * dm * ux, D[1][1] = m + c.y * dm * uy, D[1][2] = c.y * dz;
    } else {
      if (!(c.z > 0)) return false;
      const double iz = 1 / c.z, x = c.x * iz, y = c.y * iz;
      double Jd[2][2];
      distortion.distorted(x, y, xd, yd, Jd);
      if (!(Jd[0][0] * Jd[1][1] - Jd[0][1] * Jd[1][0] > 0)) return false;
      for (int a = 0; a < 2; ++a) D[a][0] = Jd[a][0] * iz, D[a][1] = Jd[a][1] * iz, D[a][2] = -(Jd[a][0] * x + Jd[a][1] * y) * iz;
    }
    px[0] = K.fx * xd + K.cx;
    px[1] = K.fy * yd + K.cy;
    if (J)
      for (int b = 0; b < 3; ++b) J[0][b] = K.fx * D[0][b], J[1][b] = K.fy * D[1][b];
    return std::isfinite(px[0]) && std::isfinite(px[1]);
  }

  static constexpr double pi = 3.14159265358979323846;
};

}  // namespace p3p
