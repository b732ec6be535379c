// Solves the doctest scene (camera at the origin, R = I) through the installed headers.
#include <p3p/p3p.hpp>
#include <p3p/ransac.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const std::array<p3p::Vec3<double>, 3> X = {p3p::Vec3<double>{0, 0, 4}, p3p::Vec3<double>{1, 0, 5},
                                              p3p::Vec3<double>{0, 1, 6}};
  std::array<p3p::Pose<double>, 4> poses;
  const p3p::Solutions s = p3p::solve_checked(X, X, poses);
  bool found = false;
  for (int k = 0; k < s.count; ++k) found = found || (std::fabs(poses[k].R.m[0][0] - 1) < 1e-12 && std::fabs(poses[k].t.z) < 1e-12);
  std::printf("%d poses, status %s, identity %s\n", s.count, p3p::describe(s.status), found ? "found" : "missing");
  return s.status == p3p::Status::ok && found ? 0 : 1;
}
