// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/live_preview.h"

#include "app/job_runner.h"
#include "meshqa/plugin.h"
#include "meshqa/progress.h"
#include "panels/smoothing_panel.h"

namespace meshqa::viewer {

LivePreview::LivePreview(Document& document, JobRunner& jobs, SmoothingPanel& smoothing, QObject* parent)
    : QObject(parent), document_(document), jobs_(jobs), smoothing_(smoothing) {
  connect(&jobs_, &JobRunner::finished, this,
          [this](int id, const QString&, JobOutcome outcome, const QString& text, double seconds, bool) {
            job_finished(id, outcome, text, seconds);
          });
}

namespace {

// True when a preview made by `filter_id` with `made_params` from version
// `made_from` is the one `filter` with `params` would make from `source_serial`.
bool same_preview(const QString& filter_id, int made_from, const std::map<std::string, ParamValue>& made_params,
                  const Filter& filter, int source_serial, const ParamValues& params) {
  return filter_id == QString::fromStdString(filter.info().id) && made_from == source_serial &&
         made_params == params.all();
}

}  // namespace

void LivePreview::request(bool released) {
  const auto filter = smoothing_.filter();
  const Model* model = document_.model(document_.active_model());
  if (!filter || !model) return;
  const Version& source = model->current_version();
  const ParamValues params = resolve_parameters(filter->parameters(), source.mesh.get(), smoothing_.values());
  if (released && settle_on(*filter, source.serial, params)) return;
  if (job_ && released) {
    // The hand has stopped: the running preview is of a value already left
    // behind, and waiting for it would delay the one that stays.
    jobs_.cancel(job_);
    job_ = 0;
  } else if (job_) {
    // One preview at a time. The running one is let finish rather than cancelled:
    // a slider that keeps moving would otherwise cancel every preview that takes
    // longer than the debounce, and nothing would show until the hand stops.
    again_ = true;
    return;
  }
  again_ = false;
  if (const auto reason = unmet_requirement(filter->info(), *source.mesh)) {
    smoothing_.set_status(
        tr("%1 does not apply to %2: %3")
            .arg(QString::fromStdString(filter->info().name), model->name, QString::fromStdString(*reason)));
    return;
  }
  const MeshPtr input = source.mesh;
  const int serial = source.serial;
  const int generation = ++generation_;
  running_ = {QString::fromStdString(filter->info().id), serial, params.all(), !smoothing_.dragging()};
  job_ = jobs_.start(
      tr("Preview: %1").arg(QString::fromStdString(filter->info().name)),
      [this, filter, input, params, serial, generation](Progress& progress) {
        auto made = std::make_shared<Shown>(Shown{
            filtered_version(*filter, input, params, progress, filter_label(*filter, params, input.get())), serial});
        return JobRunner::Continuation([this, made, generation] {
          if (generation != generation_) return;
          shown_ = std::move(*made);
          shown_.version.serial = document_.next_serial();
          shown_.settled = running_.settled;
          Q_EMIT changed();
        });
      },
      true);
}

bool LivePreview::settle_on(const Filter& filter, int source_serial, const ParamValues& params) {
  if (job_) {
    if (again_ ||
        !same_preview(running_.filter_id, running_.source_serial, running_.params, filter, source_serial, params))
      return false;
    running_.settled = true;
    return true;
  }
  if (!shows(filter, source_serial, params)) return false;
  if (!shown_.settled) {
    shown_.settled = true;
    Q_EMIT changed();
  }
  return true;
}

bool LivePreview::shows(const Filter& filter, int source_serial, const ParamValues& params) const {
  const Version& v = shown_.version;
  return v.mesh && same_preview(v.filter_id, shown_.source_serial, v.params, filter, source_serial, params);
}

bool LivePreview::drop() {
  ++generation_;
  if (job_) jobs_.cancel(job_);
  again_ = false;
  if (!shown_.version.render) return false;
  shown_ = Shown{};
  return true;
}

bool LivePreview::apply() {
  const auto filter = smoothing_.filter();
  const int model_id = document_.active_model();
  const Model* model = document_.model(model_id);
  if (!filter || !model) return false;
  const Version& source = model->current_version();
  if (!shows(*filter, source.serial, resolve_parameters(filter->parameters(), source.mesh.get(), smoothing_.values())))
    return false;
  Version kept = shown_.version;
  drop();
  document_.push_version(model_id, std::move(kept));
  Q_EMIT message(tr("Applied %1").arg(document_.describe(Role::Distorted)), false);
  return true;
}

void LivePreview::job_finished(int id, JobOutcome outcome, const QString& text, double seconds) {
  if (id != job_) return;
  job_ = 0;
  if (outcome == JobOutcome::Finished)
    smoothing_.set_status(tr("Preview ready in %1 s.").arg(seconds, 0, 'f', 2));
  else if (outcome == JobOutcome::Failed)
    smoothing_.set_status(tr("Preview failed: %1").arg(text));
  if (again_) {
    again_ = false;
    request();
  }
}

}  // namespace meshqa::viewer
