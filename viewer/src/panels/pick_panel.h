// SPDX-License-Identifier: GPL-3.0-or-later
// The picked vertex: its index and position on both meshes (the corresponding
// vertex where the meshes differ), how far it moved, and the value of every
// per-vertex map of the computed metrics there, with units.
#pragma once

#include <QString>
#include <QWidget>
#include <utility>
#include <vector>

#include "meshqa/plugin.h"
#include "meshqa/result.h"
#include "render/compare_view.h"

class QLabel;

namespace meshqa::viewer {

using MetricResults = std::vector<std::pair<const MetricInfo*, const MetricResult*>>;

// The readout as plain text lines (the panel shows them as a table; tests read them).
QStringList pick_readout(const CompareView::Pick& pick, const RenderData* reference, const RenderData* distorted,
                         const MetricResults& results);

class PickPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PickPanel(QWidget* parent = nullptr);
  // Shows the pick (or the hint, when nothing is picked).
  void show_pick(const CompareView::Pick& pick, const RenderData* reference, const RenderData* distorted,
                 const MetricResults& results);
  QString text() const;

 private:
  QLabel* label_;
};

}  // namespace meshqa::viewer
