// SPDX-License-Identifier: GPL-3.0-or-later
// Three versions of one loop: AVX2 (four lanes in one register), SSE2 (two
// registers of two) and plain C++. Lane k always sums the pairs with j ≡ k (mod
// 4) from the first j on, and the lanes are joined as (s0 + s1) + (s2 + s3), so
// the three give the same bits.
#include "pairwise_kernel.h"

#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define MESHQA_X86_KERNELS 1
#endif

namespace meshqa {
namespace {

// The pairs left after the last full group of four, into lane 0.
double tail(const double* x, const double* y, const double* z, std::size_t j, std::size_t n, double xi, double yi,
            double zi, double s0) {
  for (; j < n; ++j) {
    const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
    s0 += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return s0;
}

#ifdef MESHQA_X86_KERNELS

double row_sum_sse2(const double* x, const double* y, const double* z, std::size_t n, std::size_t i) {
  const __m128d xi = _mm_set1_pd(x[i]), yi = _mm_set1_pd(y[i]), zi = _mm_set1_pd(z[i]);
  __m128d lo = _mm_setzero_pd(), hi = _mm_setzero_pd();  // lanes 0, 1 and 2, 3
  std::size_t j = i + 1;
  auto distances = [&](std::size_t at) {
    const __m128d dx = _mm_sub_pd(_mm_loadu_pd(x + at), xi);
    const __m128d dy = _mm_sub_pd(_mm_loadu_pd(y + at), yi);
    const __m128d dz = _mm_sub_pd(_mm_loadu_pd(z + at), zi);
    return _mm_sqrt_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
  };
  for (; j + 4 <= n; j += 4) {
    lo = _mm_add_pd(lo, distances(j));
    hi = _mm_add_pd(hi, distances(j + 2));
  }
  double s[4];
  _mm_storeu_pd(s, lo);
  _mm_storeu_pd(s + 2, hi);
  s[0] = tail(x, y, z, j, n, x[i], y[i], z[i], s[0]);
  return (s[0] + s[1]) + (s[2] + s[3]);
}

__attribute__((target("avx2"))) double row_sum_avx2(const double* x, const double* y, const double* z, std::size_t n,
                                                    std::size_t i) {
  const __m256d xi = _mm256_set1_pd(x[i]), yi = _mm256_set1_pd(y[i]), zi = _mm256_set1_pd(z[i]);
  __m256d sum = _mm256_setzero_pd();
  std::size_t j = i + 1;
  for (; j + 4 <= n; j += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(x + j), xi);
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(y + j), yi);
    const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(z + j), zi);
    const __m256d squared =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    sum = _mm256_add_pd(sum, _mm256_sqrt_pd(squared));
  }
  double s[4];
  _mm256_storeu_pd(s, sum);
  s[0] = tail(x, y, z, j, n, x[i], y[i], z[i], s[0]);
  return (s[0] + s[1]) + (s[2] + s[3]);
}

#else

double row_sum_plain(const double* x, const double* y, const double* z, std::size_t n, std::size_t i) {
  const double xi = x[i], yi = y[i], zi = z[i];
  double s[4] = {0, 0, 0, 0};
  std::size_t j = i + 1;
  for (; j + 4 <= n; j += 4)
    for (std::size_t k = 0; k < 4; ++k) {
      const double dx = x[j + k] - xi, dy = y[j + k] - yi, dz = z[j + k] - zi;
      s[k] += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  s[0] = tail(x, y, z, j, n, xi, yi, zi, s[0]);
  return (s[0] + s[1]) + (s[2] + s[3]);
}

#endif

}  // namespace

double row_distance_sum(const double* x, const double* y, const double* z, std::size_t n, std::size_t i) {
#ifdef MESHQA_X86_KERNELS
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2 ? row_sum_avx2(x, y, z, n, i) : row_sum_sse2(x, y, z, n, i);
#else
  return row_sum_plain(x, y, z, n, i);
#endif
}

}  // namespace meshqa
