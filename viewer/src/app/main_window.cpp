// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/main_window.h"

#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include "app/file_actions.h"
#include "app/live_preview.h"
#include "app/pane_contents.h"
#include "app/plugin_actions.h"
#include "app/view_menus.h"
#include "meshqa/registry.h"
#include "panels/metric_panel.h"
#include "panels/models_panel.h"
#include "panels/pick_panel.h"
#include "panels/smoothing_panel.h"

namespace meshqa::viewer {

MainWindow::MainWindow(const PluginRegistry& registry, QWidget* parent) : QMainWindow(parent), registry_(registry) {
  setWindowTitle(tr("meshqa viewer"));
  setObjectName(QStringLiteral("meshqaMainWindow"));
  setAcceptDrops(true);
  compare_ = new CompareView(this);
  setCentralWidget(compare_);
  build_docks();
  preview_ = new LivePreview(document_, jobs_, *smoothing_, this);
  panes_ = std::make_unique<PaneContents>(document_, *metrics_, registry_);
  files_ =
      new FileActions({this, registry_, document_, jobs_, *compare_, *metrics_, *smoothing_, *panes_, *preview_}, this);
  connect(files_, &FileActions::logged, this, [this](const QString& text, bool error) { log(text, error); });
  connect(files_, &FileActions::filesOpened, this, &MainWindow::filesOpened);
  connect(files_, &FileActions::colourAllRequested, this, &MainWindow::set_colour_all_panes);
  plugins_ = new PluginActions(this, registry_, document_, jobs_, *metrics_, *preview_, this);
  connect(plugins_, &PluginActions::logged, this, [this](const QString& text, bool error) { log(text, error); });
  build_menus();
  build_status_bar();

  connect(&document_, &Document::comparisonChanged, this, &MainWindow::comparison_changed);
  connect(&document_, &Document::modelsChanged, this, &MainWindow::update_actions);
  connect(metrics_, &MetricPanel::mapSelected, this, &MainWindow::show_map);
  // The map pane's caption says "computing" until the panel settles.
  connect(metrics_, &MetricPanel::settled, this, [this] {
    metrics_->select_default_map();
    update_panes();
    update_pick();
  });
  connect(compare_, &CompareView::pickChanged, this, &MainWindow::update_pick);
  connect(metrics_, &MetricPanel::message, this, [this](const QString& text, bool error) { log(text, error); });
  connect(smoothing_, &SmoothingPanel::previewRequested, preview_, &LivePreview::request);
  connect(preview_, &LivePreview::changed, this, &MainWindow::preview_changed);
  connect(preview_, &LivePreview::message, this, [this](const QString& text, bool error) { log(text, error); });
  connect(smoothing_, &SmoothingPanel::applyRequested, this, &MainWindow::apply_smoothing);
  connect(smoothing_, &SmoothingPanel::discardRequested, this, &MainWindow::discard_preview);
  connect(models_, &ModelsPanel::saveRequested, files_,
          [this](int model, int version) { files_->save_version_dialog(model, version, false); });
  connect(&jobs_, &JobRunner::started, this, &MainWindow::job_started);
  connect(&jobs_, &JobRunner::progress, this, &MainWindow::job_progress);
  connect(&jobs_, &JobRunner::finished, this, &MainWindow::job_finished);

  for (const LoadProblem& p : registry_.problems())
    log(tr("Plugin %1 not loaded: %2").arg(QString::fromStdString(p.file), QString::fromStdString(p.message)), true);
  log(tr("%1 filters and %2 metrics loaded.").arg(registry_.filters().size()).arg(registry_.metrics().size()));
  update_actions();
  update_panes();
  resize(1500, 860);
}

MainWindow::~MainWindow() {
  // Jobs post to the panels: stop them while every widget still exists.
  jobs_.shut_down();
  jobs_.wait_idle(60000);
}

MeshPtr MainWindow::preview_mesh() const { return preview_->version() ? preview_->version()->mesh : nullptr; }
bool MainWindow::preview_pending() const { return preview_->pending(); }
bool MainWindow::preview_current() const {
  return preview_->version() && !preview_->pending() && !smoothing_->request_pending();
}

QAction* MainWindow::filter_action(const QString& id) const { return plugins_->filter_action(id); }
QAction* MainWindow::metric_action(const QString& id) const { return plugins_->metric_action(id); }
int MainWindow::run_filter(const std::shared_ptr<const Filter>& filter,
                           const std::map<std::string, ParamValue>& values) {
  return plugins_->run_filter(filter, values);
}
QAction* MainWindow::action(const QString& name) const { return actions_.find(name); }

void MainWindow::build_docks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  models_ = new ModelsPanel(document_, this);
  metrics_ = new MetricPanel(registry_, jobs_, document_.results(), this);
  smoothing_ = new SmoothingPanel(registry_, this);
  pick_ = new PickPanel(this);
  log_ = new QPlainTextEdit(this);
  log_->setObjectName(QStringLiteral("log"));
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  QDockWidget* models = dock(tr("Models"), QStringLiteral("modelsDock"), models_, Qt::LeftDockWidgetArea);
  dock(tr("Smoothing"), QStringLiteral("smoothingDock"), smoothing_, Qt::LeftDockWidgetArea);
  QDockWidget* metrics = dock(tr("Metrics"), QStringLiteral("metricsDock"), metrics_, Qt::RightDockWidgetArea);
  dock(tr("Picked vertex"), QStringLiteral("pickDock"), pick_, Qt::RightDockWidgetArea);
  QDockWidget* logs = dock(tr("Log"), QStringLiteral("logDock"), log_, Qt::BottomDockWidgetArea);
  resizeDocks({models, metrics}, {270, 430}, Qt::Horizontal);
  resizeDocks({logs}, {110}, Qt::Vertical);
}

void MainWindow::build_status_bar() {
  job_label_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("jobProgress"));
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(260);
  progress_->setVisible(false);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->setObjectName(QStringLiteral("cancelJob"));
  cancel_button_->setToolTip(tr("Stop the running job (Esc)"));
  cancel_button_->setEnabled(false);
  connect(cancel_button_, &QPushButton::clicked, this, &MainWindow::cancel_jobs);
  statusBar()->addPermanentWidget(job_label_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_button_);
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  files_->fill_menu(file, actions_);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  connect(actions_.add(edit, "undo", tr("&Undo"), QKeySequence(QStringLiteral("Ctrl+Z"))), &QAction::triggered, this,
          &MainWindow::undo);
  connect(actions_.add(edit, "redo", tr("&Redo"), QKeySequence(QStringLiteral("Ctrl+Shift+Z"))), &QAction::triggered,
          this, &MainWindow::redo);
  edit->addSeparator();
  connect(actions_.add(edit, "cancel", tr("&Cancel running job"), QKeySequence(Qt::Key_Escape)), &QAction::triggered,
          this, &MainWindow::cancel_jobs);
  build_view_menu();
  // Filters before Metrics: the order in which arguments are evaluated is unspecified.
  QMenu* filters = menuBar()->addMenu(tr("F&ilters"));
  plugins_->fill_menus(filters, menuBar()->addMenu(tr("&Metrics")));
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("About &plugins"), plugins_, &PluginActions::about_plugins);
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(this, tr("About meshqa viewer"),
                       tr("<b>meshqa viewer</b><br>Mesh processing and visual-quality metrics.<br>"
                          "Licence: GPL-3.0-or-later.<br><br>Mouse: left drag rotates, right or middle drag "
                          "(or Shift) pans, the wheel (or Ctrl+drag) zooms, a double click fits the view."));
  });
}

void MainWindow::build_view_menu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view_menus_ = new ViewMenus(view, *compare_, actions_, this);
  files_->set_view_menus(view_menus_);
  connect(view_menus_, &ViewMenus::colourAllToggled, this, &MainWindow::set_colour_all_panes);
  connect(compare_, &CompareView::layoutChanged, this, &MainWindow::update_panes);
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
}

void MainWindow::log(const QString& text, bool error) {
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"));
  const QString line = QStringLiteral("%1  %2").arg(stamp, text);
  if (error)
    log_->appendHtml(QStringLiteral("<span style=\"color:#b00020\">%1</span>").arg(line.toHtmlEscaped()));
  else
    log_->appendPlainText(line);
  if (error) statusBar()->showMessage(text, 8000);
  Q_EMIT logged(line, error);
}

// ---- documents and versions -------------------------------------------------

void MainWindow::undo() {
  discard_preview();
  if (!document_.undo(document_.active_model())) statusBar()->showMessage(tr("Nothing to undo"), 3000);
}

void MainWindow::redo() {
  discard_preview();
  if (!document_.redo(document_.active_model())) statusBar()->showMessage(tr("Nothing to redo"), 3000);
}

void MainWindow::update_actions() {
  const int active = document_.active_model();
  action("undo")->setEnabled(document_.can_undo(active));
  action("redo")->setEnabled(document_.can_redo(active));
  const bool have = document_.resolve(Role::Distorted) != nullptr;
  action("save")->setEnabled(have);
  action("save-map")->setEnabled(have && !panes_->map().isEmpty());
}

namespace {

// How a reason names a side of the comparison: its file, and the version when it
// is not the file as loaded.
std::string side_label(const Document& document, Role role) {
  const Model* model = document.model(document.slot(role).model);
  const Version* version = document.resolve(role);
  if (!model || !version) return {};
  const QString file = QFileInfo(model->path).fileName();
  const auto index = static_cast<std::size_t>(version - model->versions.data());
  return (index == 0 ? file : QStringLiteral("%1, %2").arg(file, version_title(*model, index))).toStdString();
}

}  // namespace

void MainWindow::comparison_changed() {
  discard_preview();
  update_pair();
}

// The pair the metric panel describes: the document's, with the preview standing
// in for the distorted side while one is shown.
ComparedPair MainWindow::compared_pair() const {
  ComparedPair pair;
  if (const Version* ref = document_.resolve(Role::Reference)) {
    pair.reference = ref->mesh;
    pair.reference_serial = ref->serial;
    pair.labels.reference = side_label(document_, Role::Reference);
  }
  if (const Version* preview = preview_->version()) {
    pair.distorted = preview->mesh;
    pair.distorted_serial = preview->serial;
    const Model* model = document_.model(document_.slot(Role::Distorted).model);
    const QString file = model ? QFileInfo(model->path).fileName() : QString();
    pair.labels.distorted = tr("%1, preview %2").arg(file, preview->label).toStdString();
    pair.preview = preview->label;
    pair.moving = !preview_->settled();
  } else if (const Version* dist = document_.resolve(Role::Distorted)) {
    pair.distorted = dist->mesh;
    pair.distorted_serial = dist->serial;
    pair.labels.distorted = side_label(document_, Role::Distorted);
  }
  return pair;
}

bool MainWindow::update_pair() {
  ComparedPair pair = compared_pair();
  if (pair.same_as(metrics_->pair())) {
    metrics_->set_pair(std::move(pair));  // may say the slider has stopped
    return false;
  }
  panes_->forget_fields();
  // The panel's refresh selects the metric anew (mapSelected → show_map), which
  // updates the panes and the actions.
  metrics_->set_pair(std::move(pair));
  return true;
}

// ---- panes and maps ---------------------------------------------------------

void MainWindow::update_pick() {
  const Version* ref = document_.resolve(Role::Reference);
  const Version* dist = preview_->version() ? preview_->version() : document_.resolve(Role::Distorted);
  pick_->show_pick(compare_->pick(), ref ? ref->render.get() : nullptr, dist ? dist->render.get() : nullptr,
                   metrics_->results());
}

void MainWindow::show_map(const QString& metric_id, const QString& map_name) {
  panes_->select(metric_id, map_name);
  update_panes();
  update_actions();
}

void MainWindow::set_colour_all_panes(bool on) {
  panes_->set_colour_all(on);
  if (action("colour-all")->isChecked() != on) action("colour-all")->setChecked(on);
  update_panes();
}

void MainWindow::update_panes() {
  auto [r, d, m] = panes_->build(preview_->version(), compare_->layout_mode() == Layout::Single);
  compare_->set_contents(std::move(r), std::move(d), std::move(m));
}

// ---- interactive smoothing ----------------------------------------------------

void MainWindow::discard_preview() {
  if (preview_->drop() && !update_pair()) update_panes();
}

void MainWindow::preview_changed() {
  if (!update_pair()) update_panes();
  // More previews are likely to follow while the slider moves.
  if (preview_->version() && !preview_->settled()) compare_->view(CompareView::DistortedPane)->show_transient();
}

void MainWindow::apply_smoothing() {
  // The preview on screen is exactly what Apply asks for: it becomes the version.
  if (preview_->apply()) return;
  if (const auto filter = smoothing_->filter()) run_filter(filter, smoothing_->values());
}

// ---- jobs ---------------------------------------------------------------------

void MainWindow::job_started(int id, const QString& title, bool background) {
  cancel_button_->setEnabled(true);
  if (!background || jobs_.foreground_count() == 0) {
    progress_job_ = id;
    progress_->setValue(0);
    progress_->setVisible(true);
    job_label_->setText(title);
  }
}

void MainWindow::job_progress(int id, double fraction, const QString& stage) {
  if (id != progress_job_) return;
  progress_->setValue(static_cast<int>(fraction * 1000));
  const QString title = job_label_->text().section(QStringLiteral(" — "), 0, 0);
  job_label_->setText(stage.isEmpty() ? title : QStringLiteral("%1 — %2").arg(title, stage));
}

void MainWindow::job_finished(int id, const QString& title, JobOutcome outcome, const QString& message, double seconds,
                              bool background) {
  if (outcome == JobOutcome::Failed)
    log(tr("%1 failed: %2").arg(title, message), true);
  else if (outcome == JobOutcome::Cancelled && !background)
    log(tr("%1 cancelled after %2 s").arg(title).arg(seconds, 0, 'f', 2));
  else if (outcome == JobOutcome::Finished && !background)
    log(tr("%1 done in %2 s").arg(title).arg(seconds, 0, 'f', 2));
  if (id == progress_job_) {
    progress_job_ = 0;
    progress_->setVisible(false);
    job_label_->clear();
  }
  cancel_button_->setEnabled(jobs_.running_count() > 0);
  if (!background) update_panes();
}

void MainWindow::cancel_jobs() {
  if (jobs_.running_count() == 0) {
    compare_->clear_pick();  // Esc with nothing to cancel
    return;
  }
  if (jobs_.foreground_count() > 0) {
    jobs_.cancel_foreground();
    statusBar()->showMessage(tr("Cancelling…"), 3000);
  } else {
    jobs_.cancel_all();
    statusBar()->showMessage(tr("Cancelling background work…"), 3000);
  }
}

// ---- files ----------------------------------------------------------------------

void MainWindow::open_files(const QStringList& paths, std::optional<Role> side) { files_->open_files(paths, side); }
bool MainWindow::save_version(int model_id, int version, const QString& file, bool with_map, QString* error) {
  return files_->save_version(model_id, version, file, with_map, error);
}
bool MainWindow::save_screenshot(const QString& file, QString* error) { return files_->save_screenshot(file, error); }
bool MainWindow::save_pane_image(const QString& file, qreal scale, QString* error) {
  return files_->save_pane_image(file, scale, error);
}
bool MainWindow::save_colour_bar(const QString& file, QString* error) { return files_->save_colour_bar(file, error); }
bool MainWindow::save_session(const QString& file, QString* error) { return files_->save_session(file, error); }
bool MainWindow::load_session(const QString& file, QString* error) { return files_->load_session(file, error); }
bool MainWindow::export_comparison(const QString& file, bool as_spec, QString* error) {
  return files_->export_comparison(file, as_spec, error);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

// A file dropped on the reference pane replaces the reference; anywhere else it
// becomes the distorted side.
void MainWindow::dropEvent(QDropEvent* event) {
  QStringList files;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) files << url.toLocalFile();
  const auto pane = compare_->pane_at(mapToGlobal(event->position().toPoint()));
  open_files(files, pane == CompareView::ReferencePane ? std::optional<Role>(Role::Reference) : std::nullopt);
  event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  jobs_.cancel_all();
  QMainWindow::closeEvent(event);
}

}  // namespace meshqa::viewer
