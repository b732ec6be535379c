// _sweep — the inner loop of p3p.sweep: random scenes drawn and certified in C++, so a sweep
// runs at the certificate's own rate.
//
// Sample i of a sweep with seed s is drawn from SplitMix64 started at mix(s, i): a sample
// depends on (s, i) alone, so chunks, threads and Dask workers all give identical
// aggregates. The scene distribution is p3p.scenes.random_scene's up to a rigid motion of
// the world (which changes no count): bearings uniform on the spherical cap of half-angle
// fov/2 about +z, depths uniform in [depth_min, depth_max], world points depth * bearing.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <vector>

#include "p3p/certify.hpp"
#include "p3p/noise.hpp"
#include "p3p/random.hpp"
#include "p3p/ransac.hpp"
#include "threads.hpp"

namespace nb = nanobind;

namespace {

using Rng = p3p::SplitMix64;  // random.hpp's

Rng sample_rng(std::uint64_t seed, std::uint64_t index) {
  Rng r{seed * 0xd1b54a32d192ed03ULL ^ index};
  r.next();  // decorrelate neighbouring indices
  return r;
}

struct Scene {
  std::array<p3p::Vec3<double>, 3> bearings, points;
};

// A uniform point of the circle by rejection (no trigonometry), then of the cap; each
// 64-bit draw gives two 32-bit uniforms (resolution 2^-32, ample for a sample).
Scene draw(std::uint64_t seed, std::uint64_t index, double cos_max, double dmin, double dmax) {
  constexpr double half = 0x1.0p-32;
  Rng rng = sample_rng(seed, index);
  Scene s;
  for (int i = 0; i < 3; ++i) {
    const std::uint64_t u = rng.next();
    const double cz = cos_max + (1 - cos_max) * (double(u & 0xffffffffULL) * half);
    const double depth = dmin + (dmax - dmin) * (double(u >> 32) * half);
    double x, y, r2;
    do {
      const std::uint64_t v = rng.next();
      x = double(v & 0xffffffffULL) * (2 * half) - 1;
      y = double(v >> 32) * (2 * half) - 1;
      r2 = x * x + y * y;
    } while (!(r2 > 0 && r2 <= 1));
    const double k = std::sqrt((1 - cz * cz) / r2);
    s.bearings[i] = {k * x, k * y, cz};
    s.points[i] = depth * s.bearings[i];
  }
  return s;
}

void check_arguments(double fov_deg, double dmin, double dmax, std::int64_t n) {
  if (!(fov_deg > 0 && fov_deg < 180)) throw std::invalid_argument("fov must be in (0, 180) degrees");
  if (!(dmin > 0 && dmax >= dmin && std::isfinite(dmax))) throw std::invalid_argument("depths must satisfy 0 < min <= max");
  if (n < 0) throw std::invalid_argument("n must be >= 0");
}

// Samples start .. start + n - 1 as (bearings (n,3,3), points (n,3,3)).
nb::tuple random_scenes(std::uint64_t seed, std::int64_t start, std::int64_t n, double fov_deg, double dmin, double dmax) {
  check_arguments(fov_deg, dmin, dmax, n);
  const double cos_max = std::cos(fov_deg * M_PI / 360);
  auto* b = new double[size_t(n) * 9];
  auto* X = new double[size_t(n) * 9];
  for (std::int64_t i = 0; i < n; ++i) {
    const Scene s = draw(seed, std::uint64_t(start + i), cos_max, dmin, dmax);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b[9 * i + 3 * r + c] = s.bearings[r][c], X[9 * i + 3 * r + c] = s.points[r][c];
  }
  nb::capsule ob(b, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  nb::capsule ox(X, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  const size_t shape[3] = {size_t(n), 3, 3};
  return nb::make_tuple(nb::ndarray<nb::numpy, double>(b, 3, shape, ob), nb::ndarray<nb::numpy, double>(X, 3, shape, ox));
}

// Samples start .. start + n - 1 drawn and certified: (counts (5,) int64: certified 0..4
// physical solutions, reasons (7,) int64 per p3p::Critical, critical (m,) int64: the
// indices of the critical samples, for the exact fallback).
nb::tuple certify_random_chunk(std::uint64_t seed, std::int64_t start, std::int64_t n, double fov_deg, double dmin, double dmax,
                               int threads) {
  check_arguments(fov_deg, dmin, dmax, n);
  const double cos_max = std::cos(fov_deg * M_PI / 360);
  std::array<std::int64_t, 5> counts{};
  std::array<std::int64_t, p3p::critical_count> reasons{};
  std::vector<std::int64_t> critical;
  std::mutex merge;
  {
    nb::gil_scoped_release release;
    p3p_bindings::parallel_for(size_t(n), threads, [&](size_t begin, size_t end) {
      std::array<std::int64_t, 5> c{};
      std::array<std::int64_t, p3p::critical_count> r{};
      std::vector<std::int64_t> crit;
      for (size_t i = begin; i < end; ++i) {
        const std::uint64_t index = std::uint64_t(start) + i;
        const Scene s = draw(seed, index, cos_max, dmin, dmax);
        const p3p::Certificate cert = p3p::certify(s.bearings, s.points);
        ++r[size_t(cert.reason)];
        if (cert.certified()) {
          ++c[size_t(cert.count)];
        } else {
          crit.push_back(std::int64_t(index));
        }
      }
      std::lock_guard<std::mutex> lock(merge);
      for (int k = 0; k < 5; ++k) counts[k] += c[k];
      for (int k = 0; k < p3p::critical_count; ++k) reasons[k] += r[k];
      critical.insert(critical.end(), crit.begin(), crit.end());
    });
  }
  std::sort(critical.begin(), critical.end());
  auto* cp = new std::int64_t[5];
  std::copy(counts.begin(), counts.end(), cp);
  auto* rp = new std::int64_t[p3p::critical_count];
  std::copy(reasons.begin(), reasons.end(), rp);
  auto* ip = new std::int64_t[critical.size() + 1];
  std::copy(critical.begin(), critical.end(), ip);
  auto del = [](void* p) noexcept { delete[] static_cast<std::int64_t*>(p); };
  return nb::make_tuple(nb::ndarray<nb::numpy, std::int64_t>(cp, {5}, nb::capsule(cp, del)),
                        nb::ndarray<nb::numpy, std::int64_t>(rp, {size_t(p3p::critical_count)}, nb::capsule(rp, del)),
                        nb::ndarray<nb::numpy, std::int64_t>(ip, {critical.size()}, nb::capsule(ip, del)));
}


// Samples start .. start + n - 1 drawn and certified under noise (p3p::certify_under_noise,
// bearings within `angle` radians): (counts (5,) int64 of certified 0..4 physical
// solutions, reasons (7,) int64 per p3p::Critical code). A critical sample's count is
// ambiguous within the noise (or the proof could not show otherwise).
nb::tuple certify_noise_random_chunk(std::uint64_t seed, std::int64_t start, std::int64_t n, double fov_deg, double dmin,
                                     double dmax, double angle, int threads) {
  check_arguments(fov_deg, dmin, dmax, n);
  if (!(angle >= 0 && std::isfinite(angle))) throw std::invalid_argument("the noise must be finite and >= 0");
  const double cos_max = std::cos(fov_deg * M_PI / 360);
  std::array<std::int64_t, 5> counts{};
  std::array<std::int64_t, p3p::critical_count> reasons{};
  std::mutex merge;
  {
    nb::gil_scoped_release release;
    p3p_bindings::parallel_for(size_t(n), threads, [&](size_t begin, size_t end) {
      std::array<std::int64_t, 5> c{};
      std::array<std::int64_t, p3p::critical_count> r{};
      for (size_t i = begin; i < end; ++i) {
        const Scene s = draw(seed, std::uint64_t(start) + i, cos_max, dmin, dmax);
        const p3p::Certificate cert = p3p::certify_under_noise(s.bearings, s.points, {angle, 0});
        ++r[size_t(cert.reason)];
        if (cert.certified()) ++c[size_t(cert.count)];
      }
      std::lock_guard<std::mutex> lock(merge);
      for (int k = 0; k < 5; ++k) counts[k] += c[k];
      for (int k = 0; k < p3p::critical_count; ++k) reasons[k] += r[k];
    });
  }
  auto* cp = new std::int64_t[5];
  std::copy(counts.begin(), counts.end(), cp);
  auto* rp = new std::int64_t[p3p::critical_count];
  std::copy(reasons.begin(), reasons.end(), rp);
  auto del = [](void* p) noexcept { delete[] static_cast<std::int64_t*>(p); };
  return nb::make_tuple(nb::ndarray<nb::numpy, std::int64_t>(cp, {5}, nb::capsule(cp, del)),
                        nb::ndarray<nb::numpy, std::int64_t>(rp, {size_t(p3p::critical_count)}, nb::capsule(rp, del)));
}

}  // namespace

void bind_sweep(nb::module_& m) {
  m.def("random_scenes", &random_scenes, nb::arg("seed"), nb::arg("start"), nb::arg("n"), nb::arg("fov_deg"),
        nb::arg("depth_min"), nb::arg("depth_max"),
        "Samples start .. start+n-1 of a sweep's random scenes: (bearings (n,3,3), points (n,3,3)).");
  m.def("certify_random_chunk", &certify_random_chunk, nb::arg("seed"), nb::arg("start"), nb::arg("n"), nb::arg("fov_deg"),
        nb::arg("depth_min"), nb::arg("depth_max"), nb::arg("threads") = 0,
        "Samples start .. start+n-1 drawn and certified (p3p::certify): (counts (5,) of certified\n"
        "0..4 physical solutions, reasons (7,) per p3p::Critical code, indices of the critical samples).");
  m.def("certify_noise_random_chunk", &certify_noise_random_chunk, nb::arg("seed"), nb::arg("start"), nb::arg("n"),
        nb::arg("fov_deg"), nb::arg("depth_min"), nb::arg("depth_max"), nb::arg("angle"), nb::arg("threads") = 0,
        "Samples start .. start+n-1 drawn and certified under a bearing noise (p3p::certify_under_noise):\n"
        "(counts (5,) of certified 0..4 physical solutions, reasons (7,) per p3p::Critical code).");
}
