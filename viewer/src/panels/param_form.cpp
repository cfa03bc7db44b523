// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels/param_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>

#include "meshqa/error.h"

namespace meshqa::viewer {
namespace {

QString tooltip(const ParamSpec& spec) {
  QString text = QString::fromStdString(spec.help);
  if (spec.min || spec.max) {
    const QString lo = spec.min ? QString::number(*spec.min, 'g', 10) : QStringLiteral("−∞");
    const QString hi = spec.max ? QString::number(*spec.max, 'g', 10) : QStringLiteral("∞");
    text += QStringLiteral("\nRange: [%1, %2]").arg(lo, hi);
  }
  if (!spec.default_description.empty())
    text += QStringLiteral("\nDefault: %1").arg(QString::fromStdString(spec.default_description));
  return text + QStringLiteral("\n(--%1)").arg(QString::fromStdString(spec.name));
}

class BoolEditor : public ParamEditor {
 public:
  BoolEditor(QWidget* parent, const std::function<void()>& changed) : box_(new QCheckBox(parent)) {
    QObject::connect(box_, &QCheckBox::toggled, box_, [changed] { changed(); });
  }
  QWidget* widget() override { return box_; }
  ParamValue value() const override { return box_->isChecked(); }
  void set_value(const ParamValue& v) override {
    if (auto b = std::get_if<bool>(&v)) box_->setChecked(*b);
  }

 private:
  QCheckBox* box_;
};

class IntEditor : public ParamEditor {
 public:
  IntEditor(const ParamSpec& spec, QWidget* parent, const std::function<void()>& changed) : box_(new QSpinBox(parent)) {
    // A spin box holds an int: wider declared ranges are cut to what it can show.
    box_->setRange(static_cast<int>(std::max<double>(spec.min.value_or(INT_MIN), INT_MIN)),
                   static_cast<int>(std::min<double>(spec.max.value_or(INT_MAX), INT_MAX)));
    box_->setSuffix(spec.unit.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(spec.unit));
    box_->setGroupSeparatorShown(true);
    box_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    QObject::connect(box_, &QSpinBox::valueChanged, box_, [changed] { changed(); });
  }
  QWidget* widget() override { return box_; }
  ParamValue value() const override { return static_cast<std::int64_t>(box_->value()); }
  void set_value(const ParamValue& v) override {
    if (auto i = std::get_if<std::int64_t>(&v))
      box_->setValue(static_cast<int>(std::clamp<std::int64_t>(*i, box_->minimum(), box_->maximum())));
  }

 private:
  QSpinBox* box_;
};

// Enough decimals to show the smallest meaningful value of the parameter.
int decimals_for(const ParamSpec& spec) {
  double smallest = 1.0;
  const double* fallback = std::get_if<double>(&spec.default_value);
  for (double v : {spec.min.value_or(0.0), spec.max.value_or(0.0), fallback ? *fallback : 0.0})
    if (v != 0 && std::isfinite(v)) smallest = std::min(smallest, std::abs(v));
  return std::clamp(static_cast<int>(std::ceil(-std::log10(smallest))) + 3, 3, 12);
}

class RealEditor : public ParamEditor {
 public:
  RealEditor(const ParamSpec& spec, QWidget* parent, const std::function<void()>& changed)
      : box_(new QDoubleSpinBox(parent)) {
    box_->setDecimals(decimals_for(spec));
    box_->setRange(spec.min.value_or(-1e300), spec.max.value_or(1e300));
    box_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    box_->setSuffix(spec.unit.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(spec.unit));
    QObject::connect(box_, &QDoubleSpinBox::valueChanged, box_, [changed] { changed(); });
  }
  QWidget* widget() override { return box_; }
  ParamValue value() const override { return box_->value(); }
  void set_value(const ParamValue& v) override {
    if (auto d = std::get_if<double>(&v)) box_->setValue(*d);
    if (auto i = std::get_if<std::int64_t>(&v)) box_->setValue(static_cast<double>(*i));
  }

 private:
  QDoubleSpinBox* box_;
};

class ChoiceEditor : public ParamEditor {
 public:
  ChoiceEditor(const ParamSpec& spec, QWidget* parent, const std::function<void()>& changed)
      : box_(new QComboBox(parent)) {
    for (const auto& c : spec.choices) box_->addItem(QString::fromStdString(c));
    QObject::connect(box_, &QComboBox::currentIndexChanged, box_, [changed] { changed(); });
  }
  QWidget* widget() override { return box_; }
  ParamValue value() const override { return box_->currentText().toStdString(); }
  void set_value(const ParamValue& v) override {
    if (auto s = std::get_if<std::string>(&v)) box_->setCurrentText(QString::fromStdString(*s));
  }

 private:
  QComboBox* box_;
};

EditorRegistry make_standard() {
  EditorRegistry r;
  r.add(ParamType::Bool, [](const ParamSpec&, QWidget* parent, std::function<void()> changed) {
    return std::make_unique<BoolEditor>(parent, changed);
  });
  r.add(ParamType::Int, [](const ParamSpec& spec, QWidget* parent, std::function<void()> changed) {
    return std::make_unique<IntEditor>(spec, parent, changed);
  });
  r.add(ParamType::Real, [](const ParamSpec& spec, QWidget* parent, std::function<void()> changed) {
    return std::make_unique<RealEditor>(spec, parent, changed);
  });
  r.add(ParamType::Choice, [](const ParamSpec& spec, QWidget* parent, std::function<void()> changed) {
    return std::make_unique<ChoiceEditor>(spec, parent, changed);
  });
  return r;
}

}  // namespace

const EditorRegistry& EditorRegistry::standard() {
  static const EditorRegistry registry = make_standard();
  return registry;
}

std::unique_ptr<ParamEditor> EditorRegistry::create(const ParamSpec& spec, QWidget* parent,
                                                    std::function<void()> changed) const {
  auto it = factories_.find(spec.type);
  if (it == factories_.end())
    throw ParameterError("no editor for parameter '" + spec.name + "' of type " + type_name(spec.type));
  return it->second(spec, parent, std::move(changed));
}

ParamForm::ParamForm(const ParamList& specs, const Mesh* mesh, QWidget* parent, const std::set<std::string>& hidden,
                     const EditorRegistry& registry)
    : QWidget(parent), specs_(specs), mesh_(mesh) {
  auto* layout = new QFormLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  for (const ParamSpec& spec : specs_) {
    if (hidden.count(spec.name)) continue;
    auto editor = registry.create(spec, this, [this] { Q_EMIT changed(); });
    QWidget* w = editor->widget();
    w->setObjectName(QStringLiteral("param:%1").arg(QString::fromStdString(spec.name)));
    w->setToolTip(tooltip(spec));
    const QString label = QString::fromStdString(spec.label.empty() ? spec.name : spec.label);
    auto* caption = new QLabel(label + QStringLiteral(":"), this);
    caption->setToolTip(w->toolTip());
    caption->setBuddy(w);
    layout->addRow(caption, w);
    editors_[spec.name] = std::move(editor);
  }
  restore_defaults();
}

ParamForm::~ParamForm() = default;

std::map<std::string, ParamValue> ParamForm::values() const {
  std::map<std::string, ParamValue> out;
  for (const auto& [name, editor] : editors_) out[name] = editor->value();
  return out;
}

void ParamForm::set_value(const std::string& name, const ParamValue& value) {
  auto it = editors_.find(name);
  if (it != editors_.end()) it->second->set_value(value);
}

void ParamForm::set_values(const std::map<std::string, ParamValue>& values) {
  for (const auto& [name, value] : values) set_value(name, value);
}

void ParamForm::restore_defaults() {
  for (const ParamSpec& spec : specs_) set_value(spec.name, default_value(spec, mesh_));
}

ParamDialog::ParamDialog(const PluginInfo& info, const ParamList& specs, const Mesh* mesh, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(QString::fromStdString(info.name));
  setObjectName(QStringLiteral("dialog:%1").arg(QString::fromStdString(info.id)));
  auto* layout = new QVBoxLayout(this);
  auto* about = new QLabel(this);
  about->setWordWrap(true);
  about->setTextInteractionFlags(Qt::TextSelectableByMouse);
  about->setText(QStringLiteral("<b>%1</b> %2<br>%3<br><i>%4</i>")
                     .arg(QString::fromStdString(info.name).toHtmlEscaped(),
                          QString::fromStdString(info.version).toHtmlEscaped(),
                          QString::fromStdString(info.description).toHtmlEscaped(),
                          QString::fromStdString(info.citation).toHtmlEscaped()));
  about->setMaximumWidth(520);
  layout->addWidget(about);
  form_ = new ParamForm(specs, mesh, this);
  layout->addWidget(form_);
  if (form_->empty()) layout->addWidget(new QLabel(tr("This plugin has no parameters."), this));
  auto* buttons =
      new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Run"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, form_,
          &ParamForm::restore_defaults);
  layout->addWidget(buttons);
}

}  // namespace meshqa::viewer
