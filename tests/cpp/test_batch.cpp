// p3p::solve_batch (batch.hpp) against p3p::solve_checked, instance by instance: the same
// counts, statuses and tangent flags, and the same poses — bit for bit where the lanes
// round as the scalar path does (a build without fused multiply-adds: P3P_NO_FMA_DISPATCH,
// dispatch.hpp), else within 1e-9 (R entrywise, t relative to its largest component) and
// possibly in another order —
// at every lane width this machine runs, on random scenes (60 and 120 degree fields of
// view), on the symmetric layouts the lean path refuses (so that refused lanes sit beside
// answered ones), on input that is no scene at all (random numbers, zeros, NaN, huge and
// tiny scales), for batch sizes that leave a partial group, and for the float rounding of
// every batch. A row's answer does not depend on where it stands in the batch.
#include <p3p/batch.hpp>

#include "check.hpp"
#include "random_rotation.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

using Rows = std::array<p3p::Vec3<double>, 3>;

struct Batch {
  std::vector<Rows> bearings, points;
  void add(const Rows& b, const Rows& X) {
    bearings.push_back(b);
    points.push_back(X);
  }
};

using p3p_test::random_rotation;

// The camera at `centre` seeing world points X, in random camera and world frames.
void add_view(Batch& batch, std::mt19937_64& rng, const Rows& X, const p3p::Vec3<double>& centre) {
  const p3p::Mat3<double> R = random_rotation(rng), S = random_rotation(rng);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const p3p::Vec3<double> shift{u(rng), u(rng), u(rng)};
  Rows b, P;
  for (int i = 0; i < 3; ++i) b[i] = R * (X[i] - centre), P[i] = S * X[i] + shift;
  batch.add(b, P);
}

void random_scenes(Batch& batch, std::mt19937_64& rng, int count, double half_fov_deg) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double cos_max = std::cos(half_fov_deg * M_PI / 180);
  for (int s = 0; s < count; ++s) {
    Rows X;
    for (auto& p : X) {
      const double cz = cos_max + (1 - cos_max) * u(rng), phi = 2 * M_PI * u(rng), sz = std::sqrt(1 - cz * cz);
      p = (1 + 9 * u(rng)) * p3p::Vec3<double>{sz * std::cos(phi), sz * std::sin(phi), cz};
    }
    add_view(batch, rng, X, {0, 0, 0});
  }
}

// Equilateral triangle seen from its axis, isosceles from its symmetry plane, orthogonal
// rays: at delta 0 the lean path refuses most of them.
void symmetric_layouts(Batch& batch, std::mt19937_64& rng, double delta, int count) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < count; ++s) {
    Rows X;
    p3p::Vec3<double> centre{0, 0, 0};
    if (s % 3 == 0) {
      for (int i = 0; i < 3; ++i) X[i] = {std::cos(2 * M_PI * i / 3), std::sin(2 * M_PI * i / 3), 0};
      centre = {0, 0, 0.2 + 3 * u(rng)};
    } else if (s % 3 == 1) {
      const double half = 0.2 + u(rng);
      X = {p3p::Vec3<double>{0, 1 + u(rng), 0}, p3p::Vec3<double>{-half, 0, 0}, p3p::Vec3<double>{half, 0, 0}};
      centre = {0, 2 * u(rng) - 0.5, 0.2 + 3 * u(rng)};
    } else {
      X = {p3p::Vec3<double>{1 + 4 * u(rng), 0, 0}, p3p::Vec3<double>{0, 1 + 4 * u(rng), 0},
           p3p::Vec3<double>{0, 0, 1 + 4 * u(rng)}};
    }
    add_view(batch, rng, X, centre + delta * p3p::Vec3<double>{g(rng), g(rng), g(rng)});
  }
}

// Input that is no scene: uniform numbers at scales 1e-300 ... 1e300, with zeros, NaN and
// infinities mixed in.
void garbage(Batch& batch, std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 19);
  const double scales[] = {1e-300, 1e-150, 1e-20, 1.0, 1e20, 1e150, 1e300};
  for (int s = 0; s < count; ++s) {
    Rows b, X;
    const double sb = scales[s % 7], sx = scales[(s / 7) % 7];
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        b[i][k] = sb * u(rng);
        X[i][k] = sx * u(rng);
        const int special = pick(rng);
        if (special == 0) X[i][k] = 0;
        if (special == 1 && s % 5 == 0) b[i][k] = std::numeric_limits<double>::quiet_NaN();
        if (special == 2 && s % 11 == 0) X[i][k] = std::numeric_limits<double>::infinity();
      }
    }
    batch.add(b, X);
  }
}

// Whether the lanes round as the scalar path does (no contraction into fused multiply-adds
// in either), so that the batch must give solve_checked's bits.
#if defined(P3P_FMA_DISPATCH) || defined(__FMA__)
constexpr bool same_rounding = false;
#else
constexpr bool same_rounding = true;
#endif
// The bound on the difference of two roundings of one pose (far below the accuracy that
// the pose invariant asks for, 1e-9, on every instance of these sets: measured 1e-11).
constexpr double pose_agreement = 1e-9;

template <class T>
bool same_pose(const p3p::Pose<T>& a, const p3p::Pose<T>& b, bool bits) {
  if (bits) return std::memcmp(&a, &b, sizeof a) == 0;
  double size = 0, dt = 0, dR = 0;
  for (int r = 0; r < 3; ++r) {
    size = std::max(size, double(std::fabs(a.t[r])));
    dt = std::max(dt, double(std::fabs(a.t[r] - b.t[r])));
    for (int c = 0; c < 3; ++c) dR = std::max(dR, double(std::fabs(a.R.m[r][c] - b.R.m[r][c])));
  }
  const double tolerance = std::max(pose_agreement, double(p3p::rotation_tolerance<T>()));
  return dR <= tolerance && dt <= tolerance * size;
}

// The same poses: in the same order bit for bit, or else each within the bound of one of
// the other's (rounding may then also take the member of the pencil through another
// root, and the poses come in another order), with the same tangent flags.
template <class T>
bool same_poses(const std::array<p3p::Pose<T>, 4>& a, const std::array<p3p::Pose<T>, 4>& b, const std::array<bool, 4>* ta,
                const std::array<bool, 4>* tb, int n, bool bits) {
  bool used[4] = {false, false, false, false};
  for (int k = 0; k < n; ++k) {
    bool found = false;
    for (int j = 0; j < n && !found; ++j) {
      if (used[j] || (bits && j != k) || (ta && (*ta)[k] != (*tb)[j])) continue;
      found = used[j] = same_pose(a[k], b[j], bits);
    }
    if (!found) return false;
  }
  return true;
}

// Every instance of the batch as solve_checked gives it, at lane width `lanes`, for the
// first n instances.
void compare(const Batch& batch, std::size_t n, int lanes, const char* what) {
  std::vector<std::array<p3p::Pose<double>, 4>> expected(n), got(n);
  std::vector<p3p::Solutions> expected_s(n), got_s(n);
  std::vector<std::array<bool, 4>> expected_t(n), got_t(n);
  for (std::size_t i = 0; i < n; ++i)
    expected_s[i] = p3p::solve_checked(batch.bearings[i], batch.points[i], expected[i], &expected_t[i]);
  p3p::solve_batch(n, batch.bearings.data(), batch.points.data(), got.data(), got_s.data(), got_t.data(), lanes);
  int differ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool same = expected_s[i].count == got_s[i].count && expected_s[i].status == got_s[i].status &&
                      same_poses(expected[i], got[i], &expected_t[i], &got_t[i], got_s[i].count, same_rounding || lanes == 1);
    if (!same && differ++ < 3)
      std::printf("%s, %d lanes: instance %zu: %d poses (status %d) instead of %d (status %d), or other poses\n", what, lanes,
                  i, got_s[i].count, int(got_s[i].status), expected_s[i].count, int(expected_s[i].status));
  }
  CHECK(differ == 0, "%s, %d lanes: %d of %zu instances differ from solve_checked", what, lanes, differ, n);
}

// The same for the float rounding of the batch: solve_checked<float> solves in double and
// rounds each pose once, dropping one that rounding takes out of the invariant.
void compare_float(const Batch& batch, int lanes, const char* what) {
  const std::size_t n = batch.bearings.size();
  std::vector<std::array<p3p::Vec3<float>, 3>> b(n), X(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b[i][r][c] = float(batch.bearings[i][r][c]), X[i][r][c] = float(batch.points[i][r][c]);
  std::vector<std::array<p3p::Pose<float>, 4>> expected(n), got(n);
  std::vector<p3p::Solutions> expected_s(n), got_s(n);
  for (std::size_t i = 0; i < n; ++i) expected_s[i] = p3p::solve_checked(b[i], X[i], expected[i]);
  p3p::solve_batch(n, b.data(), X.data(), got.data(), got_s.data(), nullptr, lanes);
  int differ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool same = expected_s[i].count == got_s[i].count && expected_s[i].status == got_s[i].status &&
                      same_poses(expected[i], got[i], nullptr, nullptr, got_s[i].count, same_rounding || lanes == 1);
    differ += !same;
  }
  CHECK(differ == 0, "%s as float, %d lanes: %d of %zu instances differ from solve_checked", what, lanes, differ, n);
}

// Each row of a batch answered as in a batch of every other size and offset: the first
// rows of the batch (a partial last group) bit for bit as the same rows within the whole.
void rows_independent_of_position(const Batch& batch, int lanes) {
  const std::size_t n = 64;
  std::vector<std::array<p3p::Pose<double>, 4>> whole(n), part(n);
  std::vector<p3p::Solutions> whole_s(n), part_s(n);
  p3p::solve_batch(n, batch.bearings.data(), batch.points.data(), whole.data(), whole_s.data(), nullptr, lanes);
  int differ = 0;
  for (std::size_t offset : {1, 2, 3, 5, 7}) {
    for (std::size_t m : {1, 3, 6, 11}) {
      p3p::solve_batch(m, batch.bearings.data() + offset, batch.points.data() + offset, part.data(), part_s.data(), nullptr, lanes);
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t i = offset + j;
        const bool same = part_s[j].count == whole_s[i].count && part_s[j].status == whole_s[i].status &&
                          same_poses(part[j], whole[i], nullptr, nullptr, part_s[j].count, true);
        differ += !same;
      }
    }
  }
  CHECK(differ == 0, "%d lanes: %d rows answered otherwise at another place in a batch", lanes, differ);
}

}  // namespace

int main() {
  std::mt19937_64 rng(2026);
  Batch scenes, layouts, noise;
  random_scenes(scenes, rng, 20000, 30);
  random_scenes(scenes, rng, 20000, 60);
  for (double delta : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) symmetric_layouts(layouts, rng, delta, 300);
  garbage(noise, rng, 4000);
  std::printf("lanes available: %d\n", p3p::batch_lanes_available());
  for (int lanes : {1, 4, 8}) {
    if (lanes > p3p::batch_lanes_available()) continue;
    compare(scenes, scenes.bearings.size(), lanes, "random scenes");
    compare(layouts, layouts.bearings.size(), lanes, "symmetric layouts");
    compare(noise, noise.bearings.size(), lanes, "no scenes");
    for (std::size_t n : {0, 1, 3, 5, 7, 9, 13}) compare(scenes, n, lanes, "a partial group");
    compare_float(scenes, lanes, "random scenes");
    compare_float(layouts, lanes, "symmetric layouts");
    compare_float(noise, lanes, "no scenes");
    rows_independent_of_position(scenes, lanes);
  }
  if (p3p_test::failures == 0) std::printf("all passed\n");
  return p3p_test::failures == 0 ? 0 : 1;
}
