// SPDX-License-Identifier: GPL-3.0-or-later
// The one way to evaluate a pair of meshes with a set of metrics: the CLI's
// `compare`, the sweep, the viewer's metric panel and the Python module all call
// evaluate(). Each metric ends in exactly one state, with its reason, and a failure
// is never a number.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meshqa/export.h"
#include "meshqa/mesh_fwd.h"
#include "meshqa/parameters.h"
#include "meshqa/plugin.h"
#include "meshqa/result.h"

namespace meshqa {

class PluginRegistry;
class Progress;

enum class EvaluationStatus { Done, NotApplicable, Failed, Cancelled };

// "done", "not-applicable", "failed", "cancelled": the words every output uses.
MESHQA_CORE_EXPORT const char* status_name(EvaluationStatus status);

struct MetricRequest {
  std::shared_ptr<const Metric> metric;
  // Values given for some parameters; the others take their defaults (for the
  // reference mesh).
  std::map<std::string, ParamValue> parameters;
};

struct Evaluation {
  std::string metric;  // the metric's id
  EvaluationStatus status = EvaluationStatus::Cancelled;
  std::string reason;                  // why it does not apply, failed or was not run
  ParamValues parameters;              // the values it ran with, when they could be resolved
  std::optional<MetricResult> result;  // only when done
};

// Called on the evaluating thread: when a metric starts, and when it has its state.
struct EvaluationObserver {
  std::function<void(std::size_t index)> started;
  std::function<void(std::size_t index, const Evaluation& evaluation)> finished;
};

// Every metric of the registry, with its defaults, in the registry's order.
MESHQA_CORE_EXPORT std::vector<MetricRequest> every_metric(const PluginRegistry& registry);

// Evaluates the requests in order. Each one first checks its requirements (not
// applicable: the reason), resolves its parameters (a bad value: failed), then runs
// as a sub-stage of `progress` named after the metric. Anything a metric throws
// makes it failed with the message; after a cancel request, the running metric and
// the rest are cancelled. Never throws for a metric's sake.
// The labels name the meshes (their files) in the reasons.
MESHQA_CORE_EXPORT std::vector<Evaluation> evaluate(const Mesh& reference, const Mesh& distorted,
                                                    const std::vector<MetricRequest>& requests, Progress& progress,
                                                    const EvaluationObserver& observer = {},
                                                    const PairLabels& labels = {});

}  // namespace meshqa
