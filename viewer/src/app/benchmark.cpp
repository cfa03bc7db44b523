// SPDX-License-Identifier: GPL-3.0-or-later
// --benchmark-fps: frame rates of one pane or of the comparison layout, still and
// in motion, at full resolution and as the viewer draws motion (the proxy).
#include <QElapsedTimer>
#include <cstdio>

#include "app/app_options.h"
#include "app/headless.h"
#include "document/viewer_mesh.h"
#include "meshqa/error.h"
#include "meshqa/plugin.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "render/compare_view.h"
#include "render/mesh_arrays.h"

namespace meshqa::viewer {
namespace {

// Counts swaps of every pane; a frame is over when each pane has swapped once.
class FrameClock {
 public:
  explicit FrameClock(std::vector<MeshView*> views) : views_(std::move(views)), swapped_(views_.size(), 0) {
    for (std::size_t i = 0; i < views_.size(); ++i)
      QObject::connect(views_[i], &QOpenGLWidget::frameSwapped, [this, i] { ++swapped_[i]; });
  }

  // update(), paint, compose, swap, as the user gets frames.
  bool frame() {
    const std::vector<int> before = swapped_;
    for (MeshView* v : views_) v->update();
    return wait_until(
        [&] {
          for (std::size_t i = 0; i < views_.size(); ++i)
            if (swapped_[i] <= before[i]) return false;
          return true;
        },
        60000);
  }

  // Frames per second over `frames` frames; moving turns the camera 3° a frame,
  // proxy keeps the panes in motion mode.
  double fps(int frames, bool moving, bool proxy) {
    for (MeshView* v : views_) v->hold_interaction(proxy);
    wait_until([] { return false; }, 50);
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < frames; ++i) {
      if (moving) {
        Camera c = views_.front()->camera();
        c.spin(3.0f);
        for (MeshView* v : views_) v->set_camera(c, proxy);
      }
      if (!frame()) return -1.0;
    }
    const double seconds = timer.nsecsElapsed() * 1e-9;
    drawn_ = views_.front()->drawn_triangles();
    for (MeshView* v : views_) v->hold_interaction(false);
    return seconds > 0 ? frames / seconds : 0.0;
  }

  std::size_t drawn() const { return drawn_; }

 private:
  std::vector<MeshView*> views_;
  std::vector<int> swapped_;
  std::size_t drawn_ = 0;
};

// The comparison layout with the mesh in every pane (the map pane coloured by
// height), or a single pane.
std::unique_ptr<QWidget> make_window(const AppOptions& o, const std::shared_ptr<const RenderData>& data,
                                     std::vector<MeshView*>& views) {
  if (!o.layout || *o.layout == Layout::Single) {
    auto view = std::make_unique<MeshView>();
    view->set_geometry(data, QColor(180, 188, 204));
    view->resize(o.size.isValid() ? o.size : QSize(800, 600));
    views.push_back(view.get());
    return view;
  }
  auto compare = std::make_unique<CompareView>();
  compare->set_layout_mode(*o.layout);
  VertexMap height{"height", MapDomain::Distorted, {}, "mesh units"};
  for (std::size_t v = 0; v < data->vertex_count(); ++v) height.values.push_back(data->positions[3 * v + 1]);
  compare->set_contents({data, nullptr, QStringLiteral("Reference"), kReferenceMaterial},
                        {data, nullptr, QStringLiteral("Distorted"), kDistortedMaterial},
                        {data, make_field(height, QStringLiteral("Height"), QStringLiteral("height")),
                         QStringLiteral("Map"), kDistortedMaterial});
  for (CompareView::Pane p : {CompareView::ReferencePane, CompareView::DistortedPane, CompareView::MapPane})
    if (compare->pane(p)->isVisibleTo(compare.get())) views.push_back(compare->view(p));
  compare->resize(o.size.isValid() ? o.size : QSize(1650, 560));
  return compare;
}

// The mesh, Loop-subdivided by the registry's subdivision filter when asked.
std::shared_ptr<const RenderData> load_benchmark_mesh(const PluginRegistry& registry, const AppOptions& o,
                                                      double& load_s, double& prepare_s) {
  QElapsedTimer clock;
  clock.start();
  MeshPtr mesh = load_mesh(o.benchmark_mesh.toStdString());
  if (o.subdivide > 0) {
    const auto subdivide = registry.find_filter("subdivide");
    if (!subdivide) throw Error("--subdivide needs the subdivision plugin, which is not loaded");
    Progress progress;
    const std::map<std::string, ParamValue> values{{"scheme", std::string("loop")},
                                                   {"iterations", std::int64_t(o.subdivide)}};
    mesh = apply_filter(*subdivide, *mesh, resolve_parameters(subdivide->parameters(), mesh.get(), values), progress);
  }
  load_s = clock.restart() / 1000.0;
  const std::size_t budget = o.proxy_triangles > 0 ? static_cast<std::size_t>(o.proxy_triangles) : kProxyTriangles;
  auto data = make_render_data(*mesh, kProxyThreshold, budget);
  prepare_s = clock.restart() / 1000.0;
  return data;
}

}  // namespace

int run_benchmark(const PluginRegistry& registry, const AppOptions& o, const QString& renderer) {
  double load_s = 0, prepare_s = 0;
  std::shared_ptr<const RenderData> data;
  try {
    data = load_benchmark_mesh(registry, o, load_s, prepare_s);
  } catch (const std::exception& e) {
    say(QString::fromUtf8(e.what()));
    return 1;
  }
  std::vector<MeshView*> views;
  const std::unique_ptr<QWidget> window = make_window(o, data, views);
  window->setWindowTitle(QStringLiteral("meshqa-viewer benchmark"));
  window->show();
  if (!wait_exposed(*window, 10000)) {
    say(QStringLiteral("the window was never shown"));
    return 2;
  }
  FrameClock clock(views);
  QElapsedTimer first_clock;
  first_clock.start();
  clock.frame();
  const double first = first_clock.nsecsElapsed() * 1e-9;  // includes the upload
  for (MeshView* v : views)
    if (!v->gl_error().isEmpty()) {
      say(v->gl_error());
      return 2;
    }
  const double still = clock.fps(o.frames, false, false);
  const double moving_full = clock.fps(o.frames, true, false);
  const double moving_proxy = clock.fps(o.frames, true, true);

  const RenderData* fine = data->proxy.get();
  const RenderData* coarse = fine ? fine->proxy.get() : nullptr;
  const QByteArray name = o.benchmark_mesh.toLocal8Bit();
  std::printf("mesh: %s, %d Loop subdivisions\n", name.constData(), o.subdivide);
  std::printf("triangles: %zu (vertices %zu); proxy levels: %zu and %zu triangles\n", data->triangle_count(),
              data->vertex_count(), fine ? fine->triangle_count() : 0, coarse ? coarse->triangle_count() : 0);
  std::printf("load+subdivide %.2f s, buffers+normals+proxy %.2f s, first frame (upload) %.3f s\n", load_s, prepare_s,
              first);
  std::printf("window %dx%d, %zu pane(s), %d frames each, multisampling %d, renderer %s\n", window->width(),
              window->height(), views.size(), o.frames, MeshView::samples(), renderer.toLocal8Bit().constData());
  std::printf("still, full resolution:                  %6.1f fps\n", still);
  std::printf("moving, full resolution (no proxy):      %6.1f fps\n", moving_full);
  std::printf("moving, as the viewer draws it (%zu triangles per pane): %6.1f fps\n", clock.drawn(), moving_proxy);
  return 0;
}

}  // namespace meshqa::viewer
