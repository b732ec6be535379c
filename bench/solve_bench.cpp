// Speed of p3p::solve (or p3p::certify, p3p::solve_certified, p3p::solve_batch on one
// thread, or p3p::solve_batch split over every hardware thread: the third argument
// solve | certify | solve_certified | batch | batch_threads) on random scenes (60 degree
// field of view, depths uniform in [1, 10], random rotation, translation uniform in
// [-5, 5]^3), inputs generated before timing. Prints one JSON object: ns_per_solve (median
// of repetitions; wall time over all problems for batch_threads), solutions_per_problem,
// and for the batch its lanes and threads. Built and run by bench/solve_bench.py (which adds
// callgrind instruction counts).
#include <p3p/batch.hpp>
#include <p3p/solve_certified.hpp>
#include <p3p/solve.hpp>

#include <cstring>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

namespace {

struct Instance {
  std::array<p3p::Vec3<double>, 3> bearings, points;
};

std::vector<Instance> make_instances(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double half = 30.0 * M_PI / 180.0, cos_max = std::cos(half);
  std::vector<Instance> out(n);
  for (auto& inst : out) {
    double q[4] = {gauss(rng), gauss(rng), gauss(rng), gauss(rng)};
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double w = q[0] / qn, x = q[1] / qn, y = q[2] / qn, z = q[3] / qn;
    const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    const double t[3] = {10 * uni(rng) - 5, 10 * uni(rng) - 5, 10 * uni(rng) - 5};
    for (int i = 0; i < 3; ++i) {
      const double cz = cos_max + (1 - cos_max) * uni(rng), phi = 2 * M_PI * uni(rng);
      const double sz = std::sqrt(1 - cz * cz);
      const p3p::Vec3<double> b{sz * std::cos(phi), sz * std::sin(phi), cz};
      const double depth = 1 + 9 * uni(rng);
      const double c[3] = {depth * b.x - t[0], depth * b.y - t[1], depth * b.z - t[2]};
      inst.bearings[i] = b;
      for (int k = 0; k < 3; ++k) inst.points[i][k] = R[0][k] * c[0] + R[1][k] * c[1] + R[2][k] * c[2];
    }
  }
  return out;
}

// Not inlined, so callgrind can attribute instructions to exactly one solve.
__attribute__((noinline)) int solve_one(const Instance& inst, std::array<p3p::Pose<double>, 4>& poses) {
  return p3p::solve(inst.bearings, inst.points, poses);
}

__attribute__((noinline)) int certify_one(const Instance& inst, std::array<p3p::Pose<double>, 4>&) {
  return p3p::certify(inst.bearings, inst.points).count;
}

__attribute__((noinline)) int solve_certified_one(const Instance& inst, std::array<p3p::Pose<double>, 4>& poses) {
  return p3p::solve_certified(inst.bearings, inst.points, poses).count;
}

// All instances through p3p::solve_batch (rows and outputs laid out as the batch takes
// them), on `threads` threads over contiguous chunks; returns the number of poses.
struct BatchData {
  std::vector<std::array<p3p::Vec3<double>, 3>> bearings, points;
  std::vector<std::array<p3p::Pose<double>, 4>> poses;
  std::vector<p3p::Solutions> solutions;
};

void batch_range(BatchData& d, std::size_t first, std::size_t m) {
  p3p::solve_batch(m, d.bearings.data() + first, d.points.data() + first, d.poses.data() + first, d.solutions.data() + first);
}

long long batch_all(BatchData& d, unsigned threads) {
  const std::size_t n = d.bearings.size();
  if (threads <= 1) {
    batch_range(d, 0, n);
  } else {
    std::vector<std::thread> pool;
    const std::size_t chunk = (n + threads - 1) / threads;
    for (unsigned k = 0; k < threads; ++k) {
      const std::size_t first = std::min(n, k * chunk), m = std::min(n, first + chunk) - first;
      pool.emplace_back([&d, first, m] { batch_range(d, first, m); });
    }
    for (auto& t : pool) t.join();
  }
  long long total = 0;
  for (const auto& s : d.solutions) total += s.count;
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 100000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 10;
  const char* mode = argc > 3 ? argv[3] : "solve";
  int (*run)(const Instance&, std::array<p3p::Pose<double>, 4>&) = solve_one;
  const bool batch = std::strcmp(mode, "batch") == 0 || std::strcmp(mode, "batch_threads") == 0;
  if (std::strcmp(mode, "certify") == 0) run = certify_one;
  else if (std::strcmp(mode, "solve_certified") == 0) run = solve_certified_one;
  else if (std::strcmp(mode, "solve") != 0 && !batch) {
    std::fprintf(stderr, "mode must be solve, certify, solve_certified, batch or batch_threads, got %s\n", mode);
    return 2;
  }
  const auto instances = make_instances(n, 12345);
  if (batch) {
    const unsigned threads = std::strcmp(mode, "batch") == 0 ? 1 : std::max(1u, std::thread::hardware_concurrency());
    BatchData d;
    for (const auto& inst : instances) d.bearings.push_back(inst.bearings), d.points.push_back(inst.points);
    d.poses.resize(n);
    d.solutions.resize(n);
    std::vector<double> per_rep;
    long long total_solutions = 0;
    for (int r = 0; r < reps; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      total_solutions = batch_all(d, threads);
      const auto t1 = std::chrono::steady_clock::now();
      per_rep.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / n);
    }
    std::sort(per_rep.begin(), per_rep.end());
    std::printf("{\"ns_per_solve\": %.1f, \"solutions_per_problem\": %.4f, \"problems\": %d, \"repetitions\": %d, \"lanes\": %d, \"threads\": %u}\n",
                per_rep[per_rep.size() / 2], double(total_solutions) / n, n, reps, p3p::batch_lanes_available(), threads);
    return 0;
  }
  std::array<p3p::Pose<double>, 4> poses;
  long long total_solutions = 0;
  double sink = 0;
  std::vector<double> per_rep;
  for (int r = 0; r < reps; ++r) {
    total_solutions = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& inst : instances) {
      const int k = run(inst, poses);
      total_solutions += k;
      sink += k > 0 && run != certify_one ? poses[0].t.x : 0.0;
    }
    const auto t1 = std::chrono::steady_clock::now();
    per_rep.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / n);
  }
  std::sort(per_rep.begin(), per_rep.end());
  std::printf("{\"ns_per_solve\": %.1f, \"solutions_per_problem\": %.4f, \"problems\": %d, \"repetitions\": %d, \"checksum\": %.6g}\n",
              per_rep[per_rep.size() / 2], double(total_solutions) / n, n, reps, sink);
  return 0;
}
