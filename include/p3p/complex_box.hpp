// p3p/complex_box.hpp — a box holding exactly one non-real common point of the two conics:
// the completeness step of a certificate where the cubic's discriminant cannot be decided.
//
// Contract.
//   bool p3p::detail::non_real_pair_proved(P, K, lines, which)
// takes the pencil P (pencil.hpp), the line pair of a degenerate member and the line
// `which` of it whose quadratic has a negative discriminant (its two points are complex
// conjugates, approximately), and returns true only when it has proved that the conics of
// P's exact instance have a non-real common point in a box about that line's candidate:
// with its conjugate (the conics are real), two distinct non-real solutions. Two proved
// real boxes (certify.hpp) and this pair are four distinct isolated common points, so they
// are all of them (Bezout; conics sharing a component have at most one isolated point),
// which decides the count without the sign of the discriminant Delta. That sign is out of
// reach where all four solutions lie near one line — nearly coincident world points A and
// B, or bearings nearly parallel — though no two of them are near each other: then every
// degenerate member is near the double line, the cubic's three roots cluster and Delta
// is far below its rounding, while the pair itself is well away from the real plane.
//
// Method: Krawczyk's test (certify.hpp's step 2) over C^2, in the norm
// |w| = max_m (|Re w_m| + |Im w_m|) over the chart's two free coordinates, for which
// |a b|_1 <= |a|_1 |b|_1 and a complex matrix's norm is its largest row sum of |.|_1.
// With z the candidate after Newton steps (z_k = 1 in the chart k of its largest
// coordinate), F(z) = (z^T D1 z, z^T D2 z), the Jacobian 2V, V = [D1 z, D2 z] on the free
// coordinates, Y = adj(V) / (2 det V): |I - Y J*(z)| <= kappa g, |Y F*(z)| <= eta g and
// |Y (J(w) - J(z))| <= 4 |adj| g |w - z| (V moves by at most 4 per unit step, as in the
// real test), with g = |1 / det|_1 = |det|_1 / |det|^2. So with D = 1 / g the real test's
// inequality 16 |adj| eta < (D - kappa)^2 proves exactly one solution within
// rho = 2 eta / (D - kappa) of z, and |Im z_m| > rho for a free m makes it non-real.
// Error bounds (eps = certified_epsilon, entries of D1, D2 within 20u of the exact ones,
// Z = max(1, |z_i|_1, |z_j|_1)): D x and D y (z = x + i y) each within 72 eps Z per
// component (the real analysis), so each entry of V within 144 eps Z in |.|_1 and a row
// within 288 eps Z; F = (x^T D x - y^T D y) + 2i x^T D y: two real quadratic forms (each
// within 128 eps Z^2, of size <= 9 Z^2) and a bilinear one, within 1024 eps Z^2 in |.|_1
// with room; det V, two complex products and a difference, within 8 eps (|v1i|_1 |v2j|_1 +
// |v1j|_1 |v2i|_1). Each bound carries (1 + 16 eps) for its own rounding.
#pragma once

#include <algorithm>
#include <cmath>

#include "p3p/pencil.hpp"
#include "p3p/verify.hpp"

namespace p3p::detail {

// A complex number of T, with the few operations the test needs.
template <class T>
struct Complex {
  T re, im;
};
template <class T>
P3P_INLINE Complex<T> operator*(const Complex<T>& a, const Complex<T>& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
template <class T>
P3P_INLINE Complex<T> operator-(const Complex<T>& a, const Complex<T>& b) {
  return {a.re - b.re, a.im - b.im};
}
template <class T>
P3P_INLINE T abs1(const Complex<T>& a) {
  using std::fabs;
  return fabs(a.re) + fabs(a.im);
}
template <class T>
P3P_INLINE Complex<T> quotient(const Complex<T>& a, const Complex<T>& b) {
  const T n = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / n, (a.im * b.re - a.re * b.im) / n};
}

// The two free coordinates (i, j) of chart k.
P3P_INLINE void free_coordinates(int k, int& i, int& j) {
  i = k == 0 ? 1 : 0;
  j = k == 2 ? 1 : 2;
}

// z's F = (z^T D1 z, z^T D2 z) and V's rows on the free coordinates (i, j), z = x + i y.
template <class T>
struct ComplexJacobian {
  Complex<T> F1, F2, v1i, v1j, v2i, v2j;
};

template <class T>
P3P_INLINE ComplexJacobian<T> complex_jacobian(const Pencil<T>& P, const Vec3<T>& x, const Vec3<T>& y, int i, int j) {
  const Vec3<T> a = D1_times(P, x), b = D1_times(P, y), c = D2_times(P, x), d = D2_times(P, y);
  ComplexJacobian<T> J;
  J.F1 = {dot(x, a) - dot(y, b), T(2) * dot(x, b)};
  J.F2 = {dot(x, c) - dot(y, d), T(2) * dot(x, d)};
  J.v1i = {a[i], b[i]}, J.v1j = {a[j], b[j]};
  J.v2i = {c[i], d[i]}, J.v2j = {c[j], d[j]};
  return J;
}

// Whether line `which` of the pair carries a proved non-real solution (the contract).
template <class T>
P3P_COLD bool non_real_pair_proved(const Pencil<T>& P, const LineConic<T>& K, const LinePair<T>& lines, int which) {
  using std::fabs;
  using std::sqrt;
  const LineQuadratic<T> Q = line_quadratic(K, lines, which);
  if (!(Q.disc < T(0))) return false;
  // The candidate L = (-qb + i sqrt(-disc)) w + qa p (line_roots' root, complex).
  const Vec3<T>& w = lines.vertex;
  const Vec3<T> re = T(-1) * Q.qb * w + K.qa * lines.point[which], im = sqrt(-Q.disc) * w;
  const Complex<T> L[3] = {{re.x, im.x}, {re.y, im.y}, {re.z, im.z}};
  int k = 0;
  for (int m = 1; m < 3; ++m)
    if (abs1(L[m]) > abs1(L[k])) k = m;
  if (!(abs1(L[k]) > T(0))) return false;
  int i, j;
  free_coordinates(k, i, j);
  Complex<T> zi = quotient(L[i], L[k]), zj = quotient(L[j], L[k]);
  Vec3<T> x, y;
  const auto place = [&] {
    x[k] = T(1), y[k] = T(0);
    x[i] = zi.re, y[i] = zi.im, x[j] = zj.re, y[j] = zj.im;
  };
  place();
  const int newton = std::is_same<T, double>::value ? 3 : 5;
  for (int step = 0; step < newton; ++step) {
    // z_free -= V^-1 F / 2 (the Jacobian is 2V).
    const ComplexJacobian<T> J = complex_jacobian(P, x, y, i, j);
    const Complex<T> det = J.v1i * J.v2j - J.v1j * J.v2i;
    if (!(abs1(det) > T(0))) return false;
    const Complex<T> half{T(0.5), T(0)};
    zi = zi - half * quotient(J.v2j * J.F1 - J.v1j * J.F2, det);
    zj = zj - half * quotient(J.v1i * J.F2 - J.v2i * J.F1, det);
    place();
  }
  const T eps = certified_epsilon<T>();
  const T up = T(1) + T(16) * eps;
  const ComplexJacobian<T> J = complex_jacobian(P, x, y, i, j);
  const T Z = std::max(T(1), std::max(abs1(zi), abs1(zj)));
  const T E_F = T(1024) * eps * Z * Z;
  const Complex<T> det = J.v1i * J.v2j - J.v1j * J.v2i;
  const T adj = std::max(abs1(J.v2j) + abs1(J.v1j), abs1(J.v2i) + abs1(J.v1i));
  const T det_error = T(8) * eps * (abs1(J.v1i) * abs1(J.v2j) + abs1(J.v1j) * abs1(J.v2i));
  const T kappa = up * (det_error + T(288) * eps * Z * adj);
  const T eta = up * T(0.5) * adj * (std::max(abs1(J.F1), abs1(J.F2)) + E_F);
  // D = |det|^2 / |det|_1, rounded down (a few roundings: 1 - 8 eps covers them).
  const T D = (det.re * det.re + det.im * det.im) / abs1(det) * (T(1) - T(8) * eps);
  const T rho = proved_radius(adj, eta, D, kappa);
  return rho >= T(0) && (fabs(zi.im) > rho * up || fabs(zj.im) > rho * up);
}

}  // namespace p3p::detail
