// SPDX-License-Identifier: GPL-3.0-or-later
// The metric panel: every metric of the registry for the current (reference,
// distorted) pair, with value, direction, time and status, computed in the
// background and recomputed when either mesh changes. Metrics that do not apply
// say why. Selecting a row picks its per-vertex map; the table copies and
// exports as CSV or JSON.
#pragma once

#include <QString>
#include <QWidget>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/viewer_mesh.h"
#include "meshqa/parameters.h"
#include "meshqa/plugin.h"
#include "meshqa/result.h"

class QComboBox;
class QLabel;
class QTableWidget;

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::viewer {

class JobRunner;
enum class JobOutcome;

enum class MetricState { Waiting, Running, Done, NotApplicable, Failed, Cancelled };

class MetricPanel : public QWidget {
  Q_OBJECT

 public:
  MetricPanel(const PluginRegistry& registry, JobRunner& jobs, QWidget* parent = nullptr);

  // Recomputes every metric for this pair in the background; a run in progress
  // for the previous pair is cancelled. Null meshes clear the table.
  // The labels name the two sides in the reasons a metric does not apply or failed.
  void set_pair(MeshPtr reference, MeshPtr distorted, PairLabels labels = {});
  // Runs one metric now (a foreground job: progress bar, Cancel) with these
  // parameter values, which later refreshes keep using.
  int run_metric_with(const std::string& id, const std::map<std::string, ParamValue>& values);
  void refresh();

  MetricState state(const std::string& id) const;
  QString status_text(const std::string& id) const;
  const MetricResult* result(const std::string& id) const;
  // True while any row is waiting or running.
  bool busy() const;

  // Selects a metric's row (and one of its maps, by default the one on the
  // distorted mesh).
  void select(const QString& metric_id, const QString& map_name = QString());
  // When no metric is selected: Hausdorff's map, else the first metric with one.
  void select_default_map();
  QString selected_metric() const { return selected_metric_; }
  QString selected_map() const { return selected_map_; }
  const std::map<std::string, ParamValue>& overrides(const std::string& id) const;

  QString to_csv() const;
  QString to_json() const;
  QTableWidget* table() const { return table_; }

 Q_SIGNALS:
  // The map to show changed (empty ids: none).
  void mapSelected(const QString& metric_id, const QString& map_name);
  // Every row has its final state.
  void settled();
  void message(const QString& text, bool error);

 private:
  struct Row {
    std::shared_ptr<const Metric> metric;
    MetricState state = MetricState::Waiting;
    std::optional<MetricResult> result;
    QString note;  // reason it does not apply, or the error
    std::map<std::string, ParamValue> overrides;
  };

  static QString status_of(const Row& row);
  void build_table();
  void show_row(std::size_t index);
  void set_row(std::size_t index, MetricState state, std::optional<MetricResult> result, const QString& note);
  int row_of(const std::string& id) const;
  void row_selected();
  void fill_maps();
  void copy_csv();
  void export_table();
  void emit_if_settled();
  void start_refresh_job();
  void job_finished(int id, JobOutcome outcome, const QString& error);

  const PluginRegistry& registry_;
  JobRunner& jobs_;
  std::vector<Row> rows_;
  MeshPtr reference_;
  MeshPtr distorted_;
  PairLabels labels_;
  int generation_ = 0;
  int refresh_job_ = 0;
  struct SingleJob {
    std::size_t row = 0;
    int generation = 0;
  };
  std::map<int, SingleJob> single_jobs_;  // metrics run from their dialog
  QString selected_metric_;
  QString selected_map_;
  QTableWidget* table_;
  QComboBox* maps_;
  QLabel* summary_;
};

}  // namespace meshqa::viewer
