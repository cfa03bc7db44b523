// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/job_runner.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QElapsedTimer>
#include <QMetaObject>
#include <QThread>
#include <exception>

#include "meshqa/error.h"
#include "meshqa/progress.h"

namespace meshqa::viewer {

JobRunner::JobRunner(QObject* parent) : QObject(parent) {
  // Filters and metrics are parallel inside (TBB); a few workers are enough to
  // keep a preview, a metric refresh and a load going at once.
  pool_.setMaxThreadCount(4);
}

JobRunner::~JobRunner() {
  cancel_all();
  pool_.waitForDone();
}

int JobRunner::start(const QString& title, Work work, bool background) {
  if (!accepting_) return 0;
  const int id = next_id_++;
  // The sink runs on the worker; it only posts. The runner outlives its jobs.
  auto sink = [this, id](double fraction, const std::string& stage) {
    const QString text = QString::fromStdString(stage);
    QMetaObject::invokeMethod(
        this,
        [this, id, fraction, text] {
          if (running(id)) Q_EMIT progress(id, fraction, text);
        },
        Qt::QueuedConnection);
  };
  auto progress = std::make_shared<Progress>(sink);
  jobs_[id] = Job{title, progress, background};
  Q_EMIT started(id, title, background);

  pool_.start([this, id, progress, work = std::move(work)] {
    QElapsedTimer clock;
    clock.start();
    Continuation then;
    JobOutcome outcome = JobOutcome::Finished;
    QString message;
    try {
      then = work(*progress);
      if (progress->cancel_requested()) outcome = JobOutcome::Cancelled;
    } catch (const Cancelled&) {
      outcome = JobOutcome::Cancelled;
    } catch (const std::exception& e) {
      outcome = JobOutcome::Failed;
      message = QString::fromUtf8(e.what());
    } catch (...) {
      outcome = JobOutcome::Failed;
      message = QStringLiteral("unknown error");
    }
    const double seconds = clock.elapsed() / 1000.0;
    // `this` outlives every queued call: the destructor waits for the pool, and
    // Qt drops calls queued to a deleted context object.
    QMetaObject::invokeMethod(
        this, [this, id, outcome, message, seconds, then] { complete(id, outcome, message, seconds, then); },
        Qt::QueuedConnection);
  });
  return id;
}

void JobRunner::complete(int id, JobOutcome outcome, QString message, double seconds, const Continuation& then) {
  auto it = jobs_.find(id);
  if (it == jobs_.end()) return;
  const Job job = it->second;
  jobs_.erase(it);
  if (outcome == JobOutcome::Finished && then) {
    try {
      then();
    } catch (const std::exception& e) {
      outcome = JobOutcome::Failed;
      message = QString::fromUtf8(e.what());
    }
  }
  Q_EMIT finished(id, job.title, outcome, message, seconds, job.background);
}

void JobRunner::cancel(int id) {
  auto it = jobs_.find(id);
  if (it != jobs_.end()) it->second.progress->request_cancel();
}

void JobRunner::shut_down() {
  accepting_ = false;
  cancel_all();
}

void JobRunner::cancel_all() {
  for (auto& [id, job] : jobs_) job.progress->request_cancel();
}

void JobRunner::cancel_foreground() {
  for (auto& [id, job] : jobs_)
    if (!job.background) job.progress->request_cancel();
}

int JobRunner::foreground_count() const {
  int n = 0;
  for (const auto& [id, job] : jobs_) n += job.background ? 0 : 1;
  return n;
}

bool JobRunner::wait_idle(int timeout_ms) {
  return wait_until([this] { return jobs_.empty(); }, timeout_ms);
}

bool wait_until(const std::function<bool()>& done, int timeout_ms) {
  QDeadlineTimer deadline(timeout_ms);
  while (!done()) {
    if (deadline.hasExpired()) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(2);
  }
  return true;
}

}  // namespace meshqa::viewer
