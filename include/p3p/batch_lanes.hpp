// p3p/batch_lanes.hpp — the lean path of generic.hpp for P3P_LANES instances at once, one
// instance per lane of a SIMD register (structure of arrays). Included by batch.hpp only,
// once per instruction set, inside a `#pragma GCC target` region and with P3P_LANES and
// P3P_LANES_NS defined (no include guard on purpose).
//
// Contract.
//   void P3P_LANES_NS::solve_lanes(bearings, points, out, counts)
// takes P3P_LANES consecutive instances (rows A, B, C of 3 doubles: bearings in the camera
// frame, points in the world frame) and, per lane, either writes counts[l] = n in 0..4 and
// the poses out[l][0..n) (cam_from_world, the poses solve_generic<double> returns, bit for
// bit) or writes counts[l] = -1: the lean path refuses that instance and claims nothing
// (the caller runs the scalar solver on it).
//
// Method: generic.hpp's steps, each evaluated for every lane with the same operations in
// the same order (IEEE double), so every value a lane computes is the scalar path's value
// where neither contracts products into fused multiply-adds (P3P_NO_FMA_DISPATCH: the
// region's target enables no FMA), and the same to rounding where both do (dispatch.hpp).
// Branches become masks: a refusal is a sticky lane mask, a choice (the orientation of the
// cubic, the member's scaling, the adjugate's axis, the member used for the lines) a
// select between both sides, and the four candidates (two lines, two points each) are
// computed for every lane with an activity mask each, in the scalar order, so that the
// poses of a lane are compacted in the order the scalar path writes them. Newton steps run
// in step on every lane and are kept where the scalar loop would have taken them.
// The thresholds are generic.hpp's (named there with their reasons); solve_generic is the
// specification, and tests/cpp/test_batch.cpp checks the two agree. Rare cases that
// solve_generic resolves the lanes refuse instead (a near-double pair of the cubic's
// roots; a depth near zero, which solve_generic proves by its Newton-Kantorovich bound;
// a rotation the residual bound cannot certify, which solve_generic checks pose by pose):
// batch.hpp runs refused lanes through solve_checked, whose lean path is solve_generic
// itself, so those rows are solve's answers.

namespace p3p {
namespace detail {
namespace P3P_LANES_NS {

constexpr int W = P3P_LANES;
typedef double D __attribute__((vector_size(8 * P3P_LANES)));
typedef long long M __attribute__((vector_size(8 * P3P_LANES)));

#define P3P_LANE_INLINE inline __attribute__((always_inline))

P3P_LANE_INLINE D splat(double v) { return D{} + v; }
// m ? a : b per lane (m all ones or all zeros): one blend or masked move.
P3P_LANE_INLINE D sel(M m, D a, D b) { return m ? a : b; }
P3P_LANE_INLINE D vabs(D a) { return (D)((M)a & 0x7fffffffffffffffLL); }
// std::max(a, b) = a < b ? b : a and std::min(a, b) = b < a ? b : a, NaN included.
P3P_LANE_INLINE D vmax(D a, D b) { return sel(a < b, b, a); }
P3P_LANE_INLINE D vmin(D a, D b) { return sel(b < a, b, a); }
P3P_LANE_INLINE D vsqrt(D a) {
#if P3P_LANES == 8
  return (D)_mm512_sqrt_pd((__m512d)a);
#else
  return (D)_mm256_sqrt_pd((__m256d)a);
#endif
}
P3P_LANE_INLINE bool none(M m) {
#if P3P_LANES == 8
  return _mm512_test_epi64_mask((__m512i)m, (__m512i)m) == 0;
#else
  return _mm256_testz_si256((__m256i)m, (__m256i)m) != 0;
#endif
}

struct V3 {
  D x, y, z;
};
P3P_LANE_INLINE V3 operator+(const V3& u, const V3& v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
P3P_LANE_INLINE V3 operator-(const V3& u, const V3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
P3P_LANE_INLINE V3 operator*(D s, const V3& v) { return {s * v.x, s * v.y, s * v.z}; }
P3P_LANE_INLINE D dot(const V3& u, const V3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
P3P_LANE_INLINE V3 cross(const V3& u, const V3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
P3P_LANE_INLINE D max_abs3(const V3& v) { return vmax(vabs(v.x), vmax(vabs(v.y), vabs(v.z))); }
P3P_LANE_INLINE V3 sel(M m, const V3& a, const V3& b) { return {sel(m, a.x, b.x), sel(m, a.y, b.y), sel(m, a.z, b.z)}; }

// roots.hpp's cube_root_pair per lane, for a > 0: the bit-level guess lane by lane (a
// 64-bit division by 3 has no vector form), the same four Newton steps; `r` is
// a^(-1/3). Lanes outside its range give values that the caller replaces.
P3P_LANE_INLINE D inverse_cube_root(D a) {
  D r;
  for (int l = 0; l < W; ++l) r[l] = inverse_cube_root_guess(a[l]);
  refine_inverse_cube_root(a, r);
  return r;
}

// The pencil's values per lane that the candidates' refinement and poses read.
struct Lanes {
  V3 x[3];                       // unit bearings
  D b12, b13, b23, d12, d13, d23, scale, normal_sq;
  D unit;                        // sqrt(scale)
  V3 world_inverse[3];
  V3 X0;
};

P3P_LANE_INLINE V3 squared_distances(const Lanes& P, const V3& L) {
  const D aa = L.x * L.x, bb = L.y * L.y, cc = L.z * L.z;
  return {aa + bb - 2.0 * P.b12 * L.x * L.y, aa + cc - 2.0 * P.b13 * L.x * L.z, bb + cc - 2.0 * P.b23 * L.y * L.z};
}

// The two candidates of one line through scaled_to_distances, refined<false>(., 2), the
// checks that follow in solve_generic and pose_from_depths, side by side (two independent
// chains of divisions and square roots keep the vector units busy); `active[k]` lanes
// only matter. Returns the lanes refused (among the active ones); writes each active
// lane's pose into R[k], t[k].
P3P_LANE_INLINE M candidate_poses(const Lanes& P, const V3 L[2], const M active[2], D rotation_residual, D R[2][9], V3 t[2]) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  V3 u[2], r[2];
  D size[2], err[2];
  M stepping[2], refuse = M{};
  for (int k = 0; k < 2; ++k) {  // scaled_to_distances
    const V3 h = squared_distances(P, L[k]);
    const D f2 = (P.d12 + P.d13 + P.d23) / (h.x + h.y + h.z);
    D f = vsqrt(f2);
    f = sel(L[k].x < 0.0, -f, f);
    r[k] = {f2 * h.x - P.d12, f2 * h.y - P.d13, f2 * h.z - P.d23};
    u[k] = f * L[k];
    size[k] = 1.0 + f2 * dot(L[k], L[k]);
    err[k] = max_abs3(r[k]);
    stepping[k] = active[k];
  }
  // refined<false>(., 2): a step where the scalar loop takes it (err above the floor; a
  // NaN err stops it there too).
  for (int it = 0; it < 2; ++it) {
    for (int k = 0; k < 2; ++k) stepping[k] = stepping[k] & (err[k] > (4.0 * eps) * size[k]);
    if (none(stepping[0] | stepping[1])) break;
    for (int k = 0; k < 2; ++k) {
      const V3 v = u[k];
      const D al = v.x - P.b12 * v.y, be = v.y - P.b12 * v.x, ga = v.x - P.b13 * v.z, de = v.z - P.b13 * v.x,
              ep = v.y - P.b23 * v.z, ze = v.z - P.b23 * v.y;
      const D hh = 0.5 / (al * de * ep + be * ga * ze);
      const D r1 = r[k].x, r2 = r[k].y, r3 = r[k].z;
      const V3 nu = {v.x + hh * (-r1 * de * ep - r2 * ze * be + r3 * be * de),
                     v.y + hh * (-r1 * ga * ze + r2 * ze * al - r3 * al * de),
                     v.z + hh * (r1 * ga * ep - r2 * ep * al - r3 * be * ga)};
      const V3 s = squared_distances(P, nu);
      const V3 nr = {s.x - P.d12, s.y - P.d13, s.z - P.d23};
      const D nerr = max_abs3(nr);
      u[k] = sel(stepping[k], nu, u[k]);
      r[k] = sel(stepping[k], nr, r[k]);
      err[k] = sel(stepping[k], nerr, err[k]);
    }
  }
  for (int k = 0; k < 2; ++k) {
    refuse |= active[k] & ~(err[k] <= distance_residual_eps * eps * size[k]);  // solves_distance_equations
    const D u_min = vmin(u[k].x, vmin(u[k].y, u[k].z)), u_max = vmax(u[k].x, vmax(u[k].y, u[k].z));
    refuse |= active[k] & ~(u_min > lean::depth_near_zero * u_max);
    refuse |= active[k] & ~(err[k] + (4.0 * eps) * size[k] <= rotation_residual);
    // pose_from_depths
    const V3 c0 = (P.unit * u[k].x) * P.x[0];
    const V3 y01 = c0 - (P.unit * u[k].y) * P.x[1], y02 = c0 - (P.unit * u[k].z) * P.x[2];
    const V3 y3 = cross(y01, y02);
    const V3* w = P.world_inverse;
    const V3* cols[3] = {&y01, &y02, &y3};
    D* Rk = R[k];
    Rk[0] = cols[0]->x * w[0].x + cols[1]->x * w[1].x + cols[2]->x * w[2].x;
    Rk[1] = cols[0]->x * w[0].y + cols[1]->x * w[1].y + cols[2]->x * w[2].y;
    Rk[3] = cols[0]->y * w[0].x + cols[1]->y * w[1].x + cols[2]->y * w[2].x;
    Rk[4] = cols[0]->y * w[0].y + cols[1]->y * w[1].y + cols[2]->y * w[2].y;
    Rk[6] = cols[0]->z * w[0].x + cols[1]->z * w[1].x + cols[2]->z * w[2].x;
    Rk[7] = cols[0]->z * w[0].y + cols[1]->z * w[1].y + cols[2]->z * w[2].y;
    Rk[2] = Rk[3] * Rk[7] - Rk[6] * Rk[4];
    Rk[5] = Rk[6] * Rk[1] - Rk[0] * Rk[7];
    Rk[8] = Rk[0] * Rk[4] - Rk[3] * Rk[1];
    const V3 RX = {Rk[0] * P.X0.x + Rk[1] * P.X0.y + Rk[2] * P.X0.z, Rk[3] * P.X0.x + Rk[4] * P.X0.y + Rk[5] * P.X0.z,
                   Rk[6] * P.X0.x + Rk[7] * P.X0.y + Rk[8] * P.X0.z};
    t[k] = c0 - RX;
    const D s = t[k].x + t[k].y + t[k].z;
    refuse |= active[k] & ~(s - s == 0.0);
  }
  return refuse;
}

// The entries of D1 (p: 00 01 02 11 22) and D2 (q: 00 02 11 22 12) per lane (pencil.hpp's
// conics; D1's 12 and D2's 01 entries are 0).
struct Conics {
  D p0, p1, p2, p3, p4, q0, q2, q3, q4, q5;
};

// W instances' rows (9 doubles each) into lanes, and fill_pencil<double, true> per lane with
// the lean path's range and collinearity refusals (the mask returned).
P3P_LANE_INLINE M lane_pencil(const double* bearings, const double* points, Lanes& P, Conics& K) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  constexpr double huge = std::numeric_limits<double>::max();
  constexpr double safe_min = std::numeric_limits<double>::min() / eps;
  V3 b[3], X[3];
  for (int i = 0; i < 3; ++i) {
    for (int l = 0; l < W; ++l) {
      b[i].x[l] = bearings[9 * l + 3 * i], b[i].y[l] = bearings[9 * l + 3 * i + 1], b[i].z[l] = bearings[9 * l + 3 * i + 2];
      X[i].x[l] = points[9 * l + 3 * i], X[i].y[l] = points[9 * l + 3 * i + 1], X[i].z[l] = points[9 * l + 3 * i + 2];
    }
  }
  const D n0 = dot(b[0], b[0]), n1 = dot(b[1], b[1]), n2 = dot(b[2], b[2]);
  M refuse = ~((vmin(n0, vmin(n1, n2)) >= safe_min) & (vmax(n0, vmax(n1, n2)) <= huge));
  // fill_pencil<double, true>
  P.x[0] = (1.0 / vsqrt(n0)) * b[0];
  P.x[1] = (1.0 / vsqrt(n1)) * b[1];
  P.x[2] = (1.0 / vsqrt(n2)) * b[2];
  P.b12 = dot(P.x[0], P.x[1]);
  P.b13 = dot(P.x[0], P.x[2]);
  P.b23 = dot(P.x[1], P.x[2]);
  const V3 e01 = X[0] - X[1], e02 = X[0] - X[2], e12 = X[1] - X[2];
  const D a12 = dot(e01, e01), a13 = dot(e02, e02), a23 = dot(e12, e12);
  const V3 normal = cross(e01, e02);
  P.normal_sq = dot(normal, normal);
  P.scale = vmax(a12, vmax(a13, a23));
  const D inv = 1.0 / P.scale;
  P.d12 = a12 * inv, P.d13 = a13 * inv, P.d23 = a23 * inv;
  K = {P.d13 - P.d12, -P.d13 * P.b12, P.d12 * P.b13, P.d13, -P.d12,
       P.d23, -P.d23 * P.b13, -P.d13, P.d23 - P.d13, P.d13 * P.b23};
  const D inn = 1.0 / P.normal_sq;
  P.world_inverse[0] = inn * cross(e02, normal);
  P.world_inverse[1] = inn * cross(normal, e01);
  P.world_inverse[2] = inn * normal;
  P.X0 = X[0];

  const double collinear_sin2 = lean::collinear_sin2_eps * eps;
  refuse |= ~((P.normal_sq > collinear_sin2 * a12 * a13) & (P.normal_sq >= safe_min) & (P.scale <= huge));
  return refuse;
}

// pencil_cubic and separated_root_monic_cubic per lane: a root of the pencil's cubic in g
// (in_g) or in 1/g, with the lean path's refusals; one_real where the cubic has one real
// root beyond doubt.
P3P_LANE_INLINE D lane_cubic_root(const Conics& K, M& refuse, M& in_g, M& one_real) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const D p0 = K.p0, p1 = K.p1, p2 = K.p2, p3 = K.p3, p4 = K.p4, q0 = K.q0, q2 = K.q2, q3 = K.q3, q4 = K.q4, q5 = K.q5;
  // pencil_cubic
  const D c0 = p0 * p3 * p4 - p1 * p1 * p4 - p2 * p2 * p3;
  const D c1 = q0 * p3 * p4 + q3 * (p0 * p4 - p2 * p2) + q4 * (p0 * p3 - p1 * p1) + 2.0 * p2 * (p1 * q5 - q2 * p3);
  const D c2 = p0 * (q3 * q4 - q5 * q5) + p3 * (q0 * q4 - q2 * q2) + p4 * q0 * q3 + 2.0 * q2 * (p1 * q5 - p2 * q3);
  const D c3 = q0 * (q3 * q4 - q5 * q5) - q2 * q2 * q3;
  in_g = vabs(c3) >= vabs(c0);
  const D lead = sel(in_g, c3, c0);
  const double c_error = lean::cubic_error_eps * eps;
  refuse |= ~(vabs(lead) > lean::lead_margin * c_error);
  const D il = 1.0 / lead;
  const D coef_error = c_error * vabs(il);
  // separated_root_monic_cubic(A, B, C, coef_error, 1e3 eps)
  const D A = sel(in_g, c2 * il, c1 * il), B = sel(in_g, c1 * il, c2 * il), C = sel(in_g, c0 * il, c3 * il);
  const D a3 = A * (1.0 / 3.0);
  const D Q = a3 * a3 - B * (1.0 / 3.0);
  const D Rc = (a3 * a3 - B / 2.0) * a3 + C / 2.0;
  const D Dc = Rc * Rc - Q * Q * Q;
  const D q_size = a3 * a3 + vabs(B) / 3.0;
  const D r_size = vabs(a3) * q_size + vabs(C) / 2.0;
  const D size = q_size * q_size * q_size + r_size * r_size;
  const D moved = coef_error * (2.0 * vabs(Rc) * vabs(a3 * a3 - B / 6.0) + 2.0 * Q * Q * vabs(a3) + vabs(a3 * Rc) + Q * Q + vabs(Rc));
  const D noise = (lean::discriminant_rounding_eps * eps) * size + 64.0 * moved;
  refuse |= ~(vabs(Dc) > noise);
  // Each branch (one real root: Cardano; three: a fit and a Halley step) only where some lane
  // still needs it (vector divisions and square roots are dear).
  const M one_root = Dc > 0.0;
  D u_one = splat(0.0), u_three = splat(0.0);
  if (!none(one_root & ~refuse)) {
    // u = -sign(R) r (a r + Q) with r = a^(-1/3); libm's cbrt and u = S + Q / S for the
    // lanes outside cube_root_pair's range (roots.hpp).
    const D a = vabs(Rc) + vsqrt(Dc);
    const D r = inverse_cube_root(a);
    D u = r * (a * r + Q);
    const M special = one_root & ~refuse & ~((a >= 1.0 / cube_root_range) & (a <= cube_root_range));
    if (!none(special)) {
      for (int l = 0; l < W; ++l) {
        if (!special[l]) continue;
        const double S = std::cbrt(a[l]);
        u[l] = S + Q[l] / S;
      }
    }
    u_one = sel(Rc > 0.0, -u, u);
  }
  if (!none(~one_root & ~refuse)) {
    const D sq = vsqrt(Q);
    D z = -Rc / (Q * sq);
    z = sel(z > 1.0, splat(1.0), sel(z < -1.0, splat(-1.0), z));
    const D za = vabs(z), s = vsqrt(1.0 - za), s2 = s * s;
    D v = (1.000000121 + 0.8164895606 * s) +
          s2 * ((-0.1110113867 + 0.0372045297 * s) + s2 * ((-0.014623873 + 0.004873994769 * s) + s2 * -0.0008822343995));
    const D f = (v * v - 3.0) * v + 2.0 * za, df = 3.0 * (v * v - 1.0);
    v -= f * df / (df * df - 3.0 * v * f);
    u_three = sel(z < 0.0, sq * v, -(sq * v));
  }
  const D root = sel(one_root, u_one, u_three) - a3;
  refuse |= ~(root == root);
  one_real = Dc > 1e3 * noise;
  return root;
}

// The poses, compacted per lane in candidate order; counts[l] = -1 where the lane refused.
P3P_LANE_INLINE void write_lanes(M refuse, const M (&physical)[4], const D (&R)[4][9], const V3 (&t)[4], Pose<double>* out,
                                 int* counts) {
  for (int l = 0; l < W; ++l) {
    if (refuse[l]) {
      counts[l] = -1;
      continue;
    }
    int n = 0;
    for (int c = 0; c < 4; ++c) {
      if (!physical[c][l]) continue;
      Pose<double>& pose = out[4 * l + n++];
      for (int e = 0; e < 9; ++e) pose.R.m[e / 3][e % 3] = R[c][e][l];
      pose.t = {t[c].x[l], t[c].y[l], t[c].z[l]};
    }
    counts[l] = n;
  }
}

// `bearings` and `points`: W instances of 9 doubles each (rows A, B, C).
inline void solve_lanes(const double* bearings, const double* points, Pose<double>* out, int* counts) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  Lanes P;
  Conics K;
  M refuse = lane_pencil(bearings, points, P, K);
  const D p0 = K.p0, p1 = K.p1, p2 = K.p2, p3 = K.p3, p4 = K.p4, q0 = K.q0, q2 = K.q2, q3 = K.q3, q4 = K.q4, q5 = K.q5;
  M in_g, one_real;
  const D root = lane_cubic_root(K, refuse, in_g, one_real);
  const double c_error = lean::cubic_error_eps * eps;
  // The member g1 D1 + g2 D2, (g1, g2) = (1, root) or (root, 1); the bounds of the checks
  // scaled by s^3 and s^2, s = max(1, |root|).
  const D g1 = sel(in_g, splat(1.0), root), g2 = sel(in_g, root, splat(1.0));
  const D scale = vmax(splat(1.0), vabs(root)), scale2 = scale * scale;
  const D m00 = g1 * p0 + g2 * q0, m11 = g1 * p3 + g2 * q3, m22 = g1 * p4 + g2 * q4, m01 = g1 * p1, m02 = g1 * p2 + g2 * q2,
          m12 = g2 * q5;
  const M use_d1 = vabs(g2) >= vabs(g1);
  const D A00 = m11 * m22 - m12 * m12, A11 = m00 * m22 - m02 * m02, A22 = m00 * m11 - m01 * m01, A01 = m02 * m12 - m01 * m22,
          A02 = m01 * m12 - m02 * m11, A12 = m01 * m02 - m00 * m12;
  refuse |= ~(vabs(m00 * A00 + m01 * A01 + m02 * A02) <= lean::member_det_margin * c_error * scale2 * scale);
  const M ax1 = A11 < A00;
  const M ax2 = A22 < sel(ax1, A11, A00);
  const M is2 = ax2, is1 = ax1 & ~ax2, is0 = ~ax1 & ~ax2;
  const D diag = sel(is2, A22, sel(is1, A11, A00));
  refuse |= ~(diag < -(lean::separate_lines_eps * eps) * scale2);
  // split_line_pair
  const V3 w = {sel(is0, A00, sel(is1, A01, A02)), sel(is0, A01, sel(is1, A11, A12)), sel(is0, A02, sel(is1, A12, A22))};
  const D mjj = sel(is0, m11, m00), mkk = sel(is2, m11, m22), mjk = sel(is0, m12, sel(is1, m02, m01));
  const D sq_l = vsqrt(-diag);
  const D qq = sel(mjk >= 0.0, -(mjk + sq_l), sq_l - mjk);
  const D pj[2] = {qq, mkk}, pk[2] = {mjj, qq};
  V3 Pl[2];
  for (int n = 0; n < 2; ++n) {
    Pl[n] = {sel(is0, splat(0.0), pj[n]), sel(is0, pj[n], sel(is1, splat(0.0), pk[n])), sel(is2, splat(0.0), pk[n])};
  }
  // The conic K the lines are intersected with, and its vertex terms.
  const V3 kw1 = {p0 * w.x + p1 * w.y + p2 * w.z, p1 * w.x + p3 * w.y, p2 * w.x + p4 * w.z};   // D1_times
  const V3 kw2 = {q0 * w.x + q2 * w.z, q3 * w.y + q5 * w.z, q2 * w.x + q5 * w.y + q4 * w.z};   // D2_times
  const V3 kw = sel(use_d1, kw1, kw2);
  const D qa = dot(kw, w);
  refuse |= ~(vabs(qa) > lean::vertex_off_conic * dot(w, w));
  // diagonal_j, off_diagonal_jk, diagonal_k of D1 (a12 = 0) and D2 (a01 = 0) at the axis.
  const D kjj = sel(use_d1, sel(is0, p3, p0), sel(is0, q3, q0));
  const D kjk = sel(use_d1, sel(is0, splat(0.0), sel(is1, p2, p1)), sel(is0, q5, sel(is1, q2, splat(0.0))));
  const D kkk = sel(use_d1, sel(is2, p3, p4), sel(is2, q3, q4));
  const D kwj = sel(is0, kw.y, kw.x), kwk = sel(is2, kw.y, kw.z);
  // residual_for_rotation (pencil.hpp) with rotation_tolerance<double>()
  const D flatness = P.normal_sq / (P.scale * P.scale);
  const D rotation_residual = flatness * (rotation_tolerance<double>() / (2 * rotation_deviation_per_residual)) -
                              (rotation_rounding_eps / rotation_deviation_per_residual) * eps;
  P.unit = vsqrt(P.scale);
  refuse |= ~(max_abs3(P.X0) <= lean::far_coordinates * P.unit);

  D R[4][9];
  V3 t[4];
  M physical[4];
  M line_active = ~refuse;
  for (int which = 0; which < 2; ++which) {
    const D qb = kwj * pj[which] + kwk * pk[which];
    const D qc = (kjj * pj[which] + 2.0 * kjk * pk[which]) * pj[which] + kkk * pk[which] * pk[which];
    const D disc = qb * qb - qa * qc;
    refuse |= line_active & ~(vabs(disc) > (lean::line_discriminant_margin_eps * eps) * (qb * qb + vabs(qa * qc)));
    const M complex_pair = disc < 0.0;
    const M real_line = line_active & ~refuse & ~complex_pair;
    const D sd = vsqrt(disc);
    const D q = sel(qb >= 0.0, -(qb + sd), sd - qb);
    const D ab[2][2] = {{q, qa}, {qc, q}};
    V3 L[2];
    M physical_here[2];
    for (int k = 0; k < 2; ++k) {
      const int c = 2 * which + k;
      L[k] = ab[k][0] * w + ab[k][1] * Pl[which];
      const D a0 = vabs(L[k].x), a1 = vabs(L[k].y), a2 = vabs(L[k].z);
      const M candidate = real_line & ~refuse;
      refuse |= candidate & ~(vmin(a0, vmin(a1, a2)) > lean::depth_near_zero * vmax(a0, vmax(a1, a2)));
      physical[c] = candidate & ~refuse & (L[k].x * L[k].y > 0.0) & (L[k].x * L[k].z > 0.0);
    }
    // (A refusal of the second candidate's depth check refuses the lane outright, so the
    // first one's physical mask may keep only the lanes still standing.)
    physical[2 * which] = physical[2 * which] & ~refuse;
    physical_here[0] = physical[2 * which], physical_here[1] = physical[2 * which + 1];
    if (!none(physical_here[0] | physical_here[1]))
      refuse |= candidate_poses(P, L, physical_here, rotation_residual, R + 2 * which, t + 2 * which);
    // The second line only where the cubic may have three real roots, or where the first
    // line held the conjugate pair (solve_generic's `continue` skips its `break`).
    line_active = line_active & ~refuse & (~one_real | complex_pair);
    if (which == 0 && none(line_active)) {
      for (int c = 2; c < 4; ++c) physical[c] = M{};
      break;
    }
  }
  write_lanes(refuse, physical, R, t, out, counts);
}

#undef P3P_LANE_INLINE

}  // namespace P3P_LANES_NS
}  // namespace detail
}  // namespace p3p
