// SPDX-License-Identifier: GPL-3.0-or-later
// The per-element loop that metrics share: parallel with TBB or sequential (for
// tests and bit-for-bit comparisons), reporting progress and honouring cancel.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>

#include "meshqa/progress.h"

namespace meshqa {

// Runs block(begin, end) over [0, n) cut into blocks of about `grain`; the counter
// is told after every block, which also throws Cancelled when a cancel was
// requested. A block may carry state from one element to the next (a search hint)
// as long as each element's outputs do not depend on it.
template <class Block>
void for_each_block(std::size_t n, bool parallel, WorkCounter& counter, const Block& block, std::size_t grain) {
  auto run = [&](std::size_t begin, std::size_t end) {
    block(begin, end);
    counter.add(end - begin);
  };
  if (parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& range) { run(range.begin(), range.end()); });
  } else {
    for (std::size_t begin = 0; begin < n; begin += grain) run(begin, std::min(n, begin + grain));
  }
}

// Runs body(i) for every i in [0, n), in blocks as for_each_block. body must write
// only to element i's own outputs, so that the result does not depend on the
// order in which blocks run.
template <class Body>
void for_each_index(std::size_t n, bool parallel, WorkCounter& counter, const Body& body, std::size_t grain) {
  for_each_block(
      n, parallel, counter,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) body(i);
      },
      grain);
}

}  // namespace meshqa
