// p3p/dispatch.hpp — run-time choice of the instruction set for the lean path.
//
// Contract. With GCC or Clang on x86-64, in a build whose target has no FMA (the default
// x86-64 target, no -march), P3P_FMA_DISPATCH is defined and
//   bool p3p::detail::cpu_has_avx2_fma()
// says whether this processor runs AVX2 and FMA3 (Intel Core since Haswell, AMD since
// Excavator and Zen); p3p::solve then runs a copy of the lean path compiled for them
// (generic.hpp: fused multiply-adds where the compiler contracts a product into a sum,
// VEX encoding), and solve_batch's 4-lane kernel is built for the same set (batch.hpp).
// Elsewhere (another compiler or architecture, a build with -mfma or -march=native, which
// contracts everywhere already) nothing is dispatched.
//
// Bits. A fused multiply-add rounds once where a product and a sum round twice, so the
// poses of a dispatched build differ from a build without FMA by rounding (the same
// counts: the lean path answers only where rounding cannot change them, and refuses
// otherwise), and the batch's lanes, which contract their own expressions, differ from
// p3p::solve by rounding as well (tests/cpp/test_batch.cpp bounds it; where rounding
// decides which member of the pencil the lean path takes, the same poses come in another
// order). Define P3P_NO_FMA_DISPATCH before including p3p to build everything without
// fused multiply-adds: the same bits on every x86-64 machine, and solve_batch bit for bit
// equal to solve.
#pragma once

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && !defined(__FMA__) && \
    !defined(P3P_NO_FMA_DISPATCH)
#define P3P_FMA_DISPATCH 1
#define P3P_TARGET_AVX2_FMA __attribute__((target("avx2,fma")))
#endif

namespace p3p {
namespace detail {

#ifdef P3P_FMA_DISPATCH
inline bool cpu_has_avx2_fma() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}
#endif

}  // namespace detail
}  // namespace p3p
