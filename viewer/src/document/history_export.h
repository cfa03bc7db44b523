// SPDX-License-Identifier: GPL-3.0-or-later
// The comparison on screen, as something that runs without the viewer: a Python
// script (the meshqa module) that rebuilds both versions from their files and
// filter steps and prints the metric table, and, where the history fits one, a
// sweep spec for `meshqa sweep`. Both reproduce the viewer's numbers: the same
// files, the same filters with the same values, the same metric parameters.
#pragma once

#include <QString>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "document/document.h"

namespace meshqa::viewer {

// How one side of the comparison was made: the file, then each filter step.
struct SideHistory {
  QString file;   // absolute path
  QString title;  // "bunny · v2 laplacian factor=0.3 iterations=10"
  struct Step {
    QString filter;
    std::map<std::string, ParamValue> params;
  };
  std::vector<Step> steps;
};

// The history of the version a slot resolves to, or nothing (no such slot, or a
// model that was not loaded from a file).
std::optional<SideHistory> side_history(const Document& document, Role role);

// Metrics whose values were set in their dialog: id → values.
using MetricOverrides = std::map<std::string, std::map<std::string, ParamValue>>;

// A Python literal that reads back as exactly this value ("0.3", "True", "'loop'").
std::string python_literal(const ParamValue& value);

// The script: run with the module's interpreter (its first line names it), it
// prints the metric table as CSV (17 significant digits), one row per metric, as
// the viewer's panel has it.
QString python_script(const SideHistory& reference, const SideHistory& distorted, const MetricOverrides& overrides);

// The sweep spec, when the reference is a file as loaded and the distorted side is
// that file after at most one filter step (a sweep distorts a model once), or
// another file as loaded (a pair). Otherwise nothing, and *why says why.
// metric_ids: every metric the panel shows, in its order.
std::optional<QString> sweep_spec(const SideHistory& reference, const SideHistory& distorted,
                                  const std::vector<std::string>& metric_ids, const MetricOverrides& overrides,
                                  QString* why);

}  // namespace meshqa::viewer
