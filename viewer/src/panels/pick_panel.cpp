// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels/pick_panel.h"

#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>
#include <cmath>

#include "render/legend.h"
#include "render/picking.h"

namespace meshqa::viewer {
namespace {

QString point_text(const RenderData& data, std::uint32_t v) {
  const float* p = &data.positions[3 * static_cast<std::size_t>(v)];
  return QStringLiteral("(%1, %2, %3)").arg(p[0], 0, 'g', 6).arg(p[1], 0, 'g', 6).arg(p[2], 0, 'g', 6);
}

double distance(const RenderData& a, std::uint32_t va, const RenderData& b, std::uint32_t vb) {
  const float* p = &a.positions[3 * static_cast<std::size_t>(va)];
  const float* q = &b.positions[3 * static_cast<std::size_t>(vb)];
  return std::sqrt(double(p[0] - q[0]) * (p[0] - q[0]) + double(p[1] - q[1]) * (p[1] - q[1]) +
                   double(p[2] - q[2]) * (p[2] - q[2]));
}

constexpr const char* kHint = "Click a vertex in any pane to read its values here; Esc or a second click clears it.";

}  // namespace

QStringList pick_readout(const CompareView::Pick& pick, const RenderData* reference, const RenderData* distorted,
                         const MetricResults& results) {
  if (pick.vertex < 0 || !pick.on) return {QString::fromLatin1(kHint)};
  const auto v = static_cast<std::uint32_t>(pick.vertex);
  auto on = [&](const RenderData* mesh) -> std::optional<std::uint32_t> {
    if (!mesh || mesh->vertex_count() == 0) return std::nullopt;
    return corresponding_vertex(*pick.on, v, *mesh);
  };
  const auto ref = on(reference), dist = on(distorted);
  QStringList lines{QStringLiteral("Picked vertex %1").arg(v)};
  if (ref) lines << QStringLiteral("Reference: vertex %1 at %2").arg(*ref).arg(point_text(*reference, *ref));
  if (dist) {
    QString line = QStringLiteral("Distorted: vertex %1 at %2").arg(*dist).arg(point_text(*distorted, *dist));
    if (ref)
      line += QStringLiteral(", %1 mesh units from the reference's")
                  .arg(short_number(distance(*reference, *ref, *distorted, *dist)));
    lines << line;
  }
  for (const auto& [info, result] : results)
    for (const VertexMap& map : result->maps) {
      const auto at = map.domain == MapDomain::Reference ? ref : dist;
      if (!at || *at >= map.values.size()) continue;
      lines << QStringLiteral("%1 · %2 (on the %3 mesh): %4%5")
                   .arg(QString::fromStdString(info->name), QString::fromStdString(map.name),
                        QString::fromLatin1(domain_name(map.domain)), short_number(map.values[*at]),
                        map.unit.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(map.unit));
    }
  return lines;
}

PickPanel::PickPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 4);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  label_ = new QLabel(QString::fromLatin1(kHint), scroll);
  label_->setObjectName(QStringLiteral("pickReadout"));
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  scroll->setWidget(label_);
  layout->addWidget(scroll, 1);
}

void PickPanel::show_pick(const CompareView::Pick& pick, const RenderData* reference, const RenderData* distorted,
                          const MetricResults& results) {
  const QStringList lines = pick_readout(pick, reference, distorted, results);
  label_->setText(lines.join(QLatin1Char('\n')));
}

QString PickPanel::text() const { return label_->text(); }

}  // namespace meshqa::viewer
