// SPDX-License-Identifier: GPL-3.0-or-later
// What the three panes show: the compared versions (the preview standing in for
// the distorted one while it is shown), the selected metric's map in the map pane
// and, with "colour all", its maps on the other two. Each scalar field is built
// once per (pair, metric, map) and kept until the pair changes.
#pragma once

#include <QString>
#include <array>
#include <map>
#include <memory>

#include "document/document.h"
#include "document/scalar_field.h"
#include "render/compare_view.h"

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::viewer {

class MetricPanel;

class PaneContents {
 public:
  PaneContents(const Document& document, const MetricPanel& metrics, const PluginRegistry& registry);

  void select(const QString& metric_id, const QString& map_name);
  const QString& metric() const { return metric_; }
  const QString& map() const { return map_; }
  void set_colour_all(bool on) { colour_all_ = on; }
  bool colour_all() const { return colour_all_; }
  // The panel now describes another pair: its fields are no longer the shown ones.
  void forget_fields() { fields_.clear(); }

  // The selected map as a field, or null.
  std::shared_ptr<const ScalarField> selected_field();
  // Reference, distorted and map pane, in that order.
  std::array<PaneContent, 3> build(const Version* preview, bool single_layout);

 private:
  std::shared_ptr<const ScalarField> field_for(const QString& metric_id, const QString& map_name);
  std::shared_ptr<const ScalarField> field_on(MapDomain domain);

  const Document& document_;
  const MetricPanel& metrics_;
  const PluginRegistry& registry_;
  QString metric_;
  QString map_;
  bool colour_all_ = false;
  std::map<QString, std::shared_ptr<const ScalarField>> fields_;  // "reference serial:distorted serial/metric/map"
};

}  // namespace meshqa::viewer
