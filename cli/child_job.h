// SPDX-License-Identifier: GPL-3.0-or-later
// Running one sweep job in a child process of this program, so that a plugin that
// crashes, exhausts the memory limit or overruns the time limit fails only that
// job's rows.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "meshqa/sweep.h"

namespace meshqa {
class Progress;
}

namespace meshqa::cli {

struct ChildLimits {
  double seconds = 0;      // 0: none
  std::size_t memory = 0;  // bytes of address space; 0: none
};

// Runs `argv` (argv[0] the program), which writes its results tables into
// `out_dir`, and returns their rows, or why there are none. The child's messages
// are passed on to stderr. A cancel request stops the child.
ElsewhereOutcome run_child_job(const std::vector<std::string>& argv, const std::string& out_dir,
                               const ChildLimits& limits, Progress& progress);

// "4G", "512M", "2048K", "1000000": bytes. \throw UsageError
std::size_t parse_size(const std::string& text, const char* option);

}  // namespace meshqa::cli
