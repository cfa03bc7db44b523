// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/result_cache.h"

#include <tuple>

namespace meshqa::viewer {
namespace {

std::size_t size_of(const CachedOutcome& outcome) {
  std::size_t bytes = sizeof(CachedOutcome) + static_cast<std::size_t>(outcome.note.size()) * 2;
  if (!outcome.result) return bytes;
  bytes += sizeof(MetricResult) + outcome.result->scalars.size() * sizeof(Scalar);
  for (const VertexMap& m : outcome.result->maps) bytes += sizeof(VertexMap) + m.values.size() * sizeof(double);
  return bytes;
}

}  // namespace

bool ResultKey::operator<(const ResultKey& o) const {
  return std::tie(reference, distorted, metric, parameters) <
         std::tie(o.reference, o.distorted, o.metric, o.parameters);
}

std::string parameter_key(const std::map<std::string, ParamValue>& values) {
  std::string key;
  for (const auto& [name, value] : values) key += name + '=' + format_value(value) + ';';
  return key;
}

const CachedOutcome* ResultCache::find(const ResultKey& key) {
  auto it = entries_.find(key);
  if (it == entries_.end()) return nullptr;
  use_order_.splice(use_order_.begin(), use_order_, it->second.use);
  return &it->second.outcome;
}

void ResultCache::store(const ResultKey& key, CachedOutcome outcome) {
  if (outcome.status != EvaluationStatus::Done && outcome.status != EvaluationStatus::NotApplicable) return;
  if (outcome.status == EvaluationStatus::Done && !outcome.result) return;
  if (auto it = entries_.find(key); it != entries_.end()) erase(it);
  const std::size_t bytes = size_of(outcome);
  use_order_.push_front(key);
  entries_.emplace(key, Entry{std::move(outcome), bytes, use_order_.begin()});
  bytes_ += bytes;
  // The entry just stored stays even when it alone is over the budget.
  while (bytes_ > budget_ && use_order_.size() > 1) erase(entries_.find(use_order_.back()));
}

void ResultCache::erase(std::map<ResultKey, Entry>::iterator it) {
  bytes_ -= it->second.bytes;
  use_order_.erase(it->second.use);
  entries_.erase(it);
}

void ResultCache::erase_pair(int reference, int distorted) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    auto next = std::next(it);
    if (it->first.reference == reference && it->first.distorted == distorted) erase(it);
    it = next;
  }
}

}  // namespace meshqa::viewer
