// SPDX-License-Identifier: GPL-3.0-or-later
#include "unit_scale.h"

#include <algorithm>
#include <cmath>

#include "meshqa/result.h"

namespace meshqa {
namespace {

constexpr double kLargest = 1e40;
constexpr double kSmallest = 1e-40;

// Halves first, so that a box from -1e308 to 1e308 does not overflow.
struct Frame {
  Point centre;
  double half_side = 0;
};

Frame frame_of(const Mesh& mesh) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  double hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Vertex v : mesh.vertices())
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], mesh.point(v)[a]);
      hi[a] = std::max(hi[a], mesh.point(v)[a]);
    }
  Frame f;
  if (mesh.is_empty()) return f;
  double c[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = lo[a] / 2 + hi[a] / 2;
    f.half_side = std::max(f.half_side, hi[a] / 2 - lo[a] / 2);
  }
  f.centre = Point(c[0], c[1], c[2]);
  return f;
}

Mesh moved(const Mesh& mesh, const Frame& f) {
  Mesh copy = mesh;
  for (const Vertex v : copy.vertices()) {
    const Point& p = copy.point(v);
    copy.point(v) = Point((p.x() - f.centre.x()) / f.half_side, (p.y() - f.centre.y()) / f.half_side,
                          (p.z() - f.centre.z()) / f.half_side);
  }
  return copy;
}

}  // namespace

UnitScale::UnitScale(const Mesh& reference, const Mesh& distorted)
    : original_reference_(&reference), original_distorted_(&distorted) {
  const Frame f = frame_of(reference);
  if (!(f.half_side > 0) || !std::isfinite(f.half_side) || (f.half_side >= kSmallest && f.half_side <= kLargest))
    return;
  factor_ = f.half_side;
  reference_ = moved(reference, f);
  distorted_ = &distorted == &reference ? *reference_ : moved(distorted, f);
}

void UnitScale::note(MetricResult& result) const {
  if (!rescaled()) return;
  result.notes.push_back("computed on copies of the meshes scaled by 1/" + format_number(factor_) +
                         " about the reference's centre: at this size lengths squared leave the range of doubles");
}

void UnitScale::restore_lengths(MetricResult& result) const {
  if (!rescaled()) return;
  for (Scalar& s : result.scalars)
    if (s.unit == "mesh units") s.value *= factor_;
  for (VertexMap& m : result.maps)
    if (m.unit == "mesh units")
      for (double& v : m.values) v *= factor_;
  note(result);
}

}  // namespace meshqa
