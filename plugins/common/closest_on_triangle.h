// SPDX-License-Identifier: GPL-3.0-or-later
// The closest point of one triangle, shared by the search trees of the distance
// metrics.
#pragma once

#include <algorithm>
#include <cmath>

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

}  // namespace meshqa
