// SPDX-License-Identifier: GPL-3.0-or-later
// A mesh's arrays for the renderer, with the decimated levels drawn while the
// camera moves. Built once per version, on a worker thread.
#pragma once

#include <cstddef>
#include <memory>

#include "meshqa/mesh_fwd.h"
#include "render/render_data.h"

namespace meshqa::viewer {

// Meshes with more triangles than this get a proxy of about kProxyTriangles, and
// that one a proxy of a third of its size. llvmpipe draws ~4.6 M triangles/s on an
// idle core and about half that when the other core is busy, and a frame costs
// ~15 ms more at 800 × 600 whatever is drawn (composition, the swap): 50k
// triangles keep one pane above 20 fps even then, the coarse level three panes.
constexpr std::size_t kProxyThreshold = 100000;
constexpr std::size_t kProxyTriangles = 50000;

// Arrays of a mesh, with its proxy when it has more than proxy_threshold
// triangles. Vertex j of the arrays is the j-th vertex of mesh.vertices(), the
// order of MetricResult maps.
std::shared_ptr<const RenderData> make_render_data(const Mesh& mesh, std::size_t proxy_threshold = kProxyThreshold,
                                                   std::size_t proxy_triangles = kProxyTriangles);

}  // namespace meshqa::viewer
