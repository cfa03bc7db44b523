// SPDX-License-Identifier: GPL-3.0-or-later
// Two loops run as one: the windows' sums of MSDM and MSDM2 each keep their own
// order, as they would alone, but with two chains of additions in flight instead of
// one.
#pragma once

#include <algorithm>
#include <cstddef>

namespace meshqa {

// add_a(i) for i < a and add_b(i) for i < b, in one loop where both run.
template <class AddA, class AddB>
void side_by_side(std::size_t a, AddA&& add_a, std::size_t b, AddB&& add_b) {
  const std::size_t both = std::min(a, b);
  for (std::size_t i = 0; i < both; ++i) add_a(i), add_b(i);
  for (std::size_t i = both; i < a; ++i) add_a(i);
  for (std::size_t i = both; i < b; ++i) add_b(i);
}

}  // namespace meshqa
