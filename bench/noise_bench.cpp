// Cost of p3p::certify_under_noise against p3p::certify on the same random 60 degree scenes
// (bench/noise_bench.py runs it): one thread, each timed over all scenes, interleaved,
// the median of `reps` repetitions; prints one JSON object.
#include <p3p/noise.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using V = p3p::Vec3<double>;
using Rows = std::array<V, 3>;

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? size_t(std::atol(argv[1])) : 100000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 10;
  const double sigma = argc > 3 ? std::atof(argv[3]) : 1e-5;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> uni(0, 1);
  const double cos_max = std::cos(60 * M_PI / 360);
  std::vector<Rows> B(n), X(n);
  for (size_t k = 0; k < n; ++k)
    for (int i = 0; i < 3; ++i) {
      const double cz = cos_max + (1 - cos_max) * uni(rng), phi = 2 * M_PI * uni(rng), sz = std::sqrt(1 - cz * cz);
      B[k][i] = {sz * std::cos(phi), sz * std::sin(phi), cz};
      X[k][i] = (1 + 9 * uni(rng)) * B[k][i];
    }
  std::vector<double> plain, noisy;
  long sum = 0, certified = 0;
  for (int r = 0; r < reps; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < n; ++k) sum += p3p::certify(B[k], X[k]).count;
    auto t1 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < n; ++k) {
      const int c = p3p::certify_under_noise(B[k], X[k], {sigma, 0}).count;
      sum += c, certified += c >= 0;
    }
    auto t2 = std::chrono::steady_clock::now();
    plain.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(n));
    noisy.push_back(std::chrono::duration<double, std::nano>(t2 - t1).count() / double(n));
  }
  std::sort(plain.begin(), plain.end());
  std::sort(noisy.begin(), noisy.end());
  std::printf("{\"n\": %zu, \"reps\": %d, \"sigma\": %g, \"certify_ns\": %.1f, \"noise_ns\": %.1f, \"certified_share\": %.4f, \"checksum\": %ld}\n",
              n, reps, sigma, plain[plain.size() / 2], noisy[noisy.size() / 2], double(certified) / double(n * reps), sum);
  return 0;
}
