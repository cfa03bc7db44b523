// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes the viewer's tests build in memory.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/render_data.h"

namespace meshqa::viewer::test {

constexpr double kShapesPi = 3.14159265358979323846;

// A closed UV sphere with rings × segments quads split in two.
inline std::shared_ptr<RenderData> sphere(int rings, int segments) {
  std::vector<float> p;
  std::vector<std::uint32_t> t;
  p.insert(p.end(), {0, 0, 1});
  for (int r = 1; r < rings; ++r) {
    const double theta = kShapesPi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * kShapesPi * s / segments;
      p.insert(p.end(), {static_cast<float>(std::sin(theta) * std::cos(phi)),
                         static_cast<float>(std::sin(theta) * std::sin(phi)), static_cast<float>(std::cos(theta))});
    }
  }
  p.insert(p.end(), {0, 0, -1});
  auto ring = [segments](int r, int s) { return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments)); };
  const auto south = static_cast<std::uint32_t>(p.size() / 3 - 1);
  for (int s = 0; s < segments; ++s) {
    t.insert(t.end(), {0, ring(1, s), ring(1, s + 1)});
    t.insert(t.end(), {south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  }
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      t.insert(t.end(), {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      t.insert(t.end(), {ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  return render_data_from_arrays(std::move(p), std::move(t));
}

}  // namespace meshqa::viewer::test
