// p3p/inline.hpp — P3P_INLINE: force-inlining for the steps of the lean solver path;
// P3P_COLD: keeping the rare careful path out of the function the lean path runs in.
//
// The lean path (generic.hpp) is one straight run through pencil.hpp and roots.hpp; GCC's
// heuristics otherwise call several of those steps out of line, passing the Pencil and
// Depths structs by value: measured with callgrind on bench/solve_bench.cpp, 1,724
// instead of ~1,410 instructions per solve.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define P3P_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define P3P_INLINE __forceinline
#else
#define P3P_INLINE inline
#endif

// The careful path runs for ~0.2% of random instances; inlined into solve(), its code
// (the double-double re-solve) costs the lean path ~20 instructions per solve (measured).
#if defined(__GNUC__) || defined(__clang__)
#define P3P_COLD __attribute__((noinline, cold))
#elif defined(_MSC_VER)
#define P3P_COLD __declspec(noinline)
#else
#define P3P_COLD
#endif
