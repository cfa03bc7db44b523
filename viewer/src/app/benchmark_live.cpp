// SPDX-License-Identifier: GPL-3.0-or-later
// --benchmark-live: the interactive loop as a user drives it. The window opens the
// mesh and computes its metrics; then the smoothing slider is dragged like a hand
// does (a step every 16 ms for half a second) and let go, several times. For each
// release it times the preview, the cheap metrics' rows, and every row, while the
// camera keeps turning, and reports the frame rate the panes kept meanwhile.
#include <QElapsedTimer>
#include <QSlider>
#include <QTimer>
#include <algorithm>
#include <cstdio>

#include "app/app_options.h"
#include "app/headless.h"
#include "app/main_window.h"
#include "meshqa/registry.h"
#include "panels/metric_panel.h"
#include "panels/smoothing_panel.h"
#include "render/compare_view.h"

namespace meshqa::viewer {
namespace {

// The metrics a user reads first; they cost milliseconds at 10^4 vertices.
const char* const kCheapMetrics[] = {"3drwpsnr", "rms", "gl1", "gl2"};

struct Release {
  double preview_s = -1;  // from the last slider step to the preview on screen
  double cheap_s = -1;    // ... to every cheap metric's row done for that preview
  double all_s = -1;      // ... to every row settled
  double fps = 0;         // frames of the distorted pane per second over all_s
  qint64 longest_stall_ms = 0;
};

bool rows_done_for_preview(MainWindow& window, const MeshPtr& preview, bool cheap_only) {
  MetricPanel& panel = window.metrics();
  if (!preview || panel.pair().distorted != preview) return false;
  if (!cheap_only) return !panel.busy();
  for (const char* id : kCheapMetrics)
    if (panel.state(id) != MetricState::Done) return false;
  return true;
}

// Drags the slider from `from` to `to` and measures what follows the release.
Release drag_and_release(MainWindow& window, int from, int to, int timeout_ms) {
  QSlider* slider = window.smoothing().slider();
  MeshView* pane = window.compare().view(CompareView::DistortedPane);
  slider->setSliderDown(true);  // held: the previews follow the hand
  for (int step = 0; step <= 30; ++step) {
    slider->setValue(from + (to - from) * step / 30);
    wait_until([] { return false; }, 16);
  }
  slider->setSliderDown(false);  // let go, as a mouse release does
  Release r;
  QElapsedTimer clock;
  clock.start();
  int frames = 0;
  auto counter = QObject::connect(pane, &QOpenGLWidget::frameSwapped, [&frames] { ++frames; });
  qint64 last_tick = 0;
  QTimer turn;  // the user keeps turning the model while the numbers come
  turn.setInterval(16);
  QObject::connect(&turn, &QTimer::timeout, [&] {
    r.longest_stall_ms = std::max(r.longest_stall_ms, clock.elapsed() - last_tick);
    last_tick = clock.elapsed();
    Camera c = window.compare().shared_camera();
    c.spin(1.0f);
    window.compare().set_shared_camera(c);
  });
  turn.start();
  MeshPtr seen;
  const bool ok = wait_until(
      [&] {
        const double t = clock.nsecsElapsed() * 1e-9;
        // The preview of the slider's last value: nothing asked for or computing.
        const bool final_preview = window.preview_current();
        if (final_preview && window.preview_mesh() != seen) {
          r.preview_s = t;
          r.cheap_s = r.all_s = -1;
          seen = window.preview_mesh();
        }
        if (r.preview_s >= 0 && r.cheap_s < 0 && rows_done_for_preview(window, seen, true)) r.cheap_s = t;
        if (r.cheap_s >= 0 && r.all_s < 0 && rows_done_for_preview(window, seen, false)) r.all_s = t;
        return r.all_s >= 0 && final_preview;
      },
      timeout_ms);
  turn.stop();
  QObject::disconnect(counter);
  if (ok && r.all_s > 0) r.fps = frames / r.all_s;
  return r;
}

// Frames of the distorted pane per second while the camera turns and nothing else runs.
double idle_fps(MainWindow& window) {
  MeshView* pane = window.compare().view(CompareView::DistortedPane);
  int frames = 0;
  auto counter = QObject::connect(pane, &QOpenGLWidget::frameSwapped, [&frames] { ++frames; });
  QTimer turn;
  turn.setInterval(16);
  QObject::connect(&turn, &QTimer::timeout, [&window] {
    Camera c = window.compare().shared_camera();
    c.spin(1.0f);
    window.compare().set_shared_camera(c);
  });
  QElapsedTimer clock;
  clock.start();
  turn.start();
  wait_until([] { return false; }, 2000);
  turn.stop();
  QObject::disconnect(counter);
  return frames / (clock.nsecsElapsed() * 1e-9);
}

}  // namespace

int run_live_benchmark(const PluginRegistry& registry, const AppOptions& o) {
  MainWindow window(registry);
  window.resize(o.size.isValid() ? o.size : QSize(1500, 860));
  window.show();
  if (!wait_exposed(window, 10000)) {
    say(QStringLiteral("the window was never shown"));
    return 2;
  }
  QElapsedTimer load;
  load.start();
  window.open_files({o.live_mesh});
  const int timeout_ms = o.timeout_s * 1000;
  if (!wait_until([&] { return !window.document().models().empty(); }, timeout_ms)) {
    say(QStringLiteral("%1 could not be opened: see the log").arg(o.live_mesh));
    return 1;
  }
  if (!wait_until([&] { return !window.metrics().busy() && window.jobs().running_count() == 0; }, timeout_ms)) {
    say(QStringLiteral("the first metrics did not finish in %1 s").arg(o.timeout_s));
    return 1;
  }
  const double first_s = load.nsecsElapsed() * 1e-9;
  if (!window.smoothing().select_filter(QStringLiteral("laplacian"))) {
    say(QStringLiteral("--benchmark-live needs the Laplacian plugin, which is not loaded"));
    return 2;
  }
  const Version* v = window.document().resolve(Role::Distorted);
  const QByteArray name = o.live_mesh.toLocal8Bit();
  std::printf("mesh: %s, %zu vertices; open + first metrics %.2f s; window %dx%d\n", name.constData(), v->vertices,
              first_s, window.width(), window.height());
  std::printf("turning the camera with nothing else running: %.1f fps\n", idle_fps(window));
  std::printf("cheap rows: 3drwpsnr rms gl1 gl2; %zu metric rows in all; times from the last slider step\n",
              registry.metrics().size());
  std::printf("%-10s %10s %10s %10s %12s %12s\n", "release", "preview s", "cheap s", "all s", "pane fps", "stall ms");
  // Strengths 0.2 → 0.5 → 0.3 → 0.6 → 0.4: each release is a new preview.
  const int stops[] = {200, 500, 300, 600, 400};
  int from = window.smoothing().slider()->value();
  bool complete = true;
  for (int i = 0; i < 5; ++i) {
    const Release r = drag_and_release(window, from, stops[i], timeout_ms);
    from = stops[i];
    complete = complete && r.all_s >= 0;
    std::printf("%-10d %10.3f %10.3f %10.3f %12.1f %12lld\n", i + 1, r.preview_s, r.cheap_s, r.all_s, r.fps,
                static_cast<long long>(r.longest_stall_ms));
  }
  if (!complete) say(QStringLiteral("some releases did not settle within %1 s (-1 above)").arg(o.timeout_s));
  return complete ? 0 : 1;
}

}  // namespace meshqa::viewer
