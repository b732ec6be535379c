// p3p/batch.hpp — p3p::solve_batch: many instances at once, the lean path in SIMD lanes.
//
// Contract.
//   void p3p::solve_batch(n, bearings_in_cam, points_in_world, cam_from_world, solutions,
//                         tangent = nullptr, lanes = 0)
// solves instances 0..n (rows A, B, C of bearings in the camera frame and points in the
// world frame, double or float) and writes for each what p3p::solve_checked writes: its poses
// cam_from_world[i][0..count) (lambda x = R X + t, lambda > 0), its Solutions (count,
// status) and, if given, its tangent flags: the same counts, statuses and flags, and the
// same poses to rounding (bit for bit in a build without fused multiply-adds,
// P3P_NO_FMA_DISPATCH; within 1e-9 otherwise, where the lanes and the scalar path each
// contract their own products, and then possibly in another order, where rounding takes
// the member of the pencil through another root: dispatch.hpp; tests/cpp/test_batch.cpp
// checks both). So the
// batch is exactly as complete as solve(): every instance the lean path refuses is solved
// by the scalar complete solver. A row's answer depends on that row alone (and the lane
// width), not on its place in the batch.
//
// Method: groups of `lanes` consecutive instances run through the lean path of generic.hpp
// with one instance per lane of a SIMD register (batch_lanes.hpp: structure of arrays, the
// scalar path's operations in its order, branches as masks); the lanes it refuses go to
// solve_checked, and the last n mod lanes instances run as one more group, padded. The
// instruction set is chosen at run time: 8 lanes with AVX-512F, 4 with AVX2 (and FMA where
// the build dispatches to it), else (or with another compiler than GCC, or off x86-64)
// every instance through solve_checked. `lanes` = 1, 4 or 8 asks for that width (no wider
// than batch_lanes_available(); 0 takes the widest), for tests and benchmarks.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <type_traits>

#include "p3p/dispatch.hpp"
#include "p3p/input.hpp"
#include "p3p/invariant.hpp"
#include "p3p/pose.hpp"
#include "p3p/solve.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define P3P_BATCH_X86 1
#include <immintrin.h>

#pragma GCC push_options
#ifdef P3P_FMA_DISPATCH
#pragma GCC target("avx2,fma")
#else
#pragma GCC target("avx2")
#endif
#define P3P_LANES 4
#define P3P_LANES_NS lanes4
#include "p3p/batch_lanes.hpp"
#undef P3P_LANES_NS
#undef P3P_LANES
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f")
#ifndef P3P_FMA_DISPATCH
// AVX-512F has fused multiply-adds of its own: no contraction, as in the scalar build.
#pragma GCC optimize("fp-contract=off")
#endif
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"  // _mm512_sqrt_pd's undefined pass-through operand
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#define P3P_LANES 8
#define P3P_LANES_NS lanes8
#include "p3p/batch_lanes.hpp"
#undef P3P_LANES_NS
#undef P3P_LANES
#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif

namespace p3p {

// The widest lane count this machine and build can run: 8 (AVX-512F), 4 (AVX2, with FMA
// where the build dispatches to it: dispatch.hpp) or 1.
inline int batch_lanes_available() {
#ifdef P3P_BATCH_X86
  static const int lanes = [] {
#ifdef P3P_FMA_DISPATCH
    const bool four = detail::cpu_has_avx2_fma();
#else
    const bool four = __builtin_cpu_supports("avx2");
#endif
    return __builtin_cpu_supports("avx512f") ? 8 : (four ? 4 : 1);
  }();
  return lanes;
#else
  return 1;
#endif
}

namespace detail {

static_assert(sizeof(std::array<Vec3<double>, 3>) == 9 * sizeof(double), "rows of 9 contiguous doubles");
static_assert(sizeof(std::array<Vec3<float>, 3>) == 9 * sizeof(float), "rows of 9 contiguous floats");
static_assert(sizeof(std::array<Pose<double>, 4>) == 4 * sizeof(Pose<double>), "four contiguous poses");

#ifdef P3P_BATCH_X86
// The lanes' kernel at width `lanes` on rows of 9 doubles.
template <int lanes>
inline void run_lanes(const double* bearings, const double* points, Pose<double>* out, int* counts) {
  if constexpr (lanes == 8) {
    lanes8::solve_lanes(bearings, points, out, counts);
  } else {
    lanes4::solve_lanes(bearings, points, out, counts);
  }
}

// Row i through solve_checked (a row the lanes refused: cold, out of the lanes' loop).
template <class T>
P3P_COLD void solve_refused_row(std::size_t i, const std::array<Vec3<T>, 3>* bearings, const std::array<Vec3<T>, 3>* points,
                                std::array<Pose<T>, 4>* cam_from_world, Solutions* solutions, std::array<bool, 4>* tangent) {
  solutions[i] = solve_checked(bearings[i], points[i], cam_from_world[i], tangent ? &tangent[i] : nullptr);
}

// Row i through solve_checked where the lanes refused it (count < 0): true, else false.
template <class T>
P3P_INLINE bool solved_if_refused(int count, std::size_t i, const std::array<Vec3<T>, 3>* bearings,
                                  const std::array<Vec3<T>, 3>* points, std::array<Pose<T>, 4>* cam_from_world,
                                  Solutions* solutions, std::array<bool, 4>* tangent) {
  if (count >= 0) return false;
  solve_refused_row(i, bearings, points, cam_from_world, solutions, tangent);
  return true;
}

// One group of `lanes` instances from `first`: the lanes' answers, the refused lanes
// through solve_checked.
template <int lanes>
inline void solve_group(std::size_t first, const std::array<Vec3<double>, 3>* bearings, const std::array<Vec3<double>, 3>* points,
                        std::array<Pose<double>, 4>* cam_from_world, Solutions* solutions, std::array<bool, 4>* tangent) {
  int counts[lanes];
  run_lanes<lanes>(reinterpret_cast<const double*>(bearings + first), reinterpret_cast<const double*>(points + first),
                   reinterpret_cast<Pose<double>*>(cam_from_world + first), counts);
  for (int l = 0; l < lanes; ++l) {
    const std::size_t i = first + l;
    if (solved_if_refused(counts[l], i, bearings, points, cam_from_world, solutions, tangent)) continue;
    solutions[i].count = counts[l];
    solutions[i].status = counts[l] > 0 ? Status::ok : Status::no_solution;
    solutions[i].boundary = {};
    if (tangent) tangent[i].fill(false);
  }
}

// float rows as solve_checked<float> takes them (solve.hpp): widened to double exactly,
// solved there (the lanes here), each pose rounded to float once and kept only if it
// passes the pose invariant in float (else dropped, and the status says unresolved).
template <int lanes>
inline void solve_group(std::size_t first, const std::array<Vec3<float>, 3>* bearings, const std::array<Vec3<float>, 3>* points,
                        std::array<Pose<float>, 4>* cam_from_world, Solutions* solutions, std::array<bool, 4>* tangent) {
  double b[9 * lanes], X[9 * lanes];
  for (int l = 0; l < lanes; ++l) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        b[9 * l + 3 * r + c] = bearings[first + l][r][c];
        X[9 * l + 3 * r + c] = points[first + l][r][c];
      }
    }
  }
  Pose<double> wide[4 * lanes];
  int counts[lanes];
  run_lanes<lanes>(b, X, wide, counts);
  for (int l = 0; l < lanes; ++l) {
    const std::size_t i = first + l;
    if (solved_if_refused(counts[l], i, bearings, points, cam_from_world, solutions, tangent)) continue;
    int n = 0;
    bool dropped = false;
    solutions[i].boundary = {};
    for (int k = 0; k < counts[l]; ++k) {
      Pose<float> pose;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) pose.R.m[r][c] = static_cast<float>(wide[4 * l + k].R.m[r][c]);
        pose.t[r] = static_cast<float>(wide[4 * l + k].t[r]);
      }
      const PoseFit fit = pose_fit(pose, bearings[i], points[i]);
      if (fit == PoseFit::fails) {
        dropped = true;
        continue;
      }
      solutions[i].boundary[n] = fit == PoseFit::boundary;
      cam_from_world[i][n++] = pose;
    }
    solutions[i].count = n;
    solutions[i].status = dropped ? Status::unresolved : (n > 0 ? Status::ok : Status::no_solution);
    if (tangent) tangent[i].fill(false);
  }
}

// The last n - first (< lanes) instances as a full group, the missing lanes filled with
// copies of the last instance: every row goes through the lanes wherever it stands in the
// batch, so that its answer does not depend on how the rows were split into batches
// (where the lanes round differently from solve(): dispatch.hpp).
template <int lanes, class T>
inline void solve_last_group(std::size_t first, std::size_t n, const std::array<Vec3<T>, 3>* bearings,
                             const std::array<Vec3<T>, 3>* points, std::array<Pose<T>, 4>* cam_from_world,
                             Solutions* solutions, std::array<bool, 4>* tangent) {
  std::array<Vec3<T>, 3> b[lanes], X[lanes];
  std::array<Pose<T>, 4> poses[lanes];
  Solutions solved[lanes];
  std::array<bool, 4> tangents[lanes];
  for (int l = 0; l < lanes; ++l) {
    const std::size_t i = first + l < n ? first + l : n - 1;
    b[l] = bearings[i];
    X[l] = points[i];
  }
  solve_group<lanes>(0, b, X, poses, solved, tangent ? tangents : nullptr);
  for (std::size_t i = first; i < n; ++i) {
    cam_from_world[i] = poses[i - first];
    solutions[i] = solved[i - first];
    if (tangent) tangent[i] = tangents[i - first];
  }
}
#endif

}  // namespace detail

// T = double or float (float rows are solved in double and rounded, as solve_checked does).
template <class T>
inline void solve_batch(std::size_t n, const std::array<Vec3<T>, 3>* bearings_in_cam,
                        const std::array<Vec3<T>, 3>* points_in_world, std::array<Pose<T>, 4>* cam_from_world,
                        Solutions* solutions, std::array<bool, 4>* tangent = nullptr, int lanes = 0) {
  static_assert(std::is_same<T, double>::value || std::is_same<T, float>::value, "p3p::solve_batch takes double or float rows");
  const int available = batch_lanes_available();
  const int width = lanes <= 0 || lanes > available ? available : (lanes >= 8 ? 8 : (lanes >= 4 ? 4 : 1));
  std::size_t i = 0;
#ifdef P3P_BATCH_X86
  if (width == 8) {
    for (; i + 8 <= n; i += 8) detail::solve_group<8>(i, bearings_in_cam, points_in_world, cam_from_world, solutions, tangent);
    if (i < n) detail::solve_last_group<8>(i, n, bearings_in_cam, points_in_world, cam_from_world, solutions, tangent);
    return;
  }
  if (width == 4) {
    for (; i + 4 <= n; i += 4) detail::solve_group<4>(i, bearings_in_cam, points_in_world, cam_from_world, solutions, tangent);
    if (i < n) detail::solve_last_group<4>(i, n, bearings_in_cam, points_in_world, cam_from_world, solutions, tangent);
    return;
  }
#else
  (void)width;
#endif
  for (; i < n; ++i)
    solutions[i] = solve_checked(bearings_in_cam[i], points_in_world[i], cam_from_world[i], tangent ? &tangent[i] : nullptr);
}

}  // namespace p3p
