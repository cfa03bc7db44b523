// SPDX-License-Identifier: GPL-3.0-or-later
// Closest points on a CGAL AABB tree of triangles, opening the nearer of two boxes
// first. CGAL 5.5's closest_point() always opens the left box first, so it often
// walks a far subtree before the near one has shrunk the search sphere; going
// nearest first, the sphere is small early and most boxes are never opened. The
// answer is the same closest distance: only boxes no nearer than the best point
// found so far are skipped (a triangle in a box at that distance could only tie,
// and a tie does not replace the best; CGAL's own traversal opens those too).
#pragma once

#include <CGAL/AABB_tree.h>

#include <limits>
#include <utility>

#include "closest_on_triangle.h"

namespace meshqa {

template <class Tree>
class NearestFirstProjection {
 public:
  using Traits = typename Tree::AABB_traits;
  using Point = typename Tree::Point;
  using Primitive = typename Tree::Primitive;
  using Result = typename Tree::Point_and_primitive_id;
  using Priority = double;  // minus the squared distance to a box: nearer is higher

  NearestFirstProjection(const Point& query, const Result& hint, const Traits& traits)
      : closest_(hint), squared_(squared_distance(query, hint.first)), traits_(traits) {}
  // Without a hint: the first box opened on the way down is the nearest one, so a
  // close candidate comes at once.
  explicit NearestFirstProjection(const Traits& traits)
      : closest_(Point(0, 0, 0), typename Primitive::Id()),
        squared_(std::numeric_limits<double>::infinity()),
        traits_(traits) {}

  bool go_further() const { return true; }

  void intersection(const Point& query, const Primitive& primitive) {
    const auto& triangle = CGAL::internal::Primitive_helper<Traits>::get_datum(primitive, traits_);
    double c[3];
    const double d = closest_on_triangle(query, triangle[0], triangle[1], triangle[2], c);
    if (d < squared_) {
      squared_ = d;
      closest_ = Result(Point(c[0], c[1], c[2]), primitive.id());
    }
  }

  // Only CGAL's debug checks call this one.
  template <class Node>
  bool do_intersect(const Point& query, const Node& node) const {
    return box_distance(query, node.bbox()) <= squared_;
  }

  template <class Node>
  std::pair<bool, Priority> do_intersect_with_priority(const Point& query, const Node& node) const {
    const double d = box_distance(query, node.bbox());
    return {d < squared_, -d};
  }

  const Result& result() const { return closest_; }

 private:
  static double squared_distance(const Point& a, const Point& b) {
    const double dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
    return dx * dx + dy * dy + dz * dz;
  }

  static double box_distance(const Point& p, const CGAL::Bbox_3& box) {
    double d = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double v = p[axis];
      const double below = box.min(axis) - v, above = v - box.max(axis);
      const double out = below > 0 ? below : above > 0 ? above : 0.0;
      d += out * out;
    }
    return d;
  }

  Result closest_;
  double squared_;
  const Traits& traits_;
};

// The closest point of the tree's primitives to `query`, and its primitive. The
// search starts from `hint`, any point of a primitive with that primitive: the
// nearer it is, the fewer boxes are opened; the answer does not depend on it.
template <class Tree>
typename Tree::Point_and_primitive_id closest_point_nearest_first(const Tree& tree, const typename Tree::Point& query,
                                                                  const typename Tree::Point_and_primitive_id& hint) {
  NearestFirstProjection<Tree> projection(query, hint, tree.traits());
  tree.traversal_with_priority(query, projection);
  return projection.result();
}

// The same without a hint; the tree needs no k-d tree of reference points.
template <class Tree>
typename Tree::Point_and_primitive_id closest_point_nearest_first(const Tree& tree, const typename Tree::Point& query) {
  NearestFirstProjection<Tree> projection(tree.traits());
  tree.traversal_with_priority(query, projection);
  return projection.result();
}

}  // namespace meshqa
