// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/file_actions.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <cmath>

#include "app/job_runner.h"
#include "app/live_preview.h"
#include "app/pane_contents.h"
#include "app/view_menus.h"
#include "document/history_export.h"
#include "document/save_file.h"
#include "document/session.h"
#include "meshqa/error.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "panels/metric_panel.h"
#include "panels/smoothing_panel.h"
#include "render/legend.h"

namespace meshqa::viewer {
namespace {

constexpr int kRecentFiles = 10;

QString model_name(const QString& path) { return QFileInfo(path).completeBaseName(); }

}  // namespace

FileActions::FileActions(const WindowParts& parts, QObject* parent)
    : QObject(parent),
      window_(parts.window),
      registry_(parts.registry),
      document_(parts.document),
      jobs_(parts.jobs),
      compare_(&parts.compare),
      metrics_(&parts.metrics),
      smoothing_(&parts.smoothing),
      panes_(&parts.panes),
      preview_(&parts.preview) {}

void FileActions::log(const QString& text, bool error) { Q_EMIT logged(text, error); }

void FileActions::fill_menu(QMenu* file, ActionTable& actions_) {
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &FileActions::open_dialog);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &FileActions::fill_recent_menu);
  file->addSeparator();
  QAction* save =
      file->addAction(tr("&Save distorted version as…"), QKeySequence::Save, this, [this] { save_dialog(false); });
  actions_["save"] = save;
  actions_["save-map"] = file->addAction(tr("Save with the selected &map (PLY)…"), this, [this] { save_dialog(true); });
  actions_["screenshot"] = file->addAction(tr("Save screens&hot…"), QKeySequence(QStringLiteral("Ctrl+P")), this,
                                           &FileActions::screenshot_dialog);
  actions_["export-panes"] =
      file->addAction(tr("Export the panes as an &image…"), this, &FileActions::pane_image_dialog);
  actions_["export-colour-bar"] =
      file->addAction(tr("Export the map's &colour bar…"), this, &FileActions::colour_bar_dialog);
  file->addSeparator();
  file->addAction(tr("Open s&ession…"), this, [this] { session_dialog(false); });
  file->addAction(tr("Save sess&ion…"), this, [this] { session_dialog(true); });
  file->addSeparator();
  actions_["export-script"] =
      file->addAction(tr("Export comparison as &Python script…"), this, [this] { export_dialog(false); });
  actions_["export-spec"] =
      file->addAction(tr("Export comparison as s&weep spec…"), this, [this] { export_dialog(true); });
}

void FileActions::open_files(const QStringList& paths, std::optional<Role> side) {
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

Version FileActions::loaded_version(const QString& path) {
  std::string changes;
  MeshPtr mesh = load_mesh(path.toStdString(), changes);
  Version version = make_version(std::move(mesh), tr("loaded"));
  version.load_changes = QString::fromStdString(changes);
  return version;
}

int FileActions::add_loaded_model(const QString& name, const QString& path, Version version, std::optional<Role> side) {
  if (version.render && !std::isfinite(version.render->radius()))
    log(tr("%1: its coordinates are too large to draw in single precision, so the panes stay empty; "
           "filters and metrics work in double precision and are not affected")
            .arg(path),
        true);
  return document_.add_model(name, path, std::move(version), side);
}

void FileActions::open_dialog() {
  const QStringList files = QFileDialog::getOpenFileNames(window_, tr("Open meshes"), QString(),
                                                          tr("Meshes (*.off *.obj *.ply *.stl);;All files (*)"));
  open_files(files);
}

void FileActions::remember_recent(const QStringList& paths) {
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

void FileActions::fill_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& p : recent) recent_menu_->addAction(p, this, [this, p] { open_files({p}); });
  if (recent.isEmpty()) recent_menu_->addAction(tr("(none yet)"))->setEnabled(false);
}

bool FileActions::save_version(int model_id, int version, const QString& file, bool with_map, QString* error) {
  const Model* model = document_.model(model_id);
  if (!model || version < 0 || version >= static_cast<int>(model->versions.size())) {
    if (error) *error = tr("no such version");
    return false;
  }
  const Version& v = model->versions[static_cast<std::size_t>(version)];
  const std::vector<double>* scalar = nullptr;
  std::shared_ptr<const ScalarField> field;
  if (with_map) {
    field = panes_->selected_field();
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

void FileActions::save_version_dialog(int model_id, int version, bool with_map) {
  const Model* model = document_.model(model_id);
  if (!model) return;
  const QString suggestion = model->name + QStringLiteral("_v%1.%2").arg(version).arg(with_map ? "ply" : "off");
  const QString file = QFileDialog::getSaveFileName(
      window_, tr("Save version"), suggestion,
      with_map ? tr("PLY with a vertex property (*.ply)") : tr("Meshes (*.off *.obj *.ply *.stl)"));
  if (file.isEmpty()) return;
  QString error;
  if (!save_version(model_id, version, file, with_map, &error)) {
    log(tr("Cannot save %1: %2").arg(file, error), true);
    QMessageBox::warning(window_, tr("Save"), tr("Cannot save %1:\n%2").arg(file, error));
  }
}

void FileActions::save_dialog(bool with_map) {
  Role role = Role::Distorted;
  if (with_map) {
    const auto field = panes_->selected_field();
    if (field && field->domain == MapDomain::Reference) role = Role::Reference;
  }
  const Version* v = document_.resolve(role);
  const Model* model = document_.model(document_.slot(role).model);
  if (!v || !model) return;
  save_version_dialog(model->id, static_cast<int>(v - model->versions.data()), with_map);
}

bool FileActions::save_screenshot(const QString& file, QString* error) {
  const QImage image = compare_->grab_layout();
  if (image.isNull()) {
    if (error) *error = tr("the views could not be rendered");
    return false;
  }
  return save_png(image, file, error);
}

void FileActions::screenshot_dialog() {
  const QString file =
      QFileDialog::getSaveFileName(window_, tr("Save screenshot"), QStringLiteral("meshqa.png"), tr("PNG (*.png)"));
  if (file.isEmpty()) return;
  QString error;
  if (save_screenshot(file, &error))
    log(tr("Screenshot written to %1").arg(file));
  else
    log(tr("Cannot write %1: %2").arg(file, error), true);
}

bool FileActions::save_pane_image(const QString& file, qreal scale, QString* error) {
  const QImage image = compare_->render_panes(scale);
  if (image.isNull()) {
    if (error) *error = tr("the panes could not be rendered");
    return false;
  }
  return save_png(image, file, error);
}

bool FileActions::save_colour_bar(const QString& file, QString* error) {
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

void FileActions::pane_image_dialog() {
  bool ok = false;
  const int scale =
      QInputDialog::getInt(window_, tr("Export the panes"),
                           tr("Size, in times the panes' size on screen (no title bars):"), 3, 1, 8, 1, &ok);
  if (!ok) return;
  const QString file =
      QFileDialog::getSaveFileName(window_, tr("Export the panes"), QStringLiteral("panes.png"), tr("PNG (*.png)"));
  if (file.isEmpty()) return;
  if (QString error; !save_pane_image(file, scale, &error))
    log(tr("Cannot write %1: %2").arg(file, error), true);
  else
    log(tr("Panes written to %1 at %2×").arg(file).arg(scale));
}

void FileActions::colour_bar_dialog() {
  const QString file = QFileDialog::getSaveFileName(
      window_, tr("Export the colour bar"), QStringLiteral("colour-bar.pdf"), tr("PDF (*.pdf);;PNG at 3× (*.png)"));
  if (file.isEmpty()) return;
  if (QString error; !save_colour_bar(file, &error))
    log(tr("Cannot write %1: %2").arg(file, error), true);
  else
    log(tr("Colour bar written to %1").arg(file));
}

// ---- sessions -----------------------------------------------------------------

bool FileActions::save_session(const QString& file, QString* error) {
  SessionState state;
  state.document = &document_;
  state.view = compare_->state();
  state.colour_all = panes_->colour_all();
  state.metric = panes_->metric();
  state.map = panes_->map();
  state.smoothing_filter = smoothing_->filter() ? QString::fromStdString(smoothing_->filter()->info().id) : QString();
  return write_session(file, state, error);
}

bool FileActions::load_session(const QString& file, QString* error) {
  const std::optional<QJsonObject> session = read_session(file, error);
  if (!session) return false;
  replay_session(*session);
  return true;
}

void FileActions::replay_session(const QJsonObject& session) {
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
      if (view_menus_) view_menus_->sync();
      Q_EMIT colourAllRequested(session.value("colour_all").toBool());
      smoothing_->select_filter(session.value("smoothing_filter").toString());
      const QJsonObject selected = session.value("selected").toObject();
      if (!selected.value("metric").toString().isEmpty())
        metrics_->select(selected.value("metric").toString(), selected.value("map").toString());
      log(tr("Session restored: %1 models").arg(ids.size()));
    });
  });
}

bool FileActions::export_comparison(const QString& file, bool as_spec, QString* error) {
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

void FileActions::export_dialog(bool as_spec) {
  const QString file = as_spec
                           ? QFileDialog::getSaveFileName(window_, tr("Export as sweep spec"),
                                                          QStringLiteral("comparison.json"), tr("Sweep specs (*.json)"))
                           : QFileDialog::getSaveFileName(window_, tr("Export as Python script"),
                                                          QStringLiteral("comparison.py"), tr("Python scripts (*.py)"));
  if (file.isEmpty()) return;
  if (QString error; !export_comparison(file, as_spec, &error)) {
    log(tr("Cannot export %1: %2").arg(file, error), true);
    QMessageBox::warning(window_, tr("Export"), error);
  }
}

void FileActions::session_dialog(bool save) {
  const QString filter = tr("meshqa sessions (*.meshqa-session.json *.json)");
  const QString file = save ? QFileDialog::getSaveFileName(window_, tr("Save session"),
                                                           QStringLiteral("comparison.meshqa-session.json"), filter)
                            : QFileDialog::getOpenFileName(window_, tr("Open session"), QString(), filter);
  if (file.isEmpty()) return;
  QString error;
  const bool ok = save ? save_session(file, &error) : load_session(file, &error);
  if (!ok) {
    log(tr("Session %1: %2").arg(file, error), true);
    QMessageBox::warning(window_, tr("Session"), error);
  } else if (save) {
    log(tr("Session saved to %1").arg(file));
  }
}

}  // namespace meshqa::viewer
