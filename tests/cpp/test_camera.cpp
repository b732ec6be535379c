// Consumer test: p3p/camera.hpp against the headers alone. Pixels made by OpenCV's forward
// distortion model (written out here) are undistorted back to their normalised points; the
// pinhole part with skew is inverted exactly; a pixel where the model folds over is reported.
// COLMAP's models: each projection's Jacobian against central differences, each model's
// pixels back to their rays (the fisheye's beyond 90 degrees), the fisheye's fold reported.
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

void colmap_models() {
  const double params[7][12] = {{500, 320, 240},
                                {500, 510, 320, 240},
                                {500, 320, 240, -0.1},
                                {500, 320, 240, -0.1, 0.02},
                                {500, 510, 320, 240, -0.1, 0.02, 0.001, -0.002},
                                {190, 195, 320, 240, 0.02, -0.01, 0.003, -0.0005},
                                {500, 510, 320, 240, -0.1, 0.02, 0.001, -0.002, 0.001, 0.01, 0.002, 0.0005}};
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int m = 0; m < 7; ++m) {
    const auto id = p3p::CameraModelId(m);
    p3p::CameraModelId back{};
    CHECK(p3p::camera_model_of(p3p::camera_model_name(id), back) && back == id, "model %d's name", m);
    const p3p::Camera cam = p3p::Camera::of(id, params[m]);
    const bool fisheye = id == p3p::CameraModelId::opencv_fisheye;
    double worst_ray = 0, worst_jac = 0;
    for (int i = 0; i < 2000; ++i) {
      p3p::Vec3<double> c{0.5 * unit(rng), 0.5 * unit(rng), 1.0};
      if (fisheye) c = {unit(rng), unit(rng), unit(rng) - 0.1};  // up to about 100 degrees off the axis
      if (fisheye && c.z < -0.15 * std::hypot(c.x, c.y)) continue;
      c = (2 + unit(rng)) * c;
      double px[2], J[2][3];
      CHECK(cam.projected(c, px, J), "model %d: point %d not imaged", m, i);
      for (int b = 0; b < 3; ++b) {
        p3p::Vec3<double> cp = c, cm = c;
        const double h = 1e-6 * (1 + std::fabs(c[b]));
        cp[b] += h, cm[b] -= h;
        double pp[2], pm[2];
        cam.projected(cp, pp, nullptr);
        cam.projected(cm, pm, nullptr);
        for (int a = 0; a < 2; ++a)
          worst_jac = std::fmax(worst_jac, std::fabs((pp[a] - pm[a]) / (2 * h) - J[a][b]) / (1 + std::fabs(J[a][b])));
      }
      p3p::Vec3<double> ray{};
      CHECK(cam.bearing(px[0], px[1], ray), "model %d: pixel %d not undistorted", m, i);
      const p3p::Vec3<double> d = ray - p3p::normalized(c);
      worst_ray = std::fmax(worst_ray, p3p::norm(d));
    }
    CHECK(worst_ray < 1e-10 && worst_jac < 1e-5, "model %d: ray error %.3g, Jacobian error %.3g", m, worst_ray, worst_jac);
  }
  // theta_d = theta (1 - 0.2 theta^2) turns back at theta = 1.29 (theta_d = 0.86): a pixel at
  // theta_d = 0.9 has no preimage; one at 0.8 has two, and the one returned is below the fold.
  const double folding[8] = {100, 100, 0, 0, -0.2, 0, 0, 0};
  const p3p::Camera fold = p3p::Camera::of(p3p::CameraModelId::opencv_fisheye, folding);
  p3p::Vec3<double> ray{};
  CHECK(!fold.bearing(90, 0, ray), "a fisheye pixel beyond the fold was undistorted");
  CHECK(fold.bearing(80, 0, ray) && std::atan2(ray.x, ray.z) < 1.29, "the fisheye's branch below the fold");
  double px[2];
  CHECK(!fold.projected({std::sin(1.4), 0, std::cos(1.4)}, px, nullptr), "a point beyond the fold was projected");
}

}  // namespace

int main() {
  round_trips();
  pinhole_with_skew();
  fold_over_is_reported();
  colmap_models();
  if (p3p_test::failures == 0) std::printf("test_camera: all passed\n");
  return p3p_test::failures == 0 ? 0 : 1;
}
