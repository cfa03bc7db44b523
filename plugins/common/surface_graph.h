// SPDX-License-Identifier: GPL-3.0-or-later
// A flat, read-only copy of what the curvature tensor and the neighbourhood walks
// read from a mesh: positions, the vertex adjacency in compressed rows, and each
// edge's weight in the curvature tensor. Built once per mesh and shared by every
// radius and scale, so the hot loops touch contiguous arrays instead of the
// Surface_mesh property maps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "geometry.h"
#include "meshqa/mesh_fwd.h"

namespace meshqa {

struct SurfaceGraph {
  // The graph numbers vertices 0..n-1 along a space-filling (Morton) curve, so that
  // the vertices of one ball, and the balls of consecutive vertices, sit close
  // together in memory: the walks are bound by memory access, and this ordering
  // makes them several times faster on large meshes. Results do not depend on it.
  // mesh_index maps a graph vertex to its dense index in the mesh (the order of
  // mesh.vertices()); graph_index is the inverse.
  std::vector<std::uint32_t> mesh_index;
  std::vector<std::uint32_t> graph_index;

  std::vector<double> xyz;               // 3 per vertex
  std::vector<std::uint32_t> first;      // n + 1 entries: the slots of v are first[v] .. first[v+1]-1
  std::vector<std::uint32_t> neighbour;  // one slot per (vertex, incident edge), in the order of
                                         // halfedges_around_target(halfedge(v))
  // β / |e| of each slot's edge e: its signed dihedral angle β = asin((n1 × n2)·ê) in
  // radians (n1 the unit normal of the face on the left of the halfedge pointing at
  // v, n2 of the face across, ê the unit vector from v to the neighbour) over its
  // length, the factor of e eᵀ in the curvature tensor (see TensorSum). Zero on
  // boundary edges, next to a degenerate face and for an edge of no length, so they
  // add nothing to the tensor.
  std::vector<double> tensor_weight;

  std::size_t vertex_count() const { return first.empty() ? 0 : first.size() - 1; }
  const double* position(std::uint32_t v) const { return &xyz[3 * static_cast<std::size_t>(v)]; }
};

// \throw PreconditionError when the mesh has more vertices or edge slots than 32-bit
// indices can address.
SurfaceGraph make_surface_graph(const Mesh& mesh);

// The same, numbering the vertices like `numbering` (a graph of a mesh with the same
// vertex count), so that vertex j of both meshes has the same graph index.
SurfaceGraph make_surface_graph(const Mesh& mesh, const SurfaceGraph& numbering);

// Both at once (on two threads where there are): the graph of `mesh`, and that of
// `alike` (with the same vertex count) numbered like it.
std::pair<SurfaceGraph, SurfaceGraph> make_surface_graphs(const Mesh& mesh, const Mesh& alike);

// A cube of 2^21 cells per side around a mesh's vertices, and the Morton code of a
// point's cell (points outside the cube, and NaN, take cell 0 on that axis).
class MortonGrid {
 public:
  explicit MortonGrid(const Mesh& mesh);
  std::uint64_t key(const CGAL::Point_3<CGAL::Epick>& p) const;

 private:
  static constexpr double kCells = 2097151.0;  // 2^21 − 1
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  double scale_ = 0;
};

// The Morton code of each vertex's cell in the MortonGrid of the mesh, by dense index.
std::vector<std::uint64_t> morton_keys(const Mesh& mesh);

// The indices 0 .. n−1 by ascending key, equal keys by ascending index.
std::vector<std::uint32_t> order_by_key(const std::vector<std::uint64_t>& keys);

// Dense vertex indices in the order of the Morton curve of their positions (the
// numbering make_surface_graph gives the graph): order_by_key(morton_keys(mesh)).
std::vector<std::uint32_t> morton_vertex_order(const Mesh& mesh);

// Whether some vertex lists a neighbour twice (two edges between the same pair of
// vertices). Vector walks that mark a vertex's reached neighbours all at once would
// stack such a neighbour twice, so they leave these graphs to plain code.
bool lists_a_neighbour_twice(const SurfaceGraph& graph);

// Each edge slot's neighbour position, as coordinate arrays: vector walks read a
// vertex's neighbours from consecutive memory (gathering them from the vertex
// array made a walk about a third slower). 24 bytes per slot.
struct SlotPositions {
  std::vector<double> x, y, z;
};
SlotPositions slot_positions(const SurfaceGraph& graph);

// Values given per graph vertex, put back in the mesh's vertex order.
std::vector<double> to_mesh_order(const SurfaceGraph& graph, const std::vector<double>& values);

}  // namespace meshqa
