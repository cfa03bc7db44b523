// SPDX-License-Identifier: GPL-3.0-or-later
#include "surface_graph.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "geometry.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"

namespace meshqa {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 difference(const Point& a, const Point& b) { return {a.x() - b.x(), a.y() - b.y(), a.z() - b.z()}; }

// The signed angle between the faces on either side of h (pointing at v), as the
// normal-cycle tensor wants it, over the edge's length; zero on the boundary.
double tensor_weight(const Mesh& mesh, const std::vector<Vec3>& normals, Halfedge h) {
  if (mesh.is_border(mesh.edge(h))) return 0;
  const Vec3& n1 = normals[mesh.face(h).idx()];
  const Vec3& n2 = normals[mesh.face(mesh.opposite(h)).idx()];
  const Vec3 e = difference(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
  const double length = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  if (!(length > 0)) return 0;
  const Vec3 c = cross(n1, n2);
  const double sine = (c[0] * e[0] + c[1] * e[1] + c[2] * e[2]) / length;
  const double angle = sine >= 1 ? M_PI / 2 : sine <= -1 ? -M_PI / 2 : std::asin(sine);
  return angle / length;
}

// Spreads the low 21 bits of x so that two zero bits follow each.
std::uint64_t spread_bits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

MortonGrid::MortonGrid(const Mesh& mesh) {
  if (mesh.number_of_vertices() == 0) return;
  const Point& start = mesh.point(*mesh.vertices().begin());
  for (int k = 0; k < 3; ++k) lo_[k] = hi_[k] = start[k];
  for (Vertex v : mesh.vertices())
    for (int k = 0; k < 3; ++k) {
      lo_[k] = std::min(lo_[k], mesh.point(v)[k]);
      hi_[k] = std::max(hi_[k], mesh.point(v)[k]);
    }
  const double extent = std::max({hi_[0] - lo_[0], hi_[1] - lo_[1], hi_[2] - lo_[2]});
  scale_ = extent > 0 && std::isfinite(extent) ? kCells / extent : 0.0;
}

std::uint64_t MortonGrid::key(const Point& p) const {
  std::uint64_t key = 0;
  for (int k = 0; k < 3; ++k) {
    const double q = (p[k] - lo_[k]) * scale_;
    key |= spread_bits(static_cast<std::uint64_t>(q >= 0 && q <= kCells ? q : 0.0)) << k;
  }
  return key;
}

namespace {

// Builds the graph with graph vertex i = dense mesh vertex order[i]. The rows are
// made by circulating around each vertex in graph order (MEPP's walks take the
// neighbours in the order they are met around the vertex), without an intermediate
// ring in mesh order: that copy and its reading in graph order took half the build.
SurfaceGraph build_graph(const Mesh& mesh, std::vector<std::uint32_t> order) {
  check_32bit_indices(mesh);
  // The weight is the same seen from either end of an edge: computed once per edge.
  std::vector<double> edge_weight(mesh.number_of_edges() + mesh.number_of_removed_edges(), 0.0);
  {
    const std::vector<Vec3> normals = face_normals(mesh);
    for (Edge e : mesh.edges()) edge_weight[e.idx()] = tensor_weight(mesh, normals, mesh.halfedge(e));
  }
  const std::vector<Vertex> handles(mesh.vertices().begin(), mesh.vertices().end());
  const std::size_t n = handles.size();
  SurfaceGraph graph;
  graph.graph_index.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) graph.graph_index[order[i]] = static_cast<std::uint32_t>(i);
  // The graph index of each mesh vertex handle (removed ones never looked up).
  std::vector<std::uint32_t> graph_of(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (std::size_t d = 0; d < n; ++d) graph_of[handles[d].idx()] = graph.graph_index[d];
  graph.mesh_index = std::move(order);
  graph.xyz.resize(3 * n);
  graph.first.resize(n + 1);
  graph.neighbour.resize(mesh.number_of_halfedges());  // an upper bound: isolated vertices have none
  graph.tensor_weight.resize(mesh.number_of_halfedges());
  std::uint32_t slot = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vertex v = handles[graph.mesh_index[i]];
    const Point& p = mesh.point(v);
    graph.xyz[3 * i] = p.x(), graph.xyz[3 * i + 1] = p.y(), graph.xyz[3 * i + 2] = p.z();
    graph.first[i] = slot;
    if (mesh.is_isolated(v)) continue;
    for (Halfedge h : mesh.halfedges_around_target(mesh.halfedge(v))) {
      graph.neighbour[slot] = graph_of[mesh.source(h).idx()];
      graph.tensor_weight[slot] = edge_weight[mesh.edge(h).idx()];
      ++slot;
    }
  }
  graph.first[n] = slot;
  graph.neighbour.resize(slot);
  graph.tensor_weight.resize(slot);
  return graph;
}

// A mesh can be numbered like one of `count` vertices only if it has as many.
void check_numbering(const Mesh& mesh, std::size_t count) {
  if (count != mesh.number_of_vertices())
    throw PreconditionError("cannot number a mesh of " + std::to_string(mesh.number_of_vertices()) +
                            " vertices like one of " + std::to_string(count));
}

}  // namespace

std::vector<std::uint64_t> morton_keys(const Mesh& mesh) {
  const MortonGrid grid(mesh);
  std::vector<std::uint64_t> keys;
  keys.reserve(mesh.number_of_vertices());
  for (Vertex v : mesh.vertices()) keys.push_back(grid.key(mesh.point(v)));
  return keys;
}

// A least-significant-digit radix sort of the 63 key bits, eight bits a pass, stable
// at every pass: ties keep the order of the indices. A comparison sort of (key,
// index) pairs took several times as long.
std::vector<std::uint32_t> order_by_key(const std::vector<std::uint64_t>& keys) {
  const std::size_t n = keys.size();
  std::vector<std::uint32_t> order(n), next(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  for (int shift = 0; shift < 64; shift += 8) {
    std::size_t start[257] = {};
    for (std::uint32_t i : order) ++start[((keys[i] >> shift) & 0xff) + 1];
    if (start[1] == n) continue;  // every key has this digit zero: the order stands
    for (int d = 0; d < 256; ++d) start[d + 1] += start[d];
    for (std::uint32_t i : order) next[start[(keys[i] >> shift) & 0xff]++] = i;
    order.swap(next);
  }
  return order;
}

std::vector<std::uint32_t> morton_vertex_order(const Mesh& mesh) { return order_by_key(morton_keys(mesh)); }

SurfaceGraph make_surface_graph(const Mesh& mesh) { return build_graph(mesh, morton_vertex_order(mesh)); }

SurfaceGraph make_surface_graph(const Mesh& mesh, const SurfaceGraph& numbering) {
  check_numbering(mesh, numbering.vertex_count());
  return build_graph(mesh, numbering.mesh_index);
}

std::pair<SurfaceGraph, SurfaceGraph> make_surface_graphs(const Mesh& mesh, const Mesh& alike) {
  check_numbering(alike, mesh.number_of_vertices());
  const std::vector<std::uint32_t> order = morton_vertex_order(mesh);
  std::pair<SurfaceGraph, SurfaceGraph> graphs;
  tbb::parallel_invoke([&] { graphs.first = build_graph(mesh, order); },
                       [&] { graphs.second = build_graph(alike, order); });
  return graphs;
}

std::vector<double> to_mesh_order(const SurfaceGraph& graph, const std::vector<double>& values) {
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[graph.mesh_index[i]] = values[i];
  return out;
}

bool lists_a_neighbour_twice(const SurfaceGraph& graph) {
  // One pass over the slots: last[w] is the vertex whose row last listed w, plus one.
  std::vector<std::uint32_t> last(graph.vertex_count(), 0);
  for (std::uint32_t v = 0; v < graph.vertex_count(); ++v)
    for (std::uint32_t s = graph.first[v]; s != graph.first[v + 1]; ++s) {
      std::uint32_t& seen_in = last[graph.neighbour[s]];
      if (seen_in == v + 1) return true;
      seen_in = v + 1;
    }
  return false;
}

SlotPositions slot_positions(const SurfaceGraph& graph) {
  SlotPositions out;
  const std::size_t slots = graph.neighbour.size();
  out.x.resize(slots), out.y.resize(slots), out.z.resize(slots);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slots, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      const double* q = graph.position(graph.neighbour[s]);
      out.x[s] = q[0], out.y[s] = q[1], out.z[s] = q[2];
    }
  });
  return out;
}

}  // namespace meshqa
