// SPDX-License-Identifier: GPL-3.0-or-later
// Interactive smoothing: a strength slider (0–1) over any smoothing filter of the
// registry, with the filter's other parameters (iterations, preserve boundaries,
// ...) generated from its declaration. Moving a control asks for a live preview
// at most every 120 ms, and at once when the slider is let go; Apply turns the
// result into a new version.
//
// A smoothing filter is one whose name or id says "smooth"; its strength is its
// first real parameter with a finite range, which the slider spans.
#pragma once

#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "meshqa/parameters.h"
#include "meshqa/plugin.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QVBoxLayout;

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::viewer {

class ParamForm;

class SmoothingPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SmoothingPanel(const PluginRegistry& registry, QWidget* parent = nullptr);

  static bool is_smoothing(const Filter& filter);
  // Index in filter.parameters() of the strength parameter the plugin declares (a
  // bounded real or integer), or -1.
  static int strength_index(const Filter& filter);

  std::shared_ptr<const Filter> filter() const;
  bool select_filter(const QString& id);
  // The typed values of every parameter (strength from the slider).
  std::map<std::string, ParamValue> values() const;
  double strength() const;  // the parameter's value
  // Moves the slider to the step nearest to the value (which asks for a preview).
  void set_strength(double value);
  bool live_preview() const;
  QSlider* slider() const { return slider_; }
  QPushButton* apply_button() const { return apply_; }
  int debounce_ms() const { return debounce_.interval(); }
  // True while a slider change waits for its preview request.
  bool request_pending() const { return debounce_.isActive(); }
  // True while the hand holds the slider: more values are coming.
  bool dragging() const;
  // Shows how the last preview went ("preview: 12 ms").
  void set_status(const QString& text);

 Q_SIGNALS:
  // `released`: the slider was let go, so this value is the one to keep; a
  // preview of an older value still being made is of no more use.
  void previewRequested(bool released);
  void applyRequested();
  void discardRequested();

 private:
  // The parameter the slider drives, of the chosen filter.
  std::optional<ParamSpec> strength_spec() const;
  void connect_controls();
  void rebuild_form();
  void changed();
  void show_strength();

  std::vector<std::shared_ptr<const Filter>> filters_;
  QComboBox* chooser_;
  QLabel* strength_label_;
  QSlider* slider_;
  QWidget* form_host_;
  QVBoxLayout* form_layout_;
  ParamForm* form_ = nullptr;
  QCheckBox* live_;
  QPushButton* apply_;
  QPushButton* discard_;
  QLabel* status_;
  QTimer debounce_;
};

}  // namespace meshqa::viewer
