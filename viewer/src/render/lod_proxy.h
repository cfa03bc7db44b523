// SPDX-License-Identifier: GPL-3.0-or-later
// Level of detail for large meshes: a vertex-clustering decimation (Rossignac and
// Borrel, "Multi-resolution 3D approximations for rendering complex scenes", 1993).
// Linear in the mesh size and robust on any triangle soup, which matters more for a
// motion stand-in than the quality an edge-collapse simplifier would give.
#pragma once

#include <cstddef>
#include <memory>

#include "render/render_data.h"

namespace meshqa::viewer {

// A proxy of about target_triangles triangles (within a factor of ~1.5): vertices
// are merged per cell of a uniform grid whose resolution is searched for; each
// cluster is placed at its members' mean, with their mean normal, and shows the
// scalar of the member closest to that mean. Triangles that collapse are dropped,
// and duplicates kept once.
std::shared_ptr<RenderData> make_proxy(const RenderData& full, std::size_t target_triangles);

}  // namespace meshqa::viewer
