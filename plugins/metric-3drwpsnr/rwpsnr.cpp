// SPDX-License-Identifier: GPL-3.0-or-later
#include "rwpsnr.h"

#include <CGAL/convex_hull_3.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <random>

#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "meshqa/result.h"
#include "pairwise_kernel.h"

namespace meshqa {
namespace {

double norm(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return norm(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

Points vertex_points(const Mesh& mesh) {
  Points points;
  points.reserve(mesh.number_of_vertices());
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    points.push_back({p.x(), p.y(), p.z()});
  }
  return points;
}

// Sum of values in a fixed order with compensation, so parallel runs agree exactly.
double compensated_sum(const std::vector<double>& values) {
  double sum = 0, carry = 0;
  for (double v : values) {
    double y = v - carry;
    double t = sum + y;
    carry = (t - sum) - y;
    sum = t;
  }
  return sum;
}

double exact_mean_distance(const Points& points, Progress& progress) {
  const std::size_t n = points.size();
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = points[i][0];
    y[i] = points[i][1];
    z[i] = points[i][2];
  }
  std::vector<double> row_sums(n, 0.0);
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t i = rows.begin(); i != rows.end(); ++i)
      row_sums[i] = row_distance_sum(x.data(), y.data(), z.data(), n, i);
    counter.add(rows.size());
  });
  const double pairs = 0.5 * static_cast<double>(n) * static_cast<double>(n - 1);
  return compensated_sum(row_sums) / pairs;
}

}  // namespace

PairwiseDistanceStats pairwise_distance_stats(const Points& points, std::int64_t exact_limit, std::int64_t sample_pairs,
                                              std::uint64_t seed, Progress& progress) {
  PairwiseDistanceStats stats;
  const std::size_t n = points.size();
  if (n < 2) return stats;

  // Mean of squared pairwise distances, exactly and in O(n):
  // Σ_{i<j} ‖p_i − p_j‖² = n · Σ_i ‖p_i − c‖², c the centroid.
  double c[3] = {0, 0, 0};
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) c[k] += p[k];
  for (double& ck : c) ck /= static_cast<double>(n);
  double spread = 0;
  for (const auto& p : points) {
    double d = norm(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
    spread += d * d;
  }
  const double mean_square = 2.0 * spread / static_cast<double>(n - 1);
  const double all_pairs = 0.5 * static_cast<double>(n) * static_cast<double>(n - 1);

  if (static_cast<std::int64_t>(n) <= exact_limit) {
    stats.mean = exact_mean_distance(points, progress);
    stats.pairs = static_cast<std::uint64_t>(all_pairs);
  } else {
    if (sample_pairs < 2) throw ParameterError("the number of sampled pairs must be at least 2");
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::size_t> first(0, n - 1), second(0, n - 2);
    double sum = 0, sum_sq = 0;
    for (std::int64_t s = 0; s < sample_pairs; ++s) {
      std::size_t i = first(rng), j = second(rng);
      if (j >= i) ++j;
      double d = distance(points[i], points[j]);
      sum += d;
      sum_sq += d * d;
      if ((s & 0xFFFF) == 0) {
        progress.check_cancel();
        progress.report(static_cast<double>(s) / static_cast<double>(sample_pairs));
      }
    }
    const double k = static_cast<double>(sample_pairs);
    stats.mean = sum / k;
    const double sample_sd = std::sqrt(std::max(0.0, (sum_sq - k * stats.mean * stats.mean) / (k - 1)));
    stats.estimated = true;
    // var = E[d²] − E[d]² with E[d²] exact: only the mean carries sampling error,
    // and d(var)/d(mean) = −2·mean (delta method).
    stats.variance_stderr = 2.0 * stats.mean * sample_sd / std::sqrt(k);
    stats.pairs = static_cast<std::uint64_t>(sample_pairs);
  }
  stats.variance = std::max(0.0, mean_square - stats.mean * stats.mean);
  return stats;
}

double point_set_diameter(const Points& points) {
  Points candidates;
  if (points.size() <= 64) {
    candidates = points;
  } else {
    std::vector<Point> cgal_points;
    cgal_points.reserve(points.size());
    for (const auto& p : points) cgal_points.emplace_back(p[0], p[1], p[2]);
    std::vector<Point> extreme;
    CGAL::extreme_points_3(cgal_points, std::back_inserter(extreme));
    for (const Point& p : extreme) candidates.push_back({p.x(), p.y(), p.z()});
  }
  // The farthest pair of a set lies on its convex hull; the hull is small enough
  // for an exhaustive search in practice.
  const std::size_t n = candidates.size();
  std::vector<double> row_max(n, 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t i = rows.begin(); i != rows.end(); ++i)
      for (std::size_t j = i + 1; j < n; ++j) row_max[i] = std::max(row_max[i], distance(candidates[i], candidates[j]));
  });
  double diameter = 0;
  for (double d : row_max) diameter = std::max(diameter, d);
  return diameter;
}

namespace {

// 2|a − b| / |a + b|, with a guard: where a + b = 0 but a ≠ b (b = −a) the quotient
// has no value, and the symmetric denominator |a| + |b| is used instead (giving 2).
double relative_difference(double diff_norm, double sum_norm, double norm_a, double norm_b) {
  if (diff_norm == 0) return 0;
  if (sum_norm == 0) return 2.0 * diff_norm / (norm_a + norm_b);
  return 2.0 * diff_norm / sum_norm;
}

RwpsnrResult paper_variant(const Points& x, const Points& y, const RwpsnrParams& params, Progress& progress) {
  RwpsnrResult r;
  progress.set_stage("pairwise distances of the distorted mesh", 0.0, 0.9);
  PairwiseDistanceStats stats =
      pairwise_distance_stats(y, params.exact_limit, params.sample_pairs, params.seed, progress);
  r.variance = stats.variance;
  r.variance_estimated = stats.estimated;
  r.variance_stderr = stats.variance_stderr;
  r.pairs_used = stats.pairs;
  progress.set_stage("diameter of the reference", 0.9, 1.0);
  r.dx_max = point_set_diameter(x);
  // Every term is divided by 1 + var, so 3DrwPSNR = const + 20 log10(1 + var): an
  // error σ in var is 20 σ / (ln 10 (1 + var)) dB (delta method).
  r.psnr_stderr_db = 20.0 * r.variance_stderr / (std::log(10.0) * (1.0 + r.variance));
  r.per_vertex.resize(x.size());
  for (std::size_t j = 0; j < x.size(); ++j) {
    const auto& a = x[j];
    const auto& b = y[j];
    double rel = relative_difference(distance(a, b), norm(a[0] + b[0], a[1] + b[1], a[2] + b[2]),
                                     norm(a[0], a[1], a[2]), norm(b[0], b[1], b[2]));
    r.per_vertex[j] = rel / (1.0 + r.variance);
  }
  return r;
}

RwpsnrResult elementwise_variant(const Points& x, const Points& y, Progress& progress) {
  RwpsnrResult r;
  progress.set_stage("diameter of the reference", 0.0, 1.0);
  const double n = static_cast<double>(y.size());
  double axis_variance[3];
  for (int k = 0; k < 3; ++k) {
    double mean = 0, sq = 0;
    for (const auto& p : y) mean += p[k];
    mean /= n;
    for (const auto& p : y) sq += (p[k] - mean) * (p[k] - mean);
    axis_variance[k] = sq / n;
  }
  r.variance = (axis_variance[0] + axis_variance[1] + axis_variance[2]) / 3.0;
  r.dx_max = point_set_diameter(x);
  r.per_vertex.resize(x.size());
  for (std::size_t j = 0; j < x.size(); ++j) {
    double squares = 0;
    for (int k = 0; k < 3; ++k) {
      double a = x[j][k], b = y[j][k];
      double e =
          relative_difference(std::abs(a - b), std::abs(a + b), std::abs(a), std::abs(b)) / (1.0 + axis_variance[k]);
      squares += e * e;
    }
    // RMS over the three coordinates, so that the mean of squares over vertices
    // equals the 3M-sample 3DrwMSE.
    r.per_vertex[j] = std::sqrt(squares / 3.0);
  }
  return r;
}

// Why dx_max came out 0: the vertices coincide, or the mesh is so small that the
// squares of its extent are below the smallest double (the formula is not scale-free).
std::string no_extent(const Mesh& reference) {
  const double side = max_dimension(reference);
  if (side > 0)
    return "3DrwPSNR: the reference mesh is too small for its formula (largest side " + format_number(side) +
           "): the squares of its coordinates are below the smallest double";
  return "3DrwPSNR: the reference mesh has zero extent (all vertices coincide)";
}

RwpsnrResult invariant_variant(const Mesh& reference, const Points& x, const Points& y) {
  RwpsnrResult r;
  CGAL::Bbox_3 box = CGAL::bbox_3(reference.points().begin(), reference.points().end());
  const double diagonal = norm(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());
  if (!(diagonal > 0)) throw Error(no_extent(reference));
  double c[3] = {0, 0, 0};
  for (const auto& p : x)
    for (int k = 0; k < 3; ++k) c[k] += p[k];
  for (double& ck : c) ck /= static_cast<double>(x.size());
  auto normalised = [&](const std::array<double, 3>& p) {
    return std::array<double, 3>{(p[0] - c[0]) / diagonal, (p[1] - c[1]) / diagonal, (p[2] - c[2]) / diagonal};
  };
  const std::size_t m = x.size();
  std::vector<double> y_norms(m);
  double mean = 0;
  for (std::size_t j = 0; j < m; ++j) {
    auto b = normalised(y[j]);
    y_norms[j] = norm(b[0], b[1], b[2]);
    mean += y_norms[j];
    auto a = normalised(x[j]);
    r.dx_max = std::max(r.dx_max, norm(a[0], a[1], a[2]));
  }
  mean /= static_cast<double>(m);
  for (double v : y_norms) r.variance += (v - mean) * (v - mean);
  r.variance /= static_cast<double>(m);
  r.per_vertex.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    auto a = normalised(x[j]);
    auto b = normalised(y[j]);
    double diff = distance(a, b);
    double denominator = norm(a[0], a[1], a[2]) + y_norms[j];
    double rel = diff == 0 ? 0.0 : 2.0 * diff / denominator;  // denominator is 0 only if both are at c
    r.per_vertex[j] = rel / (1.0 + r.variance);
  }
  return r;
}

}  // namespace

RwpsnrResult compute_3drwpsnr(const Mesh& reference, const Mesh& distorted, const RwpsnrParams& params,
                              Progress& progress) {
  if (reference.number_of_vertices() != distorted.number_of_vertices())
    throw PreconditionError("3DrwPSNR needs a one-to-one vertex correspondence, but the reference has " +
                            std::to_string(reference.number_of_vertices()) + " vertices and the distorted mesh " +
                            std::to_string(distorted.number_of_vertices()));
  if (reference.number_of_vertices() == 0) throw PreconditionError("3DrwPSNR: the meshes have no vertices");
  const Points x = vertex_points(reference);
  const Points y = vertex_points(distorted);

  RwpsnrResult r;
  switch (params.variant) {
    case RwpsnrVariant::Paper:
      r = paper_variant(x, y, params, progress);
      break;
    case RwpsnrVariant::Elementwise:
      r = elementwise_variant(x, y, progress);
      break;
    case RwpsnrVariant::Invariant:
      r = invariant_variant(reference, x, y);
      break;
  }
  if (!(r.dx_max > 0)) throw Error(no_extent(reference));
  double sum = 0;
  for (double e : r.per_vertex) sum += e * e;
  r.mse = sum / static_cast<double>(r.per_vertex.size());
  r.psnr_db = r.mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(r.dx_max * r.dx_max / r.mse);
  return r;
}

}  // namespace meshqa
