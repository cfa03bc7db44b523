// SPDX-License-Identifier: GPL-3.0-or-later
// The Filters and Metrics menus, built from the registry: each plugin's generated
// dialog, its requirements checked first (the reason shown when it does not
// apply), filters run as foreground jobs that add a version, metrics run with the
// dialog's values through the metric panel; and Help ▸ About plugins.
#pragma once

#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "document/document.h"
#include "meshqa/plugin.h"

class QAction;
class QMenu;
class QWidget;

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::viewer {

class JobRunner;
class LivePreview;
class MetricPanel;

class PluginActions : public QObject {
  Q_OBJECT

 public:
  PluginActions(QWidget* window, const PluginRegistry& registry, Document& document, JobRunner& jobs,
                MetricPanel& metrics, LivePreview& preview, QObject* parent = nullptr);

  void fill_menus(QMenu* filters, QMenu* metrics);
  QAction* filter_action(const QString& id) const;
  QAction* metric_action(const QString& id) const;
  // Runs a filter on the active model's current version as a foreground job; the
  // job's id, or 0 when it cannot run (logged).
  int run_filter(const std::shared_ptr<const Filter>& filter, const std::map<std::string, ParamValue>& values);
  void about_plugins();

 Q_SIGNALS:
  void logged(const QString& line, bool error);

 private:
  void log(const QString& text, bool error = false);
  void filter_dialog(const std::shared_ptr<const Filter>& filter);
  // "Laplacian does not apply to cow: …", or nothing when the filter can run.
  std::optional<QString> filter_refusal(const Filter& filter, const Model& model) const;
  void metric_dialog(const std::shared_ptr<const Metric>& metric);

  QWidget* window_;
  const PluginRegistry& registry_;
  Document& document_;
  JobRunner& jobs_;
  MetricPanel& metrics_;
  LivePreview& preview_;
  std::map<QString, QAction*> filter_actions_;
  std::map<QString, QAction*> metric_actions_;
};

}  // namespace meshqa::viewer
