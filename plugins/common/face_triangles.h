// SPDX-License-Identifier: GPL-3.0-or-later
// A CGAL AABB-tree primitive that holds a face and its triangle, reference point
// included, and the primitives of a list of faces made in parallel. CGAL's
// AABB_face_graph_triangle_primitive caches the triangle but reads its reference
// point from the mesh, through the face's halfedge, at every comparison of the
// tree's build: that made the build of a search tree twice as long. The triangle's
// corners and reference point are those of CGAL's primitive (the face halfedge's
// target, the next one's target, its source), so a tree built from these is the same
// tree and answers the same.
#pragma once

#include <CGAL/Simple_cartesian.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <vector>

#include "meshqa/mesh.h"
#include "plain_points.h"

namespace meshqa {

class FaceTriangle {
 public:
  using Id = Face;
  using Point = PlainPoint;
  using Datum = PlainKernel::Triangle_3;
  using Datum_reference = const Datum&;
  using Point_reference = const Point&;

  FaceTriangle() = default;
  FaceTriangle(Face face, const Datum& triangle) : face_(face), triangle_(triangle) {}

  Datum_reference datum() const { return triangle_; }
  Id id() const { return face_; }
  Point_reference reference_point() const { return triangle_.vertex(0); }

 private:
  Face face_;
  Datum triangle_;
};

// The primitives of `faces` (triangles of `mesh`), in that order.
inline std::vector<FaceTriangle> face_triangles(const Mesh& mesh, const std::vector<Face>& faces) {
  std::vector<FaceTriangle> out(faces.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, faces.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const Halfedge h = mesh.halfedge(faces[i]);
          out[i] = FaceTriangle(
              faces[i], {plain_point(mesh.point(mesh.target(h))), plain_point(mesh.point(mesh.target(mesh.next(h)))),
                         plain_point(mesh.point(mesh.source(h)))});
        }
      });
  return out;
}

}  // namespace meshqa
