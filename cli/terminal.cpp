// SPDX-License-Identifier: GPL-3.0-or-later
#include "terminal.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "meshqa/io.h"

namespace meshqa::cli {
namespace {

std::atomic<Progress*> g_interruptible{nullptr};
volatile std::sig_atomic_t g_interrupted = 0;

// A save in progress is abandoned (its temporary deleted, the target as it was) and
// the process ends by the signal. Otherwise the first Ctrl+C during a job asks it
// to cancel, and any other ends the process at once.
extern "C" void on_signal(int signal) {
  const bool saving = abandon_temporary_files();
  Progress* job = g_interruptible.load();
  if (signal == SIGINT && !saving && job && g_interrupted == 0) {
    g_interrupted = 1;
    job->request_cancel();
    return;
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void install_interrupt_handler(Progress& progress) {
  g_interrupted = 0;
  g_interruptible.store(&progress);
}

void remove_interrupt_handler() { g_interruptible.store(nullptr); }

ProgressBar::ProgressBar(bool quiet)
    : enabled_(!quiet && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

Progress::Sink ProgressBar::sink() {
  return [this](double fraction, const std::string& stage) { draw(fraction, stage); };
}

void ProgressBar::draw(double fraction, const std::string& stage) {
  if (!enabled_) return;
  if (std::chrono::steady_clock::now() - start_ < std::chrono::seconds(1)) return;
  constexpr int width = 30;
  int filled = std::clamp(static_cast<int>(std::lround(fraction * width)), 0, width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r[%s] %3d%% %-40.40s", bar.c_str(), static_cast<int>(std::lround(fraction * 100)),
               stage.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r%78s\r", "");
  std::fflush(stderr);
  drawn_ = false;
}

std::string format_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], row[c].size());
    }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace meshqa::cli
