// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/main_window.h"

#include "app/live_preview.h"
#include "app/view_menus.h"

#include <QActionGroup>
#include <QCloseEvent>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <cmath>

#include "document/history_export.h"
#include "document/save_file.h"
#include "document/session.h"
#include "meshqa/error.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "panels/metric_panel.h"
#include "panels/models_panel.h"
#include "panels/param_form.h"
#include "panels/pick_panel.h"
#include "panels/smoothing_panel.h"

namespace meshqa::viewer {
namespace {

constexpr int kRecentFiles = 10;

QAction* find_action(const std::map<QString, QAction*>& actions, const QString& name) {
  auto it = actions.find(name);
  return it == actions.end() ? nullptr : it->second;
}

QString model_name(const QString& path) { return QFileInfo(path).completeBaseName(); }

}  // namespace

MainWindow::MainWindow(const PluginRegistry& registry, QWidget* parent) : QMainWindow(parent), registry_(registry) {
  setWindowTitle(tr("meshqa viewer"));
  setObjectName(QStringLiteral("meshqaMainWindow"));
  setAcceptDrops(true);
  compare_ = new CompareView(this);
  setCentralWidget(compare_);
  build_docks();
  preview_ = new LivePreview(document_, jobs_, *smoothing_, this);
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
  connect(models_, &ModelsPanel::saveRequested, this,
          [this](int model, int version) { save_version_dialog(model, version, false); });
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

QAction* MainWindow::filter_action(const QString& id) const { return find_action(filter_actions_, id); }
QAction* MainWindow::metric_action(const QString& id) const { return find_action(metric_actions_, id); }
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
  build_file_menu();
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  connect(actions_.add(edit, "undo", tr("&Undo"), QKeySequence(QStringLiteral("Ctrl+Z"))), &QAction::triggered, this,
          &MainWindow::undo);
  connect(actions_.add(edit, "redo", tr("&Redo"), QKeySequence(QStringLiteral("Ctrl+Shift+Z"))), &QAction::triggered,
          this, &MainWindow::redo);
  edit->addSeparator();
  connect(actions_.add(edit, "cancel", tr("&Cancel running job"), QKeySequence(Qt::Key_Escape)), &QAction::triggered,
          this, &MainWindow::cancel_jobs);
  build_view_menu();
  build_plugin_menus();
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("About &plugins"), this, &MainWindow::about_plugins);
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(this, tr("About meshqa viewer"),
                       tr("<b>meshqa viewer</b><br>Mesh processing and visual-quality metrics.<br>"
                          "Licence: GPL-3.0-or-later.<br><br>Mouse: left drag rotates, right or middle drag "
                          "(or Shift) pans, the wheel (or Ctrl+drag) zooms, a double click fits the view."));
  });
}

void MainWindow::build_file_menu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::open_dialog);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::fill_recent_menu);
  file->addSeparator();
  QAction* save =
      file->addAction(tr("&Save distorted version as…"), QKeySequence::Save, this, [this] { save_dialog(false); });
  actions_["save"] = save;
  actions_["save-map"] = file->addAction(tr("Save with the selected &map (PLY)…"), this, [this] { save_dialog(true); });
  actions_["screenshot"] = file->addAction(tr("Save screens&hot…"), QKeySequence(QStringLiteral("Ctrl+P")), this,
                                           &MainWindow::screenshot_dialog);
  actions_["export-panes"] =
      file->addAction(tr("Export the panes as an &image…"), this, &MainWindow::pane_image_dialog);
  actions_["export-colour-bar"] =
      file->addAction(tr("Export the map's &colour bar…"), this, &MainWindow::colour_bar_dialog);
  file->addSeparator();
  file->addAction(tr("Open s&ession…"), this, [this] { session_dialog(false); });
  file->addAction(tr("Save sess&ion…"), this, [this] { session_dialog(true); });
  file->addSeparator();
  actions_["export-script"] =
      file->addAction(tr("Export comparison as &Python script…"), this, [this] { export_dialog(false); });
  actions_["export-spec"] =
      file->addAction(tr("Export comparison as s&weep spec…"), this, [this] { export_dialog(true); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::build_view_menu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view_menus_ = new ViewMenus(view, *compare_, actions_, this);
  connect(view_menus_, &ViewMenus::colourAllToggled, this, &MainWindow::set_colour_all_panes);
  connect(compare_, &CompareView::layoutChanged, this, &MainWindow::update_panes);
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
}

namespace {

// One menu entry a plugin: its name opens its dialog, the tooltip carries its
// description and citation.
template <class PluginList, class OnTrigger>
void fill_plugin_menu(QMenu* menu, const PluginList& plugins, const QString& kind, const QString& none,
                      std::map<QString, QAction*>& actions, OnTrigger on_trigger) {
  menu->setToolTipsVisible(true);
  for (const auto& plugin : plugins) {
    const auto& info = plugin->info();
    const QString id = QString::fromStdString(info.id);
    QAction* a = menu->addAction(QString::fromStdString(info.name) + QStringLiteral("…"));
    a->setObjectName(QStringLiteral("%1:%2").arg(kind, id));
    a->setStatusTip(QString::fromStdString(info.description));
    a->setToolTip(QStringLiteral("%1\n\n%2")
                      .arg(QString::fromStdString(info.description), QString::fromStdString(info.citation)));
    QObject::connect(a, &QAction::triggered, menu, [on_trigger, plugin] { on_trigger(plugin); });
    actions[id] = a;
  }
  if (plugins.empty()) menu->addAction(none)->setEnabled(false);
}

}  // namespace

void MainWindow::build_plugin_menus() {
  fill_plugin_menu(menuBar()->addMenu(tr("F&ilters")), registry_.filters(), QStringLiteral("filter"),
                   tr("(no filter plugin loaded)"), filter_actions_, [this](const auto& f) { filter_dialog(f); });
  fill_plugin_menu(menuBar()->addMenu(tr("&Metrics")), registry_.metrics(), QStringLiteral("metric"),
                   tr("(no metric plugin loaded)"), metric_actions_, [this](const auto& m) { metric_dialog(m); });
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

void MainWindow::open_files(const QStringList& paths, std::optional<Role> side) {
  if (paths.isEmpty()) return;
  struct Loaded {
    QString path;
    Version version;
    QString error;
  };
  jobs_.start(
      paths.size() == 1 ? tr("Open %1").arg(QFileInfo(paths.front()).fileName())
                        : tr("Open %1 files").arg(paths.size()),
      [this, paths, side](Progress& progress) {
        auto loaded = std::make_shared<std::vector<Loaded>>();
        for (int i = 0; i < paths.size(); ++i) {
          progress.set_stage(QFileInfo(paths[i]).fileName().toStdString(), double(i) / paths.size(),
                             double(i + 1) / paths.size());
          progress.check_cancel();
          try {
            loaded->push_back({paths[i], loaded_version(paths[i]), {}});
          } catch (const Cancelled&) {
            throw;
          } catch (const std::exception& e) {
            loaded->push_back({paths[i], {}, QString::fromUtf8(e.what())});
          }
        }
        return JobRunner::Continuation([this, loaded, side] {
          QStringList opened;
          for (Loaded& l : *loaded) {
            if (!l.error.isEmpty()) {
              log(tr("Cannot open %1").arg(l.error), true);
              continue;
            }
            log(tr("Opened %1: %L2 vertices, %L3 faces").arg(l.path).arg(l.version.vertices).arg(l.version.faces));
            if (!l.version.load_changes.isEmpty()) log(tr("%1: %2").arg(l.path, l.version.load_changes));
            const bool first = document_.models().empty();
            add_loaded_model(model_name(l.path), l.path, std::move(l.version), side);
            opened << QFileInfo(l.path).absoluteFilePath();
            if (!first)
              log(side == Role::Reference
                      ? tr("%1 is now the reference.").arg(model_name(l.path))
                      : tr("%1 is now the distorted side (drop a file on the reference pane to replace the "
                           "reference; the Models dock chooses either side).")
                            .arg(model_name(l.path)));
          }
          remember_recent(opened);
          Q_EMIT filesOpened(static_cast<int>(opened.size()));
        });
      });
}

Version MainWindow::loaded_version(const QString& path) {
  std::string changes;
  MeshPtr mesh = load_mesh(path.toStdString(), changes);
  Version version = make_version(std::move(mesh), tr("loaded"));
  version.load_changes = QString::fromStdString(changes);
  return version;
}

int MainWindow::add_loaded_model(const QString& name, const QString& path, Version version, std::optional<Role> side) {
  if (version.render && !std::isfinite(version.render->radius()))
    log(tr("%1: its coordinates are too large to draw in single precision, so the panes stay empty; "
           "filters and metrics work in double precision and are not affected")
            .arg(path),
        true);
  return document_.add_model(name, path, std::move(version), side);
}

int MainWindow::run_filter(const std::shared_ptr<const Filter>& filter,
                           const std::map<std::string, ParamValue>& values) {
  const int model_id = document_.active_model();
  const Model* model = document_.model(model_id);
  if (!model) {
    log(tr("Open a mesh first."), true);
    return 0;
  }
  if (const auto refusal = filter_refusal(*filter, *model)) {
    log(*refusal, true);
    return 0;
  }
  const MeshPtr input = model->current_version().mesh;
  return jobs_.start(tr("Filter: %1").arg(QString::fromStdString(filter->info().name)),
                     [this, filter, values, input, model_id](Progress& progress) {
                       const ParamValues params = resolve_parameters(filter->parameters(), input.get(), values);
                       auto version = std::make_shared<Version>(filtered_version(
                           *filter, input, params, progress, filter_label(*filter, params, input.get())));
                       return JobRunner::Continuation([this, version, model_id] {
                         if (!document_.model(model_id)) return;
                         discard_preview();
                         document_.push_version(model_id, std::move(*version));
                       });
                     });
}

void MainWindow::filter_dialog(const std::shared_ptr<const Filter>& filter) {
  const Model* model = document_.model(document_.active_model());
  const PluginInfo& info = filter->info();
  if (!model) {
    QMessageBox::information(this, QString::fromStdString(info.name), tr("Open a mesh first."));
    return;
  }
  if (const auto refusal = filter_refusal(*filter, *model)) {
    log(*refusal, true);
    QMessageBox::warning(this, QString::fromStdString(info.name), *refusal);
    return;
  }
  ParamDialog dialog(info, filter->parameters(), model->current_version().mesh.get(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  run_filter(filter, dialog.form()->values());
}

std::optional<QString> MainWindow::filter_refusal(const Filter& filter, const Model& model) const {
  const auto reason = unmet_requirement(filter.info(), *model.current_version().mesh);
  if (!reason) return std::nullopt;
  return tr("%1 does not apply to %2: %3")
      .arg(QString::fromStdString(filter.info().name), model.name, QString::fromStdString(*reason));
}

void MainWindow::metric_dialog(const std::shared_ptr<const Metric>& metric) {
  const Version* ref = document_.resolve(Role::Reference);
  const Version* dist = document_.resolve(Role::Distorted);
  const MetricInfo& info = metric->info();
  if (!ref || !dist) {
    QMessageBox::information(this, QString::fromStdString(info.name),
                             tr("Open a reference and a distorted mesh first."));
    return;
  }
  if (auto reason = unmet_requirement(info, *ref->mesh, *dist->mesh)) {
    const QString text =
        tr("%1 does not apply: %2").arg(QString::fromStdString(info.name), QString::fromStdString(*reason));
    log(text, true);
    QMessageBox::warning(this, QString::fromStdString(info.name), text);
    return;
  }
  ParamDialog dialog(info, metric->parameters(), ref->mesh.get(), this);
  dialog.form()->set_values(metrics_->overrides(info.id));
  if (dialog.exec() != QDialog::Accepted) return;
  metrics_->run_metric_with(info.id, dialog.form()->values());
  metrics_->select(QString::fromStdString(info.id));
}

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
  action("save-map")->setEnabled(have && !shown_map_.isEmpty());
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
  } else if (const Version* dist = document_.resolve(Role::Distorted)) {
    pair.distorted = dist->mesh;
    pair.distorted_serial = dist->serial;
    pair.labels.distorted = side_label(document_, Role::Distorted);
  }
  return pair;
}

void MainWindow::update_pair() {
  ComparedPair pair = compared_pair();
  if (!pair.same_as(metrics_->pair())) field_cache_.clear();
  // The panel's refresh selects the metric anew (mapSelected → show_map), which
  // updates the panes and the actions.
  metrics_->set_pair(std::move(pair));
}

// ---- panes and maps ---------------------------------------------------------

std::shared_ptr<const ScalarField> MainWindow::field_for(const QString& metric_id, const QString& map_name) {
  if (metric_id.isEmpty() || map_name.isEmpty()) return nullptr;
  const MetricResult* result = metrics_->result(metric_id.toStdString());
  if (!result) return nullptr;
  const VertexMap* map = result->find_map(map_name.toStdString());
  if (!map) return nullptr;
  const ComparedPair& pair = metrics_->pair();
  const QString key =
      QStringLiteral("%1:%2/%3/%4").arg(pair.reference_serial).arg(pair.distorted_serial).arg(metric_id, map_name);
  auto it = field_cache_.find(key);
  if (it != field_cache_.end() && it->second->values.size() == map->values.size()) return it->second;
  const auto metric = registry_.find_metric(metric_id.toStdString());
  auto field = make_field(*map, metric ? QString::fromStdString(metric->info().name) : metric_id, metric_id);
  field_cache_[key] = field;
  return field;
}

// The selected map if it lies on that mesh, else the metric's first map there.
std::shared_ptr<const ScalarField> MainWindow::field_on(const QString& metric_id, MapDomain domain) {
  const MetricResult* result = metrics_->result(metric_id.toStdString());
  if (!result) return nullptr;
  if (const VertexMap* m = result->find_map(shown_map_.toStdString()); m && m->domain == domain)
    return field_for(metric_id, shown_map_);
  for (const VertexMap& m : result->maps)
    if (m.domain == domain) return field_for(metric_id, QString::fromStdString(m.name));
  return nullptr;
}

void MainWindow::update_pick() {
  const Version* ref = document_.resolve(Role::Reference);
  const Version* dist = preview_->version() ? preview_->version() : document_.resolve(Role::Distorted);
  pick_->show_pick(compare_->pick(), ref ? ref->render.get() : nullptr, dist ? dist->render.get() : nullptr,
                   metrics_->results());
}

void MainWindow::show_map(const QString& metric_id, const QString& map_name) {
  shown_metric_ = metric_id;
  shown_map_ = map_name;
  update_panes();
  update_actions();
}

void MainWindow::set_colour_all_panes(bool on) {
  colour_all_ = on;
  if (action("colour-all")->isChecked() != on) action("colour-all")->setChecked(on);
  update_panes();
}

void MainWindow::update_panes() {
  const Version* ref = document_.resolve(Role::Reference);
  const Version* dist = document_.resolve(Role::Distorted);
  const auto selected = field_for(shown_metric_, shown_map_);
  const bool single = compare_->layout_mode() == Layout::Single;

  PaneContent r;
  if (ref) {
    r.geometry = ref->render;
    r.caption = tr("Reference · %1").arg(document_.describe(Role::Reference));
    r.material = kReferenceMaterial;
    if (colour_all_) r.field = field_on(shown_metric_, MapDomain::Reference);
  }
  // The metric panel describes the preview while one is shown, so its maps go on it.
  const Version* previewed = preview_->version();
  const bool preview = previewed != nullptr;
  if (preview) dist = previewed;
  PaneContent d;
  if (dist) {
    d.geometry = dist->render;
    d.caption = preview ? tr("Distorted · preview: %1").arg(previewed->label)
                        : tr("Distorted · %1").arg(document_.describe(Role::Distorted));
    d.material = kDistortedMaterial;
    if (colour_all_ || single) d.field = field_on(shown_metric_, MapDomain::Distorted);
  }
  PaneContent m;
  m.material = kDistortedMaterial;
  if (selected) {
    const Version* on = selected->domain == MapDomain::Reference ? ref : dist;
    if (on) m.geometry = on->render;
    m.field = selected;
    m.caption = tr("Map · %1 · %2 on the %3 mesh")
                    .arg(selected->metric, selected->name,
                         selected->domain == MapDomain::Reference ? tr("reference")
                         : preview                                ? tr("previewed")
                                                                  : tr("distorted"));
  } else {
    m.geometry = dist ? dist->render : nullptr;
    m.caption = metrics_->busy() ? tr("Map · computing metrics…") : tr("Map · select a metric with a per-vertex map");
  }
  compare_->set_contents(std::move(r), std::move(d), std::move(m));
}

// ---- interactive smoothing ----------------------------------------------------

void MainWindow::discard_preview() {
  if (!preview_->drop()) return;
  update_pair();
  update_panes();
}

void MainWindow::preview_changed() {
  update_pair();
  update_panes();
  // More previews are likely to follow while the slider moves.
  if (preview_->version()) compare_->view(CompareView::DistortedPane)->show_transient();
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
  } else if (jobs_.running_count() > 0) {
    jobs_.cancel_all();
    statusBar()->showMessage(tr("Cancelling background work…"), 3000);
  }
}

// ---- files ----------------------------------------------------------------------

void MainWindow::open_dialog() {
  const QStringList files = QFileDialog::getOpenFileNames(this, tr("Open meshes"), QString(),
                                                          tr("Meshes (*.off *.obj *.ply *.stl);;All files (*)"));
  open_files(files);
}

void MainWindow::remember_recent(const QStringList& paths) {
  if (paths.isEmpty()) return;
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& p : paths) {
    recent.removeAll(p);
    recent.prepend(p);
  }
  while (recent.size() > kRecentFiles) recent.removeLast();
  settings.setValue(QStringLiteral("recentFiles"), recent);
}

void MainWindow::fill_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& p : recent) recent_menu_->addAction(p, this, [this, p] { open_files({p}); });
  if (recent.isEmpty()) recent_menu_->addAction(tr("(none yet)"))->setEnabled(false);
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

bool MainWindow::save_version(int model_id, int version, const QString& file, bool with_map, QString* error) {
  const Model* model = document_.model(model_id);
  if (!model || version < 0 || version >= static_cast<int>(model->versions.size())) {
    if (error) *error = tr("no such version");
    return false;
  }
  const Version& v = model->versions[static_cast<std::size_t>(version)];
  const std::vector<double>* scalar = nullptr;
  std::shared_ptr<const ScalarField> field;
  if (with_map) {
    field = field_for(shown_metric_, shown_map_);
    const Version* on =
        field ? document_.resolve(field->domain == MapDomain::Reference ? Role::Reference : Role::Distorted) : nullptr;
    if (!field || !on || on->serial != v.serial) {
      if (error) *error = tr("the selected map does not belong to this version");
      return false;
    }
    if (!file.endsWith(QLatin1String(".ply"), Qt::CaseInsensitive)) {
      if (error) *error = tr("a per-vertex map can only be saved in a PLY file");
      return false;
    }
    scalar = &field->values;
  }
  try {
    save_mesh(*v.mesh, file.toStdString(), scalar, field ? field->name.toStdString() : std::string("quality"));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  log(tr("Saved %1 v%2 to %3").arg(model->name).arg(version).arg(file));
  return true;
}

void MainWindow::save_version_dialog(int model_id, int version, bool with_map) {
  const Model* model = document_.model(model_id);
  if (!model) return;
  const QString suggestion = model->name + QStringLiteral("_v%1.%2").arg(version).arg(with_map ? "ply" : "off");
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Save version"), suggestion,
      with_map ? tr("PLY with a vertex property (*.ply)") : tr("Meshes (*.off *.obj *.ply *.stl)"));
  if (file.isEmpty()) return;
  QString error;
  if (!save_version(model_id, version, file, with_map, &error)) {
    log(tr("Cannot save %1: %2").arg(file, error), true);
    QMessageBox::warning(this, tr("Save"), tr("Cannot save %1:\n%2").arg(file, error));
  }
}

void MainWindow::save_dialog(bool with_map) {
  Role role = Role::Distorted;
  if (with_map) {
    const auto field = field_for(shown_metric_, shown_map_);
    if (field && field->domain == MapDomain::Reference) role = Role::Reference;
  }
  const Version* v = document_.resolve(role);
  const Model* model = document_.model(document_.slot(role).model);
  if (!v || !model) return;
  save_version_dialog(model->id, static_cast<int>(v - model->versions.data()), with_map);
}

bool MainWindow::save_screenshot(const QString& file, QString* error) {
  const QImage image = compare_->grab_layout();
  if (image.isNull()) {
    if (error) *error = tr("the views could not be rendered");
    return false;
  }
  return save_png(image, file, error);
}

void MainWindow::screenshot_dialog() {
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Save screenshot"), QStringLiteral("meshqa.png"), tr("PNG (*.png)"));
  if (file.isEmpty()) return;
  QString error;
  if (save_screenshot(file, &error))
    log(tr("Screenshot written to %1").arg(file));
  else
    log(tr("Cannot write %1: %2").arg(file, error), true);
}

bool MainWindow::save_pane_image(const QString& file, qreal scale, QString* error) {
  const QImage image = compare_->render_panes(scale);
  if (image.isNull()) {
    if (error) *error = tr("the panes could not be rendered");
    return false;
  }
  return save_png(image, file, error);
}

bool MainWindow::save_colour_bar(const QString& file, QString* error) {
  const MeshView* map = compare_->view(CompareView::MapPane);
  if (!map->field()) {
    if (error) *error = tr("the map pane shows no map");
    return false;
  }
  const ViewStyle& style = compare_->style();
  if (file.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive))
    return save_file(file, legend_pdf(*map->field(), map->scale(), style.colormap, style.reversed), error);
  return save_png(legend_image(*map->field(), map->scale(), style.colormap, style.reversed, 3.0), file, error);
}

void MainWindow::pane_image_dialog() {
  bool ok = false;
  const int scale = QInputDialog::getInt(
      this, tr("Export the panes"), tr("Size, in times the panes' size on screen (no title bars):"), 3, 1, 8, 1, &ok);
  if (!ok) return;
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Export the panes"), QStringLiteral("panes.png"), tr("PNG (*.png)"));
  if (file.isEmpty()) return;
  if (QString error; !save_pane_image(file, scale, &error))
    log(tr("Cannot write %1: %2").arg(file, error), true);
  else
    log(tr("Panes written to %1 at %2×").arg(file).arg(scale));
}

void MainWindow::colour_bar_dialog() {
  const QString file = QFileDialog::getSaveFileName(this, tr("Export the colour bar"), QStringLiteral("colour-bar.pdf"),
                                                    tr("PDF (*.pdf);;PNG at 3× (*.png)"));
  if (file.isEmpty()) return;
  if (QString error; !save_colour_bar(file, &error))
    log(tr("Cannot write %1: %2").arg(file, error), true);
  else
    log(tr("Colour bar written to %1").arg(file));
}

void MainWindow::about_plugins() {
  QString text;
  auto entry = [this](const PluginInfo& info, const char* kind) {
    return QStringLiteral("<p><b>%1</b> (%2 <code>%3</code>, version %4, from %5)<br>%6<br><i>%7</i></p>")
        .arg(QString::fromStdString(info.name).toHtmlEscaped(), QString::fromLatin1(kind),
             QString::fromStdString(info.id), QString::fromStdString(info.version),
             QString::fromStdString(registry_.source_of(info.id)).toHtmlEscaped(),
             QString::fromStdString(info.description).toHtmlEscaped(),
             QString::fromStdString(info.citation).toHtmlEscaped());
  };
  for (const auto& f : registry_.filters()) text += entry(f->info(), "filter");
  for (const auto& m : registry_.metrics()) text += entry(m->info(), "metric");
  for (const LoadProblem& p : registry_.problems())
    text += QStringLiteral("<p style=\"color:#b00020\">Not loaded: %1: %2</p>")
                .arg(QString::fromStdString(p.file).toHtmlEscaped(), QString::fromStdString(p.message).toHtmlEscaped());
  QMessageBox box(this);
  box.setWindowTitle(tr("Plugins"));
  box.setTextFormat(Qt::RichText);
  box.setText(text.isEmpty() ? tr("No plugin is loaded.") : text);
  box.exec();
}

// ---- sessions -----------------------------------------------------------------

bool MainWindow::save_session(const QString& file, QString* error) {
  SessionState state;
  state.document = &document_;
  state.view = compare_->state();
  state.colour_all = colour_all_;
  state.metric = shown_metric_;
  state.map = shown_map_;
  state.smoothing_filter = smoothing_->filter() ? QString::fromStdString(smoothing_->filter()->info().id) : QString();
  return write_session(file, state, error);
}

bool MainWindow::load_session(const QString& file, QString* error) {
  const std::optional<QJsonObject> session = read_session(file, error);
  if (!session) return false;
  replay_session(*session);
  return true;
}

void MainWindow::replay_session(const QJsonObject& session) {
  const std::vector<SessionModel> models = session_models(session);
  jobs_.start(tr("Open session"), [this, models, session](Progress& progress) {
    auto built = std::make_shared<std::vector<std::pair<SessionModel, std::vector<Version>>>>();
    for (std::size_t i = 0; i < models.size(); ++i) {
      progress.set_stage(models[i].name.toStdString(), double(i) / models.size(), double(i + 1) / models.size());
      std::vector<Version> versions;
      versions.push_back(loaded_version(models[i].path));
      for (const SessionStep& step : models[i].steps) {
        const auto filter = registry_.find_filter(step.filter_id.toStdString());
        if (!filter)
          throw Error("the session needs the filter '" + step.filter_id.toStdString() + "', which is not loaded");
        const MeshPtr input = versions.back().mesh;
        const ParamValues params = resolve_parameters(filter->parameters(), input.get(), step.params);
        versions.push_back(filtered_version(*filter, input, params, progress, step.label));
      }
      built->emplace_back(models[i], std::move(versions));
    }
    return JobRunner::Continuation([this, built, session] {
      std::vector<int> ids;
      for (auto& [model, versions] : *built) {
        const int id = add_loaded_model(model.name, model.path, std::move(versions.front()));
        for (std::size_t v = 1; v < versions.size(); ++v) document_.push_version(id, std::move(versions[v]));
        document_.set_current(id, model.current);
        ids.push_back(id);
      }
      for (Role role : {Role::Reference, Role::Distorted}) {
        const SlotRef s = session_slot(session, role);
        if (s.model >= 0 && s.model < static_cast<int>(ids.size()))
          document_.set_slot(role, {ids[static_cast<std::size_t>(s.model)], s.version});
      }
      compare_->restore_state(session.value("view").toObject());
      view_menus_->sync();
      set_colour_all_panes(session.value("colour_all").toBool());
      smoothing_->select_filter(session.value("smoothing_filter").toString());
      const QJsonObject selected = session.value("selected").toObject();
      if (!selected.value("metric").toString().isEmpty())
        metrics_->select(selected.value("metric").toString(), selected.value("map").toString());
      log(tr("Session restored: %1 models").arg(ids.size()));
    });
  });
}

bool MainWindow::export_comparison(const QString& file, bool as_spec, QString* error) {
  const auto reference = side_history(document_, Role::Reference);
  const auto distorted = side_history(document_, Role::Distorted);
  if (!reference || !distorted) {
    if (error) *error = tr("both sides must be files, or made from files by filters");
    return false;
  }
  MetricOverrides overrides;
  std::vector<std::string> ids;
  for (const auto& m : registry_.metrics()) {
    ids.push_back(m->info().id);
    if (!metrics_->overrides(m->info().id).empty()) overrides[m->info().id] = metrics_->overrides(m->info().id);
  }
  QString text;
  if (as_spec) {
    QString why;
    const auto spec = sweep_spec(*reference, *distorted, ids, overrides, &why);
    if (!spec) {
      if (error) *error = tr("this comparison does not fit a sweep spec: %1; export it as a Python script").arg(why);
      return false;
    }
    text = *spec;
  } else {
    text = python_script(*reference, *distorted, overrides);
  }
  if (!save_file(file, text.toUtf8(), error)) return false;
  log(tr("Comparison exported to %1%2")
          .arg(file, preview_->version() ? tr(" (without the preview, which is not applied)") : QString()));
  return true;
}

void MainWindow::export_dialog(bool as_spec) {
  const QString file = as_spec
                           ? QFileDialog::getSaveFileName(this, tr("Export as sweep spec"),
                                                          QStringLiteral("comparison.json"), tr("Sweep specs (*.json)"))
                           : QFileDialog::getSaveFileName(this, tr("Export as Python script"),
                                                          QStringLiteral("comparison.py"), tr("Python scripts (*.py)"));
  if (file.isEmpty()) return;
  if (QString error; !export_comparison(file, as_spec, &error)) {
    log(tr("Cannot export %1: %2").arg(file, error), true);
    QMessageBox::warning(this, tr("Export"), error);
  }
}

void MainWindow::session_dialog(bool save) {
  const QString filter = tr("meshqa sessions (*.meshqa-session.json *.json)");
  const QString file = save ? QFileDialog::getSaveFileName(this, tr("Save session"),
                                                           QStringLiteral("comparison.meshqa-session.json"), filter)
                            : QFileDialog::getOpenFileName(this, tr("Open session"), QString(), filter);
  if (file.isEmpty()) return;
  QString error;
  const bool ok = save ? save_session(file, &error) : load_session(file, &error);
  if (!ok) {
    log(tr("Session %1: %2").arg(file, error), true);
    QMessageBox::warning(this, tr("Session"), error);
  } else if (save) {
    log(tr("Session saved to %1").arg(file));
  }
}

}  // namespace meshqa::viewer
