// SPDX-License-Identifier: GPL-3.0-or-later
// A per-vertex scalar field as the panes show it: a metric's map with its range
// and histogram, and its values in single precision as uploaded.
#pragma once

#include <QString>
#include <memory>
#include <vector>

#include "meshqa/colormap.h"
#include "meshqa/result.h"

namespace meshqa::viewer {

struct ScalarField {
  QString metric;     // metric name ("Hausdorff distance")
  QString metric_id;  // "hausdorff"
  QString name;       // map name ("distance_to_reference")
  QString unit;
  MapDomain domain = MapDomain::Distorted;
  std::vector<double> values;     // one per vertex, for saving and statistics
  std::vector<float> gpu_values;  // same, in single precision, as uploaded
  ValueRange range;               // finite min and max
  Histogram histogram;            // of the finite values, over range
};

constexpr int kLegendBins = 48;

std::shared_ptr<const ScalarField> make_field(const VertexMap& map, const QString& metric_name,
                                              const QString& metric_id);

}  // namespace meshqa::viewer
