// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels/smoothing_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "meshqa/registry.h"
#include "panels/param_form.h"

namespace meshqa::viewer {
namespace {

constexpr int kSliderSteps = 1000;
constexpr int kDebounceMs = 120;

// A range over three decades or more (a time step of 1e-9 to 1, iterations 0 to
// 100000) gets a logarithmic slider, or its useful low end would sit on the first
// step. Ranges from 0 use log(1 + x).
bool logarithmic(const ParamSpec& spec) {
  if (*spec.min > 0) return *spec.max / *spec.min >= 1e3;
  return *spec.min == 0 && *spec.max >= 1e3;
}

double slider_fraction(const ParamSpec& spec, double value) {
  double t = (value - *spec.min) / (*spec.max - *spec.min);
  if (logarithmic(spec))
    t = *spec.min > 0 ? std::log(value / *spec.min) / std::log(*spec.max / *spec.min)
                      : std::log1p(value) / std::log1p(*spec.max);
  return std::clamp(t, 0.0, 1.0);
}

double value_at_fraction(const ParamSpec& spec, double t) {
  if (!logarithmic(spec)) return *spec.min + t * (*spec.max - *spec.min);
  return *spec.min > 0 ? *spec.min * std::pow(*spec.max / *spec.min, t) : std::expm1(t * std::log1p(*spec.max));
}

int slider_position(const ParamSpec& spec, double value) {
  return static_cast<int>(std::lround(slider_fraction(spec, value) * kSliderSteps));
}

double numeric(const ParamValue& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return std::get<double>(value);
}

}  // namespace

// The plugin declares both: its role, and which parameter is its strength.
bool SmoothingPanel::is_smoothing(const Filter& filter) {
  return filter.info().role == FilterRole::Smoothing && strength_index(filter) >= 0;
}

int SmoothingPanel::strength_index(const Filter& filter) {
  const ParamList params = filter.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ParamSpec& p = params[i];
    if (p.name != filter.info().strength) continue;
    const bool numeric_type = p.type == ParamType::Real || p.type == ParamType::Int;
    if (numeric_type && p.min && p.max && std::isfinite(*p.min) && std::isfinite(*p.max) && *p.max > *p.min)
      return static_cast<int>(i);
  }
  return -1;
}

SmoothingPanel::SmoothingPanel(const PluginRegistry& registry, QWidget* parent) : QWidget(parent) {
  for (const auto& f : registry.filters())
    if (is_smoothing(*f)) filters_.push_back(f);
  // MEPP's Laplacian first (the seed paper's filter), the rest by name: plugin
  // load order follows the directory listing and must not pick the default.
  std::stable_sort(filters_.begin(), filters_.end(), [](const auto& a, const auto& b) {
    const bool a_first = a->info().id == "laplacian", b_first = b->info().id == "laplacian";
    if (a_first != b_first) return a_first;
    return a->info().name < b->info().name;
  });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  chooser_ = new QComboBox(this);
  chooser_->setObjectName(QStringLiteral("smoothingFilter"));
  for (const auto& f : filters_)
    chooser_->addItem(QString::fromStdString(f->info().name), QString::fromStdString(f->info().id));
  layout->addWidget(chooser_);

  strength_label_ = new QLabel(this);
  layout->addWidget(strength_label_);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("strengthSlider"));
  slider_->setRange(0, kSliderSteps);
  slider_->setPageStep(kSliderSteps / 20);
  layout->addWidget(slider_);

  form_host_ = new QWidget(this);
  form_layout_ = new QVBoxLayout(form_host_);
  form_layout_->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(form_host_);

  live_ = new QCheckBox(tr("Live preview"), this);
  live_->setObjectName(QStringLiteral("livePreview"));
  live_->setChecked(true);
  layout->addWidget(live_);
  auto* buttons = new QHBoxLayout;
  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setObjectName(QStringLiteral("applySmoothing"));
  apply_->setToolTip(tr("Make the smoothed mesh a new version of the distorted model (Ctrl+Z undoes it)"));
  discard_ = new QPushButton(tr("Discard preview"), this);
  buttons->addWidget(apply_);
  buttons->addWidget(discard_);
  layout->addLayout(buttons);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);

  if (filters_.empty()) {
    status_->setText(tr("No smoothing plugin is loaded."));
    setEnabled(false);
  }
  connect_controls();
  rebuild_form();
}

void SmoothingPanel::connect_controls() {
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, [this] {
    if (live_preview()) Q_EMIT previewRequested(false);
  });
  connect(slider_, &QSlider::valueChanged, this, [this] {
    show_strength();
    changed();
  });
  // The hand has stopped: the value it left is the one to show, without waiting
  // for the next request slot.
  connect(slider_, &QSlider::sliderReleased, this, [this] {
    debounce_.stop();
    if (live_preview()) Q_EMIT previewRequested(true);
  });
  connect(chooser_, &QComboBox::currentIndexChanged, this, [this] {
    rebuild_form();
    changed();
  });
  connect(live_, &QCheckBox::toggled, this, [this](bool on) {
    if (on)
      changed();
    else
      Q_EMIT discardRequested();
  });
  connect(apply_, &QPushButton::clicked, this, &SmoothingPanel::applyRequested);
  connect(discard_, &QPushButton::clicked, this, &SmoothingPanel::discardRequested);
}

std::shared_ptr<const Filter> SmoothingPanel::filter() const {
  const int i = chooser_->currentIndex();
  return i >= 0 && i < static_cast<int>(filters_.size()) ? filters_[static_cast<std::size_t>(i)] : nullptr;
}

bool SmoothingPanel::select_filter(const QString& id) {
  const int i = chooser_->findData(id);
  if (i < 0) return false;
  chooser_->setCurrentIndex(i);
  return true;
}

std::optional<ParamSpec> SmoothingPanel::strength_spec() const {
  const auto f = filter();
  if (!f) return std::nullopt;
  return f->parameters()[static_cast<std::size_t>(strength_index(*f))];
}

void SmoothingPanel::rebuild_form() {
  delete form_;
  form_ = nullptr;
  const auto f = filter();
  if (!f) return;
  const ParamSpec strength = *strength_spec();
  form_ = new ParamForm(f->parameters(), nullptr, form_host_, {strength.name});
  form_layout_->addWidget(form_);
  connect(form_, &ParamForm::changed, this, &SmoothingPanel::changed);
  // Start where the plugin's default strength is.
  const double def = numeric(strength.default_value);
  const QSignalBlocker block(slider_);
  slider_->setValue(slider_position(strength, def));
  show_strength();
}

void SmoothingPanel::set_strength(double value) {
  if (const auto spec = strength_spec()) slider_->setValue(slider_position(*spec, value));
}

double SmoothingPanel::strength() const {
  const auto spec = strength_spec();
  return spec ? value_at_fraction(*spec, static_cast<double>(slider_->value()) / kSliderSteps) : 0;
}

void SmoothingPanel::show_strength() {
  const auto spec = strength_spec();
  if (!spec) return;
  strength_label_->setText(tr("%1: %2")
                               .arg(QString::fromStdString(spec->label.empty() ? spec->name : spec->label))
                               .arg(strength(), 0, 'g', 4));
  strength_label_->setToolTip(QString::fromStdString(spec->help));
}

std::map<std::string, ParamValue> SmoothingPanel::values() const {
  const auto spec = strength_spec();
  if (!spec || !form_) return {};
  std::map<std::string, ParamValue> out = form_->values();
  if (spec->type == ParamType::Int)
    out[spec->name] = static_cast<std::int64_t>(std::llround(strength()));
  else
    out[spec->name] = strength();
  return out;
}

bool SmoothingPanel::live_preview() const { return live_->isChecked(); }

bool SmoothingPanel::dragging() const { return slider_->isSliderDown(); }

void SmoothingPanel::set_status(const QString& text) { status_->setText(text); }

// Not restarted by every change: while the slider keeps moving, a preview is still
// asked for every kDebounceMs, so it follows the hand instead of waiting for a pause.
void SmoothingPanel::changed() {
  if (!debounce_.isActive()) debounce_.start();
}

}  // namespace meshqa::viewer
