// p3p/ransac.hpp — absolute pose from N >= 3 correspondences with outliers: LO-RANSAC around
// the complete P3P solver, and robust Levenberg–Marquardt refinement of a pose.
//
// Contract.
//   RansacResult p3p::estimate_absolute_pose(n, observations, points_in_world, options)
// returns the pose (cam_from_world: lambda_i x_i = R X_i + t, lambda_i > 0) best supported
// by the n correspondences, its inliers (error below options.threshold), the number of
// iterations and the MSAC score  sum_i min(e_i^2, threshold^2). `observations` is one of
//   ImagePoints   — undistorted normalised image coordinates (u, v) with the focal lengths
//                   (fx, fy): e_i is the reprojection error in pixels, points behind the
//                   camera are outliers;
//   BearingPoints — unit bearings: e_i is the chord |R X_i + t|^-1 (R X_i + t) - x_i, the
//                   threshold an angle in radians (compared as its chord 2 sin(angle/2)).
// `found` is false (and the pose the identity) when no model has options.min_inliers
// inliers: with all outliers the answer is "no model", never a made-up pose. The result is
// a function of the input and options.seed alone (a fixed pseudo-random sequence, no
// global state), and the returned R is a rotation (re-orthonormalised after refinement).
//
// Method (Chum, Matas & Kittler 2003, "Locally optimized RANSAC", with MSAC scoring of
// Torr & Zisserman 2000). Each iteration draws three distinct correspondences; their
// instance is solved by p3p::solve_checked (every pose of the sample; a sample whose points
// coincide or are collinear, or whose bearings are parallel, is rejected by its status)
// and every pose is scored on all n correspondences. A pose that beats every earlier
// sample's pose is locally optimised (the policy of RansacLib and PoseLib): its MSAC score
// (the truncated loss over all points) minimised by Gauss–Newton with Levenberg damping
// over the 6 pose parameters, R <- exp([w]x) R, t <- t + dt; it becomes the model if it
// then beats the best model. The iteration
// count adapts: it stops after  trials_factor * log(1 - success_probability) / log(1 - w^3)
// iterations (w the best inlier ratio), within [min_iterations, max_iterations]. Finally the best
// model's MSAC score is minimised again, then it is refined on its inliers with the chosen
// loss (Huber or Cauchy with scale threshold), the inliers re-selected and the refinement
// repeated until they settle (at most 4 rounds); its inliers and score are those of the
// final pose. World points are centred and scaled to unit RMS radius before any
// of this and the pose mapped back at the end, so the result is the same at any scale.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "p3p/pose.hpp"
#include "p3p/random.hpp"
#include "p3p/solve.hpp"

namespace p3p {

// squared: least squares; huber, cauchy: the robust losses with scale tau; truncated:
// min(e^2, tau^2), the MSAC score itself (points beyond tau carry no weight).
enum class Loss : std::uint8_t { squared = 0, huber = 1, cauchy = 2, truncated = 3 };

// RansacOptions::min_inliers when left 0, for n correspondences: 5 below 50, else the
// larger of 6 and n/20 rounded up. Two or three points beyond the sample agreeing by chance
// with a wrong pose is rare at these sizes, so all-outlier data gives "no model" (p3p's
// Python API has the same default: it passes 0).
inline int default_min_inliers(int n) { return n < 50 ? 5 : std::max(6, (n + 19) / 20); }

struct RansacOptions {
  double threshold = 0;        // pixels (ImagePoints) or radians (BearingPoints); > 0
  int max_iterations = 10000;
  int min_iterations = 50;
  double success_probability = 0.9999;
  std::uint64_t seed = 0;
  bool refine = true;          // local optimisation and the final robust refinement
  Loss loss = Loss::cauchy;    // the final refinement's loss, with scale `threshold`
  int min_inliers = 0;         // fewer inliers than this: no model; 0: default_min_inliers(n)
  // The stopping rule's count is multiplied by this: with noise, a sample of inliers
  // leads to the best model only sometimes (PoseLib multiplies by 3 too).
  double trials_factor = 3;
};

struct RansacResult {
  bool found = false;
  Pose<double> cam_from_world;
  std::vector<std::uint8_t> inliers;  // n entries, 1 for an inlier of the returned pose
  int num_inliers = 0;
  int iterations = 0;
  double score = 0;
  std::array<int, 3> sample{{-1, -1, -1}};  // the minimal sample of the winning model
};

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
        if (gain <= 1e-15 * (cost + 1e-300)) it = iterations;  // converged
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  pose.R = orthonormalized(pose.R);
  return pose;
}

namespace detail {

struct Scored {
  double score = std::numeric_limits<double>::infinity();
  int inliers = 0;
};

// MSAC score and inlier count of a pose. Scoring stops early (the result then exceeds
// both bounds) once the running score is above `bound` and more than `max_outliers`
// points are outliers: such a pose beats neither the best score nor the best count.
template <class Obs>
Scored scored(const Obs& obs, const Vec3<double>* X, int n, const Pose<double>& pose, double tau2,
              double bound = std::numeric_limits<double>::infinity(), int max_outliers = -1) {
  Scored s;
  s.score = 0;
  int outliers = 0;
  for (int i = 0; i < n; ++i) {
    const double e = obs.squared_error(pose.cam_from_world(X[i]), i);
    if (e < tau2) {
      s.score += e;
      ++s.inliers;
    } else {
      s.score += tau2;
      ++outliers;
      if (s.score > bound && outliers > max_outliers) return s;
    }
  }
  return s;
}

template <class Obs>
void collect_inliers(const Obs& obs, const Vec3<double>* X, int n, const Pose<double>& pose, double tau2,
                     std::vector<int>& out) {
  out.clear();
  for (int i = 0; i < n; ++i)
    if (obs.squared_error(pose.cam_from_world(X[i]), i) < tau2) out.push_back(i);
}

inline int iterations_needed(int inliers, int n, double success_probability, double factor, int max_iterations) {
  const double w = double(inliers) / double(n), w3 = w * w * w;
  if (w3 >= 1) return 0;
  if (w3 <= 0) return max_iterations;
  const double k = factor * std::log(1 - success_probability) / std::log1p(-w3);
  return k >= double(max_iterations) ? max_iterations : int(std::ceil(k));
}

}  // namespace detail

// points_in_world: n world points (row-major n x 3). Preconditions: n >= 3, finite input,
// options.threshold > 0 (the Python layer checks and filters).
template <class Obs>
RansacResult estimate_absolute_pose(int n, const Obs& obs, const double* points_in_world, const RansacOptions& options) {
  RansacResult out;
  out.inliers.assign(std::size_t(std::max(n, 0)), 0);
  if (n < 3 || !(options.threshold > 0)) return out;
  // Centre and scale the world points (the pose maps back exactly: t = s t' - R centre).
  Vec3<double> centre{};
  for (int i = 0; i < n; ++i) centre = centre + Vec3<double>{points_in_world[3 * i], points_in_world[3 * i + 1], points_in_world[3 * i + 2]};
  centre = (1.0 / n) * centre;
  double spread = 0;
  std::vector<Vec3<double>> X(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    X[i] = Vec3<double>{points_in_world[3 * i], points_in_world[3 * i + 1], points_in_world[3 * i + 2]} - centre;
    spread = std::max(spread, max_abs3(X[i]));
  }
  const double scale = spread > 0 ? spread : 1.0;
  for (auto& x : X) x = (1.0 / scale) * x;

  const double tau2 = obs.squared_threshold(options.threshold);
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[i] = i;
  SplitMix64 rng{options.seed};
  Pose<double> best;
  detail::Scored best_score;
  std::vector<int> inl;
  double best_minimal = std::numeric_limits<double>::infinity();  // best score of a sample's pose
  int best_minimal_inliers = 0;                                    // and its best inlier count
  int needed = options.max_iterations;
  int it = 0;
  for (; it < options.max_iterations && (it < options.min_iterations || it < needed); ++it) {
    int s[3];
    s[0] = rng.below(n);
    do s[1] = rng.below(n); while (s[1] == s[0]);
    do s[2] = rng.below(n); while (s[2] == s[0] || s[2] == s[1]);
    const std::array<Vec3<double>, 3> b = {obs.bearing(s[0]), obs.bearing(s[1]), obs.bearing(s[2])};
    const std::array<Vec3<double>, 3> P = {X[s[0]], X[s[1]], X[s[2]]};
    std::array<Pose<double>, 4> poses;
    const Solutions sol = solve_checked(b, P, poses);
    for (int k = 0; k < sol.count; ++k) {
      // A pose is optimised when it beats the best *unoptimised* pose so far (score or
      // inlier count), not only the best model: a sample of inliers whose noisy pose scores
      // below the optimised best may still lead, once optimised, to a better model.
      const bool refine = options.refine;
      detail::Scored sc = refine ? detail::scored(obs, X.data(), n, poses[k], tau2, best_minimal, n - best_minimal_inliers)
                                 : detail::scored(obs, X.data(), n, poses[k], tau2, best_score.score);
      if (refine ? !(sc.score < best_minimal || sc.inliers > best_minimal_inliers) : !(sc.score < best_score.score)) continue;
      Pose<double> model = poses[k];
      if (refine) {
        best_minimal = std::min(best_minimal, sc.score);
        best_minimal_inliers = std::max(best_minimal_inliers, sc.inliers);
        // Local optimisation: the MSAC score itself (the truncated loss over all points,
        // so points may join or leave) minimised from the sample's pose.
        const Pose<double> lo = refined_pose(obs, X.data(), all.data(), n, model, Loss::truncated, tau2, 25);
        const detail::Scored lsc = detail::scored(obs, X.data(), n, lo, tau2);
        if (lsc.score < sc.score) model = lo, sc = lsc;
        if (!(sc.score < best_score.score)) continue;
      }
      best = model;
      best_score = sc;
      out.sample = {{s[0], s[1], s[2]}};
      needed = detail::iterations_needed(sc.inliers, n, options.success_probability, options.trials_factor, options.max_iterations);
    }
  }
  out.iterations = it;
  if (best_score.inliers < std::max(options.min_inliers > 0 ? options.min_inliers : default_min_inliers(n), 3)) {
    out.sample = {{-1, -1, -1}};
    return out;
  }
  if (options.refine) {
    // The MSAC score minimised once more, then the chosen loss on the inliers, the inliers
    // re-selected and refined again until they settle (at most 4 rounds). Kept whatever its
    // MSAC score: each refinement lowers its own cost.
    best = refined_pose(obs, X.data(), all.data(), n, best, Loss::truncated, tau2, 25);
    std::vector<int> previous;
    detail::collect_inliers(obs, X.data(), n, best, tau2, inl);
    for (int round = 0; round < 4 && inl != previous && int(inl.size()) >= 3; ++round) {
      best = refined_pose(obs, X.data(), inl.data(), int(inl.size()), best, options.loss, tau2, 100);
      previous.swap(inl);
      detail::collect_inliers(obs, X.data(), n, best, tau2, inl);
    }
    best_score = detail::scored(obs, X.data(), n, best, tau2);
  }
  out.found = true;
  out.score = best_score.score;
  out.num_inliers = best_score.inliers;
  for (int i = 0; i < n; ++i) out.inliers[i] = obs.squared_error(best.cam_from_world(X[i]), i) < tau2 ? 1 : 0;
  // Back to the given world frame: R (s X' + centre) + t = s (R X' + t') with t = s t' - R centre.
  out.cam_from_world.R = best.R;
  out.cam_from_world.t = scale * best.t - best.R * centre;
  return out;
}

}  // namespace p3p
