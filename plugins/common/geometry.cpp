// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "meshqa/error.h"
#include "meshqa/mesh.h"

namespace meshqa {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 difference(const Point& a, const Point& b) { return {a.x() - b.x(), a.y() - b.y(), a.z() - b.z()}; }

Vec3 face_normal(const Mesh& mesh, Face f) {
  Vec3 n{0, 0, 0};
  const Halfedge h0 = mesh.halfedge(f);
  if (mesh.degree(f) == 3) {
    const Point& p = mesh.point(mesh.target(h0));
    const Point& q = mesh.point(mesh.target(mesh.next(h0)));
    const Point& r = mesh.point(mesh.target(mesh.next(mesh.next(h0))));
    n = cross(difference(q, p), difference(r, p));
  } else {
    for (Halfedge h : mesh.halfedges_around_face(h0)) {
      const Point& a = mesh.point(mesh.source(h));
      const Point& b = mesh.point(mesh.target(h));
      n[0] += (a.y() - b.y()) * (a.z() + b.z());
      n[1] += (a.z() - b.z()) * (a.x() + b.x());
      n[2] += (a.x() - b.x()) * (a.y() + b.y());
    }
  }
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0) || !std::isfinite(length)) return {0, 0, 0};
  return {n[0] / length, n[1] / length, n[2] / length};
}

}  // namespace

const Mesh& compacted(const Mesh& mesh, std::optional<Mesh>& storage) {
  if (!mesh.has_garbage()) return mesh;
  storage.emplace(mesh);
  storage->collect_garbage();
  return *storage;
}

Mesh compacted_copy(const Mesh& mesh) {
  Mesh copy = mesh;
  if (copy.has_garbage()) copy.collect_garbage();
  return copy;
}

std::vector<std::uint32_t> dense_vertex_index(const Mesh& mesh) {
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  std::uint32_t next = 0;
  for (Vertex v : mesh.vertices()) index[v.idx()] = next++;
  return index;
}

void check_32bit_indices(const Mesh& mesh) {
  constexpr auto limit = static_cast<std::size_t>(std::numeric_limits<std::uint32_t>::max() - 1);
  if (mesh.number_of_vertices() > limit || mesh.number_of_halfedges() > limit)
    throw PreconditionError("the mesh is too large for 32-bit vertex indices (" +
                            std::to_string(mesh.number_of_vertices()) + " vertices)");
}

OneRing one_ring(const Mesh& mesh) {
  check_32bit_indices(mesh);
  const std::vector<std::uint32_t> dense = dense_vertex_index(mesh);
  OneRing ring;
  ring.offsets.reserve(mesh.number_of_vertices() + 1);
  ring.offsets.push_back(0);
  ring.neighbours.reserve(mesh.number_of_halfedges());
  ring.edges.reserve(mesh.number_of_halfedges());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> slots;
  for (Vertex v : mesh.vertices()) {
    slots.clear();
    if (!mesh.is_isolated(v))
      for (Halfedge h : mesh.halfedges_around_target(mesh.halfedge(v)))
        slots.emplace_back(dense[mesh.source(h).idx()], static_cast<std::uint32_t>(mesh.edge(h).idx()));
    std::sort(slots.begin(), slots.end());
    for (const auto& [neighbour, edge] : slots) {
      ring.neighbours.push_back(neighbour);
      ring.edges.push_back(edge);
    }
    ring.offsets.push_back(static_cast<std::uint32_t>(ring.neighbours.size()));
  }
  return ring;
}

std::vector<Vec3> face_normals(const Mesh& mesh) {
  std::vector<Vec3> normals(mesh.number_of_faces() + mesh.number_of_removed_faces(), Vec3{0, 0, 0});
  for (Face f : mesh.faces()) normals[f.idx()] = face_normal(mesh, f);
  return normals;
}

}  // namespace meshqa
