// Bindings of include/p3p/noise.hpp (part of the _core module): the certificate of every
// instance within a noise, one instance or a batch (GIL released), and the discs of the
// centre instance's solutions (p3p.solve(..., noise=)). Arguments are checked by
// p3p/certify.py; the shapes here by nanobind.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstdint>
#include <memory>
#include <stdexcept>

#include "p3p/noise.hpp"
#include "threads.hpp"

namespace nb = nanobind;

namespace {

using Mat33 = nb::ndarray<const double, nb::shape<3, 3>, nb::c_contig, nb::device::cpu>;
using Batch = nb::ndarray<const double, nb::shape<-1, 3, 3>, nb::c_contig, nb::device::cpu>;
using Column = nb::ndarray<const double, nb::shape<-1>, nb::c_contig, nb::device::cpu>;

std::array<p3p::Vec3<double>, 3> rows_at(const double* m) {
  return {p3p::Vec3<double>{m[0], m[1], m[2]}, p3p::Vec3<double>{m[3], m[4], m[5]}, p3p::Vec3<double>{m[6], m[7], m[8]}};
}

template <class T>
nb::ndarray<nb::numpy, T> owned_array(std::unique_ptr<T[]>& data, size_t n) {
  T* p = data.release();
  nb::capsule owner(p, [](void* q) noexcept { delete[] static_cast<T*>(q); });
  return nb::ndarray<nb::numpy, T>(p, {n}, owner);
}

// (count or -1, p3p::Critical code, p3p::Status code) of certify_under_noise.
nb::tuple certify_noise_one(Mat33 bearings, Mat33 points, double angle, double coordinate) {
  const p3p::Certificate c = p3p::certify_under_noise(rows_at(bearings.data()), rows_at(points.data()), {angle, coordinate});
  return nb::make_tuple(c.count, static_cast<int>(c.reason), static_cast<int>(c.status));
}

// The certificate and the discs: a list of (re (3,), im (3,), chart, radius, DiscKind code).
nb::tuple noise_discs_one(Mat33 bearings, Mat33 points, double angle, double coordinate) {
  p3p::NoiseSolutions S;
  const p3p::Certificate c =
      p3p::certify_under_noise(rows_at(bearings.data()), rows_at(points.data()), {angle, coordinate}, &S);
  nb::list discs;
  for (int k = 0; k < S.n; ++k) {
    const p3p::NoiseDisc& d = S.disc[k];
    discs.append(nb::make_tuple(nb::make_tuple(d.re[0], d.re[1], d.re[2]), nb::make_tuple(d.im[0], d.im[1], d.im[2]),
                                d.chart, d.radius, static_cast<int>(d.kind)));
  }
  return nb::make_tuple(c.count, static_cast<int>(c.reason), static_cast<int>(c.status), discs);
}

// Certificates of N instances, row i within (angle[i], coordinate[i]).
nb::tuple certify_noise_batch(Batch bearings, Batch points, Column angle, Column coordinate, int threads) {
  const size_t n = bearings.shape(0);
  if (points.shape(0) != n || angle.shape(0) != n || coordinate.shape(0) != n)
    throw std::invalid_argument("bearings, points and the noise columns must have the same length");
  std::unique_ptr<std::int8_t[]> counts(new std::int8_t[n ? n : 1]);
  std::unique_ptr<std::uint8_t[]> reasons(new std::uint8_t[n ? n : 1]), status(new std::uint8_t[n ? n : 1]);
  const double *bp = bearings.data(), *pp = points.data(), *ap = angle.data(), *cp = coordinate.data();
  std::int8_t* co = counts.get();
  std::uint8_t *re = reasons.get(), *st = status.get();
  {
    nb::gil_scoped_release release;
    p3p_bindings::parallel_for(n, threads, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i) {
        const p3p::Certificate c = p3p::certify_under_noise(rows_at(bp + 9 * i), rows_at(pp + 9 * i), {ap[i], cp[i]});
        co[i] = static_cast<std::int8_t>(c.count);
        re[i] = static_cast<std::uint8_t>(c.reason);
        st[i] = static_cast<std::uint8_t>(c.status);
      }
    });
  }
  return nb::make_tuple(owned_array(counts, n), owned_array(reasons, n), owned_array(status, n));
}

}  // namespace

void bind_noise(nb::module_& m) {
  m.def("certify_noise_one", &certify_noise_one, nb::arg("bearings"), nb::arg("points"), nb::arg("angle"),
        nb::arg("coordinate"),
        "p3p::certify_under_noise of one instance: (count or -1, p3p::Critical code, p3p::Status code).");
  m.def("noise_discs_one", &noise_discs_one, nb::arg("bearings"), nb::arg("points"), nb::arg("angle"), nb::arg("coordinate"),
        "p3p::certify_under_noise with its discs: (count, Critical code, Status code, [(re, im, chart, radius, kind)]).");
  m.def("certify_noise_batch", &certify_noise_batch, nb::arg("bearings"), nb::arg("points"), nb::arg("angle"),
        nb::arg("coordinate"), nb::arg("threads") = 0,
        "p3p::certify_under_noise of N instances, row i within (angle[i], coordinate[i]): (counts (N,) int8,\n"
        "reasons (N,) uint8, status (N,) uint8).");
}
