// SPDX-License-Identifier: GPL-3.0-or-later
// What the CLI draws on the terminal: a progress bar on stderr and text tables.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "meshqa/progress.h"

namespace meshqa::cli {

// A progress bar on stderr that appears only for work longer than about a second,
// and never when stderr is not a terminal or when quiet.
class ProgressBar {
 public:
  explicit ProgressBar(bool quiet);
  ~ProgressBar();
  Progress::Sink sink();
  void finish();  // erases the bar

 private:
  void draw(double fraction, const std::string& stage);
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

// For the whole process: SIGINT and SIGTERM during a save delete its temporary
// file (the target keeps its content) and end the process by the signal.
void install_signal_handlers();
// While a job runs, Ctrl+C asks `progress` to cancel (algorithms stop at their next
// check, files are not left half-written); a second Ctrl+C ends the process.
void install_interrupt_handler(Progress& progress);
void remove_interrupt_handler();

// Left-aligned columns separated by two spaces; the first row is the header.
std::string format_table(const std::vector<std::vector<std::string>>& rows);

}  // namespace meshqa::cli
