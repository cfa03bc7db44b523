// SPDX-License-Identifier: GPL-3.0-or-later
// The metric panel: every metric of the registry for the current (reference,
// distorted) pair, with value, direction, time and status. Outcomes come from the
// result cache when this pair was computed before; the others are computed in the
// background, the cheapest first (by their last measured time), and a run for a
// pair that is no longer shown is cancelled. A preview pair (the smoothing
// slider's mesh) waits a short debounce first, and its rows say they describe the
// preview. Metrics that do not apply say why. Selecting a row picks its per-vertex
// map; the table copies and exports as CSV or JSON, naming the compared files.
#pragma once

#include <QString>
#include <QWidget>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/result_cache.h"
#include "document/viewer_mesh.h"
#include "meshqa/parameters.h"
#include "meshqa/plugin.h"
#include "meshqa/result.h"

class QComboBox;
class QLabel;
class QTableWidget;
class QTimer;

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::viewer {

class JobRunner;
enum class JobOutcome;

enum class MetricState { Waiting, Running, Done, NotApplicable, Failed, Cancelled };

// What the panel compares: two meshes and the versions they are (serials, for the
// cache), how reasons name them, and, for a preview, how it was made.
struct ComparedPair {
  MeshPtr reference;
  MeshPtr distorted;
  int reference_serial = 0;
  int distorted_serial = 0;
  PairLabels labels;
  QString preview;  // "laplacian factor=0.42 iterations=10" while the distorted side is a preview
  // A preview the slider is still moving through: its metrics wait for the debounce,
  // as another is likely to replace it. Not part of what is compared.
  bool moving = false;
  bool same_as(const ComparedPair& o) const;
};

class MetricPanel : public QWidget {
  Q_OBJECT

 public:
  MetricPanel(const PluginRegistry& registry, JobRunner& jobs, ResultCache& cache, QWidget* parent = nullptr);

  // Shows this pair: cached outcomes at once, the rest computed in the background
  // (after the debounce for a moving preview). A run for the previous pair is
  // cancelled. Null meshes clear the table. The same pair again changes nothing,
  // except that a pair that stopped moving starts its run without more waiting.
  void set_pair(ComparedPair pair);
  const ComparedPair& pair() const { return pair_; }
  // Runs one metric now (a foreground job: progress bar, Cancel) with these
  // parameter values, which later refreshes keep using.
  int run_metric_with(const std::string& id, const std::map<std::string, ParamValue>& values);
  // Computes what is missing (cancelled, failed); with `everything`, forgets this
  // pair's cached outcomes and computes them all again.
  void refresh(bool everything = false);
  static constexpr int kPreviewDebounceMs = 80;

  MetricState state(const std::string& id) const;
  QString status_text(const std::string& id) const;
  const MetricResult* result(const std::string& id) const;
  // Every metric with a result, in the table's order.
  std::vector<std::pair<const MetricInfo*, const MetricResult*>> results() const;
  // True when the row's outcome came from the cache rather than a run for this pair.
  bool from_cache(const std::string& id) const;
  // True while any row is waiting or running.
  bool busy() const;
  // True while a moving preview's run waits for the slider to rest a moment.
  bool debouncing() const;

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
  // Every row has its final state: once each time the panel stops being busy.
  void settled();
  void message(const QString& text, bool error);

 private:
  struct Row {
    std::shared_ptr<const Metric> metric;
    MetricState state = MetricState::Waiting;
    std::shared_ptr<const MetricResult> result;  // shared with the cache
    QString note;                                // reason it does not apply, or the error
    std::map<std::string, ParamValue> overrides;
    // The run that may write this row (0: none). A post from any other run, for an
    // earlier pair or a row a dialog run took over, is dropped.
    int ticket = 0;
    bool cached = false;
    double last_seconds = -1;  // the last measured time (any pair), to run cheap metrics first
  };

  QString status_of(const Row& row) const;
  void build_table();
  void show_row(std::size_t index);
  void set_row(std::size_t index, MetricState state, std::shared_ptr<const MetricResult> result, const QString& note);
  // A run's outcome for a row: cached under the key it was computed for, shown if
  // the row still belongs to that run.
  void post_outcome(int ticket, std::size_t index, const ResultKey& key, const Evaluation& evaluation);
  ResultKey key_of(const Row& row) const;
  int row_of(const std::string& id) const;
  void row_selected();
  void fill_maps();
  void update_summary();
  void copy_csv();
  void export_table();
  void emit_if_settled();
  void start_refresh_job();
  void job_finished(int id, JobOutcome outcome, const QString& error);

  const PluginRegistry& registry_;
  JobRunner& jobs_;
  ResultCache& cache_;
  std::vector<Row> rows_;
  ComparedPair pair_;
  int last_ticket_ = 0;
  int refresh_job_ = 0;
  std::map<int, int> job_tickets_;  // running jobs of this panel → their ticket
  bool settled_sent_ = true;
  QTimer* debounce_;
  QString selected_metric_;
  QString selected_map_;
  QTableWidget* table_;
  QComboBox* maps_;
  QLabel* summary_;
};

}  // namespace meshqa::viewer
