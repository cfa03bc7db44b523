// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/compare_view.h"

#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QPainter>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace meshqa::viewer {
namespace {

constexpr int kBlinkMs = 700;

const char* const kSlotNames[3] = {"reference", "distorted", "map"};

}  // namespace

const char* layout_key(Layout layout) {
  switch (layout) {
    case Layout::Single:
      return "single";
    case Layout::Pair:
      return "pair";
    case Layout::Compare:
      return "compare";
  }
  return "compare";
}

std::optional<Layout> layout_from_key(const QString& key) {
  for (Layout l : {Layout::Single, Layout::Pair, Layout::Compare})
    if (key == QLatin1String(layout_key(l))) return l;
  return std::nullopt;
}

PaneWidget::PaneWidget(const QString& name, QWidget* parent) : QFrame(parent) {
  setObjectName(QStringLiteral("pane:%1").arg(name));
  setFrameShape(QFrame::StyledPanel);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(1, 1, 1, 1);
  layout->setSpacing(0);
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(6, 2, 2, 2);
  title_ = new QLabel(this);
  title_->setTextFormat(Qt::PlainText);
  // A longer title must not widen the pane (which would resize and redraw the view).
  title_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  link_ = new QToolButton(this);
  link_->setObjectName(QStringLiteral("link:%1").arg(name));
  link_->setCheckable(true);
  link_->setChecked(true);
  link_->setAutoRaise(true);
  link_->setText(tr("Linked"));
  link_->setToolTip(tr("Camera linked with the other linked panes; click to move this pane on its own"));
  connect(link_, &QToolButton::toggled, this, [this](bool on) {
    link_->setText(on ? tr("Linked") : tr("Unlinked"));
    Q_EMIT linkToggled(on);
  });
  bar->addWidget(title_, 1);
  bar->addWidget(link_);
  layout->addLayout(bar);
  view_ = new MeshView(this);
  view_->setObjectName(QStringLiteral("view:%1").arg(name));
  layout->addWidget(view_, 1);
}

bool PaneWidget::linked() const { return link_->isChecked(); }

void PaneWidget::set_title(const QString& title) {
  full_title_ = title;
  title_->setToolTip(title);
  show_title();
}

// Elided in the middle: the role in front and the mesh or map name at the end
// both stay readable in a narrow pane.
void PaneWidget::show_title() {
  title_->setText(title_->fontMetrics().elidedText(full_title_, Qt::ElideMiddle, std::max(0, title_->width())));
}

void PaneWidget::resizeEvent(QResizeEvent* event) {
  QFrame::resizeEvent(event);
  show_title();
}

CompareView::CompareView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->setChildrenCollapsible(false);
  layout->addWidget(splitter_);
  for (int s = 0; s < 3; ++s) {
    slots_[s] = new PaneWidget(QString::fromLatin1(kSlotNames[s]), splitter_);
    splitter_->addWidget(slots_[s]);
    splitter_->setStretchFactor(s, 1);
    connect(slots_[s]->view(), &MeshView::cameraEdited, this,
            [this, s](const Camera& camera, bool interacting) { camera_edited(s, camera, interacting); });
    connect(slots_[s], &PaneWidget::linkToggled, this, [this, s](bool linked) {
      if (linked && camera_initialised_) slots_[s]->view()->set_camera(shared_camera_, false);
      mark_pick();
      equalise_zoom();
    });
    connect(slots_[s]->view(), &MeshView::vertexClicked, this, [this, s](int vertex) { clicked(s, vertex); });
    connect(slots_[s]->view(), &MeshView::areaChanged, this, &CompareView::equalise_zoom);
  }
  blink_timer_.setInterval(kBlinkMs);
  connect(&blink_timer_, &QTimer::timeout, this, [this] { set_flipped(!flipped_); });
  set_layout_mode(Layout::Compare);
}

int CompareView::slot_of(Pane pane) const {
  if (pane == MapPane) return 2;
  return (pane == ReferencePane) != flipped_ ? 0 : 1;
}

PaneWidget* CompareView::pane(Pane pane) const { return slots_[slot_of(pane)]; }

std::optional<CompareView::Pane> CompareView::pane_at(const QPoint& global) const {
  for (Pane p : {ReferencePane, DistortedPane, MapPane}) {
    const PaneWidget* w = pane(p);
    if (w->isVisible() && w->rect().contains(w->mapFromGlobal(global))) return p;
  }
  return std::nullopt;
}

void CompareView::set_layout_mode(Layout layout) {
  layout_ = layout;
  for (int s = 0; s < 3; ++s) slots_[s]->setVisible(shown(s));
  const int n = static_cast<int>(layout);
  // Linked panes move together: each gets its share of the motion budget.
  for (PaneWidget* p : slots_) p->view()->set_motion_budget(kProxyTriangles / static_cast<std::size_t>(n));
  QList<int> sizes;
  for (int s = 0; s < 3; ++s) sizes << (shown(s) ? 1000 / n : 0);
  splitter_->setSizes(sizes);
  update_ranges();
  equalise_zoom();
  Q_EMIT layoutChanged(layout);
}

// Single shows the distorted mesh; Pair adds the reference on its left.
bool CompareView::shown(int slot) const {
  if (slot == 0) return layout_ != Layout::Single;
  if (slot == 2) return layout_ == Layout::Compare;
  return true;
}

void CompareView::set_contents(PaneContent reference, PaneContent distorted, PaneContent map) {
  contents_ = {std::move(reference), std::move(distorted), std::move(map)};
  // The camera starts framed on the first mesh shown.
  for (const PaneContent& c : contents_)
    if (c.geometry && !camera_initialised_) {
      shared_camera_ = Camera();
      frame(shared_camera_, *c.geometry);
      camera_initialised_ = true;
      for (PaneWidget* p : slots_) p->view()->set_camera(shared_camera_, false);
    }
  show_contents();
}

void CompareView::show_contents() {
  for (Pane p : {ReferencePane, DistortedPane, MapPane}) {
    PaneWidget* w = pane(p);
    const PaneContent& c = contents_[p];
    w->view()->set_geometry(c.geometry, c.material);
    w->view()->set_field(c.field);
    w->set_title(c.caption);
  }
  update_ranges();
  mark_pick();
  // A legend that comes with a metric's map narrows its pane: refit, unless the
  // camera was placed by hand or by a session.
  if (camera_initialised_ && !camera_placed_ && narrowest_aspect() != fitted_aspect_) fit_all();
}

float CompareView::narrowest_aspect() const {
  float aspect = slots_[1]->view()->aspect();
  for (int s = 0; s < 3; ++s)
    if (shown(s)) aspect = std::min(aspect, slots_[s]->view()->aspect());
  return aspect;
}

void CompareView::update_ranges() {
  std::optional<ValueRange> shared;
  for (int s = 0; s < 3; ++s) {
    const auto& field = slots_[s]->view()->field();
    if (!shown(s) || !field) continue;
    shared = shared ? merge(*shared, field->range) : field->range;
  }
  for (PaneWidget* p : slots_) {
    MeshView* v = p->view();
    if (!v->field()) continue;
    switch (range_mode_) {
      case RangeMode::Automatic:
        v->set_range(v->field()->range);
        break;
      case RangeMode::Fixed:
        v->set_range(fixed_range_);
        break;
      case RangeMode::Shared:
        v->set_range(shared.value_or(v->field()->range));
        break;
      case RangeMode::Percentile:
        v->set_range(percentile_range(v->field()->values, clamp_percent_));
        break;
    }
  }
}

void CompareView::set_style(const ViewStyle& style) {
  style_ = style;
  for (PaneWidget* p : slots_) p->view()->set_style(style);
}

void CompareView::set_range_mode(RangeMode mode, const ValueRange& fixed) {
  range_mode_ = mode;
  if (mode == RangeMode::Fixed) fixed_range_ = fixed;
  update_ranges();
}

void CompareView::set_clamp_percent(double percent) {
  clamp_percent_ = std::clamp(percent, 0.0, 50.0);
  update_ranges();
}

void CompareView::set_flipped(bool flipped) {
  if (flipped == flipped_) return;
  flipped_ = flipped;
  show_contents();
  Q_EMIT flipChanged(flipped_);
}

void CompareView::set_blinking(bool blinking) {
  if (blinking) {
    blink_timer_.start();
  } else {
    blink_timer_.stop();
    set_flipped(false);
  }
}

void CompareView::camera_edited(int slot, const Camera& camera, bool interacting) {
  camera_placed_ = true;
  if (!slots_[slot]->linked()) return;
  shared_camera_ = camera;
  for (int s = 0; s < 3; ++s)
    if (s != slot && slots_[s]->linked()) slots_[s]->view()->set_camera(camera, interacting);
}

void CompareView::set_shared_camera(const Camera& camera) {
  shared_camera_ = camera;
  camera_initialised_ = true;
  for (PaneWidget* p : slots_)
    if (p->linked()) p->view()->set_camera(camera, false);
}

// Fits the box of the geometry to the narrowest visible pane, so that the shared
// camera shows the whole mesh in each of them.
void CompareView::frame(Camera& camera, const RenderData& geometry) {
  fitted_aspect_ = narrowest_aspect();
  camera.fit_box(QVector3D(geometry.bbox_min[0], geometry.bbox_min[1], geometry.bbox_min[2]),
                 QVector3D(geometry.bbox_max[0], geometry.bbox_max[1], geometry.bbox_max[2]), fitted_aspect_);
}

// The cameras frame the reference, or the distorted mesh when there is none.
const RenderData* CompareView::framed_geometry() const {
  const auto& ref = contents_[ReferencePane].geometry;
  return ref ? ref.get() : contents_[DistortedPane].geometry.get();
}

void CompareView::fit_all() {
  const RenderData* basis = framed_geometry();
  if (!basis) return;
  Camera camera = shared_camera_;
  frame(camera, *basis);
  set_shared_camera(camera);
}

void CompareView::reset_all() {
  const RenderData* basis = framed_geometry();
  if (!basis) return;
  Camera camera;
  frame(camera, *basis);
  for (PaneWidget* p : slots_) p->link_button()->setChecked(true);
  set_shared_camera(camera);
}

QImage grab_with_views(QWidget* root) {
  QImage image = root->grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  for (MeshView* v : root->findChildren<MeshView*>()) {
    if (!v->isVisibleTo(root)) continue;
    const QImage frame = v->grabFramebuffer();
    if (frame.isNull() || !v->gl_error().isEmpty()) return QImage();
    painter.drawImage(QRect(v->mapTo(root, QPoint(0, 0)), v->size()), frame);
  }
  return image;
}

QImage CompareView::grab_layout() { return grab_with_views(this); }

QImage CompareView::render_panes(qreal scale) {
  std::vector<QImage> images;
  int width = 0, height = 0;
  for (int s = 0; s < 3; ++s) {
    if (!shown(s)) continue;
    images.push_back(slots_[s]->view()->render_image(scale));
    if (images.back().isNull()) return {};
    width += images.back().width();
    height = std::max(height, images.back().height());
  }
  QImage out(width, height, QImage::Format_RGB32);
  out.fill(Qt::white);
  QPainter painter(&out);
  int x = 0;
  for (const QImage& image : images) {
    painter.drawImage(x, 0, image);
    x += image.width();
  }
  return out;
}

QJsonObject CompareView::state() const {
  QJsonArray linked;
  for (PaneWidget* p : slots_) linked.append(p->linked());
  return {
      {"layout", layout_key(layout_)},
      {"camera", shared_camera_.to_json()},
      {"linked", linked},
      {"shading", shading_key(style_.shading)},
      {"lighting", style_.lighting},
      {"colormap", colormap_info(style_.colormap).key},
      {"reversed", style_.reversed},
      {"log_scale", style_.log_scale},
      {"range", range_mode_key(range_mode_)},
      {"clamp_percent", clamp_percent_},
      {"fixed_range", QJsonArray{fixed_range_.lo, fixed_range_.hi}},
  };
}

void CompareView::restore_state(const QJsonObject& state) {
  if (auto l = layout_from_key(state.value("layout").toString())) set_layout_mode(*l);
  ViewStyle style = style_;
  style.shading = shading_from_key(state.value("shading").toString()).value_or(style.shading);
  style.lighting = state.value("lighting").toBool(style.lighting);
  if (auto c = colormap_from_key(state.value("colormap").toString().toStdString())) style.colormap = *c;
  style.reversed = state.value("reversed").toBool(style.reversed);
  style.log_scale = state.value("log_scale").toBool(style.log_scale);
  set_style(style);
  const double percent = state.value("clamp_percent").toDouble(clamp_percent_);
  if (std::isfinite(percent)) clamp_percent_ = std::clamp(percent, 0.0, 50.0);
  const QJsonArray fixed = state.value("fixed_range").toArray();
  ValueRange range = fixed_range_;
  if (fixed.size() == 2 && fixed[0].toDouble() <= fixed[1].toDouble())
    range = {fixed[0].toDouble(), fixed[1].toDouble()};
  const auto mode = range_mode_from_key(state.value("range").toString().toStdString()).value_or(range_mode_);
  fixed_range_ = range;
  set_range_mode(mode, range);
  const QJsonArray linked = state.value("linked").toArray();
  for (int s = 0; s < 3 && s < linked.size(); ++s) slots_[s]->link_button()->setChecked(linked[s].toBool(true));
  if (state.contains("camera")) {
    Camera camera = shared_camera_;
    camera.from_json(state.value("camera").toObject());
    set_shared_camera(camera);
    camera_placed_ = true;
  }
}

// One camera draws at one scale in every linked pane: the field of view spans the
// shortest side among their mesh areas, so a pane whose legend takes room does not
// draw its mesh smaller.
void CompareView::equalise_zoom() {
  qreal span = 0;
  for (int s = 0; s < 3; ++s)
    if (shown(s) && slots_[s]->linked()) {
      const QRectF area = slots_[s]->view()->mesh_area();
      const qreal side = std::min(area.width(), area.height());
      span = span > 0 ? std::min(span, side) : side;
    }
  for (int s = 0; s < 3; ++s) slots_[s]->view()->set_zoom_span(slots_[s]->linked() ? span : 0);
}

void CompareView::clicked(int slot, int vertex) {
  const auto& on = slots_[slot]->view()->geometry();
  if (vertex < 0 || !on || (pick_.on == on && pick_.vertex == vertex)) {
    clear_pick();
    return;
  }
  pick_ = {on, vertex};
  pick_slot_ = slot;
  mark_pick();
  Q_EMIT pickChanged();
}

void CompareView::pick_vertex(Pane pane, int vertex) { clicked(slot_of(pane), vertex); }

void CompareView::clear_pick() {
  const bool had = pick_.vertex >= 0;
  pick_ = {};
  pick_slot_ = -1;
  mark_pick();
  if (had) Q_EMIT pickChanged();
}

// The picked pane marks the vertex; linked panes mark their corresponding vertex.
void CompareView::mark_pick() {
  const bool source_linked = pick_slot_ >= 0 && slots_[pick_slot_]->linked();
  for (int s = 0; s < 3; ++s) {
    MeshView* v = slots_[s]->view();
    const bool marks =
        pick_.vertex >= 0 && v->geometry() && (s == pick_slot_ || (source_linked && slots_[s]->linked()));
    v->set_marked_vertex(marks ? static_cast<int>(corresponding_vertex(
                                     *pick_.on, static_cast<std::uint32_t>(pick_.vertex), *v->geometry()))
                               : -1);
  }
}

}  // namespace meshqa::viewer
