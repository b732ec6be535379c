// p3p/members.hpp — the degenerate member of the pencil whose two lines carry a
// certificate's candidates (certify.hpp, step 1).
//
// Contract. member_of_cubic(P, c, in_g, lead, delta_c, g1, g2) writes (g1 : g2), a member
// g1 D1 + g2 D2 of the pencil P (pencil.hpp) that is degenerate up to the accuracy of the
// cubic's root it comes from, or best_member's choice where the roots cluster; false where
// no member is a real pair of lines. Only the candidates depend on it: the boxes prove.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "p3p/inline.hpp"
#include "p3p/pencil.hpp"
#include "p3p/roots.hpp"

namespace p3p::detail {

// The member of the pencil, g1 D1 + g2 D2 with max(|g1|, |g2|) = 1, for the oriented root t
// (in_g: g = t, the member D1 + t D2; else 1 / g = t, the member t D1 + D2).
template <class T>
P3P_INLINE void member_of_root(T t, bool in_g, T& g1, T& g2) {
  g1 = in_g ? T(1) : t;
  g2 = in_g ? t : T(1);
  using std::fabs;
  if (fabs(t) > T(1)) {
    const T it = T(1) / t;
    g1 = in_g ? it : T(1);
    g2 = in_g ? T(1) : it;
  }
}

// The degenerate member with the best separated lines (most negative normalised sum of adj's
// diagonal, as solve.hpp picks), where separated_root_monic_cubic gives no root (the roots
// cluster) or the cubic's leading coefficients are within rounding of 0 (then D1 and D2
// are degenerate members themselves, and the third is at the root of c2 g + c1). Only the
// candidates depend on this choice; the boxes prove. False if no member is a real pair.
template <class T>
P3P_COLD bool best_member(const Pencil<T>& P, const Cubic<T>& c, bool in_g, bool lead_tiny, T& g1, T& g2) {
  using std::fabs;
  T pairs[3][2];
  int n = 0;
  if (lead_tiny) {
    pairs[n][0] = T(1), pairs[n][1] = T(0), ++n;
    pairs[n][0] = T(0), pairs[n][1] = T(1), ++n;
    if (c.c2 != T(0) || c.c1 != T(0)) {
      // c2 g + c1 = 0: the member c2 D1 - c1 D2, scaled.
      const T s = std::max(fabs(c.c2), fabs(c.c1));
      pairs[n][0] = c.c2 / s, pairs[n][1] = -c.c1 / s, ++n;
    }
  } else {
    T t[3];
    const int m = in_g ? real_roots_cubic(c.c3, c.c2, c.c1, c.c0, t) : real_roots_cubic(c.c0, c.c1, c.c2, c.c3, t);
    for (int k = 0; k < m; ++k, ++n) member_of_root(t[k], in_g, pairs[n][0], pairs[n][1]);
  }
  T best = std::numeric_limits<T>::infinity();
  for (int k = 0; k < n; ++k) {
    const Sym3<T> M = pencil_member(P, pairs[k][0], pairs[k][1]);
    const Sym3<T> A = M.adj();
    const T norm = M.max_abs();
    const T score = (A.a00 + A.a11 + A.a22) / (norm * norm);
    if (score < best) {
      best = score;
      g1 = pairs[k][0];
      g2 = pairs[k][1];
    }
  }
  return best < T(0);
}

// The degenerate member (g1 : g2) whose lines carry the candidates: through a root of the
// oriented cubic (separated_root_monic_cubic), else best_member's choice. False where no
// member is a real pair of lines.
template <class T>
P3P_INLINE bool member_of_cubic(const Pencil<T>& P, const Cubic<T>& c, bool in_g, T lead, T delta_c, T& g1, T& g2) {
  using std::fabs;
  const bool lead_tiny = !(fabs(lead) > delta_c);
  CubicRoots roots = CubicRoots::unseparated;
  if (!lead_tiny) {
    const T il = T(1) / lead;
    T root = T(0);
    const T A = in_g ? c.c2 * il : c.c1 * il, B = in_g ? c.c1 * il : c.c2 * il, C = in_g ? c.c0 * il : c.c3 * il;
    roots = separated_root_monic_cubic(A, B, C, delta_c * fabs(il), T(0), root);
    if constexpr (!std::is_same<T, double>::value) {
      // Beyond double the root's closed form is only as accurate as its fit and one Halley
      // step (about 1e-21): next to a double root of the cubic (two solutions of P3P close
      // together) that leaves the member, and its candidates, too far off for the boxes.
      // Newton steps on the cubic (each kept only if it lowers |f|; should one reach the
      // other root of a near pair, that root's member serves as well) make it accurate to T.
      root = polish_cubic_root(T(1), A, B, C, root, 4);
    }
    // The member through the root unscaled (no division on the path): only the candidates
    // depend on it, and enclose_point normalises them. Every |c_k| <= 9 and |lead| > delta_c,
    // so |root| < 1 + 9 / delta_c (Cauchy), below 1e11 in double (1e28 in double-double),
    // and the candidates, of degree 5 in it, stay far inside the range.
    g1 = in_g ? T(1) : root;
    g2 = in_g ? root : T(1);
  }
  return roots != CubicRoots::unseparated || best_member(P, c, in_g, lead_tiny, g1, g2);
}

}  // namespace p3p::detail
