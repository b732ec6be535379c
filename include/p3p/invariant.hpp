// p3p/invariant.hpp — the pose invariant: what every pose p3p returns satisfies.
//
// Contract. A pose (R, t) of bearings x_i (any non-zero length) and world points X_i
// satisfies the invariant when
//   * R is a rotation: |R^T R - I| <= rotation_tolerance entrywise and det R > 0;
//   * t is finite;
//   * every depth is positive and every bearing is matched: the camera-frame point
//     R X_i + t lies in front of the camera (its component along the ray above its own
//     rounding, and its size above depth_tolerance of the largest), within
//     bearing_tolerance (radians) of the ray along x_i, plus the rounding of R X_i + t
//     itself (8 (eps (|X_i| + |t|) + the smallest subnormal) / |R X_i + t|: world
//     coordinates far larger than the depths, or subnormal ones, cannot carry finer
//     directions).
// `satisfies_pose_invariant` checks all of it; the solver runs it on every pose of the
// complete path before anything is returned. `pose_fit` says in addition whether a pose
// that fails only a depth's size is a boundary pose (PoseFit::boundary): a rotation, t
// finite, every bearing matched as finely as its camera point's size allows, the depths
// positive but one below depth_tolerance of the largest, whose sign the pose cannot show.
// Such a pose is an exact solution's where a certificate proves it (a camera 1e-12 of the
// scene from a world point); the solver returns it then, flagged, and drops it otherwise. The lean path (generic.hpp) certifies R a
// rotation by the residual bound of pencil.hpp's residual_for_rotation, the rest following
// from its construction, and runs this check on the poses that bound cannot certify.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "p3p/input.hpp"
#include "p3p/pose.hpp"

namespace p3p {

// Tolerances of the invariant: 1e-9 for double and wider types, far above the rounding
// of a well-posed instance (~1e-15) and far below anything a user would take for a pose;
// 16 eps (~2e-6) for float, whose rounding of a rotation alone is a few eps.
template <class T>
constexpr T rotation_tolerance() {
  return std::numeric_limits<T>::epsilon() * 16 > T(1e-9) ? std::numeric_limits<T>::epsilon() * 16 : T(1e-9);
}
template <class T>
constexpr T bearing_tolerance() {
  return rotation_tolerance<T>();
}
// A depth below 1e-12 of the largest (~5e3 eps, above the solver's error near the physical
// boundary, measured ~50 eps with a world point on the camera centre) is not told positive
// by the pose alone: the pose is a boundary pose (PoseFit::boundary).
template <class T>
constexpr T depth_tolerance() {
  return T(1e-12);
}

// How a pose stands against the invariant (the contract above).
enum class PoseFit : std::uint8_t {
  fails = 0,
  holds = 1,
  boundary = 2,  // holds but for a depth below depth_tolerance of the largest
};

template <class T>
PoseFit pose_fit(const Pose<T>& pose, const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  using std::atan2;
  using std::fabs;
  using std::isfinite;
  const Mat3<T>& R = pose.R;
  if (!(isfinite(pose.t.x) && isfinite(pose.t.y) && isfinite(pose.t.z))) return PoseFit::fails;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const T rtr = R.m[0][i] * R.m[0][j] + R.m[1][i] * R.m[1][j] + R.m[2][i] * R.m[2][j];
      if (!(fabs(rtr - (i == j ? T(1) : T(0))) <= rotation_tolerance<T>())) return PoseFit::fails;
    }
  const T det = dot(R.col(0), cross(R.col(1), R.col(2)));
  if (!(det > T(0))) return PoseFit::fails;
  bool boundary = false;
  // Directions and sizes without squares, so that no magnitude of a valid input overflows.
  const T tsize = max_abs3(pose.t);
  Vec3<T> c[3];
  T deepest = T(0);
  for (int i = 0; i < 3; ++i) {
    c[i] = pose.cam_from_world(points[i]);
    deepest = std::fmax(deepest, max_abs3(c[i]));
  }
  for (int i = 0; i < 3; ++i) {
    // c = R X + t itself is rounded by ~eps (|X| + |t|) in each coordinate, and a depth
    // below that is not positive. The depth is c's component along the ray, at least
    // along * csize, and that is what must stand above the rounding: a c of size above the
    // rounding but nearly across the ray (allowed by the direction's rounding term below)
    // has a depth whose sign is rounding noise
    // (tests/fuzz/regressions/depth_across_the_ray_of_a_near_point). A direction cannot be
    // checked (nor represented) more finely than the rounding relative to |c|. A c below
    // depth_tolerance of the largest (the camera within ~1e-12 of a world point), in a pose
    // whose rounding is below that too, makes a boundary pose: its depth's sign is not the
    // pose's to show (a certificate proves it where the solver returns such a pose), and
    // only its direction is checked, as finely as its size allows. (With the rounding above
    // it, a depth below the rounding is not represented: points 1e-12 apart of their
    // coordinates, tests/fuzz/regressions/depth_below_rounding_of_far_points.)
    const T rounding = T(8) * (std::numeric_limits<T>::epsilon() * (max_abs3(points[i]) + tsize) +
                               std::numeric_limits<T>::denorm_min());
    const T csize = max_abs3(c[i]);
    const T resolved = depth_tolerance<T>() * deepest;
    const bool near_zero = !(csize > resolved) && rounding <= resolved;
    boundary = boundary || near_zero;
    if (near_zero && !(csize > T(0))) continue;
    const Vec3<T> uc = detail::unit_direction(c[i]), ub = detail::unit_direction(bearings[i]);
    // The angle between c and x_i, accurate also when it is tiny: atan2(|c x x|, c . x).
    const T along = dot(uc, ub);
    if (!near_zero && !(along > T(0) && along * csize > rounding)) return PoseFit::fails;
    // (atan(y / x) <= y / x: a cross product below the allowance times `along` passes
    // without the arctangent.)
    const T allowed = bearing_tolerance<T>() + T(2) * rounding / csize;
    const T across = norm(cross(uc, ub));
    if (!(across <= T(0.999) * allowed * along) && !(atan2(across, along) <= allowed)) return PoseFit::fails;
  }
  return boundary ? PoseFit::boundary : PoseFit::holds;
}

template <class T>
bool satisfies_pose_invariant(const Pose<T>& pose, const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  return pose_fit(pose, bearings, points) == PoseFit::holds;
}

}  // namespace p3p
