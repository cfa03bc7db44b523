// SPDX-License-Identifier: GPL-3.0-or-later
// The closest point of a triangle surface to query points, through a hierarchy of
// boxes up to eight to a node. The faces are sorted along the Morton curve of their
// centroids and split where their codes' leading bits part (the cells of an
// octree, as in Karras's linear BVH), so that building it is a sort and one pass,
// where CGAL's AABB tree sorts its primitives at every level. A visit measures all
// of a node's children's boxes at once (AVX-512 where the processor has it) and
// goes on nearest first.
//
// The answer does not depend on the search's start or order: it is the triangle
// nearest by closest_on_triangle (closest_on_triangle.h), and of exactly tied
// triangles the one sorted first, so that every thread count and hint give the
// same point.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "meshqa/mesh.h"
#include "plain_points.h"

namespace meshqa {

class ClosestPointTree {
 public:
  // Which code measures the boxes: eight at a time in AVX-512 lanes where the
  // processor has them, or one at a time. Both give the same answers.
  enum class Kernel { Widest, Scalar };

  static constexpr std::uint32_t kNone = UINT32_MAX;
  struct Closest {
    PlainPoint point;
    std::uint32_t triangle = kNone;  // its place in the tree (see face()); kNone for an empty tree
    double squared = 0;              // squared distance from the query
  };

  // Every face of `mesh`, a triangle mesh, with the corners of CGAL's face-graph
  // primitive (the face halfedge's target, the next one's target, its source).
  // \throw PreconditionError for more faces than 32-bit indices address.
  explicit ClosestPointTree(const Mesh& mesh, Kernel kernel = Kernel::Widest);

  // The closest point to `query`. With a hint (a triangle's place, such as the
  // answer for a nearby query), the search starts from that triangle: the nearer it
  // is, the fewer boxes are opened.
  Closest closest(const PlainPoint& query, std::uint32_t hint = kNone) const;

  Face face(std::uint32_t triangle) const { return faces_[triangle]; }
  std::size_t size() const { return triangles_.size(); }

 private:
  static constexpr int kWidth = 8;
  // Up to eight children's boxes as coordinate arrays, and what each child is. The
  // boxes are floats (half the memory, which the search waits on), measured from
  // the tree's origin and rounded outwards, with a margin for the rounding of the
  // query's offset from the origin: a box may only grow, never miss its triangles.
  struct alignas(64) Node {
    Node() {}  // left unwritten: the build writes every field, once
    float lo[3][kWidth];
    float hi[3][kWidth];
    std::uint32_t child[kWidth];  // a node, or a triangle's place
    std::uint8_t valid;           // bit k: child k exists
    std::uint8_t triangle;        // bit k: child k is a triangle
  };
  using Triangle = std::array<std::uint32_t, 3>;  // corners, indices into points_
  struct Box;
  struct Builder;
  struct ScalarBoxes;  // the two ways of measuring a node's boxes
  struct LaneBoxes;

  template <class Measure>
  Closest search(const PlainPoint& query, std::uint32_t hint, const Measure& measure) const;
  Closest search_in_lanes(const PlainPoint& query, std::uint32_t hint) const;

  std::vector<Face> faces_;          // by place: along the Morton curve of their centroids
  std::vector<Triangle> triangles_;  // by place (12 bytes a triangle, not 72 with its points)
  std::vector<PlainPoint> points_;   // by vertex index
  std::vector<Node> nodes_;          // the root first
  double origin_[3] = {0, 0, 0};     // what the boxes are measured from
  bool lanes_ = false;
};

}  // namespace meshqa
