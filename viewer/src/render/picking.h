// SPDX-License-Identifier: GPL-3.0-or-later
// Picking on the CPU: the ray under a pixel against every triangle of the full
// mesh (not a proxy), so what is picked does not depend on the GPU, multisampling
// or a depth read-back, and a test can pick without a window. Also the mark a
// picked vertex gets in each pane.
#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QVector3D>
#include <cstdint>
#include <optional>

#include "render/render_data.h"

class QPainter;

namespace meshqa::viewer {

struct PickHit {
  std::uint32_t vertex = 0;  // of the hit triangle, the one nearest to the hit point
  QVector3D point;           // where the ray first meets the mesh
};

// mvp maps mesh coordinates to normalised device coordinates; ndc is the pixel in
// them (x right, y up, both in [-1, 1]). Nothing when the ray misses the mesh.
std::optional<PickHit> pick_vertex(const RenderData& data, const QMatrix4x4& mvp, const QPointF& ndc);

// Vertex v of `from` in `to`: the same index when the two have as many vertices
// (versions of one mesh correspond vertex for vertex), else the vertex of `to`
// nearest to v's position.
std::uint32_t corresponding_vertex(const RenderData& from, std::uint32_t v, const RenderData& to);

// The mark of a picked vertex at a point of the pane: a ring, ticks, its index.
void draw_pick_marker(QPainter& painter, const QPointF& at, int vertex);

}  // namespace meshqa::viewer
