// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/app_options.h"

#include <cmath>
#include <functional>
#include <vector>

namespace meshqa::viewer {
namespace {

bool parse_size(const QString& text, QSize& size) {
  const QStringList parts = text.split(QLatin1Char('x'));
  if (parts.size() != 2) return false;
  bool ok_w = false, ok_h = false;
  const int w = parts[0].toInt(&ok_w), h = parts[1].toInt(&ok_h);
  if (!ok_w || !ok_h || w < 64 || h < 64 || w > 8192 || h > 8192) return false;
  size = QSize(w, h);
  return true;
}

bool parse_int(const QString& text, int lo, int hi, int& out) {
  bool ok = false;
  const int v = text.toInt(&ok);
  if (!ok || v < lo || v > hi) return false;
  out = v;
  return true;
}

}  // namespace

QString usage_text() {
  return QStringLiteral(
      "Usage: meshqa-viewer [options] [REFERENCE [DISTORTED]]\n"
      "\n"
      "Opens meshes (OFF, OBJ, PLY, STL) for side-by-side comparison with every metric.\n"
      "\n"
      "View:\n"
      "  --layout single|pair|compare   panes: distorted | reference, distorted | and the map\n"
      "  --map METRIC[:MAP]             show a metric's per-vertex map (e.g. hausdorff)\n"
      "  --maps FILE.json               per-vertex values of your own, offered as the metric user-maps\n"
      "  --title TEXT                   the window's title\n"
      "  --colormap viridis|coolwarm|mepp\n"
      "  --reversed                     reverse the colour map\n"
      "  --range automatic|shared|percentile\n"
      "                                 colour range: each pane's min-max, one for all, or\n"
      "                                 each pane's percentiles (outliers in the end colours)\n"
      "  --clamp-percent P              the percentile range's p (default 1: 1st to 99th)\n"
      "  --log-scale                    colour by the logarithm of the values\n"
      "  --colour-all                   colour the reference and distorted panes too\n"
      "  --shading flat|smooth|wireframe\n"
      "  --turn DEGREES                 turn the camera around the vertical axis\n"
      "  --preview STRENGTH             move the smoothing slider there: a live preview, with its metrics\n"
      "  --pick VERTEX                  pick a vertex of the distorted mesh: marked, and read out\n"
      "  --no-lighting                  show map colours unshaded\n"
      "  --samples N                    multisampling, 0 to 16 (default 4; 0 on software\n"
      "                                 OpenGL such as llvmpipe, except for screenshots)\n"
      "  --session FILE                 open a saved session\n"
      "\n"
      "Headless (run under a display, e.g. xvfb-run -a -s \"-screen 0 1280x1024x24\"):\n"
      "  --screenshot FILE.png          render, write the picture and exit\n"
      "  --window                       picture of the whole window, panels included\n"
      "  --scale N                      the panes alone, without title bars, at N times their size\n"
      "  --colour-bar FILE              also write the map's colour bar (.pdf, or .png at 3x)\n"
      "  --size WxH                     size of the picture (or the benchmark window)\n"
      "  --timeout SECONDS              give up waiting for loads and metrics (default 600)\n"
      "  --benchmark-fps MESH           measure frame rates on MESH and exit\n"
      "  --subdivide N                  Loop-subdivide the benchmark mesh N times first\n"
      "  --frames N                     frames per measurement (default 40)\n"
      "  --proxy-triangles N            size of the motion proxy (default 50000)\n"
      "  --benchmark-live MESH          time slider releases → preview → metric rows on MESH\n");
}

int choose_samples(const AppOptions& options, const QString& renderer) {
  if (options.samples >= 0) return options.samples;
  if (!options.screenshot.isEmpty()) return 4;
  return MeshView::is_software_renderer(renderer) ? 0 : 4;
}

namespace {

// Applies one option's value; returns why the value is wrong, or nothing.
using Apply = std::function<std::optional<QString>(AppOptions&, const QString&)>;

struct OptionSpec {
  const char* name;
  bool takes_value;
  Apply apply;
};

std::optional<QString> wrong(const char* option, const QString& value, const char* expected) {
  return QStringLiteral("%1: '%2' is not %3").arg(QLatin1String(option), value, QLatin1String(expected));
}

Apply int_option(const char* name, int lo, int hi, int AppOptions::*field, const char* expected) {
  return [=](AppOptions& o, const QString& v) -> std::optional<QString> {
    if (!parse_int(v, lo, hi, o.*field)) return wrong(name, v, expected);
    return std::nullopt;
  };
}

// An option naming one value of an enumeration; from_key(text) gives the value or
// nothing.
template <class T, class FromKey>
Apply key_option(const char* name, std::optional<T> AppOptions::*field, FromKey from_key, const char* expected) {
  return [=](AppOptions& o, const QString& v) -> std::optional<QString> {
    o.*field = from_key(v);
    return o.*field ? std::nullopt : wrong(name, v, expected);
  };
}

Apply flag_option(bool AppOptions::*field) {
  return [=](AppOptions& o, const QString&) -> std::optional<QString> {
    o.*field = true;
    return std::nullopt;
  };
}

Apply text_option(QString AppOptions::*field) {
  return [=](AppOptions& o, const QString& v) -> std::optional<QString> {
    o.*field = v;
    return std::nullopt;
  };
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = {
      {"--window", false, flag_option(&AppOptions::whole_window)},
      {"--reversed", false, flag_option(&AppOptions::reversed)},
      {"--no-lighting", false, flag_option(&AppOptions::no_lighting)},
      {"--log-scale", false, flag_option(&AppOptions::log_scale)},
      {"--clamp-percent", true, int_option("--clamp-percent", 0, 49, &AppOptions::clamp_percent, "a percent in 0..49")},
      {"--colour-all", false, flag_option(&AppOptions::colour_all)},
      {"--map", true, text_option(&AppOptions::map)},
      {"--maps", true, text_option(&AppOptions::maps_file)},
      {"--title", true, text_option(&AppOptions::title)},
      {"--screenshot", true, text_option(&AppOptions::screenshot)},
      {"--session", true, text_option(&AppOptions::session)},
      {"--benchmark-fps", true, text_option(&AppOptions::benchmark_mesh)},
      {"--benchmark-live", true, text_option(&AppOptions::live_mesh)},
      {"--layout", true, key_option("--layout", &AppOptions::layout, layout_from_key, "single, pair or compare")},
      {"--colormap", true,
       key_option(
           "--colormap", &AppOptions::colormap, [](const QString& v) { return colormap_from_key(v.toStdString()); },
           "viridis, coolwarm or mepp")},
      {"--shading", true, key_option("--shading", &AppOptions::shading, shading_from_key, "flat, smooth or wireframe")},
      {"--range", true,
       key_option(
           "--range", &AppOptions::range,
           [](const QString& v) {  // a fixed range is set from the menu, with its bounds
             const std::optional<RangeMode> mode = range_mode_from_key(v.toStdString());
             return mode == RangeMode::Fixed ? std::nullopt : mode;
           },
           "automatic or shared")},
      {"--scale", true, int_option("--scale", 1, 8, &AppOptions::scale, "a whole number from 1 to 8")},
      {"--colour-bar", true, text_option(&AppOptions::colour_bar)},
      {"--pick", true, int_option("--pick", 0, 2147483647, &AppOptions::pick, "a vertex index")},
      {"--preview", true,
       [](AppOptions& o, const QString& v) -> std::optional<QString> {
         bool ok = false;
         o.preview = v.toDouble(&ok);
         return ok && std::isfinite(o.preview) && o.preview >= 0 ? std::nullopt
                                                                 : wrong("--preview", v, "a strength of 0 or more");
       }},
      {"--turn", true,
       [](AppOptions& o, const QString& v) -> std::optional<QString> {
         bool ok = false;
         o.turn_degrees = v.toFloat(&ok);
         return ok && std::isfinite(o.turn_degrees) ? std::nullopt : wrong("--turn", v, "a number of degrees");
       }},
      {"--size", true,
       [](AppOptions& o, const QString& v) -> std::optional<QString> {
         return parse_size(v, o.size) ? std::nullopt : wrong("--size", v, "WIDTHxHEIGHT (64 to 8192)");
       }},
      {"--timeout", true, int_option("--timeout", 1, 86400, &AppOptions::timeout_s, "1 to 86400")},
      {"--subdivide", true, int_option("--subdivide", 0, 6, &AppOptions::subdivide, "0 to 6")},
      {"--frames", true, int_option("--frames", 1, 10000, &AppOptions::frames, "1 to 10000")},
      {"--proxy-triangles", true,
       int_option("--proxy-triangles", 1000, 100000000, &AppOptions::proxy_triangles, "1000 to 100000000")},
      {"--samples", true, int_option("--samples", 0, 16, &AppOptions::samples, "0 to 16")},
  };
  return table;
}

const OptionSpec* find_option(const QString& name) {
  for (const OptionSpec& spec : option_table())
    if (name == QLatin1String(spec.name)) return &spec;
  return nullptr;
}

// Combinations that cannot work, checked once every option is known.
std::optional<QString> check_combination(const AppOptions& o) {
  if (o.files.size() > 2) return QStringLiteral("at most two meshes: REFERENCE [DISTORTED]");
  if (!o.screenshot.isEmpty() && o.files.isEmpty() && o.session.isEmpty())
    return QStringLiteral("--screenshot needs a mesh to show");
  // One mesh compares with itself until a preview makes a distorted side.
  if (!o.map.isEmpty() && o.files.size() == 1 && o.session.isEmpty() && o.preview < 0)
    return QStringLiteral("--map needs a reference and a distorted mesh (or --preview)");
  return std::nullopt;
}

}  // namespace

std::optional<AppOptions> parse_options(const QStringList& arguments, QString* error, bool* help) {
  AppOptions o;
  *help = false;
  for (int i = 0; i < arguments.size(); ++i) {
    const QString& a = arguments[i];
    if (a == QLatin1String("--help") || a == QLatin1String("-h")) {
      *help = true;
      return o;
    }
    if (!a.startsWith(QLatin1String("--"))) {
      o.files << a;
      continue;
    }
    const OptionSpec* spec = find_option(a);
    if (!spec) {
      *error = QStringLiteral("unknown option %1 (see --help)").arg(a);
      return std::nullopt;
    }
    if (spec->takes_value && i + 1 >= arguments.size()) {
      *error = QStringLiteral("%1 needs a value").arg(a);
      return std::nullopt;
    }
    if (auto problem = spec->apply(o, spec->takes_value ? arguments[++i] : QString())) {
      *error = *problem;
      return std::nullopt;
    }
  }
  if (auto problem = check_combination(o)) {
    *error = *problem;
    return std::nullopt;
  }
  return o;
}

}  // namespace meshqa::viewer
