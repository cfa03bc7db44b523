// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer's non-interactive modes: a screenshot for docs and tests, and a
// frame-rate benchmark. Both need a real OpenGL context (an X display; Xvfb is
// fine) and refuse clearly, with a non-zero exit, when none can be made.
#pragma once

#include <QImage>
#include <QString>
#include <functional>

#include "app/job_runner.h"

class QWidget;

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::viewer {

struct AppOptions;
class MainWindow;

// "meshqa-viewer: TEXT" on stderr.
void say(const QString& text);
bool wait_exposed(QWidget& widget, int timeout_ms);

// Applies the view options of the command line to a window.
void apply_view_options(MainWindow& window, const AppOptions& options);

// Turns the linked camera around the vertical axis (--turn).
void turn_camera(MainWindow& window, float degrees);

// Selects the map asked for with METRIC[:MAP] (--map) once the metrics are in;
// false with the reason otherwise.
bool select_map(MainWindow& window, const QString& spec, QString* error);

// Opens the files, waits for them and for the metrics, renders and writes the
// PNG. Returns the process exit code. Both modes expect a working OpenGL
// context (MeshView::gl_problem() empty).
int run_screenshot(const PluginRegistry& registry, const AppOptions& options);

// Measures frame rates at full resolution and in motion (drawing the proxy);
// in benchmark.cpp. --subdivide uses the registry's subdivision filter; renderer
// is the OpenGL renderer's name, for the report.
int run_benchmark(const PluginRegistry& registry, const AppOptions& options, const QString& renderer);
// --benchmark-live: slider releases on the mesh, timed up to the metric rows; in
// benchmark_live.cpp.
int run_live_benchmark(const PluginRegistry& registry, const AppOptions& options);

struct PixelStats {
  int distinct_colours = 0;  // of a coarse (5 bits per channel) quantisation
  double luminance_stddev = 0;
};
PixelStats pixel_stats(const QImage& image);
// An image with almost one colour is what a failed GL render looks like.
bool looks_blank(const QImage& image);

}  // namespace meshqa::viewer
