// SPDX-License-Identifier: GPL-3.0-or-later
// Closest points: on one triangle, and on a CGAL AABB tree of triangles, opening
// the nearer of two boxes first. CGAL 5.5's closest_point() always opens the left
// box first, so it often walks a far subtree before the near one has shrunk the
// search sphere; going nearest first, the sphere is small early and most boxes are
// never opened. The answer is the same closest distance: only boxes no nearer than
// the best point found so far are skipped (a triangle in a box at that distance
// could only tie, and a tie does not replace the best; CGAL's own traversal opens
// those too).
#pragma once

#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace meshqa {

// The point of triangle abc closest to p, into c, and its squared distance: by the
// Voronoi region of p (a corner, an edge or the inside), as in Ericson, "Real-Time
// Collision Detection", 5.1.5. A degenerate triangle lands on its nearest side.
template <class P>
double closest_on_triangle(const P& p, const P& a, const P& b, const P& t, double* c) {
  const double ab[3] = {b.x() - a.x(), b.y() - a.y(), b.z() - a.z()};
  const double ac[3] = {t.x() - a.x(), t.y() - a.y(), t.z() - a.z()};
  const double ap[3] = {p.x() - a.x(), p.y() - a.y(), p.z() - a.z()};
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  auto distance = [&] {
    const double dx = p.x() - c[0], dy = p.y() - c[1], dz = p.z() - c[2];
    return dx * dx + dy * dy + dz * dz;
  };
  auto at = [&](double v, double w) {
    for (int k = 0; k < 3; ++k) c[k] = a[k] + v * ab[k] + w * ac[k];
    return distance();
  };
  // A corner itself, not a + (b − a), which rounding can move off it: a point that
  // is a vertex of the other mesh is then 0 away.
  auto corner = [&](const P& x) {
    c[0] = x.x(), c[1] = x.y(), c[2] = x.z();
    return distance();
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return corner(a);
  const double bp[3] = {p.x() - b.x(), p.y() - b.y(), p.z() - b.z()};
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return corner(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);
  const double tp[3] = {p.x() - t.x(), p.y() - t.y(), p.z() - t.z()};
  const double d5 = dot(ab, tp), d6 = dot(ac, tp);
  if (d6 >= 0 && d5 <= d6) return corner(t);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);  // on bc
  }
  // Inside: straight down onto the plane. Rebuilding the point from barycentric
  // coordinates would add rounding along the plane too, and a point that lies on
  // the triangle (a mesh measured against itself) would be 1e-16 away, not 0.
  const double n[3] = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]};
  const double nn = dot(n, n);
  if (va + vb + vc > 0 && nn > 0) {
    const double height = dot(n, ap);
    const double s = height / nn;
    c[0] = p.x() - s * n[0], c[1] = p.y() - s * n[1], c[2] = p.z() - s * n[2];
    return s * height;
  }
  // Collinear corners that no test above caught: the nearest of the three sides.
  double best = at(0, 0);
  const double on[3][2] = {{std::clamp(d1 / dot(ab, ab), 0.0, 1.0), 0},
                           {0, std::clamp(d2 / dot(ac, ac), 0.0, 1.0)},
                           {1 - std::clamp((d4 - d3) / ((d4 - d3) + (d5 - d6)), 0.0, 1.0),
                            std::clamp((d4 - d3) / ((d4 - d3) + (d5 - d6)), 0.0, 1.0)}};
  double keep[3] = {c[0], c[1], c[2]};
  for (const auto& vw : on) {
    if (!std::isfinite(vw[0]) || !std::isfinite(vw[1])) continue;
    const double d = at(vw[0], vw[1]);
    if (d < best) {
      best = d;
      for (int k = 0; k < 3; ++k) keep[k] = c[k];
    }
  }
  for (int k = 0; k < 3; ++k) c[k] = keep[k];
  return best;
}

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
