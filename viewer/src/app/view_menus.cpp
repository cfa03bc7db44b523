// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/view_menus.h"

#include <QActionGroup>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QInputDialog>
#include <QMenu>

namespace meshqa::viewer {

QAction* ActionTable::add(QMenu* menu, const QString& name, const QString& text, const QKeySequence& keys,
                          bool checkable, QActionGroup* group, bool checked) {
  QAction* a = menu->addAction(text);
  a->setObjectName(name);
  if (!keys.isEmpty()) a->setShortcut(keys);
  a->setCheckable(checkable || group);
  a->setChecked(checked);
  if (group) group->addAction(a);
  actions_[name] = a;
  return a;
}

QAction* ActionTable::find(const QString& name) const {
  auto it = actions_.find(name);
  return it == actions_.end() ? nullptr : it->second;
}

ViewMenus::ViewMenus(QMenu* view, CompareView& compare, ActionTable& actions, QWidget* window)
    : QObject(window), compare_(compare), actions_(actions), window_(window) {
  build_layout_menu(view->addMenu(tr("&Layout")));
  build_style_menus(view);
  view->addSeparator();
  build_camera_actions(view);
}

void ViewMenus::build_layout_menu(QMenu* menu) {
  layout_group_ = new QActionGroup(this);
  const std::pair<Layout, QString> layouts[] = {{Layout::Single, tr("&Single pane")},
                                                {Layout::Pair, tr("&Reference | distorted")},
                                                {Layout::Compare, tr("Reference | distorted | &map")}};
  int key = 1;
  for (const auto& [mode, text] : layouts) {
    QAction* a =
        actions_.add(menu, QStringLiteral("layout-%1").arg(layout_key(mode)), text,
                     QKeySequence(QStringLiteral("Ctrl+%1").arg(key++)), true, layout_group_, mode == Layout::Compare);
    connect(a, &QAction::triggered, this, [this, m = mode] { compare_.set_layout_mode(m); });
  }
  connect(&compare_, &CompareView::layoutChanged, this, [this](Layout l) {
    if (QAction* a = actions_.find(QStringLiteral("layout-%1").arg(layout_key(l)))) a->setChecked(true);
  });
}

void ViewMenus::build_style_menus(QMenu* view) {
  QMenu* shading = view->addMenu(tr("S&hading"));
  shading_group_ = new QActionGroup(this);
  const std::pair<Shading, QString> modes[] = {{Shading::Flat, tr("&Flat")},
                                               {Shading::Smooth, tr("&Smooth")},
                                               {Shading::Wireframe, tr("&Wireframe over shaded")}};
  for (const auto& [mode, text] : modes)
    connect(actions_.add(shading, QStringLiteral("shading-%1").arg(shading_key(mode)), text,
                         QKeySequence(QString::number(static_cast<int>(mode) + 1)), true, shading_group_,
                         mode == Shading::Smooth),
            &QAction::triggered, this, &ViewMenus::apply_style);
  connect(actions_.add(view, "lighting", tr("&Lighting"), QKeySequence(), true, nullptr, true), &QAction::toggled, this,
          &ViewMenus::apply_style);

  QMenu* colours = view->addMenu(tr("&Colour map"));
  colormap_group_ = new QActionGroup(this);
  for (const ColormapInfo& c : colormaps())
    connect(actions_.add(colours, QStringLiteral("colormap-%1").arg(c.key), QString::fromLatin1(c.label),
                         QKeySequence(), true, colormap_group_, c.id == ColormapId::Viridis),
            &QAction::triggered, this, &ViewMenus::apply_style);
  colours->addSeparator();
  connect(actions_.add(colours, "reversed", tr("&Reversed"), QKeySequence(), true), &QAction::toggled, this,
          &ViewMenus::apply_style);

  QMenu* range = view->addMenu(tr("Colour &range"));
  range_group_ = new QActionGroup(this);
  connect(
      actions_.add(range, "range-automatic", tr("&Automatic (each pane)"), QKeySequence(), true, range_group_, true),
      &QAction::triggered, this, [this] { compare_.set_range_mode(RangeMode::Automatic); });
  connect(actions_.add(range, "range-shared", tr("&Shared between panes"), QKeySequence(), true, range_group_),
          &QAction::triggered, this, [this] { compare_.set_range_mode(RangeMode::Shared); });
  connect(
      actions_.add(range, "range-percentile", tr("&Percentile clamp (each pane)"), QKeySequence(), true, range_group_),
      &QAction::triggered, this, [this] { compare_.set_range_mode(RangeMode::Percentile); });
  connect(actions_.add(range, "range-fixed", tr("&Fixed…"), QKeySequence(), true, range_group_), &QAction::triggered,
          this, &ViewMenus::fixed_range_dialog);
  range->addSeparator();
  range->addAction(tr("Set the &clamp percentile…"), this, &ViewMenus::clamp_percent_dialog);
  connect(actions_.add(range, "log-scale", tr("&Logarithmic scale"), QKeySequence(), true), &QAction::toggled, this,
          &ViewMenus::apply_style);
  QAction* colour_all =
      actions_.add(view, "colour-all", tr("Colour reference and distorted panes too"), QKeySequence(), true);
  colour_all->setToolTip(tr("Show the selected metric's maps on the reference and distorted panes as well"));
  connect(colour_all, &QAction::toggled, this, &ViewMenus::colourAllToggled);
}

void ViewMenus::build_camera_actions(QMenu* view) {
  connect(actions_.add(view, "fit", tr("&Fit to view"), QKeySequence(Qt::Key_F)), &QAction::triggered, &compare_,
          &CompareView::fit_all);
  connect(actions_.add(view, "reset", tr("R&eset camera"), QKeySequence(Qt::Key_R)), &QAction::triggered, &compare_,
          &CompareView::reset_all);
  connect(actions_.add(view, "flip", tr("F&lip reference and distorted"), QKeySequence(Qt::Key_X), true),
          &QAction::toggled, &compare_, &CompareView::set_flipped);
  connect(&compare_, &CompareView::flipChanged, this, [this](bool on) {
    const QSignalBlocker block(actions_.find("flip"));
    actions_.find("flip")->setChecked(on);
  });
  connect(actions_.add(view, "blink", tr("&Blink (flip every 0.7 s)"), QKeySequence(Qt::Key_B), true),
          &QAction::toggled, &compare_, &CompareView::set_blinking);
}

void ViewMenus::apply_style() {
  ViewStyle style;
  for (Shading s : kShadings)
    if (actions_.find(QStringLiteral("shading-%1").arg(shading_key(s)))->isChecked()) style.shading = s;
  for (const ColormapInfo& c : colormaps())
    if (actions_.find(QStringLiteral("colormap-%1").arg(c.key))->isChecked()) style.colormap = c.id;
  style.lighting = actions_.find("lighting")->isChecked();
  style.reversed = actions_.find("reversed")->isChecked();
  style.log_scale = actions_.find("log-scale")->isChecked();
  compare_.set_style(style);
}

// Menu checks from the views' state (after a session restored it).
void ViewMenus::sync() {
  const ViewStyle& style = compare_.style();
  const QSignalBlocker block_lighting(actions_.find("lighting"));
  const QSignalBlocker block_reversed(actions_.find("reversed"));
  const QSignalBlocker block_log(actions_.find("log-scale"));
  actions_.find(QStringLiteral("shading-%1").arg(shading_key(style.shading)))->setChecked(true);
  actions_.find(QStringLiteral("colormap-%1").arg(colormap_info(style.colormap).key))->setChecked(true);
  actions_.find(QStringLiteral("range-%1").arg(range_mode_key(compare_.range_mode())))->setChecked(true);
  actions_.find("lighting")->setChecked(style.lighting);
  actions_.find("reversed")->setChecked(style.reversed);
  actions_.find("log-scale")->setChecked(style.log_scale);
}

void ViewMenus::fixed_range_dialog() {
  QDialog dialog(window_);
  dialog.setWindowTitle(tr("Fixed colour range"));
  auto* form = new QFormLayout(&dialog);
  auto* lo = new QDoubleSpinBox(&dialog);
  auto* hi = new QDoubleSpinBox(&dialog);
  for (QDoubleSpinBox* box : {lo, hi}) {
    box->setDecimals(8);
    box->setRange(-1e12, 1e12);
  }
  ValueRange current = compare_.fixed_range();
  if (const auto& f = compare_.view(CompareView::MapPane)->field(); f && compare_.range_mode() != RangeMode::Fixed)
    current = f->range;
  lo->setValue(current.lo);
  hi->setValue(current.hi);
  form->addRow(tr("Low end:"), lo);
  form->addRow(tr("High end:"), hi);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted || lo->value() > hi->value()) {
    actions_.find(QStringLiteral("range-%1").arg(range_mode_key(compare_.range_mode())))->setChecked(true);
    return;
  }
  compare_.set_range_mode(RangeMode::Fixed, {lo->value(), hi->value()});
}

void ViewMenus::clamp_percent_dialog() {
  bool ok = false;
  const double percent = QInputDialog::getDouble(
      window_, tr("Percentile clamp"),
      tr("Each pane shows its p-th to (100 − p)-th percentile; the values outside take the end colours and are "
         "counted in the legend.\np (percent):"),
      compare_.clamp_percent(), 0.0, 49.0, 2, &ok);
  if (!ok) return;
  compare_.set_clamp_percent(percent);
  compare_.set_range_mode(RangeMode::Percentile);
  actions_.find("range-percentile")->setChecked(true);
}

}  // namespace meshqa::viewer
