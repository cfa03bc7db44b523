// SPDX-License-Identifier: GPL-3.0-or-later
// The smoothing slider's live preview: what the distorted pane shows while the
// slider moves, made on the worker one at a time from the active model's current
// version. Apply keeps the preview as a version (with its serial, so the metrics
// computed for it stay the new pair's) when it is what the slider asks for.
#pragma once

#include <QObject>
#include <QString>

#include "document/document.h"

namespace meshqa::viewer {

class JobRunner;
class SmoothingPanel;
enum class JobOutcome;

class LivePreview : public QObject {
  Q_OBJECT

 public:
  LivePreview(Document& document, JobRunner& jobs, SmoothingPanel& smoothing, QObject* parent = nullptr);

  // The preview shown, or null.
  const Version* version() const { return shown_.version.render ? &shown_.version : nullptr; }
  bool pending() const { return job_ != 0; }

  // Makes a preview of the slider's values: after the one running, if any, while
  // the slider moves; at once, cancelling that one, once it is `released`.
  void request(bool released = false);
  // True when the preview shown is of a value the slider was let go at (or set
  // without a drag): no newer value is on its way.
  bool settled() const { return shown_.settled; }
  // Forgets the preview (and cancels the one being made); true if one was shown.
  bool drop();
  // Makes the preview a version when it matches the slider and the model; false
  // when it does not (the caller then runs the filter).
  bool apply();

 Q_SIGNALS:
  // A preview appeared or went.
  void changed();
  void message(const QString& text, bool error);

 private:
  void job_finished(int id, JobOutcome outcome, const QString& message, double seconds);
  // A release at the value shown, or at the value being made, needs no new
  // preview: that one becomes the settled one.
  bool settle_on(const Filter& filter, int source_serial, const ParamValues& params);
  // True when the preview shown is what the filter with these values makes of that version.
  bool shows(const Filter& filter, int source_serial, const ParamValues& params) const;

  struct Shown {
    Version version;
    int source_serial = 0;  // of the version it was made from
    bool settled = false;
  };
  Document& document_;
  JobRunner& jobs_;
  SmoothingPanel& smoothing_;
  Shown shown_;
  struct Running {  // what the preview job makes
    QString filter_id;
    int source_serial = 0;
    std::map<std::string, ParamValue> params;
    bool settled = false;
  };
  Running running_;
  int job_ = 0;
  bool again_ = false;
  int generation_ = 0;
};

}  // namespace meshqa::viewer
