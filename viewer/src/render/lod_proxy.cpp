// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/lod_proxy.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace meshqa::viewer {
namespace {

struct Grid {
  std::array<float, 3> origin{};
  float cell = 1;
  std::array<std::uint64_t, 3> dims{1, 1, 1};
};

Grid make_grid(const RenderData& mesh, double cells_on_longest_side) {
  Grid grid;
  grid.origin = mesh.bbox_min;
  float longest = 0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, mesh.bbox_max[a] - mesh.bbox_min[a]);
  if (!(longest > 0)) longest = 1;
  grid.cell = static_cast<float>(longest / std::max(1.0, cells_on_longest_side));
  for (int a = 0; a < 3; ++a)
    grid.dims[a] = static_cast<std::uint64_t>((mesh.bbox_max[a] - mesh.bbox_min[a]) / grid.cell) + 1;
  return grid;
}

std::uint64_t cell_key(const Grid& grid, const float* p) {
  std::uint64_t index[3];
  for (int a = 0; a < 3; ++a) {
    const double x = std::floor((p[a] - grid.origin[a]) / grid.cell);
    index[a] = static_cast<std::uint64_t>(std::clamp(x, 0.0, static_cast<double>(grid.dims[a] - 1)));
  }
  return (index[0] * grid.dims[1] + index[1]) * grid.dims[2] + index[2];
}

// The cell of every vertex.
void cell_keys(const RenderData& mesh, const Grid& grid, std::vector<std::uint64_t>& keys) {
  keys.resize(mesh.vertex_count());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, keys.size(), 16384), [&](const auto& range) {
    for (std::size_t v = range.begin(); v < range.end(); ++v) keys[v] = cell_key(grid, &mesh.positions[3 * v]);
  });
}

// Sorted distinct cells.
std::vector<std::uint64_t> occupied(const std::vector<std::uint64_t>& keys) {
  std::vector<std::uint64_t> cells = keys;
  tbb::parallel_sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

// Cell keys and occupied cells of a grid whose occupied cells come close to the
// wanted cluster count. On a surface they grow with the square of the resolution.
void search_grid(const RenderData& mesh, std::size_t wanted_clusters, std::vector<std::uint64_t>& keys,
                 std::vector<std::uint64_t>& cells) {
  double resolution = std::sqrt(static_cast<double>(wanted_clusters) / 2.0);
  for (int attempt = 0; attempt < 4; ++attempt) {
    cell_keys(mesh, make_grid(mesh, resolution), keys);
    cells = occupied(keys);
    const double ratio = static_cast<double>(wanted_clusters) / static_cast<double>(cells.size());
    if (ratio > 0.8 && ratio < 1.25) break;
    resolution *= std::sqrt(ratio);
  }
}

struct Clusters {
  std::vector<std::uint32_t> of_vertex;
  std::vector<double> position_sum;  // 3 per cluster
  std::vector<double> normal_sum;
  std::vector<std::uint32_t> count;
};

Clusters cluster(const RenderData& mesh, const std::vector<std::uint64_t>& keys,
                 const std::vector<std::uint64_t>& cells) {
  Clusters c;
  const std::size_t n = mesh.vertex_count();
  c.of_vertex.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
    for (std::size_t v = range.begin(); v < range.end(); ++v)
      c.of_vertex[v] =
          static_cast<std::uint32_t>(std::lower_bound(cells.begin(), cells.end(), keys[v]) - cells.begin());
  });
  c.position_sum.assign(3 * cells.size(), 0.0);
  c.normal_sum.assign(3 * cells.size(), 0.0);
  c.count.assign(cells.size(), 0);
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t k = c.of_vertex[v];
    for (int a = 0; a < 3; ++a) {
      c.position_sum[3 * k + a] += mesh.positions[3 * v + a];
      c.normal_sum[3 * k + a] += mesh.normals[3 * v + a];
    }
    ++c.count[k];
  }
  return c;
}

void place_vertices(const RenderData& mesh, const Clusters& c, RenderData& proxy) {
  const std::size_t clusters = c.count.size();
  proxy.positions.resize(3 * clusters);
  for (std::size_t k = 0; k < clusters; ++k) {
    const double inv = 1.0 / std::max<std::uint32_t>(1, c.count[k]);
    for (int a = 0; a < 3; ++a) proxy.positions[3 * k + a] = static_cast<float>(c.position_sum[3 * k + a] * inv);
  }
  proxy.normals = unit_normals(c.normal_sum);
  // The member nearest to the cluster's mean lends it its scalar value.
  std::vector<float> best(clusters, std::numeric_limits<float>::infinity());
  proxy.source_vertex.assign(clusters, 0);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const std::uint32_t k = c.of_vertex[v];
    float d = 0;
    for (int a = 0; a < 3; ++a) {
      const float diff = mesh.positions[3 * v + a] - proxy.positions[3 * k + a];
      d += diff * diff;
    }
    if (d < best[k]) {
      best[k] = d;
      proxy.source_vertex[k] = static_cast<std::uint32_t>(v);
    }
  }
}

void collapse_triangles(const RenderData& mesh, const Clusters& c, RenderData& proxy) {
  struct Tri {
    std::array<std::uint32_t, 3> sorted;
    std::array<std::uint32_t, 3> corners;
  };
  std::vector<Tri> kept;
  kept.reserve(mesh.triangle_count() / 4);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t a = c.of_vertex[mesh.triangles[3 * t]];
    const std::uint32_t b = c.of_vertex[mesh.triangles[3 * t + 1]];
    const std::uint32_t d = c.of_vertex[mesh.triangles[3 * t + 2]];
    if (a == b || b == d || a == d) continue;
    Tri tri{{a, b, d}, {a, b, d}};
    std::sort(tri.sorted.begin(), tri.sorted.end());
    kept.push_back(tri);
  }
  tbb::parallel_sort(kept.begin(), kept.end(), [](const Tri& x, const Tri& y) {
    return x.sorted != y.sorted ? x.sorted < y.sorted : x.corners < y.corners;
  });
  kept.erase(std::unique(kept.begin(), kept.end(), [](const Tri& x, const Tri& y) { return x.sorted == y.sorted; }),
             kept.end());
  proxy.triangles.reserve(3 * kept.size());
  for (const Tri& tri : kept) proxy.triangles.insert(proxy.triangles.end(), tri.corners.begin(), tri.corners.end());
}

}  // namespace

std::shared_ptr<RenderData> make_proxy(const RenderData& full, std::size_t target_triangles) {
  // A closed surface has about twice as many triangles as vertices.
  const std::size_t wanted_clusters = std::max<std::size_t>(16, target_triangles / 2);
  std::vector<std::uint64_t> keys;
  std::vector<std::uint64_t> cells;
  search_grid(full, wanted_clusters, keys, cells);
  const Clusters clusters = cluster(full, keys, cells);
  auto proxy = std::make_shared<RenderData>();
  proxy->bbox_min = full.bbox_min;
  proxy->bbox_max = full.bbox_max;
  place_vertices(full, clusters, *proxy);
  collapse_triangles(full, clusters, *proxy);
  return proxy;
}

}  // namespace meshqa::viewer
