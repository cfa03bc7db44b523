// SPDX-License-Identifier: GPL-3.0-or-later
// The host's side of running a metric, for the evaluation service; not public API.
#pragma once

#include "meshqa/plugin.h"

namespace meshqa::detail {

// run_metric() without the requirement check, for a caller that has just made it:
// the correspondence check walks every face of both meshes.
MetricResult run_metric_checked(const Metric& metric, const Mesh& reference, const Mesh& distorted,
                                const ParamValues& params, Progress& progress, const PairLabels& labels);

}  // namespace meshqa::detail
