// p3p::certify_under_noise with noise.hpp as the only include: noise {0, 0} is certify();
// a count certified under noise is certify()'s count of every perturbed instance that
// certify() itself certifies (random and adversarial perturbations within the noise, on
// random scenes); most random 60 degree scenes are certified at 1e-5 rad; the danger
// cylinder, a camera near the plane of a depth's zero and invalid noise are critical with
// their reasons; the discs hold the true camera's (x, y).
#include <p3p/noise.hpp>

#include "check.hpp"

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using V = p3p::Vec3<double>;
using Rows = std::array<V, 3>;

struct Scene {
  Rows b, X;
};

// The sweep's distribution (src/p3p/_sweep.cpp): bearings uniform on the cap of half-angle
// fov/2 about +z, depths uniform in [1, 10], camera at the origin with R = I.
Scene random_scene(std::mt19937_64& rng, double fov_deg) {
  std::uniform_real_distribution<double> uni(0, 1);
  const double cos_max = std::cos(fov_deg * M_PI / 360);
  Scene s;
  for (int i = 0; i < 3; ++i) {
    const double cz = cos_max + (1 - cos_max) * uni(rng), phi = 2 * M_PI * uni(rng);
    const double sz = std::sqrt(1 - cz * cz);
    s.b[i] = {sz * std::cos(phi), sz * std::sin(phi), cz};
    s.X[i] = (1 + 9 * uni(rng)) * s.b[i];
  }
  return s;
}

// v turned by the angle t towards the unit direction d (d not parallel to v).
V turned(const V& v, const V& d, double t) {
  const V u = p3p::normalized(v);
  const V w = p3p::normalized(d - p3p::dot(d, u) * u);
  return std::cos(t) * u + std::sin(t) * w;
}

// A perturbation of the bearings, each by an angle below sigma: kind 0 random directions,
// 1 each bearing away from the others' mean, 2 towards it, 3 the first two apart.
Rows perturbed(const Rows& b, double sigma, int kind, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uni(0, 1);
  const double t = sigma * (1 - 1e-6);  // within sigma after rounding
  Rows out = b;
  for (int i = 0; i < 3; ++i) {
    const V mean = b[(i + 1) % 3] + b[(i + 2) % 3];
    V d{gauss(rng), gauss(rng), gauss(rng)};
    double angle = t * uni(rng);
    if (kind == 1) d = -1.0 * mean, angle = t;
    if (kind == 2) d = mean, angle = t;
    if (kind == 3) d = i == 0 ? -1.0 * b[1] : (i == 1 ? -1.0 * b[0] : d), angle = t;
    out[i] = turned(b[i], d, angle);
  }
  return out;
}

void zero_noise_is_certify() {
  std::mt19937_64 rng(3);
  for (int it = 0; it < 2000; ++it) {
    const Scene s = random_scene(rng, 60);
    const p3p::Certificate a = p3p::certify(s.b, s.X), b = p3p::certify_under_noise(s.b, s.X, {});
    CHECK(a.count == b.count && a.reason == b.reason && a.status == b.status, "noise 0 differs from certify (scene %d)", it);
  }
}

// The soundness check: every perturbed instance that certify() certifies has the count.
void sound_on_random_scenes(double fov, double sigma, int n, int& certified) {
  std::mt19937_64 rng(11);
  certified = 0;
  int compared = 0;
  for (int it = 0; it < n; ++it) {
    const Scene s = random_scene(rng, fov);
    const p3p::Certificate c = p3p::certify_under_noise(s.b, s.X, {sigma, 0});
    if (!c.certified()) continue;
    ++certified;
    const p3p::Certificate centre = p3p::certify(s.b, s.X);
    CHECK(!centre.certified() || centre.count == c.count, "centre count %d, noise count %d", centre.count, c.count);
    for (int k = 0; k < 8; ++k) {
      const Rows b = perturbed(s.b, sigma, k % 4, rng);
      const p3p::Certificate e = p3p::certify(b, s.X);
      if (!e.certified()) continue;
      ++compared;
      CHECK(e.count == c.count, "fov %g sigma %g scene %d kind %d: perturbed count %d, certified %d", fov, sigma, it, k % 4,
            e.count, c.count);
    }
  }
  CHECK(compared > 0, "nothing compared");
}

void sound_and_useful() {
  int certified = 0;
  sound_on_random_scenes(60, 1e-5, 2000, certified);
  std::printf("60 deg, 1e-5 rad: %d of 2000 certified\n", certified);
  CHECK(certified >= 1800, "only %d of 2000 random 60 degree scenes certified at 1e-5", certified);
  for (double sigma : {1e-4, 1e-3, 1e-2}) {
    sound_on_random_scenes(60, sigma, 1000, certified);
    std::printf("60 deg, %g rad: %d of 1000 certified\n", sigma, certified);
  }
  sound_on_random_scenes(120, 1e-4, 1000, certified);
  // Large noise near critical configurations: perturbations do cross the boundary here, so
  // the comparisons above do test something.
  sound_on_random_scenes(20, 3e-3, 2000, certified);
  std::printf("20 deg, 3e-3 rad: %d of 2000 certified\n", certified);
}

// The comparison has teeth: perturbations 16 times larger than the certified noise do
// change the count of some certified scenes (so the check above can fail).
void larger_perturbations_change_counts() {
  std::mt19937_64 rng(13);
  int differ = 0;
  for (int it = 0; it < 1000; ++it) {
    const Scene s = random_scene(rng, 60);
    const p3p::Certificate c = p3p::certify_under_noise(s.b, s.X, {1e-3, 0});
    if (!c.certified()) continue;
    for (int k = 0; k < 20; ++k) {
      const p3p::Certificate e = p3p::certify(perturbed(s.b, 16e-3, k % 4, rng), s.X);
      differ += e.certified() && e.count != c.count;
    }
  }
  CHECK(differ > 0, "no perturbation 16 times the noise changed a count");
}

// The danger cylinder (README): camera at (3, -4, 7) above the circumcircle, R = I.
void danger_cylinder() {
  const Rows X = {V{5, 0, 0}, V{0, 5, 0}, V{-3, 4, 0}};
  const V c{3, -4, 7};
  Rows b;
  for (int i = 0; i < 3; ++i) b[i] = p3p::normalized(X[i] - c);
  const p3p::Certificate cert = p3p::certify_under_noise(b, X, {1e-9, 0});
  CHECK(!cert.certified() && cert.reason == p3p::Critical::near_double, "danger cylinder at 1e-9: count %d reason %d",
        cert.count, int(cert.reason));
}

// A camera next to A (its depth near 0): point noise larger than that distance reaches a
// zero depth (or a double root on the way), so the certificate is critical.
void depth_near_zero() {
  const Rows X = {V{0, 0, 0}, V{1, 0, 0}, V{0, 1, 0}};
  const V c{1e-7, 2e-7, -1e-7};  // next to A
  Rows b;
  for (int i = 0; i < 3; ++i) b[i] = X[i] - c;
  const p3p::Certificate far = p3p::certify_under_noise(b, X, {0, 1e-6});
  CHECK(!far.certified() && (far.reason == p3p::Critical::depth_near_zero || far.reason == p3p::Critical::near_double),
        "a camera next to A within the point noise: count %d reason %d", far.count, int(far.reason));
}

void invalid_noise_and_input() {
  const Rows X = {V{0, 0, 4}, V{1, 0, 5}, V{0, 1, 6}};
  CHECK(p3p::certify_under_noise(X, X, {-1, 0}).reason == p3p::Critical::invalid_input, "negative noise");
  CHECK(p3p::certify_under_noise(X, X, {NAN, 0}).reason == p3p::Critical::invalid_input, "NaN noise");
  const Rows Y = {V{0, 0, 4}, V{0, 0, 4}, V{0, 1, 6}};
  const p3p::Certificate c = p3p::certify_under_noise(X, Y, {1e-6, 0});
  CHECK(c.reason == p3p::Critical::invalid_input && c.status == p3p::Status::coincident_points, "coincident points");
  const p3p::Certificate ok = p3p::certify_under_noise(X, X, {1e-6, 1e-6});
  CHECK(ok.certified() && ok.count == p3p::certify(X, X).count, "the quick-start scene under noise: %d", ok.count);
  // Point noise larger than a side: a side may vanish.
  CHECK(!p3p::certify_under_noise(X, X, {0, 10}).certified(), "point noise larger than the triangle");
}

// The true camera's depths, in a disc's chart, lie in a physical disc.
void discs_hold_the_truth() {
  std::mt19937_64 rng(5);
  for (int it = 0; it < 500; ++it) {
    const Scene s = random_scene(rng, 60);
    p3p::NoiseSolutions S;
    if (!p3p::certify_under_noise(s.b, s.X, {1e-6, 0}, &S).certified()) continue;
    const double depth[3] = {p3p::norm(s.X[0]), p3p::norm(s.X[1]), p3p::norm(s.X[2])};
    bool found = false;
    for (int k = 0; k < S.n; ++k) {
      const p3p::NoiseDisc& d = S.disc[k];
      bool inside = d.kind == p3p::DiscKind::physical;
      for (int i = 0; i < 3; ++i) inside = inside && std::fabs(d.re[i] - depth[i] / depth[d.chart]) <= d.radius + 1e-9;
      found = found || inside;
    }
    CHECK(found, "the true depths in no physical disc (scene %d)", it);
  }
}

}  // namespace

int main() {
  zero_noise_is_certify();
  sound_and_useful();
  larger_perturbations_change_counts();
  danger_cylinder();
  depth_near_zero();
  invalid_noise_and_input();
  discs_hold_the_truth();
  if (p3p_test::failures) std::printf("%d failures\n", p3p_test::failures);
  else std::printf("test_noise: all passed\n");
  return p3p_test::failures ? 1 : 0;
}
