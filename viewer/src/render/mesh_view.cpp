// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/mesh_view.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <cmath>

namespace meshqa::viewer {
namespace {

constexpr int kSettleMs = 250;  // still camera for this long: back to full resolution
int g_samples = -1;             // -1: the default surface format's

RendererFactory& renderer_factory() {
  static RendererFactory factory;
  return factory;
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
  if (!context()) return;
  // The base class destroys the context after this object's members are gone.
  disconnect(context(), nullptr, this, nullptr);
  if (renderer_) {
    makeCurrent();
    release_renderer();
    doneCurrent();
  }
}

void MeshView::set_renderer_factory(RendererFactory factory) { renderer_factory() = std::move(factory); }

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
  const RendererFactory& factory = renderer_factory();
  renderer_ = factory ? factory() : make_gl_renderer();
  gl_error_ = renderer_->initialise();
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    release_renderer();
    doneCurrent();
  });
  geometry_dirty_ = data_ != nullptr;  // a new renderer holds nothing yet
  scalars_dirty_ = true;
}

void MeshView::release_renderer() {
  if (renderer_) renderer_->release();
  renderer_.reset();
}

bool MeshView::field_drawn() const { return field_ && data_ && field_->gpu_values.size() == data_->vertex_count(); }

void MeshView::paintGL() {
  const qreal ratio = devicePixelRatioF();
  render_frame(this, QSize(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio)));
  ++frames_drawn_;
}

// One frame into the bound framebuffer of that many pixels; the overlay is painted
// on `overlay` in widget coordinates (its device pixel ratio scales it).
void MeshView::render_frame(QPaintDevice* overlay, const QSize& pixels) {
  if (renderer_) {
    const bool ready = gl_ready();
    if (ready && geometry_dirty_) {
      renderer_->set_geometry(data_);
      geometry_dirty_ = false;
      scalars_dirty_ = true;  // the buffers swapped in may hold another field
    }
    if (ready && scalars_dirty_) {
      // A field that does not match the mesh (another vertex count) is not drawn.
      renderer_->set_values(field_drawn() ? field_ : nullptr);
      scalars_dirty_ = false;
    }
    Frame frame;
    frame.pixels = pixels;
    frame.mvp = mvp();
    frame.modelview = camera_.view();
    frame.style = style_;
    frame.scale = scale_;
    frame.material = material_;
    frame.level = level_to_draw();
    renderer_->draw(frame);
  }
  draw_overlay(overlay);
}

// Full resolution when still; in motion the finest proxy level within the budget,
// else the coarsest there is. Vertex clustering only lands near its target
// triangle count, so a level up to a quarter over the budget still counts.
int MeshView::level_to_draw() {
  drawn_triangles_ = data_ ? data_->triangle_count() : 0;
  drew_proxy_ = false;
  if (!interacting_ || !data_) return 0;
  int index = 0;
  for (const RenderData* level = data_->proxy.get(); level; level = level->proxy.get()) {
    ++index;
    drawn_triangles_ = level->triangle_count();
    drew_proxy_ = true;
    if (drawn_triangles_ <= motion_budget_ + motion_budget_ / 4) break;
  }
  return index;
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
  if (field_drawn()) draw_legend(painter, legend_rect(size()), *field_, scale_, style_.colormap, style_.reversed);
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
