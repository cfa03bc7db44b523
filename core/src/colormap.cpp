// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/colormap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshqa {
namespace {

// matplotlib's viridis (van der Walt and Smith, CC0), every 8th of its 256 entries;
// linear interpolation between these stays within 2/255 of the full table.
constexpr float kViridisKnots[33][3] = {
    {0.267004f, 0.004874f, 0.329415f}, {0.277018f, 0.050344f, 0.375715f}, {0.282327f, 0.094955f, 0.417331f},
    {0.282884f, 0.135920f, 0.453427f}, {0.278826f, 0.175490f, 0.483397f}, {0.270595f, 0.214069f, 0.507052f},
    {0.258965f, 0.251537f, 0.524736f}, {0.244972f, 0.287675f, 0.537260f}, {0.229739f, 0.322361f, 0.545706f},
    {0.214298f, 0.355619f, 0.551184f}, {0.199430f, 0.387607f, 0.554642f}, {0.185556f, 0.418570f, 0.556753f},
    {0.172719f, 0.448791f, 0.557885f}, {0.160665f, 0.478540f, 0.558115f}, {0.149039f, 0.508051f, 0.557250f},
    {0.137770f, 0.537492f, 0.554906f}, {0.127568f, 0.566949f, 0.550556f}, {0.121148f, 0.592739f, 0.544641f},
    {0.120081f, 0.622161f, 0.534946f}, {0.130067f, 0.651384f, 0.521608f}, {0.153894f, 0.680203f, 0.504172f},
    {0.191090f, 0.708366f, 0.482284f}, {0.239374f, 0.735588f, 0.455688f}, {0.296479f, 0.761561f, 0.424223f},
    {0.360741f, 0.785964f, 0.387814f}, {0.430983f, 0.808473f, 0.346476f}, {0.506271f, 0.828786f, 0.300362f},
    {0.585678f, 0.846661f, 0.249897f}, {0.668054f, 0.861999f, 0.196293f}, {0.751884f, 0.874951f, 0.143228f},
    {0.835270f, 0.886029f, 0.102646f}, {0.916242f, 0.896091f, 0.100717f}, {0.993248f, 0.906157f, 0.143936f},
};

ColormapTable make_viridis() {
  ColormapTable table;
  for (int i = 0; i < kColormapSize; ++i) {
    const double x = i * 32.0 / (kColormapSize - 1);
    const int k = std::min(31, static_cast<int>(x));
    const float f = static_cast<float>(x - k);
    const float* a = kViridisKnots[k];
    const float* b = kViridisKnots[k + 1];
    table[i] = {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
  }
  return table;
}

// MEPP's "LUT_CourbureClust", the blue → cyan → yellow → red table of its curvature
// and MSDM components: piecewise linear in steps of 1/64, from dark blue (0, 0, 33/64)
// to dark red (33/64, 0, 0).
ColormapTable make_mepp_jet() {
  auto ramp = [](int k, int start) { return std::clamp((k - start) / 64.0, 0.0, 1.0); };
  ColormapTable table;
  for (int k = 0; k < kColormapSize; ++k) {
    const double r = k < 225 ? ramp(k, 95) : 1.0 - ramp(k, 224);
    const double g = k < 161 ? ramp(k, 31) : 1.0 - ramp(k, 160);
    const double b = k < 32 ? (33 + k) / 64.0 : 1.0 - ramp(k, 96);
    table[k] = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
  }
  return table;
}

// Moreland's smooth cool-warm diverging map ("Diverging Color Maps for Scientific
// Visualization", ISVC 2009): interpolation in his Msh space (polar CIELAB) from
// blue (59, 76, 192) through a neutral white to red (180, 4, 38).
struct Msh {
  double m, s, h;
};

double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

constexpr double kPi = 3.14159265358979323846;
constexpr double kWhite[3] = {0.95047, 1.0, 1.08883};  // D65

double lab_f(double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; }
double lab_f_inv(double t) { return t > 0.206893 ? t * t * t : (t - 16.0 / 116.0) / 7.787; }

Msh msh_from_srgb(double r8, double g8, double b8) {
  const double r = to_linear(r8 / 255), g = to_linear(g8 / 255), b = to_linear(b8 / 255);
  const double x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
  const double fx = lab_f(x / kWhite[0]), fy = lab_f(y / kWhite[1]), fz = lab_f(z / kWhite[2]);
  const double l = 116 * fy - 16, a = 500 * (fx - fy), bb = 200 * (fy - fz);
  const double m = std::sqrt(l * l + a * a + bb * bb);
  return {m, std::acos(l / m), std::atan2(bb, a)};
}

Rgb srgb_from_msh(const Msh& c) {
  const double l = c.m * std::cos(c.s), a = c.m * std::sin(c.s) * std::cos(c.h),
               bb = c.m * std::sin(c.s) * std::sin(c.h);
  const double fy = (l + 16) / 116, fx = fy + a / 500, fz = fy - bb / 200;
  const double x = kWhite[0] * lab_f_inv(fx), y = kWhite[1] * lab_f_inv(fy), z = kWhite[2] * lab_f_inv(fz);
  const double r = 3.2406 * x - 1.5372 * y - 0.4986 * z;
  const double g = -0.9689 * x + 1.8758 * y + 0.0415 * z;
  const double b = 0.0557 * x - 0.2040 * y + 1.0570 * z;
  auto out = [](double v) { return static_cast<float>(std::clamp(to_srgb(std::clamp(v, 0.0, 1.0)), 0.0, 1.0)); };
  return {out(r), out(g), out(b)};
}

// Hue for an unsaturated end, spun so the path does not bend through the
// complementary hue (Moreland's AdjustHue).
double adjust_hue(const Msh& saturated, double unsaturated_m) {
  if (saturated.m >= unsaturated_m) return saturated.h;
  const double spin = saturated.s * std::sqrt(unsaturated_m * unsaturated_m - saturated.m * saturated.m) /
                      (saturated.m * std::sin(saturated.s));
  return saturated.h > -kPi / 3 ? saturated.h + spin : saturated.h - spin;
}

Msh interpolate(Msh a, Msh b, double t) {
  if (a.s > 0.05 && b.s > 0.05 && std::abs(a.h - b.h) > kPi / 3) {
    const double mid = std::max({a.m, b.m, 88.0});
    if (t < 0.5) {
      b = {mid, 0, 0};
      t *= 2;
    } else {
      a = {mid, 0, 0};
      t = 2 * t - 1;
    }
  }
  if (a.s < 0.05 && b.s > 0.05) a.h = adjust_hue(b, a.m);
  if (b.s < 0.05 && a.s > 0.05) b.h = adjust_hue(a, b.m);
  return {a.m + t * (b.m - a.m), a.s + t * (b.s - a.s), a.h + t * (b.h - a.h)};
}

ColormapTable make_cool_warm() {
  const Msh cool = msh_from_srgb(59, 76, 192);
  const Msh warm = msh_from_srgb(180, 4, 38);
  ColormapTable table;
  for (int i = 0; i < kColormapSize; ++i)
    table[i] = srgb_from_msh(interpolate(cool, warm, i / double(kColormapSize - 1)));
  return table;
}

}  // namespace

const std::vector<ColormapInfo>& colormaps() {
  static const std::vector<ColormapInfo> all = {
      {ColormapId::Viridis, "viridis", "Viridis"},
      {ColormapId::CoolWarm, "coolwarm", "Cool-warm (diverging)"},
      {ColormapId::MeppJet, "mepp", "MEPP blue-red"},
  };
  return all;
}

const ColormapInfo& colormap_info(ColormapId id) {
  for (const auto& info : colormaps())
    if (info.id == id) return info;
  return colormaps().front();
}

std::optional<ColormapId> colormap_from_key(std::string_view key) {
  for (const auto& info : colormaps())
    if (key == info.key) return info.id;
  return std::nullopt;
}

const ColormapTable& colormap_table(ColormapId id) {
  static const ColormapTable viridis = make_viridis();
  static const ColormapTable cool_warm = make_cool_warm();
  static const ColormapTable mepp = make_mepp_jet();
  switch (id) {
    case ColormapId::Viridis:
      return viridis;
    case ColormapId::CoolWarm:
      return cool_warm;
    case ColormapId::MeppJet:
      return mepp;
  }
  return viridis;
}

Rgb colormap_sample(ColormapId id, double t, bool reversed) {
  if (!(t >= 0)) t = 0;  // also catches NaN
  t = std::min(t, 1.0);
  if (reversed) t = 1 - t;
  const ColormapTable& table = colormap_table(id);
  const double x = t * (kColormapSize - 1);
  const int k = std::min(kColormapSize - 2, static_cast<int>(x));
  const float f = static_cast<float>(x - k);
  const Rgb& a = table[k];
  const Rgb& b = table[k + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

std::vector<std::uint8_t> colormap_rgba8(ColormapId id) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(std::size_t{4} * kColormapSize);
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  for (const Rgb& c : colormap_table(id)) {
    bytes.push_back(byte(c.r));
    bytes.push_back(byte(c.g));
    bytes.push_back(byte(c.b));
    bytes.push_back(255);
  }
  return bytes;
}

const char* range_mode_key(RangeMode mode) {
  switch (mode) {
    case RangeMode::Automatic:
      return "automatic";
    case RangeMode::Fixed:
      return "fixed";
    case RangeMode::Shared:
      return "shared";
    case RangeMode::Percentile:
      return "percentile";
  }
  return "automatic";
}

std::optional<RangeMode> range_mode_from_key(std::string_view key) {
  for (RangeMode mode : {RangeMode::Automatic, RangeMode::Fixed, RangeMode::Shared, RangeMode::Percentile})
    if (key == range_mode_key(mode)) return mode;
  return std::nullopt;
}

ValueRange finite_range(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo > hi) return {0, 0};
  return {lo, hi};
}

ValueRange merge(const ValueRange& a, const ValueRange& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

ValueRange percentile_range(const std::vector<double>& values, double percent) {
  std::vector<double> finite;
  finite.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return {0, 0};
  const double p = std::isnan(percent) ? 0.0 : std::clamp(percent, 0.0, 50.0);
  const std::size_t n = finite.size();
  // Nearest rank: the smallest value with at least p % of the values at or below it.
  auto rank = [n](double share) {
    const auto r = static_cast<std::size_t>(std::ceil(share / 100.0 * static_cast<double>(n)));
    return std::min(n - 1, r == 0 ? 0 : r - 1);
  };
  const std::size_t lo_rank = rank(p);
  const std::size_t hi_rank = std::max(lo_rank, p == 0 ? n - 1 : rank(100.0 - p));
  std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(lo_rank), finite.end());
  const double lo = finite[lo_rank];
  std::nth_element(finite.begin() + static_cast<std::ptrdiff_t>(lo_rank),
                   finite.begin() + static_cast<std::ptrdiff_t>(hi_rank), finite.end());
  return {lo, finite[hi_rank]};
}

OutsideCounts count_outside(const std::vector<double>& values, const ValueRange& range) {
  OutsideCounts out;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    out.below += v < range.lo;
    out.above += v > range.hi;
  }
  return out;
}

}  // namespace meshqa
