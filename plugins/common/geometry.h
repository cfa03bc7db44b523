// SPDX-License-Identifier: GPL-3.0-or-later
// Geometry that several plugins read from a mesh, computed in one place: dense
// indices, the 1-ring adjacency in compressed rows and the unit face normals.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "meshqa/mesh_fwd.h"

namespace meshqa {

using Vec3 = std::array<double, 3>;

// The mesh itself when it has no removed elements, else a compacted copy kept in
// `storage`: the algorithms index vertices and faces 0..n-1.
const Mesh& compacted(const Mesh& mesh, std::optional<Mesh>& storage);
// A copy to modify, without removed elements.
Mesh compacted_copy(const Mesh& mesh);

// Dense index (0..n-1, in the order of mesh.vertices()) of every vertex handle;
// indexed by handle.idx(). Identity on a mesh without removed elements.
std::vector<std::uint32_t> dense_vertex_index(const Mesh& mesh);

// \throw PreconditionError when the mesh has more vertices or halfedges than 32-bit
// indices can address.
void check_32bit_indices(const Mesh& mesh);

// The 1-ring of every vertex, in dense vertex order, each ring's neighbours by
// increasing dense index (so that sums over a ring do not depend on how the faces
// were listed). Isolated vertices have none.
struct OneRing {
  std::vector<std::uint32_t> offsets;     // ring of vertex i: [offsets[i], offsets[i + 1])
  std::vector<std::uint32_t> neighbours;  // dense indices
  std::vector<std::uint32_t> edges;       // the edge (its handle index) to each neighbour
  std::size_t vertex_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t degree(std::size_t v) const { return offsets[v + 1] - offsets[v]; }
};

// \throw PreconditionError as check_32bit_indices.
OneRing one_ring(const Mesh& mesh);

// Unit normal of every face, indexed by face handle index: for a triangle the cross
// product of the two edges leaving its first corner (MEPP2's choice), for a larger
// polygon Newell's sum. A face of zero or non-finite area gets the zero vector, so
// that it adds nothing where normals are summed or compared (and never NaN).
std::vector<Vec3> face_normals(const Mesh& mesh);

inline bool has_normal(const Vec3& n) { return n[0] != 0 || n[1] != 0 || n[2] != 0; }

}  // namespace meshqa
