// p3p/refine.hpp — the pieces of absolute pose that act on one pose: the observation
// models (their residuals and Jacobians), the robust losses, and Levenberg–Marquardt
// refinement of a pose.
//
// Contract. An observation model `Obs` gives, for correspondence i and a camera point
// c = R X_i + t (cam_from_world), bearing(i) (a ray for the minimal solver), squared_error(c, i)
// (+inf where c has no image: behind the camera, outside the model's valid region),
// squared_threshold(tau) (the threshold in the units of squared_error) and linearized(c, i,
// r, dr/dc, m): the residual r (m = 2 or 3 entries) and its Jacobian, false where there is
// no image. Three models:
//   ImagePoints   — undistorted normalised image coordinates (u, v) with the focal lengths
//                   (fx, fy): e_i is the reprojection error in pixels of the undistorted image;
//   CameraPoints  — pixels of a camera of one of COLMAP's models (p3p/camera.hpp) with their
//                   bearings: e_i is the reprojection error in the image's own pixels;
//   BearingPoints — unit bearings: e_i is the chord |R X_i + t|^-1 (R X_i + t) - x_i, the
//                   threshold an angle in radians (compared as its chord 2 sin(angle/2)).
// Each residual has two degrees of freedom (the chord of a bearing lies in its tangent plane
// to first order), which covariance.hpp's noise estimate relies on.
//
// The pose is perturbed on the left, in the camera frame: R <- exp([w]x) R, t <- t + dt, so
// that dc/d(w, dt) = [-[R X]x | I]; covariance.hpp states its 6x6 matrix in the same
// parameters.
//
// Header-only, C++17, standard library only.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "p3p/camera.hpp"
#include "p3p/pose.hpp"

namespace p3p {

// squared: least squares; huber, cauchy: the robust losses with scale tau; truncated:
// min(e^2, tau^2), the MSAC score itself (points beyond tau carry no weight).
enum class Loss : std::uint8_t { squared = 0, huber = 1, cauchy = 2, truncated = 3 };

// Undistorted normalised image coordinates of n points (row-major n x 2) and the focal
// lengths that turn their differences into pixels.
struct ImagePoints {
  const double* uv = nullptr;
  double fx = 1, fy = 1;

  Vec3<double> bearing(int i) const { return {uv[2 * i], uv[2 * i + 1], 1.0}; }
  double squared_error(const Vec3<double>& c, int i) const {
    if (!(c.z > 0)) return std::numeric_limits<double>::infinity();  // behind the camera
    const double ex = fx * (c.x / c.z - uv[2 * i]), ey = fy * (c.y / c.z - uv[2 * i + 1]);
    return ex * ex + ey * ey;
  }
  double squared_threshold(double pixels) const { return pixels * pixels; }
  // Residual r (returns its length, 2) and dr/dc; false for a point behind the camera.
  bool linearized(const Vec3<double>& c, int i, double r[3], double drdc[3][3], int& m) const {
    if (!(c.z > 0)) return false;
    const double iz = 1.0 / c.z, u = c.x * iz, v = c.y * iz;
    m = 2;
    r[0] = fx * (u - uv[2 * i]);
    r[1] = fy * (v - uv[2 * i + 1]);
    drdc[0][0] = fx * iz, drdc[0][1] = 0, drdc[0][2] = -fx * u * iz;
    drdc[1][0] = 0, drdc[1][1] = fy * iz, drdc[1][2] = -fy * v * iz;
    return true;
  }
};

// Unit bearings of n points (row-major n x 3).
struct BearingPoints {
  const double* xyz = nullptr;

  Vec3<double> bearing(int i) const { return {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}; }
  double squared_error(const Vec3<double>& c, int i) const {
    const double len = norm(c);
    if (!(len > 0)) return std::numeric_limits<double>::infinity();
    const Vec3<double> d = (1.0 / len) * c - bearing(i);
    return dot(d, d);
  }
  double squared_threshold(double radians) const {
    const double chord = 2 * std::sin(std::min(radians, 3.14159265358979) / 2);
    return chord * chord;
  }
  bool linearized(const Vec3<double>& c, int i, double r[3], double drdc[3][3], int& m) const {
    const double len = norm(c);
    if (!(len > 0)) return false;
    const Vec3<double> n = (1.0 / len) * c, b = bearing(i);
    m = 3;
    for (int k = 0; k < 3; ++k) {
      r[k] = n[k] - b[k];
      for (int j = 0; j < 3; ++j) drdc[k][j] = ((k == j ? 1.0 : 0.0) - n[k] * n[j]) / len;
    }
    return true;
  }
};

// Pixels of a camera (row-major n x 2) with their unit bearings (n of them, from
// Camera::bearing; only rows it could undistort belong here), and optionally the Jacobians
// of the projection at the bearings (camera_tangents) for screening hypotheses.
struct CameraPoints {
  const Camera* camera = nullptr;
  const double* pixels = nullptr;
  const Vec3<double>* bearings = nullptr;
  const double* tangents = nullptr;  // n x 6: camera_tangents' first-order models (or null)

  Vec3<double> bearing(int i) const { return bearings[i]; }
  double squared_error(const Vec3<double>& c, int i) const {
    double px[2];
    if (!camera->projected(c, px, nullptr)) return std::numeric_limits<double>::infinity();
    const double ex = px[0] - pixels[2 * i], ey = px[1] - pixels[2 * i + 1];
    return ex * ex + ey * ey;
  }
  double squared_threshold(double pixels_) const { return pixels_ * pixels_; }
  bool linearized(const Vec3<double>& c, int i, double r[3], double drdc[3][3], int& m) const {
    double px[2], J[2][3];
    if (!camera->projected(c, px, J)) return false;
    m = 2;
    r[0] = px[0] - pixels[2 * i];
    r[1] = px[1] - pixels[2 * i + 1];
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 3; ++b) drdc[a][b] = J[a][b];
    return true;
  }
};

// The first-order models of n bearings' projections, for CameraPoints::tangents (n x 6): for
// the fisheye the Jacobian d pixel / d c at c = bearing (2 x 3, row-major); for the other
// models the Jacobian A of the pixel with respect to the bearing's undistorted normalised
// point (x, y) (2 x 2, row-major), then A (x, y). NaN where the camera does not image a bearing (its
// screening error is then never small).
inline std::vector<double> camera_tangents(const Camera& camera, const Vec3<double>* bearings, int n) {
  std::vector<double> out(static_cast<std::size_t>(6) * std::size_t(std::max(n, 0)));
  const bool fisheye = camera.model == CameraModelId::opencv_fisheye;
  for (int i = 0; i < n; ++i) {
    double px[2], J[2][3], *o = out.data() + 6 * i;
    const Vec3<double>& b = bearings[i];
    const bool ok = camera.projected(b, px, J);
    if (!ok) {
      for (int k = 0; k < 6; ++k) o[k] = std::numeric_limits<double>::quiet_NaN();
    } else if (fisheye) {
      for (int k = 0; k < 6; ++k) o[k] = J[k / 3][k % 3];
    } else {
      // A = d pixel / d(x, y) = z J[:, 0:2] at c = b, stored as A and A (x_b, y_b).
      const double x = b.x / b.z, y = b.y / b.z;
      o[0] = J[0][0] * b.z, o[1] = J[0][1] * b.z, o[2] = J[1][0] * b.z, o[3] = J[1][1] * b.z;
      o[4] = o[0] * x + o[1] * y, o[5] = o[2] * x + o[3] * y;
    }
  }
  return out;
}

// The screening model of CameraPoints: the reprojection error to first order about each
// observation's bearing b, whose pixel is the observed one. For the fisheye r = J c / (b . c)
// with J = d pixel / d c at b (J b = 0: the projection depends on the direction alone) and
// dr/dc = (J - r b^T) / (b . c); for the other models r = A ((c_x, c_y) / c_z - (x, y)) with
// (x, y) b's undistorted normalised point and A the pixel's Jacobian there: as cheap as
// ImagePoints. Against the exact error it differs by second-order terms, a small fraction of
// a pixel at a few pixels of error; estimate_absolute_pose runs the hypothesis loop
// (scoring and local optimisation) on it and the final refinement, the inliers and the
// covariance on the exact model.
struct TangentCameraPoints {
  const Vec3<double>* bearings = nullptr;
  const double* tangents = nullptr;  // camera_tangents' n x 6, never null
  bool fisheye = false;

  Vec3<double> bearing(int i) const { return bearings[i]; }
  double squared_threshold(double pixels_) const { return pixels_ * pixels_; }
  double squared_error(const Vec3<double>& c, int i) const {
    const double* T = tangents + 6 * i;
    if (!fisheye) {
      if (!(c.z > 0)) return std::numeric_limits<double>::infinity();
      const double iz = 1 / c.z, x = c.x * iz, y = c.y * iz;
      const double ex = T[0] * x + T[1] * y - T[4], ey = T[2] * x + T[3] * y - T[5];
      return ex * ex + ey * ey;
    }
    const double d = dot(bearings[i], c);
    if (!(d > 0)) return std::numeric_limits<double>::infinity();
    const double ex = T[0] * c.x + T[1] * c.y + T[2] * c.z, ey = T[3] * c.x + T[4] * c.y + T[5] * c.z;
    return (ex * ex + ey * ey) / (d * d);
  }
  bool linearized(const Vec3<double>& c, int i, double r[3], double drdc[3][3], int& m) const {
    const double* T = tangents + 6 * i;
    m = 2;
    if (!fisheye) {
      if (!(c.z > 0)) return false;
      const double iz = 1 / c.z, x = c.x * iz, y = c.y * iz;
      for (int a = 0; a < 2; ++a) {
        const double p = T[2 * a], q = T[2 * a + 1];
        r[a] = p * x + q * y - T[4 + a];
        drdc[a][0] = p * iz, drdc[a][1] = q * iz, drdc[a][2] = -(p * x + q * y) * iz;
      }
      return true;
    }
    const Vec3<double> b = bearings[i];
    const double d = dot(b, c);
    if (!(d > 0)) return false;
    for (int a = 0; a < 2; ++a) {
      r[a] = (T[3 * a] * c.x + T[3 * a + 1] * c.y + T[3 * a + 2] * c.z) / d;
      for (int k = 0; k < 3; ++k) drdc[a][k] = (T[3 * a + k] - r[a] * b[k]) / d;
    }
    return true;
  }
};

// The model of the hypothesis loop over n observations: the observations' own, or for
// CameraPoints the first-order one above (its tangents computed into `storage` when obs has
// none).
template <class Obs>
const Obs& screening_model(const Obs& obs, int, std::vector<double>&) {
  return obs;
}
inline TangentCameraPoints screening_model(const CameraPoints& obs, int n, std::vector<double>& storage) {
  if (!obs.tangents) storage = camera_tangents(*obs.camera, obs.bearings, n);
  return TangentCameraPoints{obs.bearings, obs.tangents ? obs.tangents : storage.data(),
                             obs.camera->model == CameraModelId::opencv_fisheye};
}

namespace detail {

// exp([w]x) by Rodrigues' formula (a rotation for any w).
inline Mat3<double> rotation_exp(const Vec3<double>& w) {
  const double th2 = dot(w, w), th = std::sqrt(th2);
  const double s = th < 1e-8 ? 1 - th2 / 6 : std::sin(th) / th;
  const double c = th < 1e-8 ? 0.5 - th2 / 24 : (1 - std::cos(th)) / th2;
  Mat3<double> R = Mat3<double>::identity();
  const double K[3][3] = {{0, -w.z, w.y}, {w.z, 0, -w.x}, {-w.y, w.x, 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double kk = 0;
      for (int m = 0; m < 3; ++m) kk += K[i][m] * K[m][j];
      R.m[i][j] += s * K[i][j] + c * kk;
    }
  return R;
}

// Solve the symmetric positive definite 6x6 system A x = b (Cholesky); false if A is not
// numerically positive definite.
inline bool solved_spd6(double A[6][6], double b[6], double x[6]) {
  double L[6][6] = {};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      double s = A[i][j];
      for (int k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
      if (i == j) {
        if (!(s > 0)) return false;
        L[i][i] = std::sqrt(s);
      } else {
        L[i][j] = s / L[j][j];
      }
    }
  }
  double y[6];
  for (int i = 0; i < 6; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= L[i][k] * y[k];
    y[i] = s / L[i][i];
  }
  for (int i = 5; i >= 0; --i) {
    double s = y[i];
    for (int k = i + 1; k < 6; ++k) s -= L[k][i] * x[k];
    x[i] = s / L[i][i];
  }
  return true;
}

// rho(s) for a squared residual s, and the IRLS weight rho'(s) (scale tau, tau2 = tau^2).
inline double robust_cost(Loss loss, double s, double tau2) {
  switch (loss) {
    case Loss::squared: return s;
    case Loss::huber: return s <= tau2 ? s : 2 * std::sqrt(s * tau2) - tau2;
    case Loss::cauchy: return tau2 * std::log1p(s / tau2);
    case Loss::truncated: return std::min(s, tau2);
  }
  return s;
}
inline double robust_weight(Loss loss, double s, double tau2) {
  switch (loss) {
    case Loss::squared: return 1;
    case Loss::huber: return s <= tau2 ? 1 : std::sqrt(tau2 / s);
    case Loss::cauchy: return 1 / (1 + s / tau2);
    case Loss::truncated: return s < tau2 ? 1 : 0;
  }
  return 1;
}

template <class Obs>
double total_cost(const Obs& obs, const Vec3<double>* X, const int* idx, int m, const Pose<double>& pose, Loss loss,
                  double tau2) {
  double cost = 0;
  for (int k = 0; k < m; ++k) {
    const double s = obs.squared_error(pose.cam_from_world(X[idx[k]]), idx[k]);
    cost += std::isfinite(s) ? robust_cost(loss, s, tau2) : robust_cost(loss, 1e6 * tau2, tau2);
  }
  return cost;
}

}  // namespace detail

// The log of a rotation: the rotation vector w with exp([w]x) = R (OpenCV's rvec, |w| <= pi).
inline Vec3<double> rotation_log(const Mat3<double>& R) {
  const double tr = R.m[0][0] + R.m[1][1] + R.m[2][2];
  const double cth = std::max(-1.0, std::min(1.0, (tr - 1) / 2));
  const Vec3<double> v{R.m[2][1] - R.m[1][2], R.m[0][2] - R.m[2][0], R.m[1][0] - R.m[0][1]};  // 2 sin(th) axis
  const double sth = norm(v) / 2, th = std::atan2(sth, cth);
  if (cth > -0.9) return (th < 1e-8 ? 0.5 + th * th / 12 : th / (2 * sth)) * v;
  // Near pi the antisymmetric part vanishes: the axis is the largest column of R + I.
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (R.m[i][i] > R.m[k][k]) k = i;
  Vec3<double> axis{R.m[0][k], R.m[1][k], R.m[2][k]};
  axis[k] += 1;
  axis = normalized(axis);
  if (dot(axis, v) < 0) axis = -1.0 * axis;
  return th * axis;
}

// The unit quaternion (w, x, y, z) of a rotation, w >= 0.
inline std::array<double, 4> quaternion_wxyz(const Mat3<double>& R) {
  const Vec3<double> w = rotation_log(R);
  const double th = norm(w), s = th > 0 ? std::sin(th / 2) / th : 0.5;
  std::array<double, 4> q{{std::cos(th / 2), s * w.x, s * w.y, s * w.z}};
  if (q[0] < 0)
    for (double& c : q) c = -c;
  return q;
}


// Levenberg–Marquardt on  sum_k rho(e_k^2)  over the correspondences idx[0..m), from
// `pose`: the 6 parameters of R <- exp([w]x) R, t <- t + dt, the Jacobian of the camera
// point c = R X + t being [-[R X]x | I]; iteratively reweighted (rho' as weights), a step
// kept only if it lowers the cost. Returns the refined pose (R a rotation); `pose` itself
// when m < 3 or nothing improves it. Points are used as given (scale them to unit size for
// conditioning; estimate_absolute_pose does).
template <class Obs>
Pose<double> refined_pose(const Obs& obs, const Vec3<double>* X, const int* idx, int m, Pose<double> pose, Loss loss,
                          double tau2, int iterations) {
  if (m < 3) return pose;
  double cost = detail::total_cost(obs, X, idx, m, pose, loss, tau2);
  double lambda = 1e-4;
  for (int it = 0; it < iterations; ++it) {
    double H[6][6] = {}, g[6] = {};
    for (int k = 0; k < m; ++k) {
      const Vec3<double> RX = pose.R * X[idx[k]];
      const Vec3<double> c = RX + pose.t;
      double r[3], D[3][3];
      int dim = 0;
      if (!obs.linearized(c, idx[k], r, D, dim)) continue;
      double s = 0;
      for (int a = 0; a < dim; ++a) s += r[a] * r[a];
      const double w = detail::robust_weight(loss, s, tau2);
      // dc/d(w, dt) = [-[RX]x | I]
      const double Jc[3][6] = {{0, RX.z, -RX.y, 1, 0, 0}, {-RX.z, 0, RX.x, 0, 1, 0}, {RX.y, -RX.x, 0, 0, 0, 1}};
      double J[3][6];
      for (int a = 0; a < dim; ++a)
        for (int j = 0; j < 6; ++j) J[a][j] = D[a][0] * Jc[0][j] + D[a][1] * Jc[1][j] + D[a][2] * Jc[2][j];
      for (int a = 0; a < dim; ++a)
        for (int i = 0; i < 6; ++i) {
          g[i] += w * J[a][i] * r[a];
          for (int j = 0; j <= i; ++j) H[i][j] += w * J[a][i] * J[a][j];
        }
    }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < i; ++j) H[j][i] = H[i][j];
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      double A[6][6], b[6], d[6];
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) A[i][j] = H[i][j];
        A[i][i] += lambda * std::max(H[i][i], 1e-12);
        b[i] = -g[i];
      }
      if (!detail::solved_spd6(A, b, d)) {
        lambda *= 10;
        continue;
      }
      Pose<double> next;
      next.R = detail::rotation_exp({d[0], d[1], d[2]}) * pose.R;
      next.t = pose.t + Vec3<double>{d[3], d[4], d[5]};
      const double c2 = detail::total_cost(obs, X, idx, m, next, loss, tau2);
      if (c2 < cost) {
        const double gain = cost - c2;
        pose = next;
        cost = c2;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        double step = 0;
        for (double v : d) step = std::max(step, std::fabs(v));
        // Converged: the cost no longer moves, or the step is below 1e-10 (radians, and units
        // of the points' spread when they are normalised as estimate_absolute_pose does):
        // Gauss–Newton's next step would be of the order of its square, below rounding.
        if (gain <= 1e-15 * (cost + 1e-300) || step <= 1e-10) it = iterations;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  pose.R = orthonormalized(pose.R);
  return pose;
}

}  // namespace p3p
