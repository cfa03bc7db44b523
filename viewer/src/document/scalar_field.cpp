// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/scalar_field.h"

namespace meshqa::viewer {

std::shared_ptr<const ScalarField> make_field(const VertexMap& map, const QString& metric_name,
                                              const QString& metric_id) {
  auto field = std::make_shared<ScalarField>();
  field->metric = metric_name;
  field->metric_id = metric_id;
  field->name = QString::fromStdString(map.name);
  field->unit = QString::fromStdString(map.unit);
  field->domain = map.domain;
  field->values = map.values;
  field->gpu_values.assign(map.values.begin(), map.values.end());
  field->histogram = make_histogram(map.values, kLegendBins);
  field->range = {field->histogram.min, field->histogram.max};  // of the finite values; {0, 0} if none
  return field;
}

}  // namespace meshqa::viewer
