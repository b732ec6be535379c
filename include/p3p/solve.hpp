// p3p/solve.hpp — the P3P solver: every pose of three bearing–point pairs.
//
// Contract.
//   int p3p::solve(bearings_in_cam, points_in_world, cam_from_world, tangent = nullptr)
// finds all poses (R, t) with  lambda_i * x_i = R * X_i + t,  lambda_i > 0  (cam_from_world;
// rows i = A, B, C), writes them to cam_from_world[0..n) and returns n <= 4. Bearings may
// have any non-zero length (they are normalised here); the world points must be distinct
// and not collinear. If `tangent` is given, (*tangent)[k] says that pose k is a double
// (tangent) solution, returned once. The output never holds NaN or Inf and every pose has
// positive depths and satisfies the three distance equations to working precision.
//
// solve() first runs the lean path of generic.hpp (the same pencil, one root of the cubic,
// no escalation; in double for float input), which answers only when its checks certify
// the instance far from every configuration where solutions merge or rounding decides
// (complete.hpp's branches). What it refuses (its margins are wide: about one random scene in a thousand,
// tests/cpp/test_generic.cpp prints the share) is mostly still far from such a
// configuration: there the certificate of certify.hpp, proved in working precision, gives
// the poses (its verified physical solutions, refined and checked as the lean path checks
// its own: solve_by_boxes below; those of solve_certified). Otherwise, and for ddouble,
// solve_complete() (complete.hpp) answers (tests/cpp/test_generic.cpp compares the
// lean and complete paths on 142,000 random scenes and 1,500 symmetric layouts at
// perturbations 0 ... 1e-3, and the certified poses with the complete solver's on the
// scenes the lean path refuses and on those layouts).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "p3p/boxes.hpp"
#include "p3p/certify.hpp"
#include "p3p/circumcircle.hpp"
#include "p3p/complete.hpp"
#include "p3p/ddouble.hpp"
#include "p3p/generic.hpp"
#include "p3p/inline.hpp"
#include "p3p/input.hpp"
#include "p3p/invariant.hpp"
#include "p3p/pencil.hpp"
#include "p3p/pose.hpp"

namespace p3p {
namespace detail {

// The complete solver on the exactly rescaled instance (input.hpp), every pose checked
// against the pose invariant (invariant.hpp) before it is returned. If a pose fails it,
// the instance is solved again in double-double; a pose that still fails is repaired once
// (R orthonormalised, t keeping A's camera point) and dropped if that fails too: the
// status is then unresolved, even when other poses are returned (the count is a lower
// bound, not the instance's number of poses). A camera on the circumcircle is reported
// (infinite_solutions) before any solving.
template <class T>
P3P_COLD int solve_careful(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                           std::array<Pose<T>, 4>& cam_from_world, std::array<bool, 4>* tangent,
                           std::array<bool, 4>* boundary, Status& status) {
  const NormalizedInstance<T> N = normalized_instance(bearings, points);
  if (camera_on_circumcircle(N.bearings, N.points)) {
    status = Status::infinite_solutions;
    return 0;
  }
  bool rejected = false;
  std::array<Pose<T>, 4> poses;
  std::array<bool, 4> tan{};
  int m = solve_complete(N.bearings, N.points, poses, &tan);
  // The certificate of the instance (certify.hpp): a complete solver that finds fewer
  // poses than it proves has lost a solution to rounding (a far camera with nearly parallel
  // bearings, tests/fuzz/regressions/far_camera_nearly_parallel_bearings), and is rerun in
  // double-double as for a pose that fails the invariant.
  // A certificate critical in double is tried in double-double (certify.hpp), whose poses
  // then stand ready (a far camera's coplanar bearings or huge points, found by the fuzzer:
  // tests/fuzz/regressions/ddouble_certificate_*).
  int certified = -1, wide_found = -1;
  Pencil<T> P;
  Verified<T> found;
  std::array<Pose<T>, 4> wide_boxed;
  if constexpr (std::is_floating_point<T>::value) {
    fill_pencil(P, N.bearings, N.points);
    if (pencil_in_range(N.bearings, P)) certified = certify_pencil<true>(P, found).count;
    if (certified < 0) certified = certified_poses_in_double_double(N, wide_boxed, wide_found);
  }
  // A boundary pose (a depth below depth_tolerance of the largest, invariant.hpp) passes
  // where the count is proved: it is returned, flagged, never dropped (a camera 1e-12 of
  // the scene from a world point: tests/cpp/test_boundary.cpp); otherwise its depth's sign
  // is unproved and it fails, as for a camera exactly on a world point (no physical pose).
  const bool proved = certified >= 0;
  bool passes[4] = {}, near_zero[4] = {}, all_pass = true;
  const auto accepts = [&](PoseFit fit) { return fit == PoseFit::holds || (proved && fit == PoseFit::boundary); };
  const auto check = [&](int k, const Pose<T>& pose) {
    const PoseFit fit = pose_fit(pose_of_given(N, pose), bearings, points);
    passes[k] = accepts(fit);
    near_zero[k] = fit == PoseFit::boundary;
  };
  int passing = 0;
  for (int k = 0; k < m; ++k) {
    check(k, poses[k]);
    passing += passes[k];
  }
  all_pass = passing == m && passing >= certified;
  if constexpr (!std::is_same<T, ddouble>::value) {
    if (!all_pass) {
      // A pose the working precision could not make accurate enough (an ill-conditioned
      // instance the complete solver did not flag): the same solve in double-double, from
      // the rescaled input as given, and its poses rounded once.
      std::array<Vec3<ddouble>, 3> wb, wx;
      for (int i = 0; i < 3; ++i) wb[i] = convert<ddouble>(N.bearings[i]), wx[i] = convert<ddouble>(N.points[i]);
      std::array<Pose<ddouble>, 4> wide;
      std::array<bool, 4> wide_tan{};
      m = solve_complete(wb, wx, wide, &wide_tan);
      for (int k = 0; k < m; ++k) {
        for (int r = 0; r < 3; ++r) {
          poses[k].R.m[r] = {convert<T>(wide[k].R.m[r][0]), convert<T>(wide[k].R.m[r][1]), convert<T>(wide[k].R.m[r][2])};
          poses[k].t[r] = convert<T>(wide[k].t[r]);
        }
        tan[k] = wide_tan[k];
        check(k, poses[k]);
      }
    }
  }
  if constexpr (std::is_floating_point<T>::value) {
    // Still fewer poses than the certificate proves, or more with no tangent pose among them
    // (a spurious or repeated one; a camera in the plane of the points, found by the
    // fuzzer: tests/fuzz/regressions/more_poses_than_the_certificate): the certificate's
    // verified solutions, refined and checked, are the poses.
    passing = 0;
    int passing_tangents = 0;
    for (int k = 0; k < m; ++k) passing += passes[k], passing_tangents += passes[k] && tan[k];
    std::array<Pose<T>, 4> boxed;
    const bool from_wide = wide_found >= 0;
    if (from_wide) boxed = wide_boxed;
    const bool short_of_it = certified > passing, beyond_it = certified >= 0 && certified < passing && passing_tangents == 0;
    if ((short_of_it || beyond_it) &&
        (from_wide ? wide_found : poses_of_boxes(P, found, N.bearings, N.points, boxed)) == certified) {
      bool all = true, boxed_near_zero[4] = {};
      for (int k = 0; k < certified; ++k) {
        const PoseFit fit = pose_fit(pose_of_given(N, boxed[k]), bearings, points);
        all = all && accepts(fit);
        boxed_near_zero[k] = fit == PoseFit::boundary;
      }
      if (all) {
        for (int k = 0; k < certified; ++k) {
          cam_from_world[k] = pose_of_given(N, boxed[k]);
          if (tangent) (*tangent)[k] = false;
          if (boundary) (*boundary)[k] = boxed_near_zero[k];
        }
        status = certified > 0 ? Status::ok : Status::no_solution;
        return certified;
      }
    }
    if (beyond_it && !from_wide && poses_matched_to_boxes(found, N, poses, passes, m, boxed) == certified) {
      for (int k = 0; k < certified; ++k) {
        cam_from_world[k] = pose_of_given(N, boxed[k]);
        if (tangent) (*tangent)[k] = false;
        if (boundary) (*boundary)[k] = pose_fit(cam_from_world[k], bearings, points) == PoseFit::boundary;
      }
      status = certified > 0 ? Status::ok : Status::no_solution;
      return certified;
    }
  }
  int n = 0, tangents = 0;
  for (int k = 0; k < m; ++k) {
    Pose<T> pose = pose_of_given(N, poses[k]);
    if (!passes[k]) {
      const Vec3<T> camera_A = pose.cam_from_world(points[0]);
      pose.R = orthonormalized(pose.R);
      pose.t = camera_A - pose.R * points[0];
      const PoseFit fit = pose_fit(pose, bearings, points);
      if (!accepts(fit)) {
        rejected = true;
        continue;
      }
      near_zero[k] = fit == PoseFit::boundary;
    }
    if (tangent) (*tangent)[n] = tan[k];
    if (boundary) (*boundary)[n] = near_zero[k];
    tangents += tan[k];
    cam_from_world[n++] = pose;
  }
  // Fewer poses than the certificate proves (a tangent pose counting for the two it
  // merges), none of the ways above able to return them all (a pose of the certificate
  // failed the invariant at this scale): the count is a lower bound, and the status says so.
  if (certified > n + tangents) rejected = true;
  status = rejected ? Status::unresolved : (n > 0 ? Status::ok : Status::no_solution);
  return n;
}

// What the lean path refuses, its margins being wide (a near pair of solutions at 1e-3, a
// cubic's roots within ~1e-5 of each other), is mostly far from any configuration where
// rounding decides the count: there certify.hpp proves the count in working precision and
// its verified physical solutions, refined and checked as the lean path checks its own,
// are the poses (those of solve_certified). Where that proof fails on valid input, the
// proof in double-double gives them (poses_in_double_double: about half the careful path's
// time, which would compute them too). Returns the number of poses, or -1 (both proofs
// fail, the input needed rescaling or the world triangle is nearly collinear for the first,
// or a pose fails its checks): the complete solver answers then. Cold: ~0.1% of random
// scenes.
template <class T>
P3P_COLD int solve_by_boxes(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                            std::array<Pose<T>, 4>& cam_from_world) {
  CertifiedBoxes<T> C;
  certified_boxes(bearings, points, cam_from_world, C);
  // (A nearly collinear world triangle, as the lean path, leaves the poses to the complete
  // solver: from depths in double, R's error grows like 1 / sin of the triangle's angle.)
  if (C.poses >= 0) return far_from_collinear(C.P) ? C.poses : -1;
  if (C.cert.certified() || C.cert.status != Status::ok) return -1;
  Certificate wide;
  return poses_in_double_double(bearings, points, cam_from_world, wide);
}

// solve() with the reason when there is no pose: the input's status, or whether a pose
// was dropped by the invariant.
template <class T>
int solve_with_status(const std::array<Vec3<T>, 3>& bearings_in_cam, const std::array<Vec3<T>, 3>& points_in_world,
                      std::array<Pose<T>, 4>& cam_from_world, std::array<bool, 4>* tangent,
                      std::array<bool, 4>* boundary, Status& status) {
  if constexpr (std::is_same<T, float>::value) {
    // float input is solved in double (the lean path's certificates need more than float's
    // 24 bits, and the complete solver is more accurate there) and the poses, exact to
    // double precision, are rounded to float once; a pose outside float's range, or one
    // that its rounding takes out of the invariant, is dropped.
    std::array<Vec3<double>, 3> b, X;
    for (int i = 0; i < 3; ++i) {
      b[i] = {bearings_in_cam[i].x, bearings_in_cam[i].y, bearings_in_cam[i].z};
      X[i] = {points_in_world[i].x, points_in_world[i].y, points_in_world[i].z};
    }
    std::array<Pose<double>, 4> wide;
    std::array<bool, 4> wide_tangent{}, wide_boundary{};
    const int m = solve_with_status(b, X, wide, &wide_tangent, &wide_boundary, status);
    bool rejected = status == Status::unresolved;
    int n = 0;
    for (int k = 0; k < m; ++k) {
      Pose<float> pose;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) pose.R.m[r][c] = static_cast<float>(wide[k].R.m[r][c]);
        pose.t[r] = static_cast<float>(wide[k].t[r]);
      }
      const PoseFit fit = pose_fit(pose, bearings_in_cam, points_in_world);
      if (fit == PoseFit::fails) {
        rejected = true;
        continue;
      }
      if (tangent) (*tangent)[n] = wide_tangent[k];
      if (boundary) (*boundary)[n] = wide_boundary[k] || fit == PoseFit::boundary;
      cam_from_world[n++] = pose;
    }
    if (rejected) status = Status::unresolved;
    return n;
  } else {
    if constexpr (std::is_floating_point<T>::value) {
      // Instances certified generic (almost all real ones) take the lean path; it refuses,
      // rather than guesses, everything near a degenerate or rounding-decided configuration.
      int n = solve_generic(bearings_in_cam, points_in_world, cam_from_world);
      if (n < 0) n = solve_by_boxes(bearings_in_cam, points_in_world, cam_from_world);
      if (n > 0) {
        if (tangent) tangent->fill(false);
        status = Status::ok;
        return n;
      }
      if (n == 0) {
        status = Status::no_solution;
        return 0;
      }
    }
    status = input_status(bearings_in_cam, points_in_world);
    if (status != Status::ok) return 0;
    return solve_careful(bearings_in_cam, points_in_world, cam_from_world, tangent, boundary, status);
  }
}

}  // namespace detail

// All poses, and their status: Status::ok with n >= 1 poses, or no_solution, or why the
// input is not a P3P instance (input.hpp), or unresolved (a pose failed the pose invariant
// and was dropped: the n poses returned, possibly none, are then only some of them), or
// infinite_solutions (no pose returned: a one-parameter family, circumcircle.hpp). The
// poses are those of solve().
struct Solutions {
  int count = 0;
  Status status = Status::no_solution;
  // boundary[k]: pose k has a depth below depth_tolerance of the largest (invariant.hpp's
  // PoseFit::boundary), the camera within ~1e-12 of a world point; returned, not dropped.
  std::array<bool, 4> boundary{};
};

template <class T>
inline Solutions solve_checked(const std::array<Vec3<T>, 3>& bearings_in_cam, const std::array<Vec3<T>, 3>& points_in_world,
                                  std::array<Pose<T>, 4>& cam_from_world, std::array<bool, 4>* tangent = nullptr) {
  Solutions out;
  out.count = detail::solve_with_status(bearings_in_cam, points_in_world, cam_from_world, tangent, &out.boundary, out.status);
  return out;
}

template <class T>
inline int solve(const std::array<Vec3<T>, 3>& bearings_in_cam, const std::array<Vec3<T>, 3>& points_in_world,
                 std::array<Pose<T>, 4>& cam_from_world, std::array<bool, 4>* tangent = nullptr) {
  Status status;
  return detail::solve_with_status(bearings_in_cam, points_in_world, cam_from_world, tangent, nullptr, status);
}

}  // namespace p3p
