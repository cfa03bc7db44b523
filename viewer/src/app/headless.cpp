// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/headless.h"

#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>
#include <QWindow>
#include <cmath>
#include <cstdio>
#include <set>

#include "app/app_options.h"
#include "app/main_window.h"
#include "document/save_file.h"
#include "panels/metric_panel.h"
#include "panels/smoothing_panel.h"
#include "render/compare_view.h"

namespace meshqa::viewer {
namespace {

QSize default_picture_size(const AppOptions& o) {
  if (o.size.isValid()) return o.size;
  if (o.whole_window) return {1600, 900};
  switch (o.layout.value_or(Layout::Compare)) {
    case Layout::Single:
      return {720, 620};
    case Layout::Pair:
      return {1200, 560};
    case Layout::Compare:
      return {1650, 560};
  }
  return {1650, 560};
}

}  // namespace

void say(const QString& text) { std::fprintf(stderr, "meshqa-viewer: %s\n", text.toLocal8Bit().constData()); }

bool select_map(MainWindow& window, const QString& spec, QString* error) {
  const QString metric = spec.section(QLatin1Char(':'), 0, 0);
  const QString map = spec.section(QLatin1Char(':'), 1);
  if (!window.metric_action(metric)) {
    *error = QStringLiteral("--map: no metric '%1' is loaded").arg(metric);
    return false;
  }
  const MetricResult* result = window.metrics().result(metric.toStdString());
  if (!result) {
    *error =
        QStringLiteral("--map: %1 has no result: %2").arg(metric, window.metrics().status_text(metric.toStdString()));
    return false;
  }
  if (!map.isEmpty() && !result->find_map(map.toStdString())) {
    *error = QStringLiteral("--map: %1 has no map '%2'").arg(metric, map);
    return false;
  }
  if (result->maps.empty()) {
    *error = QStringLiteral("--map: %1 gives no per-vertex map").arg(metric);
    return false;
  }
  window.metrics().select(metric, map);
  return true;
}

bool wait_exposed(QWidget& widget, int timeout_ms) {
  return wait_until([&] { return widget.windowHandle() && widget.windowHandle()->isExposed(); }, timeout_ms);
}

PixelStats pixel_stats(const QImage& image) {
  PixelStats stats;
  if (image.isNull()) return stats;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  std::set<unsigned> colours;
  double sum = 0, sum_sq = 0;
  std::size_t n = 0;
  for (int y = 0; y < rgb.height(); ++y) {
    const QRgb* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) {
      const QRgb c = line[x];
      colours.insert(((qRed(c) >> 3) << 10) | ((qGreen(c) >> 3) << 5) | (qBlue(c) >> 3));
      const double l = 0.299 * qRed(c) + 0.587 * qGreen(c) + 0.114 * qBlue(c);
      sum += l;
      sum_sq += l * l;
      ++n;
    }
  }
  const double mean = sum / static_cast<double>(n);
  stats.distinct_colours = static_cast<int>(colours.size());
  stats.luminance_stddev = std::sqrt(std::max(0.0, sum_sq / static_cast<double>(n) - mean * mean));
  return stats;
}

bool looks_blank(const QImage& image) {
  const PixelStats s = pixel_stats(image);
  return image.isNull() || s.distinct_colours < 16 || s.luminance_stddev < 2.0;
}

void turn_camera(MainWindow& window, float degrees) {
  if (degrees == 0) return;
  Camera camera = window.compare().shared_camera();
  camera.spin(degrees);
  window.compare().set_shared_camera(camera);
  window.compare().fit_all();  // the silhouette changed with the turn
}

void apply_view_options(MainWindow& window, const AppOptions& o) {
  if (o.layout) window.action(QStringLiteral("layout-%1").arg(layout_key(*o.layout)))->trigger();
  if (o.shading) window.action(QStringLiteral("shading-%1").arg(shading_key(*o.shading)))->trigger();
  if (o.colormap) window.action(QStringLiteral("colormap-%1").arg(colormap_info(*o.colormap).key))->trigger();
  if (o.reversed) window.action("reversed")->setChecked(true);
  if (o.no_lighting) window.action("lighting")->setChecked(false);
  if (o.clamp_percent >= 0) window.compare().set_clamp_percent(o.clamp_percent);
  if (o.range) window.action(QStringLiteral("range-%1").arg(range_mode_key(*o.range)))->trigger();
  if (o.log_scale) window.action("log-scale")->setChecked(true);
  if (o.colour_all) window.set_colour_all_panes(true);
}

namespace {

// Shows the window at the picture's size: the panes alone, or everything.
bool show_for_picture(MainWindow& window, const AppOptions& o) {
  apply_view_options(window, o);
  if (!o.whole_window) {
    for (QDockWidget* d : window.findChildren<QDockWidget*>()) d->hide();
    window.statusBar()->hide();
    window.menuBar()->hide();
  }
  window.resize(default_picture_size(o));
  window.show();
  return wait_exposed(window, 10000);
}

// Opens what the command line names and waits for every job; the exit code on
// failure, 0 otherwise.
int open_content(MainWindow& window, const AppOptions& o) {
  int opened = -1;
  QObject::connect(&window, &MainWindow::filesOpened, [&opened](int n) { opened = n; });
  QString error;
  if (!o.session.isEmpty() && !window.load_session(o.session, &error)) {
    say(error);
    return 1;
  }
  window.open_files(o.files);
  if (!window.jobs().wait_idle(o.timeout_s * 1000)) {
    say(QStringLiteral("timed out after %1 s waiting for the meshes and metrics").arg(o.timeout_s));
    return 3;
  }
  if (!o.files.isEmpty() && opened != o.files.size()) {
    say(QStringLiteral("not every mesh could be opened"));
    return 1;
  }
  turn_camera(window, o.turn_degrees);
  if (o.preview >= 0) {
    if (!window.smoothing().filter()) {
      say(QStringLiteral("--preview needs a smoothing filter plugin, and none is loaded"));
      return 2;
    }
    window.smoothing().set_strength(o.preview);
    const bool shown = wait_until(
        [&] {
          return window.preview_current() && window.metrics().pair().distorted == window.preview_mesh() &&
                 !window.metrics().busy();
        },
        o.timeout_s * 1000);
    if (!shown) {
      say(QStringLiteral("timed out after %1 s waiting for the preview and its metrics").arg(o.timeout_s));
      return 3;
    }
  }
  if (!o.map.isEmpty() && !select_map(window, o.map, &error)) {
    say(error);
    return 1;
  }
  if (o.pick >= 0) {
    const auto& mesh = window.compare().view(CompareView::DistortedPane)->geometry();
    if (!mesh || static_cast<std::size_t>(o.pick) >= mesh->vertex_count()) {
      say(QStringLiteral("--pick %1: the distorted mesh has no such vertex").arg(o.pick));
      return 1;
    }
    window.compare().pick_vertex(CompareView::DistortedPane, o.pick);
  }
  return 0;
}

}  // namespace

int run_screenshot(const PluginRegistry& registry, const AppOptions& o) {
  MainWindow window(registry);
  QObject::connect(&window, &MainWindow::logged, [](const QString& line, bool error) {
    if (error) say(line);
  });
  if (!show_for_picture(window, o)) {
    say(QStringLiteral("the window was never shown"));
    return 2;
  }
  if (const int code = open_content(window, o)) return code;
  // A few frames for the layout to settle and every view to draw.
  wait_until([] { return false; }, 300);
  const QImage image = o.whole_window ? grab_with_views(&window)
                       : o.scale > 0  ? window.compare().render_panes(o.scale)
                                      : window.compare().grab_layout();
  if (image.isNull() || looks_blank(image)) {
    say(QStringLiteral("rendering produced an empty picture; %1 not written").arg(o.screenshot));
    return 4;
  }
  if (QString error; !save_png(image, o.screenshot, &error)) {
    say(QStringLiteral("cannot write %1: %2").arg(o.screenshot, error));
    return 1;
  }
  std::printf("%s: %dx%d\n", o.screenshot.toLocal8Bit().constData(), image.width(), image.height());
  if (!o.colour_bar.isEmpty()) {
    if (QString error; !window.save_colour_bar(o.colour_bar, &error)) {
      say(QStringLiteral("cannot write %1: %2").arg(o.colour_bar, error));
      return 1;
    }
    std::printf("%s: the colour bar\n", o.colour_bar.toLocal8Bit().constData());
  }
  return 0;
}

}  // namespace meshqa::viewer
