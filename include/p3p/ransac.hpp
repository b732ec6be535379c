// p3p/ransac.hpp — absolute pose from N >= 3 correspondences with outliers: LO-RANSAC around
// the complete P3P solver. The observation models, the losses and the Levenberg–Marquardt
// refinement are p3p/refine.hpp's; the covariance is p3p/covariance.hpp's.
//
// Contract.
//   RansacResult p3p::estimate_absolute_pose(n, observations, points_in_world, options)
// returns the pose (cam_from_world: lambda_i x_i = R X_i + t, lambda_i > 0) best supported
// by the n correspondences, its inliers (error below options.threshold), the number of
// iterations and refinements, the inlier ratio, the MSAC score  sum_i min(e_i^2, threshold^2)
// and, after refinement, the 6x6 covariance of (w, dt), R_true ~ exp([w]x) R, t_true ~ t + dt.
// `observations` is an observation model of p3p/refine.hpp: ImagePoints (the threshold in
// pixels of the undistorted image), CameraPoints (pixels of a COLMAP camera, the threshold
// in its own pixels) or BearingPoints (the threshold an angle in radians). `found` is false
// (and the pose the identity) when no model has options.min_inliers inliers: with all
// outliers the answer is "no model", never a made-up pose. The result is a function of the
// input and options alone (a fixed pseudo-random sequence from options.seed, no global
// state, no clock: callers time the call), and the returned R is a rotation
// (re-orthonormalised after refinement). The accessors quaternion(), camera_centre(),
// rvec() and inlier_indices() are the pose and inliers in the forms users reach for.
//
// Method (Chum, Matas & Kittler 2003, "Locally optimized RANSAC", with MSAC scoring of
// Torr & Zisserman 2000). Each iteration draws three distinct correspondences; their
// instance is solved by p3p::solve_checked (every pose of the sample; a sample whose points
// coincide or are collinear, or whose bearings are parallel, is rejected by its status)
// and every pose is scored on all n correspondences. A pose that beats every earlier
// sample's pose is locally optimised (the policy of RansacLib and PoseLib): its MSAC score
// (the truncated loss over all points) minimised by Gauss–Newton with Levenberg damping
// over the 6 pose parameters, R <- exp([w]x) R, t <- t + dt; it becomes the model if it
// then beats the best model. options.initial_pose, when given, is offered first as a
// sample's pose would be (so it seeds the sampling; with max_iterations = 0 it is refined
// only). The iteration count adapts: it stops after  trials_factor * log(1 -
// success_probability) / log(1 - w^3) iterations (w the best inlier ratio), within
// [min_iterations, max_iterations]. This loop runs on the screening model
// (p3p/refine.hpp's screening_model: a camera's reprojection error to first order, the
// other models as they are). Finally the best model's MSAC score is minimised again on the
// observations' own model, then it is refined on its inliers with the chosen loss (Huber or
// Cauchy with scale threshold), the inliers re-selected and the refinement repeated until
// they settle (at most 4 rounds); its inliers, score and covariance are those of the final
// pose. World points are centred and scaled to unit size before any of this and the pose
// (and covariance) mapped back at the end, so the result is the same at any scale.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "p3p/covariance.hpp"
#include "p3p/pose.hpp"
#include "p3p/random.hpp"
#include "p3p/refine.hpp"
#include "p3p/solve.hpp"

namespace p3p {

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
  // A pose to start from (cam_from_world, in the given world frame): it is scored and
  // locally optimised before the first sample, as if a sample had given it, so it seeds the
  // sampling (the stopping rule starts from its inlier ratio; min_iterations still hold).
  // With max_iterations = 0 nothing is sampled: the initial pose is refined only.
  bool has_initial_pose = false;
  Pose<double> initial_pose;
  // The noise's standard deviation for the covariance (pixels, or radians for bearings);
  // <= 0: estimated from the final inliers' residuals (p3p/covariance.hpp).
  double sigma = 0;
};

struct RansacResult {
  bool found = false;
  Pose<double> cam_from_world;
  std::vector<std::uint8_t> inliers;  // n entries, 1 for an inlier of the returned pose
  int num_inliers = 0;
  int iterations = 0;                 // minimal samples drawn
  int refinements = 0;                // Levenberg–Marquardt runs (local optimisations, final)
  double inlier_ratio = 0;            // num_inliers / n
  double score = 0;
  std::array<int, 3> sample{{-1, -1, -1}};  // the minimal sample of the winning model; -1: the initial pose
  // The 6x6 covariance (row-major) of (w, dt), R_true ~ exp([w]x) R, t_true ~ t + dt
  // (p3p/covariance.hpp), on the final inliers; has_covariance false where it is not
  // defined (no model, refine off, fewer than 4 inliers, a degenerate configuration).
  bool has_covariance = false;
  std::array<double, 36> covariance{};
  double sigma = 0;                   // the noise level it was computed with

  std::array<double, 4> quaternion() const { return quaternion_wxyz(cam_from_world.R); }  // w, x, y, z
  Vec3<double> camera_centre() const { return cam_from_world.camera_center_in_world(); }
  Vec3<double> rvec() const { return rotation_log(cam_from_world.R); }  // OpenCV's rotation vector
  std::vector<int> inlier_indices() const {
    std::vector<int> out;
    for (std::size_t i = 0; i < inliers.size(); ++i)
      if (inliers[i]) out.push_back(int(i));
    return out;
  }
};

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
  // Without branches on the inlier test (inliers and outliers interleave at random, and a
  // mispredicted branch costs more than the error itself); the early exit is tested once
  // per block of 16 points.
  for (int start = 0; start < n; start += 16) {
    const int end = std::min(n, start + 16);
    for (int i = start; i < end; ++i) {
      const double e = obs.squared_error(pose.cam_from_world(X[i]), i);
      const bool inlier = e < tau2;
      s.score += inlier ? e : tau2;
      s.inliers += inlier;
    }
    if (s.score > bound && end - s.inliers > max_outliers) return s;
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

// The world points centred and scaled to unit size (max |X - centre| = 1): the LM steps
// are better conditioned and the result is the same at any scale.
struct NormalizedPoints {
  std::vector<Vec3<double>> X;
  Vec3<double> centre{};
  double scale = 1;

  NormalizedPoints(int n, const double* p) : X(static_cast<std::size_t>(n)) {
    for (int i = 0; i < n; ++i) centre = centre + Vec3<double>{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    centre = (1.0 / n) * centre;
    double spread = 0;
    for (int i = 0; i < n; ++i) {
      X[i] = Vec3<double>{p[3 * i], p[3 * i + 1], p[3 * i + 2]} - centre;
      spread = std::max(spread, max_abs3(X[i]));
    }
    scale = spread > 0 ? spread : 1.0;
    for (auto& x : X) x = (1.0 / scale) * x;
  }
  // A pose of the given frame in this one, and back: R (s X' + centre) + t = s (R X' + t').
  Pose<double> inside(const Pose<double>& p) const { return {p.R, (1.0 / scale) * (p.t + p.R * centre)}; }
  Pose<double> outside(const Pose<double>& p) const { return {p.R, scale * p.t - p.R * centre}; }
};

// The hypothesis loop's state: the best model and the best unoptimised pose so far.
struct Search {
  Pose<double> best;
  Scored best_score;
  double best_minimal = std::numeric_limits<double>::infinity();  // best score of a sample's pose
  int best_minimal_inliers = 0;                                    // and its best inlier count
  int needed = 0;
  int refinements = 0;
  std::array<int, 3> sample{{-1, -1, -1}};

  // Offer a pose (from sample s, or the initial pose): it becomes the model if it, or its
  // local optimisation, beats the best model (the policy in the header comment).
  template <class Obs>
  void offer(const Obs& obs, const std::vector<Vec3<double>>& X, const std::vector<int>& all, const Pose<double>& pose,
             double tau2, const RansacOptions& options, const std::array<int, 3>& s) {
    const int n = int(X.size());
    // A pose is optimised when it beats the best *unoptimised* pose so far (score or inlier
    // count), not only the best model: a sample of inliers whose noisy pose scores below the
    // optimised best may still lead, once optimised, to a better model.
    const bool refine = options.refine;
    Scored sc = refine ? scored(obs, X.data(), n, pose, tau2, best_minimal, n - best_minimal_inliers)
                       : scored(obs, X.data(), n, pose, tau2, best_score.score);
    if (refine ? !(sc.score < best_minimal || sc.inliers > best_minimal_inliers) : !(sc.score < best_score.score)) return;
    Pose<double> model = pose;
    if (refine) {
      best_minimal = std::min(best_minimal, sc.score);
      best_minimal_inliers = std::max(best_minimal_inliers, sc.inliers);
      // Local optimisation: the MSAC score itself (the truncated loss over all points, so
      // points may join or leave) minimised from the sample's pose.
      const Pose<double> lo = refined_pose(obs, X.data(), all.data(), n, model, Loss::truncated, tau2, 25);
      ++refinements;
      const Scored lsc = scored(obs, X.data(), n, lo, tau2);
      if (lsc.score < sc.score) model = lo, sc = lsc;
      if (!(sc.score < best_score.score)) return;
    }
    best = model;
    best_score = sc;
    sample = s;
    needed = iterations_needed(sc.inliers, n, options.success_probability, options.trials_factor, options.max_iterations);
  }
};

}  // namespace detail

// points_in_world: n world points (row-major n x 3). Preconditions: n >= 3, finite input,
// options.threshold > 0 (the Python layer checks and filters).
template <class Obs>
RansacResult estimate_absolute_pose(int n, const Obs& obs, const double* points_in_world, const RansacOptions& options) {
  RansacResult out;
  out.inliers.assign(std::size_t(std::max(n, 0)), 0);
  if (n < 3 || !(options.threshold > 0)) return out;
  const detail::NormalizedPoints world(n, points_in_world);
  const std::vector<Vec3<double>>& X = world.X;
  const double tau2 = obs.squared_threshold(options.threshold);
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[i] = i;
  SplitMix64 rng{options.seed};
  detail::Search search;
  search.needed = options.max_iterations;
  // The hypothesis loop on the screening model (p3p/refine.hpp: the observations' own but for
  // a camera with tangents), everything after it on the observations' model.
  std::vector<double> tangents;
  const auto& screen = screening_model(obs, n, tangents);
  if (options.has_initial_pose) search.offer(screen, X, all, world.inside(options.initial_pose), tau2, options, {{-1, -1, -1}});
  int it = 0;
  for (; it < options.max_iterations && (it < options.min_iterations || it < search.needed); ++it) {
    int s[3];
    s[0] = rng.below(n);
    do s[1] = rng.below(n); while (s[1] == s[0]);
    do s[2] = rng.below(n); while (s[2] == s[0] || s[2] == s[1]);
    const std::array<Vec3<double>, 3> b = {screen.bearing(s[0]), screen.bearing(s[1]), screen.bearing(s[2])};
    const std::array<Vec3<double>, 3> P = {X[s[0]], X[s[1]], X[s[2]]};
    std::array<Pose<double>, 4> poses;
    const Solutions sol = solve_checked(b, P, poses);
    for (int k = 0; k < sol.count; ++k) search.offer(screen, X, all, poses[k], tau2, options, {{s[0], s[1], s[2]}});
  }
  out.iterations = it;
  out.refinements = search.refinements;
  if (search.best_score.inliers < std::max(options.min_inliers > 0 ? options.min_inliers : default_min_inliers(n), 3)) {
    return out;
  }
  Pose<double> best = search.best;
  detail::Scored best_score = search.best_score;
  std::vector<int> inl;
  if (options.refine) {
    // The MSAC score minimised once more, then the chosen loss on the inliers, the inliers
    // re-selected and refined again until they settle (at most 4 rounds). Kept whatever its
    // MSAC score: each refinement lowers its own cost.
    best = refined_pose(obs, X.data(), all.data(), n, best, Loss::truncated, tau2, 25);
    ++out.refinements;
    std::vector<int> previous;
    detail::collect_inliers(obs, X.data(), n, best, tau2, inl);
    for (int round = 0; round < 4 && inl != previous && int(inl.size()) >= 3; ++round) {
      best = refined_pose(obs, X.data(), inl.data(), int(inl.size()), best, options.loss, tau2, 100);
      ++out.refinements;
      previous.swap(inl);
      detail::collect_inliers(obs, X.data(), n, best, tau2, inl);
    }
    std::array<double, 36> cov{};
    if (pose_covariance(obs, X.data(), inl.data(), int(inl.size()), best, options.sigma, cov, out.sigma)) {
      out.covariance = covariance_moved(cov, best.R, world.centre, world.scale);
      out.has_covariance = true;
    }
  }
  best_score = detail::scored(obs, X.data(), n, best, tau2);  // by the observations' model
  out.found = true;
  out.sample = search.sample;
  out.score = best_score.score;
  out.num_inliers = best_score.inliers;
  out.inlier_ratio = double(out.num_inliers) / n;
  for (int i = 0; i < n; ++i) out.inliers[i] = obs.squared_error(best.cam_from_world(X[i]), i) < tau2 ? 1 : 0;
  out.cam_from_world = world.outside(best);
  return out;
}

}  // namespace p3p
