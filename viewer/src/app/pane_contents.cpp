// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/pane_contents.h"

#include <QObject>

#include "meshqa/registry.h"
#include "panels/metric_panel.h"

namespace meshqa::viewer {

PaneContents::PaneContents(const Document& document, const MetricPanel& metrics, const PluginRegistry& registry)
    : document_(document), metrics_(metrics), registry_(registry) {}

void PaneContents::select(const QString& metric_id, const QString& map_name) {
  metric_ = metric_id;
  map_ = map_name;
}

std::shared_ptr<const ScalarField> PaneContents::selected_field() { return field_for(metric_, map_); }

std::shared_ptr<const ScalarField> PaneContents::field_for(const QString& metric_id, const QString& map_name) {
  if (metric_id.isEmpty() || map_name.isEmpty()) return nullptr;
  const MetricResult* result = metrics_.result(metric_id.toStdString());
  if (!result) return nullptr;
  const VertexMap* map = result->find_map(map_name.toStdString());
  if (!map) return nullptr;
  const ComparedPair& pair = metrics_.pair();
  const QString key =
      QStringLiteral("%1:%2/%3/%4").arg(pair.reference_serial).arg(pair.distorted_serial).arg(metric_id, map_name);
  auto it = fields_.find(key);
  if (it != fields_.end() && it->second->values.size() == map->values.size()) return it->second;
  const auto metric = registry_.find_metric(metric_id.toStdString());
  auto field = make_field(*map, metric ? QString::fromStdString(metric->info().name) : metric_id, metric_id);
  fields_[key] = field;
  return field;
}

// The selected map if it lies on that mesh, else the metric's first map there.
std::shared_ptr<const ScalarField> PaneContents::field_on(MapDomain domain) {
  const MetricResult* result = metrics_.result(metric_.toStdString());
  if (!result) return nullptr;
  if (const VertexMap* m = result->find_map(map_.toStdString()); m && m->domain == domain)
    return field_for(metric_, map_);
  for (const VertexMap& m : result->maps)
    if (m.domain == domain) return field_for(metric_, QString::fromStdString(m.name));
  return nullptr;
}

std::array<PaneContent, 3> PaneContents::build(const Version* preview, bool single_layout) {
  const Version* ref = document_.resolve(Role::Reference);
  // The metric panel describes the preview while one is shown, so its maps go on it.
  const Version* dist = preview ? preview : document_.resolve(Role::Distorted);
  const auto selected = selected_field();

  PaneContent r;
  if (ref) {
    r.geometry = ref->render;
    r.caption = QObject::tr("Reference · %1").arg(document_.describe(Role::Reference));
    r.material = kReferenceMaterial;
    if (colour_all_) r.field = field_on(MapDomain::Reference);
  }
  PaneContent d;
  if (dist) {
    d.geometry = dist->render;
    d.caption = preview ? QObject::tr("Distorted · preview: %1").arg(preview->label)
                        : QObject::tr("Distorted · %1").arg(document_.describe(Role::Distorted));
    d.material = kDistortedMaterial;
    if (colour_all_ || single_layout) d.field = field_on(MapDomain::Distorted);
  }
  PaneContent m;
  m.material = kDistortedMaterial;
  if (selected) {
    const Version* on = selected->domain == MapDomain::Reference ? ref : dist;
    if (on) m.geometry = on->render;
    m.field = selected;
    m.caption = QObject::tr("Map · %1 · %2 on the %3 mesh")
                    .arg(selected->metric, selected->name,
                         selected->domain == MapDomain::Reference ? QObject::tr("reference")
                         : preview                                ? QObject::tr("previewed")
                                                                  : QObject::tr("distorted"));
  } else {
    m.geometry = dist ? dist->render : nullptr;
    m.caption = metrics_.busy() ? QObject::tr("Map · computing metrics…")
                                : QObject::tr("Map · select a metric with a per-vertex map");
  }
  return {std::move(r), std::move(d), std::move(m)};
}

}  // namespace meshqa::viewer
