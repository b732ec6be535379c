// p3p/ddouble.hpp — a double-double scalar (about 106 bits), for the rare decisions that
// long double cannot make: whether two nearly coincident P3P solutions are real or complex.
//
// A value is hi + lo with |lo| <= ulp(hi)/2, kept by the error-free transformations
// two_sum (Knuth) and two_prod (via fma). Only what the solver's templates use is here:
// + - * /, sqrt, fabs, comparisons, and std::numeric_limits<ddouble>::epsilon().
#pragma once

#include <cmath>
#include <limits>

#include "p3p/inline.hpp"

namespace p3p {

struct ddouble {
  double hi = 0, lo = 0;

  constexpr ddouble() = default;
  constexpr ddouble(double h) : hi(h), lo(0) {}  // NOLINT: implicit like a built-in scalar
  constexpr ddouble(int h) : hi(h), lo(0) {}     // NOLINT
  constexpr ddouble(double h, double l) : hi(h), lo(l) {}
  explicit ddouble(long double v) : hi(double(v)), lo(double(v - static_cast<long double>(double(v)))) {}
  explicit operator double() const { return hi + lo; }
  explicit operator long double() const { return static_cast<long double>(hi) + static_cast<long double>(lo); }
};

namespace dd_detail {
P3P_INLINE ddouble quick_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}
P3P_INLINE ddouble two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
P3P_INLINE ddouble two_prod(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}
}  // namespace dd_detail

P3P_INLINE ddouble operator+(ddouble a, ddouble b) {
  ddouble s = dd_detail::two_sum(a.hi, b.hi);
  const ddouble t = dd_detail::two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = dd_detail::quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return dd_detail::quick_two_sum(s.hi, s.lo);
}
P3P_INLINE ddouble operator-(ddouble a) { return {-a.hi, -a.lo}; }
P3P_INLINE ddouble operator-(ddouble a, ddouble b) { return a + (-b); }
P3P_INLINE ddouble operator*(ddouble a, ddouble b) {
  ddouble p = dd_detail::two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return dd_detail::quick_two_sum(p.hi, p.lo);
}
P3P_INLINE ddouble operator/(ddouble a, ddouble b) {
  const double q1 = a.hi / b.hi;
  const ddouble r = a - b * ddouble(q1);
  const double q2 = r.hi / b.hi;
  const ddouble r2 = r - b * ddouble(q2);
  const double q3 = r2.hi / b.hi;
  return dd_detail::quick_two_sum(q1, q2) + ddouble(q3);
}
P3P_INLINE ddouble& operator+=(ddouble& a, ddouble b) { return a = a + b; }
P3P_INLINE ddouble& operator-=(ddouble& a, ddouble b) { return a = a - b; }
P3P_INLINE ddouble& operator*=(ddouble& a, ddouble b) { return a = a * b; }

P3P_INLINE bool operator<(ddouble a, ddouble b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
P3P_INLINE bool operator>(ddouble a, ddouble b) { return b < a; }
P3P_INLINE bool operator<=(ddouble a, ddouble b) { return !(b < a); }
P3P_INLINE bool operator>=(ddouble a, ddouble b) { return !(a < b); }
P3P_INLINE bool operator==(ddouble a, ddouble b) { return a.hi == b.hi && a.lo == b.lo; }
P3P_INLINE bool operator!=(ddouble a, ddouble b) { return !(a == b); }

P3P_INLINE ddouble fabs(ddouble a) { return a.hi < 0 ? -a : a; }
P3P_INLINE ddouble sqrt(ddouble a) {
  if (!(a.hi > 0)) return ddouble(a.hi == 0 ? 0.0 : std::sqrt(a.hi));  // NaN for negatives
  const double x = 1.0 / std::sqrt(a.hi);
  const double ax = a.hi * x;
  // One Newton step on the square root (Karp & Markstein).
  const ddouble diff = a - dd_detail::two_prod(ax, ax);
  return dd_detail::two_sum(ax, diff.hi * (x * 0.5));
}
inline bool isfinite(ddouble a) { return std::isfinite(a.hi); }

// Transcendental functions at long double accuracy only (about 1e-19): the solver uses them
// for starting values (cubic roots) that it then polishes by Newton steps in ddouble.
inline ddouble cbrt(ddouble a) { return ddouble(std::cbrt(static_cast<long double>(a))); }
inline ddouble acos(ddouble a) { return ddouble(std::acos(static_cast<long double>(a))); }
inline ddouble cos(ddouble a) { return ddouble(std::cos(static_cast<long double>(a))); }

}  // namespace p3p

namespace std {
template <>
class numeric_limits<p3p::ddouble> {
 public:
  static constexpr bool is_specialized = true;
  static constexpr p3p::ddouble epsilon() { return p3p::ddouble(4.93038065763132e-32); }  // 2^-104
  static constexpr p3p::ddouble infinity() { return p3p::ddouble(numeric_limits<double>::infinity()); }
  // The range in which hi + lo keeps its ~106 bits (lo a normal double) with room to spare,
  // and stays finite: certify.hpp's range gate for its double-double retry.
  static constexpr p3p::ddouble min() { return p3p::ddouble(0x1p-900); }
  static constexpr p3p::ddouble max() { return p3p::ddouble(0x1p+1000); }
};
}  // namespace std
