// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/evaluation.h"

#include <new>

#include "meshqa/error.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "plugin_internal.h"

namespace meshqa {

const char* status_name(EvaluationStatus status) {
  switch (status) {
    case EvaluationStatus::Done:
      return "done";
    case EvaluationStatus::NotApplicable:
      return "not-applicable";
    case EvaluationStatus::Failed:
      return "failed";
    case EvaluationStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

std::vector<MetricRequest> every_metric(const PluginRegistry& registry) {
  std::vector<MetricRequest> requests;
  for (const auto& metric : registry.metrics()) requests.push_back({metric, {}});
  return requests;
}

namespace {

Evaluation evaluate_one(const Mesh& reference, const Mesh& distorted, const MetricRequest& request, Progress& progress,
                        const PairLabels& labels) {
  Evaluation e;
  e.metric = request.metric->info().id;
  if (progress.cancel_requested()) {
    e.reason = "cancelled before it started";
    return e;
  }
  if (auto reason = unmet_requirement(request.metric->info(), reference, distorted, labels)) {
    e.status = EvaluationStatus::NotApplicable;
    e.reason = *reason;
    return e;
  }
  try {
    e.parameters = resolve_parameters(request.metric->parameters(), &reference, request.parameters);
    e.result = detail::run_metric_checked(*request.metric, reference, distorted, e.parameters, progress, labels);
    e.status = EvaluationStatus::Done;
  } catch (const Cancelled&) {
    e.status = EvaluationStatus::Cancelled;
    e.reason = "cancelled";
  } catch (const std::bad_alloc&) {
    e.status = EvaluationStatus::Failed;
    e.reason = "ran out of memory (an allocation failed; a memory limit, if one is set, applies)";
  } catch (const std::exception& ex) {
    e.status = EvaluationStatus::Failed;
    e.reason = ex.what();
  } catch (...) {
    e.status = EvaluationStatus::Failed;
    e.reason = "the metric threw something that is not an exception";
  }
  return e;
}

}  // namespace

std::vector<Evaluation> evaluate(const Mesh& reference, const Mesh& distorted,
                                 const std::vector<MetricRequest>& requests, Progress& progress,
                                 const EvaluationObserver& observer, const PairLabels& labels) {
  std::vector<Evaluation> out;
  const double n = static_cast<double>(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    if (observer.started) observer.started(i);
    Progress stage(progress, requests[i].metric->info().name, static_cast<double>(i) / n,
                   static_cast<double>(i + 1) / n);
    out.push_back(evaluate_one(reference, distorted, requests[i], stage, labels));
    if (observer.finished) observer.finished(i, out.back());
  }
  return out;
}

}  // namespace meshqa
