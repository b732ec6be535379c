// p3p/covariance.hpp — the covariance of a refined absolute pose.
//
// Contract. For a pose (cam_from_world, lambda x = R X + t) refined on m correspondences
// idx[0..m) of an observation model (p3p/refine.hpp), pose_covariance returns the 6x6
// covariance of (w, dt), the left perturbation in the camera frame:
//     R_true ~ exp([w]x) R,   t_true ~ t + dt,
// rows and columns in the order w_x w_y w_z dt_x dt_y dt_z. It is the Gauss–Newton
// approximation at the pose: Sigma = sigma^2 (J^T J)^-1, J the stacked Jacobians of the
// residuals with respect to (w, dt) (dc/d(w, dt) = [-[R X]x | I]). Each observation is taken
// to carry independent isotropic noise of standard deviation sigma in the residual's units
// (pixels; radians for bearings); sigma <= 0 estimates it from the residuals at the pose,
// sigma^2 = sum |r_k|^2 / (2m - 6) (two degrees of freedom per residual, six taken by the
// pose). Valid where the pose is the least-squares optimum on these correspondences and the
// noise is small against the threshold; false (cov untouched) for m < 4, a point without an
// image, or J^T J not numerically positive definite (a degenerate configuration).
//
// covariance_moved maps a covariance computed in a centred, scaled world frame
// X' = (X - centre) / scale (where t' = (t + R centre) / scale) back to the given frame:
// w is the same, dt = scale dt' + [R centre]x w.
//
// Header-only, C++17, standard library only.
#pragma once

#include <array>

#include "p3p/refine.hpp"

namespace p3p {

template <class Obs>
bool pose_covariance(const Obs& obs, const Vec3<double>* X, const int* idx, int m, const Pose<double>& pose, double sigma,
                     std::array<double, 36>& cov, double& sigma_used) {
  if (m < 4) return false;
  double H[6][6] = {}, sum_r2 = 0;
  for (int k = 0; k < m; ++k) {
    const Vec3<double> RX = pose.R * X[idx[k]];
    double r[3], D[3][3];
    int dim = 0;
    if (!obs.linearized(RX + pose.t, idx[k], r, D, dim)) return false;
    const double Jc[3][6] = {{0, RX.z, -RX.y, 1, 0, 0}, {-RX.z, 0, RX.x, 0, 1, 0}, {RX.y, -RX.x, 0, 0, 0, 1}};
    for (int a = 0; a < dim; ++a) {
      double J[6];
      for (int j = 0; j < 6; ++j) J[j] = D[a][0] * Jc[0][j] + D[a][1] * Jc[1][j] + D[a][2] * Jc[2][j];
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) H[i][j] += J[i] * J[j];
      sum_r2 += r[a] * r[a];
    }
  }
  const double s2 = sigma > 0 ? sigma * sigma : sum_r2 / double(2 * m - 6);
  // Columns of H^-1 one unit vector at a time (solved_spd6 keeps H).
  std::array<double, 36> inv{};
  for (int j = 0; j < 6; ++j) {
    double A[6][6], e[6] = {}, x[6];
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) A[a][b] = H[a][b];
    e[j] = 1;
    if (!detail::solved_spd6(A, e, x)) return false;
    for (int i = 0; i < 6; ++i) inv[6 * i + j] = s2 * x[i];
  }
  cov = inv;
  sigma_used = std::sqrt(s2);
  return true;
}

// The covariance of the centred, scaled frame in the given frame (the contract above).
inline std::array<double, 36> covariance_moved(const std::array<double, 36>& cov, const Mat3<double>& R,
                                               const Vec3<double>& centre, double scale) {
  const Vec3<double> v = R * centre;
  double A[6][6] = {};
  for (int i = 0; i < 3; ++i) A[i][i] = 1, A[3 + i][3 + i] = scale;
  const double V[3][3] = {{0, -v.z, v.y}, {v.z, 0, -v.x}, {-v.y, v.x, 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A[3 + i][j] = V[i][j];
  std::array<double, 36> out{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double s = 0;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) s += A[i][a] * cov[6 * a + b] * A[j][b];
      out[6 * i + j] = s;
    }
  return out;
}

}  // namespace p3p
