// SPDX-License-Identifier: GPL-3.0-or-later
// Query i's window starts at rank i − 2g and has 4g + 1 ranks, so the windows of
// consecutive queries slide by one rank: lane k of a register takes query i + k, and
// one unaligned load gives each lane its next candidate. Where a window is clipped
// by an end of `to`, the lanes read padding at +∞, which is never nearer.
#include "rank_pairing.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "x86_lanes.h"

namespace meshqa {
namespace {

constexpr std::size_t kGroup = 8;       // queries per step of the AVX and SSE2 kernels
constexpr std::size_t kWideGroup = 16;  // queries per step of the AVX-512 kernel
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Window {
  std::size_t lo, hi;  // ranks of `to`, inclusive
};

Window window_of(std::size_t i, std::size_t gap, std::size_t to_size) {
  const std::size_t last = to_size - 1;
  const std::size_t lo = std::min(i > 2 * gap ? i - 2 * gap : 0, last);
  return {lo, std::min(i + 2 * gap, last)};
}

std::uint32_t scan(const SamplePoints& from, std::size_t i, const SamplePoints& to, std::size_t gap) {
  const Window w = window_of(i, gap, to.size());
  const double x = from.x[i], y = from.y[i], z = from.z[i];
  std::size_t best = w.lo;
  double best_d2 = kInfinity;
  for (std::size_t j = w.lo; j <= w.hi; ++j) {
    const double dx = to.x[j] - x, dy = to.y[j] - y, dz = to.z[j] - z;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best_d2) best_d2 = d2, best = j;
  }
  return static_cast<std::uint32_t>(best);
}

// The kernels write, for queries begin .. end-1 in whole groups (the AVX-512 one
// masks its last), the offset in its window (0 .. 4g) of each query's nearest
// candidate, reading the candidates of query i from padded rank i on (the padding is
// 2g long). Each lane starts at +∞ on offset 0 and only moves on a strictly smaller
// distance, so it keeps the lowest rank of a tie; a lane that met only +∞ keeps
// offset 0, which the caller checks.

// `values[from .. from + count)`, clipped to `values`, with `front` +∞ before and +∞
// after up to `size` in all.
void pad_part(const SampleArray& values, std::size_t from, std::size_t count, std::size_t front, std::size_t size,
              SampleArray& padded) {
  const std::size_t end = std::min(values.size(), from + count), real = end > from ? end - from : 0;
  padded.resize(size);  // each part written once
  const auto middle = padded.begin() + static_cast<std::ptrdiff_t>(front);
  std::fill(padded.begin(), middle, kInfinity);
  const auto values_from = values.begin() + static_cast<std::ptrdiff_t>(std::min(from, values.size()));
  std::fill(std::copy(values_from, values_from + static_cast<std::ptrdiff_t>(real), middle), padded.end(), kInfinity);
}

#ifdef MESHQA_X86_KERNELS

// Where the AVX-512 kernel reads the candidates of the group of queries from i,
// ranks i − 2g .. i + 2g + 15 of `to`: `to` itself where they all lie inside it,
// else a short copy of either end with +∞ beyond it, which saves padding all of
// `to`. Groups are those of offsets_avx512.
struct Bands {
  const SamplePoints* to;
  const SamplePoints* front;  // 2g of +∞, then ranks from 0: groups from i < 2g
  const SamplePoints* back;   // ranks from back_rank, then +∞: groups from i ≥ back_from
  std::size_t gap, back_from, back_rank;
};

void pad_part(const SamplePoints& values, std::size_t from, std::size_t count, std::size_t front, std::size_t size,
              SamplePoints& padded) {
  pad_part(values.x, from, count, front, size, padded.x);
  pad_part(values.y, from, count, front, size, padded.y);
  pad_part(values.z, from, count, front, size, padded.z);
}

Bands make_bands(const SamplePoints& from, const SamplePoints& to, std::size_t gap, SamplePoints& front,
                 SamplePoints& back) {
  const std::size_t n = from.size(), m = to.size(), reach = 4 * gap + kWideGroup;  // ranks a group reads
  pad_part(to, 0, reach, 2 * gap, 2 * gap + reach, front);
  // The first group from i ≥ 2g whose last candidate, rank i + 2g + 15, lies past the last rank.
  const std::size_t lowest = std::max(2 * gap, m + 1 > reach - 2 * gap ? m + 1 - (reach - 2 * gap) : 0);
  const std::size_t back_from = (lowest + kWideGroup - 1) / kWideGroup * kWideGroup;
  const Bands bands{&to, &front, &back, gap, back_from, back_from - 2 * gap};
  if (back_from < n) {
    const std::size_t last_group = (n - 1) / kWideGroup * kWideGroup;
    pad_part(to, bands.back_rank, m - bands.back_rank, 0, last_group - back_from + reach, back);
  }
  return bands;
}

__attribute__((target("avx"))) std::size_t offsets_avx(const SamplePoints& from, const SamplePoints& padded,
                                                       std::size_t begin, std::size_t end, std::size_t gap,
                                                       std::uint32_t* offset) {
  const std::size_t span = 4 * gap + 1;
  const __m256d one = _mm256_set1_pd(1.0), infinity = _mm256_set1_pd(kInfinity);
  std::size_t i = begin;
  for (; i + kGroup <= end; i += kGroup) {
    const double *tx = &padded.x[i], *ty = &padded.y[i], *tz = &padded.z[i];
    const __m256d ax = _mm256_loadu_pd(&from.x[i]), ay = _mm256_loadu_pd(&from.y[i]), az = _mm256_loadu_pd(&from.z[i]);
    const __m256d bx = _mm256_loadu_pd(&from.x[i + 4]), by = _mm256_loadu_pd(&from.y[i + 4]),
                  bz = _mm256_loadu_pd(&from.z[i + 4]);
    __m256d best_a = infinity, best_b = infinity, at_a = _mm256_setzero_pd(), at_b = _mm256_setzero_pd();
    __m256d t = _mm256_setzero_pd();
    for (std::size_t k = 0; k < span; ++k, t = _mm256_add_pd(t, one)) {
      const __m256d dxa = _mm256_sub_pd(_mm256_loadu_pd(tx + k), ax);
      const __m256d dya = _mm256_sub_pd(_mm256_loadu_pd(ty + k), ay);
      const __m256d dza = _mm256_sub_pd(_mm256_loadu_pd(tz + k), az);
      const __m256d dxb = _mm256_sub_pd(_mm256_loadu_pd(tx + k + 4), bx);
      const __m256d dyb = _mm256_sub_pd(_mm256_loadu_pd(ty + k + 4), by);
      const __m256d dzb = _mm256_sub_pd(_mm256_loadu_pd(tz + k + 4), bz);
      const __m256d da =
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dxa, dxa), _mm256_mul_pd(dya, dya)), _mm256_mul_pd(dza, dza));
      const __m256d db =
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dxb, dxb), _mm256_mul_pd(dyb, dyb)), _mm256_mul_pd(dzb, dzb));
      const __m256d closer_a = _mm256_cmp_pd(da, best_a, _CMP_LT_OQ);
      const __m256d closer_b = _mm256_cmp_pd(db, best_b, _CMP_LT_OQ);
      // Masks with and/or: GCC 12 turns _mm256_blendv_pd under a target attribute
      // into a scalar select per lane.
      best_a = _mm256_min_pd(da, best_a);
      best_b = _mm256_min_pd(db, best_b);
      at_a = _mm256_or_pd(_mm256_and_pd(closer_a, t), _mm256_andnot_pd(closer_a, at_a));
      at_b = _mm256_or_pd(_mm256_and_pd(closer_b, t), _mm256_andnot_pd(closer_b, at_b));
    }
    _mm_storeu_si128(reinterpret_cast<__m128i*>(offset + i), _mm256_cvttpd_epi32(at_a));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(offset + i + 4), _mm256_cvttpd_epi32(at_b));
  }
  return i;
}

MESHQA_AVX512_WARNINGS_OFF
// For pair_both: the nearest query (row) of every candidate (column), column c at
// value[c] and row[c] (c may be below 0 or past the last rank: padding); the value
// stays +∞, and the row unwritten, where no finite distance was met.
struct ColumnBests {
  double* value;
  double* row;
};

// The steps of one group of sixteen queries (rows) i .. i + 15: at step k lane l
// measures row i + l against candidate (column) c0 + k + l, c0 = i − 2g, and each
// row keeps its nearest column (the AVX kernel's steps on registers of eight lanes).
// With kColumns the same distances also give each column its nearest row: steps go
// in blocks of eight, and the columns c0 + k0 .. c0 + k0 + 23 that block k0 meets
// are held in three registers; a step's distances are moved into their columns'
// lanes by a constant shift (the step's place in the block), and each lane keeps the
// step of its nearest row. Within a group a column meets its rows from the highest
// down, so a tie takes the later step.
template <bool kColumns>
struct GroupSteps {
  const double *tx, *ty, *tz;              // the group's first candidates
  __m512d ax, ay, az, bx, by, bz;          // the rows, NaN past the last
  __m512d best_a, best_b, at_a, at_b;      // each row's nearest distance and its offset
  __m512d column_best[3], column_step[3];  // the block's columns

  __attribute__((target("avx512f"), always_inline)) inline void take(int r, __m512d d, __mmask8 lanes, __m512d t) {
    const __mmask8 nearer = _mm512_mask_cmp_pd_mask(lanes, d, column_best[r], _CMP_LE_OQ);
    column_best[r] = _mm512_mask_mov_pd(column_best[r], nearer, d);
    column_step[r] = _mm512_mask_mov_pd(column_step[r], nearer, t);
  }

  template <int kShift>
  __attribute__((target("avx512f"), always_inline)) static inline __m512d shifted(__m512d high, __m512d low) {
    return _mm512_castsi512_pd(_mm512_alignr_epi64(_mm512_castpd_si512(high), _mm512_castpd_si512(low), 8 - kShift));
  }

  // Step k, the kShift-th of its block; t is k as a double.
  template <int kShift>
  __attribute__((target("avx512f"), always_inline)) inline void step(std::size_t k, __m512d t) {
    const __m512d one = _mm512_set1_pd(1.0);
    // Two of the six subtractions are multiply-subtracts by 1 (the same rounding),
    // which moves work from the adders, which take most of a step, to the
    // multipliers (all six that way overloaded the multipliers and gained nothing).
    const __m512d dxa = _mm512_sub_pd(_mm512_loadu_pd(tx + k), ax);
    const __m512d dya = _mm512_sub_pd(_mm512_loadu_pd(ty + k), ay);
    const __m512d dza = _mm512_fmsub_pd(_mm512_loadu_pd(tz + k), one, az);
    const __m512d dxb = _mm512_sub_pd(_mm512_loadu_pd(tx + k + 8), bx);
    const __m512d dyb = _mm512_sub_pd(_mm512_loadu_pd(ty + k + 8), by);
    const __m512d dzb = _mm512_fmsub_pd(_mm512_loadu_pd(tz + k + 8), one, bz);
    const __m512d da =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dxa, dxa), _mm512_mul_pd(dya, dya)), _mm512_mul_pd(dza, dza));
    const __m512d db =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dxb, dxb), _mm512_mul_pd(dyb, dyb)), _mm512_mul_pd(dzb, dzb));
    const __mmask8 closer_a = _mm512_cmp_pd_mask(da, best_a, _CMP_LT_OQ);
    const __mmask8 closer_b = _mm512_cmp_pd_mask(db, best_b, _CMP_LT_OQ);
    best_a = _mm512_min_pd(da, best_a);
    best_b = _mm512_min_pd(db, best_b);
    at_a = _mm512_mask_mov_pd(at_a, closer_a, t);
    at_b = _mm512_mask_mov_pd(at_b, closer_b, t);
    if constexpr (kColumns) {
      if constexpr (kShift == 0) {
        take(0, da, 0xff, t);
        take(1, db, 0xff, t);
      } else {
        take(0, shifted<kShift>(da, da), static_cast<__mmask8>(0xff << kShift), t);
        take(1, shifted<kShift>(db, da), 0xff, t);
        take(2, shifted<kShift>(db, db), static_cast<__mmask8>((1u << kShift) - 1), t);
      }
    }
  }

  // The steps of the block from k0 (t0 = k0) that lie before `span`.
  template <int... kShifts>
  __attribute__((target("avx512f"), always_inline)) inline void block(std::size_t k0, __m512d t0, std::size_t span,
                                                                      std::integer_sequence<int, kShifts...>) {
    ((k0 + kShifts < span ? step<kShifts>(k0 + kShifts, _mm512_add_pd(t0, _mm512_set1_pd(kShifts))) : void()), ...);
  }

  // Merges the block's first register, columns c0 + u .. c0 + u + 7 of the group from
  // row i, into `columns` where strictly nearer (earlier groups hold lower rows,
  // which win a tie), and moves the other two down.
  __attribute__((target("avx512f"), always_inline)) inline void next_block(const ColumnBests& columns,
                                                                           std::ptrdiff_t c0, std::size_t u,
                                                                           std::size_t i) {
    const std::ptrdiff_t column = c0 + static_cast<std::ptrdiff_t>(u);
    double* value = columns.value + column;
    const __mmask8 nearer = _mm512_cmp_pd_mask(column_best[0], _mm512_loadu_pd(value), _CMP_LT_OQ);
    // Lane l: column u + l relative to c0, met at step k by row i + u + l − k.
    const __m512d row =
        _mm512_sub_pd(_mm512_add_pd(_mm512_set1_pd(static_cast<double>(i + u)), _mm512_set_pd(7, 6, 5, 4, 3, 2, 1, 0)),
                      column_step[0]);
    _mm512_mask_storeu_pd(value, nearer, column_best[0]);
    _mm512_mask_storeu_pd(columns.row + column, nearer, row);
    column_best[0] = column_best[1], column_step[0] = column_step[1];
    column_best[1] = column_best[2], column_step[1] = column_step[2];
    column_best[2] = _mm512_set1_pd(kInfinity);
  }
};

// Offsets for the `count` (1 .. 16) queries from i, whose first candidates are tx,
// ty, tz (query i's window from offset 0, padded); in a last group of fewer, the
// other lanes compute on NaN, never nearer, and are not written (the padding is long
// enough for all sixteen). With kColumns, each column's nearest row is merged into
// `columns`.
template <bool kColumns>
__attribute__((target("avx512f"), always_inline)) inline void offsets_of_group(
    const SamplePoints& from, const double* tx, const double* ty, const double* tz, std::size_t i, std::size_t count,
    std::size_t gap, std::uint32_t* offset, const ColumnBests& columns) {
  const std::size_t span = 4 * gap + 1;
  const auto lanes_a = static_cast<__mmask8>(count >= 8 ? 0xff : (1u << count) - 1);
  const auto lanes_b = static_cast<__mmask8>(count >= kWideGroup ? 0xff : count <= 8 ? 0 : (1u << (count - 8)) - 1);
  const __m512d infinity = _mm512_set1_pd(kInfinity), nan = _mm512_set1_pd(std::numeric_limits<double>::quiet_NaN());
  GroupSteps<kColumns> g{tx,
                         ty,
                         tz,
                         _mm512_mask_loadu_pd(nan, lanes_a, &from.x[i]),
                         _mm512_mask_loadu_pd(nan, lanes_a, &from.y[i]),
                         _mm512_mask_loadu_pd(nan, lanes_a, &from.z[i]),
                         _mm512_mask_loadu_pd(nan, lanes_b, &from.x[i] + 8),
                         _mm512_mask_loadu_pd(nan, lanes_b, &from.y[i] + 8),
                         _mm512_mask_loadu_pd(nan, lanes_b, &from.z[i] + 8),
                         infinity,
                         infinity,
                         _mm512_setzero_pd(),
                         _mm512_setzero_pd(),
                         {infinity, infinity, infinity},
                         {infinity, infinity, infinity}};
  const std::ptrdiff_t c0 = static_cast<std::ptrdiff_t>(i) - static_cast<std::ptrdiff_t>(2 * gap);
  const auto shifts = std::make_integer_sequence<int, 8>{};
  std::size_t k0 = 0;
  for (__m512d t0 = _mm512_setzero_pd(); k0 < span; k0 += 8, t0 = _mm512_add_pd(t0, _mm512_set1_pd(8))) {
    g.block(k0, t0, span, shifts);
    if constexpr (kColumns) g.next_block(columns, c0, k0, i);
  }
  if constexpr (kColumns) {  // the columns past the last block's first eight
    g.next_block(columns, c0, k0, i);
    g.next_block(columns, c0, k0 + 8, i);
  }
  alignas(32) std::uint32_t group[kWideGroup];
  std::uint32_t* out = count == kWideGroup ? offset + i : group;
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm512_cvttpd_epi32(g.at_a));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 8), _mm512_cvttpd_epi32(g.at_b));
  if (out == group) std::copy_n(group, count, offset + i);
}

// values[0 .. n) = +∞, eight at a time (std::fill stores one at a time here).
__attribute__((target("avx512f"))) void fill_infinity(double* values, std::size_t n) {
  const __m512d infinity = _mm512_set1_pd(kInfinity);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) _mm512_storeu_pd(values + i, infinity);
  _mm512_mask_storeu_pd(values + i, static_cast<__mmask8>((1u << (n - i)) - 1), infinity);
}

// Every query, the last group of fewer than sixteen masked; each group reads its
// candidates where `bands` says.
template <bool kColumns>
__attribute__((target("avx512f"))) void offsets_avx512(const SamplePoints& from, const Bands& bands,
                                                       std::uint32_t* offset, const ColumnBests& columns) {
  const std::size_t n = from.size();
  for (std::size_t i = 0; i < n; i += kWideGroup) {
    const SamplePoints* band = bands.to;
    std::size_t first = i - 2 * bands.gap;  // the band's index of the group's first candidate
    if (i < 2 * bands.gap)
      band = bands.front, first = i;
    else if (i >= bands.back_from)
      band = bands.back, first -= bands.back_rank;
    offsets_of_group<kColumns>(from, band->x.data() + first, band->y.data() + first, band->z.data() + first, i,
                               std::min(n - i, kWideGroup), bands.gap, offset, columns);
  }
}
MESHQA_AVX512_WARNINGS_ON

std::size_t offsets_sse2(const SamplePoints& from, const SamplePoints& padded, std::size_t begin, std::size_t end,
                         std::size_t gap, std::uint32_t* offset) {
  const std::size_t span = 4 * gap + 1;
  const __m128d one = _mm_set1_pd(1.0), infinity = _mm_set1_pd(kInfinity);
  std::size_t i = begin;
  for (; i + kGroup <= end; i += kGroup) {
    __m128d best[4], at[4], q[4][3];
    for (std::size_t r = 0; r < 4; ++r) {
      best[r] = infinity;
      at[r] = _mm_setzero_pd();
      q[r][0] = _mm_loadu_pd(&from.x[i + 2 * r]);
      q[r][1] = _mm_loadu_pd(&from.y[i + 2 * r]);
      q[r][2] = _mm_loadu_pd(&from.z[i + 2 * r]);
    }
    __m128d t = _mm_setzero_pd();
    for (std::size_t k = 0; k < span; ++k, t = _mm_add_pd(t, one))
      for (std::size_t r = 0; r < 4; ++r) {
        const std::size_t j = i + k + 2 * r;
        const __m128d dx = _mm_sub_pd(_mm_loadu_pd(&padded.x[j]), q[r][0]);
        const __m128d dy = _mm_sub_pd(_mm_loadu_pd(&padded.y[j]), q[r][1]);
        const __m128d dz = _mm_sub_pd(_mm_loadu_pd(&padded.z[j]), q[r][2]);
        const __m128d d2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
        const __m128d closer = _mm_cmplt_pd(d2, best[r]);
        best[r] = _mm_min_pd(d2, best[r]);
        at[r] = _mm_or_pd(_mm_and_pd(closer, t), _mm_andnot_pd(closer, at[r]));
      }
    for (std::size_t r = 0; r < 4; ++r) {
      const __m128i two = _mm_cvttpd_epi32(at[r]);  // in the low two 32-bit lanes
      offset[i + 2 * r] = static_cast<std::uint32_t>(_mm_cvtsi128_si32(two));
      offset[i + 2 * r + 1] = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_srli_si128(two, 4)));
    }
  }
  return i;
}

#endif

std::size_t window_offsets(RankPairing::Kernel kernel, const SamplePoints& from, const SamplePoints& padded,
                           std::size_t begin, std::size_t end, std::size_t gap, std::uint32_t* offset) {
#ifdef MESHQA_X86_KERNELS
  static const bool avx = __builtin_cpu_supports("avx");
  if ((kernel == RankPairing::Kernel::Widest || kernel == RankPairing::Kernel::Avx) && avx)
    return offsets_avx(from, padded, begin, end, gap, offset);
  if (kernel != RankPairing::Kernel::Scalar) return offsets_sse2(from, padded, begin, end, gap, offset);
#endif
  (void)kernel, (void)from, (void)padded, (void)end, (void)gap, (void)offset;
  return begin;
}

// g, which sets the pairing's rank windows: 2g either side.
std::size_t gap_between(const SamplePoints& from, const SamplePoints& to) {
  return from.size() > to.size() ? from.size() - to.size() : to.size() - from.size();
}

#ifdef MESHQA_X86_KERNELS
bool widest_is_avx512(RankPairing::Kernel kernel) {
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  return kernel == RankPairing::Kernel::Widest && avx512;
}
#endif

// `values` with `front` +∞ before and `back` after.
void pad(const SampleArray& values, std::size_t front, std::size_t back, SampleArray& padded) {
  pad_part(values, 0, values.size(), front, front + values.size() + back, padded);
}

// The kernels' offsets of queries 0 .. done-1 made ranks of `to`. A query whose
// window lies inside `to` read no padding, so its offset is its answer, even where
// every distance is +∞ (offset 0 is the window's first rank, as in the scan). Near
// the ends the lanes read padding; where one kept an offset outside the clipped
// window (every real distance at +∞), or a query lies past last + 2g (MEPP clips its
// window to the last rank), the scan answers.
void offsets_to_ranks(const SamplePoints& from, const SamplePoints& to, std::size_t gap, std::size_t done,
                      std::vector<std::uint32_t>& pair) {
  const std::size_t last = to.size() - 1;
  const std::size_t inside_begin = std::min(2 * gap, done);
  const std::size_t inside_end = last >= 2 * gap ? std::clamp(last - 2 * gap + 1, inside_begin, done) : inside_begin;
  auto clipped = [&](std::size_t i) {
    const Window w = window_of(i, gap, to.size());
    const std::size_t j = i + pair[i] - 2 * gap;  // may wrap below 0; then it fails the test
    pair[i] = j >= w.lo && j <= w.hi ? static_cast<std::uint32_t>(j) : scan(from, i, to, gap);
  };
  for (std::size_t i = 0; i < inside_begin; ++i) clipped(i);
  for (std::size_t i = inside_begin; i < inside_end; ++i) pair[i] += static_cast<std::uint32_t>(i - 2 * gap);
  for (std::size_t i = inside_end; i < done; ++i) clipped(i);
}

}  // namespace

void RankPairing::pair(const SamplePoints& from, const SamplePoints& to, std::vector<std::uint32_t>& pair) {
  const std::size_t n = from.size();
  const std::size_t gap = gap_between(from, to);
  pair.resize(n);
#ifdef MESHQA_X86_KERNELS
  if (widest_is_avx512(kernel_)) {
    offsets_avx512<false>(from, make_bands(from, to, gap, front_, back_), pair.data(), ColumnBests{});
    offsets_to_ranks(from, to, gap, n, pair);
    return;
  }
#endif
  // Padded rank i is rank i − 2g of `to`, where query i's window starts; the kernels
  // read up to 4g + kWideGroup ranks past the last query.
  pad(to.x, 2 * gap, 4 * gap + kWideGroup, padded_.x);
  pad(to.y, 2 * gap, 4 * gap + kWideGroup, padded_.y);
  pad(to.z, 2 * gap, 4 * gap + kWideGroup, padded_.z);
  const std::size_t done = window_offsets(kernel_, from, padded_, 0, n, gap, pair.data());
  offsets_to_ranks(from, to, gap, done, pair);
  for (std::size_t i = done; i < n; ++i) pair[i] = scan(from, i, to, gap);
}

void RankPairing::pair_both(const SamplePoints& x, const SamplePoints& y, std::vector<std::uint32_t>& x_to_y,
                            std::vector<std::uint32_t>& y_to_x) {
#ifdef MESHQA_X86_KERNELS
  if (widest_is_avx512(kernel_)) {
    const std::size_t n = x.size(), m = y.size(), gap = gap_between(x, y);
    // Columns from −2g (the first group's first) to n + 2g + 22 (the last group's
    // last block).
    const std::size_t below = 2 * gap, size = below + n + 2 * gap + 3 * kWideGroup;
    column_value_.resize(size);
    fill_infinity(column_value_.data(), size);
    column_row_.resize(size);  // written wherever a value is
    const ColumnBests columns{column_value_.data() + below, column_row_.data() + below};
    x_to_y.resize(n);
    offsets_avx512<true>(x, make_bands(x, y, gap, front_, back_), x_to_y.data(), columns);
    offsets_to_ranks(x, y, gap, n, x_to_y);
    // A column that met only +∞ has no row; the scan answers it.
    y_to_x.resize(m);
    for (std::size_t j = 0; j < m; ++j)
      y_to_x[j] = columns.value[j] < kInfinity ? static_cast<std::uint32_t>(columns.row[j]) : scan(y, j, x, gap);
    return;
  }
#endif
  pair(x, y, x_to_y);
  pair(y, x, y_to_x);
}

}  // namespace meshqa
