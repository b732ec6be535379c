// _core — nanobind bindings of the header-only p3p core.
//
// Batch entry points take C-contiguous (N,3,3) arrays (row i = bearing or point i, i.e.
// A, B, C), release the GIL and split the batch over threads. Shapes are checked by
// nanobind's typed ndarray; a mismatch in N raises ValueError naming both shapes.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "p3p/params.hpp"
#include "p3p/solve.hpp"

namespace nb = nanobind;

namespace {

template <class T>
using Batch33 = nb::ndarray<const T, nb::shape<-1, 3, 3>, nb::c_contig, nb::device::cpu>;

template <class T>
std::array<p3p::Vec3<T>, 3> rows_of(const T* m) {
  return {p3p::Vec3<T>{m[0], m[1], m[2]}, p3p::Vec3<T>{m[3], m[4], m[5]}, p3p::Vec3<T>{m[6], m[7], m[8]}};
}

void check_same_n(size_t nb_, size_t np_) {
  if (nb_ != np_)
    throw std::invalid_argument("bearings has shape (" + std::to_string(nb_) + ",3,3) but points has shape (" +
                                std::to_string(np_) + ",3,3); expected the same N");
}

// Run body(begin, end) over [0, n) on `threads` threads (0: all hardware threads).
template <class F>
void parallel_for(size_t n, int threads, F body) {
  size_t t = threads > 0 ? size_t(threads) : std::max(1u, std::thread::hardware_concurrency());
  t = std::min(t, std::max<size_t>(1, n / 256));
  if (t <= 1) {
    body(size_t(0), n);
    return;
  }
  std::vector<std::thread> pool;
  const size_t chunk = (n + t - 1) / t;
  for (size_t k = 0; k < t; ++k) {
    const size_t b = k * chunk, e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back(body, b, e);
  }
  for (auto& th : pool) th.join();
}

// An output buffer owned here until it is handed to numpy: if anything throws before
// then (a later allocation, the capsule itself), the unique_ptr frees it.
template <class T>
class Buffer {
 public:
  explicit Buffer(size_t n) : data_(new T[n]) {}
  T* get() const { return data_.get(); }
  // A capsule that frees the buffer when the last array viewing it goes.
  nb::capsule release_to_capsule() {
    nb::capsule owner(data_.get(), [](void* p) noexcept { delete[] static_cast<T*>(p); });
    data_.release();
    return owner;
  }
  nb::ndarray<nb::numpy, T> release_as_array(std::initializer_list<size_t> shape) {
    T* data = data_.get();
    return nb::ndarray<nb::numpy, T>(data, shape, release_to_capsule());
  }

 private:
  std::unique_ptr<T[]> data_;
};

// (N,6) array: columns a, b, p, q, r, coplanarity.
nb::ndarray<nb::numpy, double> params_batch(Batch33<double> bearings, Batch33<double> points) {
  const size_t n = bearings.shape(0);
  check_same_n(n, points.shape(0));
  Buffer<double> buffer(n * 6);
  double* out = buffer.get();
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
  return buffer.release_as_array({n, 6});
}

template <class T>
nb::tuple solve_batch(Batch33<T> bearings, Batch33<T> points, int threads) {
  const size_t n = bearings.shape(0);
  check_same_n(n, points.shape(0));
  // Uninitialised here: each worker writes every slot of its own rows (unused ones zero),
  // so the outputs are touched once, in parallel, outside the GIL.
  Buffer<int32_t> counts_buffer(n);
  Buffer<T> R_buffer(n * 4 * 9), t_buffer(n * 4 * 3);
  Buffer<bool> tangent_buffer(n * 4);
  int32_t* counts = counts_buffer.get();
  T* R = R_buffer.get();
  T* t = t_buffer.get();
  bool* tangent = tangent_buffer.get();
  const T* bp = bearings.data();
  const T* pp = points.data();
  {
    nb::gil_scoped_release release;
    parallel_for(n, threads, [&](size_t begin, size_t end) {
      std::array<p3p::Pose<T>, 4> poses;
      std::array<bool, 4> tan{};
      for (size_t i = begin; i < end; ++i) {
        const int k = p3p::solve(rows_of(bp + 9 * i), rows_of(pp + 9 * i), poses, &tan);
        counts[i] = k;
        for (int s = 0; s < 4; ++s) {
          T* Ro = R + (i * 4 + s) * 9;
          T* to = t + (i * 4 + s) * 3;
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) Ro[3 * r + c] = s < k ? poses[s].R.m[r][c] : T(0);
            to[r] = s < k ? poses[s].t[r] : T(0);
          }
          tangent[i * 4 + s] = s < k && tan[s];
        }
      }
    });
  }
  return nb::make_tuple(counts_buffer.release_as_array({n}), R_buffer.release_as_array({n, 4, 3, 3}),
                        t_buffer.release_as_array({n, 4, 3}), tangent_buffer.release_as_array({n, 4}));
}

using Mat33 = nb::ndarray<const double, nb::shape<3, 3>, nb::device::cpu>;

std::array<p3p::Vec3<double>, 3> rows_checked(const Mat33& a, const char* name) {
  std::array<p3p::Vec3<double>, 3> out;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const double v = a(i, k);
      if (!std::isfinite(v)) throw std::invalid_argument(std::string(name) + " contains NaN or inf");
      out[i][k] = v;
    }
  return out;
}

// The checks of p3p.geometry.check_bearings / check_points, with the same messages, for
// the single-instance fast path (numpy's per-call overhead would dominate a solve).
void check_instance(const std::array<p3p::Vec3<double>, 3>& b, const std::array<p3p::Vec3<double>, 3>& X) {
  const char* abc = "ABC";
  for (int i = 0; i < 3; ++i)
    if (p3p::dot(b[i], b[i]) == 0)
      throw std::invalid_argument(std::string("bearing ") + abc[i] + " (row " + std::to_string(i) + ") is the zero vector");
  const int pairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  for (const auto& pr : pairs) {
    const p3p::Vec3<double> d = X[pr[0]] - X[pr[1]];
    if (d.x == 0 && d.y == 0 && d.z == 0)
      throw std::invalid_argument(std::string("world points ") + abc[pr[0]] + " and " + abc[pr[1]] + " coincide");
  }
  // Collinear to working precision: the sine of the angle at A below 1e-14 (~50 ulps, what
  // the rounding of the coordinates alone can produce). p3p.geometry uses the same bound.
  constexpr double collinear_sine = 1e-14;
  const p3p::Vec3<double> e1 = X[1] - X[0], e2 = X[2] - X[0];
  if (p3p::norm(p3p::cross(e1, e2)) <= collinear_sine * p3p::norm(e1) * p3p::norm(e2))
    throw std::invalid_argument("world points A, B, C are collinear");
}

nb::tuple solve_one(Mat33 bearings, Mat33 points) {
  const auto b = rows_checked(bearings, "bearings");
  const auto X = rows_checked(points, "points");
  check_instance(b, X);
  std::array<p3p::Pose<double>, 4> poses;
  std::array<bool, 4> tangent{};
  const int n = p3p::solve(b, X, poses, &tangent);
  nb::list out;
  if (n == 0) return nb::tuple(out);
  // One buffer (R then t, 12 doubles per pose) owned by one capsule that every array shares.
  Buffer<double> buffer(size_t(12) * n);
  double* buf = buffer.get();
  for (int k = 0; k < n; ++k) {
    double* R = buf + 12 * k;
    double* t = R + 9;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R[3 * r + c] = poses[k].R.m[r][c];
      t[r] = poses[k].t[r];
    }
  }
  nb::capsule owner = buffer.release_to_capsule();
  for (int k = 0; k < n; ++k) {
    double* R = buf + 12 * k;
    double* t = R + 9;
    out.append(nb::make_tuple(nb::ndarray<nb::numpy, double>(R, {3, 3}, owner), nb::ndarray<nb::numpy, double>(t, {3}, owner),
                              tangent[k] ? 2 : 1));
  }
  return nb::tuple(out);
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
  const char* solve_doc =
      "All poses of N P3P instances (cam_from_world).\n\n"
      "bearings, points: C-contiguous arrays of shape (N,3,3), rows A, B, C, of one dtype.\n"
      "threads: 0 for all hardware threads. Returns (counts (N,), R (N,4,3,3), t (N,4,3),\n"
      "tangent (N,4)); slots past counts[i] are zero. Inputs are not validated here:\n"
      "use p3p.solve_batch for checked input.";
  m.def("solve_one", &solve_one, nb::arg("bearings"), nb::arg("points"),
        "All poses of one instance, validated: a tuple of (R (3,3), t (3,), multiplicity) per pose\n"
        "(multiplicity 2 for a tangent solution, else 1).\n"
        "bearings, points: float64 arrays of shape (3,3), rows A, B, C. Raises ValueError\n"
        "for NaN/inf, zero bearings, coincident or collinear points.");
  m.def("solve_batch", &solve_batch<double>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads") = 0, solve_doc);
  m.def("solve_batch", &solve_batch<float>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads") = 0, solve_doc);
}
