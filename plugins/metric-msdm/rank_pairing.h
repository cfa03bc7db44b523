// SPDX-License-Identifier: GPL-3.0-or-later
// MEPP's pairing of the samples of two MSDM windows, in its own translation unit so
// that it can be compiled for vector units (see CMakeLists.txt).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sample_array.h"

namespace meshqa {

// The samples of one window, as coordinate arrays.
struct SamplePoints {
  SampleArray x, y, z;
  std::size_t size() const { return x.size(); }
};

// MEPP's pairing: for each sample i of `from`, the rank of the nearest sample of
// `to` among ranks i − 2g .. i + 2g (clipped to `to`), g = |from.size() −
// to.size()|; the lowest rank wins a tie. The walks of both windows follow the same
// connectivity, so equal ranks are the same edge where the windows agree.
// Distances are computed as (dx² + dy²) + dz² in every code path, so every
// instruction set pairs alike. Keeps its scratch: use one per thread.
class RankPairing {
 public:
  // Which code pairs the windows: the widest vector unit of this processor
  // (AVX-512, AVX or SSE2), or a narrower one where the processor has it (all give
  // the same pairs; tests compare them).
  enum class Kernel { Widest, Avx, Sse2, Scalar };
  explicit RankPairing(Kernel kernel = Kernel::Widest) : kernel_(kernel) {}

  // `to` must not be empty.
  void pair(const SamplePoints& from, const SamplePoints& to, std::vector<std::uint32_t>& pair);

  // pair(x, y, x_to_y) and pair(y, x, y_to_x) at once: both read the same distances
  // (|i − j| ≤ 2g either way), which the AVX-512 kernel computes once. Neither may
  // be empty.
  void pair_both(const SamplePoints& x, const SamplePoints& y, std::vector<std::uint32_t>& x_to_y,
                 std::vector<std::uint32_t>& y_to_x);

 private:
  Kernel kernel_;
  SamplePoints padded_;                    // `to` between runs of +∞, so that clipped windows need no test
  SamplePoints front_, back_;              // the same for AVX-512, at the ends only
  SampleArray column_value_, column_row_;  // pair_both's nearest row of each column
};

}  // namespace meshqa
