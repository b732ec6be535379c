// p3p::solve_batch as two more entries of the peer harness (bench/peer/add_batch.sh): the whole
// range [b, e) in one call, the lane width chosen at run time (8 with AVX-512F) or forced to 4
// (AVX2). Laid into the harness's scratch dir by add_batch.sh; the timed loop is the harness's.
#include <p3p/p3p.hpp>

#include <array>
#include <vector>

#include "common.hpp"

namespace {
template <int Lanes>
struct ProjectBatchSolver : Solver {
  std::vector<std::array<p3p::Vec3<double>, 3>> bearings, points;
  std::vector<std::array<p3p::Pose<double>, 4>> poses;
  std::vector<p3p::Solutions> solutions;
  const char* name() const override { return Lanes == 0 ? "project_batch (widest lanes)" : "project_batch (4 lanes)"; }
  void prepare(const std::vector<Scene>& s) override {
    bearings.resize(s.size());
    points.resize(s.size());
    poses.resize(s.size());
    solutions.resize(s.size());
    for (size_t i = 0; i < s.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        bearings[i][k] = {s[i].b[k][0], s[i].b[k][1], s[i].b[k][2]};
        points[i][k] = {s[i].X[k][0], s[i].X[k][1], s[i].X[k][2]};
      }
  }
  double run(int b, int e) override {
    p3p::solve_batch(std::size_t(e - b), bearings.data() + b, points.data() + b, poses.data() + b, solutions.data() + b,
                     nullptr, Lanes);
    double acc = 0;
    for (int i = b; i < e; ++i) {
      const int k = solutions[i].count;
      acc += k + (k > 0 ? poses[i][0].t.x : 0.0);
    }
    return acc;
  }
  int solve_one(int i, PoseOut* out) override {
    run(i, i + 1);
    const int k = solutions[i].count;
    for (int j = 0; j < k; ++j) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[j].R[r][c] = poses[i][j].R.m[r][c];
      for (int r = 0; r < 3; ++r) out[j].t[r] = poses[i][j].t[r];
    }
    return k;
  }
};
}  // namespace

Solver* make_project_batch() { return new ProjectBatchSolver<0>; }
Solver* make_project_batch4() { return new ProjectBatchSolver<4>; }
