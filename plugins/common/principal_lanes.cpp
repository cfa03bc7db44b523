// SPDX-License-Identifier: GPL-3.0-or-later
#include "principal_lanes.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "x86_lanes.h"

namespace meshqa {
namespace {

// Newton steps for cos φ from 1: its error falls 0.13, 0.036, 2.6e-3, 1.3e-5, 3.6e-10;
// the polish below takes it to full precision.
constexpr int kSeedSteps = 4;
constexpr int kPolishSteps = 3;
constexpr double kHalfSqrt3 = 0.86602540378443864676;

struct Tensor {
  double xx, xy, xz, yy, yz, zz;
};

// xᵀ T y.
double form(const Tensor& t, const double* x, const double* y) {
  return x[0] * (t.xx * y[0] + t.xy * y[1] + t.xz * y[2]) + x[1] * (t.xy * y[0] + t.yy * y[1] + t.yz * y[2]) +
         x[2] * (t.xz * y[0] + t.yz * y[1] + t.zz * y[2]);
}

void cross(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The seed of the most isolated eigenvalue (see the header) and half its distance to
// the nearer of the other two, which bounds the polish; false for T = λI.
bool isolated_seed(const Tensor& t, double& seed, double& reach) {
  const double m = (t.xx + t.yy + t.zz) / 3;
  const double a = t.xx - m, d = t.yy - m, f = t.zz - m;
  const double off = t.xy * t.xy + t.xz * t.xz + t.yz * t.yz;
  const double p2 = (a * a + d * d + f * f + 2 * off) / 6;
  seed = m;
  reach = 0;
  if (p2 == 0) return false;
  const double p = std::sqrt(p2);
  const double det = a * (d * f - t.yz * t.yz) - t.xy * (t.xy * f - t.yz * t.xz) + t.xz * (t.xy * t.yz - d * t.xz);
  const double r = det / (2 * p2 * p);
  const double target = std::abs(r) < 1 ? std::abs(r) : 1.0;  // |cos 3φ|, rounding kept in range
  double c = 1;
  for (int i = 0; i < kSeedSteps; ++i) {
    const double cc = c * c;
    c = c - ((4 * cc - 3) * c - target) / (12 * cc - 3);
  }
  const double s2 = 1 - c * c;
  const double s = s2 > 0 ? std::sqrt(s2) : 0.0;  // sin φ
  const double top = 2 * p * c;
  seed = det < 0 ? m - top : m + top;
  reach = p * (1.5 * c - kHalfSqrt3 * s);  // the gap is 2p (3c/2 − (√3/2) s)
  return true;
}

// Newton's method on the characteristic polynomial from the seed; the seed is kept
// if the iteration would leave its reach.
double polish(const Tensor& t, double seed, double reach) {
  const double e1 = t.xx + t.yy + t.zz;
  const double e2 = t.xx * t.yy - t.xy * t.xy + t.xx * t.zz - t.xz * t.xz + t.yy * t.zz - t.yz * t.yz;
  const double e3 =
      t.xx * (t.yy * t.zz - t.yz * t.yz) - t.xy * (t.xy * t.zz - t.yz * t.xz) + t.xz * (t.xy * t.yz - t.yy * t.xz);
  double r = seed;
  for (int i = 0; i < kPolishSteps; ++i) {
    const double f = ((r - e1) * r + e2) * r - e3;
    const double slope = (3 * r - 2 * e1) * r + e2;
    if (!(slope != 0)) break;
    r -= f / slope;
  }
  return std::abs(r - seed) <= reach ? r : seed;
}

// Unit eigenvector of T for the simple eigenvalue r: the longest cross product of
// two rows of T − rI.
void eigenvector(const Tensor& t, double r, double* e) {
  const double rows[3][3] = {{t.xx - r, t.xy, t.xz}, {t.xy, t.yy - r, t.yz}, {t.xz, t.yz, t.zz - r}};
  double best[3] = {0, 0, 0}, best_norm = 0;
  for (auto [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}}) {
    double c[3];
    cross(rows[i], rows[j], c);
    const double n = dot(c, c);
    if (n > best_norm) best_norm = n, best[0] = c[0], best[1] = c[1], best[2] = c[2];
  }
  if (!(best_norm > 0)) {
    e[0] = 1, e[1] = 0, e[2] = 0;
    return;
  }
  const double s = 1 / std::sqrt(best_norm);
  e[0] = best[0] * s, e[1] = best[1] * s, e[2] = best[2] * s;
}

// The two eigenvalues of T restricted to the plane orthogonal to the unit vector e.
void eigenvalues_across(const Tensor& t, const double* e, double& big, double& small) {
  const double ax = std::abs(e[0]), ay = std::abs(e[1]), az = std::abs(e[2]);
  const double along[3] = {ax <= ay && ax <= az ? 1.0 : 0.0, !(ax <= ay && ax <= az) && ay <= az ? 1.0 : 0.0,
                           !(ax <= ay && ax <= az) && !(ay <= az) ? 1.0 : 0.0};
  double u[3], w[3];
  cross(e, along, u);
  const double s = 1 / std::sqrt(dot(u, u));
  u[0] = u[0] * s, u[1] = u[1] * s, u[2] = u[2] * s;
  cross(e, u, w);
  const double a = form(t, u, u), b = form(t, u, w), d = form(t, w, w);
  const double mid = 0.5 * (a + d), half = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  big = mid + std::copysign(half, mid);
  small = big != 0 ? (a * d - b * b) / big : 0.0;
}

// The value for a tensor whose largest entry lies in [1, 2) (or that has none).
double scaled_principal(const Tensor& t) {
  double seed, reach;
  if (!isolated_seed(t, seed, reach)) return std::abs(seed);
  const double r = polish(t, seed, reach);
  double e[3], big, small;
  eigenvector(t, r, e);
  eigenvalues_across(t, e, big, small);
  const double m0 = std::abs(r), m1 = std::abs(big), m2 = std::abs(small);
  double least = m0;
  if (m1 < least) least = m1;
  if (m2 < least) least = m2;
  return 0.5 * (m0 + m1 + m2 - least);
}

// The value for a tensor scaled by 2^−e so that its largest entry lies in [1, 2),
// times 2^e: the terms of degree three neither overflow nor underflow, and scaling by
// a power of two changes no other bit.
double principal_scalar(const Tensor& raw) {
  const double largest = std::max(
      {std::abs(raw.xx), std::abs(raw.xy), std::abs(raw.xz), std::abs(raw.yy), std::abs(raw.yz), std::abs(raw.zz)});
  const int e = largest > 0 && std::isfinite(largest) ? std::ilogb(largest) : 0;
  const Tensor t{std::scalbn(raw.xx, -e), std::scalbn(raw.xy, -e), std::scalbn(raw.xz, -e),
                 std::scalbn(raw.yy, -e), std::scalbn(raw.yz, -e), std::scalbn(raw.zz, -e)};
  return std::scalbn(scaled_principal(t), e);
}

#ifdef MESHQA_X86_KERNELS
MESHQA_AVX512_WARNINGS_OFF

#define LANE MESHQA_LANES __attribute__((always_inline)) inline

LANE __m512d add(__m512d a, __m512d b) { return _mm512_add_pd(a, b); }
LANE __m512d sub(__m512d a, __m512d b) { return _mm512_sub_pd(a, b); }
LANE __m512d mul(__m512d a, __m512d b) { return _mm512_mul_pd(a, b); }
LANE __m512d div(__m512d a, __m512d b) { return _mm512_div_pd(a, b); }
LANE __m512d splat(double x) { return _mm512_set1_pd(x); }
LANE __m512d magnitude(__m512d x) { return _mm512_andnot_pd(splat(-0.0), x); }
LANE __mmask8 less(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
LANE __mmask8 at_most(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
LANE __mmask8 greater(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
// C++'s a != b: true for NaN.
LANE __mmask8 unequal(__m512d a, __m512d b) { return _mm512_cmp_pd_mask(a, b, _CMP_NEQ_UQ); }
// mask ? a : b
LANE __m512d pick(__mmask8 mask, __m512d a, __m512d b) { return _mm512_mask_mov_pd(b, mask, a); }

struct Lanes {
  __m512d xx, xy, xz, yy, yz, zz;
};

struct Vec {
  __m512d x, y, z;
};

LANE Vec cross(const Vec& a, const Vec& b) {
  return {sub(mul(a.y, b.z), mul(a.z, b.y)), sub(mul(a.z, b.x), mul(a.x, b.z)), sub(mul(a.x, b.y), mul(a.y, b.x))};
}

LANE __m512d dot(const Vec& a, const Vec& b) { return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z)); }

LANE Vec scaled(const Vec& a, __m512d s) { return {mul(a.x, s), mul(a.y, s), mul(a.z, s)}; }

LANE __m512d form(const Lanes& t, const Vec& x, const Vec& y) {
  const __m512d rx = add(add(mul(t.xx, y.x), mul(t.xy, y.y)), mul(t.xz, y.z));
  const __m512d ry = add(add(mul(t.xy, y.x), mul(t.yy, y.y)), mul(t.yz, y.z));
  const __m512d rz = add(add(mul(t.xz, y.x), mul(t.yz, y.y)), mul(t.zz, y.z));
  return add(add(mul(x.x, rx), mul(x.y, ry)), mul(x.z, rz));
}

// isolated_seed in lanes; `isotropic` marks the lanes where it returns false.
LANE void isolated_seed(const Lanes& t, __m512d& seed, __m512d& reach, __mmask8& isotropic) {
  const __m512d m = div(add(add(t.xx, t.yy), t.zz), splat(3));
  const __m512d a = sub(t.xx, m), d = sub(t.yy, m), f = sub(t.zz, m);
  const __m512d off = add(add(mul(t.xy, t.xy), mul(t.xz, t.xz)), mul(t.yz, t.yz));
  const __m512d p2 = div(add(add(add(mul(a, a), mul(d, d)), mul(f, f)), mul(splat(2), off)), splat(6));
  isotropic = _mm512_cmp_pd_mask(p2, _mm512_setzero_pd(), _CMP_EQ_OQ);
  const __m512d p = _mm512_sqrt_pd(p2);
  const __m512d det = add(sub(mul(a, sub(mul(d, f), mul(t.yz, t.yz))), mul(t.xy, sub(mul(t.xy, f), mul(t.yz, t.xz)))),
                          mul(t.xz, sub(mul(t.xy, t.yz), mul(d, t.xz))));
  const __m512d r = magnitude(div(det, mul(mul(splat(2), p2), p)));
  const __m512d target = pick(less(r, splat(1)), r, splat(1));
  __m512d c = splat(1);
  for (int i = 0; i < kSeedSteps; ++i) {
    const __m512d cc = mul(c, c);
    c = sub(c, div(sub(mul(sub(mul(splat(4), cc), splat(3)), c), target), sub(mul(splat(12), cc), splat(3))));
  }
  const __m512d s2 = sub(splat(1), mul(c, c));
  const __m512d s = _mm512_maskz_mov_pd(greater(s2, _mm512_setzero_pd()), _mm512_sqrt_pd(s2));
  const __m512d top = mul(mul(splat(2), p), c);
  seed = pick(less(det, _mm512_setzero_pd()), sub(m, top), add(m, top));
  seed = pick(isotropic, m, seed);
  reach = mul(p, sub(mul(splat(1.5), c), mul(splat(kHalfSqrt3), s)));
}

LANE __m512d polish(const Lanes& t, __m512d seed, __m512d reach) {
  const __m512d e1 = add(add(t.xx, t.yy), t.zz);
  const __m512d e2 =
      sub(add(sub(add(sub(mul(t.xx, t.yy), mul(t.xy, t.xy)), mul(t.xx, t.zz)), mul(t.xz, t.xz)), mul(t.yy, t.zz)),
          mul(t.yz, t.yz));
  const __m512d e3 =
      add(sub(mul(t.xx, sub(mul(t.yy, t.zz), mul(t.yz, t.yz))), mul(t.xy, sub(mul(t.xy, t.zz), mul(t.yz, t.xz)))),
          mul(t.xz, sub(mul(t.xy, t.yz), mul(t.yy, t.xz))));
  __m512d r = seed;
  __mmask8 going = 0xff;  // the lanes that have not met a zero slope (the scalar loop's break)
  for (int i = 0; i < kPolishSteps; ++i) {
    const __m512d f = sub(mul(add(mul(sub(r, e1), r), e2), r), e3);
    const __m512d slope = add(mul(sub(mul(splat(3), r), mul(splat(2), e1)), r), e2);
    going = going & unequal(slope, _mm512_setzero_pd());
    r = _mm512_mask_sub_pd(r, going, r, div(f, slope));
  }
  return pick(at_most(magnitude(sub(r, seed)), reach), r, seed);
}

LANE Vec eigenvector(const Lanes& t, __m512d r) {
  const Vec rows[3] = {{sub(t.xx, r), t.xy, t.xz}, {t.xy, sub(t.yy, r), t.yz}, {t.xz, t.yz, sub(t.zz, r)}};
  const __m512d zero = _mm512_setzero_pd();
  Vec best{zero, zero, zero};
  __m512d best_norm = zero;
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (const auto& pair : pairs) {
    const Vec c = cross(rows[pair[0]], rows[pair[1]]);
    const __m512d n = dot(c, c);
    const __mmask8 longer = greater(n, best_norm);
    best = {pick(longer, c.x, best.x), pick(longer, c.y, best.y), pick(longer, c.z, best.z)};
    best_norm = pick(longer, n, best_norm);
  }
  const __mmask8 found = greater(best_norm, zero);
  const Vec e = scaled(best, div(splat(1), _mm512_sqrt_pd(best_norm)));
  return {pick(found, e.x, splat(1)), pick(found, e.y, zero), pick(found, e.z, zero)};
}

LANE void eigenvalues_across(const Lanes& t, const Vec& e, __m512d& big, __m512d& small) {
  const __m512d ax = magnitude(e.x), ay = magnitude(e.y), az = magnitude(e.z);
  const __mmask8 on_x = at_most(ax, ay) & at_most(ax, az);
  const __mmask8 y_le_z = at_most(ay, az);
  const __mmask8 on_y = static_cast<__mmask8>(~on_x & y_le_z), on_z = static_cast<__mmask8>(~on_x & ~y_le_z);
  const __m512d one = splat(1);
  const Vec along{_mm512_maskz_mov_pd(on_x, one), _mm512_maskz_mov_pd(on_y, one), _mm512_maskz_mov_pd(on_z, one)};
  Vec u = cross(e, along);
  u = scaled(u, div(one, _mm512_sqrt_pd(dot(u, u))));
  const Vec w = cross(e, u);
  const __m512d a = form(t, u, u), b = form(t, u, w), d = form(t, w, w);
  const __m512d mid = mul(splat(0.5), add(a, d));
  const __m512d half = _mm512_sqrt_pd(add(mul(mul(splat(0.25), sub(a, d)), sub(a, d)), mul(b, b)));
  const __m512d sign = splat(-0.0);
  big = add(mid, _mm512_or_pd(_mm512_andnot_pd(sign, half), _mm512_and_pd(sign, mid)));
  small = _mm512_maskz_mov_pd(unequal(big, _mm512_setzero_pd()), div(sub(mul(a, d), mul(b, b)), big));
}

LANE __m512d principal_lanes(const Lanes& t) {
  __m512d seed, reach;
  __mmask8 isotropic;
  isolated_seed(t, seed, reach, isotropic);
  const __m512d r = polish(t, seed, reach);
  __m512d big, small;
  eigenvalues_across(t, eigenvector(t, r), big, small);
  const __m512d m0 = magnitude(r), m1 = magnitude(big), m2 = magnitude(small);
  __m512d least = m0;
  least = pick(less(m1, least), m1, least);
  least = pick(less(m2, least), m2, least);
  const __m512d value = mul(splat(0.5), sub(add(add(m0, m1), m2), least));
  return pick(isotropic, magnitude(seed), value);
}

// principal_scalar's scaling in lanes: getexp is ilogb, scalef is scalbn.
LANE __m512d scaled_lanes(const Lanes& raw) {
  const __m512d entries[6] = {raw.xx, raw.xy, raw.xz, raw.yy, raw.yz, raw.zz};
  __m512d largest = magnitude(entries[0]);
  for (int k = 1; k < 6; ++k) largest = pick(less(largest, magnitude(entries[k])), magnitude(entries[k]), largest);
  const __mmask8 usable = greater(largest, _mm512_setzero_pd()) & less(largest, splat(HUGE_VAL));
  const __m512d e = _mm512_maskz_mov_pd(usable, _mm512_getexp_pd(largest));
  const __m512d down = sub(_mm512_setzero_pd(), e);
  const Lanes t{_mm512_scalef_pd(raw.xx, down), _mm512_scalef_pd(raw.xy, down), _mm512_scalef_pd(raw.xz, down),
                _mm512_scalef_pd(raw.yy, down), _mm512_scalef_pd(raw.yz, down), _mm512_scalef_pd(raw.zz, down)};
  return _mm512_scalef_pd(principal_lanes(t), e);
}

// The whole groups of eight; returns how many tensors it did.
MESHQA_LANES std::size_t principals_avx512(const SymmetricTensors& t, double* out) {
  std::size_t i = 0;
  for (; i + 8 <= t.n; i += 8) {
    const Lanes lanes{_mm512_loadu_pd(t.xx + i), _mm512_loadu_pd(t.xy + i), _mm512_loadu_pd(t.xz + i),
                      _mm512_loadu_pd(t.yy + i), _mm512_loadu_pd(t.yz + i), _mm512_loadu_pd(t.zz + i)};
    _mm512_storeu_pd(out + i, scaled_lanes(lanes));
  }
  return i;
}

#undef LANE
MESHQA_AVX512_WARNINGS_ON
#endif

}  // namespace

double mean_absolute_principal(double xx, double xy, double xz, double yy, double yz, double zz) {
  return principal_scalar({xx, xy, xz, yy, yz, zz});
}

void mean_absolute_principals(const SymmetricTensors& t, double* out, PrincipalKernel kernel) {
  std::size_t done = 0;
#ifdef MESHQA_X86_KERNELS
  if (kernel == PrincipalKernel::Widest && processor_has_avx512_lanes()) done = principals_avx512(t, out);
#else
  (void)kernel;
#endif
  for (std::size_t i = done; i < t.n; ++i)
    out[i] = principal_scalar({t.xx[i], t.xy[i], t.xz[i], t.yy[i], t.yz[i], t.zz[i]});
}

}  // namespace meshqa
