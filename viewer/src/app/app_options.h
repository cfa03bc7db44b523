// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer's command line: files to open, how to show them, and the headless
// modes (--screenshot, --benchmark-fps).
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

#include "meshqa/colormap.h"
#include "render/compare_view.h"
#include "render/mesh_view.h"

namespace meshqa::viewer {

struct AppOptions {
  QStringList files;
  QString session;
  QString maps_file;  // --maps FILE.json: per-vertex values given from outside
  QString title;      // --title: the window's title

  std::optional<Layout> layout;
  QString map;  // METRIC or METRIC:MAP
  std::optional<ColormapId> colormap;
  std::optional<Shading> shading;
  std::optional<RangeMode> range;
  bool reversed = false;
  bool no_lighting = false;
  bool colour_all = false;
  bool log_scale = false;
  int clamp_percent = -1;  // -1: the default
  float turn_degrees = 0;  // camera turned around the vertical axis after fitting
  double preview = -1;     // >= 0: the smoothing slider moved to this strength (a live preview)
  int pick = -1;           // >= 0: this vertex picked on the distorted pane

  QString screenshot;  // write this PNG and exit
  int scale = 0;       // > 0: the panes alone, without title bars, at this many times their size
  QString colour_bar;  // also write the map's colour bar (PDF or PNG)
  bool whole_window = false;
  QSize size;  // of the picture or benchmark window
  int timeout_s = 600;

  QString benchmark_mesh;  // measure frame rates on this mesh and exit
  int subdivide = 0;
  int frames = 40;
  int proxy_triangles = 0;  // 0: the default budget

  QString live_mesh;  // measure the slider → metrics loop on this mesh and exit

  int samples = -1;  // multisampling of the views; -1: chosen for the renderer
};

// Multisampling to use: the one asked for, else 4 except for interactive use on a
// software renderer (where 4x costs more than half the frame rate).
int choose_samples(const AppOptions& options, const QString& renderer);

// Parses the arguments (without the program name). Returns nullopt and the reason
// on a usage error; `help` is set when --help was given.
std::optional<AppOptions> parse_options(const QStringList& arguments, QString* error, bool* help);
QString usage_text();

}  // namespace meshqa::viewer
