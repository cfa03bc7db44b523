// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh's points read in plain double arithmetic (CGAL::Simple_cartesian), for
// the search trees of the metrics that measure distances to a surface. The mesh's
// own kernel decides predicates exactly, which a metric may not want: it is slow
// where its interval filter fails (ties, extreme coordinates), and it may break
// ties differently from a reference implementation that uses doubles.
#pragma once

#include <CGAL/Simple_cartesian.h>

#include <boost/property_map/property_map.hpp>

#include "meshqa/mesh.h"

namespace meshqa {

using PlainKernel = CGAL::Simple_cartesian<double>;
using PlainPoint = PlainKernel::Point_3;

inline PlainPoint plain_point(const Point& p) { return PlainPoint(p.x(), p.y(), p.z()); }

// A readable property map from a vertex to its plain point (for CGAL's AABB
// primitives and the like).
struct PlainPointMap {
  using key_type = Vertex;
  using value_type = PlainPoint;
  using reference = PlainPoint;
  using category = boost::readable_property_map_tag;
  const Mesh* mesh = nullptr;
  friend PlainPoint get(const PlainPointMap& map, Vertex v) { return plain_point(map.mesh->point(v)); }
};

}  // namespace meshqa
