// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arguments.h"
#include "meshqa/io.h"

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::cli {

// This program's own file (from /proc/self/exe), for the plugins beside it and for
// the child processes of sweeps; throws meshqa::Error where it cannot be found.
std::filesystem::path program_file();
// The folder that holds it.
std::string program_folder();

// Runs one verb on the words after it and returns the process exit code: 0, 1 for
// a failure, 2 for a usage error (UsageError), 130 when interrupted. Errors are
// thrown as meshqa::Error and reported by main.
int run_verb(const VerbDecl& verb, const std::vector<std::string>& words);

// Reads a mesh as the verb's options say (--strict) and warns on stderr about what
// loading repaired; the report, when asked for, gets the details.
Mesh load_mesh(const Arguments& args, const std::string& file, ReadOptions options = {}, LoadReport* report = nullptr);

// The verbs, each given its parsed command line (and the registry, when it needs
// plugins).
int run_list(PluginRegistry& registry, const Arguments& args);
int run_help(PluginRegistry& registry, const Arguments& args);
int run_info(const Arguments& args);
int run_filter(PluginRegistry& registry, const Arguments& args);
int run_metric(PluginRegistry& registry, const Arguments& args);
int run_compare(PluginRegistry& registry, const Arguments& args);
int run_sweep_command(PluginRegistry& registry, const Arguments& args);
int run_merge(const Arguments& args);
int run_correlate(const Arguments& args);
int run_bench(PluginRegistry& registry, const Arguments& args);
// Times reading each file, stage by stage, beside CGAL's reader (median of `repeat`).
int run_load_bench(const std::vector<std::string>& files, int repeat);
int run_plot_tool(const Arguments& args);

}  // namespace meshqa::cli
