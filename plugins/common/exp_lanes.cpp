// SPDX-License-Identifier: GPL-3.0-or-later
#include "exp_lanes.h"

#include <cstdint>
#include <cstring>

#include "x86_lanes.h"

namespace meshqa {
namespace {

// e^x = 2^n · e^r with n the nearest integer to x / ln 2 and |r| ≤ ln 2 / 2; e^r by
// its Taylor polynomial to degree 13 (the next term is below 5e-18 · e^r), 2^n as
// 2^(n/2) · 2^(n − n/2) so that results in the subnormal range are rounded once.
// Every step is one IEEE operation or an exact bit move, in the same order in every
// kernel.
constexpr double kLog2e = 1.4426950408889634;
constexpr double kLn2High = 0x1.62e42fee00000p-1;  // 32 significant bits: n · kLn2High is exact
constexpr double kLn2Low = 0x1.a39ef35793c76p-33;
constexpr double kShifter = 0x1.8p52;  // x + kShifter − kShifter rounds x to an integer
constexpr double kHighest = 710;       // e^710 overflows; clamping keeps n in range
constexpr double kLowest = -746;       // e^−746 rounds to 0
constexpr int kDegree = 13;

constexpr double factorial(int k) { return k <= 1 ? 1.0 : k * factorial(k - 1); }

// Coefficients 1/k!, from degree 13 down to 2 (the last two, 1 and 1, are added in place).
constexpr double kTaylor[kDegree - 1] = {1 / factorial(13), 1 / factorial(12), 1 / factorial(11), 1 / factorial(10),
                                         1 / factorial(9),  1 / factorial(8),  1 / factorial(7),  1 / factorial(6),
                                         1 / factorial(5),  1 / factorial(4),  1 / factorial(3),  1 / factorial(2)};

double from_bits(std::uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}

std::uint64_t to_bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

// 2^m for an integer-valued m in [−1022, 1023]: m + 1023 lands in the low bits of
// m + 1023 + kShifter, and the shift moves them into the exponent field.
double power_of_two(double m) { return from_bits(to_bits(m + (kShifter + 1023)) << 52); }

double exp_scalar(double x) {
  double c = x < kHighest ? x : kHighest;  // NaN becomes kHighest, and is put back below
  c = c > kLowest ? c : kLowest;
  const double n = (c * kLog2e + kShifter) - kShifter;
  const double r = (c - n * kLn2High) - n * kLn2Low;
  double p = kTaylor[0];
  for (int i = 1; i < kDegree - 1; ++i) p = p * r + kTaylor[i];
  p = p * r + 1;
  p = p * r + 1;
  const double half = ((n * 0.5 - 0.25) + kShifter) - kShifter;  // ⌊n/2⌋
  const double y = (p * power_of_two(half)) * power_of_two(n - half);
  return x != x ? x : y;
}

#ifdef MESHQA_X86_KERNELS

void exp_sse2(const double* x, double* y, std::size_t n) {
  const __m128d shifter = _mm_set1_pd(kShifter), bias = _mm_set1_pd(kShifter + 1023);
  auto power_of_two = [&](__m128d m) {
    return _mm_castsi128_pd(_mm_slli_epi64(_mm_castpd_si128(_mm_add_pd(m, bias)), 52));
  };
  std::size_t i = 0;
  for (; i + 2 <= n; i += 2) {
    const __m128d v = _mm_loadu_pd(x + i);
    // min and max return their second operand for NaN, as the scalar selects do.
    const __m128d c = _mm_max_pd(_mm_min_pd(v, _mm_set1_pd(kHighest)), _mm_set1_pd(kLowest));
    const __m128d m = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(c, _mm_set1_pd(kLog2e)), shifter), shifter);
    const __m128d r =
        _mm_sub_pd(_mm_sub_pd(c, _mm_mul_pd(m, _mm_set1_pd(kLn2High))), _mm_mul_pd(m, _mm_set1_pd(kLn2Low)));
    __m128d p = _mm_set1_pd(kTaylor[0]);
    for (int k = 1; k < kDegree - 1; ++k) p = _mm_add_pd(_mm_mul_pd(p, r), _mm_set1_pd(kTaylor[k]));
    p = _mm_add_pd(_mm_mul_pd(p, r), _mm_set1_pd(1.0));
    p = _mm_add_pd(_mm_mul_pd(p, r), _mm_set1_pd(1.0));
    const __m128d half =
        _mm_sub_pd(_mm_add_pd(_mm_sub_pd(_mm_mul_pd(m, _mm_set1_pd(0.5)), _mm_set1_pd(0.25)), shifter), shifter);
    const __m128d e = _mm_mul_pd(_mm_mul_pd(p, power_of_two(half)), power_of_two(_mm_sub_pd(m, half)));
    const __m128d nan = _mm_cmpunord_pd(v, v);
    _mm_storeu_pd(y + i, _mm_or_pd(_mm_and_pd(nan, v), _mm_andnot_pd(nan, e)));
  }
  for (; i < n; ++i) y[i] = exp_scalar(x[i]);
}

__attribute__((target("avx2"))) __m256d power_of_two_avx2(__m256d m) {
  const __m256d biased = _mm256_add_pd(m, _mm256_set1_pd(kShifter + 1023));
  return _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_castpd_si256(biased), 52));
}

// The selects are and/andnot/or: GCC 12 turns blendv under a target attribute into
// a scalar select per lane.
__attribute__((target("avx2"))) void exp_avx2(const double* x, double* y, std::size_t n) {
  const __m256d shifter = _mm256_set1_pd(kShifter);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d v = _mm256_loadu_pd(x + i);
    const __m256d c = _mm256_max_pd(_mm256_min_pd(v, _mm256_set1_pd(kHighest)), _mm256_set1_pd(kLowest));
    const __m256d m = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(c, _mm256_set1_pd(kLog2e)), shifter), shifter);
    const __m256d r = _mm256_sub_pd(_mm256_sub_pd(c, _mm256_mul_pd(m, _mm256_set1_pd(kLn2High))),
                                    _mm256_mul_pd(m, _mm256_set1_pd(kLn2Low)));
    __m256d p = _mm256_set1_pd(kTaylor[0]);
    for (int k = 1; k < kDegree - 1; ++k) p = _mm256_add_pd(_mm256_mul_pd(p, r), _mm256_set1_pd(kTaylor[k]));
    p = _mm256_add_pd(_mm256_mul_pd(p, r), _mm256_set1_pd(1.0));
    p = _mm256_add_pd(_mm256_mul_pd(p, r), _mm256_set1_pd(1.0));
    const __m256d half = _mm256_sub_pd(
        _mm256_add_pd(_mm256_sub_pd(_mm256_mul_pd(m, _mm256_set1_pd(0.5)), _mm256_set1_pd(0.25)), shifter), shifter);
    const __m256d e =
        _mm256_mul_pd(_mm256_mul_pd(p, power_of_two_avx2(half)), power_of_two_avx2(_mm256_sub_pd(m, half)));
    const __m256d nan = _mm256_cmp_pd(v, v, _CMP_UNORD_Q);
    _mm256_storeu_pd(y + i, _mm256_or_pd(_mm256_and_pd(nan, v), _mm256_andnot_pd(nan, e)));
  }
  exp_sse2(x + i, y + i, n - i);
}

// The same on eight lanes.
MESHQA_AVX512_WARNINGS_OFF
__attribute__((target("avx512f"))) __m512d power_of_two_avx512(__m512d m) {
  const __m512d biased = _mm512_add_pd(m, _mm512_set1_pd(kShifter + 1023));
  return _mm512_castsi512_pd(_mm512_slli_epi64(_mm512_castpd_si512(biased), 52));
}

__attribute__((target("avx512f"))) inline __m512d exp_lane8(__m512d v) {
  const __m512d shifter = _mm512_set1_pd(kShifter);
  const __m512d c = _mm512_max_pd(_mm512_min_pd(v, _mm512_set1_pd(kHighest)), _mm512_set1_pd(kLowest));
  const __m512d m = _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(c, _mm512_set1_pd(kLog2e)), shifter), shifter);
  const __m512d r = _mm512_sub_pd(_mm512_sub_pd(c, _mm512_mul_pd(m, _mm512_set1_pd(kLn2High))),
                                  _mm512_mul_pd(m, _mm512_set1_pd(kLn2Low)));
  __m512d p = _mm512_set1_pd(kTaylor[0]);
  for (int k = 1; k < kDegree - 1; ++k) p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(kTaylor[k]));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(1.0));
  p = _mm512_add_pd(_mm512_mul_pd(p, r), _mm512_set1_pd(1.0));
  const __m512d half = _mm512_sub_pd(
      _mm512_add_pd(_mm512_sub_pd(_mm512_mul_pd(m, _mm512_set1_pd(0.5)), _mm512_set1_pd(0.25)), shifter), shifter);
  const __m512d e =
      _mm512_mul_pd(_mm512_mul_pd(p, power_of_two_avx512(half)), power_of_two_avx512(_mm512_sub_pd(m, half)));
  return _mm512_mask_mov_pd(e, _mm512_cmp_pd_mask(v, v, _CMP_UNORD_Q), v);
}

// The last one to seven values in masked lanes (the others compute e^0, unread):
// the windows' arrays are short, and their tails through the AVX2, SSE2 and scalar
// code took a third as long as the whole groups.
__attribute__((target("avx512f"))) void exp_avx512(const double* x, double* y, std::size_t n) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) _mm512_storeu_pd(y + i, exp_lane8(_mm512_loadu_pd(x + i)));
  if (i == n) return;
  const auto tail = static_cast<__mmask8>((1u << (n - i)) - 1);
  _mm512_mask_storeu_pd(y + i, tail, exp_lane8(_mm512_maskz_loadu_pd(tail, x + i)));
}

// gaussian_weight_exponents and the exponential in one pass over eight lanes.
__attribute__((target("avx512f"))) std::size_t gaussian_avx512(const GaussianPoints& p, double* w) {
  const __m512d cx = _mm512_set1_pd(p.centre[0]), cy = _mm512_set1_pd(p.centre[1]), cz = _mm512_set1_pd(p.centre[2]);
  const __m512d k = _mm512_set1_pd(p.scale);
  const __m512d sign = _mm512_set1_pd(-0.0);
  std::size_t i = 0;
  for (; i + 8 <= p.n; i += 8) {
    const __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(p.x + i), cx);
    const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(p.y + i), cy);
    const __m512d dz = _mm512_sub_pd(_mm512_loadu_pd(p.z + i), cz);
    const __m512d d2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __m512d exponent =
        _mm512_mul_pd(_mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(d2), _mm512_castpd_si512(sign))), k);
    _mm512_storeu_pd(w + i, exp_lane8(exponent));
  }
  return i;
}
MESHQA_AVX512_WARNINGS_ON

#endif

}  // namespace

void gaussian_weight_exponents(const GaussianPoints& p, double* w) {
  for (std::size_t i = 0; i < p.n; ++i) {
    const double d[3] = {p.x[i] - p.centre[0], p.y[i] - p.centre[1], p.z[i] - p.centre[2]};
    w[i] = -(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * p.scale;
  }
}

void gaussian_weights(const GaussianPoints& p, double* w, ExpKernel kernel) {
  std::size_t done = 0;
#ifdef MESHQA_X86_KERNELS
  static const bool avx2 = __builtin_cpu_supports("avx2"), avx512 = __builtin_cpu_supports("avx512f");
  if (kernel == ExpKernel::Widest && avx512 && avx2) done = gaussian_avx512(p, w);
#endif
  const GaussianPoints rest{p.x + done, p.y + done, p.z + done, p.n - done, {p.centre[0], p.centre[1], p.centre[2]},
                            p.scale};
  gaussian_weight_exponents(rest, w + done);
  exp_lanes(w + done, w + done, p.n - done, kernel);
}

void exp_lanes(const double* x, double* y, std::size_t n, ExpKernel kernel) {
#ifdef MESHQA_X86_KERNELS
  static const bool avx2 = __builtin_cpu_supports("avx2"), avx512 = __builtin_cpu_supports("avx512f");
  if (kernel == ExpKernel::Widest && avx512 && avx2) return exp_avx512(x, y, n);
  if ((kernel == ExpKernel::Widest || kernel == ExpKernel::Avx2) && avx2) return exp_avx2(x, y, n);
  if (kernel != ExpKernel::Scalar) return exp_sse2(x, y, n);
#else
  (void)kernel;
#endif
  for (std::size_t i = 0; i < n; ++i) y[i] = exp_scalar(x[i]);
}

}  // namespace meshqa
