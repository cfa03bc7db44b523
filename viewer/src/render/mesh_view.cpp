// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/mesh_view.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <cmath>

#include "render/mesh_shaders.h"

namespace meshqa::viewer {
namespace {

constexpr int kSettleMs = 250;  // still camera for this long: back to full resolution
int g_samples = -1;             // -1: the default surface format's

std::unique_ptr<QOpenGLShaderProgram> make_program(const char* vertex, const char* fragment, QString& error) {
  auto program = std::make_unique<QOpenGLShaderProgram>();
  if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) ||
      !program->addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) || !program->link()) {
    error = QStringLiteral("shader: %1").arg(program->log());
    return nullptr;
  }
  return program;
}

QString vertex_face_text(const RenderData& data) {
  return QStringLiteral("%L1 vertices · %L2 triangles").arg(data.vertex_count()).arg(data.triangle_count());
}

}  // namespace

const char* shading_key(Shading shading) {
  switch (shading) {
    case Shading::Flat:
      return "flat";
    case Shading::Smooth:
      return "smooth";
    case Shading::Wireframe:
      return "wireframe";
  }
  return "smooth";
}

std::optional<Shading> shading_from_key(const QString& key) {
  for (Shading s : kShadings)
    if (key == QLatin1String(shading_key(s))) return s;
  return std::nullopt;
}

MeshView::MeshView(QWidget* parent) : QOpenGLWidget(parent) {
  if (g_samples >= 0) {
    QSurfaceFormat f = format();
    f.setSamples(g_samples);
    setFormat(f);
  }
  setMinimumSize(160, 120);
  setFocusPolicy(Qt::StrongFocus);
  settle_timer_.setSingleShot(true);
  settle_timer_.setInterval(kSettleMs);
  connect(&settle_timer_, &QTimer::timeout, this, &MeshView::settle);
}

MeshView::~MeshView() {
  if (gl_ready_ && context()) {
    makeCurrent();
    release_gl();
    doneCurrent();
  }
}

void MeshView::set_samples(int samples) { g_samples = samples; }

int MeshView::samples() { return g_samples >= 0 ? g_samples : QSurfaceFormat::defaultFormat().samples(); }

// Setters repaint only on a change: a linked layout re-sends every pane's content
// when one of them changes, and a frame of a large mesh costs tens of milliseconds.
void MeshView::set_geometry(std::shared_ptr<const RenderData> data, const QColor& material) {
  if (data == data_ && material == material_) return;
  const bool first = !data_ && data;
  if (data != data_) geometry_dirty_ = true;
  data_ = std::move(data);
  material_ = material;
  if (data_) detail_ = vertex_face_text(*data_);
  if (first && !camera_set_) fit_view();
  update();
}

void MeshView::set_field(std::shared_ptr<const ScalarField> field) {
  if (field == field_) return;
  field_ = std::move(field);
  scalars_dirty_ = true;
  if (field_) range_ = field_->range;
  update_scale();
  update();
  Q_EMIT areaChanged();  // the legend comes or goes
}

void MeshView::set_range(const ValueRange& shown) {
  if (shown.lo == range_.lo && shown.hi == range_.hi) return;
  range_ = shown;
  update_scale();
  update();
}

void MeshView::set_style(const ViewStyle& style) {
  const bool rescale = style.log_scale != style_.log_scale;
  style_ = style;
  if (rescale) update_scale();
  update();
}

void MeshView::update_scale() {
  scale_ = field_ ? shown_scale(*field_, range_, style_.log_scale) : ShownScale{range_, false, {}};
}

bool MeshView::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip && field_) {
    auto* help = static_cast<QHelpEvent*>(event);
    if (legend_rect(size()).contains(help->pos())) {
      QToolTip::showText(help->globalPos(), legend_text(*field_, scale_), this);
      return true;
    }
  }
  return QOpenGLWidget::event(event);
}

void MeshView::set_camera(const Camera& camera, bool interacting) {
  const bool was_interacting = interacting_;
  const bool moved = camera != camera_;
  camera_ = camera;
  camera_set_ = true;
  interacting_ = interacting || hold_interaction_ || (transient_ && settle_timer_.isActive());
  if (interacting) settle_timer_.start();
  if (moved || interacting_ != was_interacting) update();
}

void MeshView::show_transient() {
  transient_ = true;
  interacting_ = true;
  settle_timer_.start();
  update();
}

void MeshView::fit_view() {
  if (!data_) return;
  camera_.fit_box(QVector3D(data_->bbox_min[0], data_->bbox_min[1], data_->bbox_min[2]),
                  QVector3D(data_->bbox_max[0], data_->bbox_max[1], data_->bbox_max[2]), aspect());
  update();
}

QRectF MeshView::mesh_area() const {
  constexpr int kTopMargin = 28, kDetailHeight = 22, kGap = 6;
  QRectF area(0, kTopMargin, width(), std::max(1, height() - kTopMargin - kDetailHeight));
  if (field_) {
    const QRect legend = legend_rect(size());
    if (legend.left() > width() / 2)
      area.setRight(std::max(area.left() + 1, static_cast<qreal>(legend.left() - kGap)));
    else
      area.setBottom(std::max(area.top() + 1, static_cast<qreal>(legend.top() - kGap)));
  }
  return area;
}

// The field of view spans the shorter side of the mesh area (or the linked panes'
// span): a square centred there, which the mesh may overflow into the rest.
QRectF MeshView::draw_area() const {
  const QRectF area = mesh_area();
  qreal side = std::min(area.width(), area.height());
  if (zoom_span_ > 0) side = std::min(side, zoom_span_);
  QRectF square(0, 0, side, side);
  square.moveCenter(area.center());
  return square;
}

void MeshView::set_zoom_span(qreal pixels) {
  if (pixels == zoom_span_) return;
  zoom_span_ = pixels;
  update();
}

void MeshView::resizeEvent(QResizeEvent* event) {
  QOpenGLWidget::resizeEvent(event);
  Q_EMIT areaChanged();
}

float MeshView::aspect() const {
  const QRectF area = draw_area();
  return area.height() > 0 ? static_cast<float>(area.width() / area.height()) : 1.0f;
}

namespace {

// Maps the projection's [-1, 1] square onto `area` of a `width` × `height` pane.
QMatrix4x4 to_area(const QRectF& area, int width, int height) {
  QMatrix4x4 m;
  if (width <= 0 || height <= 0) return m;
  const QPointF c = area.center();
  m.translate(static_cast<float>(2 * c.x() / width - 1), static_cast<float>(1 - 2 * c.y() / height), 0);
  m.scale(static_cast<float>(area.width() / width), static_cast<float>(area.height() / height), 1);
  return m;
}

}  // namespace

void MeshView::hold_interaction(bool hold) {
  hold_interaction_ = hold;
  interacting_ = hold;
  update();
}

void MeshView::set_motion_budget(std::size_t triangles) {
  motion_budget_ = triangles;
  update();
}

void MeshView::initializeGL() {
  if (!initializeOpenGLFunctions()) {
    gl_error_ = QStringLiteral("OpenGL 3.3 core functions are not available in this context");
    return;
  }
  mesh_program_ = make_program(kMeshVertexShader, kMeshFragmentShader, gl_error_);
  if (!mesh_program_) return;
  glGenTextures(1, &lut_texture_);
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    release_gl();
    doneCurrent();
  });
  gl_ready_ = true;
  geometry_dirty_ = true;
  scalars_dirty_ = true;
  lut_valid_ = false;
}

void MeshView::release_mesh(GpuMesh& gpu) {
  const unsigned buffers[] = {gpu.positions, gpu.normals, gpu.scalars, gpu.indices};
  for (unsigned b : buffers)
    if (b) glDeleteBuffers(1, &b);
  if (gpu.vao) glDeleteVertexArrays(1, &gpu.vao);
  gpu = GpuMesh{};
}

void MeshView::release_uploaded(Uploaded& uploaded) {
  release_mesh(uploaded.full);
  for (GpuMesh& p : uploaded.proxies) release_mesh(p);
  uploaded = Uploaded{};
}

void MeshView::release_gl() {
  if (!gl_ready_) return;
  release_uploaded(uploaded_);
  release_uploaded(spare_);
  if (lut_texture_) glDeleteTextures(1, &lut_texture_);
  lut_texture_ = 0;
  mesh_program_.reset();
  gl_ready_ = false;
}

void MeshView::upload_mesh(GpuMesh& gpu, const RenderData& data) {
  glGenVertexArrays(1, &gpu.vao);
  glBindVertexArray(gpu.vao);
  auto attribute = [this](unsigned& buffer, const std::vector<float>& values, unsigned location) {
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(values.size() * sizeof(float)), values.data(),
                 GL_STATIC_DRAW);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(location);
  };
  attribute(gpu.positions, data.positions, 0);
  attribute(gpu.normals, data.normals, 1);
  glGenBuffers(1, &gpu.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.triangles.size() * sizeof(std::uint32_t)),
               data.triangles.data(), GL_STATIC_DRAW);
  gpu.index_count = static_cast<int>(data.triangles.size());
  glBindVertexArray(0);
}

// The buffers of the geometry shown before stay as a spare: flip and blink swap
// two meshes back and forth, and a million triangles take a third of a second
// to upload on a software renderer.
void MeshView::upload_geometry() {
  if (data_ && data_ == spare_.data) {
    std::swap(uploaded_, spare_);
  } else {
    release_uploaded(spare_);
    spare_ = std::move(uploaded_);
    uploaded_ = Uploaded{};
    if (data_) {
      uploaded_.data = data_;
      ++meshes_uploaded_;
      upload_mesh(uploaded_.full, *data_);
      for (const RenderData* level = data_->proxy.get(); level; level = level->proxy.get()) {
        uploaded_.proxies.emplace_back();
        upload_mesh(uploaded_.proxies.back(), *level);
      }
    }
  }
  geometry_dirty_ = false;
  scalars_dirty_ = true;
}

void MeshView::upload_scalars_to(GpuMesh& gpu, const std::vector<float>& values) {
  if (!gpu.vao) return;
  glBindVertexArray(gpu.vao);
  if (!gpu.scalars) glGenBuffers(1, &gpu.scalars);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.scalars);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(values.size() * sizeof(float)), values.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(2);
  gpu.has_scalars = true;
  glBindVertexArray(0);
}

void MeshView::upload_scalars() {
  scalars_dirty_ = false;
  std::vector<GpuMesh*> all{&uploaded_.full};
  for (GpuMesh& p : uploaded_.proxies) all.push_back(&p);
  for (GpuMesh* gpu : all) {
    if (!gpu->vao) continue;
    glBindVertexArray(gpu->vao);
    glDisableVertexAttribArray(2);
    gpu->has_scalars = false;
  }
  glBindVertexArray(0);
  // A field that does not match the mesh (another vertex count) is not drawn.
  if (!field_ || !data_ || field_->gpu_values.size() != data_->vertex_count()) return;
  upload_scalars_to(uploaded_.full, field_->gpu_values);
  std::size_t index = 0;
  std::vector<float> gathered;
  for (const RenderData* level = data_->proxy.get(); level && index < uploaded_.proxies.size();
       level = level->proxy.get()) {
    gathered.clear();
    gathered.reserve(level->source_vertex.size());
    for (std::uint32_t v : level->source_vertex) gathered.push_back(field_->gpu_values[v]);
    upload_scalars_to(uploaded_.proxies[index++], gathered);
  }
}

// The vertical gradient as scissored clears, one per band of a few pixels: a clear
// is a memory fill, several times cheaper for llvmpipe than shading every pixel.
void MeshView::draw_background(const QSize& pixels) {
  const QColor top(237, 240, 245), bottom(153, 163, 181);
  const int w = pixels.width(), h = pixels.height();
  constexpr int kBands = 48;
  glEnable(GL_SCISSOR_TEST);
  for (int b = 0; b < kBands; ++b) {
    const int y0 = h * b / kBands, y1 = h * (b + 1) / kBands;
    const float t = (b + 0.5f) / kBands;  // 0 at the bottom
    glScissor(0, y0, w, y1 - y0);
    glClearColor(static_cast<float>(bottom.redF() + t * (top.redF() - bottom.redF())),
                 static_cast<float>(bottom.greenF() + t * (top.greenF() - bottom.greenF())),
                 static_cast<float>(bottom.blueF() + t * (top.blueF() - bottom.blueF())), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

void MeshView::draw_mesh(const GpuMesh& gpu) {
  const QMatrix4x4 modelview = camera_.view();
  QOpenGLShaderProgram& p = *mesh_program_;
  p.bind();
  p.setUniformValue("u_mvp", mvp());
  p.setUniformValue("u_modelview", modelview);
  p.setUniformValue("u_flat", style_.shading == Shading::Flat);
  p.setUniformValue("u_use_scalar", gpu.has_scalars);
  p.setUniformValue("u_lighting", style_.lighting);
  p.setUniformValue("u_reversed", style_.reversed);
  p.setUniformValue("u_log", scale_.log);
  p.setUniformValue("u_range", QVector2D(static_cast<float>(scale_.range.lo), static_cast<float>(scale_.range.hi)));
  p.setUniformValue("u_material", QVector3D(material_.redF(), material_.greenF(), material_.blueF()));
  p.setUniformValue("u_lut", 0);
  p.setUniformValue("u_wire_pass", false);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, lut_texture_);
  glBindVertexArray(gpu.vao);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const bool wire = style_.shading == Shading::Wireframe;
  if (wire) {
    // Push the surface back a little so the lines drawn over it win the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  if (wire) {
    glDisable(GL_POLYGON_OFFSET_FILL);
    p.setUniformValue("u_wire_pass", true);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  p.release();
}

void MeshView::paintGL() {
  const qreal ratio = devicePixelRatioF();
  render_frame(this, QSize(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio)));
  ++frames_drawn_;
}

// One frame into the bound framebuffer of that many pixels; the overlay is painted
// on `overlay` in widget coordinates (its device pixel ratio scales it).
void MeshView::render_frame(QPaintDevice* overlay, const QSize& pixels) {
  glViewport(0, 0, pixels.width(), pixels.height());
  // The legend's QPainter leaves its own state behind.
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.8f, 0.82f, 0.86f, 1.0f);
  glClear(gl_ready_ ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (gl_ready_) {
    if (geometry_dirty_) upload_geometry();
    if (scalars_dirty_) upload_scalars();
    if (!lut_valid_ || lut_loaded_ != style_.colormap) upload_lut();
    draw_background(pixels);
    const GpuMesh* gpu = level_to_draw();
    if (gpu->vao) draw_mesh(*gpu);
  }
  draw_overlay(overlay);
}

void MeshView::upload_lut() {
  const std::vector<std::uint8_t> lut = colormap_rgba8(style_.colormap);
  glBindTexture(GL_TEXTURE_2D, lut_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kColormapSize, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, lut.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  lut_loaded_ = style_.colormap;
  lut_valid_ = true;
}

// Full resolution when still; in motion the finest proxy level within the budget,
// else the coarsest there is. Vertex clustering only lands near its target
// triangle count, so a level up to a quarter over the budget still counts.
const MeshView::GpuMesh* MeshView::level_to_draw() {
  const GpuMesh* gpu = &uploaded_.full;
  drawn_triangles_ = data_ ? data_->triangle_count() : 0;
  drew_proxy_ = false;
  if (!interacting_ || !data_) return gpu;
  const RenderData* level = data_->proxy.get();
  for (std::size_t i = 0; i < uploaded_.proxies.size() && level; ++i, level = level->proxy.get()) {
    gpu = &uploaded_.proxies[i];
    drawn_triangles_ = level->triangle_count();
    drew_proxy_ = true;
    if (drawn_triangles_ <= motion_budget_ + motion_budget_ / 4) break;
  }
  return gpu;
}

void MeshView::draw_overlay(QPaintDevice* device) {
  QPainter painter(device);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font = painter.font();
  font.setPointSizeF(9.5);
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(QColor(24, 26, 34));
  const QRect box = rect().adjusted(10, 8, -10, -8);
  if (!gl_error_.isEmpty()) {
    painter.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, tr("OpenGL problem: %1").arg(gl_error_));
    return;
  }
  if (!data_) {
    painter.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, tr("Open a mesh (Ctrl+O) or drop a file here"));
    return;
  }
  font.setBold(false);
  font.setPointSizeF(8.5);
  painter.setFont(font);
  painter.setPen(QColor(40, 44, 56));
  QString detail = detail_;
  if (drew_proxy_) detail += tr(" · moving: %L1-triangle proxy").arg(drawn_triangles_);
  painter.drawText(box, Qt::AlignLeft | Qt::AlignBottom, detail);
  draw_marker(painter);
  if (field_ && uploaded_.full.has_scalars)
    draw_legend(painter, legend_rect(size()), *field_, scale_, style_.colormap, style_.reversed);
}

QMatrix4x4 MeshView::mvp() const {
  return to_area(draw_area(), width(), height()) * camera_.projection(aspect()) * camera_.view();
}

std::optional<PickHit> MeshView::pick_at(const QPointF& pos) const {
  if (!data_ || width() <= 0 || height() <= 0) return std::nullopt;
  const QPointF ndc(2 * pos.x() / width() - 1, 1 - 2 * pos.y() / height());
  return pick_vertex(*data_, mvp(), ndc);
}

void MeshView::set_marked_vertex(int vertex) {
  if (vertex == marked_vertex_) return;
  marked_vertex_ = vertex;
  update();
}

void MeshView::draw_marker(QPainter& painter) {
  if (marked_vertex_ < 0 || !data_ || static_cast<std::size_t>(marked_vertex_) >= data_->vertex_count()) return;
  const float* p = &data_->positions[3 * static_cast<std::size_t>(marked_vertex_)];
  const QVector3D ndc = mvp().map(QVector3D(p[0], p[1], p[2]));
  draw_pick_marker(painter, QPointF((ndc.x() + 1) * width() / 2, (1 - ndc.y()) * height() / 2), marked_vertex_);
}

void MeshView::edited(bool interacting) {
  camera_set_ = true;
  camera_moving_ = interacting;
  interacting_ = interacting || hold_interaction_;
  if (interacting) settle_timer_.start();
  update();
  Q_EMIT cameraEdited(camera_, interacting);
}

void MeshView::settle() {
  if (drag_button_ != Qt::NoButton) {
    settle_timer_.start();
    return;
  }
  transient_ = false;
  if (camera_moving_) {
    edited(false);  // the linked panes settle with this one
    return;
  }
  interacting_ = hold_interaction_;
  update();
}

void MeshView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = press_position_ = event->position();
  drag_button_ = event->button();
  event->accept();
}

void MeshView::mouseMoveEvent(QMouseEvent* event) {
  if (drag_button_ == Qt::NoButton) return;
  const QPointF p = event->position();
  const bool pan =
      drag_button_ == Qt::RightButton || drag_button_ == Qt::MiddleButton || (event->modifiers() & Qt::ShiftModifier);
  if (event->modifiers() & Qt::ControlModifier)
    camera_.zoom(std::pow(1.005f, static_cast<float>(last_mouse_.y() - p.y())));
  else if (pan)
    camera_.pan(p - last_mouse_, size());
  else
    camera_.rotate(last_mouse_, p, size());
  last_mouse_ = p;
  edited(true);
}

void MeshView::mouseReleaseEvent(QMouseEvent* event) {
  const bool click = drag_button_ == Qt::LeftButton && event->modifiers() == Qt::NoModifier &&
                     (event->position() - press_position_).manhattanLength() < 4;
  drag_button_ = Qt::NoButton;
  settle_timer_.start();
  event->accept();
  if (!click) return;
  const std::optional<PickHit> hit = pick_at(event->position());
  Q_EMIT vertexClicked(hit ? static_cast<int>(hit->vertex) : -1);
}

void MeshView::mouseDoubleClickEvent(QMouseEvent* event) {
  fit_view();
  edited(false);
  event->accept();
}

void MeshView::wheelEvent(QWheelEvent* event) {
  camera_.zoom(std::pow(1.0015f, static_cast<float>(event->angleDelta().y())));
  edited(true);
  event->accept();
}

}  // namespace meshqa::viewer
