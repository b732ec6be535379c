// p3p::solve_batch (batch.hpp) against p3p::solve_checked, instance by instance: the same
// counts, statuses, tangent flags and poses, bit for bit, at every lane width this machine
// runs, on random scenes (60 and 120 degree fields of view), on the symmetric layouts the
// lean path refuses (so that refused lanes sit beside answered ones), on input that is no
// scene at all (random numbers, zeros, NaN, huge and tiny scales), for batch sizes that
// leave a partial group, and for the float rounding of every batch.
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
    bool same = expected_s[i].count == got_s[i].count && expected_s[i].status == got_s[i].status;
    for (int k = 0; same && k < expected_s[i].count; ++k) {
      same = std::memcmp(&expected[i][k], &got[i][k], sizeof(p3p::Pose<double>)) == 0 && expected_t[i][k] == got_t[i][k];
    }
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
    bool same = expected_s[i].count == got_s[i].count && expected_s[i].status == got_s[i].status;
    for (int k = 0; same && k < expected_s[i].count; ++k)
      same = std::memcmp(&expected[i][k], &got[i][k], sizeof(p3p::Pose<float>)) == 0;
    differ += !same;
  }
  CHECK(differ == 0, "%s as float, %d lanes: %d of %zu instances differ from solve_checked", what, lanes, differ, n);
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
  }
  if (p3p_test::failures == 0) std::printf("all passed\n");
  return p3p_test::failures == 0 ? 0 : 1;
}
