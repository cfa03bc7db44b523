// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/mesh_arrays.h"

#include "meshqa/mesh.h"
#include "render/lod_proxy.h"

namespace meshqa::viewer {

std::shared_ptr<const RenderData> make_render_data(const Mesh& mesh, std::size_t proxy_threshold,
                                                   std::size_t proxy_triangles) {
  std::vector<std::uint32_t> index_of(mesh.num_vertices(), 0);  // Surface_mesh index → position in vertices()
  std::vector<float> positions;
  positions.reserve(3 * mesh.number_of_vertices());
  std::uint32_t next = 0;
  for (Vertex v : mesh.vertices()) {
    index_of[v.idx()] = next++;
    const Point& p = mesh.point(v);
    positions.insert(positions.end(),
                     {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  std::vector<std::uint32_t> triangles;
  triangles.reserve(3 * mesh.number_of_faces());
  for (Face f : mesh.faces()) {
    const Halfedge first = mesh.halfedge(f);
    const std::uint32_t apex = index_of[mesh.source(first).idx()];
    for (Halfedge h = mesh.next(first); mesh.target(h) != mesh.source(first); h = mesh.next(h))
      triangles.insert(triangles.end(), {apex, index_of[mesh.source(h).idx()], index_of[mesh.target(h).idx()]});
  }
  auto data = render_data_from_arrays(std::move(positions), std::move(triangles));
  if (data->triangle_count() > proxy_threshold) {
    auto fine = make_proxy(*data, proxy_triangles);
    auto coarse = make_proxy(*fine, proxy_triangles / 3);
    // The coarse level's vertices stand for vertices of the full mesh too.
    for (std::uint32_t& v : coarse->source_vertex) v = fine->source_vertex[v];
    fine->proxy = std::move(coarse);
    data->proxy = std::move(fine);
  }
  return data;
}

}  // namespace meshqa::viewer
