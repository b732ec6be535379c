// A uniformly random rotation for the C++ consumer tests: the normalised Gaussian
// quaternion (w, x, y, z) as a matrix.
#pragma once

#include <p3p/pose.hpp>

#include <cmath>
#include <random>

namespace p3p_test {

inline p3p::Mat3<double> random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  double q[4] = {g(rng), g(rng), g(rng), g(rng)};
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / qn, x = q[1] / qn, y = q[2] / qn, z = q[3] / qn;
  p3p::Mat3<double> R;
  R.m = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  return R;
}

}  // namespace p3p_test
