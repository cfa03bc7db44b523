// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/plugin_actions.h"

#include <QAction>
#include <QMenu>
#include <QMessageBox>

#include "app/job_runner.h"
#include "app/live_preview.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "panels/metric_panel.h"
#include "panels/param_form.h"

namespace meshqa::viewer {

PluginActions::PluginActions(QWidget* window, const PluginRegistry& registry, Document& document, JobRunner& jobs,
                             MetricPanel& metrics, LivePreview& preview, QObject* parent)
    : QObject(parent),
      window_(window),
      registry_(registry),
      document_(document),
      jobs_(jobs),
      metrics_(metrics),
      preview_(preview) {}

QAction* PluginActions::filter_action(const QString& id) const {
  auto it = filter_actions_.find(id);
  return it == filter_actions_.end() ? nullptr : it->second;
}

QAction* PluginActions::metric_action(const QString& id) const {
  auto it = metric_actions_.find(id);
  return it == metric_actions_.end() ? nullptr : it->second;
}

void PluginActions::log(const QString& text, bool error) { Q_EMIT logged(text, error); }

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

void PluginActions::fill_menus(QMenu* filters, QMenu* metrics) {
  fill_plugin_menu(filters, registry_.filters(), QStringLiteral("filter"), tr("(no filter plugin loaded)"),
                   filter_actions_, [this](const auto& f) { filter_dialog(f); });
  fill_plugin_menu(metrics, registry_.metrics(), QStringLiteral("metric"), tr("(no metric plugin loaded)"),
                   metric_actions_, [this](const auto& m) { metric_dialog(m); });
}

int PluginActions::run_filter(const std::shared_ptr<const Filter>& filter,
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
                         preview_.drop();
                         document_.push_version(model_id, std::move(*version));
                       });
                     });
}

void PluginActions::filter_dialog(const std::shared_ptr<const Filter>& filter) {
  const Model* model = document_.model(document_.active_model());
  const PluginInfo& info = filter->info();
  if (!model) {
    QMessageBox::information(window_, QString::fromStdString(info.name), tr("Open a mesh first."));
    return;
  }
  if (const auto refusal = filter_refusal(*filter, *model)) {
    log(*refusal, true);
    QMessageBox::warning(window_, QString::fromStdString(info.name), *refusal);
    return;
  }
  ParamDialog dialog(info, filter->parameters(), model->current_version().mesh.get(), window_);
  if (dialog.exec() != QDialog::Accepted) return;
  run_filter(filter, dialog.form()->values());
}

std::optional<QString> PluginActions::filter_refusal(const Filter& filter, const Model& model) const {
  const auto reason = unmet_requirement(filter.info(), *model.current_version().mesh);
  if (!reason) return std::nullopt;
  return tr("%1 does not apply to %2: %3")
      .arg(QString::fromStdString(filter.info().name), model.name, QString::fromStdString(*reason));
}

void PluginActions::metric_dialog(const std::shared_ptr<const Metric>& metric) {
  const Version* ref = document_.resolve(Role::Reference);
  const Version* dist = document_.resolve(Role::Distorted);
  const MetricInfo& info = metric->info();
  if (!ref || !dist) {
    QMessageBox::information(window_, QString::fromStdString(info.name),
                             tr("Open a reference and a distorted mesh first."));
    return;
  }
  if (auto reason = unmet_requirement(info, *ref->mesh, *dist->mesh)) {
    const QString text =
        tr("%1 does not apply: %2").arg(QString::fromStdString(info.name), QString::fromStdString(*reason));
    log(text, true);
    QMessageBox::warning(window_, QString::fromStdString(info.name), text);
    return;
  }
  ParamDialog dialog(info, metric->parameters(), ref->mesh.get(), window_);
  dialog.form()->set_values(metrics_.overrides(info.id));
  if (dialog.exec() != QDialog::Accepted) return;
  metrics_.run_metric_with(info.id, dialog.form()->values());
  metrics_.select(QString::fromStdString(info.id));
}

void PluginActions::about_plugins() {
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
  QMessageBox box(window_);
  box.setWindowTitle(tr("Plugins"));
  box.setTextFormat(Qt::RichText);
  box.setText(text.isEmpty() ? tr("No plugin is loaded.") : text);
  box.exec();
}

}  // namespace meshqa::viewer
