// SPDX-License-Identifier: GPL-3.0-or-later
// A pane's decisions, read from a renderer that records what it is asked to draw
// instead of drawing it: the level of detail in motion and at rest, which values
// are coloured, the range and scale the colour map spans, and what is uploaded.
#include <QSignalSpy>
#include <algorithm>

#include "document/scalar_field.h"
#include "meshqa/result.h"
#include "render/lod_proxy.h"
#include "render/mesh_renderer.h"
#include "render/mesh_view.h"
#include "test_main.h"
#include "test_shapes.h"

namespace meshqa::viewer {
namespace {

struct Recorded {
  int initialised = 0;
  int released = 0;
  std::vector<std::shared_ptr<const RenderData>> geometries;  // as set, in order
  std::vector<std::shared_ptr<const ScalarField>> values;
  std::vector<Frame> frames;
};

class RecordingRenderer final : public MeshRenderer {
 public:
  explicit RecordingRenderer(std::shared_ptr<Recorded> log) : log_(std::move(log)) {}
  QString initialise() override {
    ++log_->initialised;
    return QString();
  }
  void set_geometry(const std::shared_ptr<const RenderData>& data) override { log_->geometries.push_back(data); }
  void set_values(const std::shared_ptr<const ScalarField>& field) override { log_->values.push_back(field); }
  void draw(const Frame& frame) override { log_->frames.push_back(frame); }
  void release() override { ++log_->released; }
  int meshes_uploaded() const override { return static_cast<int>(log_->geometries.size()); }

 private:
  std::shared_ptr<Recorded> log_;
};

// A UV sphere with a proxy of about `proxy_triangles` triangles.
std::shared_ptr<const RenderData> sphere_with_proxy(int rings, int segments, std::size_t proxy_triangles) {
  auto full = test::sphere(rings, segments);
  full->proxy = make_proxy(*full, proxy_triangles);
  return full;
}

std::shared_ptr<const ScalarField> height_field(const RenderData& data, double offset) {
  VertexMap map;
  map.name = "height";
  map.unit = "mesh units";
  for (std::size_t v = 0; v < data.vertex_count(); ++v) map.values.push_back(offset + data.positions[3 * v + 2]);
  return make_field(map, QStringLiteral("Height"), QStringLiteral("height"));
}

class ViewerPanes : public QObject {
  Q_OBJECT

  std::shared_ptr<Recorded> log_;
  std::unique_ptr<MeshView> view_;

  // Waits for a frame drawn after now, and returns it (level -1: none came).
  Frame next_frame() {
    const std::size_t before = log_->frames.size();
    view_->update();
    if (!QTest::qWaitFor([&] { return log_->frames.size() > before; }, 5000)) {
      QTest::qFail("no frame was drawn", __FILE__, __LINE__);
      Frame none;
      none.level = -1;
      return none;
    }
    return log_->frames.back();
  }

 private Q_SLOTS:
  void init() {
    if (!test::have_gl()) QSKIP("a pane needs a window with an OpenGL context, even with a recording renderer");
    log_ = std::make_shared<Recorded>();
    MeshView::set_renderer_factory([log = log_] { return std::make_unique<RecordingRenderer>(log); });
    view_ = std::make_unique<MeshView>();
    view_->resize(400, 360);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    QTRY_COMPARE_WITH_TIMEOUT(log_->initialised, 1, 5000);
  }

  void cleanup() {
    view_.reset();
    MeshView::set_renderer_factory(nullptr);
  }

  void the_renderer_is_the_one_the_factory_makes() {
    QVERIFY(view_->gl_error().isEmpty());
    const auto mesh = sphere_with_proxy(60, 120, 2000);
    view_->set_geometry(mesh, Qt::gray);
    next_frame();
    QCOMPARE(log_->geometries.size(), std::size_t(1));
    QVERIFY(log_->geometries.front() == mesh);
    QCOMPARE(view_->meshes_uploaded(), 1);
    view_.reset();  // its context goes: the renderer frees what it holds
    QCOMPARE(log_->released, 1);
  }

  void at_rest_the_full_mesh_in_motion_the_proxy_within_budget() {
    const auto mesh = sphere_with_proxy(60, 120, 2000);  // 14 160 triangles
    view_->set_geometry(mesh, Qt::gray);
    QCOMPARE(next_frame().level, 0);
    QCOMPARE(view_->drawn_triangles(), mesh->triangle_count());

    view_->set_motion_budget(2500);
    view_->hold_interaction(true);
    const Frame moving = next_frame();
    QCOMPARE(moving.level, 1);
    QCOMPARE(view_->drawn_triangles(), mesh->proxy->triangle_count());
    QVERIFY(view_->drawn_triangles() <= 2500 + 2500 / 4);
    // A budget above the full mesh's size still draws the proxy while moving.
    view_->set_motion_budget(1000000);
    QCOMPARE(next_frame().level, 1);

    view_->hold_interaction(false);
    QTRY_VERIFY_WITH_TIMEOUT(!view_->interacting(), 2000);
    QCOMPARE(next_frame().level, 0);
  }

  void the_camera_and_style_reach_the_frame() {
    const auto mesh = sphere_with_proxy(20, 40, 200);
    view_->set_geometry(mesh, QColor(10, 20, 30));
    ViewStyle style;
    style.shading = Shading::Wireframe;
    style.colormap = ColormapId::CoolWarm;
    style.reversed = true;
    view_->set_style(style);
    const Frame f = next_frame();
    QCOMPARE(f.style.shading, Shading::Wireframe);
    QCOMPARE(f.style.colormap, ColormapId::CoolWarm);
    QVERIFY(f.style.reversed);
    QCOMPARE(f.material, QColor(10, 20, 30));
    QCOMPARE(f.mvp, view_->mvp());
    QCOMPARE(f.modelview, view_->camera().view());
    const qreal ratio = view_->devicePixelRatioF();
    QCOMPARE(f.pixels, QSize(static_cast<int>(400 * ratio), static_cast<int>(360 * ratio)));
  }

  void values_of_another_vertex_count_are_not_coloured() {
    const auto mesh = sphere_with_proxy(20, 40, 200);
    const auto other = test::sphere(10, 20);
    view_->set_geometry(mesh, Qt::gray);
    view_->set_field(height_field(*mesh, 0));
    next_frame();
    QVERIFY(view_->field_drawn());
    QVERIFY(!log_->values.empty() && log_->values.back() == view_->field());

    view_->set_field(height_field(*other, 0));  // a map of another mesh
    next_frame();
    QVERIFY(!view_->field_drawn());
    QVERIFY(log_->values.back() == nullptr);  // drawn in the material colour
  }

  void the_range_and_log_scale_reach_the_frame() {
    const auto mesh = sphere_with_proxy(20, 40, 200);
    view_->set_geometry(mesh, Qt::gray);
    view_->set_field(height_field(*mesh, 0));  // z in [-1, 1]
    Frame f = next_frame();
    QVERIFY(!f.scale.log);
    QCOMPARE(f.scale.range.lo, -1.0);
    QCOMPARE(f.scale.range.hi, 1.0);
    view_->set_range({-0.5, 0.25});
    f = next_frame();
    QCOMPARE(f.scale.range.lo, -0.5);
    QCOMPARE(f.scale.range.hi, 0.25);

    // Under a log scale a range that reaches 0 starts at the smallest positive value.
    view_->set_range({-1, 1});
    ViewStyle style = view_->style();
    style.log_scale = true;
    view_->set_style(style);
    double smallest = 1;
    for (std::size_t v = 0; v < mesh->vertex_count(); ++v)
      if (mesh->positions[3 * v + 2] > 0) smallest = std::min(smallest, double{mesh->positions[3 * v + 2]});
    QVERIFY(smallest > 0 && smallest < 0.2);
    f = next_frame();
    QVERIFY(f.scale.log);
    QCOMPARE(f.scale.range.lo, smallest);
    QCOMPARE(f.scale.range.hi, 1.0);
  }

  void a_new_mesh_sends_its_values_again() {
    const auto a = sphere_with_proxy(20, 40, 200);
    const auto b = sphere_with_proxy(20, 40, 300);  // same vertex count
    view_->set_geometry(a, Qt::gray);
    view_->set_field(height_field(*a, 0));
    next_frame();
    const std::size_t sent = log_->values.size();
    view_->set_geometry(b, Qt::gray);
    next_frame();
    QVERIFY(log_->geometries.back() == b);
    // The buffers of b hold no values yet: the field follows the geometry.
    QCOMPARE(log_->values.size(), sent + 1);
    QVERIFY(log_->values.back() == view_->field());
    // A frame with nothing new sends nothing.
    next_frame();
    QCOMPARE(log_->values.size(), sent + 1);
    QCOMPARE(log_->geometries.size(), std::size_t(2));
  }
};

}  // namespace
}  // namespace meshqa::viewer

MESHQA_VIEWER_TEST_MAIN(meshqa::viewer::ViewerPanes)
#include "test_viewer_panes.moc"
