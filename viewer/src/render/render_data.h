// SPDX-License-Identifier: GPL-3.0-or-later
// What the renderer draws: flat arrays ready for vertex buffers, built once per
// mesh version on a worker thread, never per frame.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace meshqa::viewer {

struct RenderData {
  std::vector<float> positions;          // x y z per vertex, in the mesh's vertex order
  std::vector<float> normals;            // unit, area-weighted average of the faces around
  std::vector<std::uint32_t> triangles;  // 3 vertex indices each; polygons are fanned
  std::array<float, 3> bbox_min{0, 0, 0};
  std::array<float, 3> bbox_max{0, 0, 0};

  // A decimated stand-in drawn while the camera moves (null for small meshes). A
  // proxy may have a coarser proxy in turn, for layouts that draw several panes.
  std::shared_ptr<const RenderData> proxy;
  // In a proxy: for each of its vertices, the vertex of the full mesh whose scalar
  // value it shows.
  std::vector<std::uint32_t> source_vertex;

  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t triangle_count() const { return triangles.size() / 3; }
  float radius() const;  // half the bounding-box diagonal
};

// Each triple of summed normals made unit length; (0, 0, 1) where a sum is zero.
std::vector<float> unit_normals(const std::vector<double>& sums);

// Arrays from raw data (normals and bounds are computed), without a proxy.
std::shared_ptr<RenderData> render_data_from_arrays(std::vector<float> positions, std::vector<std::uint32_t> triangles);

}  // namespace meshqa::viewer
