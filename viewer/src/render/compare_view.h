// SPDX-License-Identifier: GPL-3.0-or-later
// The comparison layout: 1, 2 or 3 panes (reference | distorted | distortion map)
// with cameras linked by default (a link toggle per pane), a flip/blink toggle
// that swaps reference and distorted in place, one style for every pane, and a
// colour range that is automatic, fixed, or shared between the panes.
#pragma once

#include <QColor>
#include <QFrame>
#include <QImage>
#include <QJsonObject>
#include <QTimer>
#include <array>
#include <memory>
#include <optional>

#include "meshqa/colormap.h"
#include "render/camera.h"
#include "render/mesh_view.h"

class QLabel;
class QSplitter;
class QToolButton;

namespace meshqa::viewer {

enum class Layout { Single = 1, Pair = 2, Compare = 3 };

// A picture of a widget tree as the screen shows it: the widgets, with every
// visible 3D view painted from its own framebuffer. Null if a view cannot render.
QImage grab_with_views(QWidget* root);

const char* layout_key(Layout layout);
std::optional<Layout> layout_from_key(const QString& key);

// The meshes' colours in the panes: the reference bluish grey, the distorted beige.
inline const QColor kReferenceMaterial(176, 186, 204);
inline const QColor kDistortedMaterial(206, 190, 170);

struct PaneContent {
  std::shared_ptr<const RenderData> geometry;
  std::shared_ptr<const ScalarField> field;
  QString caption;
  QColor material{180, 188, 204};
};

// A pane: a title bar with the link toggle above its 3D view.
class PaneWidget : public QFrame {
  Q_OBJECT

 public:
  PaneWidget(const QString& name, QWidget* parent = nullptr);
  MeshView* view() const { return view_; }
  QToolButton* link_button() const { return link_; }
  bool linked() const;
  void set_title(const QString& title);
  const QString& title() const { return full_title_; }

 Q_SIGNALS:
  void linkToggled(bool linked);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void show_title();

  QString full_title_;
  QLabel* title_;
  QToolButton* link_;
  MeshView* view_;
};

class CompareView : public QWidget {
  Q_OBJECT

 public:
  enum Pane { ReferencePane = 0, DistortedPane = 1, MapPane = 2 };

  explicit CompareView(QWidget* parent = nullptr);

  void set_layout_mode(Layout layout);
  Layout layout_mode() const { return layout_; }

  // What the three panes show, by role; applied together, so the panes, their
  // shared range and the camera fit are updated once.
  void set_contents(PaneContent reference, PaneContent distorted, PaneContent map);
  const PaneContent& content(Pane pane) const { return contents_[pane]; }

  void set_style(const ViewStyle& style);
  const ViewStyle& style() const { return style_; }
  void set_range_mode(RangeMode mode, const ValueRange& fixed = {});
  RangeMode range_mode() const { return range_mode_; }
  const ValueRange& fixed_range() const { return fixed_range_; }
  // The percentile mode's clamp: each pane shows its p-th to (100 - p)-th percentile.
  void set_clamp_percent(double percent);
  double clamp_percent() const { return clamp_percent_; }

  // Flip shows the distorted mesh where the reference was and vice versa.
  void set_flipped(bool flipped);
  bool flipped() const { return flipped_; }
  void set_blinking(bool blinking);
  bool blinking() const { return blink_timer_.isActive(); }

  void fit_all();
  void reset_all();
  const Camera& shared_camera() const { return shared_camera_; }
  void set_shared_camera(const Camera& camera);

  // The visible panes as one picture, title bars included.
  QImage grab_layout();
  // The visible panes side by side without their title bars, at `scale` times their
  // size (null when a pane cannot be drawn).
  QImage render_panes(qreal scale);
  // Pane by its role (whatever the flip), and the widget showing it.
  PaneWidget* pane(Pane pane) const;
  MeshView* view(Pane pane) const { return this->pane(pane)->view(); }
  // The shown pane under a point of the screen, if any.
  std::optional<Pane> pane_at(const QPoint& global) const;

  QJsonObject state() const;
  void restore_state(const QJsonObject& state);

  // Picking: a click on a pane's mesh picks its nearest vertex, marked in that pane
  // and in every linked pane (as the corresponding vertex of the mesh there). A
  // click on the picked vertex or off the mesh, or clear_pick(), clears it.
  struct Pick {
    std::shared_ptr<const RenderData> on;  // the mesh it was picked on
    int vertex = -1;
  };
  const Pick& pick() const { return pick_; }
  void pick_vertex(Pane pane, int vertex);
  void clear_pick();

 Q_SIGNALS:
  void layoutChanged(meshqa::viewer::Layout layout);
  void flipChanged(bool flipped);
  void pickChanged();

 private:
  void show_contents();
  void update_ranges();
  void clicked(int slot, int vertex);
  void equalise_zoom();
  void mark_pick();
  void camera_edited(int slot, const Camera& camera, bool interacting);
  int slot_of(Pane pane) const;
  void frame(Camera& camera, const RenderData& geometry);
  float narrowest_aspect() const;
  const RenderData* framed_geometry() const;

  QSplitter* splitter_;
  std::array<PaneWidget*, 3> slots_{};  // in screen order, left to right
  std::array<PaneContent, 3> contents_;
  // Whether the layout shows slot 0, 1 or 2 (the widgets say so only once shown).
  bool shown(int slot) const;
  Layout layout_ = Layout::Compare;
  ViewStyle style_;
  RangeMode range_mode_ = RangeMode::Automatic;
  ValueRange fixed_range_{0, 1};
  double clamp_percent_ = 1.0;
  bool flipped_ = false;
  bool camera_initialised_ = false;
  bool camera_placed_ = false;  // moved by hand or restored: no automatic refit
  float fitted_aspect_ = 0;     // of the narrowest pane at the last fit
  Camera shared_camera_;
  Pick pick_;
  int pick_slot_ = -1;
  QTimer blink_timer_;
};

}  // namespace meshqa::viewer
