// SPDX-License-Identifier: GPL-3.0-or-later
// The main window: the comparison layout in the middle, docks for the models, the
// metrics, the smoothing panel and the log; menus built from the plugin registry.
// It wires the pieces together and owns the jobs; the pieces hold the logic.
#pragma once

#include <QJsonObject>
#include <QKeySequence>
#include <QMainWindow>
#include <QStringList>
#include <map>
#include <memory>
#include <optional>

#include "app/job_runner.h"
#include "app/view_menus.h"
#include "document/document.h"
#include "panels/metric_panel.h"
#include "render/compare_view.h"
#include "render/legend.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace meshqa {
class PluginRegistry;
class Filter;
}  // namespace meshqa

namespace meshqa::viewer {

class FileActions;
class LivePreview;
class ModelsPanel;
class PaneContents;
class PluginActions;
class PickPanel;
class SmoothingPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(const PluginRegistry& registry, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Loads the files in order on a worker thread; each becomes a model. After the
  // first, each new model becomes the distorted side, or the side asked for.
  void open_files(const QStringList& paths, std::optional<Role> side = std::nullopt);
  // Runs a filter on the active model's current version as a foreground job.
  int run_filter(const std::shared_ptr<const Filter>& filter, const std::map<std::string, ParamValue>& values);

  Document& document() { return document_; }
  CompareView& compare() { return *compare_; }
  MetricPanel& metrics() { return *metrics_; }
  SmoothingPanel& smoothing() { return *smoothing_; }
  ModelsPanel& models() { return *models_; }
  PickPanel& pick_panel() { return *pick_; }
  JobRunner& jobs() { return jobs_; }
  QPlainTextEdit* log_view() const { return log_; }
  QAction* filter_action(const QString& id) const;
  QAction* metric_action(const QString& id) const;
  QAction* action(const QString& name) const;  // "undo", "redo", "cancel", "flip", ...

  // The mesh the distorted pane shows while a preview is up (null otherwise).
  MeshPtr preview_mesh() const;
  bool preview_pending() const;
  // A preview is on screen and shows the slider's last values: none is asked for
  // or being made.
  bool preview_current() const;

  bool save_screenshot(const QString& file, QString* error);
  // The panes without their title bars at `scale` times their size (PNG), and the
  // map pane's colour bar alone (PDF, or PNG at 3×).
  bool save_pane_image(const QString& file, qreal scale, QString* error);
  bool save_colour_bar(const QString& file, QString* error);
  // Saves a version; with_map adds the selected metric's map on that mesh (PLY).
  bool save_version(int model_id, int version, const QString& file, bool with_map, QString* error);
  bool save_session(const QString& file, QString* error);
  // The comparison as a Python script or a sweep spec that reproduces its numbers.
  bool export_comparison(const QString& file, bool as_spec, QString* error);
  bool load_session(const QString& file, QString* error);
  void show_map(const QString& metric_id, const QString& map_name);
  void set_colour_all_panes(bool on);
  void cancel_jobs();
  void log(const QString& text, bool error = false);

 Q_SIGNALS:
  void filesOpened(int count);
  void logged(const QString& line, bool error);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void build_docks();
  void build_menus();
  void build_view_menu();
  void build_status_bar();
  void comparison_changed();
  void update_panes();
  void update_actions();
  void apply_smoothing();
  void discard_preview();
  void preview_changed();
  ComparedPair compared_pair() const;
  // Hands the panel the pair to describe; true when it changed (the panel's refresh
  // then updates the panes).
  bool update_pair();
  void update_pick();
  void undo();
  void redo();
  void job_started(int id, const QString& title, bool background);
  void job_progress(int id, double fraction, const QString& stage);
  void job_finished(int id, const QString& title, JobOutcome outcome, const QString& message, double seconds,
                    bool background);

  const PluginRegistry& registry_;
  Document document_;
  JobRunner jobs_;
  CompareView* compare_;
  MetricPanel* metrics_;
  SmoothingPanel* smoothing_;
  ModelsPanel* models_;
  PickPanel* pick_;
  QPlainTextEdit* log_;
  QProgressBar* progress_;
  QLabel* job_label_;
  QPushButton* cancel_button_;
  ActionTable actions_;
  ViewMenus* view_menus_ = nullptr;
  int progress_job_ = 0;
  std::unique_ptr<PaneContents> panes_;

  LivePreview* preview_ = nullptr;
  FileActions* files_ = nullptr;
  PluginActions* plugins_ = nullptr;
};

}  // namespace meshqa::viewer
