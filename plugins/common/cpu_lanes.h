// SPDX-License-Identifier: GPL-3.0-or-later
// Whether this processor runs the AVX-512 kernels of the window walks: 512-bit
// lanes (F) with their 256-bit forms (VL) and the double-precision compress and
// mask instructions (DQ).
#pragma once

namespace meshqa {

inline bool processor_has_avx512_lanes() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool lanes =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
  return lanes;
#else
  return false;
#endif
}

}  // namespace meshqa
