// p3p/inline.hpp — P3P_INLINE: force-inlining for the steps of the lean solver path;
// P3P_COLD: keeping the rare careful path out of the function the lean path runs in.
//
// The lean path (generic.hpp) is one straight run through pencil.hpp and roots.hpp; GCC's
// heuristics otherwise call several of those steps out of line, passing the Pencil and
// Depths structs by value (a fifth more instructions per solve by callgrind's count of
// bench/solve_bench.cpp).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define P3P_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define P3P_INLINE __forceinline
#else
#define P3P_INLINE inline
#endif

// The careful path runs for a small share of random instances (docs/benchmarks.md);
// inlined into solve(), its code (the double-double re-solve) would cost the lean path
// instructions on every solve.
#if defined(__GNUC__) || defined(__clang__)
#define P3P_COLD __attribute__((noinline, cold))
#elif defined(_MSC_VER)
#define P3P_COLD __declspec(noinline)
#else
#define P3P_COLD
#endif
