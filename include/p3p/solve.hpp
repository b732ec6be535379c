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

namespace p3p::detail {

// The answer of solve_with_status: poses, their tangent and boundary marks (either may be
// null), the status; `put` is its one writer of a pose.
template <class T>
struct Answer {
  std::array<Pose<T>, 4>& cam_from_world;
  std::array<bool, 4>* tangent;
  std::array<bool, 4>* boundary;
  Status& status;

  void put(int k, const Pose<T>& pose, bool is_tangent, bool is_boundary) const {
    cam_from_world[k] = pose;
    if (tangent) (*tangent)[k] = is_tangent;
    if (boundary) (*boundary)[k] = is_boundary;
  }
  int finish(int n, bool rejected) const {
    status = rejected ? Status::unresolved : (n > 0 ? Status::ok : Status::no_solution);
    return n;
  }
};

// The careful path's state on the exactly rescaled instance N: the complete solver's poses
// (of N), how each stands against the pose invariant of the given instance, and the
// certificate (count -1 where neither proof succeeds) with its boxes.
template <class T>
struct Careful {
  const std::array<Vec3<T>, 3>& bearings;
  const std::array<Vec3<T>, 3>& points;
  NormalizedInstance<T> N;
  std::array<Pose<T>, 4> poses;
  std::array<bool, 4> tan{};
  int m = 0;
  bool passes[4] = {}, near_zero[4] = {};
  int certified = -1, wide_found = -1;
  Pencil<T> P;
  Verified<T> found;
  std::array<Pose<T>, 4> wide_boxed;

  Careful(const std::array<Vec3<T>, 3>& b, const std::array<Vec3<T>, 3>& X)
      : bearings(b), points(X), N(normalized_instance(b, X)) {}

  // A boundary pose (a depth below depth_tolerance of the largest, invariant.hpp) passes
  // where the count is proved: it is returned, flagged, never dropped (a camera 1e-12 of
  // the scene from a world point: tests/cpp/test_boundary.cpp); otherwise its depth's sign
  // is unproved and it fails, as for a camera exactly on a world point (no physical pose).
  bool accepts(PoseFit fit) const { return fit == PoseFit::holds || (certified >= 0 && fit == PoseFit::boundary); }
  // Pose k of N checked on the given instance; the number passing.
  int check_all() {
    int passing = 0;
    for (int k = 0; k < m; ++k) {
      const PoseFit fit = pose_fit(pose_of_given(N, poses[k]), bearings, points);
      passes[k] = accepts(fit);
      near_zero[k] = fit == PoseFit::boundary;
      passing += passes[k];
    }
    return passing;
  }
};

// Stage "proof" of the careful path: the certificate of N as certify() proves it (certify.hpp):
// in working precision, with the pencil in double-double where double's rounding stood in
// the way (subnormal bearings beside points at 1e108, found by the fuzzer:
// tests/fuzz/regressions/certified_by_the_wide_pencil_only), else in double-double, whose
// poses then stand ready (a far camera's coplanar bearings or huge points, found by the
// fuzzer: tests/fuzz/regressions/ddouble_certificate_*).
template <class T>
void prove_count(Careful<T>& C) {
  if constexpr (std::is_floating_point<T>::value) {
    fill_pencil(C.P, C.N.bearings, C.N.points);
    if (pencil_in_range(C.N.bearings, C.P)) {
      Certificate cert = certify_pencil<true>(C.P, C.found);
      if (!cert.certified()) certify_with_wide_pencil<true>(C.N.bearings, C.N.points, C.P, C.found, cert);
      C.certified = cert.count;
    }
    if (C.certified < 0) C.certified = certified_poses_in_double_double(C.N, C.wide_boxed, C.wide_found);
  }
}

// Stage "complete in double-double": a pose the working precision could not make accurate
// enough (an ill-conditioned instance the complete solver did not flag), fewer poses than
// the certificate proves (a solution lost to rounding: a far camera with nearly parallel
// bearings, tests/fuzz/regressions/far_camera_nearly_parallel_bearings), or no proof at
// all (the count unknown, so no check that none is lost: two world points 1e-7 of the
// scene apart put the pencil within rounding of conics sharing a line, and the solver in
// double lost a quarter of the poses): the same solve in double-double, from the rescaled
// input as given, its poses rounded once.
template <class T>
void complete_in_double_double(Careful<T>& C) {
  if constexpr (!std::is_same<T, ddouble>::value) {
    std::array<Vec3<ddouble>, 3> wb, wx;
    for (int i = 0; i < 3; ++i) wb[i] = convert<ddouble>(C.N.bearings[i]), wx[i] = convert<ddouble>(C.N.points[i]);
    std::array<Pose<ddouble>, 4> wide;
    std::array<bool, 4> wide_tan{};
    C.m = solve_complete(wb, wx, wide, &wide_tan);
    for (int k = 0; k < C.m; ++k) {
      for (int r = 0; r < 3; ++r) {
        C.poses[k].R.m[r] = {convert<T>(wide[k].R.m[r][0]), convert<T>(wide[k].R.m[r][1]), convert<T>(wide[k].R.m[r][2])};
        C.poses[k].t[r] = convert<T>(wide[k].t[r]);
      }
      C.tan[k] = wide_tan[k];
    }
    C.check_all();
  }
}

// Stage "poses of the proof": still fewer poses than the certificate proves, or more with
// no tangent pose among them (a spurious or repeated one; a camera in the plane of the
// points, found by the fuzzer: tests/fuzz/regressions/more_poses_than_the_certificate):
// the certificate's verified solutions, refined and checked, are the poses, else the
// complete solver's matched to its boxes. Returns their number, or -1 (not this stage's).
template <class T>
int poses_of_proof(const Careful<T>& C, const Answer<T>& out) {
  if constexpr (std::is_floating_point<T>::value) {
    int passing = 0, passing_tangents = 0;
    for (int k = 0; k < C.m; ++k) passing += C.passes[k], passing_tangents += C.passes[k] && C.tan[k];
    const int certified = C.certified;
    std::array<Pose<T>, 4> boxed;
    const bool from_wide = C.wide_found >= 0;
    if (from_wide) boxed = C.wide_boxed;
    const bool short_of_it = certified > passing, beyond_it = certified >= 0 && certified < passing && passing_tangents == 0;
    if ((short_of_it || beyond_it) &&
        (from_wide ? C.wide_found : poses_of_boxes(C.P, C.found, C.N.bearings, C.N.points, boxed)) == certified) {
      bool all = true;
      PoseFit fits[4];
      for (int k = 0; k < certified; ++k) all = all && C.accepts(fits[k] = pose_fit(pose_of_given(C.N, boxed[k]), C.bearings, C.points));
      if (all) {
        for (int k = 0; k < certified; ++k) out.put(k, pose_of_given(C.N, boxed[k]), false, fits[k] == PoseFit::boundary);
        return out.finish(certified, false);
      }
    }
    if (beyond_it && !from_wide && poses_matched_to_boxes(C.found, C.N, C.poses, C.passes, C.m, boxed) == certified) {
      for (int k = 0; k < certified; ++k) {
        const Pose<T> pose = pose_of_given(C.N, boxed[k]);
        out.put(k, pose, false, pose_fit(pose, C.bearings, C.points) == PoseFit::boundary);
      }
      return out.finish(certified, false);
    }
  }
  (void)C, (void)out;
  return -1;
}

// Stage "complete": the complete solver's poses that pass; one that fails is repaired once
// (R orthonormalised, t keeping A's camera point) and dropped if that fails too. Fewer
// poses than the certificate proves (a tangent pose counting for the two it merges), or a
// pose dropped: the count is a lower bound, and the status (unresolved) says so.
template <class T>
int poses_of_complete(Careful<T>& C, const Answer<T>& out) {
  bool rejected = false;
  int n = 0, tangents = 0;
  for (int k = 0; k < C.m; ++k) {
    Pose<T> pose = pose_of_given(C.N, C.poses[k]);
    if (!C.passes[k]) {
      const Vec3<T> camera_A = pose.cam_from_world(C.points[0]);
      pose.R = orthonormalized(pose.R);
      pose.t = camera_A - pose.R * C.points[0];
      const PoseFit fit = pose_fit(pose, C.bearings, C.points);
      if (!C.accepts(fit)) {
        rejected = true;
        continue;
      }
      C.near_zero[k] = fit == PoseFit::boundary;
    }
    out.put(n++, pose, C.tan[k], C.near_zero[k]);
    tangents += C.tan[k];
  }
  return out.finish(n, rejected || C.certified > n + tangents);
}

// The careful path: the complete solver on the exactly rescaled instance (input.hpp), every
// pose checked against the pose invariant (invariant.hpp) before it is returned, with the
// certificate deciding what the poses alone cannot. A camera on the circumcircle is
// reported (infinite_solutions) before any solving.
template <class T>
P3P_COLD int solve_careful(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                           const Answer<T>& out) {
  Careful<T> C(bearings, points);
  if (camera_on_circumcircle(C.N.bearings, C.N.points)) {
    out.status = Status::infinite_solutions;
    return 0;
  }
  C.m = solve_complete(C.N.bearings, C.N.points, C.poses, &C.tan);
  prove_count(C);
  const int passing = C.check_all();
  if (!(passing == C.m && passing >= C.certified) || C.certified < 0) complete_in_double_double(C);
  const int proved = poses_of_proof(C, out);
  return proved >= 0 ? proved : poses_of_complete(C, out);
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

// float input: solved in double (the lean path's certificates need more than float's 24
// bits, and the complete solver is more accurate there) and the poses, exact to double
// precision, rounded to float once; a pose outside float's range, or one that its rounding
// takes out of the invariant, is dropped (unresolved).
template <class T>
int solve_in_double(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points, const Answer<T>& out);


// solve() with the reason when there is no pose: a dispatcher over named stages, each
// entered where the one before it does not answer, Answer::put the one writer of poses.
//
//   instance class                                   stage that answers               test
//   far from every configuration where solutions     lean: solve_generic              test_generic.cpp random_scenes
//     merge or rounding decides (almost all)
//   refused by the lean path, count proved in        proof in double: solve_by_boxes  test_generic.cpp symmetric_layouts
//     double, poses passing the box checks             (certified_boxes, boxes.hpp)
//   critical in double, proved in double-double      proof in double-double:          test_solve_certified.cpp
//                                                      solve_by_boxes's                 proved_in_double_double
//                                                      poses_in_double_double
//   not a P3P instance                               input_status                     test_input.cpp statuses
//   camera on the circumcircle, in the plane         solve_careful: infinite_solutions test_input.cpp camera_on_the_circumcircle
//   rescaled input, nearly collinear world, a        complete: solve_careful           test_input.cpp every_scale,
//     proved pose failing the box checks               (poses_of_complete)              test_solve.cpp random_scenes
//   a pose failing the invariant, or fewer poses     complete in double-double:        fuzz regressions
//     than proved (ill-conditioned, lost root)         complete_in_double_double        far_camera_nearly_parallel_bearings
//   more or fewer poses than proved after that       poses of the proof:               fuzz regressions
//                                                      poses_of_proof                   more_poses_than_the_certificate,
//                                                                                       repeated_pose_of_a_far_camera*
//   A and C nearly coincident (|AC| < 1/100 of the   complete, B and C relabelled      test_certify.py nearly_coincident
//     others: an ill-conditioned basis of the pencil)
//   no proof in either precision (two world points  complete in double-double         test_certify.py nearly_coincident
//     1e-7 of the scene apart, exact double roots)
//   a proved pose with a depth below 1e-12 of the    any of the above, flagged         test_boundary.cpp
//     largest (camera next to a world point)           boundary, never dropped
//   exact double solution (danger cylinder)          complete: one tangent pose        test_generic.cpp exact_double_solution
// (The answer's parts travel separately on the lean path: an Answer built there costs the
// hot path a few instructions.)
template <class T>
int solve_with_status(const std::array<Vec3<T>, 3>& bearings_in_cam, const std::array<Vec3<T>, 3>& points_in_world,
                      std::array<Pose<T>, 4>& cam_from_world, std::array<bool, 4>* tangent,
                      std::array<bool, 4>* boundary, Status& status) {
  if constexpr (std::is_same<T, float>::value) {
    return solve_in_double(bearings_in_cam, points_in_world, Answer<T>{cam_from_world, tangent, boundary, status});
  } else {
    if constexpr (std::is_floating_point<T>::value) {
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
    const Answer<T> out{cam_from_world, tangent, boundary, status};
    if (ac_far_shorter(points_in_world)) {
      // The pencil's conics are d_AC M_AB - d_AB M_AC and d_BC M_AC - d_AC M_BC: with A and
      // C nearly coincident both are nearly multiples of M_AC, a basis too ill-conditioned
      // for the complete solver (at |AC| = 1e-5 of the scene it found 26 of 191 poses).
      // Relabelling B and C, which changes no pose, gives the basis the other sides make.
      const std::array<Vec3<T>, 3> b{bearings_in_cam[0], bearings_in_cam[2], bearings_in_cam[1]};
      const std::array<Vec3<T>, 3> X{points_in_world[0], points_in_world[2], points_in_world[1]};
      return solve_careful(b, X, out);
    }
    return solve_careful(bearings_in_cam, points_in_world, out);
  }
}

template <class T>
int solve_in_double(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points, const Answer<T>& out) {
  std::array<Vec3<double>, 3> b, X;
  for (int i = 0; i < 3; ++i) {
    b[i] = {bearings[i].x, bearings[i].y, bearings[i].z};
    X[i] = {points[i].x, points[i].y, points[i].z};
  }
  std::array<Pose<double>, 4> in_double;
  std::array<bool, 4> double_tangent{}, double_boundary{};
  const int m = solve_with_status(b, X, in_double, &double_tangent, &double_boundary, out.status);
  bool rejected = out.status == Status::unresolved;
  int n = 0;
  for (int k = 0; k < m; ++k) {
    Pose<T> pose;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) pose.R.m[r][c] = static_cast<T>(in_double[k].R.m[r][c]);
      pose.t[r] = static_cast<T>(in_double[k].t[r]);
    }
    const PoseFit fit = pose_fit(pose, bearings, points);
    if (fit == PoseFit::fails) {
      rejected = true;
      continue;
    }
    out.put(n++, pose, double_tangent[k], double_boundary[k] || fit == PoseFit::boundary);
  }
  if (rejected) out.status = Status::unresolved;
  return n;
}

}  // namespace p3p::detail

namespace p3p {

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
inline Solutions solve_checked(const std::array<Vec3<T>, 3>& bearings_in_cam,
                               const std::array<Vec3<T>, 3>& points_in_world,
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
