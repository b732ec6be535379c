// libFuzzer harness for p3p::solve_checked: any 18 numbers (bearings then points, rows A,
// B, C) in double and in float must give either a status and no pose, or poses that pass
// an independent check of the pose invariant (include/p3p/invariant.hpp), computed here
// in long double on rescaled vectors so that no magnitude overflows; and p3p::certify must
// agree with it: a certified count is the number of poses (unless one is a tangent pose, a
// pair merged within rounding), solve_certified certifies only what certify does, and the
// certificate's status is the solver's for invalid input. A violation aborts.
//
//   clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -Iinclude \
//       tests/fuzz/fuzz_solve.cpp -o fuzz_solve
//   ./fuzz_solve -max_total_time=60 tests/fuzz/corpus     (tests/fuzz/make_corpus.py)
#include <p3p/solve_certified.hpp>
#include <p3p/p3p.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace {

using LD = long double;

struct V {
  LD x, y, z;
};

V unit(LD x, LD y, LD z) {
  const LD m = std::fmax(std::fabs(x), std::fmax(std::fabs(y), std::fabs(z)));
  int e = 0;
  std::frexp(m, &e);
  x = std::ldexp(x, -e), y = std::ldexp(y, -e), z = std::ldexp(z, -e);
  const LD n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

[[noreturn]] void fail(const char* what, int k) {
  std::fprintf(stderr, "pose %d violates the invariant: %s\n", k, what);
  std::abort();
}

template <class T>
void check(const std::array<p3p::Vec3<T>, 3>& b, const std::array<p3p::Vec3<T>, 3>& X, LD rot_tol, LD angle_tol) {
  std::array<p3p::Pose<T>, 4> poses;
  std::array<bool, 4> tangent{};
  const auto solved = p3p::solve_checked(b, X, poses, &tangent);
  if (solved.count < 0 || solved.count > 4) fail("count outside 0..4", solved.count);
  const bool answered = solved.status == p3p::Status::ok || solved.status == p3p::Status::unresolved;
  if ((solved.status == p3p::Status::ok && solved.count == 0) || (solved.count > 0 && !answered))
    fail("status disagrees with the count", solved.count);
  const p3p::Certificate cert = p3p::certify(b, X);
  bool any_tangent = false;
  for (int k = 0; k < solved.count; ++k) any_tangent = any_tangent || tangent[k];
  // (A pair closer than the solver's rounding is one tangent pose by solve's contract; the
  // double-double certificate may count it as two.)
  if (cert.certified() && solved.status != p3p::Status::unresolved && !any_tangent && cert.count != solved.count) {
    std::fprintf(stderr, "solve violates the certificate: certified %d poses, solve returned %d (status %d)\n", cert.count, solved.count, int(solved.status));
    std::abort();
  }
  if (cert.status != p3p::Status::ok && cert.status != p3p::Status::infinite_solutions && cert.status != solved.status)
    fail("certify's input status differs from solve's", int(cert.status));
  std::array<p3p::Pose<T>, 4> certified_poses;
  std::array<p3p::PoseFlags, 4> flags;
  const p3p::CertifiedSolutions cs = p3p::solve_certified(b, X, certified_poses, &flags);
  if ((cs.certificate.certified() && (cs.certificate.count != cert.count || cs.count != cert.count) &&
       cs.status != p3p::Status::unresolved) ||
      (!cert.certified() && cs.certificate.certified()))
    fail("solve_certified disagrees with certify", cs.count);
  for (int k = 0; k < solved.count; ++k) {
    const auto& R = poses[k].R.m;
    // A boundary pose (a camera point below 1e-12 of the largest, returned where the count
    // is proved) shows no sign for that depth: only its direction is checked.
    LD deepest = 0;
    for (int i = 0; i < 3; ++i)
      for (int r = 0; r < 3; ++r)
        deepest = std::fmax(deepest, std::fabs(LD(R[r][0]) * X[i].x + LD(R[r][1]) * X[i].y + LD(R[r][2]) * X[i].z + LD(poses[k].t[r])));
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(LD(poses[k].t[i]))) fail("t not finite", k);
      for (int j = 0; j < 3; ++j) {
        LD s = 0;
        for (int r = 0; r < 3; ++r) s += LD(R[r][i]) * LD(R[r][j]);
        if (!(std::fabs(s - (i == j ? 1 : 0)) <= rot_tol)) fail("R not orthonormal", k);
      }
    }
    const LD det = LD(R[0][0]) * (LD(R[1][1]) * R[2][2] - LD(R[1][2]) * R[2][1]) -
                   LD(R[0][1]) * (LD(R[1][0]) * R[2][2] - LD(R[1][2]) * R[2][0]) +
                   LD(R[0][2]) * (LD(R[1][0]) * R[2][1] - LD(R[1][1]) * R[2][0]);
    if (!(det > 0)) fail("det R <= 0", k);
    for (int i = 0; i < 3; ++i) {
      LD c[3];
      for (int r = 0; r < 3; ++r) c[r] = LD(R[r][0]) * X[i].x + LD(R[r][1]) * X[i].y + LD(R[r][2]) * X[i].z + LD(poses[k].t[r]);
      if (!(std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]))) fail("camera point not finite", k);
      const LD size = std::fmax(std::fabs(c[0]), std::fmax(std::fabs(c[1]), std::fabs(c[2])));
      const bool near_zero = solved.boundary[k] && size <= 2e-12L * deepest;
      if (near_zero && size == 0) continue;
      if (c[0] == 0 && c[1] == 0 && c[2] == 0) fail("a point on the camera centre", k);
      const V uc = unit(c[0], c[1], c[2]), ub = unit(b[i].x, b[i].y, b[i].z);
      const LD along = uc.x * ub.x + uc.y * ub.y + uc.z * ub.z;
      const LD cx = uc.y * ub.z - uc.z * ub.y, cy = uc.z * ub.x - uc.x * ub.z, cz = uc.x * ub.y - uc.y * ub.x;
      if (!(along > 0) && !near_zero) fail("a depth not positive", k);
      // As in the invariant's contract: beyond a fixed bound, a direction is only as fine as
      // the rounding of R X + t in T relative to |c| (coordinates far larger than depths).
      const LD xsize = std::fmax(std::fabs(LD(X[i].x)), std::fmax(std::fabs(LD(X[i].y)), std::fabs(LD(X[i].z))));
      const LD tsize = std::fmax(std::fabs(LD(poses[k].t.x)), std::fmax(std::fabs(LD(poses[k].t.y)), std::fabs(LD(poses[k].t.z))));
      const LD representable =
          32 * (LD(std::numeric_limits<T>::epsilon()) * (xsize + tsize) + LD(std::numeric_limits<T>::denorm_min())) / size;
      if (!(std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), along) <= angle_tol + representable)) fail("a bearing not matched", k);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 18 * sizeof(double)) return 0;
  double v[18];
  std::memcpy(v, data, sizeof v);
  std::array<p3p::Vec3<double>, 3> b, X;
  std::array<p3p::Vec3<float>, 3> bf, Xf;
  for (int i = 0; i < 3; ++i) {
    b[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    X[i] = {v[9 + 3 * i], v[9 + 3 * i + 1], v[9 + 3 * i + 2]};
    bf[i] = {float(b[i].x), float(b[i].y), float(b[i].z)};
    Xf[i] = {float(X[i].x), float(X[i].y), float(X[i].z)};
  }
  check(b, X, 2e-9L, 1e-6L);
  check(bf, Xf, 4e-6L, 1e-3L);
  return 0;
}
