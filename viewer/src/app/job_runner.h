// SPDX-License-Identifier: GPL-3.0-or-later
// Runs filters, metrics and loads on worker threads. Each job gets its own
// meshqa::Progress; the progress sink posts (queued) to the GUI thread, and
// cancel() calls request_cancel(), which the algorithms poll in their loops.
// A job's work returns a continuation that the runner calls back on the GUI
// thread with the result, so the widgets are only ever touched there.
#pragma once

#include <QObject>
#include <QString>
#include <QThreadPool>
#include <functional>
#include <map>
#include <memory>

namespace meshqa {
class Progress;
}

namespace meshqa::viewer {

// Processes events until done() or the timeout; false on timeout.
bool wait_until(const std::function<bool()>& done, int timeout_ms);

enum class JobOutcome { Finished, Cancelled, Failed };

class JobRunner : public QObject {
  Q_OBJECT

 public:
  using Continuation = std::function<void()>;
  // Runs on a worker thread; throws to fail (meshqa::Cancelled to report a cancel).
  using Work = std::function<Continuation(Progress& progress)>;

  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;  // cancels what still runs and waits for it

  // Starts a job and returns its id. Background jobs (metric refreshes, previews)
  // do not drive the progress bar. After shut_down() nothing starts: the id is 0.
  int start(const QString& title, Work work, bool background = false);
  // Cancels every job and refuses new ones, so that a continuation that still
  // runs while the window closes (a load that finished) starts no more work.
  void shut_down();
  void cancel(int id);
  void cancel_all();
  void cancel_foreground();
  bool running(int id) const { return jobs_.count(id) != 0; }
  int running_count() const { return static_cast<int>(jobs_.size()); }
  int foreground_count() const;
  // Waits (processing events) until no job is left or the timeout expires.
  bool wait_idle(int timeout_ms);

 Q_SIGNALS:
  void started(int id, const QString& title, bool background);
  void progress(int id, double fraction, const QString& stage);
  void finished(int id, const QString& title, meshqa::viewer::JobOutcome outcome, const QString& message,
                double seconds, bool background);

 private:
  struct Job {
    QString title;
    std::shared_ptr<Progress> progress;
    bool background = false;
  };
  void complete(int id, JobOutcome outcome, QString message, double seconds, const Continuation& then);

  QThreadPool pool_;
  std::map<int, Job> jobs_;
  int next_id_ = 1;
  bool accepting_ = true;
};

}  // namespace meshqa::viewer
