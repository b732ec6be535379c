// p3p/complete.hpp — the complete solver: every pose of three bearing–point pairs, with
// every branch of the pencil of conics made total.
//
// Contract.
//   int p3p::solve_complete(bearings_in_cam, points_in_world, cam_from_world, tangent = nullptr)
// has solve()'s contract (solve.hpp: lambda_i x_i = R X_i + t, lambda_i > 0, cam_from_world,
// n <= 4 poses, `tangent` marking a double solution returned once) at its own cost on every
// instance; it is the stage of solve() that answers what no certificate can (solve.hpp's
// table) and the reference the lean path is tested against.
//
// Method (derived for p3p; it is the pencil-of-conics idea of Persson & Nordberg 2018,
// "Lambda Twist", with every branch made total). The conics D1, D2 of the depths
// L = (l1, l2, l3) and the shared steps (cubic, members, adjugate split, scaling, Newton
// refinement, pose from depths) are pencil.hpp's, used by both paths. Every conic
// D1 + g D2 of the pencil passes through the (up to four) solutions; a degenerate member
// (det = 0, a cubic in g) is a pair of lines through them, and at least one such pair is
// real whenever a real solution exists off the pair's vertex. Each real line meets D1 in the solutions on it
// (a quadratic); the scale follows from the distances. Branches, each needed and tested
// (tests/test_solver.py, tests/cpp/test_solve.cpp):
//   * the cubic is solved in g or in 1/g, whichever has the larger leading coefficient,
//     so det D2 = 0 or det D1 = 0 are ordinary roots; if both vanish, D1, D2 and the root
//     g = -c1/c2 of what is left are the members;
//   * the pair is split with the adjugate (adj C = -w w^T / 4, w = vertex; pencil.hpp's
//     split_line_pair), so a double line (rank 1) and a pair of complex lines (only the
//     real vertex can be a solution) are handled without eigenvectors; a line lying on
//     D1 is intersected with D2;
//   * two nearly coincident roots on a line (near the danger cylinder) are decided by the
//     regular "pair" system F(m) + s Q(n) = 0, J(m) n = 0 (s = tau^2: real pair, complex
//     pair or a multiple solution), not by the rounding of the line's discriminant;
//   * an instance with a nearly singular Jacobian at a solution is solved again in
//     double-double (ddouble.hpp) from the input as given, and a solution singular even
//     there is one multiple solution, returned once and flagged;
//   * solutions found on both lines (the vertex) are merged, as are duplicates within 1e-10.
// Each solution is refined by Newton steps on the three distance equations (the best
// iterate is kept, so refinement never harms it) and the pose follows in closed form from
// the two congruent triangles. Every threshold is named where it is defined, with the
// reason for its value. double and long double run this code as they are; float
// input is solved in double and the poses rounded to float once (solve.hpp); the
// Python binding uses double (and that float route for float32 batches).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "p3p/ddouble.hpp"
#include "p3p/pencil.hpp"
#include "p3p/pose.hpp"
#include "p3p/roots.hpp"

namespace p3p::detail {

// The instance for the complete solver: the pencil, the input as given (the double-double
// re-solve starts from it, not from rounded unit bearings) and the conics' sizes.
template <class T>
struct Problem : Pencil<T> {
  std::array<Vec3<T>, 3> bearings_in, points_in;
  T D1_max, D2_max;  // largest |entry| of D1 and D2
};

template <class T>
Problem<T> make_problem(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  Problem<T> P;
  static_cast<Pencil<T>&>(P) = make_pencil(bearings, points);
  P.bearings_in = bearings;
  P.points_in = points;
  P.D1_max = P.D1.max_abs();
  P.D2_max = P.D2.max_abs();
  return P;
}

template <class T>
struct DepthSolutions {
  int n = 0;
  Vec3<T> L[8];
  bool tangent[8] = {};
  // Set when a solution is ill-conditioned (nearly double or triple) or a pair was left
  // undecided: then the caller repeats the solve in double-double, where the rounding of
  // the input moves it far less.
  bool ill_conditioned = false;
};

// Newton steps the complete solver allows a candidate: from a root of a line quadratic a
// simple solution converges quadratically in one or two; four cover the slower, linear
// convergence next to a double solution, and `refined` keeps the best iterate anyway.
constexpr int complete_newton_steps = 4;

// Two solutions within 1e-10 (relative, max-norm) are one: the rounding of a simple
// solution is ~1e-15, so only the same solution reached from both lines through the
// vertex, or a multiple solution reached twice, comes this close.
constexpr double same_solution = 1e-10;

// A Jacobian with det^2 < 1e-12 gram (relative determinant below 1e-6: another solution
// within ~1e-6 relative) may have had its neighbour decided from another line by rounding,
// so the instance is re-solved in double-double. There, det^2 < 1e-24 gram (another
// solution within ~1e-12, below what double output can separate) makes it one multiple
// solution.
constexpr double near_other_det2 = 1e-12;
constexpr double multiple_det2 = 1e-24;

// Scale a projective solution to the distances and keep it if all depths are positive.
template <class T>
void add_solution(const Problem<T>& P, Vec3<T> L, bool tangent, DepthSolutions<T>& out) {
  // Physical only if all depths share a sign (checked before any scaling work).
  if (L.x + L.y + L.z < T(0)) L = T(-1) * L;
  if (!(L.x > T(0) && L.y > T(0) && L.z > T(0))) return;
  const Depths<T> d = refined(P, scaled_to_distances(P, L), complete_newton_steps);
  L = d.u;
  if (!(L.x > T(0) && L.y > T(0) && L.z > T(0))) return;  // also NaN (a zero scale)
  if (!solves_distance_equations(d)) return;
  const HalfJacobian<T> J = half_jacobian(P, L);
  const T det = J.minus_det(), gram = J.gram();
  const bool near_other = det * det < T(near_other_det2) * gram;
  if (near_other) out.ill_conditioned = true;
  if (std::is_same<T, ddouble>::value && det * det < T(multiple_det2) * gram) tangent = true;
  for (int k = 0; k < out.n; ++k) {
    const Vec3<T> diff = out.L[k] - L;
    if (max_abs3(diff) <= T(same_solution) * max_abs3(L)) {
      // The same solution again: from the other line through the pair's vertex (simple),
      // or a multiple solution reached twice (then the Jacobian is nearly singular).
      out.tangent[k] = out.tangent[k] || tangent || near_other;
      return;
    }
  }
  if (out.n < 8) {
    out.L[out.n] = L;
    out.tangent[out.n] = tangent;
    ++out.n;
  }
}

// Solve the n x n system A z = b in place (partial pivoting); false if singular.
template <class T, int N>
bool solve_linear(T (&A)[N][N], T (&b)[N], T (&z)[N]) {
  using std::fabs;
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r)
      if (fabs(A[r][c]) > fabs(A[piv][c])) piv = r;
    if (!(fabs(A[piv][c]) > T(0))) return false;
    if (piv != c) {
      for (int k = 0; k < N; ++k) std::swap(A[c][k], A[piv][k]);
      std::swap(b[c], b[piv]);
    }
    for (int r = c + 1; r < N; ++r) {
      const T f = A[r][c] / A[c][c];
      for (int k = c; k < N; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = N - 1; r >= 0; --r) {
    T acc = b[r];
    for (int k = r + 1; k < N; ++k) acc -= A[r][k] * z[k];
    z[r] = acc / A[r][r];
  }
  return true;
}

// A pair of solutions close together (near the danger cylinder): because the equations
// are quadratic, two solutions m +- tau*n satisfy exactly
//   F(m) + s Q(n) = 0,  J(m) n = 0   (s = tau^2, Q_k(n) = n^T M_k n),
// a regular system at s = 0 (the double root) that Newton solves accurately from a rough
// guess, where the two solutions themselves are ill-conditioned. The sign of s decides
// what rounding cannot decide from the line quadratic: s > 0 two real solutions, s < 0 a
// complex pair, |s| below its propagated rounding bound a multiple solution (or, below
// double-double, a refit in double-double). fit_pair returns false if the iteration does
// not converge (the guess was not near a pair).
template <class T>
struct PairFit {
  Vec3<T> m, n;
  T s;
  T s_error = T(0);  // bound on the rounding error of s (|row 7 of A^-1|_1 * residual floor)
};

// Newton on the pair system converges quadratically from a guess near the pair: 12
// iterations are far more than it needs; from the 7th on, an iteration that does not
// reduce the residual means it has stalled at its rounding level (accepted within 1e3
// times the floor, else the guess was not near a pair).
constexpr int pair_fit_iterations = 12;
constexpr int pair_fit_stall_after = 6;
constexpr double pair_fit_accept = 1e3;

template <class T>
bool fit_pair(const Problem<T>& P, PairFit<T>& fit) {
  using std::fabs;
  const T z = T(0);
  const Sym3<T> M12{T(1), T(1), z, -P.b12, z, z}, M13{T(1), z, T(1), z, -P.b13, z}, M23{z, T(1), T(1), z, z, -P.b23};
  const Sym3<T>* M[3] = {&M12, &M13, &M23};
  const T d[3] = {P.d12, P.d13, P.d23};
  const Vec3<T> n0 = fit.n;
  const T nn0 = dot(n0, n0);
  T last = std::numeric_limits<T>::infinity();
  for (int it = 0; it < pair_fit_iterations; ++it) {
    T G[7], A[7][7] = {}, z[7];
    for (int k = 0; k < 3; ++k) {
      const Vec3<T> Mm = M[k]->mul(fit.m), Mn = M[k]->mul(fit.n);
      G[k] = dot(fit.m, Mm) - d[k] + fit.s * dot(fit.n, Mn);
      G[3 + k] = T(2) * dot(fit.n, Mm);
      for (int c = 0; c < 3; ++c) {
        A[k][c] = T(2) * Mm[c];               // dG1/dm
        A[k][3 + c] = T(2) * fit.s * Mn[c];   // dG1/dn
        A[3 + k][c] = T(2) * Mn[c];           // dG2/dm
        A[3 + k][3 + c] = T(2) * Mm[c];       // dG2/dn
      }
      A[k][6] = dot(fit.n, Mn);               // dG1/ds
    }
    G[6] = dot(n0, fit.n) - nn0;              // fixes the scale of n
    for (int c = 0; c < 3; ++c) A[6][3 + c] = n0[c];
    T err = T(0);
    for (T g : G) err = std::max(err, fabs(g));
    // The pair system's entries are sums of up to ~8 rounded products of O(1 + |m|^2):
    // its rounding level is below 16 eps (1 + |m|^2).
    const T floor = T(16) * std::numeric_limits<T>::epsilon() * (T(1) + dot(fit.m, fit.m));
    const bool converged = err <= floor || (it > pair_fit_stall_after && !(err < last));
    if (converged && !(err <= T(pair_fit_accept) * floor)) return false;
    last = err;
    if (converged) {
      // How well s is known: the rounding level of the residual (floor) propagated
      // through the regular system, |row 6 of A^-1|_1 * floor, from A^T y = e_6.
      T At[7][7], e6[7] = {0, 0, 0, 0, 0, 0, 1}, y[7];
      for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 7; ++c) At[r][c] = A[c][r];
      if (!solve_linear<T, 7>(At, e6, y)) return false;
      T row = T(0);
      for (T v : y) row += fabs(v);
      fit.s_error = row * floor;
      return true;
    }
    T rhs[7];
    for (int k = 0; k < 7; ++k) rhs[k] = -G[k];
    if (!solve_linear<T, 7>(A, rhs, z)) return false;
    for (int c = 0; c < 3; ++c) {
      fit.m[c] += z[c];
      fit.n[c] += z[3 + c];
    }
    fit.s += z[6];
    if (!(fit.s == fit.s)) return false;
  }
  return false;
}

// Scalar conversions between the precisions the solver escalates through (all exact
// when widening: float -> double -> long double -> double-double).
template <class U, class T>
U convert(T v) {
  if constexpr (std::is_same<U, ddouble>::value) {
    return ddouble(static_cast<long double>(v));
  } else if constexpr (std::is_same<T, ddouble>::value) {
    return static_cast<U>(static_cast<long double>(v));
  } else {
    return static_cast<U>(v);
  }
}

template <class U, class T>
Vec3<U> convert(const Vec3<T>& v) {
  return {convert<U>(v.x), convert<U>(v.y), convert<U>(v.z)};
}

// The same instance at precision U (bearing directions and points exactly as given).
template <class U, class T>
Problem<U> widened(const Problem<T>& P) {
  std::array<Vec3<U>, 3> b, X;
  for (int i = 0; i < 3; ++i) {
    b[i] = convert<U>(P.bearings_in[i]);
    X[i] = convert<U>(P.points_in[i]);
  }
  return make_problem(b, X);
}

// Whether s is told apart from 0: beyond 16 times its propagated rounding bound plus the
// rounding of n's scale (64 eps |m|^2 / |n|^2); s^(1/2) n is then a resolved offset.
template <class T>
T pair_noise(const PairFit<T>& fit) {
  return T(16) * fit.s_error + T(64) * std::numeric_limits<T>::epsilon() * dot(fit.m, fit.m) / dot(fit.n, fit.n);
}

// Resolve a near-double pair guessed at midpoint m0 along direction n0 (both scaled
// depths). Returns false if the pair model does not converge.
template <class T>
bool resolve_pair(const Problem<T>& P, const Vec3<T>& m0, const Vec3<T>& n0, DepthSolutions<T>& out) {
  using std::sqrt;
  PairFit<T> fit{m0, n0, T(0)};
  if (!fit_pair(P, fit)) return false;
  const T noise = pair_noise(fit);
  if (fit.s < -noise) return true;  // a complex pair: no real solution here
  if (fit.s > noise) {
    const Vec3<T> off = sqrt(fit.s) * fit.n;
    add_solution(P, fit.m + off, false, out);
    add_solution(P, fit.m - off, false, out);
    return true;
  }
  out.ill_conditioned = true;  // undecided here: the caller repeats the solve in double-double
  if constexpr (!std::is_same<T, ddouble>::value) {
    // Undecided at this precision: refit the pair in double-double from the same input.
    const Problem<ddouble> W = widened<ddouble>(P);
    const ddouble to_w = sqrt(convert<ddouble>(P.scale) / W.scale);
    PairFit<ddouble> wide{to_w * convert<ddouble>(fit.m), convert<ddouble>(fit.n), convert<ddouble>(fit.s)};
    if (fit_pair(W, wide)) {
      const ddouble wnoise = pair_noise(wide);
      if (wide.s < -wnoise) return true;
      if (wide.s > wnoise) {
        const Vec3<ddouble> off = sqrt(wide.s) * wide.n;
        const ddouble back = ddouble(1) / to_w;
        add_solution(P, convert<T>(back * (wide.m + off)), false, out);
        add_solution(P, convert<T>(back * (wide.m - off)), false, out);
        return true;
      }
    }
  }
  add_solution(P, fit.m, true, out);
  return true;
}

// A conic restriction at least 1e-2 of the conic's size is solved as it is (below, the
// other conic's restriction is tried: one of them is large unless the line lies on both).
constexpr double restriction_is_large = 1e-2;
// Roots on a line with |disc| <= 1e-4 (b^2 + |ac|) are within ~1e-2 relative of each other:
// close enough that the rounding of the line (~1e-12 near a degenerate member) could move
// disc across 0, so the pair fit decides them instead of disc's sign.
constexpr double close_roots_on_line = 1e-4;

// Points of the line n.L = 0 on both conics. On the line, D1 and D2 restrict to
// proportional quadratics unless one of them contains the line; the larger restriction
// (relative to its conic) is the one to solve.
template <class T>
void intersect_line(const Problem<T>& P, const Vec3<T>& n, DepthSolutions<T>& out) {
  using std::fabs;
  using std::sqrt;
  // Parametrise the line as L = s u + t v with u, v spanning n's orthogonal plane.
  // The largest component of n is solved for (written out per case: no runtime indexing).
  Vec3<T> u, v;
  const T ax = fabs(n.x), ay = fabs(n.y), az = fabs(n.z);
  if (ax >= ay && ax >= az) {
    if (n.x == T(0)) return;
    const T inv = T(-1) / n.x;
    u = {n.y * inv, T(1), T(0)};
    v = {n.z * inv, T(0), T(1)};
  } else if (ay >= az) {
    const T inv = T(-1) / n.y;
    u = {T(0), n.z * inv, T(1)};
    v = {T(1), n.x * inv, T(0)};
  } else {
    const T inv = T(-1) / n.z;
    u = {T(1), T(0), n.x * inv};
    v = {T(0), T(1), n.y * inv};
  }
  T A = T(0), B = T(0), Cc = T(0), size = T(-1);
  const T uv = std::max(dot(u, u), dot(v, v));
  for (int which = 0; which < 2; ++which) {
    const Sym3<T>& C = which == 0 ? P.D1 : P.D2;
    const Vec3<T> Cu = C.mul(u), Cv = C.mul(v);
    const T a = dot(u, Cu), b = dot(u, Cv), c = dot(v, Cv);
    const T rel = std::max({fabs(a), fabs(b), fabs(c)}) / ((which == 0 ? P.D1_max : P.D2_max) * uv);
    if (rel > size) {
      A = a;
      B = b;
      Cc = c;
      size = rel;
    }
    // D1 restricts well (its restriction at least 1e-2 of its size, so relative rounding
    // stays ~1e2 eps): D2 gives a proportional quadratic and is not needed.
    if (size > T(restriction_is_large)) break;
  }
  if (!(size > T(0))) return;  // the line lies on both conics: not a finite solution set
  T disc = B * B - A * Cc;
  const T spread = B * B + fabs(A * Cc);
  if (fabs(disc) <= T(close_roots_on_line) * spread) {
    // The roots on the line are close (or a nearly real complex pair): resolve the pair
    // from its midpoint, where rounding cannot decide it from disc alone.
    const Vec3<T> mid = fabs(A) >= fabs(Cc) ? (-B) * u + A * v : Cc * u + (-B) * v;
    const Vec3<T> sq = squared_distances(P, mid);
    const T den = sq.x + sq.y + sq.z;
    if (den > T(0)) {
      const Vec3<T> m = sqrt((P.d12 + P.d13 + P.d23) / den) * mid;
      const Vec3<T> dir = fabs(A) >= fabs(Cc) ? u : v;
      const Vec3<T> n = dir - (dot(dir, m) / dot(m, m)) * m;
      const Vec3<T> n_scaled = (sqrt(dot(m, m) / dot(n, n))) * n;
      if (resolve_pair(P, m, n_scaled, out)) return;
    }
  }
  if (disc < T(0)) return;
  const T s = sqrt(disc);
  // Roots of A s^2 + 2 B s t + Cc t^2 = 0 in (s : t), cancellation-free.
  const T q = B >= T(0) ? -(B + s) : -(B - s);
  Vec3<T> r1, r2;
  if (q != T(0)) {
    // (s : t) = (q : A) and (Cc : q)
    r1 = q * u + A * v;
    r2 = Cc * u + q * v;
  } else {
    // B = 0 and disc = 0: A = 0 or Cc = 0 (a double root at s = 0 or t = 0).
    r1 = fabs(A) >= fabs(Cc) ? v : u;
    r2 = r1;
  }
  add_solution(P, r1, disc == T(0), out);
  if (disc > T(0)) add_solution(P, r2, false, out);
}

// Split the degenerate conic C into its real lines and intersect them with the conics.
template <class T>
void solve_on_degenerate(const Problem<T>& P, const Sym3<T>& C, DepthSolutions<T>& out) {
  using std::fabs;
  using std::sqrt;
  const Sym3<T> B = C.adj();
  const T cmax = C.max_abs();
  // adj C's entries are 2x2 minors of C: rounding below ~4 eps cmax^2, 64 eps with a
  // margin; below that C is of rank <= 1 to working precision.
  const T tiny = T(64) * std::numeric_limits<T>::epsilon() * cmax * cmax;
  int i = 0;
  if (fabs(B.a11) > fabs(B.diagonal(i))) i = 1;
  if (fabs(B.a22) > fabs(B.diagonal(i))) i = 2;
  const T bii = B.diagonal(i);
  if (fabs(bii) <= tiny) {
    // Rank <= 1: a double line; its row of largest norm is the line.
    int r = 0;
    T best = T(-1);
    for (int row = 0; row < 3; ++row) {
      const Vec3<T> l{C.at(row, 0), C.at(row, 1), C.at(row, 2)};
      if (dot(l, l) > best) {
        best = dot(l, l);
        r = row;
      }
    }
    intersect_line(P, Vec3<T>{C.at(r, 0), C.at(r, 1), C.at(r, 2)}, out);
    return;
  }
  if (bii > T(0)) {
    // A pair of complex conjugate lines: only their real vertex can be a solution.
    const Vec3<T> w{B.at(0, i), B.at(1, i), B.at(2, i)};
    add_solution(P, w, true, out);
    return;
  }
  // A real pair (all of adj C's diagonal <= 0, so i is its most negative entry): the
  // lines through the vertex and the points of pencil.hpp's split.
  const LinePair<T> lines = split_line_pair(C, B, i);
  intersect_line(P, cross(lines.vertex, lines.point[0]), out);
  intersect_line(P, cross(lines.vertex, lines.point[1]), out);
}

template <class T>
DepthSolutions<T> solve_depths(const Problem<T>& P) {
  using std::fabs;
  DepthSolutions<T> out;
  const Sym3<T>& D1 = P.D1;
  const Sym3<T>& D2 = P.D2;
  // det(D1 + g D2) = c3 g^3 + c2 g^2 + c1 g + c0.
  const Cubic<T> c = pencil_cubic(P);
  const T c0 = c.c0, c1 = c.c1, c2 = c.c2, c3 = c.c3;
  const bool in_g = fabs(c3) >= fabs(c0);
  T roots[3];
  int nroots = 0;
  const T lead = in_g ? c3 : c0;
  const T cmax = std::max({fabs(c0), fabs(c1), fabs(c2), fabs(c3)});
  if (!(cmax > T(0))) {
    // Every member degenerate: D1 and D2 share a line (an infinite solution set in the
    // plane ABC). The isolated solutions lie on the other line of D1.
    solve_on_degenerate(P, D1, out);
    return out;
  }
  // The degenerate members of the pencil. With det D1 = det D2 = 0 (lead == 0) both
  // generators are members, and the third is the root g = -c1/c2 of c2 g^2 + c1 g.
  Sym3<T> members[3] = {D1, D2, D2};
  int count = 0;
  if (fabs(lead) > T(0)) {
    nroots = in_g ? real_roots_cubic(c3, c2, c1, c0, roots) : real_roots_cubic(c0, c1, c2, c3, roots);
    for (int k = 0; k < nroots; ++k) members[count++] = in_g ? pencil_member(P, T(1), roots[k]) : pencil_member(P, roots[k], T(1));
  } else {
    members[count++] = D1;
    members[count++] = D2;
    if (c2 != T(0)) members[count++] = pencil_member(P, T(1), -c1 / c2);
  }
  // Pick the member whose lines are best separated: most negative (normalised) sum of
  // principal 2x2 minors, i.e. a clearly indefinite pair. Any real pair holds every real
  // solution, so one member suffices; a lone real member is the real pair.
  Sym3<T> best = members[0];
  T best_score = std::numeric_limits<T>::infinity();
  for (int k = 0; k < count && count > 1; ++k) {
    const Sym3<T> A = members[k].adj();
    const T norm = members[k].max_abs();
    const T score = (A.a00 + A.a11 + A.a22) / (norm * norm);
    if (score < best_score) {
      best = members[k];
      best_score = score;
    }
  }
  solve_on_degenerate(P, best, out);
  return out;
}

}  // namespace p3p::detail

namespace p3p {

// The complete solver without the lean path: the same contract as solve(), at its own
// cost on every instance (the reference the lean path is tested against).
template <class T>
inline int solve_complete(const std::array<Vec3<T>, 3>& bearings_in_cam, const std::array<Vec3<T>, 3>& points_in_world,
                          std::array<Pose<T>, 4>& cam_from_world, std::array<bool, 4>* tangent = nullptr) {
  using std::sqrt;
  const detail::Problem<T> P = detail::make_problem(bearings_in_cam, points_in_world);
  detail::DepthSolutions<T> depths = detail::solve_depths(P);
  if constexpr (!std::is_same<T, ddouble>::value) {
    if (depths.ill_conditioned) {
      // Nearly coincident solutions (danger cylinder, triple points): their error is the
      // input rounding amplified by 1/separation or worse, so the whole solve is repeated
      // in double-double from the input as given, and only its results are kept.
      const detail::Problem<ddouble> W = detail::widened<ddouble>(P);
      const detail::DepthSolutions<ddouble> wide = detail::solve_depths(W);
      const ddouble back = sqrt(W.scale / detail::convert<ddouble>(P.scale));
      depths = detail::DepthSolutions<T>{};
      for (int k = 0; k < wide.n; ++k) {
        depths.L[k] = detail::convert<T>(back * wide.L[k]);
        depths.tangent[k] = wide.tangent[k];
      }
      depths.n = wide.n;
    }
  }
  int n = 0;
  for (int k = 0; k < depths.n && n < 4; ++k) {
    if (!detail::pose_from_depths(P, depths.L[k], points_in_world[0], cam_from_world[n])) continue;
    if (tangent) (*tangent)[n] = depths.tangent[k];
    ++n;
  }
  return n;
}

}  // namespace p3p
