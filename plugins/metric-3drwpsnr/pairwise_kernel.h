// SPDX-License-Identifier: GPL-3.0-or-later
// The inner loop of the exact pairwise mean distance, in its own translation unit
// so that it can be compiled for vector units (see CMakeLists.txt).
#pragma once

#include <cstddef>

namespace meshqa {

// Σ_{j>i} ‖p_j − p_i‖ over points given as coordinate arrays of length n. The
// sum runs in four interleaved lanes, added in a fixed order: the same value on
// every machine and for every instruction set.
double row_distance_sum(const double* x, const double* y, const double* z, std::size_t n, std::size_t i);

}  // namespace meshqa
