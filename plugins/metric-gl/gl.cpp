// SPDX-License-Identifier: GPL-3.0-or-later
#include "gl.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "geometry.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"

namespace meshqa {
namespace {

// Vertex positions and 1-ring neighbours in dense vertex order (the order of
// mesh.vertices()), so that the per-vertex loops touch only flat arrays. Summing
// neighbours in index order makes δ independent of how faces were listed.
struct Rings {
  Coords points;
  OneRing ring;
};

Rings gather_rings(const Mesh& mesh) {
  Rings rings{{}, one_ring(mesh)};
  rings.points.reserve(mesh.number_of_vertices());
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    rings.points.push_back({p.x(), p.y(), p.z()});
  }
  return rings;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// δ_i of one vertex; the weights are normalised to sum to one, so δ does not
// change when the whole mesh is translated.
std::array<double, 3> laplacian_of(const Rings& rings, std::size_t i, LaplacianWeights weights) {
  const std::array<double, 3>& p = rings.points[i];
  if (rings.ring.degree(i) == 0) return {0, 0, 0};
  double sum[3] = {0, 0, 0};
  double weight_sum = 0;
  for (std::uint32_t k = rings.ring.offsets[i]; k < rings.ring.offsets[i + 1]; ++k) {
    const std::array<double, 3>& q = rings.points[rings.ring.neighbours[k]];
    double w = 1.0;
    if (weights == LaplacianWeights::Geometric) {
      const double length = distance(p, q);
      if (!(length > 0))
        throw PreconditionError("GL: vertices " + std::to_string(i) + " and " +
                                std::to_string(rings.ring.neighbours[k]) +
                                " coincide, so the geometric Laplacian (weights 1/edge length) is undefined; "
                                "use uniform weights or remove the zero-length edge");
      w = 1.0 / length;
    }
    for (int c = 0; c < 3; ++c) sum[c] += w * q[c];
    weight_sum += w;
  }
  return {p[0] - sum[0] / weight_sum, p[1] - sum[1] / weight_sum, p[2] - sum[2] / weight_sum};
}

Coords laplacian_coordinates(const Rings& rings, LaplacianWeights weights, Progress& progress) {
  const std::size_t n = rings.points.size();
  Coords delta(n);
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) delta[i] = laplacian_of(rings, i, weights);
    counter.add(range.size());
  });
  return delta;
}

// Σ x_i² in vertex order: the same sum whatever the thread count.
double sum_of_squares(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v * v;
  return sum;
}

double normalised_norm(double sum_of_squares, std::size_t n, GlNormalisation normalisation) {
  const double count = static_cast<double>(n);
  return normalisation == GlNormalisation::Paper ? std::sqrt(sum_of_squares) / count
                                                 : std::sqrt(sum_of_squares / count);
}

}  // namespace

Coords laplacian_coordinates(const Mesh& mesh, LaplacianWeights weights, Progress& progress) {
  return laplacian_coordinates(gather_rings(mesh), weights, progress);
}

GlResult compute_gl(const Mesh& reference, const Mesh& distorted, const GlParams& params, Progress& progress) {
  if (!(params.alpha >= 0.0 && params.alpha <= 1.0)) throw ParameterError("GL: alpha must lie in [0, 1]");
  if (reference.number_of_vertices() == 0) throw PreconditionError("GL: the reference mesh has no vertex");
  if (!same_connectivity(reference, distorted))
    throw PreconditionError("GL: the meshes must have the same connectivity (same vertex count and faces)");

  progress.set_stage("Laplacian coordinates of the reference", 0.0, 0.45);
  const Rings reference_rings = gather_rings(reference);
  const Coords reference_delta = laplacian_coordinates(reference_rings, params.weights, progress);
  progress.set_stage("Laplacian coordinates of the distorted mesh", 0.45, 0.9);
  const Rings distorted_rings = gather_rings(distorted);
  const Coords distorted_delta = laplacian_coordinates(distorted_rings, params.weights, progress);

  progress.set_stage("differences", 0.9, 1.0);
  const std::size_t n = reference_rings.points.size();
  GlResult result;
  result.laplacian_difference.resize(n);
  result.displacement.resize(n);
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      result.laplacian_difference[i] = distance(reference_delta[i], distorted_delta[i]);
      result.displacement[i] = distance(reference_rings.points[i], distorted_rings.points[i]);
    }
    counter.add(range.size());
  });
  result.geometric_error = normalised_norm(sum_of_squares(result.displacement), n, params.normalisation);
  result.laplacian_error = normalised_norm(sum_of_squares(result.laplacian_difference), n, params.normalisation);
  result.gl = params.alpha * result.geometric_error + (1.0 - params.alpha) * result.laplacian_error;
  return result;
}

}  // namespace meshqa
