// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothing.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "geometry.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/progress.h"

namespace meshqa {
namespace {

using Coords = std::vector<std::array<double, 3>>;

// The 1-ring in compressed rows, gathered once so the iterations touch only flat
// arrays. Summing in vertex-index order makes the result independent of how the
// faces happened to be listed, and reproduces MEPP's sums bit for bit.
struct Neighbourhoods {
  OneRing ring;
  std::vector<char> fixed;  // vertex keeps its position
};

Neighbourhoods gather_neighbourhoods(const Mesh& mesh, bool preserve_boundaries) {
  Neighbourhoods n{one_ring(mesh), std::vector<char>(mesh.number_of_vertices(), 0)};
  for (Vertex v : mesh.vertices())
    if (mesh.is_isolated(v) || (preserve_boundaries && mesh.is_border(v, false))) n.fixed[v.idx()] = 1;
  return n;
}

// One vertex of one Jacobi step; the sequential and the parallel loop both call
// exactly this, which is what makes them bit-identical.
inline std::array<double, 3> smoothed(const Neighbourhoods& n, const Coords& p, std::size_t v, double factor) {
  const std::array<double, 3>& pv = p[v];
  if (n.fixed[v]) return pv;
  double sum[3] = {0, 0, 0};
  for (std::uint32_t i = n.ring.offsets[v]; i < n.ring.offsets[v + 1]; ++i) {
    const std::array<double, 3>& q = p[n.ring.neighbours[i]];
    for (int k = 0; k < 3; ++k) sum[k] += q[k] - pv[k];
  }
  // (f / deg) · Σ, in this order, reproduces MEPP's output bit for bit.
  const double weight = factor / static_cast<double>(n.ring.degree(v));
  std::array<double, 3> out;
  for (int k = 0; k < 3; ++k) out[k] = pv[k] + weight * sum[k];
  return out;
}

// Runs umbrella steps with the given factors in turn (one factor: Laplacian;
// λ, μ: Taubin), `iterations` times over the sequence.
Mesh umbrella_steps(const Mesh& input, const std::vector<double>& factors, int iterations, bool preserve_boundaries,
                    bool parallel, const char* stage, Progress& progress) {
  Mesh mesh = compacted_copy(input);
  const std::size_t count = mesh.number_of_vertices();
  const Neighbourhoods n = gather_neighbourhoods(mesh, preserve_boundaries);

  Coords current(count), next(count);
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    current[v.idx()] = {p.x(), p.y(), p.z()};
  }
  progress.set_stage(stage);
  for (int it = 0; it < iterations; ++it) {
    for (double factor : factors) {
      progress.check_cancel();
      if (parallel) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 4096), [&](const auto& range) {
          for (std::size_t v = range.begin(); v != range.end(); ++v) next[v] = smoothed(n, current, v, factor);
        });
      } else {
        for (std::size_t v = 0; v < count; ++v) next[v] = smoothed(n, current, v, factor);
      }
      current.swap(next);
    }
    progress.report(static_cast<double>(it + 1) / iterations);
  }
  for (Vertex v : mesh.vertices()) {
    const auto& c = current[v.idx()];
    mesh.point(v) = Point(c[0], c[1], c[2]);
  }
  return mesh;
}

}  // namespace

Mesh laplacian_smooth(const Mesh& input, const LaplacianParams& params, Progress& progress) {
  if (!(params.factor >= 0.0 && params.factor <= 1.0))
    throw ParameterError("Laplacian smoothing: the deformation factor must lie in [0, 1]");
  if (params.iterations < 0) throw ParameterError("Laplacian smoothing: the iteration count must not be negative");
  return umbrella_steps(input, {params.factor}, params.iterations, params.preserve_boundaries, params.parallel,
                        "Laplacian smoothing", progress);
}

Mesh taubin_smooth(const Mesh& input, const TaubinParams& params, Progress& progress) {
  if (!(params.lambda > 0.0 && params.lambda <= 1.0))
    throw ParameterError("Taubin smoothing: lambda must lie in (0, 1]");
  if (!(params.mu < -params.lambda && params.mu >= -1.0))
    throw ParameterError("Taubin smoothing: mu must lie in [-1, -lambda) so that the filter does not shrink");
  if (params.iterations < 0) throw ParameterError("Taubin smoothing: the iteration count must not be negative");
  return umbrella_steps(input, {params.lambda, params.mu}, params.iterations, params.preserve_boundaries, true,
                        "Taubin smoothing", progress);
}

}  // namespace meshqa
