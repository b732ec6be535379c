// p3p/boxes.hpp — verified boxes to poses: the poses of a certificate's physical
// solutions (certify.hpp's boxes, refined), checked as the lean path checks its own.
//
// Contract. certified_boxes(bearings, points, poses, C) gives the certificate of certify()
// in working precision (and with the pencil in double-double where double's rounding stood
// in the way) and, on a certified instance that needed no rescaling, one pose per verified
// physical box (C.poses, or -1). certified_poses_in_double_double does the same for the
// proof in double-double; poses_in_double_double checks those poses against the pose
// invariant; poses_matched_to_boxes assigns another solver's poses to the boxes. solve.hpp
// and solve_certified.hpp take their certified poses from here, so that a certificate and
// the poses it comes with are one computation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "p3p/certify.hpp"
#include "p3p/dispatch.hpp"
#include "p3p/generic.hpp"
#include "p3p/inline.hpp"
#include "p3p/input.hpp"
#include "p3p/invariant.hpp"
#include "p3p/pencil.hpp"
#include "p3p/pose.hpp"

namespace p3p::detail {

// The poses of the physical boxes of a certificate computed with certify_pencil<true> on the
// pencil P (built with its pose part) of the instance with world points `points`, as in the
// lean path (generic.hpp): the rotation certified by the residual, else (a depth far below
// the largest, or a far camera whose residual is above that bound) the invariant's full
// check. Returns their number, or -1 if one fails (the caller then keeps another solver's
// poses).
// The refined depths of the physical boxes of `found`, oriented positive (a box's point of
// P^2 has either sign); returns their number.
template <class T>
P3P_INLINE int physical_depths(const Verified<T>& found, std::array<Vec3<T>, 4>& u) {
  int n = 0;
  for (int k = 0; k < found.n; ++k)
    if (found[k].sign == 1) u[n++] = found[k].refined_u.x > T(0) ? found[k].refined_u : T(-1) * found[k].refined_u;
  return n;
}

template <class T>
P3P_INLINE int poses_of_boxes(const Pencil<T>& P, const Verified<T>& found, const std::array<Vec3<T>, 3>& bearings,
                   const std::array<Vec3<T>, 3>& points, std::array<Pose<T>, 4>& cam_from_world) {
  using std::sqrt;
  const T rotation_residual = residual_for_rotation(P, rotation_tolerance<T>());
  // As in the lean path (lean::far_coordinates): beyond 1e8 scene sizes the depths may sink
  // below the rounding of R X + t, and only the whole invariant says whether they do
  // (found by the fuzzer: points 7e-9 from the origin and 1.6e-23 apart,
  // tests/fuzz/regressions/boxes_of_far_coordinates).
  const bool near_coordinates = max_abs3(points[0]) <= T(lean::far_coordinates) * sqrt(P.scale);
  std::array<Vec3<T>, 4> depths;
  physical_depths(found, depths);
  int n = 0;
  for (int k = 0; k < found.n; ++k) {
    const Enclosure<T>& e = found[k];
    if (e.sign != 1) continue;
    const Vec3<T>& u = depths[n];
    const T u_min = std::min(u.x, std::min(u.y, u.z)), u_max = std::max(u.x, std::max(u.y, u.z));
    const bool cheap = near_coordinates && e.refined_err + rounding_floor(T(1) + dot(u, u)) <= rotation_residual &&
                       u_min >= T(lean::depth_near_zero) * u_max;
    const bool ok = u_min > T(0) && pose_from_depths(P, u, points[0], cam_from_world[n]) &&
                    (cheap || satisfies_pose_invariant(cam_from_world[n], bearings, points));
    if (!ok) return -1;
    ++n;
  }
  return n;
}


// The certificate and, on a certified instance that needed no rescaling, the poses of its
// verified physical solutions (poses_of_boxes): `poses` is their number, or -1 where the
// certificate is critical, the input was rescaled or a pose failed its checks (the
// complete solver then answers). P is the pencil the certificate was computed on.
template <class T>
struct CertifiedBoxes {
  Certificate cert;
  Pencil<T> P;
  bool rescaled = false;
  int poses = -1;
};

template <class T>
P3P_INLINE void certified_boxes_body(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                     std::array<Pose<T>, 4>& cam_from_world, CertifiedBoxes<T>& C) {
  Verified<T> found;
  C.cert = certify_with<true>(bearings, points, found, C.P, C.rescaled);
  if (!C.cert.certified()) certify_with_wide_pencil<true>(bearings, points, C.P, found, C.cert);
  if (!C.cert.certified() || C.rescaled) return;
  const int n = poses_of_boxes(C.P, found, bearings, points, cam_from_world);
  if (n == C.cert.count) C.poses = n;
}

#ifdef P3P_FMA_DISPATCH
// The same compiled for AVX2 and FMA (dispatch.hpp; the bounds hold as for certify_avx2_fma).
P3P_TARGET_AVX2_FMA inline void certified_boxes_avx2_fma(const std::array<Vec3<double>, 3>& bearings,
                                                         const std::array<Vec3<double>, 3>& points,
                                                         std::array<Pose<double>, 4>& cam_from_world,
                                                         CertifiedBoxes<double>& C) {
  certified_boxes_body(bearings, points, cam_from_world, C);
}
#endif

template <class T>
void certified_boxes_default(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                             std::array<Pose<T>, 4>& cam_from_world, CertifiedBoxes<T>& C) {
  certified_boxes_body(bearings, points, cam_from_world, C);
}

template <class T>
P3P_INLINE void certified_boxes(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                std::array<Pose<T>, 4>& cam_from_world, CertifiedBoxes<T>& C) {
#ifdef P3P_FMA_DISPATCH
  if constexpr (std::is_same<T, double>::value) {
    if (cpu_has_avx2_fma()) return certified_boxes_avx2_fma(bearings, points, cam_from_world, C);
  }
#endif
  certified_boxes_default(bearings, points, cam_from_world, C);
}

// certify_in_double_double with the poses of its verified physical solutions (built in
// double-double from the refined depths and rounded to T; the caller checks them against
// the pose invariant in T) for the complete solver's careful path (solve.hpp), on the
// rescaled instance N as given. Returns the certified count (or -1); `poses_found` is the
// number of poses written, or -1 if one could not be built.
template <class T>
P3P_COLD int certified_poses_in_double_double(const NormalizedInstance<T>& N, std::array<Pose<T>, 4>& poses, int& poses_found) {
  poses_found = -1;
  if constexpr (std::is_same<T, double>::value) {
    WideCertificate W;
    certify_widened<true>(N, W);
    const Certificate& cert = W.cert;
    if (!cert.certified()) return -1;
    const Pencil<ddouble>& P = W.P;
    const Verified<ddouble>& found = W.found;
    const std::array<Vec3<ddouble>, 3>& X = W.points;
    std::array<Vec3<ddouble>, 4> depths;
    const int boxes = physical_depths(found, depths);
    int n = 0;
    for (; n < boxes; ++n) {
      const Vec3<ddouble>& u = depths[n];
      Pose<ddouble> wide;
      if (!(std::min(u.x, std::min(u.y, u.z)) > ddouble(0)) || !pose_from_depths(P, u, X[0], wide)) return cert.count;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) poses[n].R.m[r][c] = double(wide.R.m[r][c]);
        poses[n].t[r] = double(wide.t[r]);
      }
    }
    poses_found = n;
    return cert.count;
  } else {
    (void)N, (void)poses;
    return -1;
  }
}

// One pose per physical box of the certificate `found` (certify_pencil<true>), chosen among
// the complete solver's poses that pass the invariant (`passes`): each pose goes to the box
// whose depth ratios are nearest its own (max-norm, depths over their largest), and each
// box keeps its nearest pose. Returns the number of poses written to `out` when every box
// has one, else -1. For a solver that found a solution twice, or a spurious one beside the
// proved ones, where the boxes' own poses fail the invariant (a camera 1e12 away from
// points 6e8 apart, found by the fuzzer: tests/fuzz/regressions/repeated_pose_of_a_far_camera*).
template <class T>
int poses_matched_to_boxes(const Verified<T>& found, const NormalizedInstance<T>& N, const std::array<Pose<T>, 4>& poses,
                           const bool* passes, int m, std::array<Pose<T>, 4>& out) {
  std::array<Vec3<T>, 4> box_ratios;
  const int boxes = physical_depths(found, box_ratios);
  for (int j = 0; j < boxes; ++j) box_ratios[j] = (T(1) / max_abs3(box_ratios[j])) * box_ratios[j];
  std::array<int, 4> best{-1, -1, -1, -1};
  std::array<T, 4> best_distance{};
  for (int k = 0; k < m; ++k) {
    if (!passes[k]) continue;
    Vec3<T> l;
    for (int i = 0; i < 3; ++i) l[i] = norm(poses[k].cam_from_world(N.points[i]));
    l = (T(1) / max_abs3(l)) * l;
    int nearest = -1;
    T nearest_distance = std::numeric_limits<T>::infinity();
    for (int j = 0; j < boxes; ++j) {
      const T d = max_abs3(l - box_ratios[j]);
      if (d < nearest_distance) nearest = j, nearest_distance = d;
    }
    if (nearest >= 0 && (best[nearest] < 0 || nearest_distance < best_distance[nearest]))
      best[nearest] = k, best_distance[nearest] = nearest_distance;
  }
  for (int j = 0; j < boxes; ++j) {
    if (best[j] < 0) return -1;
    out[j] = poses[best[j]];
  }
  return boxes;
}

// The poses of a valid instance (one that passed input_status) whose certificate in
// working precision is critical (two solutions closer than double can separate, ~1e-6, or
// the cubic's discriminant within its bound): the proof in double-double and its poses
// (certified_poses_in_double_double, as the careful path's fallback), each checked against
// the pose invariant. Returns their number and sets `wide` to that certificate, or returns
// -1 (the proof fails too, or a pose fails the invariant).
template <class T>
P3P_COLD int poses_in_double_double(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points,
                                    std::array<Pose<T>, 4>& cam_from_world, Certificate& wide) {
  const NormalizedInstance<T> N = normalized_instance(bearings, points);
  std::array<Pose<T>, 4> poses;
  int found = -1;
  const int count = certified_poses_in_double_double(N, poses, found);
  if (count < 0 || found != count) return -1;
  for (int k = 0; k < count; ++k) {
    cam_from_world[k] = pose_of_given(N, poses[k]);
    if (!satisfies_pose_invariant(cam_from_world[k], bearings, points)) return -1;
  }
  wide.count = count;
  wide.reason = Critical::none;
  wide.status = Status::ok;
  return count;
}

}  // namespace p3p::detail
