// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "closest_on_triangle.h"
#include "closest_point_tree.h"
#include "meshqa/mesh.h"
#include "plain_points.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

using Kernel = ClosestPointTree::Kernel;

// Every triangle tried in turn: the nearest, of exact ties the one placed first.
ClosestPointTree::Closest by_every_triangle(const Mesh& mesh, const ClosestPointTree& tree, const PlainPoint& q) {
  ClosestPointTree::Closest best;
  best.squared = std::numeric_limits<double>::infinity();
  for (std::uint32_t t = 0; t < tree.size(); ++t) {
    const Halfedge h = mesh.halfedge(tree.face(t));
    double c[3];
    const double d = closest_on_triangle(q, plain_point(mesh.point(mesh.target(h))),
                                         plain_point(mesh.point(mesh.target(mesh.next(h)))),
                                         plain_point(mesh.point(mesh.source(h))), c);
    if (d < best.squared) best = {PlainPoint(c[0], c[1], c[2]), t, d};
  }
  return best;
}

bool same_bits(const PlainPoint& a, const PlainPoint& b) {
  for (int k = 0; k < 3; ++k)
    if (std::memcmp(&a[k], &b[k], sizeof(double)) != 0) return false;
  return true;
}

// Points on the surface (the vertices, where the distance is 0 and a box that
// lost a rounding's worth would miss its triangles), near it (each vertex moved a
// little), well inside or outside it, and far away.
std::vector<PlainPoint> queries_around(const Mesh& mesh, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> step(0.0, 1.0);
  std::vector<PlainPoint> out;
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    out.emplace_back(p.x(), p.y(), p.z());
    const double scale = out.size() % 3 == 0 ? 0.001 : (out.size() % 3 == 1 ? 0.05 : 0.5);
    out.emplace_back(p.x() + scale * step(random), p.y() + scale * step(random), p.z() + scale * step(random));
  }
  out.emplace_back(100, -50, 20);
  out.emplace_back(0, 0, 0);
  return out;
}

void expect_as_every_triangle(const Mesh& mesh, const std::vector<PlainPoint>& queries) {
  for (Kernel kernel : {Kernel::Widest, Kernel::Scalar}) {
    const ClosestPointTree tree(mesh, kernel);
    ASSERT_EQ(tree.size(), mesh.number_of_faces());
    std::uint32_t previous = ClosestPointTree::kNone;
    std::mt19937 random(7);
    for (const PlainPoint& q : queries) {
      const ClosestPointTree::Closest expected = by_every_triangle(mesh, tree, q);
      // No hint, the previous answer (a nearby triangle), and a triangle anywhere.
      const std::uint32_t anywhere = static_cast<std::uint32_t>(random() % tree.size());
      for (std::uint32_t hint : {ClosestPointTree::kNone, previous, anywhere}) {
        const ClosestPointTree::Closest got = tree.closest(q, hint);
        ASSERT_EQ(got.triangle, expected.triangle) << q << " hint " << hint;
        ASSERT_EQ(got.squared, expected.squared) << q;
        ASSERT_TRUE(same_bits(got.point, expected.point)) << q;
      }
      previous = expected.triangle;
    }
  }
}

TEST(ClosestPointTree, FindsWhatTryingEveryTriangleFinds) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  expect_as_every_triangle(bunny, queries_around(bunny, 1));
  const Mesh ball = test::sphere(3);
  expect_as_every_triangle(ball, queries_around(ball, 2));
}

// The boxes are floats measured from the tree's origin: far from the coordinate
// origin, with small triangles, they must still hold their triangles.
TEST(ClosestPointTree, FarFromTheOriginWithSmallTriangles) {
  Mesh mesh = test::sphere(3, 0.01);
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    mesh.point(v) = Point(p.x() + 6.4e6, p.y() - 3.1e5, p.z() + 1234.5678);
  }
  expect_as_every_triangle(mesh, queries_around(mesh, 3));
}

// Above a grid vertex, the six triangles around it are exactly as near (the corner
// itself): the one placed first comes back, whichever the search starts from.
TEST(ClosestPointTree, ExactTiesGoToTheTrianglePlacedFirst) {
  const Mesh flat = test::grid(8);
  const ClosestPointTree tree(flat);
  for (Vertex v : flat.vertices()) {
    if (flat.is_border(v)) continue;
    const PlainPoint q(flat.point(v).x(), flat.point(v).y(), 0.25);
    std::uint32_t first = ClosestPointTree::kNone;
    for (std::uint32_t t = 0; t < tree.size(); ++t)
      for (Vertex c : flat.vertices_around_face(flat.halfedge(tree.face(t))))
        if (c == v && first == ClosestPointTree::kNone) first = t;
    for (std::uint32_t hint = 0; hint < tree.size(); ++hint) {
      const ClosestPointTree::Closest got = tree.closest(q, hint);
      ASSERT_EQ(got.triangle, first) << "hint " << hint;
      ASSERT_EQ(got.squared, 0.0625);
    }
  }
}

TEST(ClosestPointTree, AnEmptyMeshHasNoClosestPoint) {
  const ClosestPointTree tree{Mesh()};
  EXPECT_EQ(tree.size(), 0u);
  EXPECT_EQ(tree.closest(PlainPoint(1, 2, 3)).triangle, ClosestPointTree::kNone);
}

}  // namespace
}  // namespace meshqa
