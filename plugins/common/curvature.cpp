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

using Vec3 = std::array<double, 3>;

Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 scaled(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

// xᵀ T y for the symmetric row-major tensor T.
double form(const std::array<double, 9>& t, const Vec3& x, const Vec3& y) {
  return x[0] * (t[0] * y[0] + t[1] * y[1] + t[2] * y[2]) + x[1] * (t[3] * y[0] + t[4] * y[1] + t[5] * y[2]) +
         x[2] * (t[6] * y[0] + t[7] * y[1] + t[8] * y[2]);
}

// Unit eigenvector of T for the simple eigenvalue r: the longest cross product of
// two rows of T − rI.
Vec3 eigenvector(const std::array<double, 9>& t, double r) {
  const Vec3 rows[3] = {{t[0] - r, t[1], t[2]}, {t[3], t[4] - r, t[5]}, {t[6], t[7], t[8] - r}};
  Vec3 best{0, 0, 0};
  double best_norm = 0;
  for (auto [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}}) {
    const Vec3 c = cross3(rows[i], rows[j]);
    const double n = dot3(c, c);
    if (n > best_norm) best_norm = n, best = c;
  }
  return best_norm > 0 ? scaled(best, 1 / std::sqrt(best_norm)) : Vec3{1, 0, 0};
}

// The eigenvalue of T farthest from the other two, from the closed-form solver, and
// its distance to the nearer of them (0 when all three coincide).
std::pair<double, double> most_isolated_eigenvalue(const std::array<double, 9>& t) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(to_matrix(t), Eigen::EigenvaluesOnly);
  const Eigen::Vector3d& v = solver.eigenvalues();
  const double gap[3] = {std::min(std::abs(v[0] - v[1]), std::abs(v[0] - v[2])),
                         std::min(std::abs(v[1] - v[0]), std::abs(v[1] - v[2])),
                         std::min(std::abs(v[2] - v[0]), std::abs(v[2] - v[1]))};
  const int k = gap[0] >= gap[1] && gap[0] >= gap[2] ? 0 : (gap[1] >= gap[2] ? 1 : 2);
  return {v[k], gap[k]};
}

// Newton's method on the characteristic polynomial from a seed within `reach` of a
// simple root; the seed is kept if the iteration would leave that reach.
double polish_eigenvalue(const std::array<double, 9>& t, double seed, double reach) {
  const double e1 = t[0] + t[4] + t[8];
  const double e2 = t[0] * t[4] - t[1] * t[1] + t[0] * t[8] - t[2] * t[2] + t[4] * t[8] - t[5] * t[5];
  const double e3 =
      t[0] * (t[4] * t[8] - t[5] * t[5]) - t[1] * (t[1] * t[8] - t[5] * t[2]) + t[2] * (t[1] * t[5] - t[4] * t[2]);
  double r = seed;
  for (int i = 0; i < 3; ++i) {
    const double f = ((r - e1) * r + e2) * r - e3;
    const double slope = (3 * r - 2 * e1) * r + e2;
    if (!(slope != 0)) break;
    r -= f / slope;
  }
  return std::abs(r - seed) <= reach ? r : seed;
}

// The two eigenvalues of T restricted to the plane orthogonal to the unit vector e.
std::pair<double, double> eigenvalues_across(const std::array<double, 9>& t, const Vec3& e) {
  const int axis = std::abs(e[0]) <= std::abs(e[1]) && std::abs(e[0]) <= std::abs(e[2])
                       ? 0
                       : (std::abs(e[1]) <= std::abs(e[2]) ? 1 : 2);
  Vec3 along{0, 0, 0};
  along[axis] = 1;
  Vec3 u = cross3(e, along);
  u = scaled(u, 1 / std::sqrt(dot3(u, u)));
  const Vec3 w = cross3(e, u);
  const double a = form(t, u, u), b = form(t, u, w), d = form(t, w, w);
  const double mid = 0.5 * (a + d), half = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  const double big = mid + std::copysign(half, mid);
  return {big, big != 0 ? (a * d - b * b) / big : 0.0};
}

// (|λa| + |λb|)/2 for the two eigenvalues of largest magnitude of a symmetric tensor.
// The closed-form solver alone loses up to ~1e-9 of relative accuracy near double
// roots (umbilics, creases); here it only seeds the most isolated eigenvalue, which
// Newton's method polishes, and the other two come from the exact 2×2 problem in the
// plane orthogonal to its eigenvector.
double mean_absolute_principal(const std::array<double, 9>& t) {
  const auto [seed, gap] = most_isolated_eigenvalue(t);
  if (!(gap > 0)) return std::abs(seed);  // isotropic: all three equal
  const double r = polish_eigenvalue(t, seed, 0.5 * gap);
  const auto [big, small] = eigenvalues_across(t, eigenvector(t, r));
  const double m0 = std::abs(r), m1 = std::abs(big), m2 = std::abs(small);
  return 0.5 * (m0 + m1 + m2 - std::min({m0, m1, m2}));
}

// Runs body(vertex, scratch) over all vertices in parallel, one Scratch per thread.
template <class Scratch = WalkBuffers, class Body>
void for_each_vertex(const SurfaceGraph& graph, Progress& progress, Body&& body) {
  const std::size_t n = graph.vertex_count();
  tbb::enumerable_thread_specific<Scratch> scratch;
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    Scratch& local = scratch.local();
    for (std::size_t v = r.begin(); v != r.end(); ++v) body(static_cast<std::uint32_t>(v), local);
    counter.add(r.size());
  });
}

double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

std::array<double, 9> TensorSum::tensor(double radius) const {
  const double area = M_PI * radius * radius;
  return {xx / area, xy / area, xz / area, xy / area, yy / area, yz / area, xz / area, yz / area, zz / area};
}

double mean_absolute_curvature_of(const std::array<double, 9>& tensor) {
  return finite_or_zero(mean_absolute_principal(tensor));
}

std::array<double, 9> curvature_tensor(const SurfaceGraph& graph, std::uint32_t vertex, double radius, EdgeRule rule,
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
  return sum.tensor(radius);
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
  for_each_vertex(graph, progress, [&](std::uint32_t v, WalkBuffers& buffers) {
    out[v] = finite_or_zero(mean_absolute_principal(curvature_tensor(graph, v, radius, rule, buffers)));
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
  };
  for_each_vertex<Scratch>(graph, progress, [&](std::uint32_t v, Scratch& s) {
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
    for (int k = 0; k < count; ++k) out[k][v] = finite_or_zero(mean_absolute_principal(s.sums[k].tensor(radii[k])));
  });
  return out;
}

}  // namespace meshqa
