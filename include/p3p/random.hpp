// p3p/random.hpp — the one random generator of the core and its bindings.
//
// SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number
// generators"): a small, fast, seedable generator whose sequence depends on the seed
// alone, the same on every platform. ransac.hpp draws its samples from it; the sweep
// binding (_sweep.cpp) its scenes.
#pragma once

#include <cstdint>

namespace p3p {

struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return int(next() % std::uint64_t(n)); }  // bias < n / 2^64
};

}  // namespace p3p
