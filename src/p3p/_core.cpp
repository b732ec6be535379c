// _core — nanobind bindings of the header-only p3p core.
//
// Batch entry points take C-contiguous (N,3,3) arrays (row i = bearing or point i, i.e.
// A, B, C), release the GIL and split the batch over threads. Shapes are checked by
// nanobind's typed ndarray; a mismatch in N raises ValueError naming both shapes.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "p3p/batch.hpp"
#include "p3p/solve_certified.hpp"
#include "threads.hpp"
#include "p3p/input.hpp"
#include "p3p/params.hpp"
#include "p3p/solve.hpp"

namespace nb = nanobind;
using p3p_bindings::parallel_for;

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

// Solves rows 0..n-1 into the outputs (each worker writes every slot of its own rows,
// unused ones zero), outside the GIL.
template <class T>
void solve_rows(size_t n, const T* bp, const T* pp, int threads, int32_t* counts, T* R, T* t, bool* tangent,
                uint8_t* status) {
  nb::gil_scoped_release release;
  parallel_for(n, threads, [&](size_t begin, size_t end) {
    // Each row on its own: its status never depends on another row (a bad row is a
    // status, not an exception, and leaves the others bit-identical). Rows go through
    // p3p::solve_batch (SIMD lanes; a row's answer depends on that row alone) in blocks.
    constexpr size_t block = 256;
    std::vector<std::array<p3p::Pose<T>, 4>> poses(block);
    std::vector<std::array<bool, 4>> tan(block);
    std::vector<p3p::Solutions> solved(block);
    for (size_t first = begin; first < end; first += block) {
      const size_t m = std::min(block, end - first);
      p3p::solve_batch(m, reinterpret_cast<const std::array<p3p::Vec3<T>, 3>*>(bp + 9 * first),
                       reinterpret_cast<const std::array<p3p::Vec3<T>, 3>*>(pp + 9 * first), poses.data(), solved.data(),
                       tan.data());
      for (size_t j = 0; j < m; ++j) {
        const size_t i = first + j;
        const int k = solved[j].count;
        counts[i] = k;
        status[i] = static_cast<uint8_t>(solved[j].status);
        for (int s = 0; s < 4; ++s) {
          T* Ro = R + (i * 4 + s) * 9;
          T* to = t + (i * 4 + s) * 3;
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) Ro[3 * r + c] = s < k ? poses[j][s].R.m[r][c] : T(0);
            to[r] = s < k ? poses[j][s].t[r] : T(0);
          }
          tangent[i * 4 + s] = s < k && tan[j][s];
        }
      }
    }
  });
}

template <class T>
nb::tuple solve_batch(Batch33<T> bearings, Batch33<T> points, int threads) {
  const size_t n = bearings.shape(0);
  check_same_n(n, points.shape(0));
  // Uninitialised here: solve_rows writes every slot, once, in parallel.
  Buffer<int32_t> counts_buffer(n);
  Buffer<T> R_buffer(n * 4 * 9), t_buffer(n * 4 * 3);
  Buffer<bool> tangent_buffer(n * 4);
  Buffer<uint8_t> status_buffer(n);
  solve_rows(n, bearings.data(), points.data(), threads, counts_buffer.get(), R_buffer.get(), t_buffer.get(),
             tangent_buffer.get(), status_buffer.get());
  return nb::make_tuple(counts_buffer.release_as_array({n}), R_buffer.release_as_array({n, 4, 3, 3}),
                        t_buffer.release_as_array({n, 4, 3}), tangent_buffer.release_as_array({n, 4}),
                        status_buffer.release_as_array({n}));
}

// solve_batch into caller-owned outputs of the right shapes (checked by the binding's
// types and here against N): nothing is allocated, so a loop over batches of one size
// touches no fresh pages.
template <class T>
using Out = nb::ndarray<T, nb::c_contig, nb::device::cpu>;

template <class T>
void solve_batch_into(Batch33<T> bearings, Batch33<T> points, int threads, Out<int32_t> counts, Out<T> R, Out<T> t,
                      Out<bool> tangent, Out<uint8_t> status) {
  const size_t n = bearings.shape(0);
  check_same_n(n, points.shape(0));
  auto shaped = [n](const auto& a, std::initializer_list<size_t> tail, const char* name) {
    bool ok = a.ndim() == tail.size() + 1 && a.shape(0) == n;
    size_t d = 1;
    for (size_t v : tail) ok = ok && a.shape(d++) == v;
    if (!ok) throw std::invalid_argument(std::string("out.") + name + " has the wrong shape for N = " + std::to_string(n));
  };
  shaped(counts, {}, "counts");
  shaped(R, {4, 3, 3}, "R");
  shaped(t, {4, 3}, "t");
  shaped(tangent, {4}, "tangent");
  shaped(status, {}, "status");
  solve_rows(n, bearings.data(), points.data(), threads, counts.data(), R.data(), t.data(), tangent.data(), status.data());
}

using Mat33 = nb::ndarray<const double, nb::shape<3, 3>, nb::device::cpu>;

std::array<p3p::Vec3<double>, 3> rows_of(const Mat33& a) {
  std::array<p3p::Vec3<double>, 3> out;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out[i][k] = a(i, k);
  return out;
}

// The message of a rejected input, naming the row or the pair (the decision itself is
// p3p::input_status's, so Python and C++ reject exactly the same inputs).
std::string status_message(p3p::Status status, const std::array<p3p::Vec3<double>, 3>& b,
                           const std::array<p3p::Vec3<double>, 3>& X) {
  const char* abc = "ABC";
  switch (status) {
    case p3p::Status::non_finite_bearing:
      return "bearings contains NaN or inf";
    case p3p::Status::zero_bearing:
      for (int i = 0; i < 3; ++i)
        if (b[i].x == 0 && b[i].y == 0 && b[i].z == 0)
          return std::string("bearing ") + abc[i] + " (row " + std::to_string(i) + ") is the zero vector";
      break;
    case p3p::Status::non_finite_point:
      return "points contains NaN or inf";
    case p3p::Status::coincident_points: {
      const int pairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};
      for (const auto& pr : pairs) {
        if (p3p::coincident(X[pr[0]], X[pr[1]]))
          return std::string("world points ") + abc[pr[0]] + " and " + abc[pr[1]] + " coincide";
      }
      break;
    }
    case p3p::Status::collinear_points:
      return "world points A, B, C are collinear";
    default:
      break;
  }
  return p3p::describe(status);
}

uint8_t input_status(Mat33 bearings, Mat33 points) {
  return static_cast<uint8_t>(p3p::input_status(rows_of(bearings), rows_of(points)));
}

// The decision and message for bearings alone or points alone (p3p.geometry's checks).
std::string bearing_problem(Mat33 bearings) {
  const auto b = rows_of(bearings);
  const p3p::Status s = p3p::bearing_status(b);
  return s == p3p::Status::ok ? std::string() : status_message(s, b, b);
}

std::string point_problem(Mat33 points) {
  const auto X = rows_of(points);
  const p3p::Status s = p3p::point_status(X);
  return s == p3p::Status::ok ? std::string() : status_message(s, X, X);
}

// What solve_one builds its results with, set once by p3p.solver at import: numpy.empty
// (a fresh array is cheaper from it than from an exported buffer: ~0.1 against ~0.35 µs)
// and the p3p.Pose named tuple. Held for the life of the process.
struct PoseFactory {
  PyObject* empty = nullptr;  // numpy.empty
  PyObject* shape_R = nullptr;  // (3, 3)
  PyObject* shape_t = nullptr;  // (3,)
  PyTypeObject* pose_type = nullptr;
};
PoseFactory pose_factory;

void set_pose_type(nb::handle pose_type) {
  if (!PyType_Check(pose_type.ptr()) || !PyType_IsSubtype((PyTypeObject*)pose_type.ptr(), &PyTuple_Type))
    throw nb::type_error("the pose type must be a tuple subclass (a named tuple)");
  nb::object empty = nb::module_::import_("numpy").attr("empty");
  pose_factory.empty = empty.release().ptr();
  pose_factory.shape_R = nb::make_tuple(3, 3).release().ptr();
  pose_factory.shape_t = nb::make_tuple(3).release().ptr();
  Py_INCREF(pose_type.ptr());
  pose_factory.pose_type = (PyTypeObject*)pose_type.ptr();
}

// A new float64 array of the given shape holding `values` (C order).
nb::object array_of(PyObject* shape, const double* values, int count) {
  nb::object arr = nb::steal(PyObject_CallOneArg(pose_factory.empty, shape));
  if (!arr.is_valid()) throw nb::python_error();
  Py_buffer view;
  if (PyObject_GetBuffer(arr.ptr(), &view, PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS) != 0) throw nb::python_error();
  std::copy(values, values + count, static_cast<double*>(view.buf));
  PyBuffer_Release(&view);
  return arr;
}

// p3p.Pose(R, t, multiplicity, boundary, near_double) from a C++ pose.
nb::object pose_object(const p3p::Pose<double>& pose, bool tangent, bool boundary, bool near_double) {
  double R[9], t[3];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R[3 * r + c] = pose.R.m[r][c];
    t[r] = pose.t[r];
  }
  nb::object Ra = array_of(pose_factory.shape_R, R, 9), ta = array_of(pose_factory.shape_t, t, 3);
  nb::object mult = nb::int_(tangent ? 2 : 1);
  PyObject* b = boundary ? Py_True : Py_False;
  PyObject* d = near_double ? Py_True : Py_False;
  // tuple.__new__(Pose, (R, t, multiplicity, boundary, near_double)): what the named
  // tuple's own __new__ does.
  nb::object fields = nb::steal(PyTuple_Pack(5, Ra.ptr(), ta.ptr(), mult.ptr(), b, d));
  nb::object args = nb::steal(PyTuple_Pack(1, fields.ptr()));
  nb::object out = nb::steal(PyTuple_Type.tp_new(pose_factory.pose_type, args.ptr(), nullptr));
  if (!out.is_valid()) throw nb::python_error();
  return out;
}

// An instance with infinitely many solutions: raised in Python as p3p.InfiniteSolutions (a
// ValueError), the one exception every entry point raises for such an instance.
struct InfiniteSolutionsError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

void check_instance_status(p3p::Status st, const std::array<p3p::Vec3<double>, 3>& b, const std::array<p3p::Vec3<double>, 3>& X) {
  if (st == p3p::Status::infinite_solutions) throw InfiniteSolutionsError(status_message(st, b, X));
  if (st != p3p::Status::ok && st != p3p::Status::no_solution && st != p3p::Status::unresolved)
    throw std::invalid_argument(status_message(st, b, X));
}

}  // namespace

// All poses of one instance (bearings, points) as p3p.Pose objects, or ValueError naming what
// is wrong with it: the body of solve_one, shared with the other binding files' per-call
// paths (_camera.cpp's solve_pixels_one).
nb::list solved_poses(const std::array<p3p::Vec3<double>, 3>& b, const std::array<p3p::Vec3<double>, 3>& X) {
  if (!pose_factory.pose_type) throw std::runtime_error("p3p._core.set_pose_type was not called");
  std::array<p3p::Pose<double>, 4> poses;
  std::array<bool, 4> tangent{};
  const auto solved = p3p::solve_checked(b, X, poses, &tangent);
  check_instance_status(solved.status, b, X);
  nb::list out;
  for (int k = 0; k < solved.count; ++k) out.append(pose_object(poses[k], tangent[k], solved.boundary[k], false));
  return out;
}

namespace {

// All poses of one instance as p3p.Pose(R, t, multiplicity), or ValueError naming what is
// wrong with the input (p3p::solve_checked's status).
nb::list solve_one(Mat33 bearings, Mat33 points) { return solved_poses(rows_of(bearings), rows_of(points)); }

// (count, reason, status) of p3p::certify for one instance (no exception: the caller
// turns an invalid status into its message with instance_problem).
nb::tuple certify_one(Mat33 bearings, Mat33 points) {
  const p3p::Certificate c = p3p::certify(rows_of(bearings), rows_of(points));
  return nb::make_tuple(c.count, static_cast<int>(c.reason), static_cast<int>(c.status));
}

// The message for an invalid instance (status code != ok), as solve_one raises it.
std::string instance_problem(Mat33 bearings, Mat33 points, int status) {
  return status_message(static_cast<p3p::Status>(status), rows_of(bearings), rows_of(points));
}

// What solve_certified_one returns its results as (p3p.CertifiedSolve and its Certificate,
// set once by p3p.certify): the certificate of each (count, reason, status) is made once by
// `certificate_of` and kept, as the certificates are immutable.
struct CertifiedFactory {
  PyTypeObject* certified_type = nullptr;
  PyObject* certificate_of = nullptr;
  PyObject* made[6][p3p::critical_count][p3p::status_count] = {};  // count + 1 (-1..4)
};
CertifiedFactory certified_factory;

void set_certified_types(nb::handle certified_type, nb::handle certificate_of) {
  if (!PyType_Check(certified_type.ptr()) || !PyType_IsSubtype((PyTypeObject*)certified_type.ptr(), &PyTuple_Type))
    throw nb::type_error("the certified type must be a tuple subclass (a named tuple)");
  if (!PyCallable_Check(certificate_of.ptr())) throw nb::type_error("certificate_of must be callable");
  Py_INCREF(certified_type.ptr());
  Py_INCREF(certificate_of.ptr());
  certified_factory.certified_type = (PyTypeObject*)certified_type.ptr();
  certified_factory.certificate_of = certificate_of.ptr();
}

// The certificate object of a solve_certified result (a new reference).
nb::object certificate_object(const p3p::Certificate& c) {
  if (c.count < -1 || c.count > 4) throw std::logic_error("a certificate counts -1 to 4 poses");
  PyObject*& slot = certified_factory.made[c.count + 1][static_cast<int>(c.reason)][static_cast<int>(c.status)];
  if (!slot) {
    nb::object made = nb::handle(certified_factory.certificate_of)(c.count, static_cast<int>(c.reason),
                                                                   static_cast<int>(c.status));
    slot = made.release().ptr();
  }
  return nb::borrow(slot);
}

// p3p.CertifiedSolve(poses with flags, certificate) of p3p::solve_certified; ValueError for
// invalid input, p3p.InfiniteSolutions for an infinite solution set.
nb::object solve_certified_one(Mat33 bearings, Mat33 points) {
  if (!pose_factory.pose_type || !certified_factory.certified_type)
    throw std::runtime_error("p3p._core.set_pose_type and set_certified_types were not called");
  const auto b = rows_of(bearings);
  const auto X = rows_of(points);
  std::array<p3p::Pose<double>, 4> poses;
  std::array<p3p::PoseFlags, 4> flags;
  std::array<bool, 4> tangent{};
  const p3p::CertifiedSolutions s = p3p::solve_certified(b, X, poses, &flags, &tangent);
  check_instance_status(s.certificate.status == p3p::Status::infinite_solutions ? s.certificate.status : s.status, b, X);
  nb::list out;
  for (int k = 0; k < s.count; ++k) out.append(pose_object(poses[k], tangent[k], flags[k].boundary, flags[k].near_double));
  nb::object cert = certificate_object(s.certificate);
  nb::object fields = nb::steal(PyTuple_Pack(2, out.ptr(), cert.ptr()));
  nb::object args = nb::steal(PyTuple_Pack(1, fields.ptr()));
  nb::object result = nb::steal(PyTuple_Type.tp_new(certified_factory.certified_type, args.ptr(), nullptr));
  if (!result.is_valid()) throw nb::python_error();
  return result;
}

// Certificates of N instances: counts (N,) int8 (-1 critical), reasons (N,) uint8
// (p3p::Critical), status (N,) uint8 (p3p::Status); GIL released, split over threads.
template <class T>
nb::tuple certify_batch(Batch33<T> bearings, Batch33<T> points, int threads) {
  const size_t n = bearings.shape(0);
  check_same_n(n, points.shape(0));
  Buffer<int8_t> counts_buffer(n);
  Buffer<uint8_t> reasons_buffer(n), status_buffer(n);
  int8_t* counts = counts_buffer.get();
  uint8_t* reasons = reasons_buffer.get();
  uint8_t* status = status_buffer.get();
  const T* bp = bearings.data();
  const T* pp = points.data();
  {
    nb::gil_scoped_release release;
    parallel_for(n, threads, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i) {
        const p3p::Certificate c = p3p::certify(rows_of(bp + 9 * i), rows_of(pp + 9 * i));
        counts[i] = static_cast<int8_t>(c.count);
        reasons[i] = static_cast<uint8_t>(c.reason);
        status[i] = static_cast<uint8_t>(c.status);
      }
    });
  }
  return nb::make_tuple(counts_buffer.release_as_array({n}), reasons_buffer.release_as_array({n}),
                        status_buffer.release_as_array({n}));
}

}  // namespace

// {name: code} of an enum of the core (p3p::name spells each enumerator): what the
// Python enums p3p.Status and p3p.Critical are built from.
template <class Enum, int count>
nb::dict codes_by_name() {
  nb::dict codes;
  for (int k = 0; k < count; ++k) codes[p3p::name(static_cast<Enum>(k))] = k;
  return codes;
}

void bind_ransac(nb::module_& m);  // _ransac.cpp
void bind_sweep(nb::module_& m);   // _sweep.cpp
void bind_camera(nb::module_& m);  // _camera.cpp
void bind_noise(nb::module_& m);   // _noise.cpp

NB_MODULE(_core, m) {
  m.doc() = "Compiled core of p3p (header-only C++17 library bound with nanobind).";
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const InfiniteSolutionsError& e) {
      nb::object cls = nb::module_::import_("p3p.exact.system").attr("InfiniteSolutions");
      PyErr_SetString(cls.ptr(), e.what());
    }
  });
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
      "tangent (N,4), status (N,) uint8 p3p::Status codes); slots past counts[i] are zero.\n"
      "Every row is checked on its own (p3p::solve_checked).";
  m.def("set_pose_type", &set_pose_type, nb::arg("pose_type"),
        "The named tuple solve_one returns its poses as (p3p.Pose; set once by p3p.solver).");
  m.def("solve_one", &solve_one, nb::arg("bearings"), nb::arg("points"),
        "All poses of one instance, validated: a list of Pose(R (3,3), t (3,), multiplicity)\n"
        "(multiplicity 2 for a tangent solution, else 1).\n"
        "bearings, points: float64 arrays of shape (3,3), rows A, B, C. Raises ValueError\n"
        "for NaN/inf, zero bearings, coincident or collinear points.");
  m.def("input_status", &input_status, nb::arg("bearings"), nb::arg("points"),
        "p3p::input_status of one instance: 0 (ok) or the Status code of what is wrong.");
  m.def("bearing_problem", &bearing_problem, nb::arg("bearings"),
        "What is wrong with (3,3) bearings by p3p::bearing_status, or '' if nothing.");
  m.def("point_problem", &point_problem, nb::arg("points"),
        "What is wrong with (3,3) world points by p3p::point_status, or '' if nothing.");
  nb::list names;
  for (int k = 0; k < p3p::status_count; ++k) names.append(p3p::describe(static_cast<p3p::Status>(k)));
  m.attr("STATUS_DESCRIPTIONS") = names;
  m.def("status_codes", &codes_by_name<p3p::Status, p3p::status_count>,
      "{name: code} of p3p::Status, the enumerators as spelled in C++ (ok, no_solution, ...).");
  m.def("batch_lanes_available", &p3p::batch_lanes_available,
        "The SIMD lanes solve_batch runs double rows in on this machine: 8 (AVX-512F), 4 (AVX2) or 1.");
  m.def("solve_batch", &solve_batch<double>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads") = 0, solve_doc);
  m.def("solve_batch", &solve_batch<float>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads") = 0, solve_doc);
  const char* into_doc =
      "solve_batch into preallocated C-contiguous outputs counts (N,) int32, R (N,4,3,3),\n"
      "t (N,4,3) of the input's dtype, tangent (N,4) bool, status (N,) uint8.";
  m.def("solve_batch_into", &solve_batch_into<double>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads"),
        nb::arg("counts"), nb::arg("R"), nb::arg("t"), nb::arg("tangent"), nb::arg("status"), into_doc);
  m.def("solve_batch_into", &solve_batch_into<float>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads"),
        nb::arg("counts"), nb::arg("R"), nb::arg("t"), nb::arg("tangent"), nb::arg("status"), into_doc);
  m.def("certify_one", &certify_one, nb::arg("bearings"), nb::arg("points"),
        "p3p::certify of one instance: (count or -1, p3p::Critical code, p3p::Status code).");
  m.def("instance_problem", &instance_problem, nb::arg("bearings"), nb::arg("points"), nb::arg("status"),
        "The message for an instance whose p3p::Status code is not ok.");
  m.def("solve_certified_one", &solve_certified_one, nb::arg("bearings"), nb::arg("points"),
        "p3p::solve_certified of one instance: p3p.CertifiedSolve(poses with flags, Certificate).\n"
        "Raises ValueError for invalid input, p3p.InfiniteSolutions for infinitely many poses.");
  m.def("set_certified_types", &set_certified_types, nb::arg("certified_type"), nb::arg("certificate_of"),
        "The named tuple solve_certified_one returns (p3p.CertifiedSolve) and the function making\n"
        "the Certificate of (count, reason, status) (set once by p3p.certify).");
  const char* certify_doc =
      "Certificates of N instances (p3p::certify): (counts (N,) int8, -1 where critical,\n"
      "reasons (N,) uint8 p3p::Critical codes, status (N,) uint8 p3p::Status codes).";
  m.def("certify_batch", &certify_batch<double>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads") = 0, certify_doc);
  m.def("certify_batch", &certify_batch<float>, nb::arg("bearings"), nb::arg("points"), nb::arg("threads") = 0, certify_doc);
  nb::list reasons;
  for (int k = 0; k < p3p::critical_count; ++k) reasons.append(p3p::describe(static_cast<p3p::Critical>(k)));
  m.attr("CRITICAL_DESCRIPTIONS") = reasons;
  m.def("critical_codes", &codes_by_name<p3p::Critical, p3p::critical_count>,
      "{name: code} of p3p::Critical, the enumerators as spelled in C++ (none, near_double, ...).");
  bind_ransac(m);
  bind_sweep(m);
  bind_camera(m);
  bind_noise(m);
}
