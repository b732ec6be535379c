// threads.hpp — parallel_for of the bindings (_core.cpp, _sweep.cpp): a range split into
// one contiguous block per thread.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace p3p_bindings {

// Run body(begin, end) over [0, n) on `threads` threads (0: all hardware threads).
template <class F>
void parallel_for(size_t n, int threads, F body) {
  size_t t = threads > 0 ? size_t(threads) : std::max(1u, std::thread::hardware_concurrency());
  t = std::min(t, std::max<size_t>(1, n / 256));
  if (t <= 1) {
    body(size_t(0), n);
    return;
  }
  std::vector<std::thread> pool;
  const size_t chunk = (n + t - 1) / t;
  for (size_t k = 0; k < t; ++k) {
    const size_t b = k * chunk, e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back(body, b, e);
  }
  for (auto& th : pool) th.join();
}

}  // namespace p3p_bindings
