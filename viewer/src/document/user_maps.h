// SPDX-License-Identifier: GPL-3.0-or-later
// Per-vertex values from outside (the Python module's show(), --maps FILE.json),
// offered in the viewer as one more metric whose result holds them, so that they are
// chosen, coloured and given a shared range like any metric's maps.
#pragma once

#include <QString>
#include <memory>

#include "meshqa/plugin.h"

namespace meshqa::viewer {

// {"title": "...", "maps": [{"name", "domain": "reference"|"distorted", "unit", "values": [...]}]};
// values may be null (no value there). The metric's id is "user-maps"; it does not
// apply to meshes whose vertex counts differ from the maps'. \throw FileError.
std::shared_ptr<const Metric> user_maps_metric(const QString& file);

}  // namespace meshqa::viewer
