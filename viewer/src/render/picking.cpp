// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/picking.h"

#include <QPainter>
#include <cmath>
#include <limits>

namespace meshqa::viewer {
namespace {

QVector3D position(const RenderData& data, std::uint32_t v) {
  const float* p = &data.positions[3 * static_cast<std::size_t>(v)];
  return {p[0], p[1], p[2]};
}

// Möller–Trumbore: the ray parameter where origin + t * direction meets the
// triangle, or a negative number when it does not.
float intersect(const QVector3D& origin, const QVector3D& direction, const QVector3D& a, const QVector3D& b,
                const QVector3D& c) {
  const QVector3D e1 = b - a, e2 = c - a;
  const QVector3D p = QVector3D::crossProduct(direction, e2);
  const float det = QVector3D::dotProduct(e1, p);
  if (std::abs(det) < 1e-20f) return -1;
  const float inv = 1.0f / det;
  const QVector3D s = origin - a;
  const float u = QVector3D::dotProduct(s, p) * inv;
  if (u < 0 || u > 1) return -1;
  const QVector3D q = QVector3D::crossProduct(s, e1);
  const float w = QVector3D::dotProduct(direction, q) * inv;
  if (w < 0 || u + w > 1) return -1;
  return QVector3D::dotProduct(e2, q) * inv;
}

}  // namespace

std::optional<PickHit> pick_vertex(const RenderData& data, const QMatrix4x4& mvp, const QPointF& ndc) {
  bool invertible = false;
  const QMatrix4x4 inverse = mvp.inverted(&invertible);
  if (!invertible || data.triangles.empty()) return std::nullopt;
  const auto x = static_cast<float>(ndc.x()), y = static_cast<float>(ndc.y());
  const QVector3D front = inverse.map(QVector3D(x, y, -1));
  const QVector3D back = inverse.map(QVector3D(x, y, 1));
  const QVector3D direction = back - front;
  float best = std::numeric_limits<float>::infinity();
  std::size_t best_triangle = 0;
  for (std::size_t t = 0; t + 2 < data.triangles.size(); t += 3) {
    const float hit = intersect(front, direction, position(data, data.triangles[t]),
                                position(data, data.triangles[t + 1]), position(data, data.triangles[t + 2]));
    if (hit >= 0 && hit <= 1 && hit < best) {
      best = hit;
      best_triangle = t;
    }
  }
  if (!std::isfinite(best)) return std::nullopt;
  PickHit pick;
  pick.point = front + best * direction;
  float nearest = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < 3; ++k) {
    const std::uint32_t v = data.triangles[best_triangle + k];
    const float d = (position(data, v) - pick.point).lengthSquared();
    if (d < nearest) {
      nearest = d;
      pick.vertex = v;
    }
  }
  return pick;
}

std::uint32_t corresponding_vertex(const RenderData& from, std::uint32_t v, const RenderData& to) {
  if (from.vertex_count() == to.vertex_count() || to.vertex_count() == 0) return v;
  const QVector3D p = position(from, v);
  std::uint32_t nearest = 0;
  float best = std::numeric_limits<float>::infinity();
  for (std::uint32_t w = 0; w < to.vertex_count(); ++w) {
    const float d = (position(to, w) - p).lengthSquared();
    if (d < best) {
      best = d;
      nearest = w;
    }
  }
  return nearest;
}

void draw_pick_marker(QPainter& painter, const QPointF& at, int vertex) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(Qt::white, 4));
  painter.drawEllipse(at, 7, 7);
  painter.setPen(QPen(QColor(220, 30, 60), 2));
  painter.drawEllipse(at, 7, 7);
  painter.drawLine(at + QPointF(-12, 0), at + QPointF(-8, 0));
  painter.drawLine(at + QPointF(8, 0), at + QPointF(12, 0));
  painter.drawLine(at + QPointF(0, -12), at + QPointF(0, -8));
  painter.drawLine(at + QPointF(0, 8), at + QPointF(0, 12));
  const QString label = QStringLiteral("#%1").arg(vertex);
  const QRectF box(at + QPointF(12, -22), QSizeF(painter.fontMetrics().horizontalAdvance(label) + 8, 16));
  painter.fillRect(box, QColor(255, 255, 255, 210));
  painter.setPen(QColor(20, 20, 28));
  painter.drawText(box, Qt::AlignCenter, label);
  painter.restore();
}

}  // namespace meshqa::viewer
