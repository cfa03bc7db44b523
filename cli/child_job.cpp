// SPDX-License-Identifier: GPL-3.0-or-later
#include "child_job.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "arguments.h"
#include "meshqa/progress.h"
#include "meshqa/result.h"
#include "meshqa/results_table.h"

namespace fs = std::filesystem;

namespace meshqa::cli {
namespace {

std::string last_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// What ended the child, in words, when it gave no tables.
std::string fate(int status, bool timed_out, const ChildLimits& limits, const std::string& messages) {
  if (timed_out) return "ran past the time limit of " + format_number(limits.seconds) + " s and was stopped";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::string text = "crashed: signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
    if (sig == SIGKILL) text += ", perhaps by the out-of-memory killer";
    return text + " (rerun with --in-process to debug)";
  }
  const std::string last = last_line(messages);
  return "exited with status " + std::to_string(WEXITSTATUS(status)) + (last.empty() ? "" : ": " + last);
}

}  // namespace

std::size_t parse_size(const std::string& text, const char* option) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  std::size_t scale = 1;
  const std::string unit(end, text.data() + text.size());
  if (unit == "K" || unit == "k")
    scale = std::size_t{1} << 10;
  else if (unit == "M" || unit == "m")
    scale = std::size_t{1} << 20;
  else if (unit == "G" || unit == "g")
    scale = std::size_t{1} << 30;
  else if (!unit.empty())
    throw UsageError(std::string("--") + option + " needs a size such as 4G, 512M or 100000000, got '" + text + "'");
  if (ec != std::errc() || end == text.data() || value == 0 || value > SIZE_MAX / scale)
    throw UsageError(std::string("--") + option + " needs a positive size such as 4G, got '" + text + "'");
  return value * scale;
}

ElsewhereOutcome run_child_job(const std::vector<std::string>& argv, const std::string& out_dir,
                               const ChildLimits& limits, Progress& progress) {
  ElsewhereOutcome out;
  fs::create_directories(out_dir);
  const fs::path messages_file = fs::path(out_dir) / "messages.txt";
  // Everything the child needs is made before fork(): after it, only calls that are
  // safe in a child of a threaded process (setrlimit, dup2, execv, _exit).
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int messages = ::open(messages_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (messages < 0) {
    out.reason = std::string("could not be started: ") + std::strerror(errno);
    return out;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (limits.memory > 0) {
      const rlimit cap{limits.memory, limits.memory};
      ::setrlimit(RLIMIT_DATA, &cap);  // heap and private mappings, not the libraries mapped
    }
    ::dup2(messages, STDERR_FILENO);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(messages);
  if (pid < 0) {
    out.reason = std::string("could not be started: ") + std::strerror(errno);
    return out;
  }

  const auto start = std::chrono::steady_clock::now();
  bool timed_out = false;
  bool stopped = false;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!stopped && limits.seconds > 0 && elapsed > limits.seconds) {
      timed_out = stopped = true;
      ::kill(pid, SIGKILL);
    } else if (!stopped && progress.cancel_requested()) {
      stopped = true;
      ::kill(pid, SIGTERM);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  const std::string text = read_text(messages_file);
  // The child's own summary lines are the parent's to print; its warnings are passed on.
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("meshqa: warning: ", 0) == 0) std::fprintf(stderr, "%s\n", line.c_str());

  const fs::path table = fs::path(out_dir) / "results.json";
  const bool tables = WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 1);
  if (!timed_out && tables && fs::exists(table)) {
    try {
      out.rows = read_results(table.string());
      out.ran = true;
      return out;
    } catch (const std::exception& e) {
      out.reason = std::string("left tables that cannot be read: ") + e.what();
      return out;
    }
  }
  out.reason = stopped && !timed_out ? "was stopped (cancelled)" : fate(status, timed_out, limits, text);
  return out;
}

}  // namespace meshqa::cli
