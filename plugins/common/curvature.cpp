// SPDX-License-Identifier: GPL-3.0-or-later
#include "curvature.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "meshqa/error.h"
#include "meshqa/progress.h"
#include "principal_lanes.h"
#include "sphere_walk.h"

namespace meshqa {
namespace {

// With the dihedral sign of SurfaceGraph, the tensor's eigenvalues are negative on a
// convex surface with outward normals; we report curvatures positive there.
constexpr double kCurvatureSign = -1.0;

void check_radius(double radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw ParameterError("the curvature radius must be positive and finite (got " + std::to_string(radius) + ")");
}

Eigen::Matrix3d to_matrix(const std::array<double, 9>& t) {
  Eigen::Matrix3d m;
  m << t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8];
  return m;
}

// Indices of the eigenvalues by decreasing absolute value; the last is the normal's.
std::array<int, 3> by_magnitude(const Eigen::Vector3d& values) {
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(values[a]) > std::abs(values[b]); });
  return order;
}

std::array<double, 3> column(const Eigen::Matrix3d& m, int c) { return {m(0, c), m(1, c), m(2, c)}; }

// Runs body(begin, end, scratch) over blocks of at most 256 vertices in parallel,
// one Scratch per thread.
template <class Scratch, class Body>
void for_each_block(const SurfaceGraph& graph, Progress& progress, Body&& body) {
  const std::size_t n = graph.vertex_count();
  tbb::enumerable_thread_specific<Scratch> scratch;
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    body(r.begin(), r.end(), scratch.local());
    counter.add(r.size());
  });
}

// Runs body(vertex, scratch) over all vertices in parallel, one Scratch per thread.
template <class Scratch = WalkBuffers, class Body>
void for_each_vertex(const SurfaceGraph& graph, Progress& progress, Body&& body) {
  for_each_block<Scratch>(graph, progress, [&](std::size_t begin, std::size_t end, Scratch& local) {
    for (std::size_t v = begin; v != end; ++v) body(static_cast<std::uint32_t>(v), local);
  });
}

double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

void TensorBlock::resize(std::size_t n) {
  for (auto& entry : entries_) entry.resize(n);
}

void TensorBlock::mean_absolute(std::size_t n, double* out) const {
  const SymmetricTensors tensors{entries_[0].data(),
                                 entries_[1].data(),
                                 entries_[2].data(),
                                 entries_[3].data(),
                                 entries_[4].data(),
                                 entries_[5].data(),
                                 n};
  mean_absolute_principals(tensors, out);
  for (std::size_t i = 0; i < n; ++i) out[i] = finite_or_zero(out[i]);
}

std::array<double, 9> TensorSum::tensor(double radius) const {
  const double area = disc_area(radius);
  return {xx / area, xy / area, xz / area, xy / area, yy / area, yz / area, xz / area, yz / area, zz / area};
}

namespace {

TensorSum tensor_sum(const SurfaceGraph& graph, std::uint32_t vertex, double radius, EdgeRule rule,
                     WalkBuffers& buffers) {
  const bool complete = rule == EdgeRule::Complete;
  TensorSum sum;
  walk_ball(graph, vertex, radius, rule, buffers, [&](const WalkedEdge& step) {
    const double weight = graph.tensor_weight[step.slot];
    if (weight == 0) return;
    // The complete rule sees an edge between two reached vertices from both ends.
    if (complete && step.reached && step.to < step.from) return;
    sum.add(weight, step.edge, step.fraction);
  });
  return sum;
}

}  // namespace

std::array<double, 9> curvature_tensor(const SurfaceGraph& graph, std::uint32_t vertex, double radius, EdgeRule rule,
                                       WalkBuffers& buffers) {
  return tensor_sum(graph, vertex, radius, rule, buffers).tensor(radius);
}

PrincipalCurvature principal_curvature(const std::array<double, 9>& tensor) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(to_matrix(tensor));
  PrincipalCurvature out;
  if (solver.info() != Eigen::Success) return out;
  const Eigen::Vector3d& values = solver.eigenvalues();
  const std::array<int, 3> order = by_magnitude(values);
  // The curvature of eigenvalue order[0] belongs to the direction of order[1], and
  // the other way round.
  double k_a = kCurvatureSign * values[order[0]], k_b = kCurvatureSign * values[order[1]];
  std::array<double, 3> dir_a = column(solver.eigenvectors(), order[1]);
  std::array<double, 3> dir_b = column(solver.eigenvectors(), order[0]);
  if (k_a > k_b) {
    std::swap(k_a, k_b);
    std::swap(dir_a, dir_b);
  }
  out.kmin = k_a;
  out.kmax = k_b;
  out.dir_min = dir_a;
  out.dir_max = dir_b;
  return out;
}

std::vector<PrincipalCurvature> principal_curvatures(const SurfaceGraph& graph, double radius, EdgeRule rule,
                                                     Progress& progress) {
  check_radius(radius);
  std::vector<PrincipalCurvature> out(graph.vertex_count());
  for_each_vertex(graph, progress, [&](std::uint32_t v, WalkBuffers& buffers) {
    out[v] = principal_curvature(curvature_tensor(graph, v, radius, rule, buffers));
  });
  return out;
}

std::vector<double> mean_absolute_curvature(const SurfaceGraph& graph, double radius, EdgeRule rule,
                                            Progress& progress) {
  check_radius(radius);
  std::vector<double> out(graph.vertex_count());
  struct Scratch {
    WalkBuffers walk;
    TensorBlock block;
  };
  const double area = TensorSum::disc_area(radius);
  for_each_block<Scratch>(graph, progress, [&](std::size_t begin, std::size_t end, Scratch& s) {
    s.block.resize(end - begin);
    for (std::size_t v = begin; v != end; ++v)
      s.block.set(v - begin, tensor_sum(graph, static_cast<std::uint32_t>(v), radius, rule, s.walk), area);
    s.block.mean_absolute(end - begin, out.data() + begin);
  });
  return out;
}

std::vector<std::vector<double>> mean_absolute_curvatures(const SurfaceGraph& graph, const std::vector<double>& radii,
                                                          EdgeRule rule, Progress& progress) {
  constexpr std::size_t kMaxBalls = 255;  // what the nested walk takes
  if (radii.empty() || radii.size() > kMaxBalls)
    throw ParameterError("between 1 and 255 curvature radii are needed (got " + std::to_string(radii.size()) + ")");
  for (std::size_t k = 0; k < radii.size(); ++k) {
    check_radius(radii[k]);
    if (k > 0 && !(radii[k] > radii[k - 1])) throw ParameterError("the curvature radii must ascend");
  }
  const bool complete = rule == EdgeRule::Complete;
  const int count = static_cast<int>(radii.size());
  std::vector<double> r2(radii.size());
  for (std::size_t k = 0; k < radii.size(); ++k) r2[k] = radii[k] * radii[k];
  std::vector<std::vector<double>> out(radii.size(), std::vector<double>(graph.vertex_count()));
  struct Scratch {
    NestedWalkBuffers walk;
    std::vector<TensorSum> sums;
    std::vector<TensorBlock> blocks;  // one per radius
  };
  std::vector<double> areas(radii.size());
  for (std::size_t k = 0; k < radii.size(); ++k) areas[k] = TensorSum::disc_area(radii[k]);
  auto walk = [&](std::uint32_t v, Scratch& s) {
    s.sums.assign(radii.size(), TensorSum{});
    // An edge belongs to balls from_ball.. and is clipped by those before to_ball;
    // the complete rule counts an edge between two reached vertices once.
    auto on_edge = [&](const NestedEdge& e) {
      const double weight = graph.tensor_weight[e.slot];
      if (weight == 0) return;
      for (int k = e.from_ball; k < e.to_ball; ++k) s.sums[k].add(weight, e.edge, exit_fraction(e, r2[k]));
      if (complete && e.to < e.from) return;
      for (int k = e.to_ball; k < count; ++k) s.sums[k].add(weight, e.edge, 1.0);
    };
    walk_nested_balls(
        graph, v, radii.data(), count, rule, s.walk, [](std::uint32_t, int) {}, on_edge);
  };
  for_each_block<Scratch>(graph, progress, [&](std::size_t begin, std::size_t end, Scratch& s) {
    s.blocks.resize(radii.size());
    for (TensorBlock& block : s.blocks) block.resize(end - begin);
    for (std::size_t v = begin; v != end; ++v) {
      walk(static_cast<std::uint32_t>(v), s);
      for (std::size_t k = 0; k < radii.size(); ++k) s.blocks[k].set(v - begin, s.sums[k], areas[k]);
    }
    for (std::size_t k = 0; k < radii.size(); ++k) s.blocks[k].mean_absolute(end - begin, out[k].data() + begin);
  });
  return out;
}

}  // namespace meshqa
