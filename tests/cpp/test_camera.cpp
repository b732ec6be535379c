// Consumer test: p3p/camera.hpp against the headers alone. Pixels made by OpenCV's forward
// distortion model (written out here) are undistorted back to their normalised points; the
// pinhole part with skew is inverted exactly; a pixel where the model folds over is reported.
#include <p3p/camera.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "check.hpp"

namespace {

void round_trips() {
  p3p::Distortion d;
  d.k = {-0.2, 0.05, 0.001, -0.002, 0.01, 0, 0, 0};
  const p3p::PinholeCamera K{700, 690, 330, 250, 0};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(-0.5, 0.5);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const double x = ux(rng), y = uy(rng);
    double xd = 0, yd = 0;
    d.distorted(x, y, xd, yd);
    const double u = K.fx * xd + K.cx, v = K.fy * yd + K.cy;
    double gx = 0, gy = 0;
    const bool ok = p3p::undistorted_normalized(K, d, u, v, gx, gy);
    CHECK(ok, "pixel %d (x %.6f, y %.6f) not undistorted", i, x, y);
    worst = std::fmax(worst, std::fmax(std::fabs(gx - x), std::fabs(gy - y)));
    p3p::Vec3<double> b{};
    CHECK(p3p::bearing_from_pixel(K, d, u, v, b) && std::fabs(p3p::norm(b) - 1) < 1e-15, "bearing %d not unit", i);
  }
  CHECK(worst < 1e-12, "undistortion error %.3g", worst);
}

void pinhole_with_skew() {
  const p3p::PinholeCamera K{500, 520, 320, 240, 3};
  const p3p::Distortion none;
  const double x = 0.25, y = -0.125;
  const double u = K.fx * x + K.skew * y + K.cx, v = K.fy * y + K.cy;
  double gx = 0, gy = 0;
  CHECK(p3p::undistorted_normalized(K, none, u, v, gx, gy) && std::fabs(gx - x) < 1e-15 && std::fabs(gy - y) < 1e-15,
        "skew: got (%.17g, %.17g)", gx, gy);
  CHECK(!p3p::undistorted_normalized(K, none, std::nan(""), v, gx, gy), "a NaN pixel was undistorted");
}

void fold_over_is_reported() {
  // Barrel distortion k1 = -0.5: x_d = x (1 - 0.5 x^2) turns back at x = sqrt(2/3); the pixel
  // of x = 3 has no preimage the fixed point reaches.
  p3p::Distortion d;
  d.k[0] = -0.5;
  double xd = 0, yd = 0;
  d.distorted(3.0, 0.0, xd, yd);
  double x = 0, y = 0;
  CHECK(!d.undistorted(xd, yd, x, y), "a folded-over point was returned as (%.6f, %.6f)", x, y);
}

}  // namespace

int main() {
  round_trips();
  pinhole_with_skew();
  fold_over_is_reported();
  if (p3p_test::failures == 0) std::printf("test_camera: all passed\n");
  return p3p_test::failures == 0 ? 0 : 1;
}
