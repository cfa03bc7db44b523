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

// A release at the value shown, or at the value being made, needs no new preview:
// that one becomes the settled one.
bool LivePreview::settle_on(const Filter& filter, int source_serial, const ParamValues& params) {
  const QString id = QString::fromStdString(filter.info().id);
  if (job_) {
    if (again_ || running_.filter_id != id || running_.source_serial != source_serial ||
        running_.params != params.all())
      return false;
    running_.settled = true;
    return true;
  }
  const Version& v = shown_.version;
  if (!v.mesh || v.filter_id != id || shown_.source_serial != source_serial || v.params != params.all()) return false;
  if (!shown_.settled) {
    shown_.settled = true;
    Q_EMIT changed();
  }
  return true;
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
  if (!filter || !model || !shown_.version.mesh) return false;
  const ParamValues params =
      resolve_parameters(filter->parameters(), model->current_version().mesh.get(), smoothing_.values());
  const Version& v = shown_.version;
  if (shown_.source_serial != model->current_version().serial ||
      v.filter_id != QString::fromStdString(filter->info().id) || v.params != params.all())
    return false;
  Version kept = v;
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
