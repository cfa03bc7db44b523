// SPDX-License-Identifier: GPL-3.0-or-later
// What the AVX-512 window walks share: the x86 intrinsics where the compiler offers
// them (MESHQA_X86_KERNELS is defined then, and MESHQA_LANES marks the functions
// compiled for AVX-512 F/VL/DQ, bracketed by the warning switches of
// avx512_warnings.h), whether this processor runs them, and the sphere exit of
// sphere_walk.h in lanes.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#include "avx512_warnings.h"
#define MESHQA_X86_KERNELS 1
#define MESHQA_LANES __attribute__((target("avx512f,avx512vl,avx512dq")))
#endif

namespace meshqa {

// 512-bit lanes (F) with their 256-bit forms (VL) and the double-precision compress
// and mask instructions (DQ).
inline bool processor_has_avx512_lanes() {
#ifdef MESHQA_X86_KERNELS
  static const bool lanes =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
  return lanes;
#else
  return false;
#endif
}

#ifdef MESHQA_X86_KERNELS
MESHQA_AVX512_WARNINGS_OFF

// detail::sphere_exit in every lane, from its terms a = e·e, b = 2 e·rel and
// c = rel·rel − r², with the same operations in the same order.
MESHQA_LANES __attribute__((always_inline)) inline __m512d sphere_exit_lanes(__m512d a, __m512d b, __m512d c) {
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0), two = _mm512_set1_pd(2.0),
                four = _mm512_set1_pd(4.0);
  const __m512d delta = _mm512_sub_pd(_mm512_mul_pd(b, b), _mm512_mul_pd(_mm512_mul_pd(four, a), c));
  const __m512d root = _mm512_sqrt_pd(_mm512_maskz_mov_pd(_mm512_cmp_pd_mask(delta, zero, _CMP_GT_OQ), delta));
  __m512d t = _mm512_div_pd(_mm512_sub_pd(root, b), _mm512_mul_pd(two, a));
  t = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(t, zero, _CMP_GE_OQ), t);
  return _mm512_mask_mov_pd(one, _mm512_cmp_pd_mask(t, one, _CMP_LT_OQ), t);
}

MESHQA_AVX512_WARNINGS_ON
#endif

}  // namespace meshqa
