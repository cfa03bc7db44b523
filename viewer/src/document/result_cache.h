// SPDX-License-Identifier: GPL-3.0-or-later
// Metric outcomes per version pair. A version never changes once made (a filter
// adds a new one), so its serial names exactly one mesh: the key (reference
// serial, distorted serial, metric, the parameter values asked for) names exactly
// one number. Undo, redo, switching versions and Apply after a preview find what
// was computed before instead of computing it again.
//
// Only outcomes that would come out the same again are kept: done, and not
// applicable. Failures and cancels are run again. Past the byte budget the least
// recently used entries go.
#pragma once

#include <QString>
#include <cstddef>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "meshqa/evaluation.h"
#include "meshqa/parameters.h"
#include "meshqa/result.h"

namespace meshqa::viewer {

struct ResultKey {
  int reference = 0;  // version serials
  int distorted = 0;
  std::string metric;
  std::string parameters;  // canonical text of the values asked for (not the defaults)
  bool operator<(const ResultKey& o) const;
};

// The values a metric is asked to run with, as a key: "name=value;..." in name order.
std::string parameter_key(const std::map<std::string, ParamValue>& values);

struct CachedOutcome {
  EvaluationStatus status = EvaluationStatus::Done;
  std::shared_ptr<const MetricResult> result;  // when done
  QString note;                                // why it does not apply
};

class ResultCache {
 public:
  static constexpr std::size_t kDefaultBudget = std::size_t(1) << 30;  // 1 GiB of maps
  explicit ResultCache(std::size_t byte_budget = kDefaultBudget) : budget_(byte_budget) {}

  // The outcome stored under the key (and marks it recently used), or null.
  const CachedOutcome* find(const ResultKey& key);
  // Keeps a done or not-applicable outcome; other states are ignored.
  void store(const ResultKey& key, CachedOutcome outcome);
  // Forgets every metric of one pair (a forced recomputation).
  void erase_pair(int reference, int distorted);

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    CachedOutcome outcome;
    std::size_t bytes = 0;
    std::list<ResultKey>::iterator use;  // position in use_order_
  };
  void erase(std::map<ResultKey, Entry>::iterator it);

  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::map<ResultKey, Entry> entries_;
  std::list<ResultKey> use_order_;  // most recently used first
};

}  // namespace meshqa::viewer
