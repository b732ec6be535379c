// p3p/solve.hpp — the complete P3P solver: every pose of three bearing–point pairs.
//
// Contract.
//   int p3p::solve(bearings_in_cam, points_in_world, cam_from_world, tangent = nullptr)
// finds all poses (R, t) with  lambda_i * x_i = R * X_i + t,  lambda_i > 0  (cam_from_world;
// rows i = A, B, C), writes them to cam_from_world[0..n) and returns n <= 4. Bearings may
// have any non-zero length (they are normalised here); the world points must be distinct
// and not collinear. If `tangent` is given, (*tangent)[k] says that pose k is a double
// (tangent) solution, returned once. The output never holds NaN or Inf and every pose has
// positive depths and satisfies the three distance equations to working precision.
//
// Method (derived for p3p; it is the pencil-of-conics idea of Persson & Nordberg 2018,
// "Lambda Twist", with every branch made total). With depths L = (l1, l2, l3), unit
// bearings and b_ij = x_i.x_j, d_ij = |X_i - X_j|^2, the equations
//   L^T M_ij L = d_ij,   M_12 = [1 -b12 0; -b12 1 0; 0 0 0] (and likewise M_13, M_23)
// give two homogeneous conics in the projective plane of L:
//   D1 = d13 M12 - d12 M13,   D2 = d23 M13 - d13 M23,   L^T D1 L = L^T D2 L = 0,
// the same solution set as the P3P system p1 = p2 = 0 of Gao et al. 2003 eq. (2) /
// Zhou & Wang 2016 (4.1) (x = l1/l3, y = l2/l3). Every conic D1 + g D2 of the pencil
// passes through the (up to four) solutions; a degenerate member (det = 0, a cubic in g)
// is a pair of lines through them, and at least one such pair is real whenever a real
// solution exists off the pair's vertex. Each real line meets D1 in the solutions on it
// (a quadratic); the scale follows from the distances. Branches, each needed and tested
// (tests/test_solver.py, tests/cpp/test_solve.cpp):
//   * the cubic is solved in g or in 1/g, whichever has the larger leading coefficient,
//     so det D2 = 0 or det D1 = 0 are ordinary roots; if both vanish, D1, D2 and the root
//     g = -c1/c2 of what is left are the members;
//   * the pair is split with the adjugate (adj C = -w w^T / 4, w = vertex), so a double
//     line (rank 1) and a pair of complex lines (only the real vertex can be a solution)
//     are handled without eigenvectors; a line lying on D1 is intersected with D2;
//   * two nearly coincident roots on a line (near the danger cylinder) are decided by the
//     regular "pair" system F(m) + s Q(n) = 0, J(m) n = 0 (s = tau^2: real pair, complex
//     pair or a multiple solution), not by the rounding of the line's discriminant;
//   * an instance with a nearly singular Jacobian at a solution is solved again in
//     double-double (ddouble.hpp) from the input as given, and a solution singular even
//     there is one multiple solution, returned once and flagged;
//   * solutions found on both lines (the vertex) are merged, as are duplicates within 1e-10.
// Each solution is refined by Newton steps on the three distance equations (the best
// iterate is kept, so refinement never harms it) and the pose is taken from the frames of
// the two congruent triangles. double and long double run this code as they are; float
// input is solved in double and the poses rounded to float once (solve() below); the
// Python binding uses double (and that float route for float32 batches).
//
// solve() first runs the lean path of generic.hpp (the same pencil, one root of the cubic,
// no escalation; in double for float input), which answers only when its checks certify
// the instance far from every configuration above where solutions merge or rounding
// decides; otherwise, and for ddouble, solve_complete() (this file's solver) answers. On
// random scenes the lean path answers > 99.8% (tests/cpp/test_generic.cpp compares the
// two on 42,000 random scenes and 1,500 symmetric layouts at perturbations 0 ... 1e-3).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "p3p/ddouble.hpp"
#include "p3p/generic.hpp"
#include "p3p/pose.hpp"
#include "p3p/roots.hpp"

namespace p3p {
namespace detail {

// Symmetric 3x3 matrix stored as its 6 distinct entries: 00 11 22 01 02 12.
template <class T>
struct Sym3 {
  T a00, a11, a22, a01, a02, a12;

  Sym3 operator+(const Sym3& o) const {
    return {a00 + o.a00, a11 + o.a11, a22 + o.a22, a01 + o.a01, a02 + o.a02, a12 + o.a12};
  }
  Sym3 scaled(T s) const { return {s * a00, s * a11, s * a22, s * a01, s * a02, s * a12}; }
  Vec3<T> mul(const Vec3<T>& v) const {
    return {a00 * v.x + a01 * v.y + a02 * v.z, a01 * v.x + a11 * v.y + a12 * v.z, a02 * v.x + a12 * v.y + a22 * v.z};
  }
  T det() const {
    return a00 * (a11 * a22 - a12 * a12) - a01 * (a01 * a22 - a12 * a02) + a02 * (a01 * a12 - a11 * a02);
  }
  Sym3 adj() const {
    return {a11 * a22 - a12 * a12, a00 * a22 - a02 * a02, a00 * a11 - a01 * a01,
            a02 * a12 - a01 * a22, a01 * a12 - a02 * a11, a01 * a02 - a00 * a12};
  }
  // tr(this * o) for symmetric matrices.
  T trace_product(const Sym3& o) const {
    return a00 * o.a00 + a11 * o.a11 + a22 * o.a22 + T(2) * (a01 * o.a01 + a02 * o.a02 + a12 * o.a12);
  }
  T max_abs() const {
    using std::fabs;
    return std::max({fabs(a00), fabs(a11), fabs(a22), fabs(a01), fabs(a02), fabs(a12)});
  }
  T at(int i, int j) const {
    if (i > j) std::swap(i, j);
    if (i == j) return i == 0 ? a00 : (i == 1 ? a11 : a22);
    return (i == 0 && j == 1) ? a01 : ((i == 0) ? a02 : a12);
  }
};

template <class T>
struct Problem {
  Vec3<T> x_in[3];    // bearings as given
  Vec3<T> x[3];       // unit bearings
  Vec3<T> X[3];       // world points
  T b12, b13, b23;    // bearing cosines
  T d12, d13, d23;    // squared distances, divided by `scale`
  T scale;            // max squared distance
  Sym3<T> D1, D2;     // the two homogeneous conics (see the contract comment)
  T D1_max, D2_max;   // largest |entry| of D1 and D2
};

template <class T>
Problem<T> make_problem(const std::array<Vec3<T>, 3>& bearings, const std::array<Vec3<T>, 3>& points) {
  Problem<T> P;
  for (int i = 0; i < 3; ++i) {
    P.x_in[i] = bearings[i];
    P.x[i] = normalized(bearings[i]);
    P.X[i] = points[i];
  }
  P.b12 = dot(P.x[0], P.x[1]);
  P.b13 = dot(P.x[0], P.x[2]);
  P.b23 = dot(P.x[1], P.x[2]);
  const Vec3<T> e12 = P.X[0] - P.X[1], e13 = P.X[0] - P.X[2], e23 = P.X[1] - P.X[2];
  const T d12 = dot(e12, e12), d13 = dot(e13, e13), d23 = dot(e23, e23);
  P.scale = std::max({d12, d13, d23});
  P.d12 = d12 / P.scale;
  P.d13 = d13 / P.scale;
  P.d23 = d23 / P.scale;
  // D1 = d13 M12 - d12 M13 and D2 = d23 M13 - d13 M23, written out (entries 00 11 22 01 02 12).
  const T z = T(0);
  P.D1 = {P.d13 - P.d12, P.d13, -P.d12, -P.d13 * P.b12, P.d12 * P.b13, z};
  P.D2 = {P.d23, -P.d13, P.d23 - P.d13, z, -P.d23 * P.b13, P.d13 * P.b23};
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

// L^T M_AB L, L^T M_AC L, L^T M_BC L: the squared camera-frame distances (M_ij are sparse,
// so these are written out rather than taken through Sym3).
template <class T>
Vec3<T> squared_distances(const Problem<T>& P, const Vec3<T>& L) {
  const T aa = L.x * L.x, bb = L.y * L.y, cc = L.z * L.z;
  return {aa + bb - T(2) * P.b12 * L.x * L.y, aa + cc - T(2) * P.b13 * L.x * L.z, bb + cc - T(2) * P.b23 * L.y * L.z};
}

// Residuals of the three distance equations (scaled units).
template <class T>
Vec3<T> residual(const Problem<T>& P, const Vec3<T>& L) {
  const Vec3<T> q = squared_distances(P, L);
  return {q.x - P.d12, q.y - P.d13, q.z - P.d23};
}

// Halved gradients M_ij L of the three squared distances (the Jacobian's rows over 2).
template <class T>
void half_gradients(const Problem<T>& P, const Vec3<T>& L, Vec3<T>& g1, Vec3<T>& g2, Vec3<T>& g3) {
  g1 = {L.x - P.b12 * L.y, L.y - P.b12 * L.x, T(0)};
  g2 = {L.x - P.b13 * L.z, T(0), L.z - P.b13 * L.x};
  g3 = {T(0), L.y - P.b23 * L.z, L.z - P.b23 * L.y};
}

template <class T>
T max_abs3(const Vec3<T>& v) {
  using std::fabs;
  return std::max({fabs(v.x), fabs(v.y), fabs(v.z)});
}

template <class T>
struct Refined {
  Vec3<T> L;
  T err;  // max |residual| at L
};

// Newton steps on the three distance equations (a square system). Near a double root a
// step may first raise the residual before converging, so all steps are taken and the
// iterate with the smallest residual is returned: refinement never harms a solution.
template <class T>
Refined<T> refine_depths(const Problem<T>& P, Vec3<T> L) {
  using std::fabs;
  Refined<T> best{L, max_abs3(residual(P, L))};
  // Residuals at this level are rounding: further steps cannot improve the solution.
  const T floor = T(4) * std::numeric_limits<T>::epsilon() * (T(1) + dot(L, L));
  for (int it = 0; it < 4 && best.err > floor; ++it) {
    const Vec3<T> r = residual(P, L);
    Vec3<T> g1, g2, g3;  // the Jacobian's rows are 2 g1, 2 g2, 2 g3
    half_gradients(P, L, g1, g2, g3);
    const Vec3<T> c23 = cross(g2, g3), c31 = cross(g3, g1), c12 = cross(g1, g2);
    const T det = dot(g1, c23);
    if (!(fabs(det) > std::numeric_limits<T>::epsilon() * dot(L, L) * dot(L, L) * dot(L, L) / T(8))) break;
    // The inverse of the matrix with rows g1, g2, g3 has columns c23, c31, c12 over det.
    L = L - (T(0.5) / det) * (r.x * c23 + r.y * c31 + r.z * c12);
    const T err = max_abs3(residual(P, L));
    if (!(err == err)) break;  // NaN: keep the best so far
    if (err < best.err) best = {L, err};
  }
  return best;
}

// Scale a projective solution to the distances and keep it if all depths are positive.
template <class T>
void add_solution(const Problem<T>& P, Vec3<T> L, bool tangent, DepthSolutions<T>& out) {
  using std::fabs;
  using std::sqrt;
  // Physical only if all depths share a sign (checked before any scaling work).
  if (L.x + L.y + L.z < T(0)) L = T(-1) * L;
  if (!(L.x > T(0) && L.y > T(0) && L.z > T(0))) return;
  const Vec3<T> sq = squared_distances(P, L);
  const T den = sq.x + sq.y + sq.z;
  if (!(den > T(0))) return;
  const Refined<T> refined = refine_depths(P, sqrt((P.d12 + P.d13 + P.d23) / den) * L);
  L = refined.L;
  if (!(L.x > T(0) && L.y > T(0) && L.z > T(0))) return;
  // A solution satisfies the equations to working precision, or it is not one.
  const T tol = T(1e4) * std::numeric_limits<T>::epsilon() * (T(1) + dot(L, L));
  if (!(refined.err <= tol)) return;
  // Relative determinant of the Jacobian: about the relative distance to another solution
  // (0 for a multiple one). Below 1e-6 the two may have been found from different lines,
  // each decided by rounding, so the instance is re-solved in double-double.
  Vec3<T> g1, g2, g3;
  half_gradients(P, L, g1, g2, g3);
  const T det = dot(g1, cross(g2, g3));
  const T gram = dot(g1, g1) * dot(g2, g2) * dot(g3, g3);
  const bool near_other = det * det < T(1e-12) * gram;
  if (near_other) out.ill_conditioned = true;
  // In double-double (the final precision of ill-conditioned instances) a Jacobian this
  // singular means another solution within ~1e-12 relative: one multiple solution in
  // double output.
  if (std::is_same<T, ddouble>::value && det * det < T(1e-24) * gram) tangent = true;
  for (int k = 0; k < out.n; ++k) {
    const Vec3<T> diff = out.L[k] - L;
    if (max_abs3(diff) <= T(1e-10) * max_abs3(L)) {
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
  for (int it = 0; it < 12; ++it) {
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
    const T floor = T(16) * std::numeric_limits<T>::epsilon() * (T(1) + dot(fit.m, fit.m));
    const bool converged = err <= floor || (it > 6 && !(err < last));
    if (converged && !(err <= T(1e3) * floor)) return false;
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

template <class T>
void add_solution(const Problem<T>& P, Vec3<T> L, bool tangent, DepthSolutions<T>& out);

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
    b[i] = convert<U>(P.x_in[i]);
    X[i] = convert<U>(P.X[i]);
  }
  return make_problem(b, X);
}

// Resolve a near-double pair guessed at midpoint m0 along direction n0 (both scaled
// depths). Returns false if the pair model does not converge.
template <class T>
bool resolve_pair(const Problem<T>& P, const Vec3<T>& m0, const Vec3<T>& n0, DepthSolutions<T>& out) {
  using std::sqrt;
  PairFit<T> fit{m0, n0, T(0)};
  if (!fit_pair(P, fit)) return false;
  const T noise = T(16) * fit.s_error + T(64) * std::numeric_limits<T>::epsilon() * dot(fit.m, fit.m) / dot(fit.n, fit.n);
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
      const ddouble wnoise = ddouble(16) * wide.s_error +
                             ddouble(64) * std::numeric_limits<ddouble>::epsilon() * dot(wide.m, wide.m) / dot(wide.n, wide.n);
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
    if (size > T(1e-2)) break;  // D1 restricts well: D2 gives a proportional quadratic
  }
  if (!(size > T(0))) return;  // the line lies on both conics: not a finite solution set
  T disc = B * B - A * Cc;
  const T spread = B * B + fabs(A * Cc);
  if (fabs(disc) <= T(1e-4) * spread) {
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
  const T tiny = T(64) * std::numeric_limits<T>::epsilon() * cmax * cmax;
  int i = 0;
  if (fabs(B.a11) > fabs(B.at(i, i))) i = 1;
  if (fabs(B.a22) > fabs(B.at(i, i))) i = 2;
  const T bii = B.at(i, i);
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
  // Real pair: C = (l m^T + m l^T)/2, adj C = -w w^T/4 with w = l x m; then
  // l m^T = C - [w]x / 2 is of rank one.
  const T wi = T(2) * sqrt(-bii);
  const Vec3<T> w = (T(-4) / wi) * Vec3<T>{B.at(0, i), B.at(1, i), B.at(2, i)};
  T Lm[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Lm[r][c] = C.at(r, c);
  Lm[0][1] += w.z / T(2);
  Lm[0][2] -= w.y / T(2);
  Lm[1][2] += w.x / T(2);
  Lm[1][0] -= w.z / T(2);
  Lm[2][0] += w.y / T(2);
  Lm[2][1] -= w.x / T(2);
  int br = 0, bc = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (fabs(Lm[r][c]) > fabs(Lm[br][bc])) {
        br = r;
        bc = c;
      }
  const Vec3<T> l{Lm[0][bc], Lm[1][bc], Lm[2][bc]};
  const Vec3<T> m{Lm[br][0], Lm[br][1], Lm[br][2]};
  intersect_line(P, l, out);
  intersect_line(P, m, out);
}

template <class T>
DepthSolutions<T> solve_depths(const Problem<T>& P) {
  using std::fabs;
  DepthSolutions<T> out;
  const Sym3<T>& D1 = P.D1;
  const Sym3<T>& D2 = P.D2;
  // det(D1 + g D2) = c3 g^3 + c2 g^2 + c1 g + c0.
  const T c3 = D2.det(), c0 = D1.det();
  const T c2 = D1.trace_product(D2.adj()), c1 = D2.trace_product(D1.adj());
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
    for (int k = 0; k < nroots; ++k) members[count++] = in_g ? D1 + D2.scaled(roots[k]) : D1.scaled(roots[k]) + D2;
  } else {
    members[count++] = D1;
    members[count++] = D2;
    if (c2 != T(0)) members[count++] = D1 + D2.scaled(-c1 / c2);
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

// Orthonormal frame of a triangle: e1 along p0 -> p1, e2 in its plane, e3 = e1 x e2.
template <class T>
struct Frame {
  Vec3<T> e1, e2, e3;
};

template <class T>
Frame<T> triangle_frame(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& p2) {
  const Vec3<T> e1 = normalized(p1 - p0);
  const Vec3<T> w = p2 - p0;
  const Vec3<T> e2 = normalized(w - dot(w, e1) * e1);
  return {e1, e2, cross(e1, e2)};
}

// The rotation taking frame `world` onto frame `cam`: R = F E^T = sum_k f_k e_k^T.
template <class T>
Mat3<T> rotation_between(const Frame<T>& cam, const Frame<T>& world) {
  Mat3<T> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      R.m[i][j] = cam.e1[i] * world.e1[j] + cam.e2[i] * world.e2[j] + cam.e3[i] * world.e3[j];
  return R;
}

}  // namespace detail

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
  const detail::Frame<T> world = detail::triangle_frame(P.X[0], P.X[1], P.X[2]);
  const T unit = sqrt(P.scale);
  int n = 0;
  for (int k = 0; k < depths.n && n < 4; ++k) {
    const Vec3<T> L = unit * depths.L[k];
    const Vec3<T> c0 = L.x * P.x[0], c1 = L.y * P.x[1], c2 = L.z * P.x[2];
    Pose<T> pose;
    pose.R = detail::rotation_between(detail::triangle_frame(c0, c1, c2), world);
    pose.t = c0 - pose.R * P.X[0];
    // NaN and Inf propagate into this sum, so one test covers all twelve entries.
    T sum = pose.t.x + pose.t.y + pose.t.z;
    for (int i = 0; i < 3; ++i) sum += pose.R.m[i][0] + pose.R.m[i][1] + pose.R.m[i][2];
    using std::isfinite;
    if (!isfinite(sum)) continue;
    if (tangent) (*tangent)[n] = depths.tangent[k];
    cam_from_world[n++] = pose;
  }
  return n;
}

template <class T>
inline int solve(const std::array<Vec3<T>, 3>& bearings_in_cam, const std::array<Vec3<T>, 3>& points_in_world,
                 std::array<Pose<T>, 4>& cam_from_world, std::array<bool, 4>* tangent = nullptr) {
  if constexpr (std::is_same<T, float>::value) {
    // float input is solved in double (the lean path's certificates need more than float's
    // 24 bits, and the complete solver is more accurate there) and the poses, exact to
    // double precision, are rounded to float once; a pose outside float's range is dropped.
    std::array<Vec3<double>, 3> b, X;
    for (int i = 0; i < 3; ++i) {
      b[i] = {bearings_in_cam[i].x, bearings_in_cam[i].y, bearings_in_cam[i].z};
      X[i] = {points_in_world[i].x, points_in_world[i].y, points_in_world[i].z};
    }
    std::array<Pose<double>, 4> wide;
    std::array<bool, 4> wide_tangent{};
    const int m = solve(b, X, wide, &wide_tangent);
    int n = 0;
    for (int k = 0; k < m; ++k) {
      Pose<float> pose;
      bool finite = true;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) pose.R.m[r][c] = static_cast<float>(wide[k].R.m[r][c]);
        pose.t[r] = static_cast<float>(wide[k].t[r]);
        finite = finite && std::isfinite(pose.t[r]);
      }
      if (!finite) continue;
      if (tangent) (*tangent)[n] = wide_tangent[k];
      cam_from_world[n++] = pose;
    }
    return n;
  } else if constexpr (std::is_floating_point<T>::value) {
    // Instances certified generic (almost all real ones) take the lean path; it refuses,
    // rather than guesses, everything near a degenerate or rounding-decided configuration.
    const int n = detail::solve_generic(bearings_in_cam, points_in_world, cam_from_world);
    if (n >= 0) {
      if (tangent) tangent->fill(false);
      return n;
    }
  }
  return solve_complete(bearings_in_cam, points_in_world, cam_from_world, tangent);
}

}  // namespace p3p
