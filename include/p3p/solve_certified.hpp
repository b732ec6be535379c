// p3p/solve_certified.hpp — solve() and certify() in one computation.
//
// Contract.
//   CertifiedSolutions p3p::solve_certified(bearings_in_cam, points_in_world, poses, flags, tangent)
// returns solve()'s poses (solve.hpp: cam_from_world, lambda_i x_i = R X_i + t, lambda_i > 0)
// with the certificate of certify.hpp from the same computation. On a certified instance
// the poses are the certificate's verified physical solutions, refined (two Newton steps
// on the distance equations) and checked as the lean path checks its own (generic.hpp), and
// no pose is flagged; an instance certified only by certify()'s double-double retry takes
// that proof's poses (built in double-double from its verified solutions and checked
// against the pose invariant: solve.hpp's poses_in_double_double, which solve() returns
// there too), or, should one fail, is certified here when solve_checked returns that many
// poses. On a critical one the poses are solve_checked's, and each pose is flagged
// `boundary` (a depth within its proved error bound of 0) or `near_double` (no unique
// solution could be proved near it: another is within its error). On either, a pose with a
// depth below depth_tolerance of the largest (solve_checked's boundary, invariant.hpp) is
// returned and flagged `boundary`; on a certified instance it is one of the proved poses,
// never dropped. Preconditions: none (invalid input gets its Status, as from solve_checked).
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "p3p/boxes.hpp"
#include "p3p/certify.hpp"
#include "p3p/solve.hpp"

namespace p3p {

// Per pose of solve_certified: whether its error bound reaches a depth of 0 or another
// solution (near_double false on a certified instance), or a depth is below
// depth_tolerance of the largest (boundary: then also on a certified instance).
struct PoseFlags {
  bool boundary = false;
  bool near_double = false;
};

struct CertifiedSolutions {
  int count = 0;                  // poses written
  Status status = Status::no_solution;
  Certificate certificate;
};

namespace detail {

// The flags of one pose of the (possibly rescaled) instance whose pencil is P: its scaled
// depths (norms of its camera points, the points scaled by point_scale), refined and
// enclosed as in step 2.
template <class T>
PoseFlags flags_of_pose(const Pencil<T>& P, const Pose<T>& pose, const std::array<Vec3<T>, 3>& points, T point_scale) {
  using std::sqrt;
  PoseFlags f;
  const T unit = point_scale / sqrt(P.scale);
  Vec3<T> u;
  for (int i = 0; i < 3; ++i) u[i] = norm(pose.cam_from_world(points[i])) * unit;
  const Vec3<T> s = squared_distances(P, u);
  Depths<T> d{u, {s.x - P.d12, s.y - P.d13, s.z - P.d23}, T(1) + dot(u, u), T(0)};
  d.err = max_abs3(d.r);
  const Enclosure<T> e = enclose_point(P, refined<true>(P, d, 2).u);
  f.near_double = !e.verified;
  f.boundary = e.verified && e.sign < 0;
  return f;
}

// solve_certified for T = double or long double (float input is taken in double: rows_in_double).
template <class T>
CertifiedSolutions solve_certified_body(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                        std::array<Pose<T>, 4>& cam_from_world, std::array<PoseFlags, 4>* flags,
                                        std::array<bool, 4>* tangent) {
  CertifiedSolutions out;
  CertifiedBoxes<T> C;
  certified_boxes(bearings, points, cam_from_world, C);
  out.certificate = C.cert;
  if (C.cert.status != Status::ok) {
    out.status = C.cert.status;
    return out;
  }
  if (C.poses >= 0) {
    // The verified physical solutions are the poses (one failing its checks, or a rescaled
    // instance, is left to the complete solver, which repairs it its own way).
    out.count = C.poses;
    out.status = C.poses > 0 ? Status::ok : Status::no_solution;
    return out;
  }
  if (!C.cert.certified()) {
    // Critical in working precision: the proof in double-double and its poses, when it
    // succeeds (solve.hpp's poses_in_double_double, the poses solve() returns there).
    Certificate wide;
    const int n = poses_in_double_double(bearings, points, cam_from_world, wide);
    if (n >= 0) {
      out.certificate = wide;
      out.count = n;
      out.status = n > 0 ? Status::ok : Status::no_solution;
      return out;
    }
  }
  const Pencil<T>& P = C.P;
  const bool rescaled = C.rescaled;
  const Solutions s = solve_checked(bearings, points, cam_from_world, tangent);
  out.count = s.count;
  out.status = s.status;
  for (int k = 0; flags && k < s.count; ++k) (*flags)[k].boundary = s.boundary[k];
  if (!out.certificate.certified() && s.status != Status::unresolved) {
    // certify()'s double-double retry; its count stands with these poses only if it is
    // their number (a certificate never disagrees with the poses it comes with).
    const Certificate wide = certify_in_double_double(bearings, points, out.certificate);
    if (wide.certified() && wide.count == s.count) out.certificate = wide;
  }
  if (!out.certificate.certified() && flags) {
    // The pencil is the rescaled instance's when the input was rescaled: depths scale with
    // the points, by 2^-exponent.
    const T point_scale = rescaled ? std::ldexp(T(1), -normalized_instance(bearings, points).exponent) : T(1);
    for (int k = 0; k < out.count; ++k) {
      (*flags)[k] = flags_of_pose(P, cam_from_world[k], points, point_scale);
      (*flags)[k].boundary = (*flags)[k].boundary || s.boundary[k];
    }
  }
  return out;
}

}  // namespace detail

// solve() and certify() in one computation (the contract comment). `flags` and `tangent`
// may be null. float input is certified and solved in double, the poses rounded once
// (solve.hpp), and flagged from the double poses.
template <class T>
inline CertifiedSolutions solve_certified(const std::array<Vec3<T>, 3>& bearings_in_cam,
                                          const std::array<Vec3<T>, 3>& points_in_world,
                                          std::array<Pose<T>, 4>& cam_from_world, std::array<PoseFlags, 4>* flags = nullptr,
                                          std::array<bool, 4>* tangent = nullptr) {
  static_assert(std::is_floating_point<T>::value, "p3p::solve_certified takes float, double or long double input");
  if (flags) flags->fill(PoseFlags{});
  if (tangent) tangent->fill(false);
  if constexpr (std::is_same<T, float>::value) {
    CertifiedSolutions out;
    const auto b = detail::rows_in_double(bearings_in_cam), X = detail::rows_in_double(points_in_world);
    std::array<Pose<double>, 4> in_double;
    std::array<PoseFlags, 4> double_flags;
    const CertifiedSolutions w = detail::solve_certified_body(b, X, in_double, &double_flags, nullptr);
    out.certificate = w.certificate;
    const Solutions s = solve_checked(bearings_in_cam, points_in_world, cam_from_world, tangent);
    out.count = s.count;
    out.status = s.status;
    // The float poses are the double ones rounded (solve.hpp), in the same order unless
    // rounding dropped one: then each takes the flags of the nearest double pose.
    for (int k = 0; flags && k < out.count; ++k) {
      double best = std::numeric_limits<double>::infinity();
      for (int j = 0; j < w.count; ++j) {
        double dist = 0;
        for (int r = 0; r < 3; ++r) dist += std::fabs(double(cam_from_world[k].t[r]) - in_double[j].t[r]);
        if (dist < best) best = dist, (*flags)[k] = double_flags[j];
      }
      (*flags)[k].boundary = (*flags)[k].boundary || s.boundary[k];
    }
    return out;
  } else {
    return detail::solve_certified_body(bearings_in_cam, points_in_world, cam_from_world, flags, tangent);
  }
}

}  // namespace p3p
