// SPDX-License-Identifier: GPL-3.0-or-later
// One 3D pane: a mesh drawn flat, smooth or as wireframe over shading, coloured
// per vertex through a colour map, a trackball camera, and a legend painted over
// the frame. What the pane decides to draw goes through a MeshRenderer (OpenGL 3.3
// core by default; see mesh_renderer.h).
//
// Frame cost does not grow with CPU work: buffers are uploaded once per mesh or
// field, and while the camera moves a mesh that has a proxy (see lod_proxy.h) is
// drawn from it; full resolution returns once the camera has been still for a
// moment.
#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <QOpenGLWidget>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "meshqa/colormap.h"
#include "render/camera.h"
#include "render/legend.h"
#include "render/mesh_arrays.h"
#include "render/mesh_renderer.h"
#include "render/picking.h"

namespace meshqa::viewer {

// For the command line, menus and saved sessions: "flat", "smooth", "wireframe".
const char* shading_key(Shading shading);
std::optional<Shading> shading_from_key(const QString& key);

class MeshView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit MeshView(QWidget* parent = nullptr);
  ~MeshView() override;

  void set_geometry(std::shared_ptr<const RenderData> data, const QColor& material);
  void set_field(std::shared_ptr<const ScalarField> field);
  void set_range(const ValueRange& shown);
  void set_style(const ViewStyle& style);

  const std::shared_ptr<const RenderData>& geometry() const { return data_; }
  const std::shared_ptr<const ScalarField>& field() const { return field_; }
  const ValueRange& range() const { return range_; }
  // The range as drawn: positive under a log scale, with the values outside it.
  const ShownScale& scale() const { return scale_; }
  const ViewStyle& style() const { return style_; }

  const Camera& camera() const { return camera_; }
  // From a linked pane: no cameraEdited signal comes back.
  void set_camera(const Camera& camera, bool interacting);
  void fit_view();
  // Where the mesh is drawn, in widget pixels: the pane less a margin at the top,
  // the detail line and the legend, so that a fitted mesh is never under either.
  QRectF mesh_area() const;
  // Linked panes draw at one scale: the field of view spans this many pixels (0:
  // the shorter side of mesh_area()), centred in mesh_area().
  void set_zoom_span(qreal pixels);
  QRectF draw_area() const;
  float aspect() const;  // of draw_area(): width / height

  // True while the camera moves (the proxy, if any, is drawn).
  bool interacting() const { return interacting_; }
  // Keeps the pane in motion mode (benchmarks) or lets it settle.
  void hold_interaction(bool hold);
  // Content that is about to change again (a live preview): drawn from the proxy
  // until it has been still for a moment, as during camera motion.
  void show_transient();
  // Most triangles to draw while moving: the finest proxy level within it is used.
  void set_motion_budget(std::size_t triangles);
  // Triangles of the level the last frame drew, and frames drawn so far.
  std::size_t drawn_triangles() const { return drawn_triangles_; }
  int frames_drawn() const { return frames_drawn_; }
  // Meshes sent to the GPU so far (a flip back to the previous mesh sends none).
  int meshes_uploaded() const { return renderer_ ? renderer_->meshes_uploaded() : 0; }

  // A description of why OpenGL 3.3 core cannot be used here, or empty; the
  // renderer's name goes to *renderer when given.
  static QString gl_problem(QString* renderer = nullptr);
  // True for software rasterisers (llvmpipe under Xvfb), where every full-window
  // pass costs milliseconds.
  static bool is_software_renderer(const QString& renderer);
  // Multisampling of views created from now on (the default format's otherwise).
  static void set_samples(int samples);
  static int samples();
  // Empty while every frame rendered; otherwise what failed (shader, context).
  const QString& gl_error() const { return gl_error_; }
  // What draws the panes created from now on (null: OpenGL 3.3 core).
  static void set_renderer_factory(RendererFactory factory);
  // True when the field is drawn: it has one value per vertex of the mesh.
  bool field_drawn() const;

  // The matrix from mesh coordinates to normalised device coordinates, as drawn.
  QMatrix4x4 mvp() const;
  // What a click at this widget position picks on the full mesh.
  std::optional<PickHit> pick_at(const QPointF& pos) const;
  // The pane as a picture at `scale` times its size, at full resolution and
  // without its title bar (null when OpenGL is not ready). In mesh_view_export.cpp.
  QImage render_image(qreal scale);
  // Marks a vertex (-1: none) with a ring and its index.
  void set_marked_vertex(int vertex);
  int marked_vertex() const { return marked_vertex_; }

 Q_SIGNALS:
  // The user moved the camera; interacting is false once it settles.
  void cameraEdited(const meshqa::viewer::Camera& camera, bool interacting);
  // mesh_area() may have changed (a resize, a legend that came or went).
  void areaChanged();
  // A left click without a drag: the vertex it picked, or -1 when it missed the mesh.
  void vertexClicked(int vertex);

 protected:
  bool event(QEvent* event) override;  // the legend's tooltip has its whole text
  void resizeEvent(QResizeEvent* event) override;
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  int level_to_draw();
  void release_renderer();
  bool gl_ready() const { return renderer_ && gl_error_.isEmpty(); }
  void draw_overlay(QPaintDevice* device);
  void render_frame(QPaintDevice* overlay, const QSize& pixels);
  void edited(bool interacting);
  void settle();
  void update_scale();
  void draw_marker(QPainter& painter);

  std::shared_ptr<const RenderData> data_;
  std::shared_ptr<const ScalarField> field_;
  QColor material_{180, 188, 204};
  ValueRange range_;
  ShownScale scale_;
  ViewStyle style_;
  QString detail_;
  Camera camera_;
  bool camera_set_ = false;

  QString gl_error_;
  bool geometry_dirty_ = false;
  bool scalars_dirty_ = false;
  std::unique_ptr<MeshRenderer> renderer_;
  std::size_t motion_budget_ = kProxyTriangles;
  std::size_t drawn_triangles_ = 0;
  int frames_drawn_ = 0;

  QPointF last_mouse_;
  QPointF press_position_;
  int marked_vertex_ = -1;
  qreal zoom_span_ = 0;
  Qt::MouseButton drag_button_ = Qt::NoButton;
  bool interacting_ = false;
  bool hold_interaction_ = false;
  bool transient_ = false;
  bool camera_moving_ = false;
  bool drew_proxy_ = false;
  QTimer settle_timer_;
};

}  // namespace meshqa::viewer
