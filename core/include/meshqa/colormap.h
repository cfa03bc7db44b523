// SPDX-License-Identifier: GPL-3.0-or-later
// Named colour maps for per-vertex scalar fields, shared by the viewer (which
// uploads a map's 256-entry table once as a texture and maps values in the shader)
// and the saved maps of the CLI and the Python module (which colour the vertices).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meshqa/export.h"

namespace meshqa {

struct Rgb {
  float r = 0, g = 0, b = 0;  // in [0, 1]
};

enum class ColormapId { Viridis, CoolWarm, MeppJet };

struct ColormapInfo {
  ColormapId id;
  const char* key;    // for the command line and saved sessions
  const char* label;  // for menus
};

constexpr int kColormapSize = 256;
using ColormapTable = std::array<Rgb, kColormapSize>;

// Every map, in menu order.
MESHQA_CORE_EXPORT const std::vector<ColormapInfo>& colormaps();
MESHQA_CORE_EXPORT const ColormapInfo& colormap_info(ColormapId id);
MESHQA_CORE_EXPORT std::optional<ColormapId> colormap_from_key(std::string_view key);

// The 256 colours of a map, from the low end (index 0) to the high end.
MESHQA_CORE_EXPORT const ColormapTable& colormap_table(ColormapId id);

// Colour of t in [0, 1] (clamped), with linear interpolation between entries.
MESHQA_CORE_EXPORT Rgb colormap_sample(ColormapId id, double t, bool reversed = false);

// The table as RGBA bytes, ready for a 256 × 1 texture.
MESHQA_CORE_EXPORT std::vector<std::uint8_t> colormap_rgba8(ColormapId id);

// How the range [lo, hi] that maps onto the colour bar is chosen.
enum class RangeMode {
  Automatic,   // each pane: the finite min and max of its own field
  Fixed,       // the values the user typed
  Shared,      // every pane showing a field: the union of their ranges
  Percentile,  // each pane: its field's p-th to (100 - p)-th percentile; outliers take the end colours
};

MESHQA_CORE_EXPORT const char* range_mode_key(RangeMode mode);
MESHQA_CORE_EXPORT std::optional<RangeMode> range_mode_from_key(std::string_view key);

struct ValueRange {
  double lo = 0;
  double hi = 1;
};

// Finite min and max of the values; {0, 0} when none is finite.
MESHQA_CORE_EXPORT ValueRange finite_range(const std::vector<double>& values);
MESHQA_CORE_EXPORT ValueRange merge(const ValueRange& a, const ValueRange& b);

// The percent-th and (100 - percent)-th percentiles of the finite values (nearest
// rank), so that one outlier cannot squeeze the rest of a map into one colour.
// percent is clamped to [0, 50]; 0 gives the finite min and max; {0, 0} when none
// is finite.
MESHQA_CORE_EXPORT ValueRange percentile_range(const std::vector<double>& values, double percent);

// How many finite values lie below range.lo and above range.hi.
struct OutsideCounts {
  std::size_t below = 0;
  std::size_t above = 0;
};
MESHQA_CORE_EXPORT OutsideCounts count_outside(const std::vector<double>& values, const ValueRange& range);

}  // namespace meshqa
