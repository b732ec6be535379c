// _core — nanobind bindings of the header-only p3p core.
//
// Batch entry points take C-contiguous (N,3,3) float64 arrays (row i = bearing or
// point i, i.e. A, B, C) and release the GIL while they loop. Shapes are checked by
// nanobind's typed ndarray; a mismatch in N raises ValueError naming both shapes.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <stdexcept>
#include <string>

#include "p3p/params.hpp"

namespace nb = nanobind;

namespace {

using Batch33 = nb::ndarray<const double, nb::shape<-1, 3, 3>, nb::c_contig, nb::device::cpu>;

std::array<p3p::Vec3<double>, 3> rows_of(const double* m) {
  return {p3p::Vec3<double>{m[0], m[1], m[2]}, p3p::Vec3<double>{m[3], m[4], m[5]},
          p3p::Vec3<double>{m[6], m[7], m[8]}};
}

// (N,6) array: columns a, b, p, q, r, coplanarity.
nb::ndarray<nb::numpy, double, nb::shape<-1, 6>> params_batch(Batch33 bearings, Batch33 points) {
  const size_t n = bearings.shape(0);
  if (points.shape(0) != n)
    throw std::invalid_argument("bearings has shape (" + std::to_string(n) + ",3,3) but points has shape (" +
                                std::to_string(points.shape(0)) + ",3,3); expected the same N");
  double* out = new double[n * 6];
  nb::capsule owner(out, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  const double* bp = bearings.data();
  const double* pp = points.data();
  {
    nb::gil_scoped_release release;
    for (size_t i = 0; i < n; ++i) {
      const auto prm = p3p::params_from_correspondences(rows_of(bp + 9 * i), rows_of(pp + 9 * i));
      double* o = out + 6 * i;
      o[0] = prm.a;
      o[1] = prm.b;
      o[2] = prm.p;
      o[3] = prm.q;
      o[4] = prm.r;
      o[5] = prm.coplanarity;
    }
  }
  return nb::ndarray<nb::numpy, double, nb::shape<-1, 6>>(out, {n, 6}, owner);
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "Compiled core of p3p (header-only C++17 library bound with nanobind).";
  m.def("params_batch", &params_batch, nb::arg("bearings"), nb::arg("points"),
        "P3P parameters of N instances.\n\n"
        "bearings, points: C-contiguous float64 arrays of shape (N,3,3), rows A, B, C.\n"
        "Bearings are normalised inside. Returns an (N,6) array with columns\n"
        "a, b, p, q, r, coplanarity (= p^2+q^2+r^2-pqr-4). Inputs are not validated\n"
        "here: use p3p.params_from_correspondences for checked input.");
}
